// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The OFF reader: the records read by lines in parallel chunks where the file allows it, else
// by the strict sequential reader; the format's comments, blank lines and colours accepted.

#ifndef CGAL_SURFACE_PARTITIONING_IO_INTERNAL_OFF_READER_H
#define CGAL_SURFACE_PARTITIONING_IO_INTERNAL_OFF_READER_H

#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/IO/polygon_list.h>
#include <CGAL/Surface_partitioning/IO/internal/file_scanner.h>
#include <CGAL/Surface_partitioning/IO/internal/read_loops.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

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
// The lines of an OFF file's records, for read_off_records_by_lines().
struct Off_lines
{
  const char* end;
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  const char* line_end(const char* q) const
  {
    const void* nl = std::memchr(q, '\n', std::size_t(end - q));
    return nl ? static_cast<const char*>(nl) : end;
  }
  // the start of the line after q's, or the end
  const char* next_line(const char* q) const
  {
    const char* nl = line_end(q);
    return nl < end ? nl + 1 : end;
  }
  // the first non-blank character of a record line, or null for a blank or comment line
  static const char* record_start(const char* q, const char* nl)
  {
    while(q < nl && is_blank(*q)) ++q;
    return (q == nl || *q == '#') ? nullptr : q;
  }
  // up to 4096 chunks of whole lines from p on, of about `chunk_bytes`; chunk i is [begin[i], begin[i + 1])
  std::vector<const char*> chunks(const char* p, std::size_t chunk_bytes) const
  {
    const std::size_t length = std::size_t(end - p);
    const std::size_t n = (std::max)(std::size_t(1), (std::min)(length / (std::max)(chunk_bytes, std::size_t(1)), std::size_t(4096)));
    std::vector<const char*> begin(n + 1, end);
    begin[0] = p;
    for(std::size_t i = 1; i < n; ++i) begin[i] = next_line((std::max)(begin[i - 1], p + length / n * i));
    return begin;
  }
};

// Pass 1: the index of the first record of each chunk (and the total at the end). Every line
// is a record unless it starts with a blank or '#', or is empty: count_lines() counts the
// lines and sees such starts; only a chunk with such lines is looked at line by line.
inline std::vector<std::size_t> first_record_of_chunks(const Off_lines& lines, const std::vector<const char*>& chunk_begin,
                                                       std::size_t records)
{
  const std::size_t n_chunks = chunk_begin.size() - 1;
  std::vector<std::size_t> first_record(n_chunks + 1, 0);
  read_tasks(n_chunks, records, [&](std::size_t c) {
    const char* b = chunk_begin[c];
    const char* e = chunk_begin[c + 1];
    if(b == e) return;
    std::size_t number_of_lines = 0;
    bool odd_start = false;
    count_lines(b, e, number_of_lines, odd_start);
    if(!odd_start) { first_record[c + 1] = number_of_lines; return; }
    std::size_t n = 0;
    for(const char* q = b; q < e; q = lines.next_line(q)) n += Off_lines::record_start(q, lines.line_end(q)) != nullptr;
    first_record[c + 1] = n;
  });
  for(std::size_t c = 0; c < n_chunks; ++c) first_record[c + 1] += first_record[c];
  return first_record;
}

// Pass 2 on one chunk [b, e) whose first record is `r`: vertices in place, faces into the
// chunk's own `corners` and `ends`. A record is read up to its line's end, which is then
// looked for only if something follows the record. False at anything the fast path does not take.
template <typename Point>
bool read_chunk_records(const Off_lines& lines, const char* b, const char* const e, std::size_t r, std::size_t nv,
                        std::size_t nf, std::vector<Point>& points, std::vector<Polygon_list::Index>& corners,
                        std::vector<Polygon_list::Index>& ends)
{
  typedef Polygon_list::Index I;
  auto number = [&](const char*& q, double& x) {
    while(q < e && Off_lines::is_blank(*q)) ++q;
    if(q == e || *q == '\n' || *q == '+') return false;
    const auto parsed = std::from_chars(q, e, x);
    q = parsed.ptr;
    return parsed.ec == std::errc();
  };
  auto index = [&](const char*& q, std::uint64_t& v) {
    while(q < e && Off_lines::is_blank(*q)) ++q;
    if(q == e || *q < '0' || *q > '9') return false;
    v = 0;
    for(; q < e && *q >= '0' && *q <= '9'; ++q)
      if((v = v * 10 + std::uint64_t(*q - '0')) > Polygon_list::MAX_INDEX) return false;
    return true;
  };
  for(const char* q = b; q < e && r < nv + nf;)
  {
    while(q < e && Off_lines::is_blank(*q)) ++q;
    if(q < e && *q == '\n') { ++q; continue; }
    if(q < e && *q == '#') { q = lines.next_line(q); continue; }
    if(q == e) break;
    if(r < nv)
    {
      double x, y, z;
      if(!number(q, x) || !number(q, y) || !number(q, z)) return false;
      points[r] = Point(x, y, z);
    }
    else
    {
      std::uint64_t k, v;
      if(!index(q, k) || k > 1000000) return false;
      for(std::uint64_t j = 0; j < k; ++j)
      {
        if(!index(q, v)) return false;
        corners.push_back(I(v));
      }
      ends.push_back(I(corners.size()));
    }
    ++r;
    // the rest of the line
    while(q < e && Off_lines::is_blank(*q)) ++q;
    q = (q < e && *q == '\n') ? q + 1 : lines.next_line(q);
  }
  return true;
}

template <typename Point>
bool read_off_records_by_lines(const char* p, const char* end, std::size_t nv, std::size_t nf, std::size_t chunk_bytes,
                               std::vector<Point>& points, Polygon_list& polygons)
{
  typedef Polygon_list::Index I;
  const Off_lines lines{end};
  // the rest of the counts' line: nothing, or a comment
  {
    const char* q = p;
    while(q < end && Off_lines::is_blank(*q)) ++q;
    if(q < end && *q != '\n' && *q != '#') return false;
    p = lines.next_line(q);
  }
  const std::vector<const char*> chunk_begin = lines.chunks(p, chunk_bytes);
  const std::size_t n_chunks = chunk_begin.size() - 1;
  const std::vector<std::size_t> first_record = first_record_of_chunks(lines, chunk_begin, nv + nf);
  if(first_record[n_chunks] < nv + nf) return false;

  // pass 2: vertices in place; each chunk's faces in its own arrays, joined after
  points.assign(nv, Point());
  std::vector<std::vector<I>> chunk_corners(n_chunks), chunk_ends(n_chunks);
  std::vector<char> taken(n_chunks, 1);
  read_tasks(n_chunks, nv + nf, [&](std::size_t c) {
    if(first_record[c] >= nv + nf) return;
    if(first_record[c + 1] > nv)
    {
      const std::size_t faces = (std::min)(first_record[c + 1], nv + nf) - (std::max)(first_record[c], nv);
      chunk_ends[c].reserve(faces);
      chunk_corners[c].reserve(3 * faces);
    }
    taken[c] = read_chunk_records(lines, chunk_begin[c], chunk_begin[c + 1], first_record[c], nv, nf, points,
                                  chunk_corners[c], chunk_ends[c]);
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

} // namespace internal
/// \endcond

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_INTERNAL_OFF_READER_H
