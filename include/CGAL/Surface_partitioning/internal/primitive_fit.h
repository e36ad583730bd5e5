// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one primitive-fitting code of the package. Least-squares fits of primitives to the
// nodes of some faces, for the surface classification's parameters (fit_primitive_of_kind())
// and for the automatic G2 mode's questions "do the pieces of this split lie on primitives,
// much better than the whole patch?" (guard 3), "do two neighbours lie on one primitive?"
// (merge_patches_on_one_primitive) and "which faces of a neighbour lie on this patch's
// primitive?" (grow_primitives_into_misfits: distances and normals of a Fitted_primitive).
// Planes, spheres and cylinders by algebraic fits; cones,
// tori and again spheres and cylinders as surfaces of revolution: the axis is the line that
// the normal lines (the nodes' estimated normals) meet best, then the meridian profile is a
// line or a circle. All in coordinates centred and scaled by the bounding-box diagonal, so
// that residuals are relative to the size of the faces fitted.

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_PRIMITIVE_FIT_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_PRIMITIVE_FIT_H

#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>
#include <CGAL/Surface_partitioning/internal/mesh_state.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

// M += x y^T, element by element. Eigen's `M += x * y.transpose()` on fixed sizes was a call
// with a temporary per point (a fit of 8000 points of a torus: 0.66 -> 0.46 ms). The same
// products and sums, so the same results.
template <int Dim>
inline void add_outer_product(Eigen::Matrix<double, Dim, Dim>& M, const Eigen::Matrix<double, Dim, 1>& x,
                              const Eigen::Matrix<double, Dim, 1>& y)
{
  for(int j = 0; j < Dim; ++j)
    for(int i = 0; i < Dim; ++i) M(i, j) += x[i] * y[j];
}

// The RMS of `distance(i)` over the points of each group (`group[i]` is 0 or 1; empty: one
// group), the larger of the two: a union fits one primitive only if each of its parts does,
// however unequal their sizes. Infinity as soon as the result is sure to be `give_up_at` or
// more: the sums only grow, so a candidate that loses to the best fit so far is known to lose
// after a fraction of the points (the RMS passes were a third of a fit's time).
template <typename Distance>
double worst_group_rms(std::size_t n, const std::vector<unsigned char>& group, const Distance& distance,
                       double give_up_at = std::numeric_limits<double>::infinity())
{
  std::size_t count[2] = {n, 0};
  if(!group.empty())
  {
    count[1] = std::size_t(std::count_if(group.begin(), group.begin() + std::ptrdiff_t(n), [](unsigned char g) { return g != 0; }));
    count[0] = n - count[1];
  }
  auto rms = [&](const double* sum, int g) { return std::sqrt(sum[g] / double(count[g])); };
  double sum[2] = {0., 0.};
  for(std::size_t i = 0; i < n; ++i)
  {
    const int g = group.empty() ? 0 : int(group[i] != 0);
    const double d = distance(i);
    sum[g] += d * d;
    if(i % 256 == 255 && (rms(sum, g) >= give_up_at)) return std::numeric_limits<double>::infinity();
  }
  double worst = 0.;
  for(int g = 0; g < 2; ++g)
    if(count[g] > 0) worst = (std::max)(worst, rms(sum, g));
  return std::isfinite(worst) ? worst : std::numeric_limits<double>::infinity();
}

// The algebraic least-squares circle (Dim 2) or sphere (Dim 3) through points x:
// |x|^2 = 2 c . x + d, linear in (c, d), with r^2 = d + |c|^2. False without a real radius.
// By its normal equations, a (Dim + 1)-square system summed in one pass, where a Householder
// QR of the n x (Dim + 1) system was a third of a fit (8000 points: 0.43 -> 0.30 ms). The
// points are centred and scaled (fit_primitive), which keeps the system well conditioned where
// a sphere fits at all; where it does not (nearly flat points), the fit is judged by its true
// distances all the same.
template <int Dim>
bool fit_circle_or_sphere(const std::vector<Eigen::Matrix<double, Dim, 1>>& x, Eigen::Matrix<double, Dim, 1>& centre,
                          double& radius)
{
  typedef Eigen::Matrix<double, Dim + 1, 1> Row;
  Eigen::Matrix<double, Dim + 1, Dim + 1> normal_matrix = Eigen::Matrix<double, Dim + 1, Dim + 1>::Zero();
  Row right_side = Row::Zero();
  for(const Eigen::Matrix<double, Dim, 1>& p : x)
  {
    Row row;
    row << 2. * p, 1.;
    add_outer_product(normal_matrix, row, row);
    right_side += p.squaredNorm() * row;
  }
  const Row s = normal_matrix.colPivHouseholderQr().solve(right_side);
  centre = s.template head<Dim>();
  const double r2 = s[Dim] + centre.squaredNorm();
  if(!(r2 > 0. && std::isfinite(r2))) return false;
  radius = std::sqrt(r2);
  return true;
}

// A primitive fitted to points, in the coordinates centred on `origin` and scaled by
// `scale` in which it was fitted; `distance()` measures in the points' own units.
struct Fitted_primitive
{
  enum Kind { NONE, PLANE, SPHERE, CYLINDER, REVOLVED_LINE, REVOLVED_CIRCLE };
  Kind kind = NONE;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double scale = 1.;
  // plane: normal `a`; sphere: centre `c`, radius `r`; cylinder: cross-section axes `a`, `b`,
  // centre `centre2`, radius `r`; revolution: axis `a` through `c`, the profile's mean
  // `mean2`, then its line normal `normal2` or its circle `centre2`, `r`.
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero(), c = Eigen::Vector3d::Zero();
  Eigen::Vector2d centre2 = Eigen::Vector2d::Zero(), mean2 = Eigen::Vector2d::Zero(), normal2 = Eigen::Vector2d::Zero();
  double r = 0.;
  double relative_residual = std::numeric_limits<double>::infinity(); // of the fitted points, over `scale`

  // the signed distance in scaled coordinates
  double scaled_distance(const Eigen::Vector3d& q) const
  {
    switch(kind)
    {
    case PLANE: return q.dot(a);
    case SPHERE: return (q - c).norm() - r;
    case CYLINDER: return (Eigen::Vector2d(q.dot(a), q.dot(b)) - centre2).norm() - r;
    case REVOLVED_LINE:
    case REVOLVED_CIRCLE:
    {
      const Eigen::Vector2d x = profile(q) - mean2;
      return kind == REVOLVED_LINE ? x.dot(normal2) : (x - centre2).norm() - r;
    }
    default: return std::numeric_limits<double>::infinity();
    }
  }
  double distance(const Eigen::Vector3d& p) const { return std::abs(scaled_distance((p - origin) / scale)) * scale; }
  // the unit normal at (near) p, up to its sign: the gradient of the distance
  Eigen::Vector3d normal(const Eigen::Vector3d& p) const { return scaled_normal((p - origin) / scale); }
  // the same at a point q in scaled coordinates: in closed form, one evaluation where central
  // differences took six (the merge's alignment tests were a fifth of its time on the bench's
  // 20k torus); by central differences on an axis, centre or circle centre, where it has none.
  Eigen::Vector3d scaled_normal(const Eigen::Vector3d& q) const
  {
    switch(kind)
    {
    case PLANE: return a.normalized();
    case SPHERE:
    {
      const Eigen::Vector3d d = q - c;
      if(d.norm() > 0.) return d.normalized();
      break;
    }
    case CYLINDER:
    {
      const Eigen::Vector2d w = Eigen::Vector2d(q.dot(a), q.dot(b)) - centre2;
      if(w.norm() > 0.) return (w[0] * a + w[1] * b).normalized();
      break;
    }
    case REVOLVED_LINE:
    case REVOLVED_CIRCLE:
    {
      const Eigen::Vector3d d = q - c, radial = d - d.dot(a) * a;
      const double rho = radial.norm();
      if(!(rho > 0.)) break;
      Eigen::Vector2d u = normal2; // d distance / d (rho, along)
      if(kind == REVOLVED_CIRCLE)
      {
        u = Eigen::Vector2d(rho, d.dot(a)) - mean2 - centre2;
        if(!(u.norm() > 0.)) break;
      }
      return (u[0] / rho * radial + u[1] * a).normalized();
    }
    default: break;
    }
    const double eps = 1e-6;
    Eigen::Vector3d g;
    for(int k = 0; k < 3; ++k)
    {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = eps;
      g[k] = (scaled_distance(q + e) - scaled_distance(q - e)) / (2. * eps);
    }
    return g.normalized();
  }
  // The shape operator at (near) p as a 3x3 matrix in the points' units: the Hessian of the
  // signed distance, by central differences, with the sign that makes `n` its outward side.
  // Two primitives that meet with continuous curvature have equal ones on their seam.
  Eigen::Matrix3d shape_operator(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const
  {
    const Eigen::Vector3d q = (p - origin) / scale;
    const double eps = 1e-4, d0 = scaled_distance(q);
    Eigen::Matrix3d H;
    for(int i = 0; i < 3; ++i)
      for(int j = i; j < 3; ++j)
      {
        Eigen::Vector3d ei = Eigen::Vector3d::Zero(), ej = Eigen::Vector3d::Zero();
        ei[i] = eps;
        ej[j] = eps;
        H(i, j) = H(j, i) = i == j ? (scaled_distance(q + ei) - 2. * d0 + scaled_distance(q - ei)) / (eps * eps)
                                   : (scaled_distance(q + ei + ej) - scaled_distance(q + ei - ej) -
                                      scaled_distance(q - ei + ej) + scaled_distance(q - ei - ej)) / (4. * eps * eps);
      }
    const double side = normal(p).dot(n) >= 0. ? 1. : -1.;
    return side * H / scale;
  }
  // (distance from the axis of revolution, height along it)
  Eigen::Vector2d profile(const Eigen::Vector3d& q) const
  {
    const Eigen::Vector3d d = q - c;
    const double along = d.dot(a);
    return Eigen::Vector2d((d - along * a).norm(), along);
  }
  // Whether p is a cone's apex, within `tolerance` in the points' units: the one point of a
  // fitted primitive where the surface has no normal, so that the faces around it may turn
  // by any angle from one to the next.
  bool is_apex(const Eigen::Vector3d& p, double tolerance) const
  {
    if(kind != REVOLVED_LINE) return false;
    const Eigen::Vector2d x = profile((p - origin) / scale);
    // on the axis and on the profile line
    return x[0] * scale <= tolerance && std::abs((x - mean2).dot(normal2)) * scale <= tolerance;
  }
};

// A fit whose worse group misses by at most this share of the points' extent passes through
// them to their precision (coordinates of 9 digits: 1e-8; a float STL file's: 1e-7 of the
// coordinates). Two such fits are told apart by their normals (fits_better).
constexpr double exact_fit_residual = 1e-5;

// Normals known at some places (in the fit's scaled coordinates), by which fits_better tells
// two exact fits apart: the faces' own normals at their centroids, or the points' own.
struct Normal_samples
{
  std::vector<Eigen::Vector3d> at, normal;
};

// The mean of 1 - |cos| between `f`'s normals and the samples'.
inline double normal_disagreement(const Fitted_primitive& f, const Normal_samples& samples)
{
  double sum = 0.;
  for(std::size_t i = 0; i < samples.at.size(); ++i) sum += 1. - std::abs(f.scaled_normal(samples.at[i]).dot(samples.normal[i]));
  return sum / double(samples.at.size());
}

// Whether `candidate` fits the points better than `best` (both with their residuals): by a
// smaller residual, unless both pass through the points exactly; then by normals that agree
// with the samples' clearly better, by 0.01 of the mean 1 - |cos| (8 degrees everywhere), so
// that the simpler, earlier fit stays on a tie. The nodes of a CAD tessellation's cylinder lie
// on its two end circles, and so does a sphere, whose normals there are 50 degrees off: its
// pieces fitted as spheres lay across their faces and never merged back (`rand_0011` STL fine,
// a hole's wall in 13 patches). The faces' normals, not the nodes' estimated ones: on a sharp
// end of such a wall those tilt along the axis by up to 80 degrees (see fit_primitive).
inline bool fits_better(const Fitted_primitive& candidate, const Fitted_primitive& best, const Normal_samples& samples)
{
  const double clearly = 0.01;
  if(best.kind != Fitted_primitive::NONE && !samples.at.empty() && candidate.relative_residual <= exact_fit_residual &&
     best.relative_residual <= exact_fit_residual)
    return normal_disagreement(candidate, samples) < normal_disagreement(best, samples) - clearly;
  return candidate.relative_residual < best.relative_residual;
}

// Keeps `candidate` in `best` when it fits better (fits_better).
inline void keep_better_fit(Fitted_primitive& best, Fitted_primitive candidate, const std::vector<Eigen::Vector3d>& q,
                            const std::vector<unsigned char>& group, const Normal_samples& samples = {})
{
  // past the best residual the candidate loses, but for a tie between exact fits
  candidate.relative_residual =
    worst_group_rms(q.size(), group, [&](std::size_t i) { return candidate.scaled_distance(q[i]); },
                    (std::max)(best.relative_residual, exact_fit_residual));
  if(fits_better(candidate, best, samples)) best = candidate;
}

// The number of parameters by which moved_primitive() moves `f` a small step `d`: for a
// cylinder (5) its axis tilted about the cross-section axes, its centre moved across, its
// radius; for a surface of revolution its axis tilted and moved across, then its meridian's
// line (angle, offset: 6) or circle (centre, radius: 7). Planes and spheres have none (0):
// their algebraic fits are already geometric.
inline int refinable_parameters(const Fitted_primitive& f)
{
  switch(f.kind)
  {
  case Fitted_primitive::CYLINDER: return 5;
  case Fitted_primitive::REVOLVED_LINE: return 6;
  case Fitted_primitive::REVOLVED_CIRCLE: return 7;
  default: return 0;
  }
}

// (see refinable_parameters)
inline Fitted_primitive moved_primitive(const Fitted_primitive& f, const Eigen::Matrix<double, 7, 1>& d)
{
  Fitted_primitive g = f;
  auto rotate = [](const Eigen::Vector3d& x, const Eigen::Vector3d& w) {
    const double angle = w.norm();
    return angle > 0. ? Eigen::Vector3d(Eigen::AngleAxisd(angle, w / angle) * x) : x;
  };
  if(f.kind == Fitted_primitive::CYLINDER)
  {
    const Eigen::Vector3d w = d[0] * f.a + d[1] * f.b;
    g.a = rotate(f.a, w);
    g.b = rotate(f.b, w);
    g.centre2 += Eigen::Vector2d(d[2], d[3]);
    g.r += d[4];
    return g;
  }
  const Eigen::Vector3d u = f.a.unitOrthogonal(), v = f.a.cross(u);
  g.a = rotate(f.a, d[0] * u + d[1] * v).normalized();
  g.c += d[2] * u + d[3] * v;
  if(f.kind == Fitted_primitive::REVOLVED_LINE)
  {
    const double angle = std::atan2(f.normal2[1], f.normal2[0]) + d[4];
    g.normal2 = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    g.mean2 += d[5] * g.normal2;
  }
  else
  {
    g.centre2 += Eigen::Vector2d(d[4], d[5]);
    g.r += d[6];
  }
  return g;
}

// Gauss-Newton steps on the points' distances to `best` (a cylinder or a surface of
// revolution, its residual known), kept while its worse group's RMS falls by 1 %. The
// algebraic fits take the axis from the nodes' estimated normals; on a coarse mesh those are
// off by a few degrees, and so is the axis: a fillet of radius 2.5 whose nodes lie on its
// cylinder fitted a cone of radius 2.1 at 0.036 mean edge lengths. The steps use at most
// `step_points` of the points, evenly spread, with the Jacobian by forward differences; each
// step is judged on all of them. On all points and with a stored Jacobian, the steps took 40 %
// of a whole run's time (perf, `ps_occt_linkrods` medium).
// Fewer than `minimum_points_per_parameter` points per parameter are refined only into an
// exact fit (exact_fit_residual), and fewer than `minimum_points_per_parameter_if_exact` not at
// all: a union of a few strips of a coarse tessellation (13 nodes on two arcs and a flat
// between them) then fits a torus that it does not lie on, and merges (session 22: 2, 4 and 8
// points per parameter gave the STL coarse recall 0.796, 0.811 and 0.804, the random coarse
// 0.876, 0.868 and 0.861). Session 24, with exact fits told apart by the faces' normals: 2, 3
// and 4 gave the random medium recall 0.953, 0.951 and 0.948, but at 2 and 3 a B-spline fillet
// of `rand_0026` medium split in two and coarse quads lost up to 0.018 of RI. Session 25:
// refined from 2 per parameter only when the fit becomes exact, the pieces of `rand_0022`'s
// corner tori (27 faces, 18 nodes in a pair) fit one torus to 4e-8 edge lengths and merge; a
// B-spline's do not: random medium recall 0.948 -> 0.953, coarse 0.904 -> 0.908, exact counts
// on random medium 0.67 -> 0.70; `plate_holes` coarse quads lose a hole wall (0.974 -> 0.969
// on cad coarse), where a crease is off a chord kink by 8.2 degrees against 7.9 allowed.
inline void refine_steps(const std::vector<Eigen::Vector3d>& q, const std::vector<unsigned char>& group,
                         Fitted_primitive& best, std::size_t steps)
{
  typedef Eigen::Matrix<double, 7, 1> Step;
  const int k = refinable_parameters(best);
  const std::size_t step_points = 256, stride = (q.size() + step_points - 1) / step_points;
  const double eps = 1e-7;
  for(std::size_t step = 0; step < steps && best.relative_residual > 0.; ++step)
  {
    Fitted_primitive moved[7];
    for(int j = 0; j < k; ++j) moved[j] = moved_primitive(best, Step::Unit(j) * eps);
    Eigen::Matrix<double, 7, 7> JtJ = Eigen::Matrix<double, 7, 7>::Zero();
    Step Jtr = Step::Zero(), row = Step::Zero();
    for(std::size_t i = 0; i < q.size(); i += stride)
    {
      const double r = best.scaled_distance(q[i]);
      for(int j = 0; j < k; ++j) row[j] = (moved[j].scaled_distance(q[i]) - r) / eps;
      add_outer_product(JtJ, row, row);
      Jtr += r * row;
    }
    const Eigen::MatrixXd A = JtJ.topLeftCorner(k, k) + 1e-9 * JtJ.diagonal().maxCoeff() * Eigen::MatrixXd::Identity(k, k);
    const Eigen::VectorXd delta = A.ldlt().solve(-Jtr.head(k));
    if(!delta.allFinite()) return;
    Step d = Step::Zero();
    d.head(k) = delta;
    const double before = best.relative_residual;
    keep_better_fit(best, moved_primitive(best, d), q, group);
    if(!(best.relative_residual < 0.99 * before)) return;
  }
}

inline void refine_fit(const std::vector<Eigen::Vector3d>& q, const std::vector<unsigned char>& group,
                       Fitted_primitive& best, std::size_t steps)
{
  const int minimum_points_per_parameter = 4, minimum_points_per_parameter_if_exact = 2;
  const int k = refinable_parameters(best);
  if(k == 0 || !std::isfinite(best.relative_residual) || q.size() < std::size_t(minimum_points_per_parameter_if_exact * k)) return;
  if(q.size() < std::size_t(minimum_points_per_parameter * k))
  {
    // few points per parameter: the steps are kept only if they reach an exact fit
    Fitted_primitive refined = best;
    refine_steps(q, group, refined, steps);
    if(refined.relative_residual <= exact_fit_residual) best = refined;
    return;
  }
  refine_steps(q, group, best, steps);
}

// keep_better_fit for `candidate` refined by at most `refinement_steps` steps first (refine_fit),
// when it has parameters to refine and misses by less than `hopeless` times the best so far:
// a candidate that loses as fitted may win refined (from normals tilted by 2.3 degrees a
// cone's best algebraic fit is a cylinder at 0.0075 of the size; the cone refined, 2e-10).
inline void keep_better_refined_fit(Fitted_primitive& best, Fitted_primitive candidate, const std::vector<Eigen::Vector3d>& q,
                                    const std::vector<unsigned char>& group, std::size_t refinement_steps,
                                    const Normal_samples& samples)
{
  const double hopeless = 20.;
  if(refinement_steps == 0 || refinable_parameters(candidate) == 0) return keep_better_fit(best, candidate, q, group, samples);
  candidate.relative_residual = worst_group_rms(q.size(), group, [&](std::size_t i) { return candidate.scaled_distance(q[i]); },
                                                hopeless * (std::max)(best.relative_residual, exact_fit_residual));
  if(!std::isfinite(candidate.relative_residual)) return;
  refine_fit(q, group, candidate, refinement_steps);
  if(fits_better(candidate, best, samples)) best = candidate;
}

// The best surface of revolution, into `best`, whose meridian is a line (plane, cylinder,
// cone) or a circle (sphere, torus); `normals[i]` is the normal at q[i]. The axis (a, a_bar)
// in Pluecker coordinates meets the normal lines (n, m = q x n): n . a_bar + m . a = 0.
// Least squares with |a| = 1: a_bar = -C^+ B^T a, a the smallest eigenvector of the Schur
// complement A - B C^+ B^T (A = sum m m^T, B = sum m n^T, C = sum n n^T).
// `only`: NONE tries both meridians, REVOLVED_LINE or REVOLVED_CIRCLE only that one.
inline void fit_revolution(const std::vector<Eigen::Vector3d>& q, const std::vector<Eigen::Vector3d>& normals,
                           const std::vector<unsigned char>& group, Fitted_primitive& best,
                           Fitted_primitive::Kind only = Fitted_primitive::NONE, std::size_t refinement_steps = 0,
                           const Normal_samples& samples = {})
{
  if(normals.size() != q.size() || q.size() < 6) return;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero(), C = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < normals.size(); ++i)
  {
    const Eigen::Vector3d& n = normals[i];
    const Eigen::Vector3d m = q[i].cross(n);
    add_outer_product(A, m, m);
    add_outer_product(B, m, n);
    add_outer_product(C, n, n);
  }
  // C is singular on planes and cylinders (the normals span a line or a plane): pseudo-inverse
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> c_eigen(C);
  Eigen::Matrix3d C_plus = Eigen::Matrix3d::Zero();
  const double c_max = c_eigen.eigenvalues()[2];
  for(int k = 0; k < 3; ++k)
    if(c_eigen.eigenvalues()[k] > 1e-9 * c_max)
      C_plus += c_eigen.eigenvectors().col(k) * c_eigen.eigenvectors().col(k).transpose() / c_eigen.eigenvalues()[k];
  const Eigen::Matrix3d schur = A - B * C_plus * B.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> a_eigen(0.5 * (schur + schur.transpose()));
  Fitted_primitive f = best;
  f.a = a_eigen.eigenvectors().col(0).normalized();
  Eigen::Vector3d a_bar = -C_plus * B.transpose() * f.a;
  a_bar -= f.a.dot(a_bar) * f.a; // the Pluecker condition a . a_bar = 0
  f.c = f.a.cross(a_bar);        // the axis point closest to the origin
  if(!f.c.allFinite()) return;

  // the meridian profile
  const std::size_t n = q.size();
  std::vector<Eigen::Vector2d> profile(n);
  f.mean2 = Eigen::Vector2d::Zero();
  for(std::size_t i = 0; i < n; ++i)
  {
    profile[i] = f.profile(q[i]);
    f.mean2 += profile[i];
  }
  f.mean2 /= double(n);
  for(Eigen::Vector2d& x : profile) x -= f.mean2;
  // a line: the smallest eigenvector of the profile's covariance is its normal
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for(const Eigen::Vector2d& x : profile) add_outer_product(S, x, x);
  f.normal2 = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(S).eigenvectors().col(0);
  f.kind = Fitted_primitive::REVOLVED_LINE;
  if(only != Fitted_primitive::REVOLVED_CIRCLE) keep_better_refined_fit(best, f, q, group, refinement_steps, samples);
  // a circle
  if(only != Fitted_primitive::REVOLVED_LINE && fit_circle_or_sphere<2>(profile, f.centre2, f.r))
  {
    f.kind = Fitted_primitive::REVOLVED_CIRCLE;
    keep_better_refined_fit(best, f, q, group, refinement_steps, samples);
  }
}

// Which primitives a residual tries.
enum class Primitive_family
{
  PLANE_SPHERE_CYLINDER, // guard 3
  ALSO_REVOLUTION        // the merge: cones and tori too
};

// The points centred on their mean and scaled by their bounding-box diagonal, in which the
// algebraic fits below are well conditioned; `frame` receives the origin and the scale (0 for
// fewer than 6 points or coincident ones: nothing to fit).
inline std::vector<Eigen::Vector3d> scaled_points(const std::vector<Eigen::Vector3d>& points, Fitted_primitive& frame)
{
  const std::size_t n = points.size();
  frame.relative_residual = 0.;
  frame.scale = 0.;
  if(n < 6) return {};
  Bounding_box box;
  for(const Eigen::Vector3d& p : points) { box.add({{p[0], p[1], p[2]}}); frame.origin += p; }
  frame.origin /= double(n);
  frame.scale = box.diagonal();
  if(!(frame.scale > 0.)) { frame.scale = 0.; return {}; }
  frame.relative_residual = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> q(n);
  for(std::size_t i = 0; i < n; ++i) q[i] = (points[i] - frame.origin) / frame.scale;
  return q;
}

// plane: the smallest eigenvector of the covariance is its normal
inline void fit_plane(const std::vector<Eigen::Vector3d>& q, const std::vector<unsigned char>& group, Fitted_primitive& best,
                      const Normal_samples& samples = {})
{
  Fitted_primitive f = best;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& p : q) add_outer_product(C, p, p);
  f.kind = Fitted_primitive::PLANE;
  f.a = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvectors().col(0);
  keep_better_fit(best, f, q, group, samples);
}

inline void fit_sphere(const std::vector<Eigen::Vector3d>& q, const std::vector<unsigned char>& group, Fitted_primitive& best,
                       const Normal_samples& samples = {})
{
  Fitted_primitive f = best;
  f.kind = Fitted_primitive::SPHERE;
  if(fit_circle_or_sphere<3>(q, f.c, f.r)) keep_better_fit(best, f, q, group, samples);
}

// cylinder: the axis is the direction least present in `axis_normals`; a circle fit across it
inline void fit_cylinder(const std::vector<Eigen::Vector3d>& q, const std::vector<Eigen::Vector3d>& axis_normals,
                         const std::vector<unsigned char>& group, Fitted_primitive& best, std::size_t refinement_steps = 0,
                         const Normal_samples& samples = {})
{
  if(axis_normals.size() < 3) return;
  Fitted_primitive f = best;
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& m : axis_normals) add_outer_product(N, m, m);
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(N).eigenvectors().col(0);
  f.kind = Fitted_primitive::CYLINDER;
  f.a = axis.unitOrthogonal();
  f.b = axis.cross(f.a);
  std::vector<Eigen::Vector2d> across(q.size());
  for(std::size_t i = 0; i < q.size(); ++i) across[i] = Eigen::Vector2d(q[i].dot(f.a), q[i].dot(f.b));
  if(fit_circle_or_sphere<2>(across, f.centre2, f.r)) keep_better_refined_fit(best, f, q, group, refinement_steps, samples);
}

// The best primitive of `family` for `points`, judged by the RMS distance of its
// worse-fitting group (see worst_group_rms) over the points' bounding-box diagonal (the
// result's `scale`; kind NONE and residual 0 for fewer than 6 points). `normals` give the
// cylinder's axis, the direction they are all perpendicular to; for the revolution fit they
// must be the points'. Cylinders, cones and tori are refined by at most `refinement_steps`
// Gauss-Newton steps each (refine_fit) before they are compared. Exact fits are told apart
// by the faces' normals at their centroids when given (`face_normals`, `face_centroids`),
// else by `normals` when they are the points' (fits_better). When the best fit so far is
// exact, a cylinder whose axis comes from the faces' normals is tried too: where a tessellated
// cylinder's nodes are all on its two end circles, the estimated normals of the nodes on a
// sharp end tilt along the axis (the quadric cannot tell its slope there), and the axis they
// give misses by 0.02 of the size; the slivers' own normals are all square to the axis. Only
// then: on gmsh's coarse meshes the faces' axis, chosen by residual alone, let unions of
// fillet pieces merge (random coarse recall 0.903 -> 0.897, STL coarse RI 0.984 -> 0.982).
inline Fitted_primitive fit_primitive(const std::vector<Eigen::Vector3d>& points,
                                      const std::vector<Eigen::Vector3d>& normals, Primitive_family family,
                                      const std::vector<unsigned char>& group = {}, std::size_t refinement_steps = 0,
                                      const std::vector<Eigen::Vector3d>& face_normals = {},
                                      const std::vector<Eigen::Vector3d>& face_centroids = {})
{
  Fitted_primitive best;
  const std::vector<Eigen::Vector3d> q = scaled_points(points, best);
  if(q.empty()) return best;
  Normal_samples samples;
  if(!face_centroids.empty() && face_centroids.size() == face_normals.size())
  {
    samples.normal = face_normals;
    for(const Eigen::Vector3d& c : face_centroids) samples.at.push_back((c - best.origin) / best.scale);
  }
  else if(normals.size() == q.size())
  {
    samples.at = q;
    samples.normal = normals;
  }
  fit_plane(q, group, best, samples);
  fit_sphere(q, group, best, samples);
  fit_cylinder(q, normals, group, best, refinement_steps, samples);
  if(best.relative_residual <= exact_fit_residual) fit_cylinder(q, face_normals, group, best, refinement_steps, samples);
  if(family == Primitive_family::ALSO_REVOLUTION)
    fit_revolution(q, normals, group, best, Fitted_primitive::NONE, refinement_steps, samples);
  if(!std::isfinite(best.relative_residual)) best.kind = Fitted_primitive::NONE;
  return best;
}

// The least-squares primitive of one `kind` for `points` (the surface classification: the
// feature map has chosen the kind), with `normals` the points' own; kind NONE when it cannot
// be fitted.
inline Fitted_primitive fit_primitive_of_kind(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<Eigen::Vector3d>& normals, Fitted_primitive::Kind kind,
                                              std::size_t refinement_steps = 0)
{
  Fitted_primitive best;
  const std::vector<Eigen::Vector3d> q = scaled_points(points, best);
  if(q.empty()) return best;
  const std::vector<unsigned char> one_group;
  switch(kind)
  {
    case Fitted_primitive::PLANE: fit_plane(q, one_group, best); break;
    case Fitted_primitive::SPHERE: fit_sphere(q, one_group, best); break;
    case Fitted_primitive::CYLINDER: fit_cylinder(q, normals, one_group, best, refinement_steps); break;
    case Fitted_primitive::REVOLVED_LINE:
    case Fitted_primitive::REVOLVED_CIRCLE: fit_revolution(q, normals, one_group, best, kind, refinement_steps); break;
    case Fitted_primitive::NONE: break;
  }
  if(!std::isfinite(best.relative_residual)) best.kind = Fitted_primitive::NONE;
  return best;
}

// The relative residual (see fit_primitive) of a plane, sphere or cylinder through some faces
// of the arrays (guard 3): their nodes, and their (non-degenerate) face normals; at most
// `maximum_faces` faces, evenly spread, take part (all of them with 0).
template <typename Faces>
double faces_primitive_residual(const Face_graph_arrays& a, const std::vector<Vec3>& face_normals, const Faces& faces,
                                std::vector<char>& node_seen, std::size_t maximum_faces = 0)
{
  const std::size_t stride =
    maximum_faces > 0 && faces.size() > maximum_faces ? (faces.size() + maximum_faces - 1) / maximum_faces : 1;
  std::vector<Eigen::Vector3d> points, normals;
  points.reserve(faces.size() / stride + 4);
  normals.reserve(faces.size() / stride + 1);
  for(std::size_t k = 0; k < faces.size(); k += stride)
  {
    const Index f = faces[k];
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index v = a.corner_vertex[c];
      if(node_seen[v]) continue;
      node_seen[v] = 1;
      const Vec3 p = a.point(v);
      points.emplace_back(p[0], p[1], p[2]);
    }
    const Vec3& m = face_normals[f];
    if(!is_degenerate(m)) normals.emplace_back(m[0], m[1], m[2]);
  }
  for(std::size_t k = 0; k < faces.size(); k += stride)
    for(std::size_t c = a.face_start[faces[k]]; c < a.face_start[faces[k] + 1]; ++c) node_seen[a.corner_vertex[c]] = 0;
  return fit_primitive(points, normals, Primitive_family::PLANE_SPHERE_CYLINDER).relative_residual;
}

// The largest distance of the nodes of face f to `primitive`.
inline double face_distance_to_primitive(const Face_graph_arrays& a, Index f, const Fitted_primitive& primitive)
{
  double d = 0.;
  for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
  {
    const Vec3 p = a.point(a.corner_vertex[c]);
    d = (std::max)(d, primitive.distance(Eigen::Vector3d(p[0], p[1], p[2])));
  }
  return d;
}

// The primitive of some faces (see fit_patches_primitive), in the faces' edge lengths.
struct Patch_fit
{
  Fitted_primitive primitive;
  double mean_edge_length = 0.;
  double residual_per_edge = 0.; // the worse part's RMS distance over the mean edge length
  std::size_t points = 0;        // the nodes fitted
};

// The nodes of `first` and `second` with valid records (`group` 0 and 1), their records'
// normals, and the faces' mean edge length (0 without edges); of more than `maximum_faces`
// faces of a part every k-th is taken.
inline double gather_patch_nodes(const Mesh_state& st, const std::vector<Index>& first, const std::vector<Index>& second,
                                 std::vector<char>& node_seen, std::size_t maximum_faces,
                                 std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& normals,
                                 std::vector<unsigned char>& group, std::vector<Eigen::Vector3d>* face_normals = nullptr,
                                 std::vector<Eigen::Vector3d>* face_centroids = nullptr)
{
  const Face_graph_arrays& a = st.arrays;
  double edge_length = 0.;
  std::size_t edges = 0;
  auto sampled = [&](const std::vector<Index>& faces, auto&& visit) {
    const std::size_t stride = faces.size() > maximum_faces ? (faces.size() + maximum_faces - 1) / maximum_faces : 1;
    for(std::size_t k = 0; k < faces.size(); k += stride) visit(faces[k]);
  };
  for(unsigned char part = 0; part < 2; ++part)
    sampled(part == 0 ? first : second, [&](Index f) {
      if(face_normals && !is_degenerate(st.normals[f]))
      {
        const Vec3 m = normalized(st.normals[f]);
        face_normals->emplace_back(m[0], m[1], m[2]);
        if(face_centroids)
        {
          Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
          for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
          {
            const Vec3 p = a.point(a.corner_vertex[c]);
            centroid += Eigen::Vector3d(p[0], p[1], p[2]);
          }
          face_centroids->push_back(centroid / double(a.face_start[f + 1] - a.face_start[f]));
        }
      }
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
      {
        const Index v = a.corner_vertex[c];
        edge_length += norm(sub(a.point(a.corner_vertex[next_corner(a, f, c)]), a.point(v)));
        ++edges;
        if(node_seen[v]) continue;
        node_seen[v] = 1;
        const Curvature_record& r = st.corner(c);
        if(!r.valid) continue;
        const Vec3 p = a.point(v), n = r.normal();
        points.emplace_back(p[0], p[1], p[2]);
        normals.emplace_back(n[0], n[1], n[2]);
        group.push_back(part);
      }
    });
  for(const std::vector<Index>* faces : {&first, &second})
    sampled(*faces, [&](Index f) {
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c) node_seen[a.corner_vertex[c]] = 0;
    });
  return edges > 0 ? edge_length / double(edges) : 0.;
}

// The best primitive of the union of `first` and `second` (faces in increasing order; the
// second may be empty), judged by its worse-fitting part, with residuals in units of the
// faces' mean edge length: a union that needs a bend between two surfaces misses one of them
// by a fraction of an element, one surface fits both far better. The lines that meet the axis
// of revolution are the nodes' estimated normals (the records' quadric normals, exact up to
// O(h^2), where a face normal is off by O(h)). Of more than `maximum_faces` faces of a part
// every k-th is taken.
inline Patch_fit fit_patches_primitive(const Mesh_state& st, const std::vector<Index>& first,
                                       const std::vector<Index>& second, std::vector<char>& node_seen,
                                       std::size_t maximum_faces, std::size_t refinement_steps = 0)
{
  std::vector<Eigen::Vector3d> points, normals, face_normals, face_centroids;
  std::vector<unsigned char> group;
  Patch_fit fit;
  const double edge_length =
    gather_patch_nodes(st, first, second, node_seen, maximum_faces, points, normals, group, &face_normals, &face_centroids);
  if(points.size() < 6 || !(edge_length > 0.)) return fit;
  fit.mean_edge_length = edge_length;
  fit.points = points.size();
  fit.primitive =
    fit_primitive(points, normals, Primitive_family::ALSO_REVOLUTION, group, refinement_steps, face_normals, face_centroids);
  fit.residual_per_edge = fit.primitive.relative_residual * fit.primitive.scale / fit.mean_edge_length;
  return fit;
}

// The distinct nodes of `faces` against the plane through them (PCA's): how many, whether they
// lie on it within `relative_tolerance` of the faces' mean edge length (3 nodes always do),
// and its unit normal.
struct Nodes_on_plane
{
  std::size_t nodes = 0;
  bool on_plane = false;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

inline Nodes_on_plane nodes_on_one_plane(const Face_graph_arrays& a, const std::vector<Index>& faces,
                                         double relative_tolerance)
{
  Nodes_on_plane out;
  std::vector<Index> nodes;
  double edges = 0., length = 0.;
  for(Index f : faces)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      nodes.push_back(a.corner_vertex[c]);
      length += norm(sub(a.point(a.corner_vertex[next_corner(a, f, c)]), a.point(a.corner_vertex[c])));
      edges += 1.;
    }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  out.nodes = nodes.size();
  if(nodes.size() < 3 || !(length > 0.)) return out;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(Index v : nodes)
  {
    const Vec3 p = a.point(v);
    mean += Eigen::Vector3d(p[0], p[1], p[2]);
  }
  mean /= double(nodes.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for(Index v : nodes)
  {
    const Vec3 p = a.point(v);
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - mean;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  out.normal = solver.eigenvectors().col(0); // of the smallest eigenvalue
  double farthest = 0.;
  for(Index v : nodes)
  {
    const Vec3 p = a.point(v);
    farthest = (std::max)(farthest, std::abs((Eigen::Vector3d(p[0], p[1], p[2]) - mean).dot(out.normal)));
  }
  out.on_plane = farthest <= relative_tolerance * length / edges;
  return out;
}

// The largest angle between the normals of `primitive` at two nodes of face f (its first 8),
// in radians.
inline double normal_turn_across_face(const Face_graph_arrays& a, Index f, const Fitted_primitive& primitive)
{
  std::array<Eigen::Vector3d, 8> normals;
  const std::size_t n = (std::min)(normals.size(), std::size_t(a.face_start[f + 1] - a.face_start[f]));
  for(std::size_t k = 0; k < n; ++k)
  {
    const Vec3 p = a.point(a.corner_vertex[a.face_start[f] + k]);
    normals[k] = primitive.normal(Eigen::Vector3d(p[0], p[1], p[2]));
  }
  double smallest_cosine = 1.;
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = i + 1; j < n; ++j) smallest_cosine = (std::min)(smallest_cosine, normals[i].dot(normals[j]));
  return std::acos(std::clamp(smallest_cosine, -1., 1.));
}

// Whether `fit` passes within `exact_residual` mean edge lengths from at least 4 nodes per
// parameter of its primitive (3 for a plane, 4 for a sphere, else refinable_parameters):
// fewer fit some primitive exactly whatever surface they lie on.
inline bool fits_exactly_from_enough_nodes(const Patch_fit& fit, double exact_residual)
{
  if(fit.primitive.kind == Fitted_primitive::NONE || !(fit.residual_per_edge <= exact_residual)) return false;
  const int parameters = fit.primitive.kind == Fitted_primitive::PLANE    ? 3
                         : fit.primitive.kind == Fitted_primitive::SPHERE ? 4
                                                                          : refinable_parameters(fit.primitive);
  return fit.points >= std::size_t(4 * parameters);
}

// How faces lie against a primitive, by area: in all, on the side of its normal, and along
// it (the face's normal within an angle of the primitive's normal at its centroid) on either
// side. Nodes alone cannot tell a disk whose nodes are all on its rim from a cap of a sphere
// through the rim; the disk lies across it. Shares, not the worst face: a sliver's normal is
// off by up to its curvature times its length over its width (64 degrees on a jittered torus
// of 24 x 24 cells).
struct Primitive_alignment
{
  double total = 0., on_positive_side = 0., along[2] = {0., 0.}; // along[0]: +normal, along[1]: -normal

  // +1 when at least half of the area is on the side of the primitive's normal, else -1
  int side() const { return total - on_positive_side <= 0.5 * total ? 1 : -1; }
  // the share of the area that is not along the primitive on `side`
  double share_across(int side) const { return total > 0. ? (total - along[side > 0 ? 0 : 1]) / total : 0.; }
};

// The alignment of `faces` (every k-th of more than `maximum_faces`) with `primitive`, along
// within the angle of cosine `minimum_cosine`. With `exact_fit` (the faces' nodes lie on the
// primitive exactly, see fits_exactly_from_enough_nodes), a face may lean further by half the
// largest angle between the primitive's normals at its nodes, at most by half that angle: a
// chord face leans from the normal at its centroid by up to about half the turn of the
// normal across it, and a fillet of small radius meshed with few wide faces leans by more
// than the angle (`rand_0007` medium, radius 0.52: a quarter of its area 20.0-20.3 degrees off).
// Not without an exact fit: the faces of a tessellation's plane and of its fillets' first rows
// lie loosely on one torus or sphere, and a wider angle joins them.
inline Primitive_alignment alignment_with_primitive(const Mesh_state& st, const std::vector<Index>& faces,
                                                    const Fitted_primitive& primitive, double minimum_cosine,
                                                    std::size_t maximum_faces, bool exact_fit = false)
{
  const Face_graph_arrays& a = st.arrays;
  // the widened angle stays within 90 degrees, so that no face is along on both sides
  const double right_angle = std::acos(0.), angle = std::acos(std::clamp(minimum_cosine, -1., 1.)),
               widest_cosine = std::cos((std::min)(1.5 * angle, right_angle));
  const std::size_t stride = faces.size() > maximum_faces ? (faces.size() + maximum_faces - 1) / maximum_faces : 1;
  Primitive_alignment out;
  for(std::size_t k = 0; k < faces.size(); k += stride)
  {
    const Index f = faces[k];
    const Vec3& m = st.normals[f];
    if(is_degenerate(m)) continue;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Vec3 p = a.point(a.corner_vertex[c]);
      centroid += Eigen::Vector3d(p[0], p[1], p[2]);
    }
    centroid /= double(a.face_start[f + 1] - a.face_start[f]);
    const Vec3 n = normalized(m);
    const double cosine = primitive.normal(centroid).dot(Eigen::Vector3d(n[0], n[1], n[2]));
    const double area = st.areas[f];
    out.total += area;
    if(cosine >= 0.) out.on_positive_side += area;
    double face_minimum_cosine = minimum_cosine;
    if(exact_fit && std::abs(cosine) < minimum_cosine && std::abs(cosine) >= widest_cosine) // the turn only when it counts
      face_minimum_cosine =
        std::cos((std::min)(angle + (std::min)(0.5 * angle, 0.5 * normal_turn_across_face(a, f, primitive)), right_angle));
    if(cosine >= face_minimum_cosine) out.along[0] += area;
    if(-cosine >= face_minimum_cosine) out.along[1] += area;
  }
  return out;
}

// The RMS distance to `primitive` of the nodes of `faces` with valid records (every k-th face
// of more than `maximum_faces`); infinity without such a node.
inline double nodes_rms_to_primitive(const Mesh_state& st, const std::vector<Index>& faces,
                                     const Fitted_primitive& primitive, std::vector<char>& node_seen,
                                     std::size_t maximum_faces)
{
  const Face_graph_arrays& a = st.arrays;
  const std::size_t stride = faces.size() > maximum_faces ? (faces.size() + maximum_faces - 1) / maximum_faces : 1;
  double sum = 0.;
  std::size_t n = 0;
  for(std::size_t k = 0; k < faces.size(); k += stride)
    for(std::size_t c = a.face_start[faces[k]]; c < a.face_start[faces[k] + 1]; ++c)
    {
      const Index v = a.corner_vertex[c];
      if(node_seen[v] || !st.corner(c).valid) continue;
      node_seen[v] = 1;
      const Vec3 p = a.point(v);
      const double d = primitive.distance(Eigen::Vector3d(p[0], p[1], p[2]));
      sum += d * d;
      ++n;
    }
  for(std::size_t k = 0; k < faces.size(); k += stride)
    for(std::size_t c = a.face_start[faces[k]]; c < a.face_start[faces[k] + 1]; ++c) node_seen[a.corner_vertex[c]] = 0;
  return n > 0 ? std::sqrt(sum / double(n)) : std::numeric_limits<double>::infinity();
}

// The merge's measure: the residual per edge length of the union's primitive (see
// fit_patches_primitive), or infinity when the union has too few nodes to fit one (a residual
// of 0 there merged the two-triangle planes of a CAD tessellation into their neighbours) or
// more than a tenth of a part's area lies across it, on the side of the first part's majority
// (Primitive_alignment; `side` receives that side; the faces lean further when the union fits
// within `exact_residual` from enough nodes, see alignment_with_primitive). Shares of 0 to 0.3
// scored within 0.001 on ../shared/data. `fitted` receives the union's fit.
inline double union_primitive_residual_per_edge(const Mesh_state& st, const std::vector<Index>& first,
                                                const std::vector<Index>& second, std::vector<char>& node_seen,
                                                std::size_t maximum_faces, double minimum_cosine,
                                                Fitted_primitive* primitive = nullptr, int* side = nullptr,
                                                std::size_t refinement_steps = 0, double exact_residual = -1.,
                                                Patch_fit* fitted = nullptr)
{
  const Patch_fit fit = fit_patches_primitive(st, first, second, node_seen, maximum_faces, refinement_steps);
  if(fitted) *fitted = fit;
  if(!(fit.mean_edge_length > 0.)) return std::numeric_limits<double>::infinity();
  const bool exact = fits_exactly_from_enough_nodes(fit, exact_residual);
  const Primitive_alignment of_first = alignment_with_primitive(st, first, fit.primitive, minimum_cosine, maximum_faces, exact);
  const int on_side = of_first.side();
  if(of_first.share_across(on_side) > 0.1 ||
     alignment_with_primitive(st, second, fit.primitive, minimum_cosine, maximum_faces, exact).share_across(on_side) > 0.1)
    return std::numeric_limits<double>::infinity();
  if(primitive) *primitive = fit.primitive;
  if(side) *side = on_side;
  return fit.residual_per_edge;
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_PRIMITIVE_FIT_H
