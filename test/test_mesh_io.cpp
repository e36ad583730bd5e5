// The reader keeps the input order, repairs what it must, and rejects bad files clearly.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "analytic_meshes.h"
#include "reference_off_reader.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numeric>
#include <random>
#include <sstream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;

namespace {

std::string write(const std::string& name, const std::string& text)
{
  std::ofstream(name) << text;
  return name;
}

SP::IO::Input_summary read(const std::string& text, Mesh& m)
{
  const std::string path = write("sp_test_mesh_io.off", text);
  SP::IO::Input_summary s = SP::IO::read_polygon_mesh_in_order(path, m);
  std::remove(path.c_str());
  return s;
}

void read_fails(const std::string& text, const std::string& message)
{
  const std::string path = write("sp_test_mesh_io_bad.off", text);
  Mesh m;
  CHECK_THROWS_WITH(SP::IO::read_polygon_mesh_in_order(path, m), Catch::Contains(message));
  std::remove(path.c_str());
}

const std::string tetra_faces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
const std::string tetra_points = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

// The read's loops in parallel from `items` items (0: all of them), for the life of the guard.
// The tests' meshes are small, and the read runs them sequentially by default.
struct Read_in_parallel_from
{
  explicit Read_in_parallel_from(std::size_t items) : before(SP::IO::internal::read_in_parallel_from())
  {
    SP::IO::internal::read_in_parallel_from() = items;
  }
  ~Read_in_parallel_from() { SP::IO::internal::read_in_parallel_from() = before; }
  std::size_t before;
};
const std::size_t default_parallel_from = SP::IO::internal::read_in_parallel_from();

} // namespace

TEST_CASE("input order, comments and colours", "[io]")
{
  Mesh m;
  const SP::IO::Input_summary s = read("OFF\n# a comment\n4 4 0\n" + tetra_points + "3 0 2 1 255 0 0\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", m);
  CHECK(num_faces(m) == 4);
  CHECK(s.number_of_triangles == 4);
  for(std::size_t i = 0; i < 4; ++i) CHECK(s.face_of_polygon[i] == long(i));
  // mesh vertex i is input vertex i
  CHECK(m.point(Mesh::Vertex_index(3)) == K::Point_3(0, 0, 1));
  CHECK(s.number_of_reoriented_faces == 0);
}

TEST_CASE("repairs: an inconsistently oriented face, a repeated index", "[io]")
{
  Mesh m;
  SP::IO::Input_summary s = read("OFF\n4 4 0\n" + tetra_points + "3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", m);
  CHECK(num_faces(m) == 4);
  CHECK(s.number_of_reoriented_faces >= 1);
  s = read("OFF\n4 5 0\n" + tetra_points + tetra_faces + "3 1 1 2\n", m);
  CHECK(s.number_of_dropped_faces == 1);
  CHECK(s.face_of_polygon[4] == -1);
  CHECK(num_faces(m) == 4);
}

TEST_CASE("bad files get a clear error", "[io][bad-input]")
{
  read_fails("", "missing the OFF header");
  read_fails("OFF\n4 4 0\n" + tetra_points + "3 0 2 1\n3 0 1 3\n", "truncated");
  read_fails("OFF\n4 4 0\n" + tetra_points + "3 0 2 -1\n", "negative");
  read_fails("OFF\n4 1 0\n" + tetra_points + "3 0 2 9\n", "out of range");
  read_fails("OFF\n999999999 999999999 0\n0 0 0\n", "more than the file can hold");
  read_fails("OFF\n3 1 0\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n", "non-finite");
  read_fails("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "malformed");
  read_fails("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces");
  read_fails("OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0 0\n", "3 distinct");
  read_fails(std::string("\x7f\x45\x4c\x46\x02\x01\x01\x00garbage", 16), "OFF");
  Mesh m;
  CHECK_THROWS_WITH(SP::IO::read_polygon_mesh_in_order(".", m), Catch::Contains("directory"));
  CHECK_THROWS_WITH(SP::IO::read_polygon_mesh_in_order("no_such_file.off", m), Catch::Contains("no such file"));
}

TEST_CASE("a non-manifold vertex is split", "[io]")
{
  // two tetrahedra sharing one vertex (0)
  Mesh m;
  const std::string pts = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n";
  const SP::IO::Input_summary s = read("OFF\n7 8 0\n" + pts + tetra_faces +
                                       "3 0 5 4\n3 0 4 6\n3 4 5 6\n3 0 6 5\n", m);
  CHECK(num_faces(m) == 8);
  CHECK(s.number_of_duplicated_vertices == 1);
}

TEST_CASE("atomic writes leave existing files alone on failure", "[io]")
{
  const std::string path = write("sp_test_atomic.txt", "keep");
  CHECK_THROWS(SP::IO::write_atomically(path, [](std::ostream&) { throw SP::Invalid_input("boom"); }));
  std::ifstream in(path);
  std::string text;
  in >> text;
  CHECK(text == "keep");
  CHECK(SP::IO::internal::pending_temporary_files().empty());
  std::remove(path.c_str());
}

TEST_CASE("label files: written, read back, and bad ones rejected", "[io][bad-input]")
{
  const std::vector<long> labels{0, 3, 1, 1, 2};
  SP::IO::write_labels("sp_test_labels.txt", labels);
  CHECK(SP::IO::read_labels("sp_test_labels.txt") == labels);
  std::remove("sp_test_labels.txt");
  CHECK_THROWS_WITH(SP::IO::read_labels("sp_test_no_such.labels"), Catch::Contains("cannot be opened"));
  write("sp_test_bad.labels", "0\n1\npatch\n");
  CHECK_THROWS_WITH(SP::IO::read_labels("sp_test_bad.labels"), Catch::Contains("near label 2"));
  std::remove("sp_test_bad.labels");
}

TEST_CASE("a soup in memory gets the reader's checks and repairs", "[io][bad-input]")
{
  std::vector<K::Point_3> points{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  Mesh m;
  const SP::IO::Input_summary s = SP::IO::polygon_soup_to_mesh_in_order(points, {{0, 1, 2, 3}, {0, 0, 1}}, m, "soup");
  CHECK(num_faces(m) == 1);
  CHECK(s.number_of_dropped_faces == 1);
  CHECK(s.face_of_polygon == std::vector<long>{0, -1});
  CHECK_THROWS_WITH(SP::IO::polygon_soup_to_mesh_in_order(points, {{0, 1, 7}}, m, "soup"),
                    Catch::Contains("soup: face 0 has vertex index 7 out of range"));
  CHECK_THROWS_WITH(SP::IO::polygon_soup_to_mesh_in_order(points, {}, m, "soup"), Catch::Contains("no faces"));
}

TEST_CASE("the file-extension helper and the stream writer", "[io]")
{
  CHECK(SP::IO::file_extension("a/b.PLY") == ".ply");
  CHECK(SP::IO::file_extension("dir.d/file").empty()); // a dot in a folder name is no extension
  CHECK(SP::IO::file_extension("noext").empty());

  Mesh m;
  const SP::IO::Input_summary s = read("OFF\n4 4 0\n" + tetra_points + tetra_faces, m);
  const std::vector<long> labels{0, 1, 1, 2};
  // the stream overload writes the bytes the file overload writes
  for(const std::string format : {"ply", "off", "msh", "vtu", "inp"})
  {
    const std::string path = "sp_test_stream_writer." + format;
    SP::IO::write_partitioned_mesh(path, s, labels);
    std::ifstream in(path, std::ios::binary);
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ostringstream out(std::ios::out | std::ios::binary);
    SP::IO::write_partitioned_mesh(out, format, s, labels);
    INFO(format);
    CHECK(out.str() == file);
    CHECK(!file.empty());
    std::remove(path.c_str());
  }
  std::ostringstream out;
  CHECK_THROWS_WITH(SP::IO::write_partitioned_mesh(out, "xyz", s, labels), Catch::Contains("unknown output format 'xyz'"));
  CHECK_THROWS_WITH(SP::IO::write_partitioned_mesh(out, "ply", s, std::vector<long>(2, 0)),
                    Catch::Contains("one label per input face"));
  CHECK_THROWS_WITH(SP::IO::write_partitioned_mesh("sp_test_stream_writer.PLX", s, labels),
                    Catch::Contains("unknown output format '.plx'"));
}

TEST_CASE("a soup summary without a mesh equals the one with it", "[io][bad-input]")
{
  // a repeated index (dropped face) and an inconsistently oriented face (repaired)
  std::vector<K::Point_3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::vector<std::size_t>> faces{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 2, 3}, {0, 0, 1}};
  Mesh m;
  const SP::IO::Input_summary with_mesh = SP::IO::polygon_soup_to_mesh_in_order(points, faces, m, "soup");
  const SP::IO::Input_summary summary = SP::IO::summarize_polygon_soup(points, faces, "soup");
  CHECK(summary.face_of_polygon == with_mesh.face_of_polygon);
  CHECK(summary.number_of_dropped_faces == 1);
  CHECK(summary.number_of_reoriented_faces == with_mesh.number_of_reoriented_faces);
  CHECK(summary.number_of_reoriented_faces >= 1);
  CHECK(summary.point_ids == std::vector<long long>{1, 2, 3, 4});
  CHECK(summary.polygon_element_ids == std::vector<long long>{1, 2, 3, 4, 5});
  CHECK_THROWS_WITH(SP::IO::summarize_polygon_soup(points, {{0, 1, 9}}, "soup"), Catch::Contains("soup: face 0 has vertex index 9"));
}

TEST_CASE("the direct Surface_mesh build equals PMP::polygon_soup_to_polygon_mesh", "[io]")
{
  // the bundled part with holes cut (border loops), then with an isolated vertex and shuffled faces
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  REQUIRE(CGAL::IO::read_polygon_soup(std::string(SP_EXAMPLE_DATA_DIR) + "/plate_holes.off", points, polygons));
  { // the part is closed: cut small holes, whose vertices stay manifold (one open fan each)
    std::vector<char> touched(points.size(), 0);
    std::vector<std::vector<std::size_t>> kept;
    for(std::size_t i = 0; i < polygons.size(); ++i)
    {
      bool free = i % 97 == 0;
      for(std::size_t v : polygons[i]) free = free && !touched[v];
      if(!free) { kept.push_back(polygons[i]); continue; }
      for(std::size_t v : polygons[i]) touched[v] = 1;
    }
    polygons = kept;
  }
  for(int variant = 0; variant < 2; ++variant)
  {
    if(variant == 1)
    {
      std::reverse(polygons.begin(), polygons.end());
      for(std::size_t i = 0; i + 1 < polygons.size(); i += 7) std::swap(polygons[i], polygons[polygons.size() - 1 - i / 2]);
      points.emplace_back(100., 100., 100.); // isolated
    }
    Mesh fast, reference;
    SP::IO::polygon_soup_to_mesh_in_order(points, polygons, fast);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, reference);
    INFO("variant " << variant);
    REQUIRE(fast.is_valid(false));
    REQUIRE(num_vertices(fast) == num_vertices(reference));
    REQUIRE(num_edges(fast) == num_edges(reference));
    REQUIRE(num_faces(fast) == num_faces(reference));
    bool same_faces = true, same_borders = true, same_points = true;
    for(auto f : fast.faces())
    {
      std::vector<std::size_t> a, b;
      for(auto v : vertices_around_face(fast.halfedge(f), fast)) a.push_back(std::size_t(v));
      for(auto v : vertices_around_face(reference.halfedge(f), reference)) b.push_back(std::size_t(v));
      same_faces = same_faces && a == b; // also the same first vertex: the corner order of the pipeline
    }
    for(auto v : fast.vertices())
    {
      same_borders = same_borders && fast.is_border(v) == reference.is_border(v) && fast.is_isolated(v) == reference.is_isolated(v);
      same_points = same_points && fast.point(v) == reference.point(v);
    }
    CHECK(same_faces);
    CHECK(same_borders);
    CHECK(same_points);
    std::size_t border_fast = 0, border_reference = 0;
    for(auto h : fast.halfedges()) border_fast += fast.is_border(h);
    for(auto h : reference.halfedges()) border_reference += reference.is_border(h);
    CHECK(border_fast == border_reference);
    CHECK(border_fast > 0);
  }
}

namespace {

// The vertex indices around every face, from the face's halfedge (the pipeline's corner order).
std::vector<std::vector<std::size_t>> faces_of(const Mesh& m)
{
  std::vector<std::vector<std::size_t>> out;
  for(auto f : m.faces())
  {
    out.emplace_back();
    for(auto v : vertices_around_face(m.halfedge(f), m)) out.back().push_back(std::size_t(v));
  }
  return out;
}

} // namespace

TEST_CASE("the flat read gives the reference reader's mesh, repairs and errors on the whole catalogue", "[io][bad-input]")
{
  // Every OFF case of the bad-input catalogue (this file and test_tool.sh), good and bad; the
  // reference is the reader as it was before the flat read (test/include/reference_off_reader.h).
  const std::string P = tetra_points;
  const std::vector<std::pair<std::string, std::string>> catalogue = {
    {"tetrahedron", "OFF\n4 4 0\n" + P + tetra_faces},
    {"comments, colours, CRLF", "OFF\r\n# c\r\n4 4 0\r\n" + P + "3 0 2 1 255 0 0\r\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
    {"inconsistent orientation", "OFF\n4 4 0\n" + P + "3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
    {"repeated index", "OFF\n4 5 0\n" + P + tetra_faces + "3 1 1 2\n"},
    {"repeated consecutive index kept", "OFF\n4 4 0\n" + P + "4 0 2 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
    {"a face of no vertex", "OFF\n4 5 0\n" + P + tetra_faces + "0\n"},
    {"duplicated face", "OFF\n4 5 0\n" + P + "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 3 2\n"},
    {"zero-area face", "OFF\n5 5 0\n" + P + "0.5 0 0\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 4 1\n"},
    {"collinear quad", "OFF\n6 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n0 1 0\n1 1 0\n4 0 1 2 3\n3 0 1 5\n"},
    {"non-manifold edge", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"},
    {"non-manifold vertex", "OFF\n7 8 0\n" + P + "-1 0 0\n0 -1 0\n0 0 -1\n" + tetra_faces + "3 0 5 4\n3 0 4 6\n3 4 5 6\n3 0 6 5\n"},
    {"isolated vertex and a pentagon", "OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0.5 1.5 0\n0 1 0\n9 9 9\n5 0 1 2 3 4\n3 0 4 1\n"},
    {"a single face", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
    {"empty", ""},
    {"truncated", "OFF\n4 4 0\n" + P + "3 0 2 1\n3 0 1 3\n"},
    {"negative index", "OFF\n4 4 0\n" + P + "3 0 2 -1\n"},
    {"index out of range", "OFF\n4 1 0\n" + P + "3 0 2 9\n"},
    {"index beyond 32 bits", "OFF\n4 1 0\n" + P + "3 0 2 5000000000\n"},
    {"huge counts", "OFF\n999999999 999999999 0\n0 0 0\n"},
    {"nan", "OFF\n3 1 0\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n"},
    {"malformed coordinate", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"},
    {"no faces", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"},
    {"no face of 3 distinct vertices", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0 0\n"},
    {"binary garbage", std::string("\x7f\x45\x4c\x46\x02\x01\x01\x00garbage", 16)},
  };
  for(std::size_t parallel_from : {default_parallel_from, std::size_t(0)})
  for(const auto& c : catalogue)
  {
    const Read_in_parallel_from parallel(parallel_from);
    INFO(c.first << ", in parallel from " << parallel_from << " items");
    const std::string path = write("sp_test_catalogue.off", c.second);
    std::string error, reference_error;
    Mesh fast, local, reference;
    SP::IO::Input_summary s, sl;
    sp_test::Reference_read r;
    try { s = SP::IO::read_polygon_mesh_in_order(path, fast); } catch(const SP::Invalid_input& e) { error = e.what(); }
    try { sl = SP::IO::read_polygon_mesh_in_local_order(path, local); } catch(const SP::Invalid_input& e) { CHECK(e.what() == error); }
    try { r = sp_test::reference_read_off<K::Point_3>(path, reference); } catch(const SP::Invalid_input& e) { reference_error = e.what(); }
    std::remove(path.c_str());
    CHECK(error == reference_error);
    if(!error.empty() || !reference_error.empty()) continue;
    CHECK(s.number_of_points == r.number_of_points);
    CHECK(s.number_of_polygons == r.number_of_polygons);
    CHECK(s.number_of_triangles == r.triangles);
    CHECK(s.number_of_quads == r.quads);
    CHECK(s.number_of_other_polygons == r.others);
    CHECK(s.number_of_non_manifold_edges == r.non_manifold_edges);
    CHECK(s.number_of_dropped_faces == r.dropped);
    CHECK(s.number_of_reoriented_faces == r.reoriented);
    CHECK(s.number_of_duplicated_vertices == r.duplicated);
    CHECK(s.face_of_polygon == r.face_of_polygon);
    CHECK(s.polygons.to_vectors() == r.polygons);
    CHECK(s.vertex_of_point.empty());
    CHECK(num_vertices(fast) == num_vertices(reference));
    CHECK(num_edges(fast) == num_edges(reference));
    CHECK(faces_of(fast) == faces_of(reference));
    bool same_points = num_vertices(fast) == num_vertices(reference);
    for(auto v : fast.vertices()) same_points = same_points && fast.point(v) == reference.point(v);
    CHECK(same_points);
    // small files are never renumbered
    CHECK(sl.vertex_of_point.empty());
    CHECK(faces_of(local) == faces_of(fast));
  }
}

TEST_CASE("a shuffled file read in local order: the same surface, renumbered, mapped back", "[io]")
{
  // a torus of 67600 vertices (above the 65536 below which nothing is renumbered), its
  // vertices and faces shuffled; then the same torus in its grid order
  const sp_test::Soup torus = sp_test::torus_soup(3., 1., 260, 260, 0.2, 5);
  std::vector<std::size_t> vertex_perm(torus.points.size()), face_perm(torus.faces.size());
  std::iota(vertex_perm.begin(), vertex_perm.end(), 0);
  std::iota(face_perm.begin(), face_perm.end(), 0);
  std::mt19937 random(11);
  std::shuffle(vertex_perm.begin(), vertex_perm.end(), random); // input point vertex_perm[v] is torus point v
  std::shuffle(face_perm.begin(), face_perm.end(), random);
  for(int run = 0; run < 4; ++run)
  {
    const int shuffled = run % 2;
    const Read_in_parallel_from parallel(run < 2 ? default_parallel_from : 0);
    INFO("shuffled " << shuffled << ", every loop in parallel " << (run >= 2));
    std::vector<K::Point_3> points(torus.points.size());
    for(std::size_t v = 0; v < points.size(); ++v) points[shuffled ? vertex_perm[v] : v] = torus.points[v];
    std::ostringstream off;
    off.precision(17);
    off << "OFF\n" << points.size() << ' ' << torus.faces.size() << " 0\n";
    for(const auto& p : points) off << p << '\n';
    for(std::size_t i = 0; i < torus.faces.size(); ++i)
    {
      const auto& f = torus.faces[shuffled ? face_perm[i] : i];
      off << f.size();
      for(auto v : f) off << ' ' << (shuffled ? vertex_perm[v] : v);
      off << '\n';
    }
    const std::string path = write("sp_test_shuffled.off", off.str());
    Mesh in_order, local;
    const SP::IO::Input_summary a = SP::IO::read_polygon_mesh_in_order(path, in_order);
    const SP::IO::Input_summary b = SP::IO::read_polygon_mesh_in_local_order(path, local);
    std::remove(path.c_str());
    REQUIRE(local.is_valid(false));
    CHECK(b.vertex_of_point.empty() == !shuffled);
    CHECK(a.polygons == b.polygons);
    CHECK(a.points == b.points);
    CHECK(num_faces(local) == num_faces(in_order));
    CHECK(num_vertices(local) == num_vertices(in_order));
    // every input face is its mesh face, with its vertices mapped, from the same first corner
    const std::vector<std::vector<std::size_t>> faces = faces_of(local);
    bool same = true, same_points = true;
    for(std::size_t i = 0; i < b.polygons.size(); ++i)
    {
      std::vector<std::size_t> mapped;
      for(std::size_t v : b.polygons[i]) mapped.push_back(b.mesh_vertex(v));
      same = same && b.face_of_polygon[i] >= 0 && faces[std::size_t(b.face_of_polygon[i])] == mapped;
    }
    for(std::size_t i = 0; i < b.points.size(); ++i)
      same_points = same_points && local.point(Mesh::Vertex_index(Mesh::size_type(b.mesh_vertex(i)))) == in_order.point(Mesh::Vertex_index(Mesh::size_type(i)));
    CHECK(same);
    CHECK(same_points);
    // labels of mesh faces come back in input order
    std::vector<std::size_t> mesh_labels(num_faces(local));
    for(std::size_t f = 0; f < mesh_labels.size(); ++f) mesh_labels[f] = f;
    const std::vector<long> labels = SP::IO::labels_in_input_order(b, mesh_labels);
    for(std::size_t i = 0; i < labels.size(); ++i) same = same && labels[i] == b.face_of_polygon[i];
    CHECK(same);
  }
}

TEST_CASE("a summary without its input geometry still maps labels back, and refuses to write", "[io][bad-input]")
{
  // the tetrahedron, then the same with a dropped face (labelled from its neighbours)
  for(const std::string& extra : {std::string(), std::string("3 1 1 2\n")})
  {
    INFO("dropped faces: " << !extra.empty());
    Mesh m;
    SP::IO::Input_summary s = read("OFF\n4 " + std::to_string(extra.empty() ? 4 : 5) + " 0\n" + tetra_points + tetra_faces + extra, m);
    const std::vector<std::size_t> mesh_labels{3, 1, 2, 0};
    const std::vector<long> before = SP::IO::labels_in_input_order(s, mesh_labels);
    CHECK_FALSE(s.geometry_released);
    s.release_input_geometry();
    CHECK(s.geometry_released);
    CHECK(s.points.empty());
    CHECK(s.point_ids.empty());
    CHECK(s.polygon_element_ids.empty());
    CHECK(s.polygons.empty() == extra.empty()); // kept to label the dropped face
    CHECK(s.number_of_points == 4);
    CHECK(SP::IO::labels_in_input_order(s, mesh_labels) == before);
    const std::vector<std::uint32_t> as_index(mesh_labels.begin(), mesh_labels.end()); // any integral range
    CHECK(SP::IO::labels_in_input_order(s, as_index) == before);
    std::ostringstream out;
    CHECK_THROWS_WITH(SP::IO::write_partitioned_mesh(out, "ply", s, before), Catch::Contains("released"));
  }
}

TEST_CASE("the radix ranks of the local order equal the order of std::sort on (key, index)", "[io]")
{
  // keys with many ties, with 16-bit digits that all keys share (skipped passes) and that vary,
  // and keys that use the top bits
  std::mt19937_64 random(5);
  for(int variant = 0; variant < 4; ++variant)
  {
    INFO("variant " << variant);
    std::vector<std::uint64_t> keys(70000);
    for(std::uint64_t& k : keys)
    {
      const std::uint64_t r = random();
      k = variant == 0 ? r % 50                                 // ties; three passes skipped
        : variant == 1 ? (r % 300) << 40 | 0x1234                 // the low digit shared
        : variant == 2 ? r                                        // every bit
                       : (r & 0xffff0000ffff0000ULL) | (r % 3);   // two digits, ties
    }
    std::vector<std::pair<std::uint64_t, std::uint32_t>> reference(keys.size());
    for(std::size_t i = 0; i < keys.size(); ++i) reference[i] = {keys[i], std::uint32_t(i)};
    std::sort(reference.begin(), reference.end());
    const std::vector<std::uint32_t> rank = SP::IO::internal::ranks_of_keys(keys);
    bool same = rank.size() == keys.size();
    for(std::size_t r = 0; r < reference.size() && same; ++r) same = rank[reference[r].second] == r;
    CHECK(same);
  }
  CHECK(SP::IO::internal::ranks_of_keys({}).empty());
}

namespace {

// The sequential OFF reader against the one by lines, on one text: the same points and
// polygons, or the same error. Returns whether the read by lines took the text (for chunks of
// `chunk_bytes`).
bool by_lines_equals_sequential(const std::string& text, std::size_t chunk_bytes)
{
  const std::string path = write("sp_test_by_lines.off", text);
  std::vector<K::Point_3> points, points_by_lines;
  SP::IO::Polygon_list polygons, polygons_by_lines;
  std::string error, error_by_lines;
  bool taken = false;
  try { SP::IO::internal::read_off_soup(path, points, polygons, 0); } catch(const SP::Invalid_input& e) { error = e.what(); }
  try { taken = SP::IO::internal::read_off_soup(path, points_by_lines, polygons_by_lines, chunk_bytes); }
  catch(const SP::Invalid_input& e) { error_by_lines = e.what(); }
  std::remove(path.c_str());
  CHECK(error == error_by_lines);
  if(error.empty())
  {
    CHECK(points == points_by_lines);
    CHECK(polygons == polygons_by_lines);
  }
  return taken;
}

} // namespace

TEST_CASE("the OFF read by lines in chunks gives the sequential read's points, polygons and errors", "[io][bad-input]")
{
  const Read_in_parallel_from parallel(0); // the chunks in parallel too
  const std::string P = tetra_points;
  // texts the read by lines takes: one record per line, with blank and comment lines between
  const std::vector<std::pair<std::string, std::string>> taken = {
    {"tetrahedron", "OFF\n4 4 0\n" + P + tetra_faces},
    {"comments, blank lines, indents, tabs, CRLF",
     "OFF\r\n# c\r\n4 4 0 # counts\r\n\r\n  0 0 0\r\n# between\n1\t0 0 extra\n\n0 1 0\n 0 0 1\n\t3 0 2 1 255 0 0\r\n3 0 1 3\n#\n3 1 2 3\n   \n3 0 3 2"},
    {"no final newline", "OFF\n4 4 0\n" + P + "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2"},
    {"records after the last face, and garbage", "OFF\n4 4 0\n" + P + tetra_faces + "3 0 1 2\nnot a record\n"},
    {"a comment in a byte above 127", "OFF\n4 4 0\n# \xc3\xa9t\xc3\xa9\n" + P + tetra_faces},
    {"inf", "OFF\n3 1 0\n0 0 0\ninf 1 0\n0 1 0\n3 0 1 2\n"},
    {"quads and a pentagon", "OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0.5 1.5 0\n0 1 0\n9 9 9\n5 0 1 2 3 4\n3 0 4 1\n"},
    {"exponents", "OFF\n3 1 0\n1e-3 2E2 -0.5\n1 0 0\n0 1 0\n3 0 1 2\n"},
  };
  // texts it leaves to the sequential read, which reads them or names their error
  const std::vector<std::pair<std::string, std::string>> declined = {
    {"a face over two lines", "OFF\n4 4 0\n" + P + "3\n0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
    {"a vertex over two lines", "OFF\n4 4 0\n0 0\n0\n1 0 0\n0 1 0\n0 0 1\n" + tetra_faces},
    {"a comment inside a record", "OFF\n4 4 0\n0 0 # c\n0\n1 0 0\n0 1 0\n0 0 1\n" + tetra_faces},
    {"a vertex on the counts' line", "OFF 4 4 0 0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + tetra_faces + "3 0 1 2\n"}, // a line more than its records
    {"a plus sign", "OFF\n4 4 0\n+0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + tetra_faces},
    {"carriage returns only", "OFF\r4 4 0\r0 0 0\r1 0 0\r0 1 0\r0 0 1\r3 0 2 1\r3 0 1 3\r3 1 2 3\r3 0 3 2\r"},
    {"truncated", "OFF\n4 4 0\n" + P + "3 0 2 1\n3 0 1 3\n"},
    {"negative index", "OFF\n4 4 0\n" + P + "3 0 2 -1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
    {"index beyond 32 bits", "OFF\n4 1 0\n" + P + "3 0 2 5000000000\n"},
    {"a face of too many vertices", "OFF\n4 1 0\n" + P + "2000000 0 2 1\n"},
    {"out of range", "OFF\n3 1 0\n0 0 0\n1e999 1 0\n0 1 0\n3 0 1 2\n"},
    {"malformed coordinate", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"},
    {"nan spelled for strtod", "OFF\n3 1 0\n0 0 0\n1 0x1p3 0\n0 1 0\n3 0 1 2\n"},
    {"a face size glued to a letter", "OFF\n4 4 0\n" + P + "3x 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
  };
  for(std::size_t chunk_bytes : {std::size_t(1), std::size_t(5), std::size_t(16), std::size_t(40), std::size_t(1) << 20})
  {
    INFO("chunk bytes " << chunk_bytes);
    for(const auto& c : taken)
    {
      INFO(c.first);
      CHECK(by_lines_equals_sequential(c.second, chunk_bytes));
    }
    for(const auto& c : declined)
    {
      INFO(c.first);
      CHECK_FALSE(by_lines_equals_sequential(c.second, chunk_bytes));
    }
  }
  // a torus of 20k faces with comment and blank lines, indents and colours put in at random:
  // many chunks, records split among them anywhere
  const sp_test::Soup torus = sp_test::torus_soup(3., 1., 100, 100, 0.2, 3);
  std::mt19937 random(7);
  for(int odd_lines = 0; odd_lines < 2; ++odd_lines)
  {
    std::ostringstream off;
    off.precision(17);
    off << "OFF\n" << torus.points.size() << ' ' << torus.faces.size() << " 0\n";
    auto maybe_odd_line = [&] {
      if(odd_lines && random() % 50 == 0) off << (random() % 2 ? "# a comment\n" : " \t\n");
      if(odd_lines && random() % 50 == 0) off << "  ";
    };
    for(const auto& p : torus.points) { maybe_odd_line(); off << p << '\n'; }
    for(const auto& f : torus.faces)
    {
      maybe_odd_line();
      off << f.size();
      for(auto v : f) off << ' ' << v;
      off << (random() % 10 == 0 ? " 255 128 0\n" : "\n");
    }
    INFO("odd lines " << odd_lines);
    for(std::size_t chunk_bytes : {std::size_t(1000), std::size_t(4093), std::size_t(65536)})
      CHECK(by_lines_equals_sequential(off.str(), chunk_bytes));
    CHECK(by_lines_equals_sequential(off.str(), SP::IO::internal::off_chunk_bytes(off.str().size())) ==
          (SP::IO::internal::off_chunk_bytes(off.str().size()) != 0));
  }
}

TEST_CASE("the soup's defects: one fan per vertex, found by walks around the vertices", "[io][bad-input]")
{
  const Read_in_parallel_from parallel(0);
  typedef std::vector<std::vector<std::size_t>> Faces;
  auto non_manifold_vertices = [](std::size_t points, const Faces& faces) {
    return SP::IO::internal::soup_defects(points, SP::IO::Polygon_list::from(faces)).non_manifold_vertices;
  };
  const Faces tetrahedron = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  CHECK(SP::IO::internal::soup_defects(4, SP::IO::Polygon_list::from(tetrahedron)).none());
  // its first face flipped: its three edges run as their neighbours' do (edges from the
  // smaller end and from the larger, the two cases of the direction bits)
  const Faces flipped = {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  CHECK(SP::IO::internal::soup_defects(4, SP::IO::Polygon_list::from(flipped)).inconsistent_edges == 3);
  CHECK(non_manifold_vertices(5, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}) == 0); // one open fan
  CHECK(non_manifold_vertices(5, {{0, 1, 2}, {0, 3, 4}}) == 1);            // a bowtie: two open fans
  CHECK(non_manifold_vertices(7, {{0, 1, 2}, {0, 3, 4}, {0, 5, 6}}) == 1); // three open fans, one vertex
  // two closed tetrahedra sharing vertex 0: two closed fans, and no border to tell
  Faces two_closed = tetrahedron;
  for(const auto& f : tetrahedron)
  {
    std::vector<std::size_t> g;
    for(std::size_t v : f) g.push_back(v == 0 ? 0 : v + 3);
    two_closed.push_back(g);
  }
  CHECK(non_manifold_vertices(7, two_closed) == 1);
  // a closed tetrahedron and a triangle at its vertex 0: a closed fan and an open one
  Faces closed_and_open = tetrahedron;
  closed_and_open.push_back({0, 4, 5});
  CHECK(non_manifold_vertices(6, closed_and_open) == 1);
  // an open fan whose border edges are both into and out of vertex 0, with a second open fan
  CHECK(non_manifold_vertices(7, {{0, 1, 2}, {0, 2, 3}, {4, 0, 5}, {5, 0, 6}}) == 1);
  // an isolated point is no defect
  CHECK(non_manifold_vertices(6, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}) == 0);
}

TEST_CASE("the walks around the vertices, 16 at a time, sum the lengths of the walks one by one", "[io][bad-input]")
{
  // A shuffled closed torus of triangles, of quads, of both; then with vertices glued in pairs
  // (two closed fans each); then with faces removed as well (open fans, starts after border
  // edges). The walks take the next corner without its load on triangles and on quads.
  for(int kind = 0; kind < 3; ++kind)
  {
    INFO("triangles, quads, both: " << kind);
    sp_test::Soup torus = sp_test::torus_soup(3., 1., 40, 24, 0., 0, kind > 0);
    if(kind == 2) // one quad in two triangles
    {
      const std::vector<std::size_t> q = torus.faces[100];
      torus.faces[100] = {q[0], q[1], q[2]};
      torus.faces.push_back({q[0], q[2], q[3]});
    }
    const std::size_t nv = torus.points.size();
    std::mt19937 random(7);
    std::vector<std::size_t> vertex_perm(nv);
    std::iota(vertex_perm.begin(), vertex_perm.end(), std::size_t(0));
    std::shuffle(vertex_perm.begin(), vertex_perm.end(), random);
    std::vector<std::vector<std::size_t>> faces;
    for(const auto& f : torus.faces)
    {
      std::vector<std::size_t> g;
      for(std::size_t v : f) g.push_back(vertex_perm[v]);
      faces.push_back(g);
    }
    std::shuffle(faces.begin(), faces.end(), random);
    for(int variant = 0; variant < 3; ++variant)
    {
      INFO("variant " << variant);
      std::vector<std::vector<std::size_t>> soup = faces;
      std::size_t glued = 0;
      if(variant >= 1) // grid vertex (i + 20, 12) onto (i, 0): far apart, no common neighbour
        for(std::size_t i = 0; i < 40; i += 4, ++glued)
          for(auto& f : soup)
            for(std::size_t& v : f)
              if(v == vertex_perm[12 * 40 + (i + 20) % 40]) v = vertex_perm[i];
      if(variant == 2)
        for(std::size_t k = 0; k < 30; ++k) soup.erase(soup.begin() + std::ptrdiff_t(k * 61));
      const SP::IO::internal::Soup_topology t = SP::IO::internal::soup_topology(nv, SP::IO::Polygon_list::from(soup));
      CHECK(t.corners_per_polygon == (kind == 0 ? 3u : kind == 1 ? 4u : 0u));
      REQUIRE(t.defects.non_manifold_edges == 0);
      REQUIRE(t.defects.inconsistent_edges == 0);
      if(variant == 1) CHECK(t.defects.non_manifold_vertices == glued);
      if(variant == 0) CHECK(t.defects.none());
      // starts: a vertex's first corner, or the corner after a border edge into it
      std::vector<std::uint32_t> start(nv, SP::IO::internal::Soup_topology::NO_CORNER);
      for(std::uint32_t c = 0; c < t.corner_vertex.size(); ++c)
        if(start[t.corner_vertex[c]] == SP::IO::internal::Soup_topology::NO_CORNER) start[t.corner_vertex[c]] = c;
      for(std::uint32_t c = 0; c < t.corner_vertex.size(); ++c)
        if(t.opposite[c] == SP::IO::internal::Soup_topology::NO_CORNER) start[t.corner_vertex[t.next[c]]] = t.next[c];
      auto start_of = [&](std::size_t v) { return start[v]; };
      for(std::size_t b : {std::size_t(0), std::size_t(5), nv / 2})
        for(std::size_t e : {nv / 2 + 3, nv})
        {
          std::size_t one_by_one = 0;
          for(std::size_t v = b; v < e; ++v)
            if(start[v] != SP::IO::internal::Soup_topology::NO_CORNER) one_by_one += SP::IO::internal::walk_length(t, start[v]);
          CHECK(SP::IO::internal::walk_lengths(t, start_of, b, e) == one_by_one);
        }
      const std::size_t all = SP::IO::internal::walk_lengths(t, start_of, 0, nv);
      if(variant == 0) CHECK(all == t.corner_vertex.size());
      else CHECK(all < t.corner_vertex.size()); // the glued vertices' second fans are not walked
    }
  }
}

namespace {

// The direct build as it was before it ran in parallel: element by element with add_vertex(),
// add_edge() and add_face(), every write in corner order. The reference for the halfedge
// numbering, the vertices' and faces' halfedges, and the border cycles.
void build_element_by_element(const std::vector<K::Point_3>& points, const SP::IO::internal::Soup_topology& t, Mesh& mesh)
{
  typedef Mesh::Halfedge_index H;
  typedef Mesh::Vertex_index V;
  const std::uint32_t none = SP::IO::internal::Soup_topology::NO_CORNER;
  const std::size_t nc = t.corner_vertex.size(), nf = t.corner_start.size() - 1;
  mesh.clear();
  for(const auto& p : points) mesh.add_vertex(p);
  std::vector<H> corner_halfedge(nc);
  for(std::size_t c = 0; c < nc; ++c)
  {
    const std::uint32_t o = t.opposite[c];
    if(o != none && o < c) continue;
    const H h = mesh.add_edge();
    corner_halfedge[c] = h;
    if(o != none) corner_halfedge[o] = mesh.opposite(h);
  }
  for(std::size_t f = 0; f < nf; ++f)
  {
    const Mesh::Face_index face = mesh.add_face();
    for(std::uint32_t c = t.corner_start[f]; c < t.corner_start[f + 1]; ++c)
    {
      const H h = corner_halfedge[c];
      const V target(Mesh::size_type(t.corner_vertex[t.next[c]]));
      mesh.set_target(h, target);
      mesh.set_face(h, face);
      mesh.set_next(h, corner_halfedge[t.next[c]]);
      mesh.set_halfedge(target, h);
    }
    mesh.set_halfedge(face, corner_halfedge[t.corner_start[f + 1] - 1]);
  }
  std::vector<H> border_leaving(points.size());
  for(std::size_t c = 0; c < nc; ++c)
    if(t.opposite[c] == none)
    {
      const H b = mesh.opposite(corner_halfedge[c]);
      mesh.set_target(b, V(Mesh::size_type(t.corner_vertex[c])));
      mesh.set_face(b, Mesh::null_face());
      border_leaving[t.corner_vertex[t.next[c]]] = b;
    }
  for(std::size_t c = 0; c < nc; ++c)
    if(t.opposite[c] == none)
    {
      const H b = mesh.opposite(corner_halfedge[c]);
      mesh.set_next(b, border_leaving[t.corner_vertex[c]]);
      mesh.set_halfedge(V(Mesh::size_type(t.corner_vertex[c])), b);
    }
}

} // namespace

TEST_CASE("the direct build, in parallel, gives the element-by-element build halfedge for halfedge", "[io]")
{
  // a torus of 80k faces with manifold holes cut (border cycles), in grid order and shuffled,
  // and a mixed quad and triangle strip
  const sp_test::Soup torus = sp_test::torus_soup(3., 1., 200, 200, 0.2, 9);
  std::vector<std::vector<std::size_t>> holed;
  {
    std::vector<char> touched(torus.points.size(), 0);
    for(std::size_t i = 0; i < torus.faces.size(); ++i)
    {
      bool free = i % 89 == 0;
      for(auto v : torus.faces[i]) free = free && !touched[v];
      if(!free) { holed.emplace_back(torus.faces[i].begin(), torus.faces[i].end()); continue; }
      for(auto v : torus.faces[i]) touched[v] = 1;
    }
  }
  std::vector<std::vector<std::size_t>> shuffled = holed;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(3));
  std::vector<K::Point_3> torus_points(torus.points.begin(), torus.points.end());
  const std::vector<K::Point_3> strip_points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0.3}};
  const std::vector<std::vector<std::size_t>> strip = {{0, 1, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  const std::vector<std::pair<const std::vector<K::Point_3>*, const std::vector<std::vector<std::size_t>>*>> soups = {
    {&torus_points, &holed}, {&torus_points, &shuffled}, {&strip_points, &strip}};
  for(std::size_t parallel_from : {default_parallel_from, std::size_t(0)})
  for(const auto& soup : soups)
  {
    const Read_in_parallel_from parallel(parallel_from);
    INFO("in parallel from " << parallel_from << " items");
    const SP::IO::internal::Soup_topology t = SP::IO::internal::soup_topology(soup.first->size(), SP::IO::Polygon_list::from(*soup.second));
    REQUIRE(t.defects.none());
    Mesh direct, reference;
    SP::IO::internal::build_mesh_from_topology(*soup.first, t, direct);
    build_element_by_element(*soup.first, t, reference);
    REQUIRE(direct.is_valid(false));
    REQUIRE(num_halfedges(direct) == num_halfedges(reference));
    REQUIRE(num_vertices(direct) == num_vertices(reference));
    REQUIRE(num_faces(direct) == num_faces(reference));
    bool same_halfedges = true, same_vertices = true, same_faces = true;
    std::size_t borders = 0;
    for(auto h : reference.halfedges())
    {
      same_halfedges = same_halfedges && direct.next(h) == reference.next(h) && direct.prev(h) == reference.prev(h) &&
                       direct.target(h) == reference.target(h) && direct.face(h) == reference.face(h);
      borders += reference.is_border(h);
    }
    for(auto v : reference.vertices()) same_vertices = same_vertices && direct.halfedge(v) == reference.halfedge(v) && direct.point(v) == reference.point(v);
    for(auto f : reference.faces()) same_faces = same_faces && direct.halfedge(f) == reference.halfedge(f);
    CHECK(same_halfedges);
    CHECK(same_vertices);
    CHECK(same_faces);
    CHECK(borders > 0);
  }
}
