// The reader keeps the input order, repairs what it must, and rejects bad files clearly.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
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
