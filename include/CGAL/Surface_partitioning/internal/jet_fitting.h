// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cross-check estimators: CGAL::Monge_via_jet_fitting on the same neighbourhoods as
// ours, converted to the package's convex-positive convention.

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_JET_FITTING_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_JET_FITTING_H

#include <CGAL/Surface_partitioning/curvature_record.h>
#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>
#include <CGAL/Surface_partitioning/internal/polynomial_fitting.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

inline Fit_status fit_jet(const std::vector<Vec3>& pts, const Vec3& mean_normal, std::size_t degree,
                          Curvature_record& rec)
{
  typedef CGAL::Simple_cartesian<double> K;
  typedef CGAL::Monge_via_jet_fitting<K> Fitting;
  // Monge_via_jet_fitting checks these only with CGAL_precondition (gone under NDEBUG).
  if(pts.size() < (degree + 1) * (degree + 2) / 2) return Fit_status::TOO_FEW_POINTS;
  std::vector<K::Point_3> points;
  points.reserve(pts.size());
  for(const Vec3& p : pts) points.emplace_back(p[0], p[1], p[2]); // the vertex first: the fit's origin
  Fitting fitting;
  typename Fitting::Monge_form form = fitting(points.begin(), points.end(), degree, degree);
  const Vec3 n0 = normalized(mean_normal);
  form.comply_wrt_given_normal(K::Vector_3(n0[0], n0[1], n0[2]));
  const double jk1 = form.principal_curvatures(0), jk2 = form.principal_curvatures(1);
  if(!std::isfinite(jk1) || !std::isfinite(jk2)) return Fit_status::ILL_CONDITIONED;
  // Jet fitting measures curvature against the normal with the opposite sign
  // (manual, section 2 "Estimators"): our k1 = -jet k2 along d2, our k2 = -jet k1 along d1.
  auto v3 = [](const K::Vector_3& v) { return Vec3{v.x(), v.y(), v.z()}; };
  rec.k1 = -jk2;
  rec.k2 = -jk1;
  rec.set_frame(v3(form.normal_direction()), v3(form.minimal_principal_direction()));
  return Fit_status::OK;
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_JET_FITTING_H
