// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// LS-DYNA keyword files (`.k`, `.key`, `.dyn`): reading *NODE, *ELEMENT_SHELL and
// *ELEMENT_SOLID (fixed columns or comma-separated), *PART, *INCLUDE and *END, and writing a
// shell model with one *PART per patch, or a solid model with one *SET_SEGMENT per patch.

#ifndef CGAL_SURFACE_PARTITIONING_IO_LSDYNA_K_H
#define CGAL_SURFACE_PARTITIONING_IO_LSDYNA_K_H

#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/internal/file_scanner.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

inline std::string_view trimmed_field(std::string_view s)
{
  while(!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while(!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The fields of a data line, as views into it: comma-separated when it has a comma, else
// fixed columns of the given widths (the last width repeats).
inline void keyword_fields(std::string_view line, const std::vector<std::size_t>& widths, std::vector<std::string_view>& f)
{
  f.clear();
  if(line.find(',') != std::string_view::npos)
  {
    for(std::size_t from = 0;;)
    {
      const std::size_t comma = line.find(',', from);
      f.push_back(trimmed_field(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
      if(comma == std::string_view::npos) return;
      from = comma + 1;
    }
  }
  for(std::size_t k = 0, at = 0; at < line.size(); ++k)
  {
    const std::size_t w = widths[(std::min)(k, widths.size() - 1)];
    f.push_back(trimmed_field(line.substr(at, w)));
    at += w;
  }
}

// Reads a keyword file and the files it *INCLUDEs (relative to it), calling
// `on_line(keyword, block, line, file, line_number)` for every data line of every keyword
// (`line` views the mapped file); `block` counts the keyword lines read so far, so that two
// blocks of one keyword differ.
template <typename On_line>
void read_keyword_lines(const std::string& path, On_line&& on_line, bool& ended, std::size_t& block, int depth = 0,
                        const std::string& included_from = std::string())
{
  if(depth > 16) throw Invalid_input(path + ": *INCLUDE nested more than 16 deep (a loop?)");
  if(depth > 0) check_included_file(path, included_from);
  const File_bytes bytes(path); // mapped: no copy of the file
  const std::string_view all(bytes.data(), bytes.size());
  std::string keyword;
  std::size_t line_number = 0;
  for(std::size_t at = 0; at < all.size() && !ended;)
  {
    std::size_t end = all.find('\n', at);
    if(end == std::string_view::npos) end = all.size();
    std::string_view line = all.substr(at, end - at);
    at = end + 1;
    ++line_number;
    while(!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    if(line.empty() || line[0] == '$') continue;
    if(line[0] == '*')
    {
      const std::size_t stop = line.find_first_of(" \t,", 1);
      keyword = upper_case(std::string(line.substr(1, stop == std::string_view::npos ? std::string_view::npos : stop - 1)));
      if(keyword == "END") { ended = depth == 0; return; } // an included file's *END ends that file
      ++block;
      continue;
    }
    if(keyword == "INCLUDE")
    {
      const std::string name(trimmed_field(line));
      if(name.empty()) continue;
      const std::size_t slash = path.find_last_of('/');
      // one file per line; the included file's keywords end with it
      read_keyword_lines(name[0] == '/' || slash == std::string::npos ? name : path.substr(0, slash + 1) + name, on_line,
                         ended, block, depth + 1, path + ": line " + std::to_string(line_number));
      ++block;
      continue;
    }
    on_line(keyword, block, line, path, line_number);
  }
}

// The model of a keyword file, one data line at a time (read_keyword_lines' `on_line`),
// one method per keyword.
class Keyword_model_reader
{
public:
  void operator()(const std::string& keyword, std::size_t block, std::string_view line, const std::string& file,
                  std::size_t number)
  {
    m_keyword = &keyword;
    m_file = &file;
    m_number = number;
    if(keyword.empty()) fail("data before the first keyword: not an LS-DYNA keyword file");
    if(block != m_block) // the first data line of a keyword
    {
      m_block = block;
      m_lines_in_keyword = 0;
      m_extra_lines_left = 0;
      m_solid_waits_for_nodes = false;
    }
    ++m_lines_in_keyword;
    if(keyword == "NODE") node(line);
    else if(keyword == "PART") part(line);
    else if(keyword.compare(0, 13, "ELEMENT_SHELL") == 0) shell(line, keyword.substr(13));
    else if(keyword == "ELEMENT_SOLID") solid(line);
    else if(keyword.compare(0, 8, "ELEMENT_") == 0)
    {
      ++model.number_of_ignored_elements; // one per data line: an estimate for multi-line elements
      m_ignored_types.insert(keyword);
    }
  }

  // the model, once every line is read
  FE_model finish(const std::string& path)
  {
    if(model.node_ids.empty() && m_elements.empty())
      throw Invalid_input(path + ": no *NODE and no element: not an LS-DYNA keyword file");
    model.ignored_element_types.assign(m_ignored_types.begin(), m_ignored_types.end());
    m_elements.add_to(model, path, "node");
    return std::move(model);
  }

  FE_model model;

private:
  [[noreturn]] void fail(const std::string& what) const
  {
    throw Invalid_input(*m_file + ": line " + std::to_string(m_number) + ": *" + *m_keyword + ": " + what);
  }
  long long integer(std::string_view s, const char* what) const
  {
    long long v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if(s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail(std::string("malformed or missing ") + what + " '" + std::string(s.substr(0, 20)) + "'");
    return v;
  }
  static const std::vector<std::size_t>& element_widths()
  {
    static const std::vector<std::size_t> widths{8};
    return widths;
  }
  long long node_or_zero(std::size_t k) const { return k < m_f.size() && !m_f[k].empty() ? integer(m_f[k], "node id") : 0; }

  // nid (8 columns), x, y, z (16 each)
  void node(std::string_view line)
  {
    static const std::vector<std::size_t> widths{8, 16, 16, 16, 8, 8};
    keyword_fields(line, widths, m_f);
    const long long id = integer(m_f.empty() ? std::string_view() : m_f[0], "node id");
    std::array<double, 3> x{0., 0., 0.};
    for(std::size_t k = 0; k < 3; ++k)
    {
      if(k + 1 >= m_f.size() || m_f[k + 1].empty()) continue; // a blank coordinate is 0
      std::string_view s = m_f[k + 1];
      if(s[0] == '+') s.remove_prefix(1);
      const auto r = std::from_chars(s.data(), s.data() + s.size(), x[k]);
      if(s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
        fail("node " + std::to_string(id) + ": malformed coordinate '" + std::string(m_f[k + 1].substr(0, 20)) + "'");
      if(!std::isfinite(x[k])) fail("node " + std::to_string(id) + ": non-finite coordinate '" + std::string(m_f[k + 1]) + "'");
    }
    model.node_ids.push_back(id);
    model.nodes.push_back(x);
  }

  // the title line comes first, then pid, secid, mid, ... (10 columns each)
  void part(std::string_view line)
  {
    if(m_lines_in_keyword % 2 == 1)
    {
      m_title = std::string(trimmed_field(line));
      return;
    }
    static const std::vector<std::size_t> widths{10};
    keyword_fields(line, widths, m_f);
    model.group_names[integer(m_f.empty() ? std::string_view() : m_f[0], "part id")] = m_title;
  }

  // eid pid n1 n2 n3 n4 (8 columns each); the options THICKNESS, BETA and MCID add one line
  void shell(std::string_view line, const std::string& option)
  {
    const std::size_t extra = option.empty() ? 0 : (option == "_THICKNESS" || option == "_BETA" || option == "_MCID") ? 1 : 99;
    if(extra == 99) fail("the option " + option.substr(1) + " is not supported (read as *ELEMENT_SHELL without it)");
    if(m_extra_lines_left > 0) { --m_extra_lines_left; return; }
    m_extra_lines_left = extra;
    keyword_fields(line, element_widths(), m_f);
    if(m_f.size() < 5) fail("a shell needs an id, a part and at least 3 nodes");
    const long long id = integer(m_f[0], "element id"), part = integer(m_f[1], "part id");
    const long long n[4] = {integer(m_f[2], "node id"), integer(m_f[3], "node id"), integer(m_f[4], "node id"), node_or_zero(5)};
    const bool triangle = n[3] == 0 || n[3] == n[2];
    m_elements.add(triangle ? Element_shape::TRIANGLE : Element_shape::QUADRILATERAL, id, n);
    model.element_groups.push_back(part);
  }

  // eid pid n1 ... n8 (8 columns each), or eid pid on a line of their own and the nodes on
  // the next one
  void solid(std::string_view line)
  {
    keyword_fields(line, element_widths(), m_f);
    std::vector<long long> n;
    long long id = 0, part = 0;
    std::size_t nonempty = 0;
    for(std::string_view s : m_f) nonempty += !s.empty();
    if(m_solid_waits_for_nodes)
    {
      id = m_waiting_id;
      part = m_waiting_part;
      m_solid_waits_for_nodes = false;
      for(std::size_t k = 0; k < m_f.size() && k < 8; ++k) n.push_back(node_or_zero(k));
    }
    else
    {
      if(m_f.size() < 2) fail("a solid needs an id and a part");
      id = integer(m_f[0], "element id");
      part = integer(m_f[1], "part id");
      if(nonempty == 2) // the two-line form: the nodes follow
      {
        m_solid_waits_for_nodes = true;
        m_waiting_id = id;
        m_waiting_part = part;
        return;
      }
      for(std::size_t k = 2; k < m_f.size() && k < 10; ++k) n.push_back(node_or_zero(k));
    }
    while(!n.empty() && n.back() == 0) n.pop_back();
    for(long long v : n)
      if(v == 0) fail("solid " + std::to_string(id) + " has a blank node among its nodes");
    if(n.size() < 4) fail("solid " + std::to_string(id) + " has fewer than 4 nodes");
    n.resize(8, n.back()); // n1 n2 n3 n4 given alone: a tetrahedron
    Element_shape shape = Element_shape::HEXAHEDRON;
    const std::vector<long long> corners = solid_corners(id, n, shape);
    m_elements.add(shape, id, corners.data());
    model.element_groups.push_back(part);
  }

  // The shape and corners that LS-DYNA means by the 8 nodes of a solid with repeated nodes.
  std::vector<long long> solid_corners(long long id, const std::vector<long long>& n, Element_shape& shape) const
  {
    std::vector<long long> distinct = n;
    std::sort(distinct.begin(), distinct.end());
    const std::size_t k = std::size_t(std::unique(distinct.begin(), distinct.end()) - distinct.begin());
    // the bottom face n1-n4 without its repeated nodes, and whether the top is one point
    std::vector<long long> bottom;
    for(std::size_t i = 0; i < 4; ++i)
      if(bottom.empty() || n[i] != bottom.back()) bottom.push_back(n[i]);
    if(bottom.size() > 1 && bottom.back() == bottom.front()) bottom.pop_back();
    const bool top_is_point = n[4] == n[5] && n[5] == n[6] && n[6] == n[7];
    shape = Element_shape::HEXAHEDRON;
    std::vector<long long> corners;
    if(k == 8) corners = n;
    else if(top_is_point && k == 4 && bottom.size() == 4 && n[4] == n[3])
    {
      shape = Element_shape::TETRAHEDRON; // n1 n2 n3 n4 n4 n4 n4 n4
      corners.assign(n.begin(), n.begin() + 4);
    }
    else if(top_is_point && k == 4 && bottom.size() == 3)
    {
      shape = Element_shape::TETRAHEDRON; // n1 n2 n3 n3 n4 n4 n4 n4
      corners = {bottom[0], bottom[1], bottom[2], n[4]};
    }
    else if(top_is_point && k == 5 && bottom.size() == 4)
    {
      shape = Element_shape::PYRAMID;
      corners.assign(n.begin(), n.begin() + 5);
    }
    else if(k == 6 && n[5] == n[4] && n[7] == n[6] && bottom.size() == 4)
    {
      shape = Element_shape::PRISM; // triangles n1 n2 n5 and n4 n3 n7
      corners = {n[0], n[1], n[4], n[3], n[2], n[6]};
    }
    else
      fail("solid " + std::to_string(id) + " repeats nodes in a way that is no tetrahedron, pyramid or prism");
    return corners;
  }

  const std::string* m_keyword = nullptr;
  const std::string* m_file = nullptr;
  std::size_t m_number = 0, m_block = 0, m_lines_in_keyword = 0, m_extra_lines_left = 0;
  std::vector<std::string_view> m_f;
  std::string m_title;
  bool m_solid_waits_for_nodes = false;
  long long m_waiting_id = 0, m_waiting_part = 0;
  std::set<std::string> m_ignored_types;
  Elements_by_node_id m_elements;
};

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads the nodes and elements of an LS-DYNA keyword file: `*NODE` (id in 8 columns,
 * coordinates in 16), `*ELEMENT_SHELL` and `*ELEMENT_SOLID` (fields of 8 columns; the solid's
 * nodes may be on a second line after `eid, pid`), the options `_THICKNESS`, `_BETA` and
 * `_MCID` of shells (their extra line is skipped), comma-separated lines, `*PART` (title
 * line, then `pid`), `*INCLUDE` (relative to the including file) and `*END`. A shell whose
 * third and fourth nodes are equal (or whose fourth is blank or 0) is a triangle; a solid
 * with repeated nodes is the tetrahedron (`n1 n2 n3 n4 n4 n4 n4 n4`, or `n1 n2 n3 n3 n4 n4 n4
 * n4`), pyramid (`n5` to `n8` equal) or prism (`n5 = n6`, `n7 = n8`) that LS-DYNA means by it. Other `*ELEMENT_` keywords
 * (beams, discrete, masses, ...) are skipped, counted in `number_of_ignored_elements` and named
 * in `ignored_element_types`. The elements' part ids are kept in `element_groups`.
 * \throws Invalid_input naming the file, the line and the problem: a malformed number, an
 * element with too few nodes, a degenerate solid of another kind, an id given twice, an
 * element on an undefined node, a missing `*INCLUDE`d file, an unsupported element option
 */
inline FE_model read_lsdyna_k(const std::string& path)
{
  internal::Keyword_model_reader reader;
  reader.model.format = "k";
  bool ended = false;
  std::size_t block = 0;
  internal::read_keyword_lines(path, reader, ended, block);
  return reader.finish(path);
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes a partitioned mesh as an LS-DYNA keyword file, ids kept: `*NODE` and the
 * elements. For a shell model, every shell's part is `patch + 1`, with one `*PART` per patch
 * (title `patch_<id>`; section and material 1) and one `*SET_SHELL_LIST` per original part
 * (`element_groups`; set id = part id) that keeps the original parts. For a solid model, the
 * solids keep their parts, and each patch is a `*SET_SEGMENT` of id `patch + 1` whose
 * segments are the patch's faces (a triangle repeats its third node).
 * \throws Invalid_input for polygons of more than 4 corners
 */
inline void write_lsdyna_patches(std::ostream& out, const FE_model& model, bool solid_model,
                                 const std::vector<std::vector<long long>>& face_nodes, const std::vector<long>& patch)
{
  auto field = [](const std::string& s, std::size_t width) {
    if(s.size() > width) throw Invalid_input("LS-DYNA: the field '" + s + "' is wider than " + std::to_string(width) + " columns");
    return std::string(width - s.size(), ' ') + s;
  };
  auto real = [](double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", x);
    return std::string(buffer);
  };
  std::size_t patches = 0;
  for(long l : patch) patches = (std::max)(patches, std::size_t(l) + 1);
  out << "*KEYWORD\n$ Surface_partitioning: "
      << (solid_model ? "one *SET_SEGMENT per patch, id = patch + 1" : "one *PART per patch, id = patch + 1") << "\n";
  out << "*NODE\n";
  for(std::size_t n = 0; n < model.nodes.size(); ++n)
    out << field(std::to_string(model.node_ids[n]), 8) << field(real(model.nodes[n][0]), 16)
        << field(real(model.nodes[n][1]), 16) << field(real(model.nodes[n][2]), 16) << "\n";
  auto group_of = [&](std::size_t e) { return model.element_groups.empty() ? 1 : model.element_groups[e]; };
  if(solid_model)
  {
    out << "*ELEMENT_SOLID\n";
    for(std::size_t e = 0; e < model.number_of_elements(); ++e)
    {
      if(!is_volume(model.element_shapes[e])) continue;
      std::vector<long long> n;
      for(std::size_t i = model.element_start[e]; i < model.element_start[e + 1]; ++i) n.push_back(model.node_ids[model.element_nodes[i]]);
      switch(model.element_shapes[e])
      {
        case Element_shape::TETRAHEDRON: n.resize(8, n[3]); break;
        case Element_shape::PYRAMID: n.resize(8, n[4]); break;
        case Element_shape::PRISM: n = {n[0], n[1], n[4], n[3], n[2], n[2], n[5], n[5]}; break;
        default: break;
      }
      out << field(std::to_string(model.element_ids[e]), 8) << field(std::to_string(group_of(e)), 8);
      for(long long v : n) out << field(std::to_string(v), 8);
      out << "\n";
    }
    for(std::size_t p = 0; p < patches; ++p)
    {
      out << "*SET_SEGMENT\n" << field(std::to_string(p + 1), 10) << "\n";
      for(std::size_t f = 0; f < face_nodes.size(); ++f)
      {
        if(std::size_t(patch[f]) != p) continue;
        const std::vector<long long>& n = face_nodes[f];
        if(n.size() > 4) throw Invalid_input("an LS-DYNA segment cannot have more than 4 nodes");
        for(std::size_t i = 0; i < 4; ++i) out << field(std::to_string(n[(std::min)(i, n.size() - 1)]), 10);
        out << "\n";
      }
    }
  }
  else
  {
    out << "*ELEMENT_SHELL\n";
    std::map<long long, std::vector<long long>> elements_of_part;
    for(std::size_t e = 0; e < model.number_of_elements(); ++e)
    {
      const std::size_t corners = model.element_start[e + 1] - model.element_start[e];
      if(corners > 4) throw Invalid_input("an LS-DYNA shell cannot have more than 4 nodes");
      out << field(std::to_string(model.element_ids[e]), 8) << field(std::to_string(patch[e] + 1), 8);
      for(std::size_t i = 0; i < 4; ++i)
        out << field(std::to_string(model.node_ids[model.element_nodes[model.element_start[e] + (std::min)(i, corners - 1)]]), 8);
      out << "\n";
      elements_of_part[group_of(e)].push_back(model.element_ids[e]);
    }
    for(std::size_t p = 0; p < patches; ++p)
      out << "*PART\npatch_" << p << "\n" << field(std::to_string(p + 1), 10) << field("1", 10) << field("1", 10) << "\n";
    for(const auto& part : elements_of_part)
    {
      const auto name = model.group_names.find(part.first);
      out << "$ the elements of the original part " << part.first
          << (name == model.group_names.end() ? std::string() : " (" + name->second + ")") << "\n*SET_SHELL_LIST\n" << field(std::to_string(part.first), 10) << "\n";
      for(std::size_t i = 0; i < part.second.size(); ++i)
        out << field(std::to_string(part.second[i]), 10) << (i % 8 == 7 || i + 1 == part.second.size() ? "\n" : "");
    }
  }
  out << "*END\n";
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_LSDYNA_K_H
