// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading meshes with their input order kept, and writing partitions: labels, PLY with a
// per-face `patch` property and colours, OFF with face colours. Every output is written to
// a temporary file next to the target and renamed into place, so that a failed or
// interrupted run never leaves a half-written file and never touches the input.

#ifndef CGAL_SURFACE_PARTITIONING_IO_POLYGON_MESH_IO_H
#define CGAL_SURFACE_PARTITIONING_IO_POLYGON_MESH_IO_H

#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/IO/polygon_list.h>
#include <CGAL/Surface_partitioning/IO/write_atomically.h>
#include <CGAL/Surface_partitioning/IO/abaqus_inp.h>
#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/gmsh_msh.h>
#include <CGAL/Surface_partitioning/IO/vtk.h>
#include <CGAL/Surface_partitioning/IO/internal/file_scanner.h>
#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <type_traits>
#include <unistd.h>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// the extension of `path` with its dot, in lower case (empty if there is none)
inline std::string file_extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string();
  return internal::lower_case(path.substr(dot));
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief what `read_polygon_mesh_in_order()` found in the input file.
 */
struct Input_summary
{
  std::size_t number_of_points = 0;             ///< vertices of the file
  std::size_t number_of_polygons = 0;           ///< faces of the file
  std::size_t number_of_triangles = 0;          ///< faces with 3 corners
  std::size_t number_of_quads = 0;              ///< faces with 4 corners
  std::size_t number_of_other_polygons = 0;     ///< faces with more corners
  std::size_t number_of_non_manifold_edges = 0; ///< edges of more than two faces (split into borders)
  std::size_t number_of_dropped_faces = 0;      ///< faces with fewer than 3 distinct vertices
  std::size_t number_of_reoriented_faces = 0;   ///< faces flipped to make the orientation consistent
  std::size_t number_of_duplicated_vertices = 0;///< vertices duplicated to make the mesh manifold
  /// `face_of_polygon[i]`: the mesh face index of input face i, or -1 if it was dropped
  std::vector<long> face_of_polygon;
  /// the input polygons (as read), for writing outputs in input order
  Polygon_list polygons;
  /// the input points
  std::vector<std::array<double, 3>> points;
  /// `vertex_of_point[i]`: the mesh vertex of input point i, when `read_polygon_mesh_in_local_order()`
  /// renumbered them; empty when mesh vertex i is input point i
  std::vector<std::uint32_t> vertex_of_point;
  /// the mesh vertex of input point `i`
  std::size_t mesh_vertex(std::size_t i) const { return vertex_of_point.empty() ? i : vertex_of_point[i]; }

  /// \name Finite element input (`.msh`, `.vtk`, `.vtu`, `.inp`)
  /// @{
  std::string format;                         ///< the input's extension without the dot, lower case
  std::shared_ptr<const FE_model> fe_model;   ///< the model read, or null for surface formats
  bool from_volume = false;                   ///< the polygons bound volume elements
  std::size_t number_of_volume_elements = 0;  ///< volume elements of the model
  std::size_t number_of_ignored_elements = 0; ///< points, lines, and surface elements next to volumes
  std::vector<long long> point_ids;           ///< the model's node id of each point (index + 1 for surface formats)
  std::vector<long long> polygon_element_ids; ///< the model's element id of each polygon (index + 1 for surface formats)
  std::vector<std::int8_t> polygon_local_faces; ///< face of that element from 0 (Abaqus order), -1 for surface elements
  /// @}

  /// frees what only `write_partitioned_mesh()` reads: `points`, `point_ids`,
  /// `polygon_element_ids`, `polygon_local_faces`, `fe_model`, and `polygons` unless faces were
  /// dropped (`labels_in_input_order()` labels those from their neighbours). The counts and the
  /// maps stay. For callers that only want labels: the tool's `partition --labels` on a
  /// 2M-face part holds about 80 MB less at its peak. Writing the mesh afterwards throws.
  void release_input_geometry()
  {
    std::vector<std::array<double, 3>>().swap(points);
    std::vector<long long>().swap(point_ids);
    std::vector<long long>().swap(polygon_element_ids);
    std::vector<std::int8_t>().swap(polygon_local_faces);
    fe_model.reset();
    if(number_of_dropped_faces == 0) polygons = Polygon_list();
    geometry_released = true;
  }
  /// whether `release_input_geometry()` was called
  bool geometry_released = false;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The read's loops run in parallel (with TBB) on soups of at least this many items; below, a
// parallel loop's start costs more than the loop gains (the 20k torus's read: 2.2 -> 2.0 ms,
// the minimum of six alternated runs of 200 reads).
// Results never depend on it; the tests set it to 0, to run every loop in parallel.
inline std::size_t& read_in_parallel_from()
{
  static std::size_t items = std::size_t(1) << 17;
  return items;
}

// f(begin, end) over [0, n), in parallel blocks for large n
template <typename Function>
void read_loop(std::size_t n, const Function& f)
{
  if(n < read_in_parallel_from()) f(std::size_t(0), n);
  else CGAL::Surface_partitioning::internal::for_each_index<CGAL::Parallel_if_available_tag>(n, f);
}

// f(i) for each of `tasks` independent tasks over `items` items in all, in parallel for many items
template <typename Function>
void read_tasks(std::size_t tasks, std::size_t items, const Function& f)
{
  if(items < read_in_parallel_from())
    for(std::size_t i = 0; i < tasks; ++i) f(i);
  else CGAL::Surface_partitioning::internal::for_each_task<CGAL::Parallel_if_available_tag>(tasks, f);
}

// The lines of [b, e) (the last one may lack its newline), and whether one of them starts with
// a blank, a control character, a byte above 127, or '#', or is empty: a line that may not be a
// record. 16 bytes a step with SSE2 (a byte loop was 47 % of the read by lines); the newlines
// are summed per byte lane, since a popcount is a library call without -mpopcnt.
inline void count_lines(const char* b, const char* e, std::size_t& lines, bool& odd_start)
{
  auto odd = [](char c) { return static_cast<signed char>(c) <= ' ' || c == '#'; };
  lines = 0;
  odd_start = false;
  if(b == e) return;
  bool after_newline = true; // the chunk starts a line
  const char* q = b;
#ifdef __SSE2__
  const __m128i newline = _mm_set1_epi8('\n'), above_space = _mm_set1_epi8(' ' + 1), hash = _mm_set1_epi8('#');
  const __m128i zero = _mm_setzero_si128();
  __m128i lane_lines = zero; // newlines per byte lane, at most 255 steps before they are summed
  unsigned steps = 0, odd_starts = 0;
  auto sum_lanes = [&] {
    const __m128i sums = _mm_sad_epu8(lane_lines, zero);
    lines += std::size_t(_mm_cvtsi128_si32(sums)) + std::size_t(_mm_extract_epi16(sums, 4));
    lane_lines = zero;
    steps = 0;
  };
  for(; e - q >= 16; q += 16)
  {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
    const __m128i is_newline = _mm_cmpeq_epi8(v, newline);
    const unsigned nl = unsigned(_mm_movemask_epi8(is_newline));
    const unsigned odd_bytes = unsigned(_mm_movemask_epi8(_mm_or_si128(_mm_cmplt_epi8(v, above_space), _mm_cmpeq_epi8(v, hash))));
    odd_starts |= ((nl << 1) | unsigned(after_newline)) & odd_bytes; // the bytes that start a line
    after_newline = (nl >> 15) & 1u;
    lane_lines = _mm_sub_epi8(lane_lines, is_newline);
    if(++steps == 255) sum_lanes();
  }
  sum_lanes();
  odd_start = (odd_starts & 0xffffu) != 0;
#endif
  for(; q < e; ++q)
  {
    if(after_newline && odd(*q)) odd_start = true;
    after_newline = *q == '\n';
    lines += after_newline;
  }
  if(e[-1] != '\n') ++lines; // the file's last line, without its newline
}

// The OFF records after the counts, read line by line in chunks of about `chunk_bytes`, in
// parallel. The 2M torus's OFF: 162 ms sequentially, 146 ms by lines on one thread, 100 ms on
// two (the minimum of three reads in one process). It takes the files that nearly every writer
// makes: after the counts' line, one record per line, with blank and comment lines between
// them. At anything else it returns false: a record that goes on to the next line, a comment
// inside a record, a sign, a number std::from_chars does not take, an index beyond 32 bits,
// too few records. The sequential reader then reads the records again, and gives the same
// points and polygons, or the same error (tested). What a line holds after its record is
// skipped, as the sequential reader skips it. `Point` is default-constructible.
template <typename Point>
bool read_off_records_by_lines(const char* p, const char* end, std::size_t nv, std::size_t nf, std::size_t chunk_bytes,
                               std::vector<Point>& points, Polygon_list& polygons)
{
  typedef Polygon_list::Index I;
  auto is_blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  auto line_end = [&](const char* q) {
    const void* nl = std::memchr(q, '\n', std::size_t(end - q));
    return nl ? static_cast<const char*>(nl) : end;
  };
  auto next_line = [&](const char* q) { // the start of the line after q's, or the end
    const char* nl = line_end(q);
    return nl < end ? nl + 1 : end;
  };
  // the rest of the counts' line: nothing, or a comment
  {
    const char* q = p;
    while(q < end && is_blank(*q)) ++q;
    if(q < end && *q != '\n' && *q != '#') return false;
    p = next_line(q);
  }
  // chunks of whole lines
  const std::size_t length = std::size_t(end - p);
  const std::size_t n_chunks = (std::max)(std::size_t(1), (std::min)(length / (std::max)(chunk_bytes, std::size_t(1)), std::size_t(4096)));
  std::vector<const char*> chunk_begin(n_chunks + 1, end);
  chunk_begin[0] = p;
  for(std::size_t i = 1; i < n_chunks; ++i) chunk_begin[i] = next_line((std::max)(chunk_begin[i - 1], p + length / n_chunks * i));
  // the first non-blank character of a record line, or null for a blank or comment line
  auto record_start = [&](const char* q, const char* nl) -> const char* {
    while(q < nl && is_blank(*q)) ++q;
    return (q == nl || *q == '#') ? nullptr : q;
  };
  // pass 1: the records of each chunk. Every line is a record unless it starts with a blank or
  // '#', or is empty: count_lines() counts the lines and sees such starts; only a chunk with
  // such lines is looked at line by line.
  std::vector<std::size_t> first_record(n_chunks + 1, 0);
  read_tasks(n_chunks, nv + nf, [&](std::size_t c) {
    const char* b = chunk_begin[c];
    const char* e = chunk_begin[c + 1];
    if(b == e) return;
    std::size_t lines = 0;
    bool odd_start = false;
    count_lines(b, e, lines, odd_start);
    if(!odd_start) { first_record[c + 1] = lines; return; }
    std::size_t records = 0;
    for(const char* q = b; q < e; q = next_line(q)) records += record_start(q, line_end(q)) != nullptr;
    first_record[c + 1] = records;
  });
  for(std::size_t c = 0; c < n_chunks; ++c) first_record[c + 1] += first_record[c];
  if(first_record[n_chunks] < nv + nf) return false;

  // pass 2: vertices in place; each chunk's faces in its own arrays, joined after. A record is
  // read up to its line's end, which is then looked for only if something follows the record.
  points.assign(nv, Point());
  std::vector<std::vector<I>> chunk_corners(n_chunks), chunk_ends(n_chunks);
  std::vector<char> taken(n_chunks, 1);
  read_tasks(n_chunks, nv + nf, [&](std::size_t c) {
    std::size_t r = first_record[c];
    if(r >= nv + nf) return;
    const char* const e = chunk_begin[c + 1];
    std::vector<I>& corners = chunk_corners[c];
    std::vector<I>& ends = chunk_ends[c];
    if(first_record[c + 1] > nv)
    {
      const std::size_t faces = (std::min)(first_record[c + 1], nv + nf) - (std::max)(first_record[c], nv);
      ends.reserve(faces);
      corners.reserve(3 * faces);
    }
    auto number = [&](const char*& q, double& x) {
      while(q < e && is_blank(*q)) ++q;
      if(q == e || *q == '\n' || *q == '+') return false;
      const auto parsed = std::from_chars(q, e, x);
      q = parsed.ptr;
      return parsed.ec == std::errc();
    };
    auto index = [&](const char*& q, std::uint64_t& v) {
      while(q < e && is_blank(*q)) ++q;
      if(q == e || *q < '0' || *q > '9') return false;
      v = 0;
      for(; q < e && *q >= '0' && *q <= '9'; ++q)
        if((v = v * 10 + std::uint64_t(*q - '0')) > Polygon_list::MAX_INDEX) return false;
      return true;
    };
    for(const char* q = chunk_begin[c]; q < e && r < nv + nf;)
    {
      while(q < e && is_blank(*q)) ++q;
      if(q < e && *q == '\n') { ++q; continue; }
      if(q < e && *q == '#') { q = next_line(q); continue; }
      if(q == e) break;
      if(r < nv)
      {
        double x, y, z;
        if(!number(q, x) || !number(q, y) || !number(q, z)) { taken[c] = 0; return; }
        points[r] = Point(x, y, z);
      }
      else
      {
        std::uint64_t k, v;
        if(!index(q, k) || k > 1000000) { taken[c] = 0; return; }
        for(std::uint64_t j = 0; j < k; ++j)
        {
          if(!index(q, v)) { taken[c] = 0; return; }
          corners.push_back(I(v));
        }
        ends.push_back(I(corners.size()));
      }
      ++r;
      // the rest of the line
      while(q < e && is_blank(*q)) ++q;
      q = (q < e && *q == '\n') ? q + 1 : next_line(q);
    }
  });
  if(std::find(taken.begin(), taken.end(), 0) != taken.end()) return false;
  std::vector<std::size_t> first_corner(n_chunks + 1, 0);
  for(std::size_t c = 0; c < n_chunks; ++c) first_corner[c + 1] = first_corner[c] + chunk_corners[c].size();
  if(first_corner[n_chunks] > Polygon_list::MAX_INDEX) return false;
  std::vector<I> starts(nf + 1, 0), corners(first_corner[n_chunks]);
  read_tasks(n_chunks, nv + nf, [&](std::size_t c) {
    std::copy(chunk_corners[c].begin(), chunk_corners[c].end(), corners.begin() + std::ptrdiff_t(first_corner[c]));
    const std::size_t first_face = first_record[c] > nv ? first_record[c] - nv : 0;
    for(std::size_t i = 0; i < chunk_ends[c].size(); ++i) starts[first_face + i + 1] = I(first_corner[c] + chunk_ends[c][i]);
    std::vector<I>().swap(chunk_corners[c]);
  });
  polygons = Polygon_list::from_arrays(std::move(starts), std::move(corners));
  return true;
}

// The chunk size that read_off_soup() gives read_off_records_by_lines(): about eight chunks per
// thread, for balance; files under 256 kB are read sequentially.
inline std::size_t off_chunk_bytes(std::size_t file_size)
{
  if(file_size < (std::size_t(1) << 18)) return 0;
  return (std::max)(std::size_t(1) << 16, file_size / (8 * CGAL::Surface_partitioning::internal::number_of_threads()));
}

// A strict, fast OFF reader (measured 2.4 s -> 0.3 s for 2M faces against CGAL::IO's):
// "OFF" header, counts, nv lines "x y z [extra]", nf lines "k i0 .. ik-1 [colour]".
// Comments (#) and blank lines are skipped. Throws Invalid_input on anything else,
// including counts that the file is too small to hold (no giant allocation first).
// `chunk_bytes`: 0 reads the records sequentially, any other size tries
// read_off_records_by_lines() with it first; by default off_chunk_bytes(). Returns whether
// the records were read by lines.
template <typename Point>
bool read_off_soup(const std::string& path, std::vector<Point>& points, Polygon_list& polygons,
                   std::size_t chunk_bytes = std::size_t(-1))
{
  const File_bytes text(path);
  const char* p = text.data();
  const char* end = p + text.size();
  auto skip_space = [&]() {
    for(;;)
    {
      while(p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
      if(p < end && *p == '#') { while(p < end && *p != '\n') ++p; continue; }
      return;
    }
  };
  auto skip_line = [&]() { while(p < end && *p != '\n') ++p; };
  auto fail = [&](const std::string& what) { throw Invalid_input(path + ": " + what); };
  auto read_count = [&](const char* what) -> std::size_t {
    skip_space();
    std::size_t v = 0;
    const char* b = p;
    while(p < end && *p >= '0' && *p <= '9') { v = v * 10 + std::size_t(*p - '0'); ++p; if(v > (std::size_t(1) << 40)) fail(std::string(what) + " is too large"); }
    if(p == b) fail(std::string("expected ") + what + (p >= end ? " (the file is truncated)" : ""));
    return v;
  };
  auto read_double = [&]() -> double {
    skip_space();
    if(p >= end) fail("truncated vertex coordinates");
    double v = 0.;
    const char* b = (*p == '+') ? p + 1 : p; // from_chars takes no leading '+'
    const auto r = std::from_chars(b, end, v);
    if(r.ec == std::errc::invalid_argument)
    {
      // nan / inf spellings that from_chars does not take: strtod on a bounded copy
      const std::string token(b, std::find_if(b, end, [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }));
      char* e = nullptr;
      v = std::strtod(token.c_str(), &e);
      if(e == token.c_str()) fail("malformed vertex coordinate");
      p = b + (e - token.c_str());
      return v;
    }
    if(r.ec == std::errc::result_out_of_range) fail("vertex coordinate out of range");
    p = r.ptr;
    return v;
  };
  skip_space();
  if(end - p < 3 || std::string(p, 3) != "OFF") fail("not an OFF file (missing the OFF header)");
  p += 3;
  const std::size_t nv = read_count("the vertex count"), nf = read_count("the face count");
  read_count("the edge count");
  // each vertex line needs at least 6 bytes and each face line 8: refuse impossible counts
  if(nv > text.size() / 6 + 1 || nf > text.size() / 8 + 1)
    fail("declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces, more than the file can hold");
  if(chunk_bytes == std::size_t(-1)) chunk_bytes = off_chunk_bytes(text.size());
  if(chunk_bytes != 0 && read_off_records_by_lines(p, end, nv, nf, chunk_bytes, points, polygons)) return true;
  points.clear();
  points.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    const double x = read_double(), y = read_double(), z = read_double();
    points.emplace_back(x, y, z);
    skip_line();
  }
  polygons.clear();
  polygons.reserve(nf, 3 * nf);
  for(std::size_t i = 0; i < nf; ++i)
  {
    const std::size_t k = read_count("a face size");
    if(k > 1000000) fail("face " + std::to_string(i) + " declares " + std::to_string(k) + " vertices");
    for(std::size_t j = 0; j < k; ++j)
    {
      skip_space();
      if(p < end && *p == '-') fail("face " + std::to_string(i) + " has a negative vertex index");
      const std::size_t v = read_count("a vertex index");
      // 32-bit storage: an index this large is out of range for any mesh that fits (the
      // same message as the range check of soup_to_mesh_in_order())
      if(v > Polygon_list::MAX_INDEX)
        fail("face " + std::to_string(i) + " has vertex index " + std::to_string(v) + " out of range (" +
             std::to_string(nv) + " vertices)");
      polygons.push_corner(Polygon_list::Index(v));
    }
    polygons.end_polygon();
    skip_line();
  }
  return false;
}

// Whether a polygon soup is already a consistently oriented, manifold polygon mesh: every
// edge is used at most twice, in opposite directions, and the faces around each vertex form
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
inline Soup_topology soup_topology(std::size_t number_of_points, std::vector<std::uint32_t> corner_start,
                                   std::vector<std::uint32_t> corner_vertex)
{
  typedef std::uint32_t I;
  Soup_topology t;
  if(number_of_points >= Soup_topology::NO_CORNER) throw Invalid_input("the mesh has more than 4 billion vertices");
  t.corner_start = std::move(corner_start);
  t.corner_vertex = std::move(corner_vertex);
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
  Soup_defects& d = t.defects;
  d.non_manifold_edges = non_manifold_edges;
  d.inconsistent_edges = inconsistent_edges;
  if(d.non_manifold_edges || d.inconsistent_edges) return t;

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
    if(walked == nc) return t; // no non-manifold vertex
  }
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
  d.non_manifold_vertices = non_manifold_vertices;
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

/// \cond SKIP_IN_MANUAL
namespace internal {

template <typename Mesh>
Input_summary read_polygon_mesh(const std::string& path, Mesh& mesh, bool local_order)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  Input_summary s;
  struct stat st;
  if(::stat(path.c_str(), &st) != 0) throw Invalid_input(path + ": no such file");
  if(S_ISDIR(st.st_mode)) throw Invalid_input(path + ": is a directory, not a mesh file");
  const std::string ext = file_extension(path);
  const bool fe_format = ext == ".msh" || ext == ".vtk" || ext == ".vtu" || ext == ".inp";
  if(ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl" && !fe_format)
    throw Invalid_input(path + ": unknown format '" + ext + "' (expected .off, .obj, .ply, .stl, .msh, .vtk, .vtu or .inp)");
  s.format = ext.substr(1);

  std::vector<Point> points;
  Polygon_list polygons;
  if(ext == ".off")
    internal::read_off_soup(path, points, polygons);
  else if(fe_format)
  {
    std::shared_ptr<FE_model> model = std::make_shared<FE_model>(
      ext == ".msh" ? read_gmsh_msh(path) : ext == ".vtk" ? read_vtk_legacy(path) : ext == ".vtu" ? read_vtu(path) : read_abaqus_inp(path));
    FE_surface surface = extract_boundary_surface(*model, path);
    s.from_volume = surface.from_volume;
    s.number_of_volume_elements = model->number_of_volume_elements();
    s.number_of_ignored_elements = model->number_of_ignored_elements + surface.number_of_ignored_surface_elements;
    for(std::size_t n : surface.point_node) s.point_ids.push_back(model->node_ids[n]);
    for(std::size_t e : surface.face_element) s.polygon_element_ids.push_back(model->element_ids[e]);
    s.polygon_local_faces = std::move(surface.face_local_face);
    for(const auto& x : surface.points) points.emplace_back(x[0], x[1], x[2]);
    polygons = internal::polygon_list_from(path, surface.polygons);
    s.fe_model = std::move(model);
  }
  else
  {
    std::vector<std::vector<std::size_t>> soup;
    bool ok = false;
    try { ok = CGAL::IO::read_polygon_soup(path, points, soup, CGAL::parameters::verbose(false)); }
    catch(const std::exception& e) { throw Invalid_input(path + ": cannot be read (" + e.what() + ")"); }
    if(!ok) throw Invalid_input(path + ": cannot be read as " + ext.substr(1) + " (malformed or truncated)");
    polygons = internal::polygon_list_from(path, soup);
  }
  internal::soup_to_mesh_in_order(path, std::move(points), std::move(polygons), &mesh, s, local_order);
  return s;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads OFF, OBJ, PLY or STL into `mesh` (a `CGAL::Surface_mesh`), keeping the input
 * order: mesh face i comes from the i-th kept input face, and mesh vertex i is input vertex
 * i (vertices duplicated to repair non-manifold spots come after).
 *
 * Repairs: repeated consecutive indices are removed; faces left with fewer than 3 distinct
 * vertices are dropped (`face_of_polygon` says -1); orientation is made consistent and
 * non-manifold edges and vertices are split by `CGAL::Polygon_mesh_processing::orient_polygon_soup()`.
 * \throws Invalid_input naming the file and the problem: unreadable or unknown format,
 * no faces, an index out of range, a non-finite coordinate
 */
template <typename Mesh>
Input_summary read_polygon_mesh_in_order(const std::string& path, Mesh& mesh)
{
  return internal::read_polygon_mesh(path, mesh, false);
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads like `read_polygon_mesh_in_order()`, with the same checks, repairs and
 * errors, but when the file numbers its vertices far from locally (a shuffled file of at
 * least 65536 vertices), the mesh's vertices follow a space-filling curve and its faces
 * follow their vertices. Every later stage then finds a face's neighbours close in memory.
 * `face_of_polygon` and `vertex_of_point` map the input to the mesh, so that
 * `labels_in_input_order()` and `write_partitioned_mesh()` still work in input order. The
 * partition of a renumbered mesh may differ from that of the file's order where ties are
 * broken by face order.
 *
 * Renumbering needs the direct build: for a `Mesh` other than `CGAL::Surface_mesh`, and for
 * files that need repairs, this is `read_polygon_mesh_in_order()`.
 * \throws Invalid_input as `read_polygon_mesh_in_order()`
 */
template <typename Mesh>
Input_summary read_polygon_mesh_in_local_order(const std::string& path, Mesh& mesh)
{
  return internal::read_polygon_mesh(path, mesh, true);
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief builds `mesh` (a `CGAL::Surface_mesh`) from a polygon soup with the checks and
 * repairs of `read_polygon_mesh_in_order()`, keeping the order: mesh face i comes from the
 * i-th kept polygon, mesh vertex i is point i. For callers that hold arrays (the Python
 * module, meshes made in memory by a mesher).
 * \param points the points (moved in)
 * \param polygons the polygons, indices into `points` from 0 (moved in)
 * \param mesh receives the mesh (cleared first)
 * \param source names the input in the messages
 * \returns the counts and repairs, as for a file (`format` is "soup")
 * \throws Invalid_input naming `source` and the problem: no faces, an index out of range, a
 * non-finite coordinate, faces that cannot be assembled
 */
template <typename Mesh>
Input_summary polygon_soup_to_mesh_in_order(
  std::vector<typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type> points,
  std::vector<std::vector<std::size_t>> polygons, Mesh& mesh, const std::string& source = "the mesh")
{
  Input_summary s;
  s.format = "soup";
  internal::soup_to_mesh_in_order(source, std::move(points), internal::polygon_list_from(source, polygons), &mesh, s);
  return s;
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief the summary `polygon_soup_to_mesh_in_order()` returns, with the same checks and
 * repairs, without building a mesh: what `write_partitioned_mesh()` needs for a soup whose
 * labels are known.
 * \throws Invalid_input as `polygon_soup_to_mesh_in_order()`, except for the final assembly
 */
template <typename Point>
Input_summary summarize_polygon_soup(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons,
                                     const std::string& source = "the mesh")
{
  Input_summary s;
  s.format = "soup";
  internal::soup_to_mesh_in_order(source, std::move(points), internal::polygon_list_from(source, polygons),
                                  static_cast<void*>(nullptr), s);
  return s;
}

/// a distinct colour for each patch id (golden-ratio hues)
inline std::array<unsigned char, 3> patch_color(std::size_t id)
{
  const double h = std::fmod(0.61803398875 * double(id) + 0.1, 1.0) * 6.;
  const double s = 0.65, v = (id % 2) ? 0.95 : 0.8;
  const int i = int(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch(i % 6)
  {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  return {static_cast<unsigned char>(r * 255), static_cast<unsigned char>(g * 255), static_cast<unsigned char>(b * 255)};
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief optional arrays written next to the patch ids (`.vtu` output): each per input face
 * or per input point, in input order.
 */
struct Partition_fields
{
  std::vector<long> g1_labels;                                          ///< G1 patch of each input face
  std::vector<std::pair<std::string, std::vector<double>>> face_reals;  ///< e.g. mean curvature per face
  std::vector<std::pair<std::string, std::vector<double>>> point_reals; ///< e.g. k1, k2 per point
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_partition_output(const std::string& name, const Input_summary& in, const std::vector<long>& labels,
                                   const Partition_fields& fields)
{
  if(in.geometry_released) throw Invalid_input(name + ": the input geometry was released (release_input_geometry())");
  if(labels.size() != in.polygons.size()) throw Invalid_input(name + ": one label per input face is needed");
  if(!fields.g1_labels.empty() && fields.g1_labels.size() != in.polygons.size())
    throw Invalid_input(name + ": one G1 label per input face is needed");
  for(const auto& a : fields.face_reals)
    if(a.second.size() != in.polygons.size()) throw Invalid_input(name + ": field " + a.first + " needs one value per input face");
  for(const auto& a : fields.point_reals)
    if(a.second.size() != in.points.size()) throw Invalid_input(name + ": field " + a.first + " needs one value per input point");
}

inline std::size_t number_of_kept_faces(const Input_summary& in)
{
  std::size_t kept = 0;
  for(long f : in.face_of_polygon) kept += (f >= 0);
  return kept;
}

inline void write_partition_ply(std::ostream& out, const Input_summary& in, const std::vector<long>& labels)
{
  out << "ply\nformat binary_little_endian 1.0\ncomment Surface_partitioning patches\n"
      << "element vertex " << in.points.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << number_of_kept_faces(in) << "\nproperty list uchar int vertex_indices\nproperty int patch\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for(const auto& p : in.points) out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(double));
  for(std::size_t i = 0; i < in.polygons.size(); ++i)
  {
    if(in.face_of_polygon[i] < 0) continue;
    const unsigned char k = static_cast<unsigned char>(std::min<std::size_t>(in.polygons[i].size(), 255));
    out.write(reinterpret_cast<const char*>(&k), 1);
    for(std::size_t j = 0; j < k; ++j)
    {
      const std::int32_t v = static_cast<std::int32_t>(in.polygons[i][j]);
      out.write(reinterpret_cast<const char*>(&v), 4);
    }
    const std::int32_t id = static_cast<std::int32_t>(labels[i]);
    out.write(reinterpret_cast<const char*>(&id), 4);
    const auto c = patch_color(std::size_t(labels[i] < 0 ? 0 : labels[i]));
    out.write(reinterpret_cast<const char*>(c.data()), 3);
  }
}

inline void write_partition_off(std::ostream& out, const Input_summary& in, const std::vector<long>& labels)
{
  out.precision(17);
  out << "OFF\n" << in.points.size() << ' ' << number_of_kept_faces(in) << " 0\n";
  for(const auto& p : in.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(std::size_t i = 0; i < in.polygons.size(); ++i)
  {
    if(in.face_of_polygon[i] < 0) continue;
    out << in.polygons[i].size();
    for(std::size_t v : in.polygons[i]) out << ' ' << v;
    const auto c = patch_color(std::size_t(labels[i] < 0 ? 0 : labels[i]));
    out << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << '\n';
  }
}

// The kept faces of the input, with their labels and model ids, in input order (the FE formats).
struct Kept_faces
{
  std::vector<std::vector<std::size_t>> faces;
  std::vector<long> patch, g1;
  std::vector<long long> element_ids;
  std::vector<std::int8_t> local_faces;
  std::vector<std::size_t> input_index;

  Kept_faces(const Input_summary& in, const std::vector<long>& labels, const Partition_fields& fields)
  {
    for(std::size_t i = 0; i < in.polygons.size(); ++i)
    {
      if(in.face_of_polygon[i] < 0) continue;
      input_index.push_back(i);
      faces.push_back(in.polygons[i].to_vector());
      patch.push_back(labels[i]);
      element_ids.push_back(in.polygon_element_ids[i]);
      local_faces.push_back(in.polygon_local_faces[i]);
      if(!fields.g1_labels.empty()) g1.push_back(fields.g1_labels[i]);
    }
  }
};

inline void write_partition_msh(std::ostream& out, const Input_summary& in, const Kept_faces& k)
{
  // new elements for faces of volume elements; the model's tags for surface elements
  std::vector<long long> tags = k.element_ids;
  if(in.from_volume)
    for(std::size_t f = 0; f < tags.size(); ++f) tags[f] = (long long)f + 1;
  write_gmsh_msh(out, in.points, in.point_ids, k.faces, tags, k.patch);
}

inline void write_partition_vtu(std::ostream& out, const Input_summary& in, const Kept_faces& k,
                                const Partition_fields& fields)
{
  Vtu_fields vf;
  vf.cell_integers.emplace_back("patch", k.patch);
  if(!k.g1.empty()) vf.cell_integers.emplace_back("g1_patch", k.g1);
  for(const auto& a : fields.face_reals)
  {
    std::vector<double> v;
    for(std::size_t i : k.input_index) v.push_back(a.second[i]);
    vf.cell_reals.emplace_back(a.first, std::move(v));
  }
  vf.point_reals = fields.point_reals;
  write_vtu(out, in.points, k.faces, vf);
}

inline void write_partition_inp(std::ostream& out, const Input_summary& in, const Kept_faces& k)
{
  const FE_model* mesh_to_write = in.format == "inp" ? nullptr : in.fe_model.get();
  FE_model surface_model; // surface formats: the surface as S3/S4 shells
  if(!in.fe_model)
  {
    surface_model.nodes = in.points;
    surface_model.node_ids = in.point_ids;
    for(std::size_t f = 0; f < k.faces.size(); ++f)
    {
      if(k.faces[f].size() > 4) throw Invalid_input("an .inp mesh cannot hold polygons with more than 4 corners");
      surface_model.add_element(k.faces[f].size() == 3 ? Element_shape::TRIANGLE : Element_shape::QUADRILATERAL,
                                k.element_ids[f], k.faces[f]);
    }
    mesh_to_write = &surface_model;
  }
  write_abaqus_patches(out, mesh_to_write, in.point_ids, k.faces, k.element_ids, k.local_faces, k.patch);
}

inline bool is_partition_output_format(const std::string& format)
{
  return format == "ply" || format == "off" || format == "msh" || format == "vtu" || format == "inp";
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes the input surface (input order) with one label per input face to a stream,
 * in `format` (an extension without the dot, as for the file overload below: `ply`, `off`,
 * `msh`, `vtu` or `inp`). Open `out` in binary mode for `ply`. Dropped faces are omitted.
 * \throws Invalid_input on an unknown format or arrays of the wrong size
 */
inline void write_partitioned_mesh(std::ostream& out, const std::string& format, const Input_summary& in,
                                   const std::vector<long>& labels, const Partition_fields& fields = Partition_fields())
{
  internal::check_partition_output("output", in, labels, fields);
  if(format == "ply") return internal::write_partition_ply(out, in, labels);
  if(format == "off") return internal::write_partition_off(out, in, labels);
  if(!internal::is_partition_output_format(format))
    throw Invalid_input("unknown output format '" + format + "' (expected ply, off, msh, vtu or inp)");
  const internal::Kept_faces kept(in, labels, fields);
  if(format == "msh") internal::write_partition_msh(out, in, kept);
  else if(format == "vtu") internal::write_partition_vtu(out, in, kept, fields);
  else internal::write_partition_inp(out, in, kept);
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes the input surface (input order) with one label per input face. The format
 * follows the extension of `path`:
 * - `.ply`: binary, with a per-face `int patch` and `uchar red, green, blue`;
 * - `.off`: face colours;
 * - `.msh`: Gmsh 4.1, one physical surface group `patch_<id>` per patch, the model's node and
 *   element ids where the input had them (`write_gmsh_msh()`);
 * - `.vtu`: cell arrays `patch`, `g1_patch` and `fields`, for ParaView (`write_vtu()`);
 * - `.inp`: per patch a `*SURFACE` (faces of volume elements) or `*ELSET` (surface elements)
 *   and an `*NSET` named `PATCH_<id>`; unless the input was an `.inp` deck, the mesh itself
 *   is written first (`write_abaqus_patches()`).
 *
 * Dropped faces are omitted. The file is written atomically.
 * \throws Invalid_input on an unknown extension, arrays of the wrong size, or a failed write
 */
inline void write_partitioned_mesh(const std::string& path, const Input_summary& in, const std::vector<long>& labels,
                                   const Partition_fields& fields = Partition_fields())
{
  internal::check_partition_output(path, in, labels, fields);
  const std::string ext = file_extension(path);
  const std::string format = ext.empty() ? ext : ext.substr(1);
  if(!internal::is_partition_output_format(format))
    throw Invalid_input(path + ": unknown output format '" + ext + "' (expected .ply, .off, .msh, .vtu or .inp)");
  try
  {
    write_atomically(path, [&](std::ostream& out) { write_partitioned_mesh(out, format, in, labels, fields); },
                     format == "ply");
  }
  catch(const Invalid_input& e)
  {
    const std::string what = e.what();
    if(what.compare(0, path.size(), path) == 0) throw;
    throw Invalid_input(path + ": " + what);
  }
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief maps labels of mesh faces back to the input faces; a dropped input face takes the
 * label of the first kept face sharing one of its vertices (0 if none).
 * \tparam LabelRange a random access range of integral labels indexed by mesh face index,
 *         such as `std::vector<std::size_t>` or `Hybrid_partitioner::face_patches()`
 */
template <typename LabelRange>
std::vector<long> labels_in_input_order(const Input_summary& in, const LabelRange& mesh_face_labels)
{
  std::vector<long> out(in.face_of_polygon.size(), -1);
  for(std::size_t i = 0; i < out.size(); ++i)
    if(in.face_of_polygon[i] >= 0) out[i] = long(mesh_face_labels[std::size_t(in.face_of_polygon[i])]);
  if(std::find(out.begin(), out.end(), -1L) == out.end()) return out; // no dropped face
  std::vector<long> vertex_label((std::max)(in.number_of_points, in.points.size()), -1);
  for(std::size_t i = 0; i < out.size(); ++i)
    if(in.face_of_polygon[i] >= 0)
      for(std::size_t v : in.polygons[i])
        if(vertex_label[v] < 0) vertex_label[v] = out[i];
  for(std::size_t i = 0; i < out.size(); ++i)
    if(out[i] < 0)
    {
      out[i] = 0;
      for(std::size_t v : in.polygons[i])
        if(v < vertex_label.size() && vertex_label[v] >= 0) { out[i] = vertex_label[v]; break; }
    }
  return out;
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads a label file: one integer per line, as `write_labels()` writes and as the
 * `.labels` files of the ground-truth data are.
 * \throws Invalid_input if the file cannot be opened or holds anything but integers
 */
inline std::vector<long> read_labels(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw Invalid_input(path + ": cannot be opened");
  std::vector<long> labels;
  for(long x; in >> x;) labels.push_back(x);
  if(!in.eof()) throw Invalid_input(path + ": not a label file (one integer per line) near label " + std::to_string(labels.size()));
  return labels;
}

/// writes one integer per line, atomically
inline void write_labels(const std::string& path, const std::vector<long>& labels)
{
  write_atomically(path, [&](std::ostream& out) {
    std::string buffer;
    buffer.reserve(labels.size() * 4);
    for(long l : labels) { buffer += std::to_string(l); buffer += '\n'; }
    out << buffer;
  });
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_POLYGON_MESH_IO_H
