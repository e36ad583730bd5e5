// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one breadth-first traversal of the package: faces grow into a region across their
// edges, and the caller decides which edges may be crossed (as CGAL's Region_growing
// separates the traversal from the acceptance test).

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_REGION_GROWING_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_REGION_GROWING_H

#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

// Grows the regions of the faces in `queue` (already labelled in `region`): a face g across the
// edge at corner c of a grown face f joins f's region when region[g] == NO_FACE and
// accept(f, c, g). `queue` receives the faces in the order they joined (first-in first-out,
// the paper's breadth-first). The one traversal of the package: every step passes its test.
// With `accept_first`, accept(f, c, g) is asked before region[g] is read: for growths in
// parallel into one `region` array, where accept() keeps each to its own faces and another
// thread may be writing region[g] of a face it rejects.
template <bool accept_first = false, typename Accept>
void grow_faces_from_queue(const Face_graph_arrays& a, std::vector<Index>& region, const Accept& accept,
                           std::vector<Index>& queue)
{
  for(std::size_t head = 0; head < queue.size(); ++head)
  {
    const Index f = queue[head];
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index g = a.corner_neighbor[c];
      if(g == NO_FACE) continue;
      if constexpr(accept_first)
      {
        if(!accept(f, c, g) || region[g] != NO_FACE) continue;
      }
      else if(region[g] != NO_FACE || !accept(f, c, g)) continue;
      region[g] = region[f];
      queue.push_back(g);
    }
  }
}

// Grows region `id` from `seed` (which gets `id`); see grow_faces_from_queue().
template <bool accept_first = false, typename Accept>
void grow_faces(const Face_graph_arrays& a, std::vector<Index>& region, Index seed, Index id, const Accept& accept,
                std::vector<Index>& queue)
{
  region[seed] = id;
  queue.assign(1, seed);
  grow_faces_from_queue<accept_first>(a, region, accept, queue);
}

template <typename Accept>
void grow_faces(const Face_graph_arrays& a, std::vector<Index>& region, Index seed, Index id, const Accept& accept)
{
  std::vector<Index> queue;
  grow_faces(a, region, seed, id, accept, queue);
}

// The bounding-box diagonal of some faces' corners (0 for none).
template <typename Faces>
double faces_bbox_diagonal(const Face_graph_arrays& a, const Faces& faces)
{
  Bounding_box box;
  for(Index f : faces)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c) box.add(a.point(a.corner_vertex[c]));
  return box.diagonal();
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_REGION_GROWING_H
