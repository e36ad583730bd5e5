// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Paper section 2.2.1: discrete nodal curvatures, estimated inside each G1 patch. The
// neighbourhood of vertex v in patch P uses only faces of P, so a vertex on the border
// between patches has one record per patch, each "on the side of the interior".

#ifndef CGAL_SURFACE_PARTITIONING_VERTEX_CURVATURES_H
#define CGAL_SURFACE_PARTITIONING_VERTEX_CURVATURES_H

#include <CGAL/Surface_partitioning/parameters.h>
#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/curvature_record.h>
#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>
#include <CGAL/Surface_partitioning/internal/polynomial_fitting.h>
#include <CGAL/Surface_partitioning/internal/jet_fitting.h>
#include <CGAL/Surface_partitioning/internal/mesh_parameters.h>
#include <CGAL/Surface_partitioning/internal/mesh_state.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <atomic>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the nodal curvature estimators.
 */
enum class Curvature_estimator
{
  QUADRIC, ///< the paper's PCA-oriented quadric fit on the adaptive 1-ring (default)
  QUARTIC, ///< our degree-4 fit on the adaptive 2-ring
  JET2,    ///< `CGAL::Monge_via_jet_fitting`, d = d' = 2, on the quadric's neighbourhoods (cross-check)
  JET4     ///< `CGAL::Monge_via_jet_fitting`, d = d' = 4, on the quartic's neighbourhoods (cross-check)
};

/// the name used by the command-line tool: quadric, quartic, jet2, jet4.
inline const char* curvature_estimator_name(Curvature_estimator e)
{
  switch(e)
  {
    case Curvature_estimator::QUADRIC: return "quadric";
    case Curvature_estimator::QUARTIC: return "quartic";
    case Curvature_estimator::JET2: return "jet2";
    case Curvature_estimator::JET4: return "jet4";
  }
  return "unknown";
}

/// parses a name of `curvature_estimator_name()`; returns false if unknown.
inline bool parse_curvature_estimator(const std::string& s, Curvature_estimator& e)
{
  if(s == "quadric") e = Curvature_estimator::QUADRIC;
  else if(s == "quartic") e = Curvature_estimator::QUARTIC;
  else if(s == "jet2") e = Curvature_estimator::JET2;
  else if(s == "jet4") e = Curvature_estimator::JET4;
  else return false;
  return true;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// Creases from this angle (degrees) up to the G1 angle count when they stand out (mark_creases):
// 4-8 degrees scored the same on ../shared/data/random, whose tilted cuts are 8-25 degrees.
constexpr double shallow_crease_angle = 5.;

struct Neighborhood_scratch
{
  std::vector<std::uint32_t> stamp, record_stamp; // per vertex, per record
  std::uint32_t generation = 0;
  std::vector<Index> ring, next_ring;
  std::vector<Vec3> points;
};

// The records of a mesh: one per vertex *sector*, the faces around a vertex that are
// connected across edges that are not barriers (sharp, border or non-manifold edges, and
// edges between patches). A vertex inside a patch has one sector; a vertex on a patch border
// one per patch, and a vertex on an open crease (a sharp edge that ends inside its patch)
// one per side: no estimate crosses a sharp edge (manual, "Open creases").
struct Record_sectors
{
  std::vector<std::uint32_t> face_start; // faces of record r: faces[face_start[r] .. face_start[r + 1])
  std::vector<Index> faces;
  // every edge that is no barrier joined the sectors of its two faces at both of its ends, so
  // that the faces share their records there (false if it joins two patches, or if a face
  // has a vertex twice); the tests check it corner by corner
  bool joined_across_every_edge = true;
};

// The corner of each vertex_faces slot.
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag>
std::vector<Index> slot_corners(const Face_graph_arrays& a)
{
  // build_vertex_faces() filled the slots face by face, corner by corner, so a face with the
  // vertex twice has two slots in a row.
  std::vector<Index> slot_corner(a.vertex_faces.size());
  for_each_index<ConcurrencyTag>(a.number_of_vertices, [&](std::size_t vb, std::size_t ve) {
    for(std::size_t v = vb; v < ve; ++v)
      for(std::size_t k = a.vertex_start[v]; k < a.vertex_start[v + 1]; ++k)
      {
        const Index f = a.vertex_faces[k];
        std::size_t c = k > a.vertex_start[v] && a.vertex_faces[k - 1] == f ? slot_corner[k - 1] + 1 : a.face_start[f];
        while(a.corner_vertex[c] != v) ++c;
        slot_corner[k] = static_cast<Index>(c);
      }
  });
  return slot_corner;
}

// Pass 2 of build_record_sectors(): the global record numbers (corner_record held each
// corner's record number at its vertex), each record's patch and first face.
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag>
void number_records_globally(const Face_graph_arrays& a, const std::vector<Index>& face_patch,
                             const std::vector<Index>& slot_corner, Patch_curvatures& out,
                             std::vector<std::uint32_t>& corner_record, Record_sectors& sectors)
{
  const std::size_t nv = a.number_of_vertices;
  const std::size_t number_of_records = out.m_start[nv];
  out.m_patch.assign(number_of_records, 0);
  sectors.face_start.assign(number_of_records + 1, std::uint32_t(a.vertex_faces.size()));
  for_each_index<ConcurrencyTag>(nv, [&](std::size_t vb, std::size_t ve) {
    for(std::size_t v = vb; v < ve; ++v)
    {
      const std::size_t b = a.vertex_start[v], n = a.vertex_start[v + 1] - b;
      for(std::size_t k = 0; k < n; ++k)
      {
        const std::uint32_t local = corner_record[slot_corner[b + k]];
        const std::uint32_t record = out.m_start[v] + local;
        corner_record[slot_corner[b + k]] = record;
        if(k == 0 || corner_record[slot_corner[b + k - 1]] != record)
        {
          out.m_patch[record] = face_patch[sectors.faces[b + k]];
          sectors.face_start[record] = static_cast<std::uint32_t>(b + k);
        }
      }
    }
  });
}

// Builds the records' vertices and patches (in `out`), the record of every corner, and the
// faces of every record. `barrier_corner[c]` flags the edge (c, c+1) of c's face. Two passes
// over the vertices, both in parallel: the sectors of each vertex with their local numbers,
// then, once the numbers of records are summed up, the global ones. (One serial pass was
// the curvature stage's part that did not scale: 1.5x on two threads on the 2M-face part.)
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag>
void build_record_sectors(const Face_graph_arrays& a, const std::vector<Index>& face_patch,
                          const std::vector<char>& barrier_corner, Patch_curvatures& out,
                          std::vector<std::uint32_t>& corner_record, Record_sectors& sectors)
{
  const std::size_t nv = a.number_of_vertices;
  std::vector<Index> slot_corner = slot_corners<ConcurrencyTag>(a);
  corner_record.assign(a.corner_vertex.size(), 0);
  out.m_start.assign(nv + 1, 0);
  sectors.faces.assign(a.vertex_faces.size(), 0);
  std::atomic<bool> joined(true);

  // Pass 1, per vertex: the union of its slots across the non-barrier edges at it, sorted by
  // patch, then by the smallest face of the sector (slots run by face index). Each slot's
  // corner and face move to their sorted place; the corner holds its record's local number.
  struct Vertex_scratch { std::vector<std::size_t> root, order; std::vector<Index> corner; };
  for_each_index_with_scratch<ConcurrencyTag, Vertex_scratch>(nv, [&](std::size_t vb, std::size_t ve, Vertex_scratch& scratch) {
    std::vector<std::size_t>& root = scratch.root;
    std::vector<std::size_t>& order = scratch.order;
    bool joined_here = true;
    for(std::size_t v = vb; v < ve; ++v)
    {
      const std::size_t b = a.vertex_start[v], n = a.vertex_start[v + 1] - b;
      root.resize(n);
      for(std::size_t i = 0; i < n; ++i) root[i] = i;
      auto find = [&](std::size_t i) { while(root[i] != i) i = root[i] = root[root[i]]; return i; };
      for(std::size_t i = 0; i < n; ++i)
      {
        const Index f = a.vertex_faces[b + i];
        const std::size_t c = slot_corner[b + i];
        for(std::size_t e : {c, previous_corner(a, f, c)}) // the two edges of f at v
        {
          const Index g = a.corner_neighbor[e];
          if(barrier_corner[e] || g == NO_FACE) continue;
          if(face_patch[g] != face_patch[f]) { joined_here = false; continue; }
          std::size_t slots_of_g = 0;
          for(std::size_t j = 0; j < n; ++j)
            if(a.vertex_faces[b + j] == g && slots_of_g++ == 0)
            {
              const std::size_t ri = find(i), rj = find(j);
              root[(std::max)(ri, rj)] = (std::min)(ri, rj); // links to the smaller slot
            }
          if(slots_of_g != 1) joined_here = false;
        }
      }
      order.resize(n);
      for(std::size_t i = 0; i < n; ++i) { order[i] = i; root[i] = find(i); }
      auto before = [&](std::size_t x, std::size_t y) {
        const Index px = face_patch[a.vertex_faces[b + x]], py = face_patch[a.vertex_faces[b + y]];
        return px != py ? px < py : root[x] < root[y];
      };
      for(std::size_t k = 1; k < n; ++k) // a stable insertion sort: a handful of faces, no allocation
      {
        const std::size_t key = order[k];
        std::size_t j = k;
        for(; j > 0 && before(key, order[j - 1]); --j) order[j] = order[j - 1];
        order[j] = key;
      }
      scratch.corner.assign(slot_corner.begin() + std::ptrdiff_t(b), slot_corner.begin() + std::ptrdiff_t(b + n));
      std::uint32_t local = 0;
      for(std::size_t k = 0; k < n; ++k)
      {
        const std::size_t i = order[k];
        if(k > 0 && root[i] != root[order[k - 1]]) ++local;
        slot_corner[b + k] = scratch.corner[i];
        sectors.faces[b + k] = a.vertex_faces[b + i];
        corner_record[scratch.corner[i]] = local;
      }
      out.m_start[v + 1] = n > 0 ? local + 1 : 0; // the number of records, for now
    }
    if(!joined_here) joined.store(false, std::memory_order_relaxed);
  });
  for(std::size_t v = 0; v < nv; ++v) out.m_start[v + 1] += out.m_start[v];
  sectors.joined_across_every_edge = joined.load();

  number_records_globally<ConcurrencyTag>(a, face_patch, slot_corner, out, corner_record, sectors);
}

// Barrier corners for a given patch map: edges between patches, border edges, and edges whose
// normal angle exceeds `angle_degrees` (180: none).
inline std::vector<char> barrier_corners_of_patches(const Face_graph_arrays& a, const std::vector<Vec3>& normals,
                                                    const std::vector<Index>& face_patch, double angle_degrees)
{
  const double cos_threshold = angle_degrees >= 180. ? -2. : std::cos(angle_degrees * CGAL_PI / 180.) - 1e-12;
  std::vector<char> barrier(a.corner_vertex.size(), 0);
  for(Index f = 0; f < a.number_of_faces; ++f)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index g = a.corner_neighbor[c];
      barrier[c] = g == NO_FACE || face_patch[g] != face_patch[f] ||
                   (!is_degenerate(normals[f]) && !is_degenerate(normals[g]) && dot(normals[f], normals[g]) < cos_threshold);
    }
  return barrier;
}

// The normal angle of the edge at corner c, in degrees (0 for border edges and degenerate faces).
inline double edge_angle_degrees(const Face_graph_arrays& a, const std::vector<Vec3>& normals, Index f, std::size_t c)
{
  const Index g = a.corner_neighbor[c];
  if(g == NO_FACE || is_degenerate(normals[f]) || is_degenerate(normals[g])) return 0.;
  return std::acos((std::max)(-1., (std::min)(1., dot(normals[f], normals[g])))) * 180. / CGAL_PI;
}

// The largest normal angle, in degrees, of the edges around the edge at corner c of face f:
// the edges of the faces at its two end points that touch neither end point. A one-row fan
// (a cone between its apex and a border) has no such edge: then the other edges at the two end
// points count, its neighbouring spokes, which turn as much. (One acos per call: the loop keeps
// the smallest cosine.)
inline double surrounding_edge_angle(const Face_graph_arrays& a, const std::vector<Vec3>& normals, Index f,
                                     std::size_t c)
{
  const Index u = a.corner_vertex[c], w = a.corner_vertex[next_corner(a, f, c)];
  double smallest_cosine = 1.;
  bool found = false;
  for(bool touching_an_end : {false, true})
  {
    for(Index end : {u, w})
      for(std::size_t i = a.vertex_start[end]; i < a.vertex_start[end + 1]; ++i)
      {
        const Index h = a.vertex_faces[i];
        if(is_degenerate(normals[h])) continue;
        for(std::size_t d = a.face_start[h]; d < a.face_start[h + 1]; ++d)
        {
          const Index x = a.corner_vertex[d], y = a.corner_vertex[next_corner(a, h, d)];
          const Index g = a.corner_neighbor[d];
          const bool touches = x == u || x == w || y == u || y == w, is_the_edge = (x == u || x == w) && (y == u || y == w);
          if((touching_an_end ? is_the_edge : touches) || g == NO_FACE || is_degenerate(normals[g])) continue;
          smallest_cosine = (std::min)(smallest_cosine, dot(normals[h], normals[g]));
          found = true;
        }
      }
    if(found) break;
  }
  return std::acos((std::max)(-1., smallest_cosine)) * 180. / CGAL_PI;
}

// The creases inside the patches (manual, "Open creases"), by a G1 test relative to the local
// background, which an edge must stand out from:
// - an edge above the G1 angle `angle_degrees` between two faces of one patch is a crease only
//   if its angle exceeds the surrounding angle by `angle_degrees` too. A coarse fillet, whose
//   normal turns by ~45 degrees per element over several rows, has edges above 30 degrees that
//   are no crease: the rows around them turn as much;
// - an edge of `shallow_degrees` up to the G1 angle is a (shallow) crease if the edges around
//   it turn less than a third as much: a tilted cut of 8 degrees across a plane. 0 disables;
// - a crease is a line: an edge is kept only if another crease or barrier edge, of other faces,
//   continues it at one of its end points at least (the edges of a sliver of an irregular mesh
//   stand out together, but only continue each other); the last edge of an open crease stays.
// Creases become barriers; the other edges inside a patch are not. 180 degrees: no creases.
inline void mark_creases(const Face_graph_arrays& a, const std::vector<Vec3>& normals,
                         const std::vector<Index>& face_patch, double angle_degrees, double shallow_degrees,
                         std::vector<char>& barrier_corner)
{
  auto inside_patch = [&](Index f, std::size_t c) {
    const Index g = a.corner_neighbor[c];
    return g != NO_FACE && face_patch[g] == face_patch[f];
  };
  // candidates: the barriers between patches, and the edges inside patches that stand out
  std::vector<char> candidate(barrier_corner.size(), 0);
  const double cos_shallow = shallow_degrees > 0. ? std::cos(shallow_degrees * CGAL_PI / 180.) : -2.;
  for(Index f = 0; f < a.number_of_faces; ++f)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      if(!inside_patch(f, c)) { candidate[c] = barrier_corner[c] ? 2 : 0; continue; } // 2: a patch border
      if(angle_degrees >= 180.) continue;
      const Index g = a.corner_neighbor[c];
      if(!barrier_corner[c] && (shallow_degrees <= 0. || is_degenerate(normals[f]) || is_degenerate(normals[g]) ||
                                dot(normals[f], normals[g]) > cos_shallow))
        continue; // below the shallow angle: most edges, without an acos
      const double angle = edge_angle_degrees(a, normals, f, c);
      if(barrier_corner[c])
        candidate[c] = angle >= surrounding_edge_angle(a, normals, f, c) + angle_degrees;
      else if(shallow_degrees > 0. && angle >= shallow_degrees)
        candidate[c] = 3. * surrounding_edge_angle(a, normals, f, c) <= angle;
    }
  // another candidate edge at vertex `end` of the edge (end, other) between faces f and g; a
  // crease candidate must lie on neither face (the three edges of a sliver continue each other)
  auto continued_at = [&](Index end, Index other, Index f, Index g) {
    for(std::size_t i = a.vertex_start[end]; i < a.vertex_start[end + 1]; ++i)
    {
      const Index h = a.vertex_faces[i];
      for(std::size_t d = a.face_start[h]; d < a.face_start[h + 1]; ++d)
      {
        if(!candidate[d]) continue;
        const bool same_faces = h == f || h == g || a.corner_neighbor[d] == f || a.corner_neighbor[d] == g;
        if(candidate[d] == 1 && same_faces) continue;
        const Index x = a.corner_vertex[d], y = a.corner_vertex[next_corner(a, h, d)];
        if((x == end && y != other) || (y == end && x != other)) return true;
      }
    }
    return false;
  };
  for(Index f = 0; f < a.number_of_faces; ++f)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      if(!inside_patch(f, c)) continue;
      const Index u = a.corner_vertex[c], w = a.corner_vertex[next_corner(a, f, c)];
      const Index g = a.corner_neighbor[c];
      barrier_corner[c] = candidate[c] && (continued_at(u, w, f, g) || continued_at(w, u, f, g));
    }
}

// Collects the vertex (first) and its k-rings, growing from the faces of record `record`
// through the sectors of the vertices reached (so never across a barrier), ring by ring from
// `first_rings` until at least `min_neighbors` neighbours are found, up to `max_rings`.
// Returns the number of rings used.
inline int grow_sector_neighborhood(const Face_graph_arrays& a, const Record_sectors& sectors,
                                    const std::vector<std::uint32_t>& corner_record, Index v, std::uint32_t record,
                                    int first_rings, int max_rings, std::size_t min_neighbors, Neighborhood_scratch& s,
                                    const Patch_curvatures* whole_patch = nullptr)
{
  if(s.stamp.size() != a.number_of_vertices) { s.stamp.assign(a.number_of_vertices, 0); s.generation = 0; }
  if(s.record_stamp.size() != sectors.face_start.size())
  {
    s.record_stamp.assign(sectors.face_start.size(), 0);
    s.generation = 0;
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
  }
  if(++s.generation == 0)
  {
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
    std::fill(s.record_stamp.begin(), s.record_stamp.end(), 0);
    s.generation = 1;
  }
  const std::uint32_t g = s.generation;
  s.points.clear();
  s.points.push_back(a.point(v));
  s.stamp[v] = g;
  s.record_stamp[record] = g;
  s.ring.assign(1, static_cast<Index>(record));
  // With `whole_patch`, every sector of a vertex reached in the record's patch joins too:
  // the neighbourhood of the patch, across creases (the fallback of estimate_record()).
  auto add_sectors_of = [&](Index w, std::vector<Index>& ring) {
    const std::uint32_t patch = whole_patch->m_patch[record];
    for(std::size_t i = whole_patch->m_start[w]; i < whole_patch->m_start[w + 1]; ++i)
      if(whole_patch->m_patch[i] == patch && s.record_stamp[i] != g) { s.record_stamp[i] = g; ring.push_back(Index(i)); }
  };
  if(whole_patch) add_sectors_of(v, s.ring);
  int rings = 0;
  while(rings < max_rings && !s.ring.empty())
  {
    s.next_ring.clear();
    for(Index r : s.ring)
      for(std::size_t i = sectors.face_start[r]; i < sectors.face_start[r + 1]; ++i)
      {
        const Index f = sectors.faces[i];
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        {
          const std::uint32_t rc = corner_record[c];
          if(s.record_stamp[rc] == g) continue;
          s.record_stamp[rc] = g;
          s.next_ring.push_back(static_cast<Index>(rc));
          const Index w = a.corner_vertex[c];
          if(whole_patch) add_sectors_of(w, s.next_ring);
          if(s.stamp[w] == g) continue;
          s.stamp[w] = g;
          s.points.push_back(a.point(w));
        }
      }
    ++rings;
    s.ring.swap(s.next_ring);
    if(rings >= first_rings && s.points.size() - 1 >= min_neighbors) break;
  }
  return rings;
}

// Points that coincide with the vertex do not count as distinct neighbours.
inline std::size_t count_distinct_from_first(const std::vector<Vec3>& pts)
{
  std::size_t n = 0;
  for(std::size_t i = 1; i < pts.size(); ++i)
    if(sub(pts[i], pts[0]) != Vec3{0., 0., 0.}) ++n;
  return n;
}

struct Estimator_settings
{
  Curvature_estimator estimator = Curvature_estimator::QUADRIC;
  int first_rings = 1;
  int max_rings = 5;
  std::size_t min_neighbors = 6;
};

inline Estimator_settings estimator_settings(Curvature_estimator e, std::size_t min_fit_points)
{
  Estimator_settings s;
  s.estimator = e;
  const bool quartic = (e == Curvature_estimator::QUARTIC || e == Curvature_estimator::JET4);
  s.first_rings = quartic ? 2 : 1;
  // manual, section 2 "Nodal curvatures": grow while there are fewer than 6 neighbours; the degree-4 fits have 14
  // (ours) or 15 (jet) unknowns and need a margin over them.
  s.min_neighbors = min_fit_points > 0 ? min_fit_points : (quartic ? 18 : 6);
  return s;
}

// The normal of a record's faces weighted by their areas (the PCA frame's orientation).
inline Vec3 area_weighted_normal(const Record_sectors& sectors, const std::vector<Vec3>& face_normals,
                                 const std::vector<double>& face_areas, std::uint32_t record)
{
  Vec3 n{0., 0., 0.};
  for(std::size_t i = sectors.face_start[record]; i < sectors.face_start[record + 1]; ++i)
    n = add(n, scale(face_normals[sectors.faces[i]], face_areas[sectors.faces[i]]));
  return n;
}

// The normal of a record's faces weighted by their angles at v (Thurmer and Wuthrich): unlike
// areas, it does not lean towards the long slivers of a fan or a strip.
inline Vec3 angle_weighted_normal(const Face_graph_arrays& a, const Record_sectors& sectors,
                                  const std::vector<Vec3>& face_normals, Index v, std::uint32_t record)
{
  Vec3 n{0., 0., 0.};
  for(std::size_t i = sectors.face_start[record]; i < sectors.face_start[record + 1]; ++i)
  {
    const Index f = sectors.faces[i];
    if(is_degenerate(face_normals[f])) continue;
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      if(a.corner_vertex[c] != v) continue;
      const Vec3 p = a.point(v);
      const Vec3 to_next = normalized(sub(a.point(a.corner_vertex[next_corner(a, f, c)]), p));
      const Vec3 to_previous = normalized(sub(a.point(a.corner_vertex[previous_corner(a, f, c)]), p));
      const double angle = std::acos((std::max)(-1., (std::min)(1., dot(to_next, to_previous))));
      if(std::isfinite(angle)) n = add(n, scale(face_normals[f], angle));
    }
  }
  return n;
}

// Below this smallest pivot in the PCA frame, the quadric's monomials are checked once more
// about the angle-weighted normal (quadric_poorly_posed_about()): 6 % of the fits on a coarse
// gmsh mesh and 60 % on a coarse tessellation (measured on rand_0002).
constexpr double recheck_pivot = 0.1;

// The paper's quadric where it is well posed; where it is poorly posed (the rows of a sliver
// strip) or lacks points (a two-triangle plane), the normal curvatures about the
// angle-weighted normal (manual, "Sliver neighbourhoods").
inline Fit_status fit_quadric_or_normal_curvatures(const Face_graph_arrays& a, const Record_sectors& sectors,
                                                   const std::vector<Vec3>& face_normals, Index v, std::uint32_t record,
                                                   const std::vector<Vec3>& points, const Vec3& mean_normal,
                                                   bool exhausted, Curvature_record& rec)
{
  double pivot = 0.;
  const Fit_status quadric = fit_polynomial<2>(points, mean_normal, rec, &pivot);
  const bool no_quadric = quadric == Fit_status::POORLY_POSED || (quadric != Fit_status::OK && exhausted);
  if(!no_quadric && !(quadric == Fit_status::OK && pivot < recheck_pivot)) return quadric;
  const Vec3 normal = angle_weighted_normal(a, sectors, face_normals, v, record);
  if(!no_quadric && !quadric_poorly_posed_about(points, normal)) return quadric;
  Curvature_record normal_fit;
  const Fit_status st = fit_normal_curvatures(points, normal, normal_fit);
  if(st == Fit_status::OK) rec = normal_fit;
  return st == Fit_status::OK || no_quadric ? st : quadric;
}

// One record: grow the neighbourhood, fit, and grow again while the fit is ill-conditioned.
// `last_resort`: no other estimate follows (the whole-patch fallback of a sector does), so a
// neighbourhood with too few points for the quadric gets the normal-curvature fit.
inline void estimate_record(const Face_graph_arrays& a, const Record_sectors& sectors,
                            const std::vector<std::uint32_t>& corner_record, const std::vector<Vec3>& face_normals,
                            const std::vector<double>& face_areas, Index v, std::uint32_t record,
                            const Estimator_settings& settings, Neighborhood_scratch& s, Curvature_record& rec,
                            bool last_resort, const Patch_curvatures* whole_patch = nullptr)
{
  rec = Curvature_record();
  const Vec3 mean_normal = area_weighted_normal(sectors, face_normals, face_areas, record);
  if(!(norm(mean_normal) > 0.)) return; // only degenerate faces in this sector

  std::size_t wanted = settings.min_neighbors;
  int rings = settings.first_rings;
  for(int attempt = 0; attempt < settings.max_rings; ++attempt)
  {
    const int used =
      grow_sector_neighborhood(a, sectors, corner_record, v, record, rings, settings.max_rings, wanted, s, whole_patch);
    const bool exhausted = s.ring.empty() || used >= settings.max_rings; // no more points to offer
    const bool few_points_allowed = last_resort && settings.estimator == Curvature_estimator::QUADRIC;
    if(exhausted && count_distinct_from_first(s.points) < (few_points_allowed ? 2 : 5)) break; // too few: invalid
    Fit_status st = Fit_status::TOO_FEW_POINTS;
    switch(settings.estimator)
    {
      case Curvature_estimator::QUADRIC:
        st = fit_quadric_or_normal_curvatures(a, sectors, face_normals, v, record, s.points, mean_normal,
                                              exhausted && last_resort, rec);
        break;
      case Curvature_estimator::QUARTIC:
        st = fit_polynomial<4>(s.points, mean_normal, rec);
        // A patch too small for degree 4 still gets the quadric (documented).
        if(st != Fit_status::OK && exhausted) st = fit_polynomial<2>(s.points, mean_normal, rec);
        break;
      case Curvature_estimator::JET2: st = fit_jet(s.points, mean_normal, 2, rec); break;
      case Curvature_estimator::JET4: st = fit_jet(s.points, mean_normal, 4, rec); break;
    }
    if(st == Fit_status::OK && std::isfinite(rec.k1) && std::isfinite(rec.k2))
    {
      rec.valid = true;
      rec.number_of_points = static_cast<std::uint32_t>(s.points.size());
      rec.number_of_rings = static_cast<std::uint8_t>(used);
      return;
    }
    if(exhausted) break;
    rings = used + 1;
    wanted = 0;
  }
  rec = Curvature_record();
}

// Estimates one record per vertex sector (see Record_sectors), and writes the record of each
// corner to `corner_record`; every record is computed on its own, so parallel and sequential
// runs give bit-identical results.
template <typename ConcurrencyTag>
void estimate_curvatures_on_arrays(const Face_graph_arrays& a, const std::vector<Index>& face_patch,
                                   const std::vector<char>& barrier_corner, const std::vector<Vec3>& face_normals,
                                   const std::vector<double>& face_areas, const Estimator_settings& settings,
                                   Patch_curvatures& out, std::vector<std::uint32_t>& corner_record,
                                   bool* records_shared_across_edges = nullptr)
{
  Record_sectors sectors;
  build_record_sectors<ConcurrencyTag>(a, face_patch, barrier_corner, out, corner_record, sectors);
  if(records_shared_across_edges) *records_shared_across_edges = sectors.joined_across_every_edge;
  out.m_records.assign(out.m_patch.size(), Curvature_record());

  // Map each record back to its vertex, so that records run in parallel.
  std::vector<Index> record_vertex(out.m_patch.size());
  for(Index v = 0; v < a.number_of_vertices; ++v)
    for(std::size_t i = out.m_start[v]; i < out.m_start[v + 1]; ++i) record_vertex[i] = v;

  for_each_index_with_scratch<ConcurrencyTag, Neighborhood_scratch>(out.m_records.size(), [&](std::size_t b, std::size_t e,
                                                                                             Neighborhood_scratch& scratch) {
    for(std::size_t i = b; i < e; ++i)
    {
      const bool one_sector = out.m_start[record_vertex[i] + 1] - out.m_start[record_vertex[i]] == 1;
      estimate_record(a, sectors, corner_record, face_normals, face_areas, record_vertex[i],
                      static_cast<std::uint32_t>(i), settings, scratch, out.m_records[i], one_sector);
      // A sector cut off by a crease too short to matter (a sliver of an irregular mesh) may
      // offer too few points: its record then comes from the whole patch, as without creases.
      if(!out.m_records[i].valid && !one_sector)
        estimate_record(a, sectors, corner_record, face_normals, face_areas, record_vertex[i],
                        static_cast<std::uint32_t>(i), settings, scratch, out.m_records[i], true, &out);
    }
  });
}

template <typename PolygonMesh, typename FacePatchIdMap, typename NamedParameters>
void read_face_patches(const PolygonMesh& pmesh, FacePatchIdMap face_patch_id_map, const NamedParameters& np,
                       std::size_t nf, std::vector<Index>& patch)
{
  patch.assign(nf, NO_FACE);
  auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
  for(auto f : faces(pmesh))
  {
    const auto id = get(face_patch_id_map, f);
    if(id < 0 || static_cast<unsigned long long>(id) >= static_cast<unsigned long long>(NO_FACE))
      throw Invalid_input("face patch id out of range: " + std::to_string(static_cast<long long>(id)));
    patch[static_cast<std::size_t>(get(fim, f))] = static_cast<Index>(id);
  }
}

// The settings of `curvature_estimator` and `minimum_fit_points`.
template <typename NamedParameters>
Estimator_settings estimator_settings_from(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  return estimator_settings(choose_parameter(get_parameter(np, internal_np::curvature_estimator), Curvature_estimator::QUADRIC),
                            choose_parameter(get_parameter(np, internal_np::minimum_fit_points), std::size_t(0)));
}

// Step 2.2.1 on the state. `st.barrier_corner` holds the border, non-manifold, patch-border
// and sharp edges (from `g1_partition_on_arrays()` or `barrier_corners_of_patches()`); the
// sharp edges inside a patch that are no crease are dropped from it, then the records are
// estimated per vertex sector.
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag>
void estimate_curvatures_without_crossing_creases(Mesh_state& st, double crease_angle, const Estimator_settings& settings)
{
  mark_creases(st.arrays, st.normals, st.g1, crease_angle, shallow_crease_angle, st.barrier_corner);
  estimate_curvatures_on_arrays<ConcurrencyTag>(st.arrays, st.g1, st.barrier_corner, st.normals, st.areas, settings,
                                                st.curvatures, st.corner_record, &st.records_shared_across_edges);
}

// What the free functions of the steps after G1 share: the state of a mesh whose patches are
// given by a face map, with the nodal curvatures estimated in them.
template <typename ConcurrencyTag, typename PolygonMesh, typename FacePatchIdMap, typename NamedParameters>
void build_state_from_patches(const PolygonMesh& pmesh, FacePatchIdMap face_patch_id_map, const NamedParameters& np,
                              Mesh_state& st)
{
  build_arrays_from_parameters(pmesh, np, st.arrays);
  compute_newell_normals<ConcurrencyTag>(st.arrays, st.normals, &st.areas);
  read_face_patches(pmesh, face_patch_id_map, np, st.arrays.number_of_faces, st.g1);
  st.number_of_g1_patches = 0;
  for(Index p : st.g1) st.number_of_g1_patches = (std::max)(st.number_of_g1_patches, std::size_t(p) + 1);
  const double crease_angle = read_dihedral_angle_threshold(np);
  st.barrier_corner = barrier_corners_of_patches(st.arrays, st.normals, st.g1, crease_angle);
  estimate_curvatures_without_crossing_creases<ConcurrencyTag>(st, crease_angle, estimator_settings_from(np));
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningRef
 *
 * \brief estimates the nodal curvatures of every vertex within every patch it belongs to
 * (paper, section 2.2.1).
 *
 * The neighbourhood of vertex `v` in patch `P` starts with the vertices of the faces of `P`
 * incident to `v` (the 1-ring; the 2-ring for the degree-4 estimators), and grows ring by
 * ring, never leaving `P` and never crossing a sharp edge, while it has too few points or the fit is ill-conditioned.
 * Where the quadric is poorly posed (the two rows of nodes of a sliver strip) or its patch offers
 * fewer than 6 distinct points, the default estimator takes the normal-curvature fit about the
 * angle-weighted normal (manual, "Sliver neighbourhoods"); a vertex with fewer than two distinct
 * neighbour directions gets an invalid record (`Curvature_record::valid == false`, NaN
 * curvatures). The other estimators need 6 distinct points; the quartic estimator falls back to
 * the quadric on patches too small for degree 4.
 *
 * \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
 *         `CGAL::Parallel_if_available_tag` (the default); results are identical
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam FacePatchIdMap a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and an integral value type (for example the output of `g1_partition()`)
 * \tparam NamedParameters a sequence of named parameters
 *
 * \param pmesh the polygon mesh
 * \param face_patch_id_map the patch of each face
 * \param np an optional sequence of named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{curvature_estimator}
 *     \cgalParamDescription{the estimator}
 *     \cgalParamType{`Curvature_estimator`}
 *     \cgalParamDefault{`Curvature_estimator::QUADRIC`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_fit_points}
 *     \cgalParamDescription{the number of neighbours (the vertex excluded) below which the neighbourhood grows by one more ring}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{6 for the degree-2 estimators, 18 for the degree-4 ones}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{dihedral_angle_threshold}
 *     \cgalParamDescription{edges whose normal angle exceeds it, in degrees, are barriers like patch borders:
 *       a vertex on such an edge inside a patch (an open crease) gets one record per side, and no neighbourhood crosses it}
 *     \cgalParamType{`double`, in [0, 180]; 180 makes only patch borders barriers}
 *     \cgalParamDefault{30 (the default of `g1_partition()`)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and a 3D point as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map}
 *     \cgalParamDescription{a property map associating to each vertex of `pmesh` a unique index between 0 and `num_vertices(pmesh) - 1`; records are addressed by it}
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
 * \returns the records, one per (vertex, patch) pair, and one per side of an open crease
 * \throws Invalid_input if `pmesh` has no face, a coordinate is not finite or a patch id is negative
 */
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PolygonMesh,
          typename FacePatchIdMap, typename NamedParameters = parameters::Default_named_parameters>
Patch_curvatures estimate_patch_vertex_curvatures(const PolygonMesh& pmesh, FacePatchIdMap face_patch_id_map,
                                                  const NamedParameters& np = parameters::default_values())
{
  internal::Mesh_state st;
  internal::build_state_from_patches<ConcurrencyTag>(pmesh, face_patch_id_map, np, st);
  return std::move(st.curvatures);
}

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief one record per vertex, for outputs that want a single value per vertex: the record
 * of the patch with the most faces around the vertex (the lowest such patch id on ties), or
 * `nullptr` if the vertex has no face or that record is not valid.
 *
 * \tparam PolygonMesh a model of `FaceListGraph` with an internal vertex index map
 * \tparam FacePatchIdMap a model of `ReadablePropertyMap` with `face_descriptor` as key type
 * \param pmesh the mesh the records were computed on
 * \param face_patch_id_map the patch id of each face, as given to `estimate_patch_vertex_curvatures()`
 * \param curvatures records computed by `estimate_patch_vertex_curvatures()` with the same patches
 */
template <typename PolygonMesh, typename FacePatchIdMap>
std::vector<const Curvature_record*> dominant_patch_records(const PolygonMesh& pmesh, FacePatchIdMap face_patch_id_map,
                                                            const Patch_curvatures& curvatures)
{
  const auto vim = get(CGAL::vertex_index, pmesh);
  std::vector<std::uint32_t> faces_around(curvatures.records().size(), 0);
  for(auto f : faces(pmesh))
  {
    const std::size_t patch = std::size_t(get(face_patch_id_map, f));
    for(auto v : vertices_around_face(halfedge(f, pmesh), pmesh))
    {
      const std::size_t vi = std::size_t(get(vim, v));
      if(vi >= curvatures.number_of_vertices()) throw Invalid_input("dominant_patch_records(): the records are for another mesh");
      const Curvature_record* r = curvatures.find(vi, patch);
      if(r != nullptr) ++faces_around[std::size_t(r - curvatures.records().data())];
    }
  }
  std::vector<const Curvature_record*> out(curvatures.number_of_vertices(), nullptr);
  for(std::size_t v = 0; v < out.size(); ++v)
  {
    std::uint32_t best = 0;
    std::size_t best_record = 0;
    for(std::size_t i = curvatures.first_record(v); i < curvatures.first_record(v + 1); ++i)
      if(faces_around[i] > best) { best = faces_around[i]; best_record = i; }
    if(best > 0 && curvatures.records()[best_record].valid) out[v] = &curvatures.records()[best_record];
  }
  return out;
}

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_VERTEX_CURVATURES_H
