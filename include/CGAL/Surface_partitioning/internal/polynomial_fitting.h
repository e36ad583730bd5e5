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
  if(norm(x) < 1e-6)
  {
    x = std::abs(z[0]) < 0.9 ? Vec3{1., 0., 0.} : Vec3{0., 1., 0.};
    x = sub(x, scale(z, dot(x, z)));
  }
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
  const double suu = S(0, 0), suv = 0.5 * (S(0, 1) + S(1, 0)), svv = S(1, 1);
  const double h = 0.5 * (suu + svv), q = std::sqrt(0.25 * (suu - svv) * (suu - svv) + suv * suv);
  rec.k1 = h + q;
  rec.k2 = h - q;
  // direction of k1 in the (t1, t2) basis: the longer of the two columns of S - k2 I
  // (no trigonometry: atan2 and sincos measured 7% of the quadric's time); t1 on umbilics
  double du = suu - rec.k2, dv = suv;
  if(suv * suv + (svv - rec.k2) * (svv - rec.k2) > du * du + dv * dv) { du = suv; dv = svv - rec.k2; }
  const double dl = std::sqrt(du * du + dv * dv);
  if(dl > 0.) { du /= dl; dv /= dl; }
  else { du = 1.; dv = 0.; }
  const Vec3 u = to_world(t1), v = to_world(t2);
  rec.set_frame(to_world(N), add(scale(u, du), scale(v, dv)));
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

enum class Fit_status { OK, TOO_FEW_POINTS, ILL_CONDITIONED };

// Solves the normal equations (lower triangle of `AtA` filled); false when they are too
// ill-conditioned. Normal equations square the condition number: an reciprocal condition
// number of 1e-13 here is about 3e-7 on the design matrix. A Cholesky factorisation whose
// smallest pivot is not small against the largest diagonal entry is accepted at once;
// otherwise the pivoting LDLT and its condition estimate decide (measured: the quick path
// takes nearly every fit, and the pair costs half of LDLT + rcond() on every fit).
template <int n>
bool solve_normal_equations(const Eigen::Matrix<double, n, n>& AtA, const Eigen::Matrix<double, n, 1>& Atw,
                            Eigen::Matrix<double, n, 1>& coef)
{
  const Eigen::LLT<Eigen::Matrix<double, n, n>, Eigen::Lower> llt(AtA);
  if(llt.info() == Eigen::Success)
  {
    const auto L = llt.matrixLLT().diagonal();
    const double smallest_pivot = L.cwiseAbs2().minCoeff(), largest_entry = AtA.diagonal().maxCoeff();
    if(smallest_pivot > 1e-6 * largest_entry)
    {
      coef = llt.solve(Atw);
      return coef.allFinite();
    }
  }
  const Eigen::LDLT<Eigen::Matrix<double, n, n>, Eigen::Lower> ldlt(AtA);
  if(ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-13)) return false;
  coef = ldlt.solve(Atw);
  return coef.allFinite();
}

// Fits a polynomial of the given degree to `pts` (pts[0] is the vertex) and fills `rec`.
template <int Degree>
Fit_status fit_polynomial(const std::vector<Vec3>& pts, const Vec3& mean_normal, Curvature_record& rec)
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

  // The lower triangle of the normal equations, accumulated by hand: Eigen's rankUpdate()
  // is a generic call per point (measured 11% of the quadric's time on the torus).
  Eigen::Matrix<double, n, n> AtA = Eigen::Matrix<double, n, n>::Zero();
  Eigen::Matrix<double, n, 1> Atw = Eigen::Matrix<double, n, 1>::Zero();
  double m[n];
  for(std::size_t i = 1; i < pts.size(); ++i)
  {
    const Vec3 d = sub(pts[i], o);
    const double u = dot(d, frame.x) * inv_s, v = dot(d, frame.y) * inv_s, w = dot(d, frame.z) * inv_s;
    Basis::row(u, v, m);
    for(int r = 0; r < n; ++r)
    {
      for(int c = 0; c <= r; ++c) AtA(r, c) += m[r] * m[c];
      Atw[r] += w * m[r];
    }
  }
  Eigen::Matrix<double, n, 1> coef;
  if(!solve_normal_equations(AtA, Atw, coef)) return Fit_status::ILL_CONDITIONED;
  curvature_from_graph(coef[0], coef[1], coef[2], coef[3], coef[4], inv_s, frame, rec);
  return Fit_status::OK;
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_POLYNOMIAL_FITTING_H
