// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Least-squares fits of planes, spheres and cylinders to the nodes of some faces, for the
// automatic G2 mode's question "do the pieces of this split lie on primitives, much better
// than the whole patch?" (g2_partition.h, automatic_split). Algebraic fits (Eigen's QR),
// in coordinates centred and scaled by the bounding-box diagonal, so that the residuals are
// relative to the size of the piece.

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_PRIMITIVE_FIT_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_PRIMITIVE_FIT_H

#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

// The RMS distance of `points` to the best of a plane, a sphere and a cylinder, over the
// points' bounding-box diagonal (0 for fewer than 6 points). `normals` (unit face normals of
// the same region) give the cylinder's axis: the direction they are all perpendicular to.
inline double relative_primitive_residual(const std::vector<Eigen::Vector3d>& points,
                                          const std::vector<Eigen::Vector3d>& normals)
{
  const std::size_t n = points.size();
  if(n < 6) return 0.;
  Bounding_box box;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& p : points) { box.add({{p[0], p[1], p[2]}}); centroid += p; }
  centroid /= double(n);
  const double diagonal = box.diagonal();
  if(!(diagonal > 0.)) return 0.;
  // centred and scaled coordinates: the algebraic fits below are then well conditioned
  std::vector<Eigen::Vector3d> q(n);
  for(std::size_t i = 0; i < n; ++i) q[i] = (points[i] - centroid) / diagonal;

  // plane: the smallest eigenvalue of the covariance
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& p : q) C += p * p.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(C);
  double best = std::sqrt((std::max)(0., pca.eigenvalues()[0]) / double(n));

  // sphere: |p|^2 = 2 c.p + (r^2 - |c|^2), linear in (c, d)
  {
    Eigen::MatrixXd A(Eigen::Index(n), 4);
    Eigen::VectorXd b(static_cast<Eigen::Index>(n));
    for(std::size_t i = 0; i < n; ++i)
    {
      A.row(Eigen::Index(i)) << 2. * q[i][0], 2. * q[i][1], 2. * q[i][2], 1.;
      b[Eigen::Index(i)] = q[i].squaredNorm();
    }
    const Eigen::Vector4d x = A.colPivHouseholderQr().solve(b);
    const Eigen::Vector3d c = x.head<3>();
    const double r2 = x[3] + c.squaredNorm();
    if(r2 > 0. && std::isfinite(r2))
    {
      const double r = std::sqrt(r2);
      double e = 0.;
      for(const Eigen::Vector3d& p : q) e += ((p - c).norm() - r) * ((p - c).norm() - r);
      best = (std::min)(best, std::sqrt(e / double(n)));
    }
  }

  // cylinder: the axis is the direction least present in the normals; a circle fit across it
  if(normals.size() >= 3)
  {
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    for(const Eigen::Vector3d& m : normals) N += m * m.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axis_solver(N);
    const Eigen::Vector3d axis = axis_solver.eigenvectors().col(0);
    const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
    Eigen::MatrixXd A(Eigen::Index(n), 3);
    Eigen::VectorXd b(static_cast<Eigen::Index>(n));
    for(std::size_t i = 0; i < n; ++i)
    {
      const double x = q[i].dot(u), y = q[i].dot(v);
      A.row(Eigen::Index(i)) << 2. * x, 2. * y, 1.;
      b[Eigen::Index(i)] = x * x + y * y;
    }
    const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
    const double r2 = s[2] + s[0] * s[0] + s[1] * s[1];
    if(r2 > 0. && std::isfinite(r2))
    {
      const double r = std::sqrt(r2);
      double e = 0.;
      for(const Eigen::Vector3d& p : q)
      {
        const double d = std::hypot(p.dot(u) - s[0], p.dot(v) - s[1]) - r;
        e += d * d;
      }
      best = (std::min)(best, std::sqrt(e / double(n)));
    }
  }
  return best;
}

// The same for some faces of the arrays: their nodes, and their (non-degenerate) normals.
template <typename Faces>
double faces_primitive_residual(const Face_graph_arrays& a, const std::vector<Vec3>& face_normals, const Faces& faces,
                                std::vector<char>& node_seen)
{
  std::vector<Eigen::Vector3d> points, normals;
  for(Index f : faces)
  {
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
  for(Index f : faces)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c) node_seen[a.corner_vertex[c]] = 0;
  return relative_primitive_residual(points, normals);
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_PRIMITIVE_FIT_H
