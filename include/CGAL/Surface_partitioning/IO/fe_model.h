// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Finite element models as read from Gmsh, VTK and Abaqus files, and the preprocessing step
// of the paper's introduction: "In the case of polyhedral meshes, a polygonal surface mesh
// needs to be extracted". The boundary of the volume elements is the set of element faces
// used by exactly one element, oriented outward; each surface face remembers its element
// and local face, so that patches can be reported in the model's own numbering.

#ifndef CGAL_SURFACE_PARTITIONING_IO_FE_MODEL_H
#define CGAL_SURFACE_PARTITIONING_IO_FE_MODEL_H

#include <CGAL/Surface_partitioning/errors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief the first-order shapes of finite elements (higher-order elements keep their corners).
 */
enum class Element_shape : std::uint8_t
{
  TRIANGLE, QUADRILATERAL, POLYGON, ///< surface elements
  TETRAHEDRON, HEXAHEDRON, PRISM, PYRAMID ///< volume elements
};

/// whether `s` is a volume element
inline bool is_volume(Element_shape s) { return s >= Element_shape::TETRAHEDRON; }

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief the faces of a volume element as corner positions, in Abaqus/CalculiX face order
 * (face `i` is Abaqus face `S(i+1)`). Corners follow the node order shared by Gmsh, VTK and
 * Abaqus: tetrahedron 0-3; hexahedron bottom 0-3, top 4-7; prism triangles 0-2 and 3-5;
 * pyramid base 0-3, apex 4. The cyclic order of each face is valid; its orientation is fixed
 * geometrically by `extract_boundary_surface()`.
 */
inline const std::vector<std::vector<int>>& element_faces(Element_shape s)
{
  static const std::vector<std::vector<int>> none;
  static const std::vector<std::vector<int>> tet{{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  static const std::vector<std::vector<int>> hex{{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
  static const std::vector<std::vector<int>> prism{{0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}};
  static const std::vector<std::vector<int>> pyramid{{0, 1, 2, 3}, {0, 4, 1}, {1, 4, 2}, {2, 4, 3}, {3, 4, 0}};
  switch(s)
  {
    case Element_shape::TETRAHEDRON: return tet;
    case Element_shape::HEXAHEDRON: return hex;
    case Element_shape::PRISM: return prism;
    case Element_shape::PYRAMID: return pyramid;
    default: return none;
  }
}

/// number of corner nodes of a shape (0 for `POLYGON`, whose size varies)
inline std::size_t corner_count(Element_shape s)
{
  switch(s)
  {
    case Element_shape::TRIANGLE: return 3;
    case Element_shape::QUADRILATERAL: return 4;
    case Element_shape::TETRAHEDRON: return 4;
    case Element_shape::HEXAHEDRON: return 8;
    case Element_shape::PRISM: return 6;
    case Element_shape::PYRAMID: return 5;
    default: return 0;
  }
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief a finite element model: nodes with their ids, and elements (corner nodes only)
 * with their ids, in file order. Elements of dimension 0 or 1 are not kept.
 */
struct FE_model
{
  std::string format;                            ///< "msh", "vtk", "vtu", "inp", "bdf" or "k"
  std::vector<std::array<double, 3>> nodes;      ///< node coordinates
  std::vector<long long> node_ids;               ///< the file's id of each node
  std::vector<Element_shape> element_shapes;     ///< shape of each element
  std::vector<long long> element_ids;            ///< the file's id of each element
  std::vector<std::size_t> element_start{0};     ///< element `e` has corners `element_nodes[element_start[e] .. element_start[e+1])`
  std::vector<std::size_t> element_nodes;        ///< node indices (into `nodes`)
  std::size_t number_of_ignored_elements = 0;    ///< points, lines and unsupported types that were skipped
  std::vector<std::string> ignored_element_types; ///< the names of the element types skipped (Nastran, LS-DYNA), sorted
  /// the property id (Nastran PID) or part (LS-DYNA PID) of each element; empty for formats without them
  std::vector<long long> element_groups;
  std::map<long long, std::string> group_names;  ///< the title of each LS-DYNA part read

  /// the number of elements kept
  std::size_t number_of_elements() const { return element_shapes.size(); }
  /// the number of volume elements
  std::size_t number_of_volume_elements() const
  {
    return std::size_t(std::count_if(element_shapes.begin(), element_shapes.end(), [](Element_shape s) { return is_volume(s); }));
  }
  /// appends an element with its id and corner node indices
  void add_element(Element_shape s, long long id, const std::vector<std::size_t>& corners)
  {
    element_shapes.push_back(s);
    element_ids.push_back(id);
    element_nodes.insert(element_nodes.end(), corners.begin(), corners.end());
    element_start.push_back(element_nodes.size());
  }
};

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief the polygonal surface of an `FE_model`, with the way back to the model.
 */
struct FE_surface
{
  std::vector<std::array<double, 3>> points;        ///< the nodes the surface uses, in node order
  std::vector<std::size_t> point_node;              ///< the model node of each point
  std::vector<std::vector<std::size_t>> polygons;   ///< faces (indices into `points`), outward for volumes
  std::vector<std::size_t> face_element;            ///< the model element of each face
  std::vector<std::int8_t> face_local_face;         ///< face of that element, from 0 (Abaqus order); -1 for a surface element
  bool from_volume = false;                         ///< true if the faces bound volume elements
  std::size_t number_of_ignored_surface_elements = 0; ///< surface elements skipped because volume elements exist
  std::size_t number_of_non_conforming_faces = 0;   ///< element faces shared by more than two elements
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Node ids -> node indices: a dense table when the ids are compact (the usual case), a hash otherwise.
class Node_lookup
{
public:
  explicit Node_lookup(const std::vector<long long>& ids)
  {
    long long lo = 0, hi = -1;
    if(!ids.empty())
    {
      lo = *std::min_element(ids.begin(), ids.end());
      hi = *std::max_element(ids.begin(), ids.end());
    }
    m_dense = !ids.empty() && lo >= 0 && std::uint64_t(hi) <= 4 * std::uint64_t(ids.size()) + 1024;
    if(m_dense)
    {
      m_table.assign(std::size_t(hi) + 1, -1);
      for(std::size_t i = 0; i < ids.size(); ++i)
      {
        if(m_table[std::size_t(ids[i])] >= 0) m_duplicate = ids[i];
        m_table[std::size_t(ids[i])] = (long long)i;
      }
    }
    else
    {
      m_hash.reserve(ids.size());
      for(std::size_t i = 0; i < ids.size(); ++i)
        if(!m_hash.emplace(ids[i], i).second) m_duplicate = ids[i];
    }
  }
  /// -1 if `id` is not a node
  long long find(long long id) const
  {
    if(m_dense) return (id >= 0 && std::size_t(id) < m_table.size()) ? m_table[std::size_t(id)] : -1;
    const auto it = m_hash.find(id);
    return it == m_hash.end() ? -1 : (long long)it->second;
  }
  /// a node id given twice, or -1
  long long duplicate() const { return m_duplicate; }

private:
  bool m_dense = false;
  long long m_duplicate = -1;
  std::vector<long long> m_table;
  std::unordered_map<long long, std::size_t> m_hash;
};

// Elements given by node ids, kept until every node is read (Nastran and LS-DYNA may list
// elements before nodes), then added to the model with their ids checked.
class Elements_by_node_id
{
public:
  void add(Element_shape shape, long long id, const long long* nodes)
  {
    m_elements.push_back({shape, id, m_nodes.size()});
    m_nodes.insert(m_nodes.end(), nodes, nodes + corner_count(shape));
  }
  bool empty() const { return m_elements.empty(); }
  // Adds the elements to `m`, whose nodes are all read; `node` names a node in messages
  // ("grid", "node"). A node or element id given twice, or an undefined node, is an error.
  void add_to(FE_model& m, const std::string& path, const std::string& node) const
  {
    const Node_lookup lookup(m.node_ids);
    if(lookup.duplicate() >= 0) throw Invalid_input(path + ": " + node + " " + std::to_string(lookup.duplicate()) + " is defined twice");
    std::vector<long long> ids;
    for(const Element& e : m_elements) ids.push_back(e.id);
    std::sort(ids.begin(), ids.end());
    const auto twice = std::adjacent_find(ids.begin(), ids.end());
    if(twice != ids.end()) throw Invalid_input(path + ": element " + std::to_string(*twice) + " is defined twice");
    std::vector<std::size_t> corners;
    for(const Element& e : m_elements)
    {
      corners.clear();
      for(std::size_t j = 0; j < corner_count(e.shape); ++j)
      {
        const long long n = lookup.find(m_nodes[e.first + j]);
        if(n < 0)
          throw Invalid_input(path + ": element " + std::to_string(e.id) + " uses " + node + " " +
                              std::to_string(m_nodes[e.first + j]) + ", which is not defined");
        corners.push_back(std::size_t(n));
      }
      m.add_element(e.shape, e.id, corners);
    }
  }

private:
  struct Element { Element_shape shape; long long id; std::size_t first; };
  std::vector<Element> m_elements;
  std::vector<long long> m_nodes;
};

// Readers call this once all nodes are read: a non-finite coordinate is an error naming the node.
inline void check_finite_nodes(const std::string& path, const FE_model& m)
{
  for(std::size_t n = 0; n < m.nodes.size(); ++n)
    for(double x : m.nodes[n])
      if(!std::isfinite(x))
        throw Invalid_input(path + ": node " + std::to_string(m.node_ids[n]) + " has a non-finite coordinate");
}

inline std::array<double, 3> newell_normal(const std::vector<std::array<double, 3>>& pts, const std::vector<std::size_t>& poly)
{
  std::array<double, 3> n{0., 0., 0.};
  for(std::size_t i = 0; i < poly.size(); ++i)
  {
    const auto& a = pts[poly[i]];
    const auto& b = pts[poly[(i + 1) % poly.size()]];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief extracts the polygonal surface of a model. If it has volume elements, the surface
 * is their boundary: the element faces used by exactly one volume element (matched by their
 * corner nodes), each oriented so that its normal points away from its element's centroid;
 * surface elements are then ignored (counted). Otherwise the surface elements are the surface.
 * Faces are listed by element, then by local face; points are the used nodes in node order.
 * \throws Invalid_input if the model has no element of dimension 2 or 3
 */
inline FE_surface extract_boundary_surface(const FE_model& model, const std::string& name = "the model")
{
  FE_surface s;
  const std::size_t ne = model.number_of_elements();
  s.from_volume = model.number_of_volume_elements() > 0;
  std::vector<std::pair<std::size_t, std::int8_t>> faces; // (element, local face)
  if(s.from_volume)
  {
    // Key each element face by its sorted corners (a triangle's 4th slot is SIZE_MAX).
    struct Keyed_face { std::array<std::size_t, 4> key; std::size_t element; std::int8_t local; };
    std::vector<Keyed_face> all;
    for(std::size_t e = 0; e < ne; ++e)
    {
      if(!is_volume(model.element_shapes[e])) { ++s.number_of_ignored_surface_elements; continue; }
      const std::size_t* c = model.element_nodes.data() + model.element_start[e];
      const auto& lf = element_faces(model.element_shapes[e]);
      for(std::size_t i = 0; i < lf.size(); ++i)
      {
        Keyed_face k{{SIZE_MAX, SIZE_MAX, SIZE_MAX, SIZE_MAX}, e, std::int8_t(i)};
        for(std::size_t j = 0; j < lf[i].size(); ++j) k.key[j] = c[lf[i][j]];
        std::sort(k.key.begin(), k.key.end());
        all.push_back(k);
      }
    }
    std::sort(all.begin(), all.end(), [](const Keyed_face& a, const Keyed_face& b) {
      return a.key != b.key ? a.key < b.key : (a.element != b.element ? a.element < b.element : a.local < b.local);
    });
    for(std::size_t i = 0; i < all.size();)
    {
      std::size_t j = i + 1;
      while(j < all.size() && all[j].key == all[i].key) ++j;
      if(j - i == 1) faces.emplace_back(all[i].element, all[i].local);
      else if(j - i > 2) ++s.number_of_non_conforming_faces;
      i = j;
    }
    std::sort(faces.begin(), faces.end());
  }
  else
  {
    for(std::size_t e = 0; e < ne; ++e) faces.emplace_back(e, std::int8_t(-1));
  }
  if(faces.empty()) throw Invalid_input(name + ": no surface or volume elements");

  // Faces as node indices, outward for volume elements.
  std::vector<std::vector<std::size_t>> node_polygons;
  node_polygons.reserve(faces.size());
  for(const auto& f : faces)
  {
    const std::size_t* c = model.element_nodes.data() + model.element_start[f.first];
    const std::size_t nc = model.element_start[f.first + 1] - model.element_start[f.first];
    std::vector<std::size_t> poly;
    if(f.second < 0)
      poly.assign(c, c + nc);
    else
    {
      for(int j : element_faces(model.element_shapes[f.first])[std::size_t(f.second)]) poly.push_back(c[j]);
      // Outward: the face normal points away from the element's centroid.
      std::array<double, 3> centroid{0., 0., 0.}, face_centroid{0., 0., 0.};
      for(std::size_t j = 0; j < nc; ++j)
        for(int d = 0; d < 3; ++d) centroid[d] += model.nodes[c[j]][d] / double(nc);
      for(std::size_t v : poly)
        for(int d = 0; d < 3; ++d) face_centroid[d] += model.nodes[v][d] / double(poly.size());
      const auto n = internal::newell_normal(model.nodes, poly);
      double dot = 0.;
      for(int d = 0; d < 3; ++d) dot += n[d] * (face_centroid[d] - centroid[d]);
      if(dot < 0.) std::reverse(poly.begin(), poly.end());
    }
    node_polygons.push_back(std::move(poly));
    s.face_element.push_back(f.first);
    s.face_local_face.push_back(f.second);
  }

  // Keep the nodes the faces use, in node order.
  std::vector<long long> point_of_node(model.nodes.size(), -1);
  for(const auto& poly : node_polygons)
    for(std::size_t n : poly) point_of_node[n] = 0;
  for(std::size_t n = 0; n < model.nodes.size(); ++n)
    if(point_of_node[n] == 0)
    {
      point_of_node[n] = (long long)s.points.size();
      s.points.push_back(model.nodes[n]);
      s.point_node.push_back(n);
    }
  for(auto& poly : node_polygons)
    for(std::size_t& n : poly) n = std::size_t(point_of_node[n]);
  s.polygons = std::move(node_polygons);
  return s;
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_FE_MODEL_H
