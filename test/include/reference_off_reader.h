// The OFF reader as it was before the flat read (session 9), kept as the oracle of the fast
// one: a `std::vector` per polygon, the same checks and messages, and CGAL's own orientation,
// manifold test and mesh build (PMP) instead of ours. Slow, and only for small test files.

#ifndef SP_TEST_REFERENCE_OFF_READER_H
#define SP_TEST_REFERENCE_OFF_READER_H

#include <CGAL/Surface_partitioning/errors.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace sp_test {

struct Reference_read
{
  std::size_t number_of_points = 0, number_of_polygons = 0, triangles = 0, quads = 0, others = 0;
  std::size_t non_manifold_edges = 0, dropped = 0, reoriented = 0, duplicated = 0;
  std::vector<long> face_of_polygon;
  std::vector<std::vector<std::size_t>> polygons;
};

template <typename Point, typename Mesh>
Reference_read reference_read_off(const std::string& path, Mesh& mesh)
{
  using CGAL::Surface_partitioning::Invalid_input;
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Invalid_input(path + ": cannot be opened");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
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
    const char* b = (*p == '+') ? p + 1 : p;
    const auto r = std::from_chars(b, end, v);
    if(r.ec == std::errc::invalid_argument)
    {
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
  if(nv > text.size() / 6 + 1 || nf > text.size() / 8 + 1)
    fail("declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces, more than the file can hold");
  std::vector<Point> points;
  for(std::size_t i = 0; i < nv; ++i)
  {
    const double x = read_double(), y = read_double(), z = read_double();
    points.emplace_back(x, y, z);
    skip_line();
  }
  std::vector<std::vector<std::size_t>> polygons(nf);
  for(std::size_t i = 0; i < nf; ++i)
  {
    const std::size_t k = read_count("a face size");
    if(k > 1000000) fail("face " + std::to_string(i) + " declares " + std::to_string(k) + " vertices");
    polygons[i].resize(k);
    for(std::size_t j = 0; j < k; ++j)
    {
      skip_space();
      if(p < end && *p == '-') fail("face " + std::to_string(i) + " has a negative vertex index");
      polygons[i][j] = read_count("a vertex index");
    }
    skip_line();
  }

  // the checks and repairs
  Reference_read r;
  r.number_of_points = points.size();
  r.number_of_polygons = polygons.size();
  if(polygons.empty()) throw Invalid_input(path + ": the mesh has no faces");
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) || !std::isfinite(points[i].z()))
      throw Invalid_input(path + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  std::vector<std::vector<std::size_t>> kept;
  r.face_of_polygon.assign(polygons.size(), -1);
  for(std::size_t i = 0; i < polygons.size(); ++i)
  {
    const auto& poly = polygons[i];
    if(poly.size() == 3) ++r.triangles;
    else if(poly.size() == 4) ++r.quads;
    else ++r.others;
    std::vector<std::size_t> q;
    for(std::size_t v : poly)
    {
      if(v >= points.size())
        throw Invalid_input(path + ": face " + std::to_string(i) + " has vertex index " + std::to_string(v) +
                            " out of range (" + std::to_string(points.size()) + " vertices)");
      if(q.empty() || q.back() != v) q.push_back(v);
    }
    while(q.size() > 1 && q.front() == q.back()) q.pop_back();
    std::vector<std::size_t> sorted = q;
    std::sort(sorted.begin(), sorted.end());
    if(q.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) { ++r.dropped; continue; }
    r.face_of_polygon[i] = long(kept.size());
    kept.push_back(q);
  }
  if(kept.empty()) throw Invalid_input(path + ": no face has 3 distinct vertices");
  r.polygons = polygons;
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for(const auto& q : kept)
    for(std::size_t j = 0; j < q.size(); ++j) ++uses[std::minmax(q[j], q[(j + 1) % q.size()])];
  for(const auto& u : uses) r.non_manifold_edges += (u.second > 2);
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(kept))
  {
    const std::vector<std::vector<std::size_t>> before = kept;
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, kept);
    r.duplicated = points.size() - r.number_of_points;
    for(std::size_t i = 0; i < kept.size(); ++i)
      if(kept[i].size() == before[i].size() && kept[i] != before[i]) ++r.reoriented;
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(kept))
      throw Invalid_input(path + ": the faces cannot be assembled into a surface mesh");
  }
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, kept, mesh);
  return r;
}

} // namespace sp_test

#endif // SP_TEST_REFERENCE_OFF_READER_H
