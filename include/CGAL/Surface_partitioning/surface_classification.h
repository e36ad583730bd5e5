// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Beyond the paper: each patch is classified as plane, cylinder, cone, sphere, torus or
// freeform from its nodal curvatures (the feature map of the paper's Figure 3), and the
// primitive's parameters are fitted: normal, radius, axis, apex, half angle.

#ifndef CGAL_SURFACE_PARTITIONING_SURFACE_CLASSIFICATION_H
#define CGAL_SURFACE_PARTITIONING_SURFACE_CLASSIFICATION_H

#include <CGAL/Surface_partitioning/internal/mesh_state.h>
#include <CGAL/Surface_partitioning/curvature_histogram.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the surface types of the feature map (paper, Figure 3).
 */
enum class Surface_type { PLANE, CYLINDER, CONE, SPHERE, TORUS, FREEFORM };

/// the name used in reports: plane, cylinder, cone, sphere, torus, freeform
inline const char* surface_type_name(Surface_type t)
{
  switch(t)
  {
    case Surface_type::PLANE: return "plane";
    case Surface_type::CYLINDER: return "cylinder";
    case Surface_type::CONE: return "cone";
    case Surface_type::SPHERE: return "sphere";
    case Surface_type::TORUS: return "torus";
    case Surface_type::FREEFORM: return "freeform";
  }
  return "unknown";
}

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief a patch's surface type and fitted parameters. Fields that do not apply to the
 * type are NaN (or zero vectors).
 */
struct Patch_surface
{
  typedef std::array<double, 3> Vector;  ///< a 3D vector
  Surface_type type = Surface_type::FREEFORM; ///< the surface type
  Vector point{{0., 0., 0.}};  ///< plane: centroid; sphere: centre; cylinder, torus: a point of the axis; cone: apex
  Vector normal{{0., 0., 0.}}; ///< plane: unit normal (outward)
  Vector axis{{0., 0., 0.}};   ///< cylinder, cone, torus: unit axis direction
  double radius = std::numeric_limits<double>::quiet_NaN();       ///< sphere, cylinder; torus: minor radius
  double major_radius = std::numeric_limits<double>::quiet_NaN(); ///< torus
  double half_angle = std::numeric_limits<double>::quiet_NaN();   ///< cone, in degrees
  double median_k1 = 0.; ///< median k1 of the patch's interior nodes
  double median_k2 = 0.; ///< median k2 of the patch's interior nodes
  double rms_residual = 0.;              ///< RMS distance of the patch's nodes to the fitted primitive
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline Vec3 to_vec(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
inline Eigen::Vector3d to_eigen(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// The least-squares point closest to a family of lines (p_i, d_i) (the axis of a surface of
// revolution: its normal lines cross the axis) or planes (n_i . (x - p_i) = 0: a cone's apex).
inline Eigen::Vector3d closest_point_to_planes(const std::vector<Vec3>& p, const std::vector<Vec3>& n)
{
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    const Eigen::Vector3d ni = to_eigen(n[i]);
    A += ni * ni.transpose();
    b += ni * ni.dot(to_eigen(p[i]));
  }
  return A.completeOrthogonalDecomposition().solve(b);
}

inline Patch_surface classify_patch(const Mesh_state& st, const std::vector<Index>& faces)
{
  const Face_graph_arrays& a = st.arrays;
  Patch_surface s;
  // Nodes of the patch, interior ones (all faces in the patch) preferred: border nodes take
  // in-between curvature values.
  std::vector<Index> nodes;
  std::vector<std::uint32_t> records;
  {
    std::vector<std::pair<Index, std::uint32_t>> nr;
    for(Index f : faces)
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c) nr.emplace_back(a.corner_vertex[c], st.corner_record[c]);
    std::sort(nr.begin(), nr.end());
    nr.erase(std::unique(nr.begin(), nr.end()), nr.end());
    std::vector<Index> sorted_faces(faces.begin(), faces.end());
    std::sort(sorted_faces.begin(), sorted_faces.end());
    std::vector<std::uint32_t> border_records;
    for(const auto& x : nr)
    {
      bool interior = true;
      for(std::size_t i = a.vertex_start[x.first]; i < a.vertex_start[x.first + 1] && interior; ++i)
        interior = std::binary_search(sorted_faces.begin(), sorted_faces.end(), a.vertex_faces[i]);
      nodes.push_back(x.first);
      (interior ? records : border_records).push_back(x.second);
    }
    if(records.size() < 6) records.insert(records.end(), border_records.begin(), border_records.end());
  }
  std::vector<double> k1, k2;
  std::vector<Vec3> pts;
  for(std::uint32_t r : records)
  {
    const Curvature_record& rec = st.curvatures.m_records[r];
    if(!rec.valid) continue;
    k1.push_back(rec.k1);
    k2.push_back(rec.k2);
  }
  for(Index v : nodes) pts.push_back(a.point(v));
  // area-weighted face normals stand in for the node normals in the fits
  std::vector<Vec3> fpts, fnrm;
  Vec3 mean_normal{0., 0., 0.}, centroid{0., 0., 0.};
  double area = 0.;
  for(Index f : faces)
  {
    if(is_degenerate(st.normals[f])) continue;
    Vec3 c{0., 0., 0.};
    for(std::size_t k = a.face_start[f]; k < a.face_start[f + 1]; ++k) c = add(c, a.point(a.corner_vertex[k]));
    c = scale(c, 1. / double(a.degree(f)));
    fpts.push_back(c);
    fnrm.push_back(st.normals[f]);
    mean_normal = add(mean_normal, scale(st.normals[f], st.areas[f]));
    centroid = add(centroid, scale(c, st.areas[f]));
    area += st.areas[f];
  }
  if(k1.empty() || fpts.empty() || !(area > 0.)) return s;
  centroid = scale(centroid, 1. / area);

  auto q = [](const std::vector<double>& v, double t) { return quantile(v, t); };
  s.median_k1 = q(k1, 0.5);
  s.median_k2 = q(k2, 0.5);
  double diag = 0.;
  {
    Vec3 lo = pts[0], hi = pts[0];
    for(const Vec3& p : pts) for(int i = 0; i < 3; ++i) { lo[i] = std::min(lo[i], p[i]); hi[i] = std::max(hi[i], p[i]); }
    diag = norm(sub(hi, lo));
  }
  const double kmax = std::max(std::abs(s.median_k1), std::abs(s.median_k2));
  const double flat = 0.05 / std::max(diag, 1e-300); // a bend of under 3 degrees over the patch
  auto spread = [&](const std::vector<double>& v) { return q(v, 0.9) - q(v, 0.1); };
  const double tol = 0.15 * kmax + flat;
  const bool k1_const = spread(k1) < tol, k2_const = spread(k2) < tol;
  const bool k1_zero = k1_const && std::abs(s.median_k1) < tol;
  const bool k2_zero = k2_const && std::abs(s.median_k2) < tol;

  auto rms_to = [&](const std::function<double(const Vec3&)>& distance) {
    double e = 0.;
    for(const Vec3& p : pts) e += distance(p) * distance(p);
    return std::sqrt(e / double(pts.size()));
  };

  if(kmax < flat)
  {
    s.type = Surface_type::PLANE;
    s.normal = normalized(mean_normal);
    s.point = centroid;
    s.rms_residual = rms_to([&](const Vec3& p) { return dot(sub(p, centroid), s.normal); });
    return s;
  }
  if(std::abs(s.median_k1 - s.median_k2) < tol && k1_const && k2_const)
  {
    // sphere: centre = the point closest to all normal lines
    s.type = Surface_type::SPHERE;
    const double H = 0.5 * (s.median_k1 + s.median_k2);
    s.radius = 1. / std::abs(H);
    Vec3 c{0., 0., 0.};
    for(std::size_t i = 0; i < fpts.size(); ++i) c = add(c, sub(fpts[i], scale(fnrm[i], 1. / H)));
    s.point = scale(c, 1. / double(fpts.size()));
    s.rms_residual = rms_to([&](const Vec3& p) { return norm(sub(p, s.point)) - s.radius; });
    return s;
  }
  // Surfaces of revolution: the axis is the direction the normals vary least along (the
  // smallest eigenvector of the normals' covariance about their mean).
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for(const Vec3& n : fnrm) m += to_eigen(n);
    m /= double(fnrm.size());
    for(const Vec3& n : fnrm) { const Eigen::Vector3d d = to_eigen(n) - m; C += d * d.transpose(); }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  const Vec3 axis = normalized(to_vec(eig.eigenvectors().col(0)));
  if(k1_zero || k2_zero)
  {
    const std::vector<double>& other = k1_zero ? k2 : k1;
    const double other_median = k1_zero ? s.median_k2 : s.median_k1;
    // n . axis: constant 0 on a cylinder, a constant non-zero on a cone
    std::vector<double> na;
    for(const Vec3& n : fnrm) na.push_back(dot(n, axis));
    const double na_med = q(na, 0.5);
    s.axis = axis;
    if(spread(other) < tol && std::abs(na_med) < 0.05)
    {
      s.type = Surface_type::CYLINDER;
      s.radius = 1. / std::abs(other_median);
      // a point of the axis: the normal lines cross it; the planes through the lines
      // perpendicular to the axis, i.e. planes with normal (axis x n), contain the axis
      std::vector<Vec3> planes_n;
      for(const Vec3& n : fnrm) planes_n.push_back(normalized(cross(axis, n)));
      const Eigen::Vector3d c = closest_point_to_planes(fpts, planes_n);
      const Vec3 cp = to_vec(c);
      s.point = add(cp, scale(axis, dot(sub(centroid, cp), axis)));
      s.rms_residual = rms_to([&](const Vec3& p) {
        const Vec3 d = sub(p, s.point);
        return norm(sub(d, scale(axis, dot(d, axis)))) - s.radius;
      });
      return s;
    }
    if(std::abs(na_med) >= 0.05 && std::abs(na_med) < 0.995)
    {
      // cone: every tangent plane passes through the apex
      s.type = Surface_type::CONE;
      s.point = to_vec(closest_point_to_planes(fpts, fnrm));
      s.half_angle = std::asin(std::min(1., std::abs(na_med))) * 180. / CGAL_PI;
      if(dot(sub(centroid, s.point), axis) < 0.) s.axis = scale(axis, -1.);
      const double t = s.half_angle * CGAL_PI / 180.;
      s.rms_residual = rms_to([&](const Vec3& p) {
        const Vec3 d = sub(p, s.point);
        const double along = dot(d, s.axis), across = norm(sub(d, scale(s.axis, along)));
        return across * std::cos(t) - along * std::sin(t);
      });
      return s;
    }
  }
  if(k1_const != k2_const)
  {
    // torus: the tube curvature is constant, the other varies around the tube
    s.type = Surface_type::TORUS;
    const double tube = k1_const ? s.median_k1 : s.median_k2;
    s.radius = 1. / std::abs(tube);
    // the centres p - n / tube of the tube circles lie on the spine circle: its plane gives
    // the axis, its centre and mean radius the axis point and the major radius
    std::vector<Vec3> centres;
    Vec3 cm{0., 0., 0.};
    for(std::size_t i = 0; i < fpts.size(); ++i)
    {
      centres.push_back(sub(fpts[i], scale(fnrm[i], 1. / tube)));
      cm = add(cm, centres.back());
    }
    cm = scale(cm, 1. / double(centres.size()));
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for(const Vec3& c : centres) { const Eigen::Vector3d d = to_eigen(sub(c, cm)); S += d * d.transpose(); }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spine(S);
    s.axis = normalized(to_vec(spine.eigenvectors().col(0)));
    // the spine circle's centre: least squares over |c - x|^2 = R^2 in the spine plane
    Eigen::MatrixXd A(centres.size(), 3);
    Eigen::VectorXd rhs(centres.size());
    const Vec3 e1 = normalized(to_vec(spine.eigenvectors().col(2))), e2 = cross(s.axis, e1);
    for(std::size_t i = 0; i < centres.size(); ++i)
    {
      const Vec3 d = sub(centres[i], cm);
      const double x = dot(d, e1), y = dot(d, e2);
      A(Eigen::Index(i), 0) = 2. * x; A(Eigen::Index(i), 1) = 2. * y; A(Eigen::Index(i), 2) = 1.;
      rhs[Eigen::Index(i)] = x * x + y * y;
    }
    const Eigen::Vector3d sol = A.colPivHouseholderQr().solve(rhs);
    s.point = add(cm, add(scale(e1, sol[0]), scale(e2, sol[1])));
    s.major_radius = std::sqrt(std::max(0., sol[2] + sol[0] * sol[0] + sol[1] * sol[1]));
    return s;
  }
  s.type = Surface_type::FREEFORM;
  return s;
}

} // namespace internal
/// \endcond

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_SURFACE_CLASSIFICATION_H
