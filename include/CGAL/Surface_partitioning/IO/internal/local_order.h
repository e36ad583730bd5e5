// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The local order of a shuffled soup: its vertices along a Morton curve, its faces by their
// smallest vertex on it, so that every later stage finds a face's neighbours close in memory.

#ifndef CGAL_SURFACE_PARTITIONING_IO_INTERNAL_LOCAL_ORDER_H
#define CGAL_SURFACE_PARTITIONING_IO_INTERNAL_LOCAL_ORDER_H

#include <CGAL/Surface_partitioning/IO/input_summary.h>
#include <CGAL/Surface_partitioning/IO/polygon_list.h>
#include <CGAL/Surface_partitioning/IO/internal/read_loops.h>
#include <CGAL/Surface_partitioning/IO/internal/soup_topology.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Whether the numbering of a soup is far from local: the median difference of the indices of
// an edge's two vertices (on a sample of the faces) exceeds 1/256 of the vertex count, on a
// soup large enough for the cache to matter. Meshers and grids number locally (the wrap-around
// edges of a periodic grid are few, hence the median); shuffled files do not.
inline bool is_far_from_local(std::size_t number_of_points, const Polygon_list& polygons)
{
  if(number_of_points < 65536) return false;
  std::vector<std::size_t> gaps;
  gaps.reserve(polygons.number_of_corners() / 7 + 8);
  for(std::size_t f = 0; f < polygons.size(); f += 7)
  {
    const Polygon_list::Polygon p = polygons[f];
    for(std::size_t j = 0; j < p.size(); ++j)
    {
      const std::size_t u = p[j], w = p[j + 1 < p.size() ? j + 1 : 0];
      gaps.push_back(u > w ? u - w : w - u);
    }
  }
  if(gaps.empty()) return false;
  std::nth_element(gaps.begin(), gaps.begin() + std::ptrdiff_t(gaps.size() / 2), gaps.end());
  return gaps[gaps.size() / 2] > number_of_points / 256;
}

// The rank of each key in the order of std::sort on the pairs (key, index): by key, ties by
// index. A stable radix sort (16 bits a pass) from the index order gives that order
// (morton_ranks() on the 983k points of the 2M part: 92 -> 41 ms). Scattering by the top 16
// bits and sorting each bucket in parallel took as long, and one crowded bucket would be slow.
inline std::vector<std::uint32_t> ranks_of_keys(const std::vector<std::uint64_t>& keys)
{
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(keys.size()), sorted(keys.size());
  for(std::size_t i = 0; i < keys.size(); ++i) keyed[i] = {keys[i], std::uint32_t(i)};
  std::vector<std::size_t> start(65537);
  for(int shift = 0; shift < 64; shift += 16)
  {
    std::fill(start.begin(), start.end(), 0);
    for(const auto& k : keyed) ++start[((k.first >> shift) & 0xffff) + 1];
    if(std::find(start.begin(), start.end(), keyed.size()) != start.end()) continue; // one digit for all
    for(std::size_t d = 0; d < 65536; ++d) start[d + 1] += start[d];
    for(const auto& k : keyed) sorted[start[(k.first >> shift) & 0xffff]++] = k;
    keyed.swap(sorted);
  }
  std::vector<std::uint32_t> rank(keys.size());
  for(std::size_t i = 0; i < keyed.size(); ++i) rank[keyed[i].second] = std::uint32_t(i);
  return rank;
}

// The rank of each point along a Morton (Z-order) curve through the bounding box.
template <typename Point>
std::vector<std::uint32_t> morton_ranks(const std::vector<Point>& points)
{
  // the bounding box, by blocks in parallel
  const std::size_t blocks = 64, block_size = (points.size() + blocks - 1) / blocks;
  std::vector<std::array<double, 6>> block_box(blocks);
  read_tasks(blocks, points.size(), [&](std::size_t k) {
    std::array<double, 6>& box = block_box[k];
    for(int i = 0; i < 3; ++i) { box[i] = std::numeric_limits<double>::infinity(); box[i + 3] = -box[i]; }
    for(std::size_t v = k * block_size; v < (std::min)(points.size(), (k + 1) * block_size); ++v)
      for(int i = 0; i < 3; ++i)
      {
        box[i] = (std::min)(box[i], CGAL::to_double(points[v][i]));
        box[i + 3] = (std::max)(box[i + 3], CGAL::to_double(points[v][i]));
      }
  });
  double lo[3], hi[3];
  for(int i = 0; i < 3; ++i) { lo[i] = std::numeric_limits<double>::infinity(); hi[i] = -lo[i]; }
  for(const std::array<double, 6>& box : block_box)
    for(int i = 0; i < 3; ++i) { lo[i] = (std::min)(lo[i], box[i]); hi[i] = (std::max)(hi[i], box[i + 3]); }
  const double extent = (std::max)({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
  auto spread = [](std::uint64_t x) { // the 21 bits of x to every third bit
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
  };
  std::vector<std::uint64_t> keys(points.size());
  read_loop(points.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t v = b; v < e; ++v)
    {
      std::uint64_t key = 0;
      for(int i = 0; i < 3; ++i)
      {
        const double t = (std::min)((std::max)((CGAL::to_double(points[v][i]) - lo[i]) / extent, 0.), 1.);
        key |= spread(std::uint64_t(t * 2097151.)) << i;
      }
      keys[v] = key;
    }
  });
  return ranks_of_keys(keys);
}

// The mesh of a soup without defects, with its vertices along a Morton curve and its faces by
// their smallest vertex on it; maps `s.face_of_polygon` to the new face numbers and sets
// `s.vertex_of_point`. False, with nothing changed, if the soup has defects.
template <typename Point>
bool build_mesh_in_local_order(const std::vector<Point>& points, const Polygon_list& kept, CGAL::Surface_mesh<Point>& mesh,
                               Input_summary& s)
{
  typedef Polygon_list::Index I;
  const std::size_t nv = points.size(), nf = kept.size();
  std::vector<I> rank = morton_ranks(points);
  // The corners by rank, in the file's order: independent loads, in parallel. Then faces by the
  // smallest rank of their vertices (a stable counting sort), and their ranked corners gathered
  // a face at a time. Gathering rank[v] through the face order chained three random loads per
  // corner (the 2M part's reordering: 130 -> 54 ms). Each array is freed as soon as it is used,
  // for the peak of the read.
  const std::vector<I>& old_start = kept.starts();
  std::vector<I> ranked(kept.number_of_corners());
  read_loop(ranked.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t c = b; c < e; ++c) ranked[c] = rank[kept.corners()[c]];
  });
  std::vector<I> new_face(nf);
  Polygon_list reordered;
  {
    std::vector<I> old_face(nf);
    {
      std::vector<I> key(nf);
      read_loop(nf, [&](std::size_t b, std::size_t e) {
        for(std::size_t f = b; f < e; ++f)
          key[f] = *std::min_element(ranked.begin() + old_start[f], ranked.begin() + old_start[f + 1]);
      });
      std::vector<I> start(nv + 1, 0);
      for(std::size_t f = 0; f < nf; ++f) ++start[key[f] + 1];
      for(std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
      for(std::size_t f = 0; f < nf; ++f) { new_face[f] = start[key[f]]++; old_face[new_face[f]] = I(f); }
    }
    std::vector<I> new_start(nf + 1, 0), new_corners(ranked.size());
    for(std::size_t j = 0; j < nf; ++j) new_start[j + 1] = new_start[j] + (old_start[old_face[j] + 1] - old_start[old_face[j]]);
    read_loop(nf, [&](std::size_t b, std::size_t e) {
      for(std::size_t j = b; j < e; ++j)
        std::copy(ranked.begin() + old_start[old_face[j]], ranked.begin() + old_start[old_face[j] + 1], new_corners.begin() + new_start[j]);
    });
    std::vector<I>().swap(ranked);
    reordered = Polygon_list::from_arrays(std::move(new_start), std::move(new_corners));
  }
  const Soup_topology topology = soup_topology(nv, std::move(reordered));
  if(!topology.defects.none()) return false;
  read_loop(s.face_of_polygon.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      if(s.face_of_polygon[i] >= 0) s.face_of_polygon[i] = long(new_face[std::size_t(s.face_of_polygon[i])]);
  });
  std::vector<I>().swap(new_face);
  std::vector<I> point_of_vertex(nv);
  read_loop(nv, [&](std::size_t b, std::size_t e) { // rank is a permutation: one writer each
    for(std::size_t v = b; v < e; ++v) point_of_vertex[rank[v]] = I(v);
  });
  build_mesh_from_topology(points, topology, mesh, &point_of_vertex);
  s.vertex_of_point = std::move(rank);
  return true;
}


} // namespace internal
/// \endcond

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_INTERNAL_LOCAL_ORDER_H
