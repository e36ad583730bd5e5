// Accuracy of the nodal curvature estimators against analytic surfaces. Meshes are built in
// code (analytic_meshes.h), regular and irregular (jittered parameters, random diagonals:
// valences 4 to 8), at three densities; every node lies on the exact surface.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "analytic_meshes.h"

#include <CGAL/Surface_partitioning/vertex_curvatures.h>
#include <CGAL/Surface_partitioning/g1_partition.h>

#include <cmath>
#include <functional>

namespace SP = CGAL::Surface_partitioning;
using namespace sp_test;
using SP::Curvature_estimator;

namespace {

struct Errors
{
  double rms = 0., max = 0.;
  std::size_t count = 0, invalid = 0;
  bool ordered = true; // k1 >= k2 everywhere
};

// Errors of k1 and k2 over the vertices accepted by `use`, on one patch covering the mesh.
Errors measure(const Soup& s, const std::function<Exact_curvature(const Point&)>& exact, Curvature_estimator e,
               const std::function<bool(const Point&)>& use = nullptr)
{
  const Mesh m = to_mesh(s);
  auto pid = get(CGAL::dynamic_face_property_t<int>(), m);
  for(auto f : m.faces()) put(pid, f, 0);
  const SP::Patch_curvatures c =
    SP::estimate_patch_vertex_curvatures<CGAL::Sequential_tag>(m, pid, SP::parameters::curvature_estimator(e));
  Errors r;
  double se = 0.;
  for(auto v : m.vertices())
  {
    const Point& p = m.point(v);
    if(use && !use(p)) continue;
    const SP::Curvature_record* rec = c.find(v.idx(), 0);
    if(rec == nullptr || !rec->valid) { ++r.invalid; continue; }
    const Exact_curvature x = exact(p);
    const double e1 = rec->k1 - x.k1, e2 = rec->k2 - x.k2;
    se += e1 * e1 + e2 * e2;
    r.max = std::max({r.max, std::abs(e1), std::abs(e2)});
    r.count += 2;
    if(rec->k1 < rec->k2) r.ordered = false;
  }
  r.rms = std::sqrt(se / double(r.count));
  return r;
}

Exact_curvature unit_sphere(const Point&) { return {1., 1.}; }

const Curvature_estimator all_estimators[] = {Curvature_estimator::QUADRIC, Curvature_estimator::QUARTIC,
                                              Curvature_estimator::JET2, Curvature_estimator::JET4};

} // namespace

TEST_CASE("sphere: accuracy, convergence, sign and order", "[curvature]")
{
  // Irregular icospheres, levels 4, 5, 6 (h halves each time).
  for(Curvature_estimator e : all_estimators)
  {
    std::vector<double> rms;
    for(int level : {4, 5, 6})
    {
      const Errors r = measure(icosphere_soup(1., level, 0.3), unit_sphere, e);
      CHECK(r.invalid == 0);
      CHECK(r.ordered);
      rms.push_back(r.rms);
    }
    INFO(SP::curvature_estimator_name(e) << " RMS " << rms[0] << " " << rms[1] << " " << rms[2]);
    // Degree-2 fits converge as h^2 on the sphere (measured order 2.0); degree 4 faster.
    CHECK(std::log2(rms[0] / rms[1]) >= 1.5);
    CHECK(std::log2(rms[1] / rms[2]) >= 1.5);
    // RMS bounds at level 6 (h ~ 0.017): about twice the measured 8.5e-5 (degree 2), 1.7e-7 (degree 4)
    const bool quartic = e == Curvature_estimator::QUARTIC || e == Curvature_estimator::JET4;
    CHECK(rms[2] < (quartic ? 4e-7 : 2e-4));
  }
  // Sign convention: convex with respect to outward normals is positive, on a sphere of radius 2.
  const Mesh m = to_mesh(icosphere_soup(2., 3));
  auto pid = get(CGAL::dynamic_face_property_t<int>(), m);
  for(auto f : m.faces()) put(pid, f, 0);
  const SP::Patch_curvatures c = SP::estimate_patch_vertex_curvatures(m, pid);
  for(const SP::Curvature_record& r : c.records())
  {
    CHECK(r.k1 == Approx(0.5).epsilon(0.02)); // 2% at 642 vertices
    CHECK(r.mean() > 0.);
    CHECK(r.gaussian() == Approx(0.25).epsilon(0.04));
    const double nl = std::sqrt(r.normal()[0] * r.normal()[0] + r.normal()[1] * r.normal()[1] + r.normal()[2] * r.normal()[2]);
    CHECK(nl == Approx(1.));
  }
}

TEST_CASE("our estimators are at least as accurate as their jet counterparts", "[curvature]")
{
  // Same neighbourhoods (quadric/jet2: adaptive 1-ring; quartic/jet4: adaptive 2-ring).
  const Soup sphere = icosphere_soup(1., 5, 0.3);
  const Soup torus = torus_soup(3., 1., 192, 64, 0.3, 5);
  auto tor = [](const Point& p) { return torus_curvature(3., 1., p); };
  const Errors q = measure(sphere, unit_sphere, Curvature_estimator::QUADRIC);
  const Errors j2 = measure(sphere, unit_sphere, Curvature_estimator::JET2);
  const Errors q4 = measure(sphere, unit_sphere, Curvature_estimator::QUARTIC);
  const Errors j4 = measure(sphere, unit_sphere, Curvature_estimator::JET4);
  CHECK(q.rms <= j2.rms);
  CHECK(q4.rms <= j4.rms);
  const Errors tq = measure(torus, tor, Curvature_estimator::QUADRIC);
  const Errors tj2 = measure(torus, tor, Curvature_estimator::JET2);
  const Errors tq4 = measure(torus, tor, Curvature_estimator::QUARTIC);
  const Errors tj4 = measure(torus, tor, Curvature_estimator::JET4);
  CHECK(tq.rms <= tj2.rms);
  CHECK(tq4.rms <= tj4.rms);
  // Agreement with the counterpart: the same model up to the constant term, so the RMS
  // errors differ by less than 50% (measured 7-40%).
  CHECK(std::abs(q.rms - j2.rms) < 0.5 * j2.rms);
  CHECK(std::abs(q4.rms - j4.rms) < 0.5 * j4.rms);
}

TEST_CASE("cylinder, torus, saddle, ellipsoid and plane", "[curvature]")
{
  const double R = 2.;
  auto away_from_rims = [](const Point& p) { return std::abs(p.z()) < 1.5; }; // height 4
  auto cyl = [R](const Point&) { return Exact_curvature{1. / R, 0.}; };
  auto tor = [](const Point& p) { return torus_curvature(3., 1., p); };
  auto sad = [](const Point& p) { return saddle_curvature(p); };
  auto interior = [](const Point& p) { return std::abs(p.x()) < 0.8 && std::abs(p.y()) < 0.8; }; // of [-1, 1]^2
  auto ell = [](const Point& p) { return ellipsoid_curvature(3., 2., 1., p); };

  for(Curvature_estimator e : {Curvature_estimator::QUADRIC, Curvature_estimator::QUARTIC})
  {
    const bool quartic = e == Curvature_estimator::QUARTIC;
    INFO(SP::curvature_estimator_name(e));
    // Bounds are about 2-3 times the errors measured at these densities; the irregular
    // quadric max error is dominated by the few valence-4 nodes.
    for(bool irregular : {false, true})
    {
      const double j = irregular ? 0.3 : 0.;
      const unsigned seed = irregular ? 5u : 0u;
      std::vector<double> rms;
      for(int n : {32, 64, 128})
      {
        const Errors c = measure(cylinder_soup(R, 4., n, n / 2, j, seed), cyl, e, away_from_rims);
        CHECK(c.ordered);
        CHECK(c.invalid == 0);
        rms.push_back(c.rms);
      }
      INFO("cylinder irregular=" << irregular << " RMS " << rms[0] << " " << rms[1] << " " << rms[2]);
      CHECK(rms[2] < (quartic ? 2e-4 : 6e-3));
      CHECK(rms[2] < rms[0]); // converges

      const Errors t = measure(torus_soup(3., 1., 192, 64, j, seed), tor, e);
      INFO("torus RMS " << t.rms << " max " << t.max);
      CHECK(t.ordered);
      CHECK(t.rms < (quartic ? 1e-3 : (irregular ? 2e-2 : 4e-3)));

      const Errors s = measure(saddle_soup(1., 64, j, seed), sad, e, interior);
      INFO("saddle RMS " << s.rms << " max " << s.max);
      CHECK(s.rms < (quartic ? 1e-3 : 1e-2));

      const Errors p = measure(plane_soup(1., 16, j, seed), [](const Point&) { return Exact_curvature{0., 0.}; }, e);
      CHECK(p.max < 1e-9); // exactly planar points: zero up to rounding
    }
    const Errors el = measure(ellipsoid_soup(3., 2., 1., 5, 0.3), ell, e);
    INFO("ellipsoid RMS " << el.rms << " max " << el.max);
    CHECK(el.rms < (quartic ? 1e-3 : 2e-2));
  }
}

TEST_CASE("torus: both signs of the Gaussian curvature", "[curvature]")
{
  const Mesh m = to_mesh(torus_soup(3., 1., 96, 32));
  auto pid = get(CGAL::dynamic_face_property_t<int>(), m);
  for(auto f : m.faces()) put(pid, f, 0);
  const SP::Patch_curvatures c = SP::estimate_patch_vertex_curvatures(m, pid);
  int positive = 0, negative = 0;
  for(auto v : m.vertices())
  {
    const Point& p = m.point(v);
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    const SP::Curvature_record& r = *c.find(v.idx(), 0);
    if(rho > 3.5) { CHECK(r.gaussian() > 0.); ++positive; }  // outer equator region
    if(rho < 2.5) { CHECK(r.gaussian() < 0.); ++negative; }  // inner region
    CHECK(r.k12() == Approx(0.5 * (r.k1 - r.k2)));
  }
  CHECK(positive > 0);
  CHECK(negative > 0);
}

TEST_CASE("a record stays at 48 bytes", "[curvature][memory]")
{
  // the records are the pipeline's largest array (one per vertex and patch; issue 5: memory)
  CHECK(sizeof(SP::Curvature_record) <= 48);
}

TEST_CASE("directional values: Euler's formula and the geodesic torsion", "[curvature]")
{
  SP::Curvature_record r;
  r.valid = true;
  r.k1 = 0.5;
  r.k2 = 0.;
  r.set_frame({1., 0., 0.}, {0., 1., 0.});
  CHECK(r.min_direction() == std::array<double, 3>{0., 0., 1.}); // normal x max_direction
  const double t = 0.3;
  const std::array<double, 3> dir{0.2, std::cos(t), std::sin(t)}; // the normal part is projected away
  CHECK(r.normal_curvature(dir) == Approx(0.5 * std::cos(t) * std::cos(t)));
  CHECK(r.geodesic_torsion(dir) == Approx(-0.5 * std::sin(t) * std::cos(t)));
  CHECK(r.directional_value(SP::Curvature_type::K12, dir) == Approx(r.geodesic_torsion(dir)));
  CHECK(r.directional_value(SP::Curvature_type::MEAN, dir) == Approx(0.25));
}

TEST_CASE("patch borders: a rim vertex has one record per patch", "[curvature]")
{
  const double R = 2.;
  Profile p;
  p.add_line(0., 0., R, 0., 6);
  p.add_line(R, 0., R, 4., 16);
  p.add_line(R, 4., 0., 4., 6);
  Mesh m = to_mesh(revolution_soup(p, 64));
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  REQUIRE(SP::g1_partition(m, g1) == 3);
  const SP::Patch_curvatures c = SP::estimate_patch_vertex_curvatures(m, g1);
  std::size_t rims = 0;
  for(auto v : m.vertices())
  {
    const Point& q = m.point(v);
    if(!(std::abs(q.z()) < 1e-9 && std::abs(std::hypot(q.x(), q.y()) - R) < 1e-9)) continue;
    ++rims;
    REQUIRE(c.first_record(v.idx() + 1) - c.first_record(v.idx()) == 2);
    for(std::size_t i = c.first_record(v.idx()); i < c.first_record(v.idx() + 1); ++i)
    {
      const SP::Curvature_record& r = c.records()[i];
      REQUIRE(r.valid);
      const bool cap = std::abs(r.normal()[2]) > 0.9;
      if(cap) { CHECK(std::abs(r.k1) < 1e-9); CHECK(std::abs(r.k2) < 1e-9); }
      else { CHECK(r.k1 == Approx(1. / R).epsilon(0.05)); CHECK(std::abs(r.k2) < 0.05); } // one-sided rim fit: 5%
    }
  }
  CHECK(rims == 64);
}

// A sheet z = a w(x) |y - 1/2| over the unit square: a crease of 60 degrees between two planes
// for x <= 1/2 whose angle fades to 0 at x = 1, so that it ends inside the sheet (an open
// crease: one G1 patch).
static Mesh sheet_with_open_crease(int n = 40)
{
  const double a = std::tan(CGAL_PI / 6.);
  return to_mesh(grid_soup(n, n, false, false, [a](double x, double y) {
    const double w = x <= 0.5 ? 1. : 2. * (1. - x);
    return Point(x, y, a * w * std::abs(y - 0.5));
  }));
}

TEST_CASE("open creases: a vertex on one gets a record per side, and no fit crosses it", "[curvature][crease]")
{
  Mesh m = sheet_with_open_crease();
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  REQUIRE(SP::g1_partition(m, g1) == 1); // the crease separates no patches
  const SP::Patch_curvatures c = SP::estimate_patch_vertex_curvatures(m, g1);
  std::size_t on_crease = 0;
  for(auto v : m.vertices())
  {
    const Point& q = m.point(v);
    if(!(std::abs(q.y() - 0.5) < 1e-9 && q.x() > 0.05 && q.x() < 0.4)) continue;
    ++on_crease;
    REQUIRE(c.first_record(v.idx() + 1) - c.first_record(v.idx()) == 2);
    for(std::size_t i = c.first_record(v.idx()); i < c.first_record(v.idx() + 1); ++i)
    {
      const SP::Curvature_record& r = c.records()[i];
      REQUIRE(r.valid);
      // every neighbourhood point lies on its side's plane: zero up to rounding (a fit
      // across the crease gives |H| of the order of the angle over the spacing, ~20)
      CHECK(std::abs(r.k1) < 1e-8);
      CHECK(std::abs(r.k2) < 1e-8);
      CHECK(std::abs(r.normal()[2]) == Approx(std::cos(CGAL_PI / 6.)).epsilon(1e-6)); // the side's own normal
    }
  }
  CHECK(on_crease == 13);
  // where the crease has faded below the G1 angle, with smooth surroundings, one record
  for(auto v : m.vertices())
  {
    const Point& q = m.point(v);
    if(std::abs(q.y() - 0.5) < 1e-9 && q.x() > 0.95 && q.x() < 1.)
      CHECK(c.first_record(v.idx() + 1) - c.first_record(v.idx()) == 1);
  }
  // 180 degrees: no crease, one record per vertex of the patch
  const SP::Patch_curvatures across =
    SP::estimate_patch_vertex_curvatures(m, g1, SP::parameters::dihedral_angle_threshold(180.));
  CHECK(across.records().size() == num_vertices(m));
}

TEST_CASE("a coarse fillet is no crease: its rows turn as much as the edge", "[curvature][crease]")
{
  // plane | quarter circle of radius 1 in two elements (45 degrees per edge) | plane
  Profile p;
  p.add_line(-6., 0., 0., 0., 12);
  p.add_arc(0., 1., 1., -0.5 * CGAL_PI, 0., 2);
  p.add_line(1., 1., 1., 7., 12);
  Mesh m = to_mesh(extrusion_soup(p, 6., 12));
  auto one_patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:one", 0).first; // as in a closed part
  const SP::Patch_curvatures c = SP::estimate_patch_vertex_curvatures(m, one_patch);
  CHECK(c.records().size() == num_vertices(m)); // the 45-degree edge in the middle splits no vertex
}

// CAD "export STL" tessellations (issue 31): a cylinder face is one strip of triangles as long as
// the face between its two circles, fans close poles and apexes, a plane is a few slivers. The
// angular steps are those of the tessellated data: 0.5 rad (coarse) and 0.2 rad (fine).
TEST_CASE("CAD tessellations: sliver strips at aspect ratios up to 10^4, fans and two-triangle planes",
          "[curvature][tessellation]")
{
  auto cylinder = [](const Point&) { return Exact_curvature{1., 0.}; };
  for(int around : {12, 32}) // 0.52 and 0.20 rad per segment
  {
    const double chord = 2. * std::sin(CGAL_PI / around);
    for(int rows : {1, 2, 3})
    {
      std::vector<double> rms;
      for(double aspect : {1., 10., 100., 1000., 10000.}) // row height over chord
      {
        INFO("around " << around << " rows " << rows << " aspect " << aspect);
        const Errors e = measure(cylinder_soup(1., aspect * chord * rows, around, rows), cylinder, Curvature_estimator::QUADRIC);
        CHECK(e.invalid == 0); // the unscaled normal equations failed from aspect 1000 on
        CHECK(e.ordered);
        rms.push_back(e.rms);
        // One row: two circles of nodes, on which a height function cannot tell u^2 from u (it was
        // 40-70 % off). The normal-curvature fit is exact on circles up to the normal's error
        // (measured 1.1 % at aspect 1 and 30 degrees, under 1e-3 from aspect 10).
        if(rows == 1) CHECK(e.max < (aspect <= 10. ? 2e-2 : 1e-3));
      }
      if(rows == 1) continue;
      // Several rows: the paper's quadric, whose error is that of a parabola through chords of a
      // circle (measured RMS 0.12-0.15 at 30 degrees over two rings, 0.018-0.021 at 11 degrees),
      // at every aspect ratio (it reached 0.12 at 11 degrees and aspect 2500 before the equations
      // were scaled per monomial).
      for(double r : rms) CHECK(r < (around == 12 ? 0.16 : 0.025));
    }
  }

  // A plane of two triangles, and a sliver plane between two rows of unevenly spaced nodes
  // (0.1 wide, 2.5 and 7.7 long: aspect ratios up to 77): exactly flat, and no record is invalid.
  auto flat = [](const Point&) { return Exact_curvature{0., 0.}; };
  const Errors two = measure(plane_soup(1., 1), flat, Curvature_estimator::QUADRIC);
  CHECK(two.invalid == 0);
  CHECK(two.max == 0.);
  Soup strip;
  for(int i = 0; i <= 40; ++i) strip.points.emplace_back(2.5 * i, 0., 0.);
  for(int i = 0; i <= 13; ++i) strip.points.emplace_back(100. * i / 13., 0.1, 0.);
  for(std::size_t low = 0, high = 41; low < 40 || high < 54;) // advancing along both rows
    if(high == 54 || (low < 40 && strip.points[low + 1].x() <= strip.points[high + 1 < 54 ? high + 1 : high].x()))
    { strip.faces.push_back({low, low + 1, high}); ++low; }
    else { strip.faces.push_back({low, high + 1, high}); ++high; }
  const Errors sliver_plane = measure(strip, flat, Curvature_estimator::QUADRIC);
  CHECK(sliver_plane.invalid == 0); // 23 of 55 were
  CHECK(sliver_plane.max < 1e-12);

  // A cone between its apex and a border in one row of 12 spokes (21 degrees between faces):
  // a fan is no crease. The spokes have no edge around them that touches neither end, which
  // read as a flat background and made every spoke a shallow crease, splitting every rim node.
  Profile cone;
  cone.add_line(1., 0., 0., 1., 1);
  const Mesh fan = to_mesh(revolution_soup(cone, 12));
  auto one = get(CGAL::dynamic_face_property_t<int>(), fan);
  for(auto f : fan.faces()) put(one, f, 0);
  const SP::Patch_curvatures c = SP::estimate_patch_vertex_curvatures(fan, one);
  CHECK(c.records().size() == num_vertices(fan));
  CHECK(c.number_of_invalid_records() == 0);

  // A UV sphere with pole fans at 0.2 rad: every record valid, within the quadric's chord bias
  // (measured RMS 0.014, max 0.038).
  Profile meridian;
  meridian.add_arc(0., 0., 1., -0.5 * CGAL_PI, 0.5 * CGAL_PI, 16);
  const Errors sphere = measure(revolution_soup(meridian, 32), unit_sphere, Curvature_estimator::QUADRIC);
  CHECK(sphere.invalid == 0);
  CHECK(sphere.rms < 0.025);
  CHECK(sphere.max < 0.06);
}

TEST_CASE("bad input gives flagged records, never a crash or a silent NaN", "[curvature][bad-input]")
{
  auto records = [](const Soup& s) {
    const Mesh m = to_mesh(s);
    auto pid = get(CGAL::dynamic_face_property_t<int>(), m);
    for(auto f : m.faces()) put(pid, f, 0);
    return SP::estimate_patch_vertex_curvatures(m, pid);
  };
  auto all_flagged = [](const SP::Patch_curvatures& c) {
    for(const SP::Curvature_record& r : c.records())
      if(r.valid || !std::isnan(r.k1)) return false;
    return true;
  };
  auto all_finite_or_flagged = [](const SP::Patch_curvatures& c) {
    for(const SP::Curvature_record& r : c.records())
      if(r.valid ? !(std::isfinite(r.k1) && std::isfinite(r.k2)) : !std::isnan(r.k1)) return false;
    return true;
  };
  // one triangle: flat, with two neighbours per node (a plane of its own, as a CAD export gives)
  Soup tri;
  tri.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  tri.faces = {{0, 1, 2}};
  const SP::Patch_curvatures ct = records(tri);
  for(const SP::Curvature_record& r : ct.records()) CHECK((r.valid && r.k1 == 0. && r.k2 == 0.));
  // two triangles folded: the fold's nodes see three directions, which fix a shape operator
  Soup two = tri;
  two.points.push_back(Point(1, 1, 0.2));
  two.faces.push_back({1, 3, 2});
  CHECK(all_finite_or_flagged(records(two)));
  // a node alone with one neighbour direction (a degenerate triangle) is flagged
  Soup needle;
  needle.points = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)};
  needle.faces = {{0, 1, 2}};
  CHECK(all_flagged(records(needle)));
  Soup line; // collinear points: a degenerate strip
  for(int i = 0; i < 8; ++i) line.points.emplace_back(i, 0, 0);
  for(int i = 0; i + 2 < 8; ++i) line.faces.push_back({std::size_t(i), std::size_t(i + 1), std::size_t(i + 2)});
  const SP::Patch_curvatures cl = records(line);
  for(const SP::Curvature_record& r : cl.records()) CHECK((!r.valid || std::isfinite(r.k1)));
  CHECK(cl.number_of_invalid_records() == cl.records().size());
  // a duplicated vertex: two coincident nodes in a small fan
  Soup dup;
  dup.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(-1, 0, 0), Point(0, -1, 0), Point(1, 0, 0)};
  dup.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}};
  const SP::Patch_curvatures cd = records(dup);
  for(const SP::Curvature_record& r : cd.records()) CHECK((r.valid ? std::isfinite(r.k1) : std::isnan(r.k1)));
  // negative patch ids are rejected
  const Mesh m = to_mesh(tri);
  auto pid = get(CGAL::dynamic_face_property_t<int>(), m);
  for(auto f : m.faces()) put(pid, f, -1);
  CHECK_THROWS_AS(SP::estimate_patch_vertex_curvatures(m, pid), SP::Invalid_input);
}

TEST_CASE("parallel and sequential runs are bit-identical", "[curvature]")
{
  const Mesh m = to_mesh(torus_soup(3., 1., 150, 50, 0.3, 9));
  auto pid = get(CGAL::dynamic_face_property_t<int>(), m);
  for(auto f : m.faces()) put(pid, f, 0);
  for(Curvature_estimator e : {Curvature_estimator::QUADRIC, Curvature_estimator::QUARTIC})
  {
    const auto a = SP::estimate_patch_vertex_curvatures<CGAL::Sequential_tag>(m, pid, SP::parameters::curvature_estimator(e));
    const auto b = SP::estimate_patch_vertex_curvatures<CGAL::Parallel_if_available_tag>(m, pid, SP::parameters::curvature_estimator(e));
    REQUIRE(a.records().size() == b.records().size());
    bool identical = true;
    for(std::size_t i = 0; i < a.records().size(); ++i)
      identical = identical && a.records()[i].k1 == b.records()[i].k1 && a.records()[i].k2 == b.records()[i].k2 &&
                  a.records()[i].normal() == b.records()[i].normal() &&
                  a.records()[i].max_direction() == b.records()[i].max_direction();
    CHECK(identical);
  }
}
