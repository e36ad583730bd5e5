// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gmsh .msh files: reading versions 4.1 (ASCII and binary) and 2.2 (ASCII), writing 4.1
// ASCII with one physical surface group "patch_<id>" per patch.
//
// Hand-written rather than through Gmsh's C++ API (libgmsh-dev): measured on Debian 12, the
// API adds 190 MB of packages (OpenCASCADE, ...) and a global, non-reentrant state, for a
// format whose mesh sections take a page to parse. The tests check our files with Gmsh itself.

#ifndef CGAL_SURFACE_PARTITIONING_IO_GMSH_MSH_H
#define CGAL_SURFACE_PARTITIONING_IO_GMSH_MSH_H

#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/internal/file_scanner.h>

#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Gmsh element types: number of nodes, and the first-order shape (corners come first).
struct Gmsh_type { int nodes; int dimension; Element_shape shape; };
inline bool gmsh_element_type(int type, Gmsh_type& t)
{
  typedef Element_shape S;
  switch(type)
  {
    case 15: t = {1, 0, S::POLYGON}; return true;       // point
    case 1: t = {2, 1, S::POLYGON}; return true;        // line
    case 8: t = {3, 1, S::POLYGON}; return true;        // line 3
    case 26: t = {4, 1, S::POLYGON}; return true;       // line 4
    case 2: t = {3, 2, S::TRIANGLE}; return true;
    case 9: t = {6, 2, S::TRIANGLE}; return true;
    case 20: t = {9, 2, S::TRIANGLE}; return true;
    case 21: t = {10, 2, S::TRIANGLE}; return true;
    case 3: t = {4, 2, S::QUADRILATERAL}; return true;
    case 16: t = {8, 2, S::QUADRILATERAL}; return true;
    case 10: t = {9, 2, S::QUADRILATERAL}; return true;
    case 4: t = {4, 3, S::TETRAHEDRON}; return true;
    case 11: t = {10, 3, S::TETRAHEDRON}; return true;
    case 29: t = {20, 3, S::TETRAHEDRON}; return true;
    case 5: t = {8, 3, S::HEXAHEDRON}; return true;
    case 17: t = {20, 3, S::HEXAHEDRON}; return true;
    case 12: t = {27, 3, S::HEXAHEDRON}; return true;
    case 6: t = {6, 3, S::PRISM}; return true;
    case 18: t = {15, 3, S::PRISM}; return true;
    case 13: t = {18, 3, S::PRISM}; return true;
    case 7: t = {5, 3, S::PYRAMID}; return true;
    case 19: t = {13, 3, S::PYRAMID}; return true;
    case 14: t = {14, 3, S::PYRAMID}; return true;
    default: return false;
  }
}

// Elements are read with node *ids*; they are resolved once all $Nodes sections are read.
struct Pending_elements
{
  std::vector<Element_shape> shapes;
  std::vector<long long> ids;
  std::vector<long long> node_ids; // corners, `corner_count(shape)` per element
};

inline void resolve_elements(const std::string& path, const Pending_elements& pe, FE_model& m)
{
  const Node_lookup lookup(m.node_ids);
  if(lookup.duplicate() >= 0) throw Invalid_input(path + ": node " + std::to_string(lookup.duplicate()) + " is defined twice");
  std::size_t k = 0;
  std::vector<std::size_t> corners;
  for(std::size_t e = 0; e < pe.shapes.size(); ++e)
  {
    corners.clear();
    for(std::size_t j = 0; j < corner_count(pe.shapes[e]); ++j, ++k)
    {
      const long long n = lookup.find(pe.node_ids[k]);
      if(n < 0)
        throw Invalid_input(path + ": element " + std::to_string(pe.ids[e]) + " uses node " + std::to_string(pe.node_ids[k]) +
                            ", which is not defined");
      corners.push_back(std::size_t(n));
    }
    m.add_element(pe.shapes[e], pe.ids[e], corners);
  }
}

inline void read_msh_22_ascii(File_scanner& in, FE_model& m, Pending_elements& pe)
{
  for(;;)
  {
    const std::string section = in.token();
    if(section.empty()) break;
    if(section == "$Nodes")
    {
      const std::size_t n = in.count("the node count");
      if(n > in.remaining() / 8 + 1) in.fail("declares " + std::to_string(n) + " nodes, more than the file can hold");
      for(std::size_t i = 0; i < n; ++i)
      {
        m.node_ids.push_back(in.integer("a node id"));
        m.nodes.push_back({in.real("a coordinate"), in.real("a coordinate"), in.real("a coordinate")});
      }
      if(in.token() != "$EndNodes") in.fail("$Nodes does not end with $EndNodes");
    }
    else if(section == "$Elements")
    {
      const std::size_t n = in.count("the element count");
      if(n > in.remaining() / 8 + 1) in.fail("declares " + std::to_string(n) + " elements, more than the file can hold");
      for(std::size_t i = 0; i < n; ++i)
      {
        const long long id = in.integer("an element id");
        const long long type = in.integer("an element type");
        const std::size_t tags = in.count("a tag count", 1000);
        for(std::size_t t = 0; t < tags; ++t) in.integer("a tag");
        Gmsh_type t;
        if(!gmsh_element_type(int(type), t)) in.fail("element " + std::to_string(id) + " has unknown type " + std::to_string(type));
        const std::size_t keep = t.dimension >= 2 ? corner_count(t.shape) : 0;
        for(int j = 0; j < t.nodes; ++j)
        {
          const long long node = in.integer("an element node");
          if(std::size_t(j) < keep) pe.node_ids.push_back(node);
        }
        if(keep) { pe.shapes.push_back(t.shape); pe.ids.push_back(id); }
        else ++m.number_of_ignored_elements;
      }
      if(in.token() != "$EndElements") in.fail("$Elements does not end with $EndElements");
    }
    else if(section.size() > 1 && section[0] == '$')
    {
      if(!in.skip_past("$End" + section.substr(1))) in.fail("section " + section + " is not closed");
    }
    else in.fail("unexpected '" + section.substr(0, 40) + "' between sections");
  }
}

inline void read_msh_41(const std::string& path, File_scanner& in, FE_model& m, Pending_elements& pe, bool binary, bool swap)
{
  // In binary files every count is a size_t (data-size 8) and every tag an int or size_t.
  auto count = [&](const char* what) -> std::size_t {
    if(!binary) return in.count(what);
    const std::uint64_t v = in.binary<std::uint64_t>(swap, what);
    if(v > (std::uint64_t(1) << 40)) in.fail(std::string(what) + " is too large");
    return std::size_t(v);
  };
  auto integer = [&](const char* what) -> long long {
    return binary ? (long long)in.binary<std::int32_t>(swap, what) : in.integer(what);
  };
  auto tag = [&](const char* what) -> long long {
    return binary ? (long long)in.binary<std::uint64_t>(swap, what) : in.integer(what);
  };
  auto real = [&](const char* what) -> double { return binary ? in.binary<double>(swap, what) : in.real(what); };
  auto end_of = [&](const char* name) {
    in.skip_spaces();
    if(in.token() != std::string("$End") + name) in.fail(std::string("$") + name + " does not end with $End" + name);
  };
  for(;;)
  {
    const std::string section = in.token();
    if(section.empty()) break;
    if(binary) in.bytes(1, "a section header"); // the newline after the section name
    if(section == "$Nodes")
    {
      const std::size_t blocks = count("the node block count"), n = count("the node count");
      count("the minimum node tag");
      count("the maximum node tag");
      if(n > in.remaining() / 8 + 1 || blocks > in.remaining() / 8 + 1) in.fail("declares " + std::to_string(n) + " nodes, more than the file can hold");
      for(std::size_t b = 0; b < blocks; ++b)
      {
        const long long dim = integer("an entity dimension");
        integer("an entity tag");
        const long long parametric = integer("the parametric flag");
        const std::size_t nb = count("a node block size");
        if(nb > in.remaining() / 8 + 1) in.fail("a node block declares more nodes than the file can hold");
        for(std::size_t i = 0; i < nb; ++i) m.node_ids.push_back(tag("a node tag"));
        const int extra = parametric ? int(std::max<long long>(0, std::min<long long>(dim, 3))) : 0;
        for(std::size_t i = 0; i < nb; ++i)
        {
          std::array<double, 3> x{real("a coordinate"), real("a coordinate"), real("a coordinate")};
          for(int j = 0; j < extra; ++j) real("a parametric coordinate");
          m.nodes.push_back(x);
        }
      }
      end_of("Nodes");
    }
    else if(section == "$Elements")
    {
      const std::size_t blocks = count("the element block count"), n = count("the element count");
      count("the minimum element tag");
      count("the maximum element tag");
      if(n > in.remaining() / 8 + 1 || blocks > in.remaining() / 8 + 1) in.fail("declares " + std::to_string(n) + " elements, more than the file can hold");
      for(std::size_t b = 0; b < blocks; ++b)
      {
        integer("an entity dimension");
        integer("an entity tag");
        const long long type = integer("an element type");
        const std::size_t nb = count("an element block size");
        Gmsh_type t;
        if(!gmsh_element_type(int(type), t)) in.fail("element type " + std::to_string(type) + " is not supported");
        if(nb > in.remaining() / 8 + 1) in.fail("an element block declares more elements than the file can hold");
        const std::size_t keep = t.dimension >= 2 ? corner_count(t.shape) : 0;
        for(std::size_t i = 0; i < nb; ++i)
        {
          const long long id = tag("an element tag");
          for(int j = 0; j < t.nodes; ++j)
          {
            const long long node = tag("an element node");
            if(std::size_t(j) < keep) pe.node_ids.push_back(node);
          }
          if(keep) { pe.shapes.push_back(t.shape); pe.ids.push_back(id); }
          else ++m.number_of_ignored_elements;
        }
      }
      end_of("Elements");
    }
    else if(section.size() > 1 && section[0] == '$')
    {
      // $Entities, $PhysicalNames, $NodeData, ...: not needed for the surface.
      if(!in.skip_past("$End" + section.substr(1))) in.fail("section " + section + " is not closed");
    }
    else in.fail("unexpected '" + section.substr(0, 40) + "' between sections");
  }
  (void)path;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads a Gmsh `.msh` file: version 4.1 ASCII or binary, or version 2.2 ASCII.
 * Elements of dimension 2 and 3 are kept, higher-order ones by their corner nodes;
 * points and lines are counted in `number_of_ignored_elements`.
 * \throws Invalid_input naming the file and the problem
 */
inline FE_model read_gmsh_msh(const std::string& path)
{
  const std::string text = internal::read_whole_file(path);
  internal::File_scanner in(path, text);
  FE_model m;
  m.format = "msh";
  if(in.token() != "$MeshFormat") in.fail("not a Gmsh file (missing $MeshFormat)");
  const std::string version = in.token();
  const long long file_type = in.integer("the file type");
  const long long data_size = in.integer("the data size");
  internal::Pending_elements pe;
  if(version == "2.2" || version == "2.1" || version == "2")
  {
    if(file_type != 0) in.fail("binary .msh version 2 is not supported (save as 4.1 or ASCII)");
    if(in.token() != "$EndMeshFormat") in.fail("malformed $MeshFormat");
    internal::read_msh_22_ascii(in, m, pe);
  }
  else if(version == "4.1")
  {
    bool swap = false;
    if(file_type == 1)
    {
      if(data_size != 8) in.fail("binary .msh with data size " + std::to_string(data_size) + " is not supported");
      in.skip_line();
      const std::int32_t one = in.binary<std::int32_t>(false, "the endianness mark");
      if(one != 1)
      {
        if(internal::File_scanner::byte_swapped(one) != 1) in.fail("malformed endianness mark");
        swap = true;
      }
    }
    else if(file_type != 0) in.fail("unknown file type " + std::to_string(file_type));
    if(in.token() != "$EndMeshFormat") in.fail("malformed $MeshFormat");
    internal::read_msh_41(path, in, m, pe, file_type == 1, swap);
  }
  else
    in.fail("Gmsh format version " + version + " is not supported (4.1 and 2.2 are)");
  internal::check_finite_nodes(path, m);
  internal::resolve_elements(path, pe, m);
  return m;
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes a surface as Gmsh 4.1 ASCII: one discrete surface entity and one physical
 * surface group named `patch_<id>` per patch (entity and group tags are `id + 1`), so that a
 * solver can put boundary conditions on patches by name. Node tags are `node_tags[i]` for
 * point `i`, element tags `element_tags[f]` for face `f`; both must be positive and unique.
 * Faces with more than 4 corners are split into triangles (fans).
 */
inline void write_gmsh_msh(std::ostream& out, const std::vector<std::array<double, 3>>& points,
                           const std::vector<long long>& node_tags,
                           const std::vector<std::vector<std::size_t>>& faces, const std::vector<long long>& element_tags,
                           const std::vector<long>& patch)
{
  std::size_t np = 0;
  for(long l : patch) np = std::max<std::size_t>(np, std::size_t(l) + 1);
  // per patch: its faces, as (type, tag, nodes)
  std::vector<std::vector<std::size_t>> faces_of(np);
  for(std::size_t f = 0; f < faces.size(); ++f) faces_of[std::size_t(patch[f])].push_back(f);
  std::vector<std::array<double, 6>> box(np, {1e300, 1e300, 1e300, -1e300, -1e300, -1e300});
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(std::size_t v : faces[f])
      for(int d = 0; d < 3; ++d)
      {
        box[std::size_t(patch[f])][d] = std::min(box[std::size_t(patch[f])][d], points[v][d]);
        box[std::size_t(patch[f])][d + 3] = std::max(box[std::size_t(patch[f])][d + 3], points[v][d]);
      }
  long long max_node = 0, max_element = 0;
  for(long long t : node_tags) max_node = std::max(max_node, t);
  for(long long t : element_tags) max_element = std::max(max_element, t);
  std::size_t number_of_elements = 0;
  for(const auto& f : faces) number_of_elements += f.size() <= 4 ? 1 : f.size() - 2;

  out.precision(17);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << np << "\n";
  for(std::size_t p = 0; p < np; ++p) out << "2 " << p + 1 << " \"patch_" << p << "\"\n";
  out << "$EndPhysicalNames\n";
  out << "$Entities\n0 0 " << np << " 0\n";
  for(std::size_t p = 0; p < np; ++p)
  {
    out << p + 1;
    for(double b : box[p]) out << ' ' << (faces_of[p].empty() ? 0. : b);
    out << " 1 " << p + 1 << " 0\n";
  }
  out << "$EndEntities\n";
  // Every node in the first surface's block: Gmsh classifies a node on one entity only.
  out << "$Nodes\n1 " << points.size() << ' ' << (points.empty() ? 0 : 1) << ' ' << max_node << "\n";
  out << "2 1 0 " << points.size() << "\n";
  for(long long t : node_tags) out << t << '\n';
  for(const auto& x : points) out << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
  out << "$EndNodes\n";
  out << "$Elements\n";
  std::size_t blocks = 0;
  for(std::size_t p = 0; p < np; ++p)
    for(int k : {3, 4})
      blocks += std::any_of(faces_of[p].begin(), faces_of[p].end(), [&](std::size_t f) {
        return (k == 3) == (faces[f].size() != 4);
      });
  const long long split_triangles = (long long)(number_of_elements - faces.size());
  out << blocks << ' ' << number_of_elements << ' ' << (number_of_elements ? 1 : 0) << ' ' << max_element + split_triangles << "\n";
  long long extra_tag = max_element; // tags for the triangles of split polygons
  for(std::size_t p = 0; p < np; ++p)
    for(int k : {3, 4})
    {
      std::size_t n = 0;
      for(std::size_t f : faces_of[p])
        if((k == 3) == (faces[f].size() != 4)) n += faces[f].size() == 4 ? 1 : faces[f].size() - 2;
      if(n == 0) continue;
      out << "2 " << p + 1 << ' ' << (k == 3 ? 2 : 3) << ' ' << n << "\n";
      for(std::size_t f : faces_of[p])
      {
        const auto& q = faces[f];
        if((k == 3) != (q.size() != 4)) continue;
        if(q.size() <= 4)
        {
          out << element_tags[f];
          for(std::size_t v : q) out << ' ' << node_tags[v];
          out << '\n';
        }
        else
          for(std::size_t j = 1; j + 1 < q.size(); ++j)
            out << (j == 1 ? element_tags[f] : ++extra_tag) << ' ' << node_tags[q[0]] << ' ' << node_tags[q[j]] << ' '
                << node_tags[q[j + 1]] << '\n';
      }
    }
  out << "$EndElements\n";
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_GMSH_MSH_H
