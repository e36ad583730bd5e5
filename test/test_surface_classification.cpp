// Surface types and fitted primitives (beyond the paper) on analytic patches.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "analytic_meshes.h"

#include <CGAL/Surface_partitioning/hybrid_partition.h>

namespace SP = CGAL::Surface_partitioning;
using namespace sp_test;

namespace {

SP::Patch_surface classify(const Soup& s)
{
  const Mesh m = to_mesh(s);
  SP::Hybrid_partitioner hp(m, SP::parameters::g2_mode(SP::G2_mode::OFF).dihedral_angle_threshold(180.));
  REQUIRE(hp.number_of_patches() == 1);
  return hp.surface(0);
}

double length(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

} // namespace

TEST_CASE("plane", "[classification]")
{
  const SP::Patch_surface s = classify(plane_soup(2., 16, 0.3, 3));
  CHECK(s.type == SP::Surface_type::PLANE);
  CHECK(std::abs(s.normal[2]) == Approx(1.));
  CHECK(s.rms_residual < 1e-9);
}

TEST_CASE("sphere: centre and radius", "[classification]")
{
  Soup s = icosphere_soup(2., 4, 0.3);
  for(Point& p : s.points) p = Point(p.x() + 1., p.y() - 2., p.z() + 0.5);
  const SP::Patch_surface r = classify(s);
  CHECK(r.type == SP::Surface_type::SPHERE);
  CHECK(r.radius == Approx(2.).epsilon(0.01)); // 1%: the quadric's curvature error at 2562 vertices is ~0.1%
  CHECK(r.point[0] == Approx(1.).margin(0.02));
  CHECK(r.point[1] == Approx(-2.).margin(0.02));
  CHECK(r.point[2] == Approx(0.5).margin(0.02));
}

TEST_CASE("cylinder: axis and radius", "[classification]")
{
  const SP::Patch_surface r = classify(cylinder_soup(3., 6., 64, 24, 0.3, 4));
  CHECK(r.type == SP::Surface_type::CYLINDER);
  CHECK(r.radius == Approx(3.).epsilon(0.01));
  CHECK(std::abs(r.axis[2]) == Approx(1.).margin(1e-3));
  CHECK(std::hypot(r.point[0], r.point[1]) < 0.01);
}

TEST_CASE("cone: apex and half angle", "[classification]")
{
  // cone of half angle 30 degrees with apex at the origin, z from 1 to 3, normals outward
  const double t = 30. * CGAL_PI / 180.;
  const Soup s = grid_soup(64, 24, true, false, [t](double u, double v) {
    const double z = 1. + 2. * v, r = z * std::tan(t), a = -2. * CGAL_PI * u;
    return Point(r * std::cos(a), r * std::sin(a), z);
  });
  const SP::Patch_surface r = classify(s);
  CHECK(r.type == SP::Surface_type::CONE);
  CHECK(r.half_angle == Approx(30.).margin(0.5));
  CHECK(length(r.point) < 0.02);
}

TEST_CASE("torus: minor and major radius", "[classification]")
{
  const SP::Patch_surface r = classify(torus_soup(4., 1., 128, 32));
  CHECK(r.type == SP::Surface_type::TORUS);
  CHECK(r.radius == Approx(1.).epsilon(0.01));
  CHECK(r.major_radius == Approx(4.).epsilon(0.01));
  CHECK(std::abs(r.axis[2]) == Approx(1.).margin(1e-3));
}

TEST_CASE("freeform: the saddle", "[classification]")
{
  CHECK(classify(saddle_soup(1., 32)).type == SP::Surface_type::FREEFORM);
}
