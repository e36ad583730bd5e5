// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the pipeline computes once per mesh (Algorithm 1, steps before G2): the arrays, the
// face normals, the G1 patches, the nodal curvatures, and for each face corner the record of
// its vertex within the face's G1 patch. The free functions and Hybrid_partitioner share it.

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_STATE_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_STATE_H

#include <CGAL/Surface_partitioning/g1_partition.h>
#include <CGAL/Surface_partitioning/vertex_curvatures.h>

#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

struct Mesh_state
{
  Face_graph_arrays arrays;
  std::vector<Vec3> normals;
  std::vector<double> areas;
  std::vector<Index> g1;            // G1 patch of each face
  std::size_t number_of_g1_patches = 0;
  Partition_statistics statistics;
  Patch_curvatures curvatures;
  std::vector<char> barrier_corner;          // the edge (c, c+1) is sharp, border or non-manifold
  std::vector<std::uint32_t> corner_record; // record of the corner's vertex sector (vertex_curvatures.h)

  const Curvature_record& corner(std::size_t c) const { return curvatures.m_records[corner_record[c]]; }
};

// Step 2.2.1 on the state: `barrier_corner` holds the sharp, border and patch-border edges;
// the sharp edges inside a patch that are no crease are dropped from it, then the records are
// estimated per vertex sector.
inline void estimate_curvatures_without_crossing_creases(Mesh_state& st, double crease_angle,
                                                         const Estimator_settings& settings)
{
  mark_creases(st.arrays, st.normals, st.g1, crease_angle, shallow_crease_angle, st.barrier_corner);
  estimate_curvatures_on_arrays<CGAL::Parallel_if_available_tag>(st.arrays, st.g1, st.barrier_corner, st.normals,
                                                                 st.areas, settings, st.curvatures, st.corner_record);
}


} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_STATE_H
