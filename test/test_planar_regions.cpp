#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "analytic_meshes.h"

#include <CGAL/Surface_partitioning/planar_regions.h>
#include <CGAL/Surface_partitioning/hybrid_partition.h>

#include <limits>
#include <set>

namespace SP = CGAL::Surface_partitioning;
using namespace sp_test;

namespace {

// plane | fillet r = 1 | plane, extruded (one G1 patch)
Mesh rounded_edge()
{
  Profile p;
  p.add_line(-6., 0., 0., 0., 24);
  p.add_arc(0., 1., 1., -0.5 * CGAL_PI, 0., 12);
  p.add_line(1., 1., 1., 7., 24);
  return to_mesh(extrusion_soup(p, 6., 24));
}

} // namespace

TEST_CASE("planar regions inside one G1 patch: the two planes, not the fillet", "[planar]")
{
  Mesh m = rounded_edge();
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  REQUIRE(SP::g1_partition(m, g1) == 1);
  auto region = m.add_property_map<Mesh::Face_index, std::size_t>("f:planar", 0).first;
  const std::size_t n = SP::detect_planar_regions(m, g1, region);
  CHECK(n == 2);
  std::size_t fillet_planar = 0, plane_planar = 0, plane_faces = 0;
  for(auto f : m.faces())
  {
    double x = 0., y = 0.;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) { x += m.point(v).x() / 3.; y += m.point(v).y() / 3.; }
    const bool on_fillet = x > 0.05 && y < 0.95;
    const bool deep_plane = x < -1. || y > 2.;
    if(on_fillet && region[f] != std::numeric_limits<std::size_t>::max()) ++fillet_planar;
    if(deep_plane) { ++plane_faces; plane_planar += region[f] != std::numeric_limits<std::size_t>::max(); }
  }
  CHECK(fillet_planar == 0);
  CHECK(plane_planar == plane_faces);
}

TEST_CASE("the curvature threshold keeps a gentle cylinder from being a plane", "[planar]")
{
  // a cylinder of radius 50 meshed coarsely: neighbouring normals differ by 1.4 degrees (< beta),
  // but the element curvature 1/50 is far above beta / diagonal
  Mesh m = to_mesh(cylinder_soup(50., 20., 256, 8));
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  SP::g1_partition(m, g1);
  auto region = m.add_property_map<Mesh::Face_index, std::size_t>("f:planar", 0).first;
  CHECK(SP::detect_planar_regions(m, g1, region) == 0);
  // without the curvature test (threshold +inf) the mean-normal test still bounds the drift
  const std::size_t n = SP::detect_planar_regions(m, g1, region,
                                                 SP::parameters::planar_curvature_threshold(std::numeric_limits<double>::infinity()));
  CHECK(n >= 2);
}

TEST_CASE("planar regions in the hybrid pipeline stay whole", "[planar]")
{
  Mesh m = rounded_edge();
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  auto planar = m.add_property_map<Mesh::Face_index, bool>("f:planar", false).first;
  const std::size_t n = SP::hybrid_partition(m, pid, SP::parameters::use_planar_regions(true).face_is_planar_map(planar));
  CHECK(n >= 3);
  std::set<std::size_t> planar_ids;
  for(auto f : m.faces()) if(planar[f]) planar_ids.insert(pid[f]);
  CHECK(planar_ids.size() == 2);
}

TEST_CASE("planar bad input", "[planar][bad-input]")
{
  Mesh m = rounded_edge();
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  auto region = m.add_property_map<Mesh::Face_index, std::size_t>("f:planar", 0).first;
  CHECK_THROWS_AS(SP::detect_planar_regions(m, g1, region, SP::parameters::planar_angle_threshold(-5.)), SP::Invalid_input);
  CHECK_THROWS_AS(SP::detect_planar_regions(m, g1, region,
                                            SP::parameters::planar_curvature_threshold(std::numeric_limits<double>::quiet_NaN())),
                  SP::Invalid_input);
}
