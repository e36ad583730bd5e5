// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Least-squares fits of primitives to the nodes of some faces, for the automatic G2 mode's
// questions "do the pieces of this split lie on primitives, much better than the whole
// patch?" (automatic_split, guard 3) and "do two neighbours lie on one primitive?"
// (merge_patches_on_one_primitive). Planes, spheres and cylinders by algebraic fits; cones,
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
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

// The RMS of `distance(i)` over the points of each group (`group[i]` is 0 or 1; empty: one
// group), the larger of the two: a union fits one primitive only if each of its parts does,
// however unequal their sizes.
template <typename Distance>
double worst_group_rms(std::size_t n, const std::vector<unsigned char>& group, const Distance& distance)
{
  double sum[2] = {0., 0.};
  std::size_t count[2] = {0, 0};
  for(std::size_t i = 0; i < n; ++i)
  {
    const int g = group.empty() ? 0 : int(group[i] != 0);
    const double d = distance(i);
    sum[g] += d * d;
    ++count[g];
  }
  double worst = 0.;
  for(int g = 0; g < 2; ++g)
    if(count[g] > 0) worst = (std::max)(worst, std::sqrt(sum[g] / double(count[g])));
  return std::isfinite(worst) ? worst : std::numeric_limits<double>::infinity();
}

// The points' distances to the best surface of revolution whose meridian is a line (plane,
// cylinder, cone) or a circle (sphere, torus). The axis (a, a_bar) in Pluecker coordinates
// meets the normal lines (n, m = c x n) at the points: n . a_bar + m . a = 0. Least squares
// with |a| = 1: a_bar = -C^+ B^T a, a the smallest eigenvector of the Schur complement
// A - B C^+ B^T (A = sum m m^T, B = sum m n^T, C = sum n n^T).
inline double revolution_residual(const std::vector<Eigen::Vector3d>& q, const std::vector<Eigen::Vector3d>& centres,
                                  const std::vector<Eigen::Vector3d>& normals, const std::vector<unsigned char>& group)
{
  const double infinity = std::numeric_limits<double>::infinity();
  if(normals.size() < 6 || q.size() < 6) return infinity;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero(), C = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < normals.size(); ++i)
  {
    const Eigen::Vector3d& n = normals[i];
    const Eigen::Vector3d m = centres[i].cross(n);
    A += m * m.transpose();
    B += m * n.transpose();
    C += n * n.transpose();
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
  const Eigen::Vector3d a = a_eigen.eigenvectors().col(0).normalized();
  Eigen::Vector3d a_bar = -C_plus * B.transpose() * a;
  a_bar -= a.dot(a_bar) * a; // the Pluecker condition a . a_bar = 0
  const Eigen::Vector3d foot = a.cross(a_bar); // the axis point closest to the origin
  if(!foot.allFinite()) return infinity;

  // the meridian profile: (distance from the axis, height along it)
  const std::size_t n = q.size();
  std::vector<Eigen::Vector2d> profile(n);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for(std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3d d = q[i] - foot;
    const double along = d.dot(a);
    profile[i] = Eigen::Vector2d((d - along * a).norm(), along);
    mean += profile[i];
  }
  mean /= double(n);
  for(Eigen::Vector2d& x : profile) x -= mean;
  // a line: the smallest eigenvector of the profile's covariance is its normal
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for(const Eigen::Vector2d& x : profile) S += x * x.transpose();
  const Eigen::Vector2d line_normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(S).eigenvectors().col(0);
  double best = worst_group_rms(n, group, [&](std::size_t i) { return profile[i].dot(line_normal); });
  // a circle: |x|^2 = 2 c . x + d, linear in (c, d)
  Eigen::MatrixXd M(Eigen::Index(n), 3);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(n));
  for(std::size_t i = 0; i < n; ++i)
  {
    M.row(Eigen::Index(i)) << 2. * profile[i][0], 2. * profile[i][1], 1.;
    rhs[Eigen::Index(i)] = profile[i].squaredNorm();
  }
  const Eigen::Vector3d s = M.colPivHouseholderQr().solve(rhs);
  const double r2 = s[2] + s[0] * s[0] + s[1] * s[1];
  if(r2 > 0. && std::isfinite(r2))
  {
    const double r = std::sqrt(r2);
    const Eigen::Vector2d centre = s.head<2>();
    best = (std::min)(best, worst_group_rms(n, group, [&](std::size_t i) { return (profile[i] - centre).norm() - r; }));
  }
  return best;
}

// Which primitives a residual tries.
enum class Primitive_family
{
  PLANE_SPHERE_CYLINDER, // guard 3
  ALSO_REVOLUTION        // the merge: cones and tori too
};

// The RMS distance of `points` to the best primitive of `family` (of their worse-fitting
// group, see worst_group_rms), over the points' bounding-box diagonal (0 for fewer than 6
// points). `normals` at `centres` give the cylinder's axis, the direction they are all
// perpendicular to, and the axis of revolution.
inline double relative_primitive_residual(const std::vector<Eigen::Vector3d>& points,
                                          const std::vector<Eigen::Vector3d>& centres,
                                          const std::vector<Eigen::Vector3d>& normals, Primitive_family family,
                                          const std::vector<unsigned char>& group = {})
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

  // plane: the smallest eigenvector of the covariance is its normal
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& p : q) C += p * p.transpose();
  const Eigen::Vector3d plane_normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvectors().col(0);
  double best = worst_group_rms(n, group, [&](std::size_t i) { return q[i].dot(plane_normal); });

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
      best = (std::min)(best, worst_group_rms(n, group, [&](std::size_t i) { return (q[i] - c).norm() - r; }));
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
      best = (std::min)(best, worst_group_rms(n, group, [&](std::size_t i) {
        return std::hypot(q[i].dot(u) - s[0], q[i].dot(v) - s[1]) - r;
      }));
    }
  }
  if(family == Primitive_family::ALSO_REVOLUTION)
  {
    std::vector<Eigen::Vector3d> scaled_centres(centres.size());
    for(std::size_t i = 0; i < centres.size(); ++i) scaled_centres[i] = (centres[i] - centroid) / diagonal;
    best = (std::min)(best, revolution_residual(q, scaled_centres, normals, group));
  }
  return best;
}

// The same for some faces of the arrays (guard 3): their nodes, and their (non-degenerate)
// normals.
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
  return relative_primitive_residual(points, {}, normals, Primitive_family::PLANE_SPHERE_CYLINDER);
}

// The fit of the union of two neighbours, `first` and `second` (faces in increasing order),
// judged by its worse-fitting part, in units of the faces' mean edge length: a union that
// needs a bend between two surfaces misses one of them by a fraction of an element, one
// surface fits both far better. The lines that meet the axis of revolution are the nodes'
// estimated normals (the records' quadric normals, exact up to O(h^2), where a face normal is
// off by O(h)). Of more than `maximum_faces` faces of a part every k-th is taken.
inline double union_primitive_residual_per_edge(const Mesh_state& st, const std::vector<Index>& first,
                                                const std::vector<Index>& second, std::vector<char>& node_seen,
                                                std::size_t maximum_faces)
{
  const Face_graph_arrays& a = st.arrays;
  std::vector<Eigen::Vector3d> points, normals;
  std::vector<unsigned char> group;
  double edge_length = 0.;
  std::size_t edges = 0;
  auto sampled = [&](const std::vector<Index>& faces, auto&& visit) {
    const std::size_t stride = faces.size() > maximum_faces ? (faces.size() + maximum_faces - 1) / maximum_faces : 1;
    for(std::size_t k = 0; k < faces.size(); k += stride) visit(faces[k]);
  };
  for(unsigned char part = 0; part < 2; ++part)
    sampled(part == 0 ? first : second, [&](Index f) {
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
  if(points.size() < 6 || !(edge_length > 0.)) return 0.;
  Bounding_box box;
  for(const Eigen::Vector3d& p : points) box.add({{p[0], p[1], p[2]}});
  const double relative = relative_primitive_residual(points, points, normals, Primitive_family::ALSO_REVOLUTION, group);
  return relative * box.diagonal() / (edge_length / double(edges));
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_PRIMITIVE_FIT_H
