// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The checks and repairs of a polygon soup, then its mesh (soup_to_mesh_in_order()): indices
// in range, repeated indices removed, degenerate faces dropped, finite coordinates; a soup
// without defects is built directly (in local order when it is shuffled), the others through
// CGAL's orientation and repair of non-manifold spots.

#ifndef CGAL_SURFACE_PARTITIONING_IO_INTERNAL_SOUP_REPAIR_H
#define CGAL_SURFACE_PARTITIONING_IO_INTERNAL_SOUP_REPAIR_H

#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/IO/input_summary.h>
#include <CGAL/Surface_partitioning/IO/polygon_list.h>
#include <CGAL/Surface_partitioning/IO/internal/local_order.h>
#include <CGAL/Surface_partitioning/IO/internal/read_loops.h>
#include <CGAL/Surface_partitioning/IO/internal/soup_topology.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {
/// \cond SKIP_IN_MANUAL
namespace internal {

// The polygons of a vector, with the range check of soup_to_mesh_in_order() for indices that
// do not fit in 32 bits (those are out of range for any mesh that fits).
inline Polygon_list polygon_list_from(const std::string& path, const std::vector<std::vector<std::size_t>>& polygons)
{
  for(std::size_t i = 0; i < polygons.size(); ++i)
    for(std::size_t v : polygons[i])
      if(v > Polygon_list::MAX_INDEX)
        throw Invalid_input(path + ": face " + std::to_string(i) + " has vertex index " + std::to_string(v) + " out of range");
  return Polygon_list::from(polygons);
}

// Builds the mesh of cleaned polygons (`faces_in`: every index in range, 3 distinct vertices or
// more), repairing the orientation and non-manifold spots when needed; may append duplicated
// vertices to `points`. With Mesh = void, only the counts of `s` are set.
template <typename Mesh, typename Point>
void build_mesh_of_clean_soup(const std::string& path, std::vector<Point>& points, const Polygon_list& faces_in,
                              Mesh* mesh, Input_summary& s, bool local_order)
{
  if constexpr(std::is_same<Mesh, CGAL::Surface_mesh<Point>>::value)
    if(local_order && is_far_from_local(points.size(), faces_in) && build_mesh_in_local_order(points, faces_in, *mesh, s)) return;

  // Repair only what needs it: CGAL's orientation of soups is much slower than our check.
  {
    const internal::Soup_topology topology = internal::soup_topology(points.size(), faces_in);
    const internal::Soup_defects& defects = topology.defects;
    s.number_of_non_manifold_edges = defects.non_manifold_edges;
    if(defects.none())
    {
      if constexpr(std::is_same<Mesh, CGAL::Surface_mesh<Point>>::value) build_mesh_from_topology(points, topology, *mesh);
      else if constexpr(!std::is_void<Mesh>::value)
      {
        mesh->clear();
        const std::vector<std::vector<std::size_t>> faces = faces_in.to_vectors();
        CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, *mesh);
        if(num_faces(*mesh) != faces.size() || num_vertices(*mesh) < s.number_of_points)
          throw Invalid_input(path + ": the faces cannot be assembled into a surface mesh");
      }
      return;
    }
  }
  std::vector<std::vector<std::size_t>> faces = faces_in.to_vectors();
  {
    const std::vector<std::vector<std::size_t>> before = faces;
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, faces);
    s.number_of_duplicated_vertices = points.size() - s.number_of_points;
    for(std::size_t i = 0; i < faces.size(); ++i)
      if(faces[i].size() == before[i].size() && faces[i] != before[i]) ++s.number_of_reoriented_faces;
    if(!internal::soup_defects(points.size(), Polygon_list::from(faces)).none())
      throw Invalid_input(path + ": the faces cannot be assembled into a surface mesh");
  }
  if constexpr(!std::is_void<Mesh>::value)
  {
    mesh->clear();
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, *mesh);
    if(num_faces(*mesh) != faces.size() || num_vertices(*mesh) < s.number_of_points)
      throw Invalid_input(path + ": the faces cannot be assembled into a surface mesh");
  }
}

// Whether the cleaning in soup_to_mesh_in_order() would leave every polygon as it is: every
// index below `number_of_points`, 3 to 8 corners, no vertex twice. If so, the counts of
// triangles, quads and other polygons are set in `s`. In parallel.
inline bool polygons_are_clean(const Polygon_list& polygons, std::size_t number_of_points, Input_summary& s)
{
  std::atomic<bool> clean(true);
  std::atomic<std::size_t> triangles(0), quads(0);
  const std::vector<Polygon_list::Index>& starts = polygons.starts();
  const std::vector<Polygon_list::Index>& corners = polygons.corners();
  read_loop(polygons.size(), [&](std::size_t b, std::size_t e) {
    std::size_t block_triangles = 0, block_quads = 0;
    bool block_clean = true;
    for(std::size_t i = b; i < e && block_clean; ++i)
    {
      const std::size_t first = starts[i], k = starts[i + 1] - first;
      block_clean = k >= 3 && k <= 8;
      for(std::size_t j = 0; j < k && block_clean; ++j)
      {
        block_clean = corners[first + j] < number_of_points;
        for(std::size_t l = j + 1; l < k && block_clean; ++l) block_clean = corners[first + j] != corners[first + l];
      }
      block_triangles += k == 3;
      block_quads += k == 4;
    }
    if(!block_clean) clean = false;
    triangles += block_triangles;
    quads += block_quads;
  });
  if(!clean) return false;
  s.number_of_triangles = triangles;
  s.number_of_quads = quads;
  s.number_of_other_polygons = polygons.size() - triangles - quads;
  return true;
}

// The checks and repairs of read_polygon_mesh_in_order() and polygon_soup_to_mesh_in_order(),
// then the mesh; `path` names the input in messages. Ids not set by the FE readers are
// numbered from 1. With Mesh = void, only the summary is filled. With `local_order`, a
// Surface_mesh of a soup far from local and without defects is built renumbered.
template <typename Mesh, typename Point>
void soup_to_mesh_in_order(const std::string& path, std::vector<Point> points, Polygon_list polygons, Mesh* mesh,
                           Input_summary& s, bool local_order = false)
{
  s.number_of_points = points.size();
  s.number_of_polygons = polygons.size();
  if(polygons.empty()) throw Invalid_input(path + ": the mesh has no faces");
  auto finite = [&](std::size_t i) {
    return std::isfinite(CGAL::to_double(points[i].x())) && std::isfinite(CGAL::to_double(points[i].y())) &&
           std::isfinite(CGAL::to_double(points[i].z()));
  };
  std::atomic<bool> all_finite(true);
  read_loop(points.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      if(!finite(i)) { all_finite = false; return; }
  });
  for(std::size_t i = 0; i < points.size() && !all_finite; ++i) // the first one, for the message
    if(!finite(i)) throw Invalid_input(path + ": vertex " + std::to_string(i) + " has a non-finite coordinate");

  // Clean each polygon; keep the map from input face to kept face. `kept` is made only when a
  // polygon changes: most files need no cleaning, and the copy would add to the read's peak.
  // Those files are seen in one parallel pass first; any other goes through the loop below,
  // which names the first bad index (the 2M part's cleaning: 23 -> 4 ms).
  Polygon_list kept;
  bool kept_differs = false;
  std::size_t number_kept = 0;
  s.face_of_polygon.assign(polygons.size(), -1);
  if(polygons_are_clean(polygons, points.size(), s))
  {
    read_loop(polygons.size(), [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) s.face_of_polygon[i] = long(i);
    });
    number_kept = polygons.size();
  }
  else
  {
    std::vector<Polygon_list::Index> q;
    for(std::size_t i = 0; i < polygons.size(); ++i)
    {
      const Polygon_list::Polygon p = polygons[i];
      if(p.size() == 3) ++s.number_of_triangles;
      else if(p.size() == 4) ++s.number_of_quads;
      else ++s.number_of_other_polygons;
      q.clear();
      for(std::size_t v : p)
      {
        if(v >= points.size())
          throw Invalid_input(path + ": face " + std::to_string(i) + " has vertex index " + std::to_string(v) +
                              " out of range (" + std::to_string(points.size()) + " vertices)");
        if(q.empty() || q.back() != v) q.push_back(Polygon_list::Index(v));
      }
      while(q.size() > 1 && q.front() == q.back()) q.pop_back();
      bool repeated = false;
      if(q.size() <= 8) // FE faces: pairwise, without the sorted copy's allocation
        for(std::size_t j = 0; j < q.size() && !repeated; ++j)
          for(std::size_t k = j + 1; k < q.size() && !repeated; ++k) repeated = q[j] == q[k];
      else
      {
        std::vector<Polygon_list::Index> sorted = q;
        std::sort(sorted.begin(), sorted.end());
        repeated = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
      }
      const bool dropped = q.size() < 3 || repeated;
      if(!kept_differs && (dropped || q.size() != p.size())) // the first change: the polygons before it are kept as they are
      {
        kept_differs = true;
        kept.reserve(polygons.size(), polygons.number_of_corners());
        for(std::size_t j = 0; j < i; ++j) kept.push_back(polygons[j]);
      }
      if(dropped) { ++s.number_of_dropped_faces; continue; }
      s.face_of_polygon[i] = long(number_kept++);
      if(kept_differs) kept.push_back(q);
    }
  }
  if(number_kept == 0) throw Invalid_input(path + ": no face has 3 distinct vertices");
  s.polygons = std::move(polygons);
  const Polygon_list& faces = kept_differs ? kept : s.polygons;
  build_mesh_of_clean_soup(path, points, faces, mesh, s, local_order);

  // The summary's copies, made after the mesh so that they do not add to the read's peak.
  s.points.resize(s.number_of_points);
  read_loop(s.number_of_points, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      s.points[i] = {CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()), CGAL::to_double(points[i].z())};
  });
  if(s.point_ids.empty()) // surface formats: ids from 1, as the FE formats number their nodes
  {
    s.point_ids.resize(s.number_of_points);
    read_loop(s.number_of_points, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) s.point_ids[i] = (long long)i + 1;
    });
  }
  if(s.polygon_element_ids.empty())
  {
    s.polygon_element_ids.resize(s.number_of_polygons);
    read_loop(s.number_of_polygons, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) s.polygon_element_ids[i] = (long long)i + 1;
    });
    s.polygon_local_faces.assign(s.number_of_polygons, std::int8_t(-1));
  }
}

} // namespace internal
/// \endcond
} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_INTERNAL_SOUP_REPAIR_H
