// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The topology of a polygon soup in linear time, which finds its defects (orientation,
// non-manifold edges and vertices), and the direct build of a Surface_mesh from a soup
// without defects.

#ifndef CGAL_SURFACE_PARTITIONING_IO_INTERNAL_SOUP_TOPOLOGY_H
#define CGAL_SURFACE_PARTITIONING_IO_INTERNAL_SOUP_TOPOLOGY_H

#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/IO/input_summary.h>
#include <CGAL/Surface_partitioning/IO/polygon_list.h>
#include <CGAL/Surface_partitioning/IO/internal/read_loops.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// one fan. Linear time (CGAL 5.5's is_polygon_soup_a_polygon_mesh() and
// orient_polygon_soup() took 33 s and 19 s on the 2M-face part, whose order is shuffled).
struct Soup_defects
{
  std::size_t non_manifold_edges = 0, inconsistent_edges = 0, non_manifold_vertices = 0;
  bool none() const { return non_manifold_edges == 0 && inconsistent_edges == 0 && non_manifold_vertices == 0; }
};

// The soup as flat 32-bit corner arrays with the opposite corner of every edge (a corner c
// stands for the edge from its vertex to the next corner's), and its defects. Shared by the
// check and by the direct Surface_mesh build (on the shuffled 2M-face part, with the machine
// busy: 3.4 s for the former vector-of-vector check, 2.0 s for this one).
struct Soup_topology
{
  static constexpr std::uint32_t NO_CORNER = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> corner_start;  // per polygon, then the total
  std::vector<std::uint32_t> corner_vertex;
  std::vector<std::uint32_t> next;          // the next corner in the polygon
  std::vector<std::uint32_t> opposite;      // the corner of the same edge in the other direction, or NO_CORNER
  std::uint32_t corners_per_polygon = 0;    // k if every polygon has k corners, else 0
  std::size_t number_of_edges = 0;
  Soup_defects defects;
};

// The corners met by a walk around a vertex from its corner `first`, across the interior
// edges at the vertex: from corner c (edge v -> w) to next(opposite(c)), the corner at v of the
// face across v -> w (see soup_topology()). Every edge must have at most two corners, in
// opposite directions. At most one more than all the corners.
inline std::size_t walk_length(const Soup_topology& t, std::uint32_t first)
{
  const std::size_t nc = t.corner_vertex.size();
  std::uint32_t c = first;
  std::size_t walked = 0;
  do
  {
    ++walked;
    const std::uint32_t o = t.opposite[c];
    if(o == Soup_topology::NO_CORNER) break;
    c = t.next[o];
  } while(c != first && walked <= nc);
  return walked;
}

// next[c], without its load when every polygon is a triangle or a quad (nearly every FE mesh):
// in a shuffled file, that load is a cache miss at each step of a walk (the 2M part's walks in
// file order: 66 -> 30 ms).
inline std::uint32_t corner_after(const Soup_topology& t, std::uint32_t c)
{
  switch(t.corners_per_polygon)
  {
  case 3: return c % 3 == 2 ? c - 2 : c + 1;
  case 4: return c % 4 == 3 ? c - 3 : c + 1;
  default: return t.next[c];
  }
}

// The sum of walk_length() from `start_of(v)` over the vertices v in [b, e) that have a start
// (start_of(v) != NO_CORNER). A step of a walk is two dependent loads, at random places when
// the file is shuffled, so one walk at a time waits for memory at every step: here 16 walks go
// at once, a step of each in turn, and their loads overlap (the 2M part's walks in file order:
// 105 -> 66 ms).
template <typename StartOf>
std::size_t walk_lengths(const Soup_topology& t, const StartOf& start_of, std::size_t b, std::size_t e)
{
  typedef std::uint32_t I;
  constexpr int lanes = 16; // 8: 82 ms, 32: 66 ms
  const std::size_t nc = t.corner_vertex.size();
  I first[lanes], at[lanes];
  std::size_t length[lanes];
  std::size_t v = b, walked = 0;
  auto start_lane = [&](int k) { // on the next vertex with a start; false when there is none
    for(; v < e; ++v)
    {
      const I c = start_of(v);
      if(c == Soup_topology::NO_CORNER) continue;
      first[k] = at[k] = c;
      length[k] = 0;
      ++v;
      return true;
    }
    return false;
  };
  int active = 0;
  while(active < lanes && start_lane(active)) ++active;
  while(active > 0)
    for(int k = 0; k < active;)
    {
      ++length[k];
      const I o = t.opposite[at[k]];
      bool done = o == Soup_topology::NO_CORNER;
      if(!done)
      {
        at[k] = corner_after(t, o);
        done = at[k] == first[k] || length[k] > nc;
      }
      if(!done) { ++k; continue; }
      walked += length[k];
      if(start_lane(k)) continue;
      --active; // the last lane takes this one's place
      first[k] = first[active];
      at[k] = at[active];
      length[k] = length[active];
    }
  return walked;
}

// The topology of the polygons given by their starts and corners (moved in).
// The corners' successors in their polygons, and whether all polygons have as many corners.
inline void link_corners_in_polygons(Soup_topology& t)
{
  typedef std::uint32_t I;
  const I nc = I(t.corner_vertex.size());
  const std::size_t nf = t.corner_start.size() - 1;
  t.next.resize(nc);
  const I first_size = nf > 0 ? t.corner_start[1] - t.corner_start[0] : 0;
  std::atomic<bool> uniform(nf > 0 && t.corner_start[0] == 0);
  read_loop(nf, [&](std::size_t b, std::size_t e) {
    bool block_uniform = true;
    for(std::size_t f = b; f < e; ++f)
    {
      const I first = t.corner_start[f];
      block_uniform = block_uniform && t.corner_start[f + 1] - first == first_size;
      if(first == t.corner_start[f + 1]) continue;
      const I last = t.corner_start[f + 1] - 1;
      for(I c = first; c < last; ++c) t.next[c] = c + 1;
      t.next[last] = first;
    }
    if(!block_uniform) uniform = false;
  });
  if(uniform) t.corners_per_polygon = first_size;
}

// Pairs the corners of each edge used twice in opposite directions (t.opposite); counts the
// edges, and the non-manifold and inconsistent ones into t.
inline void pair_opposite_corners(std::size_t number_of_points, Soup_topology& t)
{
  typedef std::uint32_t I;
  const I nc = I(t.corner_vertex.size());
  const std::vector<I>& cv = t.corner_vertex;
  // The directed edge (u -> v) of corner c, bucketed by its smaller end: a counting sort, with
  // one count per vertex for each of a few ranges of corners, so that the ranges count and
  // fill in parallel. Range r's corners of a bucket follow those of the ranges before it: the
  // order of a sequential fill.
  const std::size_t ranges = nc < read_in_parallel_from() ? 1 : (std::min)(CGAL::Surface_partitioning::internal::number_of_threads(), std::size_t(8));
  const std::size_t range_size = (nc + ranges - 1) / ranges;
  std::vector<std::vector<I>> range_fill(ranges);
  read_tasks(ranges, nc, [&](std::size_t r) {
    std::vector<I>& count = range_fill[r];
    count.assign(number_of_points, 0);
    for(std::size_t c = r * range_size; c < (std::min)(std::size_t(nc), (r + 1) * range_size); ++c) ++count[std::min(cv[c], cv[t.next[c]])];
  });
  std::vector<I> start(number_of_points + 1, 0);
  for(std::size_t u = 0; u < number_of_points; ++u)
  {
    I at = start[u];
    for(std::size_t r = 0; r < ranges; ++r)
    {
      const I count = range_fill[r][u];
      range_fill[r][u] = at; // becomes where range r fills bucket u
      at += count;
    }
    start[u + 1] = at;
  }
  std::vector<std::pair<I, I>> bucket(nc); // (other end, corner)
  read_tasks(ranges, nc, [&](std::size_t r) {
    std::vector<I>& fill = range_fill[r];
    for(std::size_t c = r * range_size; c < (std::min)(std::size_t(nc), (r + 1) * range_size); ++c)
    {
      const I u = cv[c], v = cv[t.next[c]];
      bucket[fill[std::min(u, v)]++] = {std::max(u, v), I(c)};
    }
    std::vector<I>().swap(fill);
  });
  // Whether corner c's edge leaves the smaller end, one bit a corner: the pairs below compare
  // those bits (750 kB on the 2M part, in cache) instead of the two corners' vertices, loads at
  // random places in the 24 MB of corners when the file is shuffled (the 2M part in file
  // order: the pairing, 72 -> 40 ms).
  std::vector<std::uint64_t> leaves_smaller_end((std::size_t(nc) + 63) / 64);
  read_loop(leaves_smaller_end.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t w = b; w < e; ++w)
    {
      std::uint64_t bits = 0;
      for(std::size_t c = 64 * w; c < (std::min)(std::size_t(nc), 64 * w + 64); ++c)
        bits |= std::uint64_t(cv[c] < cv[t.next[c]]) << (c % 64);
      leaves_smaller_end[w] = bits;
    }
  });
  auto leaves_smaller = [&](I c) { return (leaves_smaller_end[c / 64] >> (c % 64)) & 1; };
  // The edges of each bucket, in parallel: a bucket's pairs write their own corners only.
  t.opposite.assign(nc, Soup_topology::NO_CORNER);
  std::atomic<std::size_t> edges(0), non_manifold_edges(0), inconsistent_edges(0);
  read_loop(number_of_points, [&](std::size_t first_vertex, std::size_t last_vertex) {
    std::size_t block_edges = 0, block_non_manifold = 0, block_inconsistent = 0;
    for(std::size_t u = first_vertex; u < last_vertex; ++u)
    {
      auto b = bucket.begin() + std::ptrdiff_t(start[u]), e = bucket.begin() + std::ptrdiff_t(start[u + 1]);
      std::sort(b, e);
      for(auto it = b; it != e;)
      {
        auto jt = it;
        while(jt != e && jt->first == it->first) ++jt;
        const std::ptrdiff_t uses = jt - it;
        ++block_edges;
        if(uses > 2) ++block_non_manifold;
        else if(uses == 2)
        {
          const I c1 = it->second, c2 = (it + 1)->second;
          if(leaves_smaller(c1) == leaves_smaller(c2)) ++block_inconsistent; // same direction
          else
          {
            t.opposite[c1] = c2;
            t.opposite[c2] = c1;
          }
        }
        it = jt;
      }
    }
    edges += block_edges;
    non_manifold_edges += block_non_manifold;
    inconsistent_edges += block_inconsistent;
  });
  std::vector<std::pair<I, I>>().swap(bucket);
  std::vector<I>().swap(start);
  t.number_of_edges = edges;
  t.defects.non_manifold_edges = non_manifold_edges;
  t.defects.inconsistent_edges = inconsistent_edges;
}

// Whether every vertex has one fan, in parallel, on a soup whose edges are manifold and
// consistently oriented.
inline bool every_vertex_has_one_fan(std::size_t number_of_points, const Soup_topology& t)
{
  typedef std::uint32_t I;
  const I nc = I(t.corner_vertex.size());
  const std::vector<I>& cv = t.corner_vertex;
  // One fan per vertex. Every edge now has at most two faces, in opposite directions, so the
  // corners at a vertex form fans, joined across its interior edges: corner c (edge v -> w) and
  // next(opposite(c)), the corner at v of the face across v -> w. Walk that way from the start of
  // a fan: the corner after a border edge into v if there is one (a walk from there ends at a
  // border edge out of v), else any corner (the walk comes back to it). Each walk stays in one
  // fan, so the walks meet all corners exactly when every vertex has one fan. This replaced a
  // union-find over the corners; with the buckets paired in parallel, the topology of the 2M
  // part (renumbered) fell from 135 to 50 ms, and its buckets from 30 to 22 ms.
  {
    // The starts, in parallel: any corner, then the one after a border edge. Several writers of
    // one vertex leave any of their corners, which is all the walk needs.
    std::vector<std::atomic<I>> walk_start(number_of_points);
    read_loop(number_of_points, [&](std::size_t b, std::size_t e) {
      for(std::size_t v = b; v < e; ++v) walk_start[v].store(Soup_topology::NO_CORNER, std::memory_order_relaxed);
    });
    read_loop(nc, [&](std::size_t b, std::size_t e) {
      for(std::size_t c = b; c < e; ++c) walk_start[cv[c]].store(I(c), std::memory_order_relaxed);
    });
    read_loop(nc, [&](std::size_t b, std::size_t e) {
      for(std::size_t c = b; c < e; ++c)
        if(t.opposite[c] == Soup_topology::NO_CORNER) walk_start[cv[t.next[c]]].store(t.next[c], std::memory_order_relaxed);
    });
    std::atomic<std::size_t> walked(0);
    read_loop(number_of_points, [&](std::size_t b, std::size_t e) {
      walked += walk_lengths(t, [&](std::size_t v) { return walk_start[v].load(std::memory_order_relaxed); }, b, e);
    });
    return walked == nc;
  }
}

// The vertices with more than one fan (sequential: only soups with such vertices get here).
inline std::size_t count_non_manifold_vertices(std::size_t number_of_points, const Soup_topology& t)
{
  typedef std::uint32_t I;
  const I nc = I(t.corner_vertex.size());
  const std::vector<I>& cv = t.corner_vertex;
  // Some vertex has more than one fan: count them. A vertex has one fan if it has at most one
  // border edge into it and the walk from the start above meets all of its corners.
  std::vector<I> corners_at(number_of_points, 0), borders_into(number_of_points, 0);
  std::vector<I> walk_start(number_of_points, Soup_topology::NO_CORNER);
  for(I c = 0; c < nc; ++c)
  {
    const I v = cv[c];
    ++corners_at[v];
    if(walk_start[v] == Soup_topology::NO_CORNER) walk_start[v] = c;
    if(t.opposite[c] == Soup_topology::NO_CORNER) // a border edge v -> w: the walk's start at w
    {
      const I w = cv[t.next[c]];
      if(borders_into[w]++ == 0) walk_start[w] = t.next[c];
    }
  }
  std::size_t non_manifold_vertices = 0;
  for(std::size_t v = 0; v < number_of_points; ++v)
    non_manifold_vertices += corners_at[v] != 0 && (borders_into[v] > 1 || walk_length(t, walk_start[v]) != corners_at[v]);
  return non_manifold_vertices;
}

// The topology of a soup given as corner starts and corner vertices: corners linked in their
// polygons, opposite corners paired across edges, and the defects.
inline Soup_topology soup_topology(std::size_t number_of_points, std::vector<std::uint32_t> corner_start,
                                   std::vector<std::uint32_t> corner_vertex)
{
  Soup_topology t;
  if(number_of_points >= Soup_topology::NO_CORNER) throw Invalid_input("the mesh has more than 4 billion vertices");
  t.corner_start = std::move(corner_start);
  t.corner_vertex = std::move(corner_vertex);
  link_corners_in_polygons(t);
  pair_opposite_corners(number_of_points, t);
  if(t.defects.non_manifold_edges || t.defects.inconsistent_edges) return t;
  if(every_vertex_has_one_fan(number_of_points, t)) return t;
  t.defects.non_manifold_vertices = count_non_manifold_vertices(number_of_points, t);
  return t;
}

inline Soup_topology soup_topology(std::size_t number_of_points, const Polygon_list& polygons)
{
  return soup_topology(number_of_points, polygons.starts(), polygons.corners());
}

// The same, taking the list's arrays instead of copying them (the list is left empty).
inline Soup_topology soup_topology(std::size_t number_of_points, Polygon_list&& polygons)
{
  std::vector<std::uint32_t> starts, corners;
  polygons.release(starts, corners);
  return soup_topology(number_of_points, std::move(starts), std::move(corners));
}

inline Soup_defects soup_defects(std::size_t number_of_points, const Polygon_list& polygons)
{
  return soup_topology(number_of_points, polygons).defects;
}

// Builds a Surface_mesh straight from a soup without defects: vertex i is point i, face i is
// polygon i, and every face's halfedge is the one into its first vertex, as
// PMP::polygon_soup_to_polygon_mesh() makes them (tested). A border vertex's halfedge is its
// incoming border halfedge, as CGAL expects. PMP's build took 4.6-4.8 s on the shuffled
// 2M-face part; with this one the whole read of that part fell from 4.7-6.6 s to 2.7-2.9 s
// (fresh processes, the same machine).
// With `point_of_vertex`, mesh vertex v is points[point_of_vertex[v]] (a renumbered soup).
template <typename Point>
void build_mesh_from_topology(const std::vector<Point>& points, const Soup_topology& t, CGAL::Surface_mesh<Point>& mesh,
                              const std::vector<std::uint32_t>* point_of_vertex = nullptr)
{
  typedef CGAL::Surface_mesh<Point> SM;
  typedef typename SM::Vertex_index V;
  typedef typename SM::Halfedge_index H;
  typedef typename SM::Face_index F;
  typedef typename SM::size_type S;
  const std::size_t nc = t.corner_vertex.size(), nf = t.corner_start.size() - 1;
  // Every element at once, as add_vertex(), add_edge() and add_face() would number them: one
  // resize of each property container instead of a push_back per element into each of its
  // arrays (the build of the 2M torus: 99 -> 64 ms). Then every loop that writes each element
  // once runs in parallel (the 2M part: 57 -> 41 ms). The vertices' halfedges, which many
  // corners write, are set in one sequential pass, in the order of the former build (tested).
  mesh.clear();
  mesh.resize(S(points.size()), S(t.number_of_edges), S(nf));
  read_loop(points.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t v = b; v < e; ++v) mesh.point(V(S(v))) = points[point_of_vertex ? (*point_of_vertex)[v] : v];
  });
  // Edge e has halfedges 2e and 2e + 1, made for the first of its corners: the edges are
  // numbered by a prefix sum over blocks of corners.
  std::vector<H> corner_halfedge(nc);
  {
    auto first_of_its_edge = [&](std::size_t c) {
      const std::uint32_t o = t.opposite[c];
      return o == Soup_topology::NO_CORNER || o > c;
    };
    const std::size_t blocks = (std::min)(nc, std::size_t(64)), block_size = blocks ? (nc + blocks - 1) / blocks : 0;
    std::vector<S> first_halfedge(blocks + 1, 0);
    read_tasks(blocks, nc, [&](std::size_t k) {
      S edges = 0;
      for(std::size_t c = k * block_size; c < (std::min)(nc, (k + 1) * block_size); ++c) edges += first_of_its_edge(c);
      first_halfedge[k + 1] = 2 * edges;
    });
    for(std::size_t k = 0; k < blocks; ++k) first_halfedge[k + 1] += first_halfedge[k];
    read_tasks(blocks, nc, [&](std::size_t k) {
      S next_halfedge = first_halfedge[k];
      for(std::size_t c = k * block_size; c < (std::min)(nc, (k + 1) * block_size); ++c)
      {
        if(!first_of_its_edge(c)) continue; // made with its opposite
        corner_halfedge[c] = H(next_halfedge);
        if(t.opposite[c] != Soup_topology::NO_CORNER) corner_halfedge[t.opposite[c]] = H(next_halfedge + 1);
        next_halfedge += 2;
      }
    });
  }
  read_loop(nf, [&](std::size_t b, std::size_t e) {
    for(std::size_t f = b; f < e; ++f)
    {
      const F face = F(S(f));
      for(std::uint32_t c = t.corner_start[f]; c < t.corner_start[f + 1]; ++c)
      {
        const H h = corner_halfedge[c];
        mesh.set_target(h, V(S(t.corner_vertex[t.next[c]])));
        mesh.set_face(h, face);
        mesh.set_next(h, corner_halfedge[t.next[c]]);
      }
      mesh.set_halfedge(face, corner_halfedge[t.corner_start[f + 1] - 1]);
    }
  });
  for(std::size_t c = 0; c < nc; ++c) mesh.set_halfedge(V(S(t.corner_vertex[t.next[c]])), corner_halfedge[c]);
  // Border halfedges: opposite to a corner without an opposite corner. One fan per vertex: one
  // border halfedge leaves a vertex, and one enters it.
  std::vector<H> border_leaving(points.size());
  read_loop(nc, [&](std::size_t b, std::size_t e) {
    for(std::size_t c = b; c < e; ++c)
      if(t.opposite[c] == Soup_topology::NO_CORNER)
      {
        const H border = mesh.opposite(corner_halfedge[c]);
        mesh.set_target(border, V(S(t.corner_vertex[c])));
        mesh.set_face(border, SM::null_face());
        border_leaving[t.corner_vertex[t.next[c]]] = border;
      }
  });
  read_loop(nc, [&](std::size_t b, std::size_t e) {
    for(std::size_t c = b; c < e; ++c)
      if(t.opposite[c] == Soup_topology::NO_CORNER)
      {
        const H border = mesh.opposite(corner_halfedge[c]);
        mesh.set_next(border, border_leaving[t.corner_vertex[c]]);
        mesh.set_halfedge(V(S(t.corner_vertex[c])), border);
      }
  });
}


} // namespace internal
/// \endcond

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_INTERNAL_SOUP_TOPOLOGY_H
