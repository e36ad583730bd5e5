// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Contiguous arrays of a FaceListGraph, built once per call and used by all hot loops.
// Measured: breadth-first passes over these arrays run several times faster than the same
// passes through BGL free functions and property maps on Surface_mesh (see benchmark/).
//
//   points          3 doubles per vertex (vertex index order)
//   face_start      nf+1 offsets into the corner arrays
//   corner_vertex   vertex of each corner, in face orientation order
//   corner_neighbor face across the edge (corner j, corner j+1), or NO_FACE on a border
//   vertex_start / vertex_faces   faces incident to each vertex (CSR, ascending face index)

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_FACE_GRAPH_ARRAYS_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_FACE_GRAPH_ARRAYS_H

#include <CGAL/Surface_partitioning/errors.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

typedef std::uint32_t Index;
constexpr Index NO_FACE = std::numeric_limits<Index>::max();

typedef std::array<double, 3> Vec3;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a)
{
  const double n = norm(a);
  return n > 0 ? scale(a, 1. / n) : Vec3{0., 0., 0.};
}

// The one bounding-box helper: points are added, the diagonal is 0 for none.
struct Bounding_box
{
  Vec3 lo{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()}};
  Vec3 hi{{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()}};

  void add(const Vec3& p)
  {
    for(int i = 0; i < 3; ++i) { lo[i] = (std::min)(lo[i], p[i]); hi[i] = (std::max)(hi[i], p[i]); }
  }
  double diagonal() const { return lo[0] <= hi[0] ? norm(sub(hi, lo)) : 0.; }
};

struct Face_graph_arrays
{
  std::size_t number_of_vertices = 0;
  std::size_t number_of_faces = 0;
  std::size_t number_of_isolated_vertices = 0; // vertices of no face
  std::vector<double> points;
  std::vector<Index> face_start; // 32-bit offsets: corners are checked to fit
  std::vector<Index> corner_vertex;
  std::vector<Index> corner_neighbor;
  std::vector<Index> vertex_start;
  std::vector<Index> vertex_faces;

  Vec3 point(Index v) const { return {points[3 * v], points[3 * v + 1], points[3 * v + 2]}; }
  std::size_t degree(Index f) const { return face_start[f + 1] - face_start[f]; }
};

// The corners after and before corner c in face f.
inline std::size_t next_corner(const Face_graph_arrays& a, Index f, std::size_t c)
{
  return c + 1 < a.face_start[f + 1] ? c + 1 : a.face_start[f];
}
inline std::size_t previous_corner(const Face_graph_arrays& a, Index f, std::size_t c)
{
  return c > a.face_start[f] ? c - 1 : a.face_start[f + 1] - 1;
}

inline void build_vertex_faces(Face_graph_arrays& a);

// f(begin, end) over [0, n), in parallel blocks when ConcurrencyTag is Parallel_tag and TBB
// is there. Used for per-face and per-vertex work only, so results do not depend on it.
template <typename ConcurrencyTag, typename Function>
void for_each_index(std::size_t n, const Function& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512),
                      [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
    return;
  }
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Surface_partitioning: CGAL::Parallel_tag needs TBB (CGAL_LINKED_WITH_TBB)");
#endif
  f(std::size_t(0), n);
}

// Like for_each_index(), with one `Scratch` per thread, reused by all of the thread's blocks
// (a scratch per block re-allocated its vertex-sized stamps thousands of times on large
// meshes). Scratch contents must not influence results.
template <typename ConcurrencyTag, typename Scratch, typename Function>
void for_each_index_with_scratch(std::size_t n, const Function& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::enumerable_thread_specific<Scratch> scratch;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512),
                      [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end(), scratch.local()); });
    return;
  }
#endif
  Scratch scratch;
  for_each_index<ConcurrencyTag>(n, [&](std::size_t b, std::size_t e) { f(b, e, scratch); });
}

// The threads that parallel work may use here (1 without TBB): the arena's, within the limit
// of a tbb::global_control, which the arena's own count does not show.
inline std::size_t number_of_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  const std::size_t arena = std::size_t((std::max)(1, tbb::this_task_arena::max_concurrency()));
  const std::size_t allowed = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return (std::max)(std::size_t(1), (std::min)(arena, allowed));
#else
  return 1;
#endif
}

// f(i) for each of n independent tasks (the G2 domains, the chunks of a file), in parallel
// when ConcurrencyTag is Parallel_tag and TBB is there. Tasks must write disjoint data.
template <typename ConcurrencyTag, typename Function>
void for_each_task(std::size_t n, const Function& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value && n > 1)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i < r.end(); ++i) f(i);
    });
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

// One `Scratch` per thread, kept across calls of for_each_task_with_scratch() (the G2
// recursion's scratch is face-sized: one per call and generation would fill it again).
template <typename Scratch>
class Scratch_per_thread
{
public:
#ifdef CGAL_LINKED_WITH_TBB
  Scratch& local() { return m_scratch.local(); }
private:
  tbb::enumerable_thread_specific<Scratch> m_scratch;
#else
  Scratch& local() { return m_scratch; }
private:
  Scratch m_scratch;
#endif
};

// f(i, scratch) for each of n independent tasks of uneven size (the G2 domains), in parallel
// with one `Scratch` per thread when ConcurrencyTag is Parallel_tag and TBB is there. Tasks
// must write disjoint data, so that results do not depend on the schedule.
template <typename ConcurrencyTag, typename Scratch, typename Function>
void for_each_task_with_scratch(std::size_t n, const Function& f, Scratch_per_thread<Scratch>& scratch)
{
  for_each_task<ConcurrencyTag>(n, [&](std::size_t i) { f(i, scratch.local()); });
}

template <typename ConcurrencyTag, typename Scratch, typename Function>
void for_each_task_with_scratch(std::size_t n, const Function& f)
{
  Scratch_per_thread<Scratch> scratch;
  for_each_task_with_scratch<ConcurrencyTag>(n, f, scratch);
}

// Builds the arrays; throws Invalid_input on an empty mesh or a non-finite coordinate.
template <typename PolygonMesh, typename VertexPointMap, typename VertexIndexMap, typename FaceIndexMap>
void build_face_graph_arrays(const PolygonMesh& pmesh, VertexPointMap vpm, VertexIndexMap vim,
                             FaceIndexMap fim, Face_graph_arrays& a, bool with_vertex_faces = true)
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;

  a.number_of_vertices = static_cast<std::size_t>(num_vertices(pmesh));
  a.number_of_faces = static_cast<std::size_t>(num_faces(pmesh));
  if(a.number_of_faces == 0)
    throw Invalid_input("the mesh has no faces");
  if(a.number_of_vertices >= std::size_t(NO_FACE) || a.number_of_faces >= std::size_t(NO_FACE))
    throw Invalid_input("the mesh is too large for 32-bit indices");

  a.points.assign(3 * a.number_of_vertices, 0.);
  a.number_of_isolated_vertices = 0;
  for(auto v : vertices(pmesh))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    a.number_of_isolated_vertices += (halfedge(v, pmesh) == boost::graph_traits<PolygonMesh>::null_halfedge());
    const auto& p = get(vpm, v);
    for(int c = 0; c < 3; ++c)
    {
      const double x = CGAL::to_double(p[c]);
      if(!std::isfinite(x))
        throw Invalid_input("vertex " + std::to_string(i) + " has a non-finite coordinate");
      a.points[3 * i + c] = x;
    }
  }

  // Faces in face index order, so that everything downstream is deterministic; the usual
  // identity index map (faces(pmesh) in index order) needs no table.
  std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor> by_index;
  {
    std::size_t i = 0;
    bool identity = true;
    for(auto f : faces(pmesh)) identity = identity && static_cast<std::size_t>(get(fim, f)) == i++;
    if(!identity)
    {
      by_index.resize(a.number_of_faces);
      for(auto f : faces(pmesh)) by_index[static_cast<std::size_t>(get(fim, f))] = f;
    }
  }

  // The corners are at most the halfedges, an exact bound for closed meshes; the reserved
  // pages that an open mesh leaves untouched cost no memory.
  const std::size_t corner_bound = static_cast<std::size_t>(num_halfedges(pmesh));
  if(corner_bound >= std::size_t(NO_FACE)) throw Invalid_input("the mesh is too large for 32-bit indices");
  a.face_start.assign(a.number_of_faces + 1, 0);
  a.corner_vertex.clear();
  a.corner_neighbor.clear();
  a.corner_vertex.reserve(corner_bound);
  a.corner_neighbor.reserve(corner_bound);
  auto add_face = [&](std::size_t fi, typename boost::graph_traits<PolygonMesh>::face_descriptor f) {
    // halfedge h of face f goes from source(h) to target(h); corner j holds source(h_j) so
    // that the edge (corner j, corner j+1) is h_j.
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
    {
      a.corner_vertex.push_back(static_cast<Index>(get(vim, source(h, pmesh))));
      const halfedge_descriptor o = opposite(h, pmesh);
      a.corner_neighbor.push_back(is_border(o, pmesh) ? NO_FACE
                                                       : static_cast<Index>(get(fim, face(o, pmesh))));
    }
    a.face_start[fi + 1] = static_cast<Index>(a.corner_vertex.size());
  };
  if(by_index.empty())
  {
    std::size_t fi = 0;
    for(auto f : faces(pmesh)) add_face(fi++, f);
  }
  else
    for(std::size_t fi = 0; fi < a.number_of_faces; ++fi) add_face(fi, by_index[fi]);

  if(with_vertex_faces) build_vertex_faces(a);
}

// The faces incident to each vertex (CSR); only the curvature stage needs them.
inline void build_vertex_faces(Face_graph_arrays& a)
{
  a.vertex_start.assign(a.number_of_vertices + 1, 0);
  for(Index v : a.corner_vertex) ++a.vertex_start[v + 1];
  for(std::size_t v = 0; v < a.number_of_vertices; ++v) a.vertex_start[v + 1] += a.vertex_start[v];
  a.vertex_faces.resize(a.corner_vertex.size());
  std::vector<Index> fill(a.vertex_start.begin(), a.vertex_start.end() - 1);
  for(Index f = 0; f < a.number_of_faces; ++f)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
      a.vertex_faces[fill[a.corner_vertex[c]]++] = f;
}

// Newell normals (exact for planar polygons, a least-squares plane normal for warped ones).
// A face is degenerate when its normal is negligible against its squared perimeter: zero
// area, collinear corners or a repeated point. Degenerate faces get a zero normal.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
void compute_newell_normals(const Face_graph_arrays& a, std::vector<Vec3>& unit_normals,
                            std::vector<double>* areas = nullptr)
{
  unit_normals.resize(a.number_of_faces);
  if(areas) areas->resize(a.number_of_faces);
  for_each_index<ConcurrencyTag>(a.number_of_faces, [&](std::size_t begin, std::size_t end) {
    for(std::size_t f = begin; f < end; ++f)
    {
      Vec3 n{0., 0., 0.};
      double perimeter2 = 0.;
      const std::size_t b = a.face_start[f], e = a.face_start[f + 1];
      for(std::size_t c = b; c < e; ++c)
      {
        const Vec3 p = a.point(a.corner_vertex[c]);
        const Vec3 q = a.point(a.corner_vertex[c + 1 < e ? c + 1 : b]);
        n[0] += (p[1] - q[1]) * (p[2] + q[2]);
        n[1] += (p[2] - q[2]) * (p[0] + q[0]);
        n[2] += (p[0] - q[0]) * (p[1] + q[1]);
        perimeter2 += dot(sub(q, p), sub(q, p));
      }
      const double len = norm(n);
      const bool degenerate = !(len > 1e-12 * perimeter2);
      unit_normals[f] = degenerate ? Vec3{0., 0., 0.} : scale(n, 1. / len);
      if(areas) (*areas)[f] = degenerate ? 0. : 0.5 * len;
    }
  });
}

inline bool is_degenerate(const Vec3& unit_normal)
{
  return unit_normal[0] == 0. && unit_normal[1] == 0. && unit_normal[2] == 0.;
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_FACE_GRAPH_ARRAYS_H
