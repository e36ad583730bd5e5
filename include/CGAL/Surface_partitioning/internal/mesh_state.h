// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the pipeline computes once per mesh (Algorithm 1, steps before G2): the arrays, the
// face normals, the G1 patches, the nodal curvatures, and for each face corner the record of
// its vertex within the face's G1 patch. The free functions and Hybrid_partitioner share it.

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_STATE_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_STATE_H

#include <CGAL/Surface_partitioning/curvature_record.h>
#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>

#include <cstdint>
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
  Patch_curvatures curvatures;
  std::vector<char> barrier_corner;          // the edge (c, c+1) is sharp, border or non-manifold
  std::vector<std::uint32_t> corner_record; // record of the corner's vertex sector (vertex_curvatures.h)
  // faces across each edge that is no barrier have the same records at its two ends, as
  // sectors make them (checked, not assumed: see records_shared_across_edges())
  bool records_shared_across_edges = false;

  const Curvature_record& corner(std::size_t c) const { return curvatures.m_records[corner_record[c]]; }
};

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_STATE_H
