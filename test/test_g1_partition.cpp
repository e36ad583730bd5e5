#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "analytic_meshes.h"

#include <CGAL/Surface_partitioning/g1_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <fstream>
#include <limits>
#include <random>
#include <algorithm>
#include <cmath>

namespace SP = CGAL::Surface_partitioning;
using namespace sp_test;

namespace {

Mesh quad_box()
{
  Mesh m;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), m);
  return m;
}

std::size_t partition(const Mesh& m, double angle, SP::Partition_statistics* stats = nullptr)
{
  auto pid = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  SP::Partition_statistics s;
  const std::size_t n = SP::g1_partition(m, pid, SP::parameters::dihedral_angle_threshold(angle).partition_statistics(std::ref(s)));
  if(stats) *stats = s;
  return n;
}

// Two triangles sharing the edge (0,0,0)-(1,0,0), the second tilted by `degrees` about it.
Mesh hinge(double degrees)
{
  const double t = degrees * CGAL_PI / 180.;
  Soup s;
  s.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0.5, 1, 0), Point(0.5, -std::cos(t), std::sin(t))};
  s.faces = {{0, 1, 2}, {1, 0, 3}};
  return to_mesh(s);
}

} // namespace

TEST_CASE("cube: 6 patches and 12 G1 edges", "[g1]")
{
  Mesh m = quad_box();
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  auto eif = m.add_property_map<Mesh::Edge_index, bool>("e:g1", false).first;
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 99).first;
  const std::size_t n = SP::g1_partition(m, pid, SP::parameters::edge_is_feature_map(eif));
  CHECK(n == 6);
  std::size_t marked = 0;
  for(auto e : m.edges()) marked += eif[e];
  CHECK(marked == 12);
  for(auto f : m.faces()) CHECK(pid[f] < 6); // ids from 0
  // faces of one patch share a normal
  for(auto f : m.faces())
    for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
      if(!eif[m.edge(h)]) CHECK(pid[m.face(m.opposite(h))] == pid[f]);
}

TEST_CASE("quad-meshed box and a mixed triangle/quad box: 6 patches", "[g1]")
{
  Mesh q = quad_box();
  CHECK(partition(q, 30.) == 6);
  // split one quad into two triangles: a mixed mesh
  auto f = *q.faces().begin();
  auto h = q.halfedge(f);
  CGAL::Euler::split_face(h, q.next(q.next(h)), q);
  CHECK(partition(q, 30.) == 6);
}

TEST_CASE("capped cylinder: 3 patches", "[g1]")
{
  Profile p;
  p.add_line(0., 0., 1., 0., 4);
  p.add_line(1., 0., 1., 2., 10);
  p.add_line(1., 2., 0., 2., 4);
  const Mesh m = to_mesh(revolution_soup(p, 48));
  CHECK(partition(m, 30.) == 3);
}

TEST_CASE("chamfered box: 26 planar patches (45 and 35.3 degree edges)", "[g1]")
{
  std::vector<Point> pts;
  const double a = 5, b = 4, c = 3, d = 1;
  for(int sx : {-1, 1})
    for(int sy : {-1, 1})
      for(int sz : {-1, 1})
      {
        pts.emplace_back(sx * a, sy * (b - d), sz * (c - d));
        pts.emplace_back(sx * (a - d), sy * b, sz * (c - d));
        pts.emplace_back(sx * (a - d), sy * (b - d), sz * c);
      }
  Mesh m;
  CGAL::convex_hull_3(pts.begin(), pts.end(), m);
  CHECK(partition(m, 30.) == 26);
  CHECK(partition(m, 40.) == 7); // 35.3-degree corner triangles join all chamfers into one ring: 6 + 1
}

TEST_CASE("parallel and sequential runs give the same patches, counts and edges", "[g1][parallel]")
{
  // a bundled CAD part: many patches, degenerate-free, large enough for several TBB blocks
  Mesh m;
  SP::IO::read_polygon_mesh_in_order(std::string(SP_EXAMPLE_DATA_DIR) + "/plate_holes.off", m);
  auto seq = m.add_property_map<Mesh::Face_index, std::size_t>("f:seq", 0).first;
  auto par = m.add_property_map<Mesh::Face_index, std::size_t>("f:par", 0).first;
  auto seq_edges = m.add_property_map<Mesh::Edge_index, bool>("e:seq", false).first;
  auto par_edges = m.add_property_map<Mesh::Edge_index, bool>("e:par", false).first;
  SP::Partition_statistics s1, s2;
  const std::size_t n1 = SP::g1_partition<CGAL::Sequential_tag>(m, seq, SP::parameters::edge_is_feature_map(seq_edges).partition_statistics(std::ref(s1)));
  const std::size_t n2 = SP::g1_partition<CGAL::Parallel_if_available_tag>(m, par, SP::parameters::edge_is_feature_map(par_edges).partition_statistics(std::ref(s2)));
  CHECK(n1 == n2);
  CHECK(n1 == 9);
  CHECK(s1.number_of_g1_edges == s2.number_of_g1_edges);
  CHECK(s1.number_of_border_edges == s2.number_of_border_edges);
  bool same = true;
  for(auto f : m.faces()) same = same && seq[f] == par[f];
  for(auto e : m.edges()) same = same && seq_edges[e] == par_edges[e];
  CHECK(same);
}

TEST_CASE("the union-find gives the patches and ids of the paper's breadth-first growth", "[g1]")
{
  // a coarse jittered sphere with its faces shuffled: hundreds of patches at 10 degrees,
  // whose smallest faces are spread over the index range
  Soup soup = icosphere_soup(1., 3, 0.4, 11u);
  std::mt19937 rng(5u);
  std::shuffle(soup.faces.begin(), soup.faces.end(), rng);
  Mesh m = to_mesh(soup);
  for(double angle : {2., 10., 25.})
  {
    auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:pid", 0).first;
    const std::size_t n = SP::g1_partition(m, pid, SP::parameters::dihedral_angle_threshold(angle));

    // reference: FIFO breadth-first growth seeded in face order, on the same normals
    SP::internal::Face_graph_arrays a;
    SP::internal::build_arrays_from_parameters(m, SP::parameters::default_values(), a, false);
    std::vector<SP::internal::Vec3> normals;
    SP::internal::compute_newell_normals(a, normals);
    const double cos_threshold = std::cos(angle * CGAL_PI / 180.) - 1e-12;
    std::vector<std::size_t> reference(a.number_of_faces, std::size_t(-1));
    std::size_t patches = 0;
    for(std::size_t seed = 0; seed < a.number_of_faces; ++seed)
    {
      if(reference[seed] != std::size_t(-1)) continue;
      std::vector<std::size_t> queue{seed};
      reference[seed] = patches;
      for(std::size_t head = 0; head < queue.size(); ++head)
        for(std::size_t c = a.face_start[queue[head]]; c < a.face_start[queue[head] + 1]; ++c)
        {
          const auto g = a.corner_neighbor[c];
          if(g == SP::internal::NO_FACE || reference[g] != std::size_t(-1)) continue;
          if(SP::internal::dot(normals[queue[head]], normals[g]) < cos_threshold) continue;
          reference[g] = patches;
          queue.push_back(g);
        }
      ++patches;
    }
    CHECK(n == patches);
    CHECK(n > (angle < 5. ? 500u : 1u));
    bool same = true;
    for(auto f : m.faces()) same = same && pid[f] == reference[f.idx()];
    CHECK(same);
    m.remove_property_map(pid);
  }
}

TEST_CASE("threshold: an edge at 29 degrees does not split, one at 31 does", "[g1]")
{
  CHECK(partition(hinge(29.), 30.) == 1);
  CHECK(partition(hinge(31.), 30.) == 2);
  CHECK(partition(hinge(31.), 180.) == 1);
  CHECK(partition(hinge(1.), 0.) == 2);
}

TEST_CASE("open patch: border edges bound it and are counted", "[g1]")
{
  const Mesh m = to_mesh(plane_soup(1., 4));
  SP::Partition_statistics s;
  CHECK(partition(m, 30., &s) == 1);
  CHECK(s.number_of_border_edges == 16);
  CHECK(s.number_of_g1_edges == 0);
}

TEST_CASE("non-manifold edge: split by the reader into borders, which bound patches", "[g1]")
{
  // three coplanar-free fins on one edge
  const std::string path = "nonmanifold_edge_test.off";
  {
    std::ofstream out(path);
    out << "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0.1\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  }
  Mesh m;
  const SP::IO::Input_summary in = SP::IO::read_polygon_mesh_in_order(path, m);
  CHECK(in.number_of_non_manifold_edges == 1);
  CHECK(num_faces(m) == 3);
  // at 180 degrees nothing splits by angle: only the border edges separate the fins
  CHECK(partition(m, 180.) >= 2);
  std::remove(path.c_str());
}

TEST_CASE("degenerate face: it joins a neighbouring patch and is counted", "[g1]")
{
  Soup s;
  s.points = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(2, 2, 0), Point(0, 2, 0)};
  s.faces = {{0, 2, 1}, {0, 1, 4}, {1, 2, 3}, {1, 3, 4}}; // (0,2,1) is collinear: zero area
  const Mesh m = to_mesh(s);
  REQUIRE(num_faces(m) == 4);
  SP::Partition_statistics st;
  CHECK(partition(m, 30., &st) == 1);
  CHECK(st.number_of_degenerate_faces == 1);
  // a mesh made of degenerate faces only still gets one patch per connected cluster
  Soup z;
  z.points = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)};
  z.faces = {{0, 1, 2}};
  CHECK(partition(to_mesh(z), 30., &st) == 1);
  CHECK(st.number_of_degenerate_faces == 1);
}

TEST_CASE("genericity: Surface_mesh with std::size_t ids and Polyhedron_3 with a dynamic map", "[g1]")
{
  Mesh m = quad_box();
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  Polyhedron poly;
  CGAL::copy_face_graph(m, poly);
  auto pid = get(CGAL::dynamic_face_property_t<int>(), poly);
  CHECK(SP::g1_partition(poly, pid) == 6);
  std::set<int> ids;
  for(auto f : faces(poly)) ids.insert(get(pid, f));
  CHECK(ids == std::set<int>{0, 1, 2, 3, 4, 5});
  auto pid2 = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::g1_partition(m, pid2, SP::parameters::vertex_point_map(get(CGAL::vertex_point, m))) == 6);
}

TEST_CASE("invalid input throws a clear exception", "[g1][bad-input]")
{
  Mesh empty;
  auto pid = empty.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK_THROWS_AS(SP::g1_partition(empty, pid), SP::Invalid_input);
  CHECK_THROWS_WITH(SP::g1_partition(empty, pid), Catch::Contains("no faces"));

  Mesh m = hinge(10.);
  auto mp = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  for(double bad : {-1., 181., std::numeric_limits<double>::quiet_NaN()})
    CHECK_THROWS_WITH(SP::g1_partition(m, mp, SP::parameters::dihedral_angle_threshold(bad)),
                      Catch::Contains("dihedral_angle_threshold"));
  m.point(*m.vertices().begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  CHECK_THROWS_WITH(SP::g1_partition(m, mp), Catch::Contains("non-finite"));
}
