// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Abaqus / CalculiX input decks (`.inp`): reading `*NODE` and `*ELEMENT` (S3, S3R, S4, S4R,
// M3D3, M3D4, C3D4, C3D6, C3D8, C3D8R, C3D8I, C3D10, C3D15, C3D20, C3D20R; corner nodes only),
// and writing patches as element-face `*SURFACE`s and `*NSET`s that a deck can `*INCLUDE`.

#ifndef CGAL_SURFACE_PARTITIONING_IO_ABAQUS_INP_H
#define CGAL_SURFACE_PARTITIONING_IO_ABAQUS_INP_H

#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/internal/file_scanner.h>

#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Inp_type { std::size_t nodes; Element_shape shape; };
inline bool inp_element_type(const std::string& t, Inp_type& r)
{
  typedef Element_shape S;
  static const std::map<std::string, Inp_type> types{
    {"S3", {3, S::TRIANGLE}}, {"S3R", {3, S::TRIANGLE}}, {"M3D3", {3, S::TRIANGLE}}, {"S6", {6, S::TRIANGLE}},
    {"S4", {4, S::QUADRILATERAL}}, {"S4R", {4, S::QUADRILATERAL}}, {"M3D4", {4, S::QUADRILATERAL}},
    {"S8", {8, S::QUADRILATERAL}}, {"S8R", {8, S::QUADRILATERAL}},
    {"C3D4", {4, S::TETRAHEDRON}}, {"C3D10", {10, S::TETRAHEDRON}}, {"C3D10M", {10, S::TETRAHEDRON}},
    {"C3D6", {6, S::PRISM}}, {"C3D15", {15, S::PRISM}},
    {"C3D8", {8, S::HEXAHEDRON}}, {"C3D8R", {8, S::HEXAHEDRON}}, {"C3D8I", {8, S::HEXAHEDRON}},
    {"C3D20", {20, S::HEXAHEDRON}}, {"C3D20R", {20, S::HEXAHEDRON}}};
  const auto it = types.find(t);
  if(it == types.end()) return false;
  r = it->second;
  return true;
}

// "*KEYWORD, A=b, C" -> keyword "KEYWORD" and upper-cased parameters.
inline std::string inp_keyword(const std::string& line, std::map<std::string, std::string>& params)
{
  params.clear();
  std::vector<std::string> parts;
  std::string cur;
  for(std::size_t i = 1; i < line.size(); ++i)
  {
    if(line[i] == ',') { parts.push_back(cur); cur.clear(); }
    else if(line[i] != ' ' && line[i] != '\t') cur += line[i];
  }
  parts.push_back(cur);
  for(std::size_t i = 1; i < parts.size(); ++i)
  {
    const std::size_t eq = parts[i].find('=');
    if(eq == std::string::npos) params[upper_case(parts[i])] = "";
    else params[upper_case(parts[i].substr(0, eq))] = upper_case(parts[i].substr(eq + 1));
  }
  return upper_case(parts[0]);
}

inline std::vector<std::string> inp_fields(const std::string& line)
{
  std::vector<std::string> f;
  std::string cur;
  for(char c : line)
  {
    if(c == ',') { f.push_back(cur); cur.clear(); }
    else if(c != ' ' && c != '\t') cur += c;
  }
  if(!cur.empty()) f.push_back(cur);
  return f;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads the nodes and elements of an Abaqus / CalculiX `.inp` deck. Other keywords
 * and their data lines are skipped; element types not listed in this header are skipped and
 * counted in `number_of_ignored_elements`. `*INCLUDE` is refused (read the included file).
 * \throws Invalid_input naming the file, the line and the problem
 */
inline FE_model read_abaqus_inp(const std::string& path)
{
  const std::string text = internal::read_whole_file(path);
  internal::File_scanner in(path, text);
  FE_model m;
  m.format = "inp";
  struct Pending { Element_shape shape; long long id; std::size_t first; };
  std::vector<Pending> pending;
  std::vector<long long> pending_nodes;
  enum { SKIP, NODES, ELEMENTS } mode = SKIP;
  internal::Inp_type type{0, Element_shape::TRIANGLE};
  bool known_type = false;
  std::vector<std::string> carry; // an element's fields continued over lines
  std::map<std::string, std::string> params;
  std::size_t line_number = 0;
  bool any_keyword = false;
  auto fail = [&](const std::string& what) { in.fail("line " + std::to_string(line_number) + ": " + what); };
  auto to_integer = [&](const std::string& s, const char* what) -> long long {
    char* e = nullptr;
    const long long v = std::strtoll(s.c_str(), &e, 10);
    if(s.empty() || *e != '\0') fail(std::string("malformed ") + what + " '" + s.substr(0, 40) + "'");
    return v;
  };
  auto to_real = [&](const std::string& s) -> double {
    std::string t = s;
    std::replace(t.begin(), t.end(), 'D', 'E');
    std::replace(t.begin(), t.end(), 'd', 'e');
    char* e = nullptr;
    const double v = std::strtod(t.c_str(), &e);
    if(t.empty() || *e != '\0') fail("malformed coordinate '" + s.substr(0, 40) + "'");
    if(!std::isfinite(v)) fail("non-finite coordinate '" + s.substr(0, 40) + "'");
    return v;
  };
  while(!in.at_end())
  {
    const std::string line = in.line();
    ++line_number;
    std::size_t first = line.find_first_not_of(" \t");
    if(first == std::string::npos) continue;
    if(line.compare(first, 2, "**") == 0) continue;
    if(line[first] == '*')
    {
      if(!carry.empty()) fail("element " + carry[0] + " has too few nodes");
      any_keyword = true;
      const std::string keyword = internal::inp_keyword(line.substr(first), params);
      mode = SKIP;
      if(keyword == "NODE") mode = NODES;
      else if(keyword == "ELEMENT")
      {
        mode = ELEMENTS;
        const auto t = params.find("TYPE");
        if(t == params.end()) fail("*ELEMENT without TYPE");
        known_type = internal::inp_element_type(t->second, type);
      }
      else if(keyword == "INCLUDE") fail("*INCLUDE is not supported: read the included file, or merge it");
      continue;
    }
    if(!any_keyword) fail("data before the first keyword: not an Abaqus/CalculiX deck");
    if(mode == NODES)
    {
      const std::vector<std::string> f = internal::inp_fields(line);
      if(f.size() < 3) fail("a node line needs an id and coordinates");
      m.node_ids.push_back(to_integer(f[0], "node id"));
      m.nodes.push_back({to_real(f[1]), to_real(f[2]), f.size() > 3 ? to_real(f[3]) : 0.});
    }
    else if(mode == ELEMENTS)
    {
      if(!known_type)
      {
        // skip the element, following continuation lines (a line ending with a comma)
        if(line.find_last_not_of(" \t") != std::string::npos && line[line.find_last_not_of(" \t")] == ',') continue;
        ++m.number_of_ignored_elements;
        continue;
      }
      const std::vector<std::string> f = internal::inp_fields(line);
      carry.insert(carry.end(), f.begin(), f.end());
      if(carry.size() < type.nodes + 1) continue; // continued on the next line
      if(carry.size() > type.nodes + 1) fail("element " + carry[0] + " has too many nodes for its type");
      pending.push_back({type.shape, to_integer(carry[0], "element id"), pending_nodes.size()});
      for(std::size_t j = 0; j < corner_count(type.shape); ++j) pending_nodes.push_back(to_integer(carry[1 + j], "node id"));
      carry.clear();
    }
  }
  if(!carry.empty()) fail("element " + carry[0] + " has too few nodes (the file is truncated)");
  const internal::Node_lookup lookup(m.node_ids);
  if(lookup.duplicate() >= 0) in.fail("node " + std::to_string(lookup.duplicate()) + " is defined twice");
  std::vector<std::size_t> corners;
  for(const Pending& p : pending)
  {
    corners.clear();
    for(std::size_t j = 0; j < corner_count(p.shape); ++j)
    {
      const long long n = lookup.find(pending_nodes[p.first + j]);
      if(n < 0) in.fail("element " + std::to_string(p.id) + " uses node " + std::to_string(pending_nodes[p.first + j]) + ", which is not defined");
      corners.push_back(std::size_t(n));
    }
    m.add_element(p.shape, p.id, corners);
  }
  return m;
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes the patches of a surface as an `.inp` fragment. For each patch `id`:
 * `*NSET, NSET=PATCH_<id>` with its node ids, and either (faces of volume elements)
 * `*SURFACE, NAME=PATCH_<id>, TYPE=ELEMENT` with lines `element id, S<k>`, or (surface
 * elements) `*ELSET, ELSET=PATCH_<id>`. If `model` is not null, its nodes and elements are
 * written first (`*NODE`, `*ELEMENT` with TYPE S3, S4, C3D4, C3D6 or C3D8), so the file is a
 * complete mesh; otherwise it is meant to be `*INCLUDE`d in the deck it was read from.
 * \throws Invalid_input if `model` holds pyramids or polygons, which have no such type
 */
inline void write_abaqus_patches(std::ostream& out, const FE_model* model, const std::vector<long long>& node_ids,
                                 const std::vector<std::vector<std::size_t>>& faces, const std::vector<long long>& face_element_ids,
                                 const std::vector<std::int8_t>& face_local_face, const std::vector<long>& patch)
{
  out.precision(12); // CalculiX reads fields of at most 20 characters
  out << "** Surface_partitioning patches: *SURFACE / *ELSET and *NSET PATCH_<id>\n";
  if(model != nullptr)
  {
    out << "*NODE\n";
    for(std::size_t n = 0; n < model->nodes.size(); ++n)
      out << model->node_ids[n] << ", " << model->nodes[n][0] << ", " << model->nodes[n][1] << ", " << model->nodes[n][2] << '\n';
    const bool volume = model->number_of_volume_elements() > 0;
    for(Element_shape s : {Element_shape::TRIANGLE, Element_shape::QUADRILATERAL, Element_shape::TETRAHEDRON,
                           Element_shape::PRISM, Element_shape::HEXAHEDRON, Element_shape::PYRAMID, Element_shape::POLYGON})
    {
      if(is_volume(s) != volume) continue;
      bool header = false;
      for(std::size_t e = 0; e < model->number_of_elements(); ++e)
      {
        if(model->element_shapes[e] != s) continue;
        if(s == Element_shape::PYRAMID || s == Element_shape::POLYGON)
          throw Invalid_input("an .inp mesh cannot hold pyramids or polygons with more than 4 corners");
        if(!header)
        {
          const char* name = s == Element_shape::TRIANGLE ? "S3" : s == Element_shape::QUADRILATERAL ? "S4"
                           : s == Element_shape::TETRAHEDRON ? "C3D4" : s == Element_shape::PRISM ? "C3D6" : "C3D8";
          out << "*ELEMENT, TYPE=" << name << ", ELSET=EALL\n";
          header = true;
        }
        out << model->element_ids[e];
        for(std::size_t i = model->element_start[e]; i < model->element_start[e + 1]; ++i) out << ", " << model->node_ids[model->element_nodes[i]];
        out << '\n';
      }
    }
  }
  std::size_t np = 0;
  for(long l : patch) np = std::max<std::size_t>(np, std::size_t(l) + 1);
  std::vector<std::vector<std::size_t>> faces_of(np);
  for(std::size_t f = 0; f < faces.size(); ++f) faces_of[std::size_t(patch[f])].push_back(f);
  for(std::size_t p = 0; p < np; ++p)
  {
    std::set<long long> nodes;
    for(std::size_t f : faces_of[p])
      for(std::size_t v : faces[f]) nodes.insert(node_ids[v]);
    out << "*NSET, NSET=PATCH_" << p << '\n';
    std::size_t k = 0;
    for(long long n : nodes) out << n << (++k % 16 == 0 || k == nodes.size() ? "\n" : ", ");
    const bool volume_faces = !faces_of[p].empty() && face_local_face[faces_of[p][0]] >= 0;
    if(volume_faces)
    {
      out << "*SURFACE, NAME=PATCH_" << p << ", TYPE=ELEMENT\n";
      for(std::size_t f : faces_of[p]) out << face_element_ids[f] << ", S" << int(face_local_face[f]) + 1 << '\n';
    }
    else
    {
      out << "*ELSET, ELSET=PATCH_" << p << '\n';
      k = 0;
      for(std::size_t f : faces_of[p]) out << face_element_ids[f] << (++k % 16 == 0 || k == faces_of[p].size() ? "\n" : ", ");
    }
  }
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_ABAQUS_INP_H
