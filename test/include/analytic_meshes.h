// Analytic test meshes, generated in code so that no data download is needed.
// Every node lies exactly on the analytic surface (as FE nodes do); "irregular" meshes jitter
// the parameters of the nodes and flip diagonals at random, giving valences 4 to 8.

#ifndef SP_TEST_ANALYTIC_MESHES_H
#define SP_TEST_ANALYTIC_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <vector>

namespace sp_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;

struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
};

inline Mesh to_mesh(const Soup& s)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> vs;
  for(const Point& p : s.points) vs.push_back(m.add_vertex(p));
  for(const auto& f : s.faces)
  {
    std::vector<Mesh::Vertex_index> fv;
    for(std::size_t i : f) fv.push_back(vs[i]);
    m.add_face(fv);
  }
  return m;
}

// A (nu x nv)-cell grid over [0,1]^2 mapped by `surface`; periodic in u and/or v.
// `jitter` moves interior parameters by up to jitter * cell size; `flip_seed` != 0 picks
// the diagonal of each cell at random. `quads` keeps cells as quads.
inline Soup grid_soup(int nu, int nv, bool periodic_u, bool periodic_v,
                      const std::function<Point(double, double)>& surface, double jitter = 0.,
                      unsigned flip_seed = 0, bool quads = false)
{
  std::mt19937 rng(flip_seed ? flip_seed : 12345u);
  std::uniform_real_distribution<double> U(-1., 1.);
  const int cu = periodic_u ? nu : nu + 1, cv = periodic_v ? nv : nv + 1;
  Soup s;
  for(int j = 0; j < cv; ++j)
    for(int i = 0; i < cu; ++i)
    {
      double u = double(i) / nu, v = double(j) / nv;
      const bool border = (!periodic_u && (i == 0 || i == nu)) || (!periodic_v && (j == 0 || j == nv));
      if(jitter > 0. && !border)
      {
        u += jitter * U(rng) / nu;
        v += jitter * U(rng) / nv;
      }
      s.points.push_back(surface(u, v));
    }
  auto id = [&](int i, int j) { return std::size_t((j % cv) * cu + (i % cu)); };
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      const std::size_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if(quads) { s.faces.push_back({a, b, c, d}); continue; }
      const bool flip = flip_seed ? (rng() & 1u) : false;
      if(!flip) { s.faces.push_back({a, b, c}); s.faces.push_back({a, c, d}); }
      else      { s.faces.push_back({a, b, d}); s.faces.push_back({b, c, d}); }
    }
  return s;
}

// Icosphere of radius r: `levels` midpoint subdivisions of an icosahedron, projected;
// `jitter` moves every vertex tangentially by up to jitter * edge length before projection.
inline Soup icosphere_soup(double r, int levels, double jitter = 0., unsigned seed = 7u)
{
  const double t = (1. + std::sqrt(5.)) / 2.;
  std::vector<std::array<double, 3>> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                               {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                               {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                               {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto unit = [](std::array<double, 3> a) {
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return std::array<double, 3>{a[0] / n, a[1] / n, a[2] / n};
  };
  for(auto& q : p) q = unit(q);
  for(int l = 0; l < levels; ++l)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto m = [&](std::size_t a, std::size_t b) {
      auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      p.push_back(unit({p[a][0] + p[b][0], p[a][1] + p[b][1], p[a][2] + p[b][2]}));
      mid[key] = p.size() - 1;
      return p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for(auto& tr : f)
    {
      const std::size_t a = m(tr[0], tr[1]), b = m(tr[1], tr[2]), c = m(tr[2], tr[0]);
      g.push_back({tr[0], a, c}); g.push_back({tr[1], b, a}); g.push_back({tr[2], c, b}); g.push_back({a, b, c});
    }
    f.swap(g);
  }
  if(jitter > 0.)
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-1., 1.);
    const double h = 1.1 / std::pow(2., levels); // about the edge length on the unit sphere
    for(auto& q : p) q = unit({q[0] + jitter * h * U(rng), q[1] + jitter * h * U(rng), q[2] + jitter * h * U(rng)});
  }
  Soup s;
  for(auto& q : p) s.points.emplace_back(r * q[0], r * q[1], r * q[2]);
  for(auto& tr : f) s.faces.push_back({tr[0], tr[1], tr[2]});
  return s;
}

// Open cylinder of radius r and height h around z; outward normals.
inline Soup cylinder_soup(double r, double h, int nu, int nv, double jitter = 0., unsigned seed = 0)
{
  return grid_soup(nu, nv, true, false, [r, h](double u, double v) {
    const double a = 2. * CGAL_PI * u;
    return Point(r * std::cos(a), r * std::sin(a), h * (v - 0.5));
  }, jitter, seed);
}

// Torus of major radius R and minor radius r around z; outward normals.
inline Soup torus_soup(double R, double r, int nu, int nv, double jitter = 0., unsigned seed = 0, bool quads = false)
{
  return grid_soup(nu, nv, true, true, [R, r](double u, double v) {
    const double a = 2. * CGAL_PI * u, b = 2. * CGAL_PI * v;
    return Point((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
  }, jitter, seed, quads);
}

// z = (x^2 - y^2) / 2 over [-s, s]^2, normals up.
inline Soup saddle_soup(double s, int n, double jitter = 0., unsigned seed = 0)
{
  return grid_soup(n, n, false, false, [s](double u, double v) {
    const double x = s * (2. * u - 1.), y = s * (2. * v - 1.);
    return Point(x, y, 0.5 * (x * x - y * y));
  }, jitter, seed);
}

// z = 0 over [0, s]^2, normals up.
inline Soup plane_soup(double s, int n, double jitter = 0., unsigned seed = 0)
{
  return grid_soup(n, n, false, false, [s](double u, double v) { return Point(s * u, s * v, 0.); }, jitter, seed);
}

// Analytic curvatures (convex-positive with respect to the outward normal).
struct Exact_curvature { double k1, k2; };

inline Exact_curvature torus_curvature(double R, double r, const Point& p)
{
  const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
  const double cosv = (rho - R) / r;
  const double k_axis = cosv / (R + r * cosv);
  return {1. / r, k_axis}; // 1/r >= cos v / (R + r cos v) always
}

inline Exact_curvature saddle_curvature(const Point& p)
{
  const double x = p.x(), y = p.y(), W = std::sqrt(1. + x * x + y * y);
  const double K = -1. / (W * W * W * W), H = (x * x - y * y) / (2. * W * W * W);
  const double d = std::sqrt((std::max)(H * H - K, 0.));
  return {H + d, H - d};
}

// Ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1.
inline Exact_curvature ellipsoid_curvature(double a, double b, double c, const Point& p)
{
  const double x = p.x(), y = p.y(), z = p.z();
  const double h = std::sqrt(x * x / (a * a * a * a) + y * y / (b * b * b * b) + z * z / (c * c * c * c));
  const double abc2 = a * a * b * b * c * c;
  const double K = 1. / (abc2 * h * h * h * h);
  const double H = (a * a + b * b + c * c - (x * x + y * y + z * z)) / (2. * abc2 * h * h * h);
  const double d = std::sqrt((std::max)(H * H - K, 0.));
  return {H + d, H - d};
}

inline Soup ellipsoid_soup(double a, double b, double c, int levels, double jitter = 0.)
{
  Soup s = icosphere_soup(1., levels, jitter);
  for(Point& p : s.points) p = Point(a * p.x(), b * p.y(), c * p.z());
  return s;
}


// A 2D profile made of pieces, each sampled at its own count; consecutive pieces share their
// junction point, so the mesh conforms to the G2 boundaries.
struct Profile
{
  std::vector<std::array<double, 2>> points; // (a, b): (x, y) for extrusion, (r, z) for revolution
  void add_line(double a0, double b0, double a1, double b1, int n)
  {
    for(int i = points.empty() ? 0 : 1; i <= n; ++i)
      points.push_back({a0 + (a1 - a0) * i / n, b0 + (b1 - b0) * i / n});
  }
  // arc of centre (ca, cb) and radius r from angle t0 to t1 (radians)
  void add_arc(double ca, double cb, double r, double t0, double t1, int n)
  {
    for(int i = points.empty() ? 0 : 1; i <= n; ++i)
    {
      const double t = t0 + (t1 - t0) * i / n;
      points.push_back({ca + r * std::cos(t), cb + r * std::sin(t)});
    }
  }
};

// The profile (x, y) extruded along z over [0, length] with `rows` cells; open surface.
inline Soup extrusion_soup(const Profile& profile, double length, int rows)
{
  Soup s;
  const int n = int(profile.points.size());
  for(int j = 0; j <= rows; ++j)
    for(const auto& p : profile.points) s.points.emplace_back(p[0], p[1], length * j / rows);
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i + 1 < n; ++i)
    {
      const std::size_t a = std::size_t(j * n + i), b = a + 1, c = a + 1 + std::size_t(n), d = a + std::size_t(n);
      if((i + j) % 2) { s.faces.push_back({a, b, c}); s.faces.push_back({a, c, d}); }
      else { s.faces.push_back({a, b, d}); s.faces.push_back({b, c, d}); }
    }
  return s;
}

// The profile (r, z) revolved around z with `sectors` cells; a profile point with r = 0 is a
// pole (a fan). The profile runs from bottom to top so that normals point outward.
inline Soup revolution_soup(const Profile& profile, int sectors)
{
  Soup s;
  std::vector<std::vector<std::size_t>> ring;
  for(const auto& p : profile.points)
  {
    std::vector<std::size_t> r;
    if(p[0] <= 1e-12) { s.points.emplace_back(0., 0., p[1]); r.assign(std::size_t(sectors), s.points.size() - 1); }
    else
      for(int k = 0; k < sectors; ++k)
      {
        const double t = 2. * CGAL_PI * k / sectors;
        s.points.emplace_back(p[0] * std::cos(t), p[0] * std::sin(t), p[1]);
        r.push_back(s.points.size() - 1);
      }
    ring.push_back(r);
  }
  for(std::size_t j = 0; j + 1 < ring.size(); ++j)
    for(int k = 0; k < sectors; ++k)
    {
      const std::size_t k1 = std::size_t((k + 1) % sectors);
      const std::size_t a = ring[j][std::size_t(k)], b = ring[j][k1], c = ring[j + 1][k1], d = ring[j + 1][std::size_t(k)];
      if(a == b) s.faces.push_back({a, c, d});
      else if(c == d) s.faces.push_back({a, b, c});
      else { s.faces.push_back({a, b, c}); s.faces.push_back({a, c, d}); }
    }
  return s;
}

// A tube of radius rho around a centreline in the xy-plane: a straight leg along +y from
// (0, -leg) to (0, 0), a bend of radius R turning to +x, and a straight leg; open ends.
// Pieces are sampled with n_leg, n_bend and n_leg rows; `around` cells around the tube.
inline Soup pipe_elbow_soup(double R, double rho, double leg, int n_leg, int n_bend, int around)
{
  struct Frame { std::array<double, 3> c, n, b; };
  std::vector<Frame> frames;
  for(int i = 0; i <= n_leg; ++i) frames.push_back({{0., -leg + leg * i / n_leg, 0.}, {1., 0., 0.}, {0., 0., 1.}});
  for(int i = 1; i <= n_bend; ++i)
  {
    const double t = 0.5 * CGAL_PI * i / n_bend; // centre of the bend at (R, 0)
    frames.push_back({{R - R * std::cos(t), R * std::sin(t), 0.}, {std::cos(t), -std::sin(t), 0.}, {0., 0., 1.}});
  }
  for(int i = 1; i <= n_leg; ++i) frames.push_back({{R + leg * i / n_leg, R, 0.}, {0., -1., 0.}, {0., 0., 1.}});
  Soup s;
  for(const Frame& f : frames)
    for(int k = 0; k < around; ++k)
    {
      const double t = 2. * CGAL_PI * k / around;
      s.points.emplace_back(f.c[0] + rho * (std::cos(t) * f.n[0] + std::sin(t) * f.b[0]),
                            f.c[1] + rho * (std::cos(t) * f.n[1] + std::sin(t) * f.b[1]),
                            f.c[2] + rho * (std::cos(t) * f.n[2] + std::sin(t) * f.b[2]));
    }
  for(std::size_t j = 0; j + 1 < frames.size(); ++j)
    for(int k = 0; k < around; ++k)
    {
      const std::size_t a = j * std::size_t(around) + std::size_t(k), b = j * std::size_t(around) + std::size_t((k + 1) % around);
      const std::size_t c = b + std::size_t(around), d = a + std::size_t(around);
      s.faces.push_back({a, c, b});
      s.faces.push_back({a, d, c});
    }
  return s;
}

} // namespace sp_test

#endif // SP_TEST_ANALYTIC_MESHES_H
