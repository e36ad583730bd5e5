// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Paper section 2.1: surface partitioning by G1 discontinuity. Breadth-first region
// growing over faces that stops where the angle between two face normals exceeds a
// threshold, and at border edges.

#ifndef CGAL_SURFACE_PARTITIONING_G1_PARTITION_H
#define CGAL_SURFACE_PARTITIONING_G1_PARTITION_H

#include <CGAL/Surface_partitioning/parameters.h>
#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>
#include <CGAL/Surface_partitioning/internal/mesh_parameters.h>
#include <CGAL/Surface_partitioning/internal/region_growing.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief counts what the partition met in the input. Pass one by reference with
 * `parameters::partition_statistics(std::ref(stats))`.
 */
struct Partition_statistics
{
  std::size_t number_of_faces = 0;             ///< faces of the mesh
  std::size_t number_of_degenerate_faces = 0;  ///< faces without a normal (zero area); they join a neighbouring patch
  std::size_t number_of_border_edges = 0;      ///< edges with a face on one side only
  std::size_t number_of_g1_edges = 0;          ///< interior edges whose normal angle exceeds the threshold
  std::size_t number_of_isolated_vertices = 0; ///< vertices without faces; ignored
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The edge (corner c, c+1) of face f is a G1 discontinuity. Degenerate faces have no normal:
// their edges never stop growth here; the faces are assigned afterwards (manual, section 2 "G1").
inline bool is_g1_edge(const Vec3& nf, const Vec3& ng, double cos_threshold)
{
  return dot(nf, ng) < cos_threshold;
}

// The root of `x` in a union-find forest whose links always point to a smaller index
// (path halving keeps that invariant and the paths short).
inline Index find_smallest_root(std::vector<Index>& parent, Index x)
{
  while(parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

// Core of the G1 partition on arrays: writes patch ids 0..n-1 (ordered by their smallest face
// index) and returns n. `is_feature_corner`, when not null, receives one flag per corner
// (1 for a G1 or border edge).
//
// The paper grows patches breadth-first; we compute the same connected components with a
// union-find that visits faces in index order, which reads the arrays front to back instead
// of in the order of a growing front. Measured on the 4M-face torus (benchmark/): the
// breadth-first growth took 0.133 s, the union-find 0.036 s (3.5x less on the shuffled
// 2M-face part); the patches are the same, and
// so are their ids, since both number components by their smallest face.
inline std::size_t g1_partition_on_arrays(const Face_graph_arrays& a, const std::vector<Vec3>& normals,
                                   double angle_degrees, std::vector<Index>& patch,
                                   Partition_statistics& stats,
                                   std::vector<char>* is_feature_corner = nullptr)
{
  // cos() of the threshold, nudged so that an angle equal to the threshold does not split
  // after rounding; 180 degrees never splits.
  const double cos_threshold = angle_degrees >= 180. ? -2. : std::cos(angle_degrees * CGAL_PI / 180.) - 1e-12;
  const std::size_t nf = a.number_of_faces;
  stats = Partition_statistics();
  stats.number_of_faces = nf;
  stats.number_of_isolated_vertices = a.number_of_isolated_vertices;
  if(is_feature_corner) is_feature_corner->assign(a.corner_vertex.size(), 0);

  // One pass in face order classifies each edge from both sides (flag 1: a G1 or border
  // edge; an edge to or from a degenerate face neither grows nor counts as a feature) and
  // joins the faces across the other edges, once, from the face with the larger index.
  // `patch` holds the union-find links, then the ids.
  std::vector<Index>& parent = patch;
  parent.resize(nf);
  for(Index f = 0; f < nf; ++f) parent[f] = f;
  std::size_t degenerate = 0, border = 0, g1 = 0;
  for(Index f = 0; f < nf; ++f)
  {
    const bool degenerate_f = is_degenerate(normals[f]);
    degenerate += degenerate_f;
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index g = a.corner_neighbor[c];
      if(g == NO_FACE)
      {
        ++border;
        if(is_feature_corner) (*is_feature_corner)[c] = 1;
        continue;
      }
      if(degenerate_f || is_degenerate(normals[g])) continue;
      if(is_g1_edge(normals[f], normals[g], cos_threshold))
      {
        g1 += (f < g);
        if(is_feature_corner) (*is_feature_corner)[c] = 1;
        continue;
      }
      if(g >= f) continue;
      const Index rf = find_smallest_root(parent, f), rg = find_smallest_root(parent, g);
      if(rf < rg) parent[rg] = rf;
      else parent[rf] = rg;
    }
  }
  stats.number_of_degenerate_faces = degenerate;
  stats.number_of_border_edges = border;
  stats.number_of_g1_edges = g1;

  // Ids in face order: a root gets the next id; any other face links to a smaller face whose
  // entry already holds the id of its component (links point down, so one step suffices
  // once every smaller face is done: its entry is its root's id).
  std::size_t n = 0;
  for(Index f = 0; f < nf; ++f)
  {
    if(is_degenerate(normals[f])) { parent[f] = NO_FACE; continue; }
    const Index p = parent[f];
    parent[f] = (p == f) ? static_cast<Index>(n++) : parent[p];
  }
  std::vector<Index> queue;

  // Degenerate faces join the patch of a neighbour, reached breadth-first from the grown
  // patches; a cluster of degenerate faces that touches no patch becomes its own patch.
  if(stats.number_of_degenerate_faces > 0)
  {
    auto any_face = [](Index, std::size_t, Index) { return true; };
    queue.clear();
    for(Index f = 0; f < nf; ++f)
      if(patch[f] != NO_FACE) queue.push_back(f);
    grow_faces_from_queue(a, patch, any_face, queue);
    for(Index seed = 0; seed < nf; ++seed)
    {
      if(patch[seed] != NO_FACE) continue;
      grow_faces(a, patch, seed, static_cast<Index>(n++), any_face, queue);
    }
  }
  return n;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningRef
 *
 * \brief partitions a polygon mesh into patches bounded by G1 discontinuities (paper,
 * section 2.1): faces are grown into patches, and growth stops at an edge where the angle
 * between the two face normals exceeds `dihedral_angle_threshold`, and at border edges.
 * (The patches are the connected components of the paper's breadth-first growth, computed
 * with a union-find in face order.)
 *
 * Face normals are Newell normals, so quads and general polygons work. A degenerate face
 * (zero area, hence no normal) joins a neighbouring patch after growing, and is counted in
 * `Partition_statistics::number_of_degenerate_faces`. Non-manifold edges cannot occur in a
 * `FaceListGraph`; readers that split them (`CGAL::Polygon_mesh_processing::orient_polygon_soup()`)
 * turn them into border edges, which always bound a patch.
 *
 * \tparam ConcurrencyTag `CGAL::Parallel_if_available_tag` (default), `CGAL::Parallel_tag` or
 *         `CGAL::Sequential_tag`: the normals are computed in parallel blocks; the edge tests
 *         and the growth run in one sequential pass, so every tag gives the same patches
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam FacePatchIdMap a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and an integral value type
 * \tparam NamedParameters a sequence of named parameters
 *
 * \param pmesh the polygon mesh
 * \param face_patch_id_map receives the patch id of each face, from 0 to n-1; patches are
 *        numbered in the order of their smallest face index
 * \param np an optional sequence of named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{dihedral_angle_threshold}
 *     \cgalParamDescription{the largest angle, in degrees, between the normals of two adjacent faces of one patch}
 *     \cgalParamType{`double`, in [0, 180]}
 *     \cgalParamDefault{30}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_feature_map}
 *     \cgalParamDescription{receives `true` for the G1 edges (angle above the threshold) and the border edges, `false` for the others}
 *     \cgalParamType{a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::%edge_descriptor` as key type and `bool` as value type}
 *     \cgalParamDefault{not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{partition_statistics}
 *     \cgalParamDescription{receives the counts of faces, degenerate faces, border edges, G1 edges and isolated vertices}
 *     \cgalParamType{`std::reference_wrapper<Partition_statistics>`}
 *     \cgalParamDefault{not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and a 3D point as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map}
 *     \cgalParamDescription{a property map associating to each vertex of `pmesh` a unique index between 0 and `num_vertices(pmesh) - 1`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and `std::size_t` as value type}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{a property map associating to each face of `pmesh` a unique index between 0 and `num_faces(pmesh) - 1`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor` as key type and `std::size_t` as value type}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the number of patches
 * \throws Invalid_input if `pmesh` has no face, a coordinate is not finite, or the threshold is outside [0, 180]
 */
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PolygonMesh, typename FacePatchIdMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t g1_partition(const PolygonMesh& pmesh, FacePatchIdMap face_patch_id_map,
                         const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::check_face_id_map<FacePatchIdMap>();

  const double angle = internal::read_dihedral_angle_threshold(np);

  internal::Face_graph_arrays a;
  internal::build_arrays_from_parameters(pmesh, np, a, false);
  std::vector<internal::Vec3> normals;
  internal::compute_newell_normals<ConcurrencyTag>(a, normals);

  const bool want_edges = !parameters::is_default_parameter<NamedParameters, internal_np::edge_is_feature_t>::value;
  std::vector<char> feature_corners;
  std::vector<internal::Index> patch;
  Partition_statistics local_stats;
  Partition_statistics& stats =
    choose_parameter(parameters::get_parameter_reference(np, internal_np::partition_statistics), local_stats);
  const std::size_t n = internal::g1_partition_on_arrays(a, normals, angle, patch, stats,
                                                         want_edges ? &feature_corners : nullptr);
  internal::write_face_values(pmesh, np, face_patch_id_map, patch);
  if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::edge_is_feature_t>::value)
    internal::write_corner_flags_to_edges(pmesh, np, get_parameter(np, internal_np::edge_is_feature), a,
                                          feature_corners);
  return n;
}

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_G1_PARTITION_H
