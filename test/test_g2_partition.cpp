// G2 partition and the hybrid pipeline on analytic shapes that are G1-smooth everywhere, so
// that only curvature can separate their pieces.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "analytic_meshes.h"
#include "depth_first_recursion.h"
#include "state_checks.h"

#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <array>

#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

namespace SP = CGAL::Surface_partitioning;
using namespace sp_test;

namespace {

// plane | quarter-circle fillet of radius r | plane, extruded: a box edge rounded with r = 1
Mesh rounded_edge(int arc_cells = 12)
{
  Profile p;
  p.add_line(-6., 0., 0., 0., 24);
  p.add_arc(0., 1., 1., -0.5 * CGAL_PI, 0., arc_cells);
  p.add_line(1., 1., 1., 7., 24);
  return to_mesh(extrusion_soup(p, 6., 24));
}

// hemisphere | cylinder | hemisphere, radius 1, cylinder height 4 (closed, G1-smooth)
Mesh capsule()
{
  Profile p;
  p.add_arc(0., 0., 1., -0.5 * CGAL_PI, 0., 16);
  p.add_line(1., 0., 1., 4., 32);
  p.add_arc(0., 4., 1., 0., 0.5 * CGAL_PI, 16);
  return to_mesh(revolution_soup(p, 64));
}

// a plane continued by a tangent half cylinder of radius 1
Mesh plane_and_cylinder()
{
  Profile p;
  p.add_line(-8., 0., 0., 0., 32);
  p.add_arc(0., 1., 1., -0.5 * CGAL_PI, 0.5 * CGAL_PI, 24);
  return to_mesh(extrusion_soup(p, 8., 32));
}

// The G2 stage's state of mesh m taken as one G1 patch, as the automatic mode's steps see it.
void build_state_of_one_g1_patch(const Mesh& m, SP::internal::Mesh_state& st)
{
  CGAL::Constant_property_map<Mesh::Face_index, std::size_t> one_g1_patch(0);
  SP::internal::build_state_from_patches<CGAL::Sequential_tag>(m, one_g1_patch, SP::parameters::default_values(), st);
}

} // namespace

TEST_CASE("a box with one rounded edge: plane / fillet / plane", "[g2]")
{
  Mesh m = rounded_edge();
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  std::vector<std::size_t> parent;
  CHECK(SP::hybrid_partition(m, pid, SP::parameters::face_g1_patch_id_map(g1).patch_parent_output(std::ref(parent))) == 3);
  for(auto f : m.faces()) CHECK(g1[f] == 0); // G1-smooth: one G1 patch
  CHECK(parent == std::vector<std::size_t>{0, 0, 0});
  // the paper's single pass with the mean curvature separates it too
  CHECK(SP::hybrid_partition(m, pid, SP::parameters::g2_mode(SP::G2_mode::SINGLE)) == 3);
  CHECK(SP::hybrid_partition(m, pid, SP::parameters::g2_mode(SP::G2_mode::OFF)) == 1);
  // k1 separates planes (0) from the fillet (1)
  CHECK(SP::hybrid_partition(m, pid, SP::parameters::curvature_type(SP::Curvature_type::MAXIMUM_PRINCIPAL)) == 3);
}

TEST_CASE("g2_partition on given G1 patches equals the pipeline", "[g2][api]")
{
  Mesh m = rounded_edge();
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  auto ours = m.add_property_map<Mesh::Face_index, std::size_t>("f:g2", 0).first;
  auto pipeline = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  REQUIRE(SP::g1_partition(m, g1) == 1);
  std::vector<SP::Curvature_histogram> histograms;
  CHECK(SP::g2_partition(m, g1, ours, SP::parameters::histograms_output(std::ref(histograms))) == 3);
  CHECK(histograms.size() == 1);
  CHECK(SP::hybrid_partition(m, pipeline) == 3);
  for(auto f : m.faces()) CHECK(ours[f] == pipeline[f]);
  CHECK(SP::g2_partition(m, g1, ours, SP::parameters::g2_mode(SP::G2_mode::SINGLE)) == 3);
  CHECK(SP::g2_partition(m, g1, ours, SP::parameters::g2_mode(SP::G2_mode::OFF)) == 1);
  // bad input: a negative G1 id, a nonsense setting
  auto bad = get(CGAL::dynamic_face_property_t<int>(), m);
  for(auto f : m.faces()) put(bad, f, -1);
  CHECK_THROWS_AS(SP::g2_partition(m, bad, ours), SP::Invalid_input);
  CHECK_THROWS_AS(SP::g2_partition(m, g1, ours, SP::parameters::number_of_bins(1)), SP::Invalid_input);
  CHECK_THROWS_AS(SP::g2_partition(m, g1, ours, SP::parameters::dihedral_angle_threshold(-3.)), SP::Invalid_input);
}

TEST_CASE("a capsule split by Gaussian curvature", "[g2]")
{
  Mesh m = capsule();
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  const std::size_t n = SP::hybrid_partition(m, pid, SP::parameters::g2_mode(SP::G2_mode::SINGLE)
                                                        .curvature_type(SP::Curvature_type::GAUSSIAN));
  CHECK(n == 3);
  // the cylinder's faces (|z - 2| < 1.5) share one patch, the caps' (beyond the ends) others
  std::set<std::size_t> mid, ends;
  for(auto f : m.faces())
  {
    double z = 0.;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) { z += m.point(v).z(); ++k; }
    z /= k;
    if(std::abs(z - 2.) < 1.5) mid.insert(pid[f]);
    if(z < -0.3 || z > 4.3) ends.insert(pid[f]);
  }
  CHECK(mid.size() == 1);
  CHECK(ends.size() == 2);
  CHECK(ends.count(*mid.begin()) == 0);
  CHECK(SP::hybrid_partition(m, pid) == 3); // the automatic mode
}

TEST_CASE("a plane with a tangent cylinder", "[g2]")
{
  Mesh m = plane_and_cylinder();
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(m, pid) == 2);
  CHECK(SP::hybrid_partition(m, pid, SP::parameters::g2_mode(SP::G2_mode::SINGLE)) == 2);
}

// The area-weighted share of faces whose patch is the one of the most faces of their true
// piece (1 when the patches are the pieces).
template <typename Truth>
double agreement(const Mesh& m, const Mesh::Property_map<Mesh::Face_index, std::size_t>& pid, const Truth& truth_of)
{
  std::map<int, std::map<std::size_t, double>> votes;
  std::map<Mesh::Face_index, int> truth;
  double total = 0.;
  for(auto f : m.faces())
  {
    const double area = CGAL::Polygon_mesh_processing::face_area(f, m);
    truth[f] = truth_of(f);
    votes[truth[f]][pid[f]] += area;
    total += area;
  }
  double agree = 0.;
  for(const auto& v : votes)
  {
    double best = 0.;
    for(const auto& c : v.second) best = std::max(best, c.second);
    agree += best;
  }
  return agree / total;
}

Point centroid(const Mesh& m, Mesh::Face_index f)
{
  double x = 0., y = 0., z = 0.;
  int k = 0;
  for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) { x += m.point(v).x(); y += m.point(v).y(); z += m.point(v).z(); ++k; }
  return Point(x / k, y / k, z / k);
}

TEST_CASE("two cylinders of different radii tangent to each other", "[g2][automatic]")
{
  // arc of radius 4 (x <= 0) continued tangentially by an arc of radius 1.5, extruded
  Profile p;
  p.add_arc(0., 4., 4., -CGAL_PI, -0.5 * CGAL_PI, 24);
  p.add_arc(0., 1.5, 1.5, -0.5 * CGAL_PI, 0.25 * CGAL_PI, 24);
  Mesh m = to_mesh(extrusion_soup(p, 8., 32));
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(m, pid) == 2);
  CHECK(agreement(m, pid, [&](Mesh::Face_index f) { return centroid(m, f).x() < 0. ? 0 : 1; }) > 0.97);
}

TEST_CASE("a pipe elbow: the torus bend and the two legs come apart", "[g2][automatic][primitive]")
{
  // Torus section (bend radius 5, tube radius 1) between two tangent cylinders. On the torus
  // k2 and K pass through the cylinders' values, so curvature intervals leak along the lines
  // where the jump vanishes (method.md, "Automatic mode"): without the growth of primitives
  // into misfits this gave 2-8 patches. The bend lies on one torus: it takes what curvature
  // gave the legs; the faces of the legs it reaches where it is tangent to them go back to
  // their cylinders.
  Mesh m = to_mesh(pipe_elbow_soup(5., 1., 6., 24, 40, 32));
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(m, pid) == 3);
  // a row of cells is 1/24 of a leg: 0.97 allows a row or so
  CHECK(agreement(m, pid, [&](Mesh::Face_index f) {
    const Point c = centroid(m, f);
    return c.y() < 0. ? 0 : (c.x() > 5. ? 2 : 1);
  }) > 0.97);
}

TEST_CASE("a shallow crease of 12 degrees below the G1 angle separates two planes", "[g2][crease]")
{
  const double t = 12. * CGAL_PI / 180.;
  Profile p;
  p.add_line(-6., 0., 0., 0., 24);
  p.add_line(0., 0., 6. * std::cos(t), 6. * std::sin(t), 24);
  Mesh m = to_mesh(extrusion_soup(p, 6., 24));
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  CHECK(SP::hybrid_partition(m, pid, SP::parameters::face_g1_patch_id_map(g1)) == 2);
  for(auto f : m.faces()) CHECK(g1[f] == 0); // 12 < 30 degrees: one G1 patch
  CHECK(agreement(m, pid, [&](Mesh::Face_index f) { return centroid(m, f).x() < 0. ? 0 : 1; }) == Approx(1.));
  CHECK(SP::hybrid_partition(m, pid, SP::parameters::g2_mode(SP::G2_mode::SINGLE)) == 2);
}

// A floor (z = 0) and a wall (y = 1) along x in [0, 6], joined by a fillet of radius 1 for
// x >= 2.5 and meeting at a sharp 90-degree corner for x <= 1.5 (in between, the cross-section
// blends from one to the other): an open crease, from the border to where the fillet begins,
// so one G1 patch holds everything. Every column has the same nodes across: 24 cells on the
// floor, 12 on the fillet (or 6 + 6 on both sides of the corner), 24 on the wall.
Mesh sheet_with_partial_fillet()
{
  const int columns = 48, floor_cells = 24, arc_cells = 12, wall_cells = 24;
  auto section = [&](double x, int j) {
    if(j <= floor_cells) return Point(x, -6. + 6. * j / floor_cells, 0.);
    const int k = j - floor_cells;
    if(k <= arc_cells)
    {
      const double t = 0.5 * CGAL_PI * k / arc_cells;
      const double ay = std::sin(t), az = 1. - std::cos(t);  // on the fillet
      const double u = double(k) / arc_cells;                 // the corner (1, 0) at k = arc_cells / 2
      const double cy = u <= 0.5 ? 2. * u : 1., cz = u <= 0.5 ? 0. : 2. * u - 1.;
      const double w = std::min(1., std::max(0., x - 1.5));  // corner for x <= 1.5, fillet from 2.5
      return Point(x, (1. - w) * cy + w * ay, (1. - w) * cz + w * az);
    }
    return Point(x, 1., 1. + 6. * (k - arc_cells) / wall_cells);
  };
  Soup soup;
  const int rows = floor_cells + arc_cells + wall_cells + 1;
  for(int i = 0; i <= columns; ++i)
    for(int j = 0; j < rows; ++j) soup.points.push_back(section(6. * i / columns, j));
  for(int i = 0; i < columns; ++i)
    for(int j = 0; j + 1 < rows; ++j)
    {
      const std::size_t p00 = std::size_t(i * rows + j), p01 = p00 + 1, p10 = p00 + std::size_t(rows), p11 = p10 + 1;
      soup.faces.push_back({p00, p10, p11});
      soup.faces.push_back({p00, p11, p01});
    }
  return to_mesh(soup);
}

TEST_CASE("an open crease in a filleted sheet: floor and wall and fillet come out", "[g2][crease]")
{
  Mesh m = sheet_with_partial_fillet();
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  const std::size_t n = SP::hybrid_partition(m, pid, SP::parameters::face_g1_patch_id_map(g1));
  std::set<std::size_t> g1s;
  for(auto f : m.faces()) g1s.insert(g1[f]);
  REQUIRE(g1s.size() == 1); // the crease is open
  auto truth = [&](Mesh::Face_index f) {
    const Point c = centroid(m, f);
    if(c.z() < 1e-9) return 0;                // floor
    if(std::abs(c.y() - 1.) < 1e-9) return 1; // wall
    return 2;                                 // fillet, and the blend where it begins
  };
  INFO(n << " patches");
  // Floor, wall and fillet come out whole (measured: 2455, 2454 and 672 faces). The blend
  // zone, x in [1.5, 2.5], is neither corner nor fillet (3 % of the faces): its pieces are
  // allowed, up to three (measured 3), and count against the agreement (measured 0.977).
  CHECK(n >= 3);
  CHECK(n <= 6);
  CHECK(agreement(m, pid, truth) > 0.97);
}

namespace {

// A rounded box: the box [-a, a]^3 grown by r (6 planes, 12 fillets of radius r, 8 sphere
// corners; one G1 patch), meshed by mapping an n x n grid on each side of the cube of
// half-size a + r to it (p goes to q + r (p - q) / |p - q|, q the nearest point of the box).
Mesh rounded_box(double a, double r, int n)
{
  const double A = a + r;
  Soup s;
  std::map<std::array<int, 3>, std::size_t> index;
  auto node = [&](const std::array<int, 3>& ijk) {
    const auto it = index.find(ijk);
    if(it != index.end()) return it->second;
    std::array<double, 3> p, q;
    double d = 0.;
    for(int k = 0; k < 3; ++k)
    {
      p[k] = -A + 2. * A * ijk[k] / n;
      q[k] = std::clamp(p[k], -a, a);
      d += (p[k] - q[k]) * (p[k] - q[k]);
    }
    d = std::sqrt(d);
    s.points.push_back(Point(q[0] + r * (p[0] - q[0]) / d, q[1] + r * (p[1] - q[1]) / d, q[2] + r * (p[2] - q[2]) / d));
    return index[ijk] = s.points.size() - 1;
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side <= n; side += n)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j)
        {
          std::array<std::array<int, 3>, 4> corner;
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for(int k = 0; k < 4; ++k)
          {
            corner[k][axis] = side;
            corner[k][u] = i + di[k];
            corner[k][v] = j + dj[k];
          }
          std::array<std::size_t, 4> f{node(corner[0]), node(corner[1]), node(corner[2]), node(corner[3])};
          if(side == 0) std::reverse(f.begin(), f.end()); // outward
          s.faces.push_back({f[0], f[1], f[2]});
          s.faces.push_back({f[0], f[2], f[3]});
        }
    }
  return to_mesh(s);
}

// A face's surface on rounded_box(a, ...): per axis, whether its centroid is below -a, within
// [-a, a] or above a; the planes are 13 +- 1, 13 +- 3 and 13 +- 9.
int rounded_box_surface(const Mesh& m, Mesh::Face_index f, double a)
{
  const Point q = centroid(m, f);
  int id = 0;
  for(int k = 0, scale = 1; k < 3; ++k, scale *= 3) id += scale * (q[k] < -a - 1e-9 ? 0 : q[k] > a + 1e-9 ? 2 : 1);
  return id;
}
bool is_rounded_box_plane(int id) { return id == 12 || id == 14 || id == 10 || id == 16 || id == 4 || id == 22; }

// The rounded box's planes in patch 0 and its curved surfaces in patch 1, of one G1 patch, as
// coarse curvature levels leave them; then the misfit split. Returns whether it split any.
bool split_rounded_box_misfits(const Mesh& m, double a, SP::internal::Patch_set& patches)
{
  SP::internal::Mesh_state st;
  build_state_of_one_g1_patch(m, st);
  patches = SP::internal::Patch_set();
  for(auto f : m.faces()) patches.labels.push_back(is_rounded_box_plane(rounded_box_surface(m, f, a)) ? 0 : 1);
  patches.rebuild_faces(2);
  patches.markers.resize(2);
  SP::G2_settings s;
  SP::internal::G2_scratch scratch;
  scratch.resize(st);
  return SP::internal::split_misfits(st, s, patches, 0, scratch);
}

} // namespace

TEST_CASE("a rounded box's fillets and corners in one patch: the misfit split keeps them apart", "[g2][automatic][primitive]")
{
  // The 12 fillets (radius r = 1) and 8 sphere corners of a rounded box, in one patch as coarse
  // curvature levels leave them (rand_0018 medium: three fillets and their corner in one
  // patch). The misfit split covers the patch by primitives; its seams must not join them
  // again. A fillet meets its corner with a jump of 1/r in the shape operator (principal
  // curvatures 1/r, 0 against 1/r, 1/r): 0.71 of the corner's curvature. The jump of the
  // primitives' shape operators against the larger one (the rule before session 21, which
  // joined pieces below 1.2 of it) joined them all into one patch again.
  const double a = 3., r = 1.;
  Mesh m = rounded_box(a, r, 32);
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  auto truth = [&](Mesh::Face_index f) { return rounded_box_surface(m, f, a); };
  SP::internal::Patch_set patches;
  CHECK(split_rounded_box_misfits(m, a, patches));
  const std::size_t n = patches.size();
  for(auto f : m.faces()) pid[f] = patches.labels[f.idx()];
  // the area share of faces whose patch's largest surface is their own: 1 when no patch holds
  // two surfaces
  std::map<std::size_t, std::map<int, double>> surfaces_of_patch;
  double total = 0., pure = 0.;
  for(auto f : m.faces())
  {
    const double area = CGAL::Polygon_mesh_processing::face_area(f, m);
    surfaces_of_patch[pid[f]][truth(f)] += area;
    total += area;
  }
  for(const auto& p : surfaces_of_patch)
  {
    double largest = 0.;
    for(const auto& s : p.second) largest = std::max(largest, s.second);
    pure += largest;
  }
  INFO(n << " patches");
  CHECK(n == 6 + 12 + 8); // the planes' patch lies on no primitive either, and splits too
  CHECK(pure / total > 0.95);
  CHECK(agreement(m, pid, truth) > 0.95);
}

TEST_CASE("a coarse rounded box's corners, too small for a seed, are pieces of their own", "[g2][automatic][primitive]")
{
  // As above, on coarser grids (10 and 14 cells per side): once the fillets' pieces have grown
  // into a row of a sphere corner, fewer than the 16 faces of a seed are left of it (no seed
  // fits there). The faces that no seed reaches and that lie on a primitive of
  // their own are a piece: before session 23 they were left over, the leftover was too large,
  // and the whole split was given up (7 and 21 patches for 26 surfaces; rand_0016's corner ball
  // of 17 faces went to its fillets). 16 cells: seeds fit everywhere. (12 cells per side cut
  // cells across the fillets' tangent lines, where a face's surface is not defined.)
  const double a = 3., r = 1.;
  for(int cells : {10, 14, 16})
  {
    Mesh m = rounded_box(a, r, cells);
    auto truth = [&](Mesh::Face_index f) { return rounded_box_surface(m, f, a); };
    auto is_corner = [](int id) { return id % 3 != 1 && (id / 3) % 3 != 1 && id / 9 != 1; };
    SP::internal::Patch_set patches;
    CHECK(split_rounded_box_misfits(m, a, patches));
    // every corner: the patch that holds most of its faces, and how many faces that patch has
    std::map<int, std::map<std::size_t, int>> patches_of_corner;
    std::map<std::size_t, int> faces_of_patch;
    for(auto f : m.faces())
    {
      ++faces_of_patch[patches.labels[f.idx()]];
      if(is_corner(truth(f))) ++patches_of_corner[truth(f)][patches.labels[f.idx()]];
    }
    INFO(cells << " cells per side, " << patches.size() << " patches");
    CHECK(patches_of_corner.size() == 8);
    for(const auto& c : patches_of_corner)
    {
      int all = 0, most = 0;
      std::size_t holder = 0;
      for(const auto& p : c.second)
      {
        all += p.second;
        if(p.second > most) { most = p.second; holder = p.first; }
      }
      INFO("corner " << c.first << ": " << most << " of " << all << " faces in a patch of " << faces_of_patch[holder]);
      CHECK(most >= 0.6 * all);                        // the corner is mostly one patch
      CHECK(faces_of_patch[holder] <= 1.5 * all);      // which holds little besides
    }
  }
}

TEST_CASE("an STL fillet between two planes of 2 triangles each: three patches", "[g2][automatic][primitive]")
{
  // A CAD "export STL" of a rounded edge: each plane one rectangle of 2 triangles, the fillet
  // (radius 1) 12 or 16 slivers wide and one row long, all tangent (one G1 patch). The
  // fillet's nodes lie on a cylinder exactly; a plane's 4 nodes are too few for a fit, but
  // they lie on one plane exactly. Before, the split found the fillet, left the planes as
  // free faces and was rejected with one piece; or a plane joined the fillet as a patch
  // without a surface (step 6). Pass/fail: every face of the three in its own patch.
  for(int arc_cells : {12, 16})
  {
    Profile p;
    p.add_line(-6., 0., 0., 0., 1);
    p.add_arc(0., 1., 1., -0.5 * CGAL_PI, 0., arc_cells);
    p.add_line(1., 1., 1., 7., 1);
    Mesh m = to_mesh(extrusion_soup(p, 6., 1));
    auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
    INFO(arc_cells << " slivers across the fillet");
    CHECK(SP::hybrid_partition(m, pid) == 3);
    CHECK(agreement(m, pid, [&](Mesh::Face_index f) {
      const Point c = centroid(m, f);
      return c.x() < 0. ? 0 : (c.y() > 1. ? 2 : 1);
    }) == Approx(1.).margin(1e-12));
  }
}

TEST_CASE("two fillets of one radius along edges 10 degrees apart: the misfit split keeps them apart", "[g2][automatic][primitive]")
{
  // A tube of radius 2 along two straight legs whose axes turn by 10 degrees at a ball joint
  // of the same radius: cylinder | a sphere lune two rows wide | cylinder, tangent everywhere,
  // as a fillet of one radius runs along two edges of a floor that meet at 170 degrees
  // (rand_0008 medium). The union lies on no primitive, each leg on its own cylinder. Their
  // shape operators differ by sqrt(2) sin(10 degrees) = 0.25 of the curvature on the seam, so the
  // measured jump (0.18 on rand_0008) is under `minimum_curvature_jump`, and the legs were joined
  // into one freeform patch again; the union's fit, many times worse than each leg's, keeps them
  // apart. (`distinct_surfaces_fit_ratio`)
  const double rho = 2., leg = 20., bend = 10. * CGAL_PI / 180.;
  const int around = 48, leg_rows = 60, joint_rows = 2;
  auto direction = [](double t) { return std::array<double, 3>{std::sin(t), std::cos(t), 0.}; };
  std::vector<std::pair<std::array<double, 3>, double>> frames; // centre, turn of the frame
  for(int i = 0; i <= leg_rows; ++i) frames.push_back({{0., -leg + leg * i / leg_rows, 0.}, 0.});
  for(int i = 1; i <= joint_rows; ++i) frames.push_back({{0., 0., 0.}, bend * i / joint_rows});
  for(int i = 1; i <= leg_rows; ++i)
  {
    const std::array<double, 3> d = direction(bend);
    const double l = leg * i / leg_rows;
    frames.push_back({{l * d[0], l * d[1], 0.}, bend});
  }
  Soup soup;
  for(const auto& frame : frames)
    for(int k = 0; k < around; ++k)
    {
      const double t = 2. * CGAL_PI * k / around, turn = frame.second;
      const std::array<double, 3> n{std::cos(turn), -std::sin(turn), 0.}; // across the axis, in the plane of the turn
      soup.points.emplace_back(frame.first[0] + rho * std::cos(t) * n[0], frame.first[1] + rho * std::cos(t) * n[1],
                               rho * std::sin(t));
    }
  for(std::size_t j = 0; j + 1 < frames.size(); ++j)
    for(int k = 0; k < around; ++k)
    {
      const std::size_t a = j * around + k, b = j * around + (k + 1) % around, c = b + around, d = a + around;
      soup.faces.push_back({a, c, b});
      soup.faces.push_back({a, d, c});
    }
  Mesh m = to_mesh(soup);
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  const std::size_t n = SP::hybrid_partition(m, pid);
  // the legs' faces: the first before the joint, the second beyond it
  std::map<std::size_t, std::array<int, 2>> legs_of_patch;
  std::array<int, 2> leg_faces{0, 0};
  for(auto f : m.faces())
  {
    const Point q = centroid(m, f);
    const std::array<double, 3> d = direction(bend);
    const int which = q.y() < 0. ? 0 : q.x() * d[0] + q.y() * d[1] > 0.05 ? 1 : -1;
    if(which < 0) continue; // the joint
    ++leg_faces[which];
    ++legs_of_patch[pid[f]][which];
  }
  INFO(n << " patches");
  CHECK(n >= 2);
  CHECK(n <= 3);
  // no patch holds much of both legs, and each leg is mostly one patch
  std::array<int, 2> largest{0, 0};
  for(const auto& p : legs_of_patch)
  {
    CHECK((std::min)(p.second[0], p.second[1]) <= 0.02 * (std::min)(leg_faces[0], leg_faces[1]));
    for(int k : {0, 1}) largest[k] = (std::max)(largest[k], p.second[k]);
  }
  CHECK(largest[0] >= 0.95 * leg_faces[0]);
  CHECK(largest[1] >= 0.95 * leg_faces[1]);
}

TEST_CASE("an exact cylinder of few wide faces: its pieces merge though the faces tilt by 24 degrees", "[g2][automatic][primitive]")
{
  // A fillet of small radius meshed with few, wide faces (rand_0007 medium: radius 0.52, a
  // quarter of its area 20.0-20.3 degrees off its cylinder at the centroids): every node lies
  // on the cylinder, yet a chord face's normal leans from the cylinder's normal at its
  // centroid by up to about half the turn of the cylinder's normal across the face. Here: 5
  // nodes a ring, each ring turned by half a step, rings 0.43 r apart, so every triangle
  // spans 72 degrees and leans by atan((1 - cos 36 deg) / 0.43) = 23.9 degrees, over
  // `merge_normal_angle` (20). Its two halves did not lie "along" their union's cylinder and
  // never merged (56 patches for 46 on rand_0007 medium). An exact fit from enough nodes allows
  // half the turn of its normal across each face, at most half the angle more.
  // Not without an exact fit: with its nodes moved off the cylinder by up to 2 % of the radius
  // (about 0.02 mean edge lengths; a tessellation's plane and its fillets' first rows lie so
  // loosely on one torus), the halves stay apart.
  for(const double off : {0., 0.02})
  {
  const double r = 1., spacing = 0.43;
  const int around = 5, rings = 41;
  std::mt19937 random(3u);
  std::uniform_real_distribution<double> radial_offset(-off, off);
  Soup soup;
  for(int k = 0; k < rings; ++k)
    for(int i = 0; i < around; ++i)
    {
      const double t = 2. * CGAL_PI * (i + 0.5 * k) / around, rho = r * (1. + radial_offset(random));
      soup.points.emplace_back(rho * std::cos(t), rho * std::sin(t), spacing * k);
    }
  auto id = [&](int k, int i) { return std::size_t(k * around + (i % around)); };
  for(int k = 0; k + 1 < rings; ++k)
    for(int i = 0; i < around; ++i)
    {
      soup.faces.push_back({id(k, i), id(k, i + 1), id(k + 1, i)});
      soup.faces.push_back({id(k + 1, i), id(k, i + 1), id(k + 1, i + 1)});
    }
  const Mesh m = to_mesh(soup);
  SP::internal::Mesh_state st;
  build_state_of_one_g1_patch(m, st);
  SP::internal::Patch_set patches;
  const double middle = 0.5 * spacing * (rings - 1);
  for(auto f : m.faces()) patches.labels.push_back(centroid(m, f).z() < middle ? 0 : 1);
  patches.rebuild_faces(2);
  patches.markers.resize(2);
  REQUIRE(!patches.faces[0].empty());
  REQUIRE(!patches.faces[1].empty());
  // the faces lean as computed: none within 20 degrees of the cylinder's normal at its centroid
  for(auto f : m.faces())
  {
    const Point c = centroid(m, f);
    const K::Vector_3 radial(c.x(), c.y(), 0.);
    const K::Vector_3 n = CGAL::Polygon_mesh_processing::compute_face_normal(f, m);
    const double lean = std::acos(radial * n / std::sqrt(radial.squared_length())) * 180. / CGAL_PI;
    if(off == 0.)
    {
      CHECK(lean > 23.);
      CHECK(lean < 25.);
    }
  }
  SP::G2_settings s;
  SP::internal::merge_patches_on_one_primitive(st, s, patches, 0);
  std::size_t non_empty = 0;
  for(const auto& faces : patches.faces) non_empty += !faces.empty();
  INFO("nodes off the cylinder by up to " << off << " r");
  CHECK(non_empty == (off == 0. ? 1u : 2u));
  }
}

TEST_CASE("a freeform top with a fillet: the top stays whole", "[g2][automatic]")
{
  // Revolved profile, bottom to top: disk (z = 0) | cylinder | torus fillet of radius 3 |
  // the cap z = h - c r^2, tangent to the fillet at r = R0. The cap's meridian curvature falls
  // continuously from 2c = 0.02 at the apex to 0.016 at its rim: one freeform piece.
  const double c = 0.01, R0 = 20., rf = 3.;
  const double slope = 2. * c * R0, t0 = std::atan(slope); // the cap's tangent angle at R0
  const double cap_rim_z = 30.;                             // z of the cap at R0
  const double cr = R0 - rf * std::sin(t0), cz = cap_rim_z - rf * std::cos(t0); // fillet centre
  const double R = cr + rf;                                 // cylinder radius
  Profile p;
  p.add_line(0., 0., R, 0., 24);
  p.add_line(R, 0., R, cz, 24);
  p.add_arc(cr, cz, rf, 0., 0.5 * CGAL_PI - t0, 10);
  for(int i = 1; i <= 40; ++i)
  {
    const double r = R0 * (1. - double(i) / 40.);
    p.points.push_back({r, cap_rim_z + c * (R0 * R0 - r * r)});
  }
  Mesh m = to_mesh(revolution_soup(p, 96));
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  const std::size_t n = SP::hybrid_partition(m, pid);
  auto truth = [&](Mesh::Face_index f) {
    const Point q = centroid(m, f);
    const double r = std::hypot(q.x(), q.y());
    if(q.z() < 1e-9) return 0;     // disk
    if(q.z() < cz) return 1;       // cylinder
    if(r > R0) return 2;           // fillet
    return 3;                      // cap
  };
  INFO(n << " patches");
  CHECK(n == 4);
  CHECK(agreement(m, pid, truth) > 0.97);
}

TEST_CASE("primitive residuals: zero on planes, spheres and cylinders, large on a fold", "[g2][primitive]")
{
  // Exact points give residuals at rounding level; the threshold of the automatic mode is 1 %.
  auto residual_of = [](const Mesh& m) {
    SP::internal::Face_graph_arrays a;
    SP::internal::build_arrays_from_parameters(m, SP::parameters::default_values(), a, false);
    std::vector<SP::internal::Vec3> normals;
    SP::internal::compute_newell_normals(a, normals);
    std::vector<SP::internal::Index> faces(a.number_of_faces);
    for(std::size_t f = 0; f < faces.size(); ++f) faces[f] = SP::internal::Index(f);
    std::vector<char> seen(a.number_of_vertices, 0);
    return SP::internal::faces_primitive_residual(a, normals, faces, seen);
  };
  CHECK(residual_of(to_mesh(plane_soup(3., 12))) < 1e-9);
  CHECK(residual_of(to_mesh(icosphere_soup(2., 2))) < 1e-9);
  CHECK(residual_of(to_mesh(cylinder_soup(1.5, 4., 24, 8))) < 1e-9);
  // a plane folded at 90 degrees (two equal legs) lies on no primitive: 0.040 measured (the
  // best is a cylinder through the fold), four times the automatic mode's 1 %
  Profile fold;
  fold.add_line(-4., 0., 0., 0., 8);
  fold.add_line(0., 0., 0., 4., 8);
  const double folded = residual_of(to_mesh(extrusion_soup(fold, 4., 8)));
  INFO("fold: " << folded);
  CHECK(folded > 0.03);
}

namespace {

// Four surfaces with exact points, normals and principal curvatures (convex positive), and
// the primitive fitted to a 12 x 12 grid of their exact points.
struct Exact_surface
{
  const char* name;
  std::function<Eigen::Vector3d(double, double)> point, normal;
  std::function<std::array<double, 2>(double, double)> curvatures;
};

std::vector<Exact_surface> exact_surfaces()
{
  using V = Eigen::Vector3d;
  using K = std::array<double, 2>;
  const double R = 3., r = 1.;
  return {
    {"plane", [](double u, double v) { return V(u, v, 0.5 * u - 0.2 * v); },
     [](double, double) { return V(-0.5, 0.2, 1.).normalized(); }, [](double, double) { return K{0., 0.}; }},
    {"sphere of radius 1", [](double u, double v) { return V(2. + std::cos(u) * std::cos(v), std::sin(u) * std::cos(v), std::sin(v)); },
     [](double u, double v) { return V(std::cos(u) * std::cos(v), std::sin(u) * std::cos(v), std::sin(v)); },
     [](double, double) { return K{1., 1.}; }},
    {"cylinder of radius 1.5", [](double u, double v) { return V(1.5 * std::cos(u), 1.5 * std::sin(u), v); },
     [](double u, double) { return V(std::cos(u), std::sin(u), 0.); }, [](double, double) { return K{0., 1. / 1.5}; }},
    {"torus 3 / 1", [=](double u, double v) { return V((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)); },
     [](double u, double v) { return V(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)); },
     [=](double, double v) { return K{std::cos(v) / (R + r * std::cos(v)), 1. / r}; }}};
}

SP::internal::Fitted_primitive fit_to_grid(const Exact_surface& surface)
{
  std::vector<Eigen::Vector3d> points, normals;
  for(int i = 0; i < 12; ++i)
    for(int j = 0; j < 12; ++j)
    {
      const double u = -0.8 + 1.6 * i / 11., v = -1.2 + 2.4 * j / 11.;
      points.push_back(surface.point(u, v));
      normals.push_back(surface.normal(u, v));
    }
  return SP::internal::fit_primitive(points, normals, SP::internal::Primitive_family::ALSO_REVOLUTION);
}

} // namespace

TEST_CASE("fitted primitives: distances and normals off the fitted points", "[g2][primitive]")
{
  // Exact points and normals of four surfaces; the fit must be the surface itself, so a point
  // moved by d along the normal is at distance d (to rounding of the fit: 1e-6 of the size),
  // and the primitive's normal is the surface's (up to sign).
  for(const Exact_surface& surface : exact_surfaces())
  {
    const SP::internal::Fitted_primitive f = fit_to_grid(surface);
    INFO(surface.name << ": kind " << int(f.kind) << ", residual " << f.relative_residual);
    REQUIRE(f.kind != SP::internal::Fitted_primitive::NONE);
    CHECK(f.relative_residual < 1e-6);
    for(double u : {-0.5, 0.1, 0.6})
      for(double v : {-0.9, 0.3})
        for(double d : {0., 0.05, -0.1})
        {
          const Eigen::Vector3d x = surface.point(u, v) + d * surface.normal(u, v);
          CHECK(f.distance(x) == Approx(std::abs(d)).margin(1e-6));
          CHECK(std::abs(f.normal(x).dot(surface.normal(u, v))) > 1. - 1e-6);
        }
  }
}

TEST_CASE("fitted primitives' normals in closed form are the gradients of their signed distances", "[g2][primitive]")
{
  // The closed form must keep the sign of the gradient (the merge orients faces by it), for
  // every kind, a cone (revolved line) too. Central differences of step 1e-6 in coordinates
  // of size 1 are exact to about 1e-10; 1e-7 leaves room for rounding.
  using SP::internal::Fitted_primitive;
  std::vector<Fitted_primitive> kinds(5);
  kinds[0].kind = Fitted_primitive::PLANE;
  kinds[0].a = Eigen::Vector3d(1., -2., 0.5).normalized();
  kinds[1].kind = Fitted_primitive::SPHERE;
  kinds[1].c = Eigen::Vector3d(0.1, 0.2, -0.3);
  kinds[1].r = 0.7;
  kinds[2].kind = Fitted_primitive::CYLINDER;
  kinds[2].a = Eigen::Vector3d(1., 1., 0.).normalized();
  kinds[2].b = Eigen::Vector3d(0., 0., 1.);
  kinds[2].centre2 = Eigen::Vector2d(0.2, -0.1);
  kinds[2].r = 0.5;
  for(int k = 3; k < 5; ++k)
  {
    kinds[k].kind = k == 3 ? Fitted_primitive::REVOLVED_LINE : Fitted_primitive::REVOLVED_CIRCLE;
    kinds[k].a = Eigen::Vector3d(0.3, -0.2, 1.).normalized();
    kinds[k].c = Eigen::Vector3d(0.1, 0., 0.2);
    kinds[k].mean2 = Eigen::Vector2d(0.6, 0.1);
    kinds[k].normal2 = Eigen::Vector2d(0.8, -0.6);
    kinds[k].centre2 = Eigen::Vector2d(-0.1, 0.05);
    kinds[k].r = 0.3;
  }
  const double eps = 1e-6;
  for(const Fitted_primitive& f : kinds)
    for(const Eigen::Vector3d& q : {Eigen::Vector3d(0.9, 0.4, -0.2), Eigen::Vector3d(-0.5, 0.7, 0.3), Eigen::Vector3d(0.2, -0.8, 0.6)})
    {
      Eigen::Vector3d g;
      for(int k = 0; k < 3; ++k)
      {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(k) * eps;
        g[k] = (f.scaled_distance(q + e) - f.scaled_distance(q - e)) / (2. * eps);
      }
      INFO("kind " << int(f.kind) << " at " << q.transpose());
      CHECK((f.scaled_normal(q) - g.normalized()).norm() < 1e-7);
    }
}

TEST_CASE("the refinement takes a fit from tilted normals to the surface its points lie on", "[g2][primitive]")
{
  // Points exactly on a cylinder, a torus and a cone, with normals tilted by up to 2.3
  // degrees, as a coarse mesh's estimated normals are. The algebraic fits take the axis from
  // the normals and so miss the points (the cone's best is then a cylinder); Gauss-Newton
  // steps on the points' distances start near the optimum, 0 here, and converge
  // quadratically: 1e-6 of the size after the default 3 steps (the fits' rounding, as in the
  // tests above). With a tilt of 4.6 degrees the torus needs 4 steps.
  using V = Eigen::Vector3d;
  const std::size_t steps = SP::G2_automatic_settings().primitive_refinement_steps;
  REQUIRE(steps == 3);
  std::vector<Exact_surface> surfaces = exact_surfaces();
  surfaces.erase(surfaces.begin(), surfaces.begin() + 2); // the cylinder and the torus
  surfaces.push_back({"cone", [](double u, double v) { return V((1.5 + 0.4 * v) * std::cos(u), (1.5 + 0.4 * v) * std::sin(u), v); },
                      [](double u, double) { return V(std::cos(u), std::sin(u), -0.4).normalized(); },
                      [](double, double) { return std::array<double, 2>{0., 0.}; }});
  for(const Exact_surface& surface : surfaces)
  {
    std::vector<Eigen::Vector3d> points, tilted;
    for(int i = 0; i < 12; ++i)
      for(int j = 0; j < 12; ++j)
      {
        const double u = -0.8 + 1.6 * i / 11., v = -1.2 + 2.4 * j / 11.;
        const V n = surface.normal(u, v), across = n.cross(V(0.3, -0.5, 0.8)).normalized();
        points.push_back(surface.point(u, v));
        tilted.push_back((n + 0.04 * std::sin(1.7 * i + 2.3 * j) * across).normalized());
      }
    const auto algebraic = SP::internal::fit_primitive(points, tilted, SP::internal::Primitive_family::ALSO_REVOLUTION);
    const auto refined = SP::internal::fit_primitive(points, tilted, SP::internal::Primitive_family::ALSO_REVOLUTION, {}, steps);
    INFO(surface.name << ": algebraic " << algebraic.relative_residual << " (kind " << int(algebraic.kind) << "), refined "
                      << refined.relative_residual << " (kind " << int(refined.kind) << ")");
    CHECK(algebraic.relative_residual > 2e-5); // 4e-5 (cylinder) to 7e-3 (cone) measured: there is something to refine
    CHECK(refined.relative_residual < 1e-6);
  }
}

TEST_CASE("few points per parameter: the refinement is kept only when it reaches an exact fit", "[g2][primitive]")
{
  // A 4 x 4 grid, under 4 points per parameter of a torus (7) or a cone (6), as two pieces of
  // a corner torus of 27 faces hold (18 nodes). On the torus they lie on, the refinement from
  // normals tilted by 2.3 degrees reaches it (1e-6 of the size, the fits' rounding as above);
  // on a surface of no primitive family it could only bend a primitive through a few points,
  // so the refined fit is dropped and the result is the algebraic one.
  using V = Eigen::Vector3d;
  const std::size_t steps = SP::G2_automatic_settings().primitive_refinement_steps;
  const std::vector<Exact_surface> surfaces = exact_surfaces();
  const Exact_surface torus = surfaces.back(); // torus 3 / 1
  REQUIRE(std::string(torus.name) == "torus 3 / 1");
  const Exact_surface wavy{"wavy", [](double u, double v) { return V(u, v, 0.3 * u * u * v + 0.2 * std::sin(2. * v)); },
                           [](double u, double v) { return V(-0.6 * u * v, -(0.3 * u * u + 0.4 * std::cos(2. * v)), 1.).normalized(); },
                           [](double, double) { return std::array<double, 2>{0., 0.}; }};
  for(const Exact_surface* surface : {&torus, &wavy})
  {
    std::vector<Eigen::Vector3d> points, tilted;
    for(int i = 0; i < 4; ++i)
      for(int j = 0; j < 4; ++j)
      {
        const double u = -0.8 + 1.6 * i / 3., v = -1.2 + 2.4 * j / 3.;
        const V n = surface->normal(u, v), across = n.cross(V(0.3, -0.5, 0.8)).normalized();
        points.push_back(surface->point(u, v));
        tilted.push_back((n + 0.04 * std::sin(1.7 * i + 2.3 * j) * across).normalized());
      }
    const auto algebraic = SP::internal::fit_primitive(points, tilted, SP::internal::Primitive_family::ALSO_REVOLUTION);
    const auto refined = SP::internal::fit_primitive(points, tilted, SP::internal::Primitive_family::ALSO_REVOLUTION, {}, steps);
    INFO(surface->name << ": algebraic " << algebraic.relative_residual << " (kind " << int(algebraic.kind) << "), refined "
                       << refined.relative_residual << " (kind " << int(refined.kind) << ")");
    if(surface == &torus)
    {
      CHECK(algebraic.relative_residual > 2e-5); // there is something to refine
      CHECK(refined.relative_residual < 1e-6);
    }
    else
    {
      CHECK(algebraic.relative_residual > 1e-3); // far from every primitive
      CHECK(refined.relative_residual == Approx(algebraic.relative_residual));
    }
  }
}

TEST_CASE("nodes on a cylinder's two end circles fit the cylinder, not the sphere through them", "[g2][primitive]")
{
  // A CAD tessellation's hole wall: every node on one of its two end circles (radius 2, 3
  // apart), 16 slivers of two triangles around. A sphere passes through the nodes as exactly
  // as the cylinder; at the faces' centroids (z = +-0.5) its normals are 14 degrees off the
  // faces'. On a sharp end the nodes' estimated normals tilt along the axis (the quadric cannot
  // tell its slope from two rows of nodes): tilted at the top circle by 60 + 20 cos(u) degrees,
  // they give a cylinder axis whose refined fit still misses the nodes, and the sphere wins
  // with them alone. With the faces' normals and centroids the cylinder wins: its axis from
  // the faces' normals (square to the axis), the tie between exact fits by the faces' normals.
  using V = Eigen::Vector3d;
  using SP::internal::Fitted_primitive;
  const double radius = 2., half_height = 1.5;
  const int around = 16;
  auto node = [&](int i, double z) {
    const double u = 2. * CGAL_PI * i / around;
    return V(radius * std::cos(u), radius * std::sin(u), z);
  };
  std::vector<V> points, normals, tilted, face_normals, face_centroids;
  for(int i = 0; i < around; ++i)
  {
    const double u = 2. * CGAL_PI * i / around;
    const V radial(std::cos(u), std::sin(u), 0.);
    for(double z : {-half_height, half_height})
    {
      points.push_back(node(i, z));
      normals.push_back(radial);
      const double tilt = z > 0. ? (60. + 20. * std::cos(u)) * CGAL_PI / 180. : 0.;
      tilted.push_back(std::cos(tilt) * radial + std::sin(tilt) * V(0., 0., 1.));
    }
    const V chord_normal(std::cos(u + CGAL_PI / around), std::sin(u + CGAL_PI / around), 0.);
    const V b0 = node(i, -half_height), b1 = node(i + 1, -half_height), t0 = node(i, half_height), t1 = node(i + 1, half_height);
    for(const V& centroid : {V((b0 + b1 + t0) / 3.), V((t0 + b1 + t1) / 3.)})
    {
      face_normals.push_back(chord_normal);
      face_centroids.push_back(centroid);
    }
  }
  const auto family = SP::internal::Primitive_family::ALSO_REVOLUTION;
  const std::size_t steps = SP::G2_automatic_settings().primitive_refinement_steps;
  const Fitted_primitive exact = SP::internal::fit_primitive(points, normals, family, {}, steps);
  INFO("true normals: kind " << int(exact.kind) << ", residual " << exact.relative_residual);
  CHECK(exact.kind == Fitted_primitive::CYLINDER);
  CHECK(exact.relative_residual < 1e-6);
  const Fitted_primitive from_nodes = SP::internal::fit_primitive(points, tilted, family, {}, steps);
  const Fitted_primitive from_faces =
    SP::internal::fit_primitive(points, tilted, family, {}, steps, face_normals, face_centroids);
  INFO("tilted normals: kind " << int(from_nodes.kind) << "; with the faces' normals: kind " << int(from_faces.kind));
  CHECK(from_nodes.kind == Fitted_primitive::SPHERE);
  CHECK(from_faces.kind == Fitted_primitive::CYLINDER);
  CHECK(from_faces.relative_residual < 1e-6);
  CHECK(from_faces.distance(V(radius, 0., 0.)) < 1e-6); // through the wall's middle, where the sphere is not
}

TEST_CASE("fitted primitives' shape operators: the principal curvatures, convex positive", "[g2][primitive]")
{
  // The misfit split compares the primitives of two pieces on their seam by their shape
  // operators (the Hessian of the signed distance, oriented by the outward normal). On exact
  // points the fit is the surface to 1e-6 of its size (previous test), and central
  // differences of step 1e-4 of the size add ~1e-8: eigenvalues within 1e-4 of the exact
  // principal curvatures (and 0 along the normal), positive on convex surfaces.
  for(const Exact_surface& surface : exact_surfaces())
  {
    const SP::internal::Fitted_primitive f = fit_to_grid(surface);
    REQUIRE(f.kind != SP::internal::Fitted_primitive::NONE);
    for(double u : {-0.5, 0.1, 0.6})
      for(double v : {-0.9, 0.3})
      {
        const Eigen::Matrix3d S = f.shape_operator(surface.point(u, v), surface.normal(u, v));
        const Eigen::Vector3d eigen = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvalues(); // increasing
        std::array<double, 2> k = surface.curvatures(u, v);
        std::sort(k.begin(), k.end());
        // the eigenvalue 0 along the normal sorts below the positive curvatures
        INFO(surface.name << " at (" << u << ", " << v << "): " << eigen.transpose());
        CHECK(eigen[0] == Approx(0.).margin(1e-4));
        CHECK(eigen[1] == Approx(k[0]).margin(1e-4));
        CHECK(eigen[2] == Approx(k[1]).margin(1e-4));
        // the opposite normal flips the sign: concave from the other side
        CHECK((f.shape_operator(surface.point(u, v), -surface.normal(u, v)) + S).norm() < 1e-9);
      }
  }
}

TEST_CASE("the worse group's RMS gives up only when it would reach the bound", "[g2][primitive]")
{
  // Distances growing along the points, so that a group's partial RMS first stays below and
  // then crosses a bound; two groups of unequal sizes, and one group.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(0., 1.);
  for(std::size_t n : {std::size_t(10), std::size_t(700), std::size_t(5000)})
    for(bool two_groups : {false, true})
    {
      std::vector<double> distance(n);
      std::vector<unsigned char> group(two_groups ? n : 0);
      for(std::size_t i = 0; i < n; ++i)
      {
        distance[i] = uniform(random) * double(i) / double(n);
        if(two_groups) group[i] = uniform(random) < 0.2;
      }
      auto d = [&](std::size_t i) { return distance[i]; };
      const double whole = SP::internal::worst_group_rms(n, group, d);
      REQUIRE(std::isfinite(whole));
      for(double bound : {0.25 * whole, 0.9 * whole, whole, 1.1 * whole, 4. * whole})
      {
        INFO("n " << n << ", two groups " << two_groups << ", bound / whole " << bound / whole);
        const double given_up = SP::internal::worst_group_rms(n, group, d, bound);
        if(whole < bound) CHECK(given_up == whole);
        else CHECK(given_up >= bound);
      }
    }
}

TEST_CASE("fillets two elements wide on a coarse box: the planes come apart", "[g2][automatic][primitive]")
{
  // A rounded rectangle 24 x 8 (fillets of radius 0.5, two cells across) extruded: one G1
  // patch whose fillets are too narrow for their own nodes. Whatever becomes of the fillets,
  // the four sides must come apart (the real-part case, whose pieces mix curvatures and are
  // kept by guard 3's primitive test, is rand_0016 in test_hybrid_ground_truth.cpp).
  const double w = 12., h = 4., r = 0.5;
  Profile p;
  p.add_line(-w + r, -h, w - r, -h, 24);
  p.add_arc(w - r, -h + r, r, -0.5 * CGAL_PI, 0., 2);
  p.add_line(w, -h + r, w, h - r, 8);
  p.add_arc(w - r, h - r, r, 0., 0.5 * CGAL_PI, 2);
  p.add_line(w - r, h, -w + r, h, 24);
  p.add_arc(-w + r, h - r, r, 0.5 * CGAL_PI, CGAL_PI, 2);
  p.add_line(-w, h - r, -w, -h + r, 8);
  p.add_arc(-w + r, -h + r, r, CGAL_PI, 1.5 * CGAL_PI, 2);
  Mesh m = to_mesh(extrusion_soup(p, 20., 20));
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  const std::size_t n = SP::hybrid_partition(m, pid);
  // the patch at the middle of each side
  auto patch_at = [&](double x, double y) {
    Mesh::Face_index best;
    double d = std::numeric_limits<double>::infinity();
    for(auto f : m.faces())
    {
      const Point q = centroid(m, f);
      const double e = std::hypot(q.x() - x, q.y() - y) + std::abs(q.z() - 10.);
      if(e < d) { d = e; best = f; }
    }
    return pid[best];
  };
  const std::set<std::size_t> sides{patch_at(0., -h), patch_at(w, 0.), patch_at(0., h), patch_at(-w, 0.)};
  INFO(n << " patches");
  CHECK(sides.size() == 4);
}

TEST_CASE("fillet pieces that hold faces of the planes beside them: the faces go back, the pieces merge", "[g2][automatic][primitive]")
{
  // On gmsh's meshes of fillets two elements wide (rand_0007: a 538-face fillet came out in 9
  // pieces), curvature cuts a fillet across into pieces of 10-20 faces, each with a face or two
  // of the planes beside it; such a piece lies along no one primitive, so the merge cannot
  // join it to the rest of its fillet. Here that partition is made by hand on a rounded edge
  // (two planes, a fillet of radius 1 two cells across, as on rand_0007; cells 0.71 wide and
  // 0.5 long), then the automatic mode's last steps run on it.
  Profile p;
  p.add_line(-6., 0., -1., 0., 7);
  p.add_arc(-1., 1., 1., -0.5 * CGAL_PI, 0., 2);
  p.add_line(0., 1., 0., 6., 7);
  const Mesh m = to_mesh(extrusion_soup(p, 12., 24));
  SP::internal::Mesh_state st;
  build_state_of_one_g1_patch(m, st);
  // truth: 0 the floor, 1 the wall, 2 the fillet. Patches: the floor, the wall, and the fillet
  // in 12 pieces two cells long, each holding the floor's two cells (four triangles) beside
  // its first row and the wall's beside its second: 16 faces, half of the area off the fillet
  // (on rand_0007, a piece held 10 faces of the fillet and one of each plane; here one cell
  // of a plane beside a fillet piece still fits a cylinder, see below)
  std::vector<int> truth;
  for(auto f : m.faces())
  {
    const Point q = centroid(m, f);
    truth.push_back(q.x() < -1. ? 0 : q.y() > 1. ? 1 : 2);
  }
  auto cut_fillet = [&]() {
    SP::internal::Patch_set patches;
    for(auto f : m.faces())
    {
      const Point q = centroid(m, f);
      const int t = truth[f.idx()];
      const bool first_row = std::fmod(q.z(), 1.) < 0.5;
      const bool beside_fillet = (t == 0 && q.x() > -2.42 && first_row) || (t == 1 && q.y() < 2.42 && !first_row);
      patches.labels.push_back(SP::internal::Index(t == 2 || beside_fillet ? 2 + std::size_t(q.z()) : std::size_t(t)));
    }
    patches.rebuild_faces(2 + 12);
    patches.markers.resize(patches.size());
    return patches;
  };
  auto misplaced = [&](const SP::internal::Patch_set& patches, int t) {
    std::size_t n = 0;
    for(auto f : m.faces())
      if(truth[f.idx()] == t) n += t < 2 ? patches.labels[f.idx()] != SP::internal::Index(t) : patches.labels[f.idx()] < 2;
    return n;
  };
  auto fillet_patches = [&](const SP::internal::Patch_set& patches) {
    std::set<SP::internal::Index> ids;
    for(auto f : m.faces())
      if(truth[f.idx()] == 2) ids.insert(patches.labels[f.idx()]);
    return ids.size();
  };
  SP::G2_settings s;
  SP::internal::G2_scratch scratch;
  scratch.resize(st);
  SP::internal::Patch_set moved = cut_fillet(), unmoved = cut_fillet();
  REQUIRE(misplaced(moved, 0) == 12 * 4);
  REQUIRE(misplaced(moved, 1) == 12 * 4);
  CHECK(SP::internal::move_border_faces_to_their_primitives(st, s, moved, 0, scratch));
  // The outer cells go back. Inner cells (next to the tangent lines) lie within the growth's
  // tolerance of the cleaned pieces' cylinders, and may stay.
  CHECK(misplaced(moved, 0) <= 12);
  CHECK(misplaced(moved, 1) <= 12);
  CHECK(misplaced(moved, 2) == 0); // no fillet face joins a plane: near the tangent lines they lie on both
  SP::internal::merge_patches_on_one_primitive(st, s, moved, 0);
  SP::internal::merge_patches_on_one_primitive(st, s, unmoved, 0);
  INFO("fillet patches: " << fillet_patches(moved) << " after the step, " << fillet_patches(unmoved) << " without it");
  CHECK(fillet_patches(moved) == 1);
  CHECK(fillet_patches(unmoved) >= 12);
  CHECK(misplaced(moved, 2) == 0);
  // with no rounds, nothing moves
  s.automatic.border_face_rounds = 0;
  CHECK_FALSE(SP::internal::move_border_faces_to_their_primitives(st, s, unmoved, 0, scratch));

  // A patch on no primitive: the whole rounded edge with three cells of each plane beside it.
  // What it would keep after its border faces leave lies on no primitive either, so only the
  // faces that lie on a plane to its fit's error leave (not the fillet's first rows, 0.3 edge
  // lengths off the planes): the outer cells. In the next round what it keeps lies on a
  // cylinder and the second cells leave. The last cell of each plane lies on that cylinder
  // within the growth's tolerance (as the pieces above), but only loosely, and on its plane
  // strictly: it goes back too (session 21; before, 24 * 2 faces of each plane stayed).
  s = SP::G2_settings();
  SP::internal::Patch_set edge;
  for(auto f : m.faces())
  {
    const Point q = centroid(m, f);
    const int t = truth[f.idx()];
    edge.labels.push_back(SP::internal::Index(t == 2 || (t == 0 && q.x() > -3.1) || (t == 1 && q.y() < 3.1) ? 2 : t));
  }
  edge.rebuild_faces(3);
  edge.markers.resize(3);
  SP::internal::Patch_set kept = edge;
  REQUIRE(misplaced(edge, 0) == 24 * 6);
  CHECK(SP::internal::move_border_faces_to_their_primitives(st, s, edge, 0, scratch));
  CHECK(misplaced(edge, 0) == 0);
  CHECK(misplaced(edge, 1) == 0);
  CHECK(misplaced(edge, 2) == 0);
  CHECK(fillet_patches(edge) == 1);
  // with no share of the tolerances, the patch keeps them all
  s.automatic.freeform_border_share = 0.;
  CHECK_FALSE(SP::internal::move_border_faces_to_their_primitives(st, s, kept, 0, scratch));
}

namespace {

// A floor (x < -1) of `floor_cells` cells across, a fillet of radius 1 in `fillet_rows` rows,
// a wall (y > 1) like the floor, extruded 6 long in `cells_along` cells. `patches` holds the
// floor (0), the fillet (1) and the wall (2), with the fillet's first row (its faces below the
// height of the first arc node) in the floor's patch; `truth` without it.
struct Fillet_first_row_case
{
  Mesh mesh;
  SP::internal::Mesh_state st;
  SP::internal::Patch_set patches;
  std::vector<int> truth;
  std::size_t first_row_faces = 0;

  Fillet_first_row_case(int floor_cells, int fillet_rows, int cells_along)
  {
    Profile p;
    p.add_line(-6., 0., -1., 0., floor_cells);
    p.add_arc(-1., 1., 1., -0.5 * CGAL_PI, 0., fillet_rows);
    p.add_line(0., 1., 0., 6., floor_cells);
    mesh = to_mesh(extrusion_soup(p, 6., cells_along));
    build_state_of_one_g1_patch(mesh, st);
    const double first_row_height = 1. - std::cos(0.5 * CGAL_PI / fillet_rows);
    for(auto f : mesh.faces())
    {
      const Point q = centroid(mesh, f);
      truth.push_back(q.x() < -1. - 1e-9 ? 0 : q.y() > 1. + 1e-9 ? 2 : 1);
      const bool first_row = truth.back() == 1 && q.y() < first_row_height;
      first_row_faces += first_row;
      patches.labels.push_back(SP::internal::Index(first_row ? 0 : truth.back()));
    }
    patches.rebuild_faces(3);
    patches.markers.resize(3);
  }
  // the faces of `moved` that are not in their truth patch
  std::size_t wrong(const SP::internal::Patch_set& moved) const
  {
    std::size_t n = 0;
    for(std::size_t f = 0; f < truth.size(); ++f) n += moved.labels[f] != SP::internal::Index(truth[f]);
    return n;
  }
};

} // namespace

TEST_CASE("a tessellated fillet's first row in the plane's patch: it goes to the fillet", "[g2][automatic][primitive]")
{
  // As CAD "export STL" makes them: a floor and a wall of long slivers (two rows along the
  // edge, 3 long), and a fillet of radius 1 in four rows of 22.5 degrees. The floor's patch
  // holds the fillet's first row, whose faces are 11 degrees off the floor and within the
  // floor patch's tolerance (0.1 of its mean edge, about 2): they lie on the floor loosely,
  // and on the fillet's cylinder exactly. The first row joins the fillet; nothing else moves.
  Fillet_first_row_case c(20, 4, 2);
  SP::internal::Patch_set patches = c.patches;
  SP::G2_settings s;
  SP::internal::G2_scratch scratch;
  scratch.resize(c.st);
  CHECK(SP::internal::move_border_faces_to_their_primitives(c.st, s, patches, 0, scratch));
  REQUIRE(c.first_row_faces == 2 * 2); // one cell of two triangles in each of the two rows
  CHECK(c.wrong(patches) == 0);
  // with freeform_border_share = 0 no face lies on a primitive strictly: nothing moves
  s.automatic.freeform_border_share = 0.;
  patches = c.patches;
  CHECK_FALSE(SP::internal::move_border_faces_to_their_primitives(c.st, s, patches, 0, scratch));
}

TEST_CASE("a fine fillet's first row strictly on a sliver plane's patch: it goes to the fillet", "[g2][automatic][primitive]")
{
  // A floor of slivers (2.5 x 0.5), a fillet of radius 1 in 16 rows of 5.6 degrees, a wall
  // like the floor. The floor's patch holds the fillet's first row, whose faces are 2.8
  // degrees off the floor and 0.005 from it, within the share of the floor patch's tolerances
  // (5 degrees, 0.025 of its mean edge of about 1.9): strictly on the floor. Their nodes lie on
  // the fillet's cylinder exactly, and the rest of the fillet fits it exactly: the first row
  // joins the fillet, and nothing else moves. With closer_primitive_ratio = 0 nothing moves.
  Fillet_first_row_case c(2, 16, 12);
  SP::internal::Patch_set patches = c.patches;
  SP::G2_settings s;
  SP::internal::G2_scratch scratch;
  scratch.resize(c.st);
  CHECK(SP::internal::move_border_faces_to_their_primitives(c.st, s, patches, 0, scratch));
  REQUIRE(c.first_row_faces == 12 * 2); // a cell of two triangles in each of the 12 rows along
  CHECK(c.wrong(patches) == 0);
  s.automatic.closer_primitive_ratio = 0.;
  patches = c.patches;
  CHECK_FALSE(SP::internal::move_border_faces_to_their_primitives(c.st, s, patches, 0, scratch));
}

namespace {

// A revolved cap: a disc of radius 3 at z = 3, a fillet of radius 1 (a quarter torus), a
// cylinder wall of radius 4 down to z = 0; 24 sectors, 24 cells across the fillet.
Mesh revolved_cap()
{
  const int sectors = 24;
  Profile p;
  p.add_line(4., 0., 4., 2., 4);
  p.add_arc(3., 2., 1., 0., 0.5 * CGAL_PI, 24);
  p.add_line(3., 3., 0., 3., 6);
  return to_mesh(revolution_soup(p, sectors));
}

// The residual of the union of two face sets of a one-patch mesh, in mean edge lengths, with
// the automatic mode's refinement.
template <typename InFirst>
double union_residual(const Mesh& m, const InFirst& in_first)
{
  SP::internal::Mesh_state st;
  build_state_of_one_g1_patch(m, st);
  std::vector<SP::internal::Index> first, second;
  for(auto f : m.faces()) (in_first(f) ? first : second).push_back(SP::internal::Index(f.idx()));
  std::vector<char> seen(st.arrays.number_of_vertices, 0);
  const SP::G2_automatic_settings defaults;
  return SP::internal::union_primitive_residual_per_edge(st, first, second, seen, 2000,
                                                         std::cos(defaults.merge_normal_angle * CGAL_PI / 180.), nullptr,
                                                         nullptr, defaults.primitive_refinement_steps);
}

} // namespace

TEST_CASE("the merge's residual: small on one primitive, large across two", "[g2][automatic][primitive]")
{
  // The automatic mode merges two neighbours below 0.07 mean edge lengths. Nodes lie on the
  // surface, so a true primitive leaves only the error of the estimated normals that place
  // its axis; a union of two surfaces misses the smaller one by a fraction of its width.
  Mesh torus = to_mesh(torus_soup(3., 1., 24, 24));
  const double torus_halves = union_residual(torus, [&](Mesh::Face_index f) { return centroid(torus, f).x() < 0.; });
  Mesh torus_rings = to_mesh(torus_soup(3., 1., 24, 24));
  const double outer_inner = union_residual(torus_rings, [&](Mesh::Face_index f) {
    const Point c = centroid(torus_rings, f);
    return std::hypot(c.x(), c.y()) > 3.;
  });
  // jittered along the surface, with random diagonals: the symmetry no longer cancels the
  // normals' errors
  Mesh jittered = to_mesh(torus_soup(3., 1., 24, 24, 0.3, 5u));
  const double jittered_halves =
    union_residual(jittered, [&](Mesh::Face_index f) { return centroid(jittered, f).x() < 0.; });
  Profile two_radii;
  two_radii.add_arc(0., 4., 4., -CGAL_PI, -0.5 * CGAL_PI, 24);
  two_radii.add_arc(0., 1.5, 1.5, -0.5 * CGAL_PI, 0.25 * CGAL_PI, 24);
  Mesh cylinders = to_mesh(extrusion_soup(two_radii, 8., 32));
  const double tangent_cylinders = union_residual(cylinders, [&](Mesh::Face_index f) { return centroid(cylinders, f).x() < 0.; });
  Mesh rounded = rounded_edge();
  const double plane_and_fillet = union_residual(rounded, [&](Mesh::Face_index f) { return centroid(rounded, f).y() < 0.; });
  INFO("torus halves " << torus_halves << ", outer/inner " << outer_inner << ", jittered " << jittered_halves
                       << ", tangent cylinders " << tangent_cylinders
                       << ", plane and fillet " << plane_and_fillet);
  CHECK(torus_halves < 0.01);
  CHECK(outer_inner < 0.01);
  CHECK(jittered_halves < 0.02); // 0.005 measured
  CHECK(tangent_cylinders > 0.2);
  CHECK(plane_and_fillet > 0.2);
}

TEST_CASE("a revolved fillet and a torus: the pieces curvature cuts merge into one torus", "[g2][automatic][primitive]")
{
  // With 24 sectors, the fillet's curvatures vary around the axis as the cells do, and the
  // automatic recursion cuts it into 5 pieces (7 patches, measured without the merge); the
  // merge puts them together: disc, torus, wall.
  Mesh m = revolved_cap();
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(m, pid) == 3);
  // the G2 boundaries fall up to a row of cells off the true ones (0.95 is 2 rows of 48)
  CHECK(agreement(m, pid, [&](Mesh::Face_index f) {
    const Point c = centroid(m, f);
    return c.z() > 2.999 ? 0 : (c.z() < 2. ? 2 : 1);
  }) > 0.95);
  // A whole torus is one surface too: its outer and inner halves (K > 0, K < 0) and the
  // rings between them, 4 patches without the merge, are one. 24 cells around the tube keep
  // the dihedral angles (15 degrees) below the G1 angle.
  Mesh torus = to_mesh(torus_soup(3., 1., 24, 24));
  auto tid = torus.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(torus, tid) == 1);
}

TEST_CASE("a coarse tube and torus: G1 cuts them at every chord, the merge joins them again", "[g2][automatic][primitive]")
{
  // 6 or 8 chords around meet at 60 or 45 degrees, over the G1 angle (30): one G1 patch per
  // strip of flat faces. Every node lies on one cylinder, every kink is a chord's (the
  // cylinder's normal on it bisects the faces'), so the automatic merge gives one patch.
  // Without merge_across_creases, and in g2_partition() on those G1 patches, the strips stay.
  for(int chords : {6, 8})
  {
    Mesh tube = to_mesh(cylinder_soup(1., 3., chords, 6));
    auto pid = tube.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
    auto g1 = tube.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
    std::vector<std::size_t> parent;
    INFO(chords << " chords");
    CHECK(SP::hybrid_partition(tube, pid, SP::parameters::patch_parent_output(std::ref(parent))) == 1);
    CHECK(parent == std::vector<std::size_t>{0}); // the G1 patch of its smallest face
    CHECK(SP::g1_partition(tube, g1) == std::size_t(chords));
    SP::G2_automatic_settings automatic;
    automatic.merge_across_creases = false;
    CHECK(SP::hybrid_partition(tube, pid, SP::parameters::g2_automatic_settings(automatic)) == std::size_t(chords));
    CHECK(SP::g2_partition(tube, g1, pid) == std::size_t(chords));
  }
  // 4 chords: a square tube's 90 degrees are a pocket's corners, not chords (maximum_chord_kink)
  Mesh square = to_mesh(cylinder_soup(1., 3., 4, 6));
  auto sid = square.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(square, sid) == 4);
  // a torus with 8 cells around its tube: 8 rings of G1 patches, one torus
  Mesh torus = to_mesh(torus_soup(3., 1., 32, 8));
  auto tid = torus.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(torus, tid) == 1);
  CHECK(SP::g1_partition(torus, tid) == 8);
}

namespace {

// A cone of half angle 33.7 degrees (radius 2 at the base z = 0, apex at z = 3), meshed as
// a mesher does around an apex: a fan of 3 faces (120 degrees of turn each) to a ring at 0.06
// of the slant, rings of 6, 12 and 24 nodes at 0.1, 0.2 and 0.3, then rows of 24. Each face
// below the fan's outer edge is a chord whose third node lies on the next ring: at 0.06 its
// kink to the fan is over the G1 angle, its kinks to its other neighbours are under it.
// Open at its base.
Mesh cone_with_wide_apex_fan()
{
  Soup s;
  const double radius = 2., height = 3.;
  auto ring = [&](double t, int nodes) {
    std::vector<std::size_t> r;
    for(int k = 0; k < nodes; ++k)
    {
      const double a = 2. * CGAL_PI * k / nodes;
      s.points.emplace_back(t * radius * std::cos(a), t * radius * std::sin(a), height * (1. - t));
      r.push_back(s.points.size() - 1);
    }
    return r;
  };
  s.points.emplace_back(0., 0., height);
  std::vector<std::size_t> upper = ring(0.06, 3);
  for(std::size_t k = 0; k < 3; ++k) s.faces.push_back({0, upper[k], upper[(k + 1) % 3]});
  // a ring of twice the nodes: each segment AB above gets the nodes A', M, B' below
  for(double t : {0.1, 0.2, 0.3})
  {
    const std::size_t n = upper.size();
    const std::vector<std::size_t> lower = ring(t, int(2 * n));
    for(std::size_t k = 0; k < n; ++k)
    {
      const std::size_t a = upper[k], b = upper[(k + 1) % n], a1 = lower[2 * k], m = lower[2 * k + 1],
                        b1 = lower[(2 * k + 2) % (2 * n)];
      s.faces.push_back({a, a1, m});
      s.faces.push_back({a, m, b});
      s.faces.push_back({b, m, b1});
    }
    upper = lower;
  }
  for(int row = 1; row <= 7; ++row)
  {
    const std::vector<std::size_t> lower = ring(0.3 + 0.1 * row, 24);
    for(std::size_t k = 0; k < 24; ++k)
    {
      const std::size_t a = upper[k], b = upper[(k + 1) % 24], c = lower[(k + 1) % 24], d = lower[k];
      s.faces.push_back({a, d, c});
      s.faces.push_back({a, c, b});
    }
    upper = lower;
  }
  return to_mesh(s);
}

} // namespace

TEST_CASE("a cone whose apex fan has 3 faces: the fan joins the cone", "[g2][automatic][primitive]")
{
  // G1 cuts out each face of the fan, and they meet at 92 degrees, over maximum_chord_kink
  // (75): a square's kinks, a pocket's corners elsewhere. From a cone's apex, its fan faces
  // are chords of any width. Every node lies on the cone, so the automatic merge gives one
  // patch (cone medium of ../shared/data: one face of 126 degrees, kinks up to 108).
  Mesh cone = cone_with_wide_apex_fan();
  auto pid = cone.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  auto g1 = cone.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  REQUIRE(SP::g1_partition(cone, g1) == 4);
  CHECK(SP::hybrid_partition(cone, pid) == 1);
}

// The nodes of each patch of `pid` (distinct vertices of its faces).
std::map<std::size_t, std::set<Mesh::Vertex_index>> nodes_per_patch(const Mesh& m,
                                                                    const Mesh::Property_map<Mesh::Face_index, std::size_t>& pid)
{
  std::map<std::size_t, std::set<Mesh::Vertex_index>> nodes;
  for(auto f : m.faces())
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) nodes[pid[f]].insert(v);
  return nodes;
}

TEST_CASE("every automatic patch inside a G1 patch has the 6 nodes a primitive needs", "[g2][automatic]")
{
  // Every cluster of the recursion is kept (minimum_cluster_size = 1): the faces between two
  // grown regions stay as clusters of 1-2 faces that fit neither neighbour. Without
  // absorb_patches_without_a_surface(), the capsule gave 84 patches in session 17 and a
  // 19k-face filleted cylinder 105 (4 surfaces). Each of these meshes is one G1 patch, so no
  // patch of it may have fewer than 6 nodes.
  const std::vector<Mesh> meshes{capsule(), rounded_edge(), plane_and_cylinder(), sheet_with_partial_fillet(),
                                 to_mesh(torus_soup(3., 1., 48, 24, 0.3, 5u)), to_mesh(icosphere_soup(1., 4, 0.3))};
  for(std::size_t i = 0; i < meshes.size(); ++i)
  {
    Mesh m = meshes[i];
    auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
    auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
    INFO("mesh " << i);
    const std::size_t n = SP::hybrid_partition(m, pid);
    if(SP::g1_partition(m, g1) != 1) continue; // sheet_with_partial_fillet has creases
    for(const auto& patch : nodes_per_patch(m, pid))
    {
      INFO("patch " << patch.first << " of " << n);
      CHECK(patch.second.size() >= 6);
    }
  }
}

TEST_CASE("a union judged by its larger part's own fit merges as the union's fit does", "[g2][automatic][primitive]")
{
  // own_fit_ratio at its largest judges every union by a fit of the union: the merge of
  // session 17, 20-90 % slower with clusters of 1 face. The fast judgement must not change
  // what merges on these shapes, each several surfaces that curvature cuts into many pieces.
  SP::G2_automatic_settings every_union_fitted;
  every_union_fitted.own_fit_ratio = std::numeric_limits<std::size_t>::max() / 2;
  const std::vector<Mesh> meshes{capsule(), rounded_edge(), revolved_cap(), to_mesh(torus_soup(3., 1., 48, 24, 0.3, 5u)),
                                 to_mesh(pipe_elbow_soup(5., 1., 6., 24, 40, 32))};
  for(std::size_t i = 0; i < meshes.size(); ++i)
  {
    Mesh fast = meshes[i], fitted = meshes[i];
    auto a = fast.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
    auto b = fitted.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
    INFO("mesh " << i);
    const std::size_t n = SP::hybrid_partition(fast, a);
    CHECK(n == SP::hybrid_partition(fitted, b, SP::parameters::g2_automatic_settings(every_union_fitted)));
    std::size_t same = 0;
    for(auto f : fast.faces()) same += a[f] == b[f];
    CHECK(double(same) >= 0.99 * double(fast.number_of_faces()));
  }
}

TEST_CASE("an exact fit known for one part judges a union only when the other part lies on it exactly", "[g2][automatic][primitive]")
{
  // The merge judges a pair by an exact fit known for one part, without fitting their union,
  // when the other's nodes lie on it within exact_primitive_residual. The two halves of an
  // exact torus must merge as their union's fit merges them, and keep that fit for the joined
  // patch; a plane's exact fit must not judge its fillet and wall, which do not lie on it.
  const SP::G2_settings s;
  auto trial = [&](const Mesh& m, auto&& in_first, bool first_fit_known) {
    SP::internal::Mesh_state st;
    build_state_of_one_g1_patch(m, st);
    SP::internal::Patch_set patches;
    for(auto f : m.faces()) patches.labels.push_back(in_first(f) ? 0 : 1);
    patches.rebuild_faces(2);
    std::vector<char> seen(st.arrays.number_of_vertices, 0);
    std::vector<SP::internal::Own_fit> own(2), exact(2);
    if(first_fit_known)
    {
      exact[0] = SP::internal::own_fit_of(st, s, patches.faces[0], seen);
      REQUIRE(SP::internal::fits_exactly_from_enough_nodes(exact[0].fit, s.automatic.exact_primitive_residual));
    }
    return SP::internal::merge_residual(st, s, patches, 0, 1, own, exact, seen);
  };
  const Mesh torus = to_mesh(torus_soup(3., 1., 24, 24));
  auto left = [&](Mesh::Face_index f) { return centroid(torus, f).x() < 0.; };
  const SP::internal::Merge_trial judged = trial(torus, left, true), fitted = trial(torus, left, false);
  INFO("torus halves: judged by the known fit " << judged.residual << ", by the union's fit " << fitted.residual);
  CHECK(judged.residual <= s.automatic.exact_primitive_residual);
  CHECK(fitted.residual <= s.automatic.exact_primitive_residual);
  CHECK(judged.exact_union.faces != 0); // the known fit, which join_patches gives the joined patch
  CHECK(fitted.exact_union.faces == torus.number_of_faces());
  const Mesh rounded = rounded_edge();
  auto plane = [&](Mesh::Face_index f) { return centroid(rounded, f).x() < 0.; };
  for(bool known : {true, false})
  {
    INFO("plane's fit known: " << known);
    const SP::internal::Merge_trial fillet = trial(rounded, plane, known);
    CHECK(fillet.exact_union.faces == 0);
    CHECK(fillet.residual > s.automatic.maximum_merge_residual);
  }
}

namespace {

// The patches that step 5b leaves of a one-G1-patch mesh cut into patches by `label`.
template <typename Label>
std::size_t patches_after_freeform_join(const Mesh& m, Label label, std::size_t labels)
{
  SP::internal::Mesh_state st;
  build_state_of_one_g1_patch(m, st);
  SP::internal::Patch_set patches;
  for(auto f : m.faces()) patches.labels.push_back(SP::internal::Index(label(f)));
  patches.rebuild_faces(labels);
  patches.markers.resize(labels);
  const SP::G2_settings s;
  SP::internal::G2_scratch scratch;
  scratch.resize(st);
  SP::internal::join_neighbours_of_one_smooth_surface(st, s, patches, 0, scratch);
  std::size_t n = 0;
  for(const auto& faces : patches.faces) n += !faces.empty();
  return n;
}

} // namespace

TEST_CASE("pieces of one freeform face join; a plane, its fillet and its wall do not", "[g2][automatic][primitive]")
{
  // A smooth bump z = exp(-(x^2 + y^2) / 8) over [-4, 4]^2, cut across its flank where the
  // curvature varies: neither piece lies on a primitive, and their union fits no worse than
  // the worse piece, so they are one freeform face (step 5b).
  const Mesh bump = to_mesh(grid_soup(32, 32, false, false, [](double u, double v) {
    const double x = 8. * u - 4., y = 8. * v - 4.;
    return Point(x, y, 1.5 * std::exp(-(x * x + y * y) / 8.));
  }));
  for(double cut : {0.0, 1.0, -2.0})
  {
    INFO("cut at x = " << cut);
    CHECK(patches_after_freeform_join(bump, [&](Mesh::Face_index f) { return centroid(bump, f).x() < cut ? 0 : 1; }, 2) == 1);
  }
  // Exact primitives are surfaces of their own, whatever the curvature where they meet.
  const Mesh rounded = rounded_edge();
  CHECK(patches_after_freeform_join(rounded, [&](Mesh::Face_index f) {
    const Point c = centroid(rounded, f);
    return c.x() < 0. ? 0 : c.y() < 1. ? 1 : 2;
  }, 3) == 3);
}

TEST_CASE("a fully filleted disk: top, bottom, rim and both rim fillets each a patch", "[g2][automatic][primitive]")
{
  // Every edge of a disk filleted: one G1 patch of five surfaces (bottom plane, torus fillet,
  // cylinder rim, torus fillet, top plane). Issue 30's worst case came out as one patch that
  // the report called a plane 13 mm off its nodes; each surface must be its own patch.
  const double R = 10., h = 4., rf = 1.;
  Profile p;
  p.add_line(0., 0., R - rf, 0., 24);
  p.add_arc(R - rf, rf, rf, -0.5 * CGAL_PI, 0., 8);
  p.add_line(R, rf, R, h - rf, 8);
  p.add_arc(R - rf, h - rf, rf, 0., 0.5 * CGAL_PI, 8);
  p.add_line(R - rf, h, 0., h, 24);
  Mesh m = to_mesh(revolution_soup(p, 96));
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  const std::size_t n = SP::hybrid_partition(m, pid, SP::parameters::face_g1_patch_id_map(g1));
  std::set<std::size_t> g1_patches;
  for(auto f : m.faces()) g1_patches.insert(g1[f]);
  auto truth = [&](Mesh::Face_index f) {
    const Point q = centroid(m, f);
    const double r = std::hypot(q.x(), q.y());
    if(q.z() < 1e-9) return 0;                   // bottom
    if(q.z() > h - 1e-9) return 4;               // top
    if(r < R - rf) return q.z() < 0.5 * h ? 0 : 4;
    if(q.z() < rf) return 1;                     // lower fillet
    if(q.z() > h - rf) return 3;                 // upper fillet
    return 2;                                    // rim
  };
  INFO(n << " patches, " << g1_patches.size() << " G1 patches");
  CHECK(g1_patches.size() == 1); // G1-smooth: the automatic G2 alone must find the five
  CHECK(n == 5);
  CHECK(agreement(m, pid, truth) > 0.97); // boundaries within a row of cells of 8 on each fillet
}

TEST_CASE("a jittered cylinder cut across its seam comes out whole", "[g2][automatic][primitive]")
{
  // A periodic cylinder (its nodes shared across the seam, as a mesher leaves a CAD
  // cylinder) with jittered nodes, so that its curvature varies: the automatic mode gives one
  // patch, and two halves cut across the seam merge into one.
  Mesh m = to_mesh(cylinder_soup(2., 6., 48, 24, 0.3, 11u));
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(m, pid) == 1);
  SP::internal::Mesh_state st;
  build_state_of_one_g1_patch(m, st);
  SP::internal::Patch_set patches;
  for(auto f : m.faces()) patches.labels.push_back(centroid(m, f).y() < 0. ? 0 : 1);
  patches.rebuild_faces(2);
  patches.markers.resize(2);
  const SP::G2_settings s;
  SP::internal::merge_patches_on_one_primitive(st, s, patches, 0);
  std::size_t left = 0;
  for(const auto& faces : patches.faces) left += !faces.empty();
  CHECK(left == 1);
}

TEST_CASE("stage_callback names the stages of Algorithm 1 in order", "[hybrid][parameters]")
{
  Mesh m = rounded_edge();
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  std::vector<std::string> stages;
  auto record = [&stages](const char* stage) { stages.emplace_back(stage); };
  SP::hybrid_partition(m, pid, SP::parameters::stage_callback(record));
  CHECK(stages == std::vector<std::string>{"G1", "curvatures", "G2", "done"});
  stages.clear();
  SP::hybrid_partition(m, pid, SP::parameters::stage_callback(record).use_planar_regions(true));
  CHECK(stages == std::vector<std::string>{"G1", "curvatures", "planar", "G2", "done"});
  // the partitioner does not keep the callback (it may refer to the caller's locals)
  const SP::Hybrid_partitioner hp(m, SP::parameters::stage_callback(record));
  CHECK(!hp.settings().stage_callback);
}

TEST_CASE("the pipeline honours minimum_fit_points", "[hybrid][parameters]")
{
  Mesh m = rounded_edge();
  const SP::Hybrid_partitioner plain(m), wide(m, SP::parameters::minimum_fit_points(30));
  const auto& a = plain.curvatures().records();
  const auto& b = wide.curvatures().records();
  REQUIRE(a.size() == b.size());
  std::size_t valid = 0, enough = 0;
  for(std::size_t i = 0; i < b.size(); ++i)
  {
    if(!b[i].valid) continue;
    ++valid;
    enough += b[i].number_of_points >= 31; // the vertex and at least 30 neighbours
    CHECK(b[i].number_of_points >= a[i].number_of_points);
  }
  CHECK(enough > 0.9 * double(valid)); // border vertices of the open sheet may run out of rings
}

TEST_CASE("user markers give the regions the markers define", "[g2][interactive]")
{
  Mesh m = rounded_edge();
  SP::Hybrid_partitioner hp(m, SP::parameters::g2_mode(SP::G2_mode::OFF));
  REQUIRE(hp.number_of_patches() == 1);
  // mean curvature: planes 0, fillet 1/2; one marker between them
  const SP::G2_preview p = hp.preview(0, SP::Curvature_type::MEAN, {0.25});
  CHECK(p.number_of_sub_patches == 3);
  // faces whose nodes are all well inside one interval are in a patch of that interval
  std::map<std::size_t, std::set<int>> side;
  for(auto f : m.faces())
  {
    double lo = 1e9, hi = -1e9;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
    {
      const SP::Curvature_record* r = hp.curvatures().find(v.idx(), 0);
      lo = std::min(lo, r->mean());
      hi = std::max(hi, r->mean());
    }
    const auto it = std::lower_bound(p.faces.begin(), p.faces.end(), std::size_t(f.idx()));
    const std::size_t sub = p.sub_patch[std::size_t(it - p.faces.begin())];
    if(hi < 0.2) side[sub].insert(0);
    if(lo > 0.3) side[sub].insert(1);
  }
  for(const auto& s : side) CHECK(s.second.size() == 1);
  // two markers outside the range give no split
  CHECK(hp.preview(0, SP::Curvature_type::MEAN, {-10., -5.}).number_of_sub_patches == 1);
}

TEST_CASE("the interactive path equals the one-off function", "[g2][interactive]")
{
  Mesh m = capsule();
  const std::vector<double> markers{0.5};
  SP::Hybrid_partitioner hp(m, SP::parameters::g2_mode(SP::G2_mode::SINGLE).curvature_type(SP::Curvature_type::GAUSSIAN));
  SP::Hybrid_partitioner g1only(m, SP::parameters::g2_mode(SP::G2_mode::OFF));
  const SP::G2_preview p = g1only.preview(0, SP::Curvature_type::GAUSSIAN, markers);
  auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  const std::size_t n = SP::hybrid_partition(
    m, pid, SP::parameters::g2_mode(SP::G2_mode::OFF).curvature_type(SP::Curvature_type::GAUSSIAN)
              .user_markers(std::map<std::size_t, std::vector<double>>{{0, markers}}));
  CHECK(n == p.number_of_sub_patches);
  // same partition up to renaming
  std::map<std::size_t, std::size_t> a2b;
  bool same = true;
  for(std::size_t i = 0; i < p.faces.size(); ++i)
  {
    const auto r = a2b.emplace(p.sub_patch[i], pid[Mesh::Face_index(Mesh::size_type(p.faces[i]))]);
    same = same && r.first->second == pid[Mesh::Face_index(Mesh::size_type(p.faces[i]))];
  }
  CHECK(same);
  // apply, undo, redo
  g1only.apply(p);
  CHECK(g1only.number_of_patches() == n);
  CHECK(g1only.undo());
  CHECK(g1only.number_of_patches() == 1);
  CHECK(g1only.redo());
  CHECK(g1only.number_of_patches() == n);
  CHECK_FALSE(g1only.redo());
  // a stale preview (made before another apply) is rejected
  CHECK_THROWS_AS(g1only.apply(p), SP::Invalid_input);
  CHECK_THROWS_AS(g1only.patch_markers(99), SP::Invalid_input);
  // recursing on a sub-patch works on the sub-patch only
  const SP::Curvature_histogram h = g1only.histogram(1, SP::Curvature_type::MEAN);
  CHECK(h.number_of_values > 0);
  CHECK(hp.number_of_patches() == 3); // the single pass with the paper's rules, on its own
}

TEST_CASE("G2 bad input", "[g2][bad-input]")
{
  // a patch smaller than the bin count
  Soup s = plane_soup(1., 2);
  s.points[4] = Point(0.5, 0.5, 0.1);
  Mesh small = to_mesh(s);
  auto pid = small.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(small, pid, SP::parameters::g2_mode(SP::G2_mode::SINGLE)) >= 1);
  CHECK(SP::hybrid_partition(small, pid) >= 1);
  // all nodal values equal: one patch
  Mesh flat = to_mesh(plane_soup(1., 10));
  auto fp = flat.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK(SP::hybrid_partition(flat, fp) == 1);
  CHECK(SP::hybrid_partition(flat, fp, SP::parameters::g2_mode(SP::G2_mode::SINGLE)) == 1);
  // a plane patch and, apart from it, one triangle with corners a, b, c
  auto plane_and_triangle = [](const Point& a, const Point& b, const Point& c) {
    Soup soup = plane_soup(1., 10);
    const std::size_t first = soup.points.size();
    soup.points.insert(soup.points.end(), {a, b, c});
    soup.faces.push_back({first, first + 1, first + 2});
    return to_mesh(soup);
  };
  // a lone triangle beside a patch is a plane of its own: three flat records (they were NaN
  // before the normal-curvature fit, issue 31)
  Mesh lone = plane_and_triangle(Point(5, 5, 5), Point(6, 5, 5), Point(5, 6, 5));
  SP::Hybrid_partitioner hp(lone);
  CHECK(hp.number_of_patches() == 2);
  CHECK(hp.curvatures().number_of_invalid_records() == 0);
  const SP::Curvature_histogram h = hp.histogram(1, SP::Curvature_type::MEAN);
  CHECK(h.number_of_excluded == 0);
  CHECK(h.number_of_values == 3);
  // NaN records (a needle beside a patch: one neighbour direction per node) are excluded from
  // histograms and counted
  Mesh needle = plane_and_triangle(Point(5, 5, 5), Point(6, 5, 5), Point(7, 5, 5));
  SP::Hybrid_partitioner hn(needle);
  CHECK(hn.curvatures().number_of_invalid_records() == 3);
  const SP::Curvature_histogram hneedle = hn.histogram(hn.number_of_patches() - 1, SP::Curvature_type::MEAN);
  CHECK(hneedle.number_of_excluded == 3);
  CHECK(hneedle.number_of_values == 0);
  // markers: outside the range is allowed (no split); unsorted or NaN is rejected
  CHECK(hp.preview(0, SP::Curvature_type::MEAN, {100.}).number_of_sub_patches == 1);
  CHECK_THROWS_WITH(hp.preview(0, SP::Curvature_type::MEAN, {0.2, 0.1}), Catch::Contains("increasing"));
  CHECK_THROWS_AS(hp.preview(7, SP::Curvature_type::MEAN, {}), SP::Invalid_input);
  auto lp = lone.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
  CHECK_THROWS_AS(SP::hybrid_partition(lone, lp, SP::parameters::number_of_bins(1)), SP::Invalid_input);
  // the automatic settings given whole are checked field by field
  SP::G2_automatic_settings nonsense;
  nonsense.maximum_misfit_leftover = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(SP::hybrid_partition(lone, lp, SP::parameters::g2_automatic_settings(nonsense)),
                    Catch::Contains("maximum_misfit_leftover"));
  nonsense = SP::G2_automatic_settings();
  nonsense.maximum_misfit_pieces = 1;
  CHECK_THROWS_AS(SP::hybrid_partition(lone, lp, SP::parameters::g2_automatic_settings(nonsense)), SP::Invalid_input);
  nonsense = SP::G2_automatic_settings();
  nonsense.chord_kink_tolerance = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(SP::hybrid_partition(lone, lp, SP::parameters::g2_automatic_settings(nonsense)),
                    Catch::Contains("chord_kink_tolerance"));
  nonsense = SP::G2_automatic_settings();
  nonsense.freeform_border_share = 1.5;
  CHECK_THROWS_WITH(SP::hybrid_partition(lone, lp, SP::parameters::g2_automatic_settings(nonsense)),
                    Catch::Contains("freeform_border_share"));
  for(const char* field : {"closer_primitive_ratio", "closer_primitive_floor", "exact_primitive_residual", "exact_parts_merge_residual"})
  {
    nonsense = SP::G2_automatic_settings();
    (std::string(field) == "closer_primitive_ratio"     ? nonsense.closer_primitive_ratio
     : std::string(field) == "closer_primitive_floor"   ? nonsense.closer_primitive_floor
     : std::string(field) == "exact_primitive_residual" ? nonsense.exact_primitive_residual
                                                        : nonsense.exact_parts_merge_residual) = -0.5;
    CHECK_THROWS_WITH(SP::hybrid_partition(lone, lp, SP::parameters::g2_automatic_settings(nonsense)), Catch::Contains(field));
  }
  nonsense = SP::G2_automatic_settings();
  nonsense.distinct_surfaces_fit_ratio = 0.5; // would keep apart pieces whose union fits as well as they do
  CHECK_THROWS_WITH(SP::hybrid_partition(lone, lp, SP::parameters::g2_automatic_settings(nonsense)),
                    Catch::Contains("distinct_surfaces_fit_ratio"));
  nonsense = SP::G2_automatic_settings();
  nonsense.maximum_chord_kink = 200.;
  CHECK_THROWS_WITH(SP::hybrid_partition(lone, lp, SP::parameters::g2_automatic_settings(nonsense)),
                    Catch::Contains("maximum_chord_kink"));
  nonsense = SP::G2_automatic_settings();
  nonsense.merge_normal_angle = -1.;
  CHECK_THROWS_WITH(SP::hybrid_partition(lone, lp, SP::parameters::g2_automatic_settings(nonsense)),
                    Catch::Contains("merge_normal_angle"));
  CHECK_THROWS_AS(SP::hybrid_partition(lone, lp, SP::parameters::user_markers(std::map<std::size_t, std::vector<double>>{{0, {1., 0.}}})),
                  SP::Invalid_input);
}

TEST_CASE("the partitioner's queries: patch summaries, face curvatures, G1 boundary edges", "[hybrid][api]")
{
  Mesh m = rounded_edge();
  const SP::Hybrid_partitioner hp(m, SP::parameters::dihedral_angle_threshold(5.)); // fillet edges turn 7.5 degrees
  const std::vector<SP::Patch_summary> patches = hp.patch_summaries();
  REQUIRE(patches.size() == hp.number_of_patches());
  std::size_t faces = 0;
  double area = 0.;
  for(std::size_t p = 0; p < patches.size(); ++p)
  {
    faces += patches[p].number_of_faces;
    area += patches[p].area;
    CHECK(patches[p].g1_patch == hp.parent_g1_patch(p));
    CHECK(patches[p].markers == hp.patch_markers(p));
    CHECK(patches[p].surface.type == hp.surface(p).type);
  }
  CHECK(faces == num_faces(m));
  CHECK(area == Approx(CGAL::Polygon_mesh_processing::area(m)).epsilon(1e-9));

  // the G1 boundary: every border edge and every edge between two G1 patches, each once
  std::set<std::pair<std::size_t, std::size_t>> expected, got;
  const auto& g1 = hp.face_g1_patches();
  for(auto e : m.edges())
  {
    const auto h = m.halfedge(e), o = m.opposite(h);
    if(m.is_border(h) || m.is_border(o) || g1[m.face(h)] != g1[m.face(o)])
      expected.insert(std::minmax(std::size_t(m.source(h)), std::size_t(m.target(h))));
  }
  const auto edges = hp.g1_boundary_edges();
  for(const auto& e : edges) got.insert(std::minmax(e[0], e[1]));
  CHECK(edges.size() == got.size());
  CHECK(got == expected);
  CHECK(hp.number_of_g1_patches() > 1); // the 5-degree G1 angle cut the fillet: inner edges are counted too
  CHECK(expected.size() > hp.statistics().number_of_border_edges);

  // face curvatures: on the capsule's cylinder (radius 1), H = 1/2 (convex, outward). The
  // 64-sector ring has h = 0.1; the quadric's error is O(h^2) = 1 %, so 3 % is a safe bound.
  Mesh c = capsule();
  const SP::Hybrid_partitioner cp(c, SP::parameters::g2_mode(SP::G2_mode::OFF));
  const std::vector<double> mean = cp.face_curvatures(SP::Curvature_type::MEAN);
  REQUIRE(mean.size() == num_faces(c));
  std::size_t on_cylinder = 0;
  for(auto f : c.faces())
  {
    bool inside = true;
    for(auto v : vertices_around_face(c.halfedge(f), c)) inside = inside && c.point(v).z() > 0.5 && c.point(v).z() < 3.5;
    if(!inside) continue;
    ++on_cylinder;
    CHECK(mean[std::size_t(f)] == Approx(0.5).margin(0.015));
  }
  CHECK(on_cylinder > 100);
  CHECK(cp.g1_boundary_edges().empty()); // closed and G1-smooth
}

TEST_CASE("the growth's cached corner regions equal the directional test, for every type", "[g2]")
{
  // Corner_regions caches one region per record for the types that do not depend on the
  // direction; it must answer exactly as corner_in_region() does, on every corner and region.
  Mesh m = capsule();
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  SP::internal::Mesh_state st;
  SP::internal::build_state_from_patches<CGAL::Sequential_tag>(m, g1, SP::parameters::default_values(), st);
  std::vector<SP::internal::Index> faces(num_faces(m));
  std::iota(faces.begin(), faces.end(), 0);
  std::vector<std::uint8_t> scratch;
  const SP::Curvature_type types[] = {SP::Curvature_type::MEAN, SP::Curvature_type::GAUSSIAN, SP::Curvature_type::MAXIMUM_PRINCIPAL,
                                      SP::Curvature_type::MINIMUM_PRINCIPAL, SP::Curvature_type::K12};
  std::size_t checked = 0, mismatches = 0;
  for(SP::Curvature_type type : types)
    for(const std::vector<double>& markers : {std::vector<double>{0.1, 0.6}, std::vector<double>{0.3},
                                              std::vector<double>(300, 0.25) /* too many to cache */})
    {
      const SP::internal::Corner_regions in_region(st, faces, type, markers, scratch);
      const auto& a = st.arrays;
      for(SP::internal::Index f = 0; f < a.number_of_faces; ++f)
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
          for(std::size_t other : {SP::internal::next_corner(a, f, c), SP::internal::previous_corner(a, f, c)})
            for(std::size_t region = 0; region <= markers.size() + 1; ++region)
            {
              ++checked;
              mismatches += in_region(c, other, region) != SP::internal::corner_in_region(st, c, other, type, markers, region);
            }
    }
  CHECK(checked > 100000);
  CHECK(mismatches == 0);
}

// The state of separate parts in one mesh, each part one G1 patch (hence one G2 domain).
void build_state_of_parts(const std::vector<Mesh>& parts, SP::internal::Mesh_state& st)
{
  Mesh all;
  for(const Mesh& p : parts) all += p;
  auto g1 = all.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  std::size_t f = 0;
  for(std::size_t i = 0; i < parts.size(); ++i)
    for(std::size_t k = 0; k < num_faces(parts[i]); ++k) g1[Mesh::Face_index(Mesh::size_type(f++))] = i;
  SP::internal::build_state_from_patches<CGAL::Sequential_tag>(all, g1, SP::parameters::default_values(), st);
}

TEST_CASE("growth by one region per face equals the growth by corners, and the records it relies on are checked", "[g2]")
{
  // Across an edge that is no barrier, two faces share their records at the edge's ends (the
  // sectors are joined across it); then growth into a face may cross exactly when all of its
  // corners lie in the region, and Corner_regions tests one byte per face. An open crease and
  // several G1 patches give sectors that are not whole vertices.
  namespace I = SP::internal;
  const std::vector<Mesh> meshes{capsule(), sheet_with_partial_fillet(), plane_and_cylinder(), rounded_edge()};
  const SP::Curvature_type types[] = {SP::Curvature_type::MEAN, SP::Curvature_type::GAUSSIAN, SP::Curvature_type::MAXIMUM_PRINCIPAL,
                                      SP::Curvature_type::MINIMUM_PRINCIPAL, SP::Curvature_type::K12};
  std::size_t growths = 0, differences = 0, split = 0;
  for(const Mesh& m0 : meshes)
  {
    Mesh m = m0;
    auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
    SP::g1_partition(m, g1);
    I::Mesh_state st;
    I::build_state_from_patches<CGAL::Sequential_tag>(m, g1, SP::parameters::default_values(), st);
    REQUIRE(st.records_shared_across_edges); // as the sectors were built
    CHECK(I::records_shared_across_edges<CGAL::Parallel_if_available_tag>(st)); // corner by corner
    I::Mesh_state by_corners = st;
    by_corners.records_shared_across_edges = false;
    std::vector<I::Index> labels(st.g1.begin(), st.g1.end());
    for(I::Index patch = 0; patch < st.number_of_g1_patches; ++patch)
    {
      std::vector<I::Index> faces;
      for(I::Index f = 0; f < st.arrays.number_of_faces; ++f)
        if(st.g1[f] == patch) faces.push_back(f);
      for(SP::Curvature_type type : types)
      {
        // markers at the quartiles of the patch's values, and one marker at the median
        std::vector<char> seen(st.curvatures.m_records.size(), 0);
        std::vector<double> v = I::domain_values(st, faces, type, seen);
        v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
        if(v.size() < 4) continue;
        std::sort(v.begin(), v.end());
        for(const std::vector<double>& markers : {std::vector<double>{v[v.size() / 4], v[3 * v.size() / 4]},
                                                  std::vector<double>{v[v.size() / 2]}})
        {
          if(!(markers.front() < markers.back()) && markers.size() > 1) continue;
          for(const SP::G2_growing_rules& rules : {SP::G2_growing_rules::automatic(), SP::G2_growing_rules::paper()})
          {
            std::vector<I::Index> cluster_a(st.arrays.number_of_faces), cluster_b(st.arrays.number_of_faces);
            std::vector<std::uint8_t> record_scratch, face_scratch;
            const std::size_t na = I::g2_grow_domain(st, faces, labels, patch, type, markers, rules, cluster_a, record_scratch, face_scratch);
            const std::size_t nb = I::g2_grow_domain(by_corners, faces, labels, patch, type, markers, rules, cluster_b, record_scratch, face_scratch);
            ++growths;
            split += na > 1;
            bool same = na == nb;
            for(I::Index f : faces) same = same && cluster_a[f] == cluster_b[f];
            differences += !same;
          }
        }
      }
    }
  }
  CHECK(growths > 50);
  CHECK(split > 10); // the markers do split
  CHECK(differences == 0);

  // the oracle sees a record that differs across an edge
  Mesh m = capsule();
  auto g1 = m.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
  I::Mesh_state st;
  I::build_state_from_patches<CGAL::Sequential_tag>(m, g1, SP::parameters::default_values(), st);
  CHECK(I::records_shared_across_edges<CGAL::Sequential_tag>(st));
  st.corner_record[0] = st.corner_record[0] == 0 ? 1 : 0;
  CHECK_FALSE(I::records_shared_across_edges<CGAL::Sequential_tag>(st));
  CHECK_FALSE(I::records_shared_across_edges<CGAL::Parallel_if_available_tag>(st));
}

#ifdef CGAL_LINKED_WITH_TBB
TEST_CASE("the threads that the G2 stage counts on respect a tbb::global_control", "[g2][automatic]")
{
  // A large patch tries its types in parallel only when there are threads for it: under a
  // limit of one thread, the arena still reports every core, and the speculative trials ran
  // one after the other (extra work, and a one-thread timing that flattered the speed-up).
  const std::size_t all = SP::internal::number_of_threads();
  CHECK(all == std::size_t(tbb::this_task_arena::max_concurrency()));
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    CHECK(SP::internal::number_of_threads() == 1);
  }
  CHECK(SP::internal::number_of_threads() == all);
}
#endif

TEST_CASE("the recursion by generations gives the patches, ids and histograms of the depth-first recursion", "[g2][automatic]")
{
  // split_domains_recursively() splits every patch of one depth at once, then numbers the
  // patches in the order of automatic_split()'s stack; the merge breaks ties by id, so both
  // must agree exactly, deep splits included.
  const std::vector<Mesh> parts{capsule(), rounded_edge(), plane_and_cylinder(), sheet_with_partial_fillet(),
                                to_mesh(torus_soup(3., 1., 60, 24))};
  namespace I = SP::internal;
  I::Mesh_state st;
  build_state_of_parts(parts, st);
  // guard 3 off too: more pieces split again, and sibling pieces both (the order of their ids)
  auto run = [&](bool by_generations, std::size_t maximum_depth, double minimum_separability) {
    SP::G2_settings s = I::g2_settings_from(SP::parameters::default_values());
    s.automatic.maximum_depth = maximum_depth;
    s.automatic.minimum_separability = minimum_separability;
    s.automatic.maximum_primitive_residual = -1.; // no split passes on primitives either
    const SP::Per_curvature_type<double> separation = I::automatic_peak_separations(st, s);
    I::Patch_set patches;
    I::build_g2_domains(st, std::vector<I::Index>(st.arrays.number_of_faces, I::NO_FACE), 0, patches);
    REQUIRE(patches.size() == parts.size());
    std::vector<I::Index> first_new_id{I::Index(patches.size())};
    for(std::size_t d = 0; d + 1 < patches.size(); ++d) first_new_id.push_back(first_new_id.back() + I::Index(patches.faces[d].size()));
    std::vector<I::Domain_split> splits;
    if(by_generations)
    {
      std::vector<std::size_t> domains(patches.size());
      std::iota(domains.begin(), domains.end(), 0);
      I::Scratch_per_thread<I::G2_scratch> scratch;
      splits = I::split_domains_recursively(st, s, separation, patches.labels, patches.faces, domains, first_new_id, scratch);
    }
    else
    {
      I::G2_scratch scratch;
      scratch.resize(st);
      for(std::size_t d = 0; d < patches.size(); ++d)
        splits.push_back(I::automatic_split(st, s, separation, patches.labels, patches.faces[d], I::Index(d), first_new_id[d], scratch));
    }
    std::vector<SP::Curvature_histogram> histograms;
    for(std::size_t d = 0; d < parts.size(); ++d) I::commit_domain_split(splits[d], patches, &histograms);
    return std::make_pair(patches, histograms);
  };
  const std::size_t unlimited = SP::G2_settings().automatic.maximum_depth;
  for(double separability : {SP::G2_settings().automatic.minimum_separability, 0.})
  {
    INFO("minimum separability " << separability);
    const auto depth_first = run(false, unlimited, separability), generations = run(true, unlimited, separability);
    CHECK(run(false, 1, separability).first.size() < depth_first.first.size()); // some piece was split again
    CHECK(generations.first.labels == depth_first.first.labels); // the ids before any renumbering
    CHECK(generations.first.faces == depth_first.first.faces);
    CHECK(generations.first.markers == depth_first.first.markers);
    REQUIRE(generations.second.size() == depth_first.second.size());
    for(std::size_t i = 0; i < generations.second.size(); ++i)
      CHECK(generations.second[i].markers == depth_first.second[i].markers);
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    CHECK(run(true, unlimited, separability).first.labels == depth_first.first.labels);
#endif
  }
}

TEST_CASE("a partitioner given the mesh by move equals one given a reference, and frees the mesh", "[hybrid][api]")
{
  Mesh m = capsule();
  const std::size_t nf = num_faces(m);
  const SP::Hybrid_partitioner by_reference(m);
  Mesh handed_over = m;
  const SP::Hybrid_partitioner by_move(std::move(handed_over), SP::parameters::default_values());
  CHECK(by_move.face_patches() == by_reference.face_patches());
  CHECK(by_move.face_g1_patches() == by_reference.face_g1_patches());
  CHECK(by_move.number_of_faces() == nf);
  CHECK(num_faces(handed_over) == 0); // left a plain empty mesh
  CHECK(num_vertices(handed_over) == 0);
  CHECK(handed_over.is_valid(false));
  CHECK(num_faces(m) == nf); // the reference overload leaves its mesh alone
  Mesh empty;
  CHECK_THROWS_AS(SP::Hybrid_partitioner(std::move(empty)), SP::Invalid_input);
}

TEST_CASE("the automatic domains split in parallel give the labels of one thread", "[g2][automatic]")
{
  // three separate parts in one mesh: three G1 patches, hence three G2 domains of different
  // sizes, each of which the automatic mode splits (in parallel, the largest first)
  const std::vector<Mesh> parts{capsule(), rounded_edge(), plane_and_cylinder()};
  Mesh all;
  std::vector<std::size_t> part_of_face;
  for(std::size_t i = 0; i < parts.size(); ++i)
  {
    all += parts[i];
    part_of_face.resize(num_faces(all), i);
  }
  const SP::Hybrid_partitioner whole(all);
  REQUIRE(whole.number_of_g1_patches() == parts.size());
  CHECK(whole.number_of_patches() >= 2 * parts.size()); // every part is split
  std::map<std::size_t, std::set<std::size_t>> parts_of_patch;
  for(std::size_t f = 0; f < part_of_face.size(); ++f) parts_of_patch[whole.face_patches()[f]].insert(part_of_face[f]);
  bool within_one_part = true, in_order = true;
  for(const auto& p : parts_of_patch) within_one_part = within_one_part && p.second.size() == 1;
  std::size_t next = 0; // ids in the order of the patches' smallest faces
  for(std::size_t f = 0; f < part_of_face.size(); ++f)
    if(whole.face_patches()[f] == next) ++next;
    else in_order = in_order && whole.face_patches()[f] < next;
  CHECK(within_one_part);
  CHECK(in_order);
#ifdef CGAL_LINKED_WITH_TBB
  // the ids do not depend on the schedule: one thread gives the same labels and histograms
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const SP::Hybrid_partitioner sequential(all);
  CHECK(sequential.face_patches() == whole.face_patches());
  REQUIRE(sequential.domain_histograms().size() == whole.domain_histograms().size());
  for(std::size_t i = 0; i < whole.domain_histograms().size(); ++i)
    CHECK(sequential.domain_histograms()[i].markers == whole.domain_histograms()[i].markers);
#endif
}

TEST_CASE("domains split out of order and committed in order number their patches as a sequential run", "[g2][automatic]")
{
  // The merge after the recursion breaks ties by patch id, so the parallel recursion must give
  // the ids of the sequential one: domain by domain, each new patch at the end.
  const std::vector<Mesh> parts{capsule(), rounded_edge(), plane_and_cylinder()};
  namespace I = SP::internal;
  I::Mesh_state st;
  build_state_of_parts(parts, st);
  const SP::G2_settings s = I::g2_settings_from(SP::parameters::default_values());
  const SP::Per_curvature_type<double> separation = I::automatic_peak_separations(st, s);
  auto run = [&](bool out_of_order) {
    I::Patch_set patches;
    I::build_g2_domains(st, std::vector<I::Index>(st.arrays.number_of_faces, I::NO_FACE), 0, patches);
    REQUIRE(patches.size() == parts.size());
    I::G2_scratch scratch;
    scratch.resize(st);
    std::vector<I::Index> first_new_id{I::Index(patches.size())};
    for(std::size_t d = 0; d + 1 < patches.size(); ++d) first_new_id.push_back(first_new_id.back() + I::Index(patches.faces[d].size()));
    std::vector<I::Domain_split> splits(patches.size());
    std::vector<SP::Curvature_histogram> histograms;
    if(out_of_order) // as the parallel stage may: the last domain first, every commit after
    {
      for(std::size_t d = patches.size(); d-- > 0;)
        splits[d] = I::automatic_split(st, s, separation, patches.labels, patches.faces[d], I::Index(d), first_new_id[d], scratch);
      for(std::size_t d = 0; d < parts.size(); ++d) I::commit_domain_split(splits[d], patches, &histograms);
    }
    else // the sequential run: each domain split and committed in turn
      for(std::size_t d = 0; d < parts.size(); ++d)
      {
        splits[d] = I::automatic_split(st, s, separation, patches.labels, patches.faces[d], I::Index(d), first_new_id[d], scratch);
        I::commit_domain_split(splits[d], patches, &histograms);
      }
    return std::make_pair(patches, histograms.size());
  };
  const auto in_order = run(false), out_of_order = run(true);
  CHECK(in_order.first.size() > parts.size()); // the domains were split
  CHECK(in_order.first.labels == out_of_order.first.labels); // the ids before any renumbering
  CHECK(in_order.first.faces == out_of_order.first.faces);
  CHECK(in_order.first.markers == out_of_order.first.markers);
  CHECK(in_order.second == out_of_order.second);
}
