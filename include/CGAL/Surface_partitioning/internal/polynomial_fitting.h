// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Our nodal curvature fit (paper section 2.2.1, reconstruction of its reference [7] in
// the manual, section 2 "Nodal curvatures"): a PCA-oriented height function w = f(u, v) through the vertex, fitted by
// linear least squares, and the curvature of its graph at the origin.
//   degree 2 (the paper's quadric): w = a u^2 + b uv + c v^2 + d u + e v
//   degree 4 (our "quartic"):      all monomials of degree 1 to 4
// The linear terms are required: the PCA normal is tilted on irregular meshes.
// There is no constant term: FE nodes lie on the true surface, so the graph passes through
// the vertex (manual, section 2 "Measured: no constant term": measured 5-30% lower RMS error without it; see the tests).
// Coordinates are scaled by their RMS radius (preconditioning), and the normal equations are
// solved with a fixed-size Eigen Cholesky (LDLT when a pivot is small), which measured about
// 3x faster than a QR of the design matrix at equal accuracy on the analytic meshes.

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_POLYNOMIAL_FITTING_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_POLYNOMIAL_FITTING_H

#include <CGAL/Surface_partitioning/curvature_record.h>
#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

// Orthonormal frame (x, y, z) of a neighbourhood: z from PCA, oriented like `mean_normal`.
struct Local_frame
{
  Vec3 x, y, z;
};

// A frame whose z is `normal`, with any x in its tangent plane; false for a zero or NaN normal.
inline bool tangent_frame(const Vec3& normal, Local_frame& frame)
{
  frame.z = normalized(normal);
  const Vec3& z = frame.z;
  const Vec3 axis = std::abs(z[0]) < 0.9 ? Vec3{1., 0., 0.} : Vec3{0., 1., 0.};
  frame.x = normalized(sub(axis, scale(z, dot(axis, z))));
  frame.y = cross(z, frame.x);
  return std::isfinite(frame.x[0] + frame.y[0] + frame.z[0]);
}

// Principal curvatures k1 >= k2 of the symmetric 2x2 shape operator [s11 s12; s12 s22], and
// the unit direction (du, dv) of k1 in its basis: the longer of the two columns of S - k2 I
// (no trigonometry: atan2 and sincos measured 7% of the quadric's time); the first axis on umbilics.
struct Principal_curvatures
{
  double k1, k2, du, dv;
};

inline Principal_curvatures principal_curvatures(double s11, double s12, double s22)
{
  const double h = 0.5 * (s11 + s22), q = std::sqrt(0.25 * (s11 - s22) * (s11 - s22) + s12 * s12);
  Principal_curvatures pc{h + q, h - q, s11 - (h - q), s12};
  const double other_du = s12, other_dv = s22 - pc.k2;
  if(other_du * other_du + other_dv * other_dv > pc.du * pc.du + pc.dv * pc.dv) { pc.du = other_du; pc.dv = other_dv; }
  const double dl = std::sqrt(pc.du * pc.du + pc.dv * pc.dv);
  if(dl > 0.) { pc.du /= dl; pc.dv /= dl; }
  else { pc.du = 1.; pc.dv = 0.; }
  return pc;
}

inline bool pca_frame(const std::vector<Vec3>& pts, const Vec3& mean_normal, Local_frame& frame)
{
  Vec3 c{0., 0., 0.};
  for(const Vec3& p : pts) c = add(c, p);
  c = scale(c, 1. / double(pts.size()));
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(const Vec3& p : pts)
  {
    const Eigen::Vector3d d(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov);
  const Eigen::Vector3d e0 = eig.eigenvectors().col(0), e2 = eig.eigenvectors().col(2);
  Vec3 z{e0[0], e0[1], e0[2]};
  const Vec3 n = normalized(mean_normal);
  if(dot(z, n) < 0.) z = scale(z, -1.);
  // PCA is unreliable when the patch is strongly curved over the neighbourhood or nearly
  // one-dimensional: fall back to the mean face normal (cos 60 deg).
  if(dot(z, n) < 0.5 && norm(n) > 0.) z = n;
  Vec3 x{e2[0], e2[1], e2[2]};
  x = sub(x, scale(z, dot(x, z)));
  if(norm(x) < 1e-6) return tangent_frame(z, frame);
  frame.x = normalized(x);
  frame.z = normalized(z);
  frame.y = cross(frame.z, frame.x);
  return std::isfinite(frame.x[0] + frame.y[0] + frame.z[0]);
}

// Fills `rec` from the first and second derivatives of the graph w(u, v) at the origin of
// `frame`: w_u = d, w_v = e, w_uu = 2a, w_uv = b, w_vv = 2c; `inv_scale` undoes the
// coordinate scaling. Shape operator in an orthonormal tangent basis (t1, t2):
//   S = -M^T I^-1 II I^-1 M, with J = [X_u X_v], M = J^T [t1 t2],
// I, II the fundamental forms against the upward (outward) normal, and the sign flipped to
// the convex-positive convention.
inline void curvature_from_graph(double a, double b, double c, double d, double e, double inv_scale,
                                 const Local_frame& frame, Curvature_record& rec)
{
  const double W = std::sqrt(1. + d * d + e * e);
  Eigen::Matrix2d I, II;
  I << 1. + d * d, d * e, d * e, 1. + e * e;
  II << 2. * a / W, b / W, b / W, 2. * c / W;
  const Eigen::Vector3d Xu(1., 0., d), Xv(0., 1., e), N(-d / W, -e / W, 1. / W);
  const Eigen::Vector3d t1 = Xu.normalized();
  const Eigen::Vector3d t2 = N.cross(t1);
  Eigen::Matrix2d M;
  M << Xu.dot(t1), Xu.dot(t2), Xv.dot(t1), Xv.dot(t2);
  const Eigen::Matrix2d Iinv = I.inverse();
  const Eigen::Matrix2d S = -(M.transpose() * Iinv * II * Iinv * M) * inv_scale;
  auto to_world = [&frame](const Eigen::Vector3d& l) {
    return add(add(scale(frame.x, l[0]), scale(frame.y, l[1])), scale(frame.z, l[2]));
  };
  const Principal_curvatures pc = principal_curvatures(S(0, 0), 0.5 * (S(0, 1) + S(1, 0)), S(1, 1));
  rec.k1 = pc.k1;
  rec.k2 = pc.k2;
  const Vec3 u = to_world(t1), v = to_world(t2);
  rec.set_frame(to_world(N), add(scale(u, pc.du), scale(v, pc.dv)));
}

template <int Degree>
struct Polynomial_basis;

template <>
struct Polynomial_basis<2>
{
  enum { size = 5 };
  static void row(double u, double v, double* m)
  {
    m[0] = u * u; m[1] = u * v; m[2] = v * v; m[3] = u; m[4] = v;
  }
};

template <>
struct Polynomial_basis<4>
{
  enum { size = 14 };
  static void row(double u, double v, double* m)
  {
    const double u2 = u * u, v2 = v * v;
    m[0] = u2; m[1] = u * v; m[2] = v2; m[3] = u; m[4] = v;
    m[5] = u2 * u; m[6] = u2 * v; m[7] = u * v2; m[8] = v2 * v;
    m[9] = u2 * u2; m[10] = u2 * u * v; m[11] = u2 * v2; m[12] = u * v2 * v; m[13] = v2 * v2;
  }
};

// The lower triangle of the normal equations of the height function w(u, v) of `pts` about
// pts[0] in `frame`, coordinates times `inv_scale`. Accumulated by hand: Eigen's rankUpdate()
// is a generic call per point (measured 11% of the quadric's time on the torus).
template <int Degree>
void accumulate_normal_equations(const std::vector<Vec3>& pts, const Local_frame& frame, double inv_scale,
                                 Eigen::Matrix<double, Polynomial_basis<Degree>::size, Polynomial_basis<Degree>::size>& AtA,
                                 Eigen::Matrix<double, Polynomial_basis<Degree>::size, 1>& Atw)
{
  typedef Polynomial_basis<Degree> Basis;
  enum { n = Basis::size };
  AtA.setZero();
  Atw.setZero();
  double m[n];
  for(std::size_t i = 1; i < pts.size(); ++i)
  {
    const Vec3 d = sub(pts[i], pts[0]);
    const double u = dot(d, frame.x) * inv_scale, v = dot(d, frame.y) * inv_scale, w = dot(d, frame.z) * inv_scale;
    Basis::row(u, v, m);
    for(int r = 0; r < n; ++r)
    {
      for(int c = 0; c <= r; ++c) AtA(r, c) += m[r] * m[c];
      Atw[r] += w * m[r];
    }
  }
}

// POORLY_POSED: solvable, but some combination of the monomials is nearly determined by the
// others on these points (two rows of a sliver strip: u^2 = h u on both), so the curvature
// along it is a guess (see fit_normal_curvatures()).
enum class Fit_status { OK, TOO_FEW_POINTS, ILL_CONDITIONED, POORLY_POSED };

// Below this smallest scaled pivot (solve_normal_equations()) a fit is poorly posed: a monomial
// lies within about 0.2 degrees of the span of the others, so noise in it is amplified ~300
// times. Measured on ../shared/data: 1e-5 and 1e-4 scored alike on the tessellations (1e-3 lost
// 0.02 of Rand index on coarse ones), and the gmsh meshes have no fit this poor.
constexpr double poorly_posed_pivot = 1e-5;

// Solves the normal equations (lower triangle of `AtA` filled); false when they are too
// ill-conditioned. They are first scaled to a unit diagonal (Jacobi), so that neither test
// depends on the scale of a monomial: on a sliver strip 10^4 times longer than wide, v^2 is
// 10^-16 of u^2 before scaling (the unscaled tests grew such neighbourhoods to 5 rings, 20 %
// off on a cylinder). Normal equations square the condition number: a reciprocal condition
// number of 1e-13 here is about 3e-7 on the design matrix. A Cholesky factorisation whose
// smallest pivot is not small is accepted at once; otherwise the pivoting LDLT and its
// condition estimate decide (measured: the quick path takes nearly every fit, and the pair
// costs half of LDLT + rcond() on every fit). `smallest_pivot` gets the scaled Cholesky
// factorisation's smallest pivot: 1 for orthogonal monomials, 0 when one is a combination of
// the others on these points (0 when Cholesky fails).
template <int n>
bool solve_normal_equations(const Eigen::Matrix<double, n, n>& AtA, const Eigen::Matrix<double, n, 1>& Atw,
                            Eigen::Matrix<double, n, 1>& coef, double& smallest_pivot)
{
  smallest_pivot = 0.;
  if(!(AtA.diagonal().minCoeff() > 0.)) return false; // a monomial that vanishes on every point
  const Eigen::Matrix<double, n, 1> d = AtA.diagonal().cwiseSqrt().cwiseInverse();
  Eigen::Matrix<double, n, n> B = d.asDiagonal() * AtA * d.asDiagonal(); // the lower triangle is what counts
  const Eigen::Matrix<double, n, 1> rhs = d.cwiseProduct(Atw);
  const Eigen::LLT<Eigen::Matrix<double, n, n>, Eigen::Lower> llt(B);
  if(llt.info() == Eigen::Success)
  {
    smallest_pivot = llt.matrixLLT().diagonal().cwiseAbs2().minCoeff();
    if(smallest_pivot > 1e-6)
    {
      coef = d.cwiseProduct(llt.solve(rhs));
      return coef.allFinite();
    }
  }
  const Eigen::LDLT<Eigen::Matrix<double, n, n>, Eigen::Lower> ldlt(B);
  if(ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-13)) return false;
  coef = d.cwiseProduct(ldlt.solve(rhs));
  return coef.allFinite();
}

// Fits a polynomial of the given degree to `pts` (pts[0] is the vertex) and fills `rec`.
template <int Degree>
Fit_status fit_polynomial(const std::vector<Vec3>& pts, const Vec3& mean_normal, Curvature_record& rec,
                          double* smallest_pivot_out = nullptr)
{
  typedef Polynomial_basis<Degree> Basis;
  enum { n = Basis::size };
  if(pts.size() < std::size_t(n) + 1) return Fit_status::TOO_FEW_POINTS;
  Local_frame frame;
  if(!pca_frame(pts, mean_normal, frame)) return Fit_status::ILL_CONDITIONED;

  const Vec3 o = pts[0];
  double r2 = 0.;
  for(std::size_t i = 1; i < pts.size(); ++i)
  {
    const Vec3 d = sub(pts[i], o);
    const double u = dot(d, frame.x), v = dot(d, frame.y);
    r2 += u * u + v * v;
  }
  const double s = std::sqrt(r2 / double(pts.size() - 1));
  if(!(s > 0.) || !std::isfinite(s)) return Fit_status::ILL_CONDITIONED;
  const double inv_s = 1. / s;

  Eigen::Matrix<double, n, n> AtA;
  Eigen::Matrix<double, n, 1> Atw, coef;
  accumulate_normal_equations<Degree>(pts, frame, inv_s, AtA, Atw);
  double smallest_pivot = 0.;
  if(!solve_normal_equations(AtA, Atw, coef, smallest_pivot)) return Fit_status::ILL_CONDITIONED;
  if(smallest_pivot_out) *smallest_pivot_out = smallest_pivot;
  if(smallest_pivot < poorly_posed_pivot) return Fit_status::POORLY_POSED;
  curvature_from_graph(coef[0], coef[1], coef[2], coef[3], coef[4], inv_s, frame, rec);
  return Fit_status::OK;
}

// Whether the quadric's monomials are poorly posed on `pts` in the tangent plane of `normal`.
// Two rows of nodes (a strip between two circles) project onto it as two parallel lines, on
// which u^2 = h u exactly; in a PCA frame tilted by the one-sided rows the lines bend a little,
// which hides the degeneracy from the pivot there (0.06 on a one-row cylinder of square
// cells, whose quadric was 27 % off) but not from the fit.
inline bool quadric_poorly_posed_about(const std::vector<Vec3>& pts, const Vec3& normal)
{
  Local_frame frame;
  if(!tangent_frame(normal, frame)) return false;
  // unscaled: the Jacobi scaling in solve_normal_equations() makes the pivot scale-free
  Eigen::Matrix<double, 5, 5> AtA;
  Eigen::Matrix<double, 5, 1> Atw, unused_coef;
  accumulate_normal_equations<2>(pts, frame, 1., AtA, Atw);
  double smallest_pivot = 0.;
  solve_normal_equations(AtA, Atw, unused_coef, smallest_pivot);
  return smallest_pivot < poorly_posed_pivot;
}

// The normal-curvature fit, for neighbourhoods on which the quadric is poorly posed (the rows
// of a sliver strip). The circle through neighbour q_i tangent to the plane of `normal` at the
// vertex p has curvature kappa_i = -2 (q_i - p).n / |q_i - p|^2, which is exact for points on a
// circle or a sphere; Euler's formula kappa(t) = t^T S t then gives the shape operator S from
// the tangent directions t_i by least squares (three unknowns). No spread across two directions
// is needed, only three tangent directions: it holds on two rows of points, where a height function
// cannot tell u^2 from u. A neighbourhood in the tangent plane is flat (exactly 0) even with two.
inline Fit_status fit_normal_curvatures(const std::vector<Vec3>& pts, const Vec3& normal, Curvature_record& rec)
{
  Local_frame frame;
  if(!tangent_frame(normal, frame)) return Fit_status::ILL_CONDITIONED;
  const Vec3 &x = frame.x, &y = frame.y, &z = frame.z;
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atk = Eigen::Vector3d::Zero();
  double largest_kappa = 0., largest_inverse_distance = 0.;
  std::size_t directions = 0;
  for(std::size_t i = 1; i < pts.size(); ++i)
  {
    const Vec3 d = sub(pts[i], pts[0]);
    const double d2 = dot(d, d), h = dot(d, z);
    const double tu = dot(d, x), tv = dot(d, y), t2 = tu * tu + tv * tv;
    if(!(t2 > 1e-12 * d2)) continue; // coincident, or straight above the vertex
    const double kappa = -2. * h / d2, cu = tu * tu / t2, cuv = 2. * tu * tv / t2, cv = tv * tv / t2;
    const Eigen::Vector3d m(cu, cuv, cv);
    AtA += m * m.transpose();
    Atk += kappa * m;
    largest_kappa = (std::max)(largest_kappa, std::abs(kappa));
    largest_inverse_distance = (std::max)(largest_inverse_distance, 1. / std::sqrt(d2));
    ++directions;
  }
  if(directions < 2) return Fit_status::TOO_FEW_POINTS;
  double s11 = 0., s12 = 0., s22 = 0.;
  if(largest_kappa > 1e-12 * largest_inverse_distance) // not flat
  {
    Eigen::Vector3d c;
    double smallest_pivot = 0.;
    if(directions < 3 || !solve_normal_equations<3>(AtA, Atk, c, smallest_pivot) || smallest_pivot < poorly_posed_pivot)
      return Fit_status::ILL_CONDITIONED;
    s11 = c[0]; s12 = c[1]; s22 = c[2];
  }
  const Principal_curvatures pc = principal_curvatures(s11, s12, s22);
  rec.k1 = pc.k1;
  rec.k2 = pc.k2;
  rec.set_frame(z, add(scale(x, pc.du), scale(y, pc.dv)));
  return Fit_status::OK;
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_POLYNOMIAL_FITTING_H
