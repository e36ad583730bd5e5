// Surface types and fitted primitives (beyond the paper) on analytic patches.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "analytic_meshes.h"

#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/partition_report.h>

#include <functional>
#include <sstream>
#include <string>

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
double dot3(const std::array<double, 3>& a, const Point& p, const std::array<double, 3>& o)
{
  return a[0] * (p.x() - o[0]) + a[1] * (p.y() - o[1]) + a[2] * (p.z() - o[2]);
}

// A cone of half angle 30 degrees with its apex at the origin, z from 1 to 3, normals outward.
Soup cone_soup()
{
  const double t = 30. * CGAL_PI / 180.;
  return grid_soup(64, 24, true, false, [t](double u, double v) {
    const double z = 1. + 2. * v, r = z * std::tan(t), a = -2. * CGAL_PI * u;
    return Point(r * std::cos(a), r * std::sin(a), z);
  });
}

// The RMS over the soup's points of a distance computed from the reported primitive.
double rms_of(const Soup& s, const std::function<double(const Point&)>& distance)
{
  double sum = 0.;
  for(const Point& p : s.points) sum += distance(p) * distance(p);
  return std::sqrt(sum / double(s.points.size()));
}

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
  const SP::Patch_surface r = classify(cone_soup());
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

TEST_CASE("a fillet two rows wide is a cylinder, a torus fillet round a hole a torus", "[classification]")
{
  // A quarter cylinder of radius 0.5 along x, 20 long, two rows across: its face normals take
  // two directions, so that the normals alone leave the axis anyone in a plane. Before session
  // 23 the feature map's axis test sent such fillets to the cone: this one came out freeform
  // (its cone fit is a cylinder, without an apex), those of rand_0007 cones of half angle
  // 0.03-0.2 degrees; and a torus fillet, whose small curvature reads as zero, a cone.
  const double r = 0.5;
  const SP::Patch_surface fillet = classify(grid_soup(2, 40, false, false, [r](double u, double v) {
    const double a = 0.5 * CGAL_PI * u;
    return Point(20. * v, r * std::cos(a), r * std::sin(a));
  }));
  CHECK(fillet.type == SP::Surface_type::CYLINDER);
  CHECK(fillet.radius == Approx(r).epsilon(0.01)); // the nodes lie on the cylinder
  CHECK(std::abs(fillet.axis[0]) == Approx(1.).margin(1e-6));
  // a quarter of a tube of radius 0.5 round a hole of radius 5 (major radius 5.5), four rows
  const double R = 5.5;
  const SP::Patch_surface round = classify(grid_soup(96, 4, true, false, [R, r](double u, double v) {
    const double a = 2. * CGAL_PI * u, t = CGAL_PI + 0.5 * CGAL_PI * v; // the inner, lower quarter
    return Point((R + r * std::cos(t)) * std::cos(a), (R + r * std::cos(t)) * std::sin(a), r * std::sin(t));
  }));
  CHECK(round.type == SP::Surface_type::TORUS);
  CHECK(round.radius == Approx(r).epsilon(0.01));
  CHECK(round.major_radius == Approx(R).epsilon(0.01));
}

TEST_CASE("a hole wall one sliver high, its nodes on its two end circles, is a cylinder, not a sphere", "[classification]")
{
  // A CAD tessellation's hole wall: one row of slivers between the two end circles (radius 5,
  // height 2.5). A sphere passes through both circles as exactly as the cylinder, and comes
  // first as the simpler primitive; the faces' own normals tell them apart: at the slivers'
  // centroids the sphere's tilt by 5 degrees. The nodes' estimated normals cannot, on a wall
  // one element high. Told apart with G2's margin (0.01 of the mean 1 - |cos|), 31 walls of
  // the tessellations (pure patches) came out spheres; with 0.001, 11.
  const SP::Patch_surface wall = classify(cylinder_soup(5., 2.5, 48, 1));
  INFO("type " << int(wall.type) << ", radius " << wall.radius << ", residual " << wall.rms_residual);
  CHECK(wall.type == SP::Surface_type::CYLINDER);
  CHECK(wall.radius == Approx(5.).epsilon(1e-6)); // the nodes lie on it
  CHECK(std::abs(wall.axis[2]) == Approx(1.).margin(1e-6));
}

TEST_CASE("no patch is called a primitive that misses it: a plane bent by 3 degrees is freeform", "[classification]")
{
  // Issue 30, item 4. A sheet 10 long with a bend of 0.05 rad in the middle (a crease G1 does
  // not see): its best plane misses its nodes by 0.07 (RMS), an eighth of a mean edge length,
  // and every other primitive by more than the report's 0.02: freeform. Until session 25 the
  // feature map alone called it a plane (its nodes' curvatures are 0 but on the crease).
  // Unbent, it is a plane.
  auto sheet = [](double bend) {
    return grid_soup(20, 10, false, false, [bend](double u, double v) {
      const double x = 10. * u - 5.;
      return Point(x, 5. * v, std::abs(x) * std::tan(bend));
    });
  };
  CHECK(classify(sheet(0.)).type == SP::Surface_type::PLANE);
  const SP::Patch_surface bent = classify(sheet(0.05));
  INFO("type " << int(bent.type) << ", residual " << bent.rms_residual);
  CHECK(bent.type == SP::Surface_type::FREEFORM);
}

TEST_CASE("freeform: an extruded ellipse, whose constant curvature is zero, is no torus", "[classification]")
{
  // Regression: a developable patch that is neither a cylinder nor a cone (one principal curvature
  // is 0 everywhere, the other from 0.17 to 0.46 in magnitude along the profile) was called a torus of tube radius 1 / k2, about
  // 2000 times the part's size on a random part. A torus's constant curvature is its tube's.
  Profile ellipse;
  for(int i = 0; i <= 48; ++i)
  {
    const double t = CGAL_PI * (0.8 - 0.6 * i / 48.);
    ellipse.points.push_back({3. * std::cos(t), 1.5 * std::sin(t)});
  }
  const SP::Patch_surface r = classify(extrusion_soup(ellipse, 6., 24));
  CHECK(r.type == SP::Surface_type::FREEFORM);
  CHECK((std::min)(std::abs(r.median_k1), std::abs(r.median_k2)) < 0.01); // one curvature is 0
}

TEST_CASE("freeform: the saddle", "[classification]")
{
  CHECK(classify(saddle_soup(1., 32)).type == SP::Surface_type::FREEFORM);
}

TEST_CASE("the residual is the RMS distance of the nodes to the reported primitive", "[classification]")
{
  // Regression: the torus reported a residual of 0 (its fit never set it). The nodes of these
  // meshes lie on the exact surfaces and the fitted parameters are within 1 % of the exact
  // ones, so the residuals are small but not 0; each must be what the reported parameters give
  // (to rounding: the same distances summed in the same order).
  auto from_axis = [](const SP::Patch_surface& r, const Point& p) {
    const double along = dot3(r.axis, p, r.point);
    const double dx = p.x() - r.point[0] - along * r.axis[0], dy = p.y() - r.point[1] - along * r.axis[1],
                 dz = p.z() - r.point[2] - along * r.axis[2];
    return std::make_pair(along, std::sqrt(dx * dx + dy * dy + dz * dz));
  };
  {
    Soup s = icosphere_soup(2., 4, 0.3);
    const SP::Patch_surface r = classify(s);
    REQUIRE(r.type == SP::Surface_type::SPHERE);
    const double expected = rms_of(s, [&](const Point& p) {
      return std::sqrt(CGAL::squared_distance(p, Point(r.point[0], r.point[1], r.point[2]))) - r.radius;
    });
    CHECK(r.rms_residual == Approx(expected).epsilon(1e-9));
    CHECK(expected < 0.01 * 2.);
  }
  {
    const Soup s = cylinder_soup(3., 6., 64, 24, 0.3, 4);
    const SP::Patch_surface r = classify(s);
    REQUIRE(r.type == SP::Surface_type::CYLINDER);
    const double expected = rms_of(s, [&](const Point& p) { return from_axis(r, p).second - r.radius; });
    CHECK(r.rms_residual == Approx(expected).epsilon(1e-9));
    CHECK(expected < 0.01 * 3.);
  }
  {
    const Soup s = cone_soup();
    const SP::Patch_surface r = classify(s);
    REQUIRE(r.type == SP::Surface_type::CONE);
    const double half = r.half_angle * CGAL_PI / 180.;
    const double expected = rms_of(s, [&](const Point& p) {
      const auto x = from_axis(r, p);
      return x.second * std::cos(half) - x.first * std::sin(half);
    });
    CHECK(r.rms_residual == Approx(expected).epsilon(1e-9));
    CHECK(expected < 0.01);
  }
  {
    // The least-squares fit recovers an exact torus to rounding (its residual is then 0 for
    // good): a torus squashed by 1 % along its axis lies on no torus, and its residual must be set.
    Soup s = torus_soup(4., 1., 128, 32);
    for(Point& p : s.points) p = Point(p.x(), p.y(), 0.99 * p.z());
    const SP::Patch_surface r = classify(s);
    REQUIRE(r.type == SP::Surface_type::TORUS);
    const double expected = rms_of(s, [&](const Point& p) {
      const auto x = from_axis(r, p);
      return std::hypot(x.second - r.major_radius, x.first) - r.radius;
    });
    CHECK(expected > 1e-6); // the nodes are not on the fitted torus to rounding: 0 is no residual
    CHECK(r.rms_residual == Approx(expected).epsilon(1e-9));
    CHECK(expected < 0.01);
    std::ostringstream report; // the report gives it too, as for the other primitives
    report.precision(10);
    SP::IO::internal::write_report_surface(report, r);
    const std::string text = report.str(), key = "\"rms_residual\": ";
    REQUIRE(text.find(key) != std::string::npos);
    CHECK(std::stod(text.substr(text.find(key) + key.size())) == Approx(expected).epsilon(1e-8));
  }
}

TEST_CASE("a patch's nodes gathered by sorting and by marking are the same samples", "[classification]")
{
  // gather_node_samples() sorts the corners of a small patch and marks those of a large one in
  // bit sets of the whole mesh. Both must list the same nodes in the same order (the residual
  // sums over them), with the same interior nodes' curvatures. The torus is cut into G1 patches
  // by angle: nodes on the cuts have one record per patch, and the faces are given unsorted.
  namespace I = SP::internal;
  const Mesh m = to_mesh(torus_soup(3., 1., 48, 16, 0.2, 9));
  auto part = [&](Mesh::Face_index f) {
    double x = 0., y = 0.;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) { x += m.point(v).x(); y += m.point(v).y(); }
    return std::size_t(std::floor((std::atan2(y, x) + CGAL_PI) / (2. * CGAL_PI) * 5.)) % 5;
  };
  auto g1 = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  for(auto f : m.faces()) put(g1, f, part(f));
  I::Mesh_state st;
  I::build_state_from_patches<CGAL::Sequential_tag>(m, g1, SP::parameters::default_values(), st);
  REQUIRE(st.curvatures.m_records.size() > num_vertices(m)); // the cuts' nodes have two records
  std::vector<std::vector<I::Index>> patches(5);
  for(auto f : m.faces()) patches[part(f)].push_back(I::Index(f.idx()));
  patches.push_back(patches[0]);
  patches.back().insert(patches.back().end(), patches[3].begin(), patches[3].end()); // two parts apart
  std::vector<I::Index> all;
  for(auto f : m.faces()) all.push_back(I::Index(f.idx()));
  patches.push_back(all);
  patches.push_back({patches[2][7]}); // one face
  for(std::vector<I::Index>& faces : patches)
  {
    std::reverse(faces.begin(), faces.end());
    I::Patch_samples sorted, marked;
    I::gather_node_samples(st, faces, sorted, I::Node_gathering::BY_SORTING);
    I::gather_node_samples(st, faces, marked, I::Node_gathering::BY_MARKING);
    REQUIRE(!sorted.points.empty());
    CHECK(sorted.points == marked.points);
    CHECK(sorted.k1 == marked.k1);
    CHECK(sorted.k2 == marked.k2);
  }
}
