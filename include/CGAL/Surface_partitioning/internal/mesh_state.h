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
  std::vector<std::uint32_t> corner_record; // record of (corner vertex, G1 patch of the face)

  const Curvature_record& corner(std::size_t c) const { return curvatures.m_records[corner_record[c]]; }

  void index_corner_records()
  {
    corner_record.resize(arrays.corner_vertex.size());
    for(Index f = 0; f < arrays.number_of_faces; ++f)
      for(std::size_t c = arrays.face_start[f]; c < arrays.face_start[f + 1]; ++c)
      {
        const Index v = arrays.corner_vertex[c];
        std::size_t i = curvatures.m_start[v];
        while(curvatures.m_patch[i] != g1[f]) ++i;
        corner_record[c] = static_cast<std::uint32_t>(i);
      }
  }
};

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_STATE_H
