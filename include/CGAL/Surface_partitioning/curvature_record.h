// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The nodal curvature of one vertex seen from one G1 patch (paper section 2.2.1), and the
// five curvature types of the paper (section 2.2.2). Sign convention of the whole package:
// convex with respect to the outward (face-orientation) normal is positive; k1 >= k2.

#ifndef CGAL_SURFACE_PARTITIONING_CURVATURE_RECORD_H
#define CGAL_SURFACE_PARTITIONING_CURVATURE_RECORD_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the five curvature types of the paper (section 2.2.2).
 */
enum class Curvature_type
{
  GAUSSIAN,          ///< K = k1 k2
  MEAN,              ///< H = (k1 + k2) / 2
  MAXIMUM_PRINCIPAL, ///< k1
  MINIMUM_PRINCIPAL, ///< k2
  K12                ///< the principal twist (k1 - k2) / 2 (our reconstruction of the paper's k12; see the manual)
};

/// the number of curvature types: `Curvature_type` runs from 0 to `number_of_curvature_types - 1`.
/// A new type goes before this line, with its name and parser below and its value in
/// `Curvature_record::value()` and `Curvature_record::directional_value()`.
constexpr std::size_t number_of_curvature_types = std::size_t(Curvature_type::K12) + 1;

/// one value per curvature type, indexed by `std::size_t(type)`
template <typename T>
using Per_curvature_type = std::array<T, number_of_curvature_types>;

/// the name used by the command-line tool and the reports: gaussian, mean, k1, k2, k12.
inline const char* curvature_type_name(Curvature_type t)
{
  switch(t)
  {
    case Curvature_type::GAUSSIAN: return "gaussian";
    case Curvature_type::MEAN: return "mean";
    case Curvature_type::MAXIMUM_PRINCIPAL: return "k1";
    case Curvature_type::MINIMUM_PRINCIPAL: return "k2";
    case Curvature_type::K12: return "k12";
  }
  return "unknown";
}

/// parses a name of `curvature_type_name()` (also `max`, `min`); returns false if unknown.
inline bool parse_curvature_type(const std::string& s, Curvature_type& t)
{
  if(s == "gaussian" || s == "K") t = Curvature_type::GAUSSIAN;
  else if(s == "mean" || s == "H") t = Curvature_type::MEAN;
  else if(s == "k1" || s == "max") t = Curvature_type::MAXIMUM_PRINCIPAL;
  else if(s == "k2" || s == "min") t = Curvature_type::MINIMUM_PRINCIPAL;
  else if(s == "k12") t = Curvature_type::K12;
  else return false;
  return true;
}

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the curvature of one vertex within one patch: principal curvatures and directions,
 * and the normal.
 *
 * Curvatures are stored in double precision; the normal and the principal directions in
 * single precision (unit vectors, about 1e-7), which keeps a record at 48 bytes: the
 * records are the largest array of the pipeline (one per vertex and patch).
 *
 * An invalid record (`valid == false`: too few distinct points in the patch, or a fit that
 * stays singular) holds NaN curvatures and must be skipped; the package never mixes it
 * into histograms or region growing.
 */
struct Curvature_record
{
  typedef std::array<double, 3> Vector; ///< a 3D vector

  double k1 = std::numeric_limits<double>::quiet_NaN(); ///< maximum principal curvature
  double k2 = std::numeric_limits<double>::quiet_NaN(); ///< minimum principal curvature

private:
  std::array<float, 3> m_normal{{0.f, 0.f, 0.f}};
  std::array<float, 3> m_max_direction{{0.f, 0.f, 0.f}};

public:
  std::uint32_t number_of_points = 0; ///< points of the fit, the vertex included
  std::uint8_t number_of_rings = 0;   ///< rings of the neighbourhood
  bool valid = false;                 ///< false when no estimate exists

  /// unit normal, outward
  Vector normal() const { return {double(m_normal[0]), double(m_normal[1]), double(m_normal[2])}; }
  /// unit direction of `k1`, tangent
  Vector max_direction() const
  {
    return {double(m_max_direction[0]), double(m_max_direction[1]), double(m_max_direction[2])};
  }
  /// unit direction of `k2`: `normal()` x `max_direction()`
  Vector min_direction() const
  {
    const Vector n = normal(), d = max_direction();
    return {n[1] * d[2] - n[2] * d[1], n[2] * d[0] - n[0] * d[2], n[0] * d[1] - n[1] * d[0]};
  }
  /// sets the normal and the direction of `k1` (unit and orthogonal to each other)
  void set_frame(const Vector& normal, const Vector& max_direction)
  {
    for(int i = 0; i < 3; ++i)
    {
      m_normal[i] = float(normal[i]);
      m_max_direction[i] = float(max_direction[i]);
    }
  }

  /// mean curvature H = (k1 + k2) / 2
  double mean() const { return 0.5 * (k1 + k2); }
  /// Gaussian curvature K = k1 k2
  double gaussian() const { return k1 * k2; }
  /// principal twist (k1 - k2) / 2 (our reading of the paper's k12, see the manual)
  double k12() const { return 0.5 * (k1 - k2); }

  /// the nodal value of a curvature type
  double value(Curvature_type t) const
  {
    switch(t)
    {
      case Curvature_type::GAUSSIAN: return gaussian();
      case Curvature_type::MEAN: return mean();
      case Curvature_type::MAXIMUM_PRINCIPAL: return k1;
      case Curvature_type::MINIMUM_PRINCIPAL: return k2;
      case Curvature_type::K12: return k12();
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  /// the normal curvature k1 cos^2(theta) + k2 sin^2(theta) along `direction` projected on the
  /// tangent plane, theta measured from `max_direction()` (Euler's formula)
  double normal_curvature(const Vector& direction) const
  {
    double c, s;
    if(!principal_components(direction, c, s)) return value(Curvature_type::MEAN);
    return k1 * c * c + k2 * s * s;
  }

  /// the geodesic torsion (n x t)^T S t along `direction`: (k2 - k1) sin(theta) cos(theta)
  double geodesic_torsion(const Vector& direction) const
  {
    double c, s;
    if(!principal_components(direction, c, s)) return 0.;
    return (k2 - k1) * c * s;
  }

  /// the directional value used by G2 region growing (manual, section 2 "G2 region growing"): the nodal value for K, H,
  /// k1 and k2, and the geodesic torsion along the edge for k12
  double directional_value(Curvature_type t, const Vector& direction) const
  {
    return t == Curvature_type::K12 ? geodesic_torsion(direction) : value(t);
  }

private:
  // cos and sin of the angle from max_direction() to `d` projected on the tangent plane
  bool principal_components(const Vector& d, double& c, double& s) const
  {
    const Vector u = max_direction(), v = min_direction();
    c = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
    s = d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
    const double l = std::sqrt(c * c + s * s);
    if(!(l > 0.)) return false;
    c /= l;
    s /= l;
    return true;
  }
};

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the curvature records of a mesh, one per (vertex, patch) pair, and one per side
 * where a sharp edge ends inside the patch (an open crease).
 *
 * Vertices are addressed by their index in the vertex index map and patches by their id.
 * The records of vertex `v` are `records()[i]` for `i` in `[first_record(v), first_record(v+1))`,
 * with `record_patch()[i]` their patch, in increasing patch order (a vertex on an open crease has
 * several records with one patch: `find()` returns the first).
 */
class Patch_curvatures
{
public:
  /// the record of vertex `v` in `patch`, or `nullptr` if `v` has no face in `patch`
  const Curvature_record* find(std::size_t v, std::size_t patch) const
  {
    for(std::size_t i = m_start[v]; i < m_start[v + 1]; ++i)
      if(m_patch[i] == patch) return &m_records[i];
    return nullptr;
  }
  /// the number of vertices
  std::size_t number_of_vertices() const { return m_start.empty() ? 0 : m_start.size() - 1; }
  /// the index of the first record of vertex `v` (records of `v` end at `first_record(v + 1)`)
  std::size_t first_record(std::size_t v) const { return m_start[v]; }
  /// all records, by vertex, then by patch
  const std::vector<Curvature_record>& records() const { return m_records; }
  /// the patch of each record
  const std::vector<std::uint32_t>& record_patch() const { return m_patch; }
  /// the number of records with `valid == false`
  std::size_t number_of_invalid_records() const
  {
    return std::size_t(std::count_if(m_records.begin(), m_records.end(),
                                     [](const Curvature_record& r) { return !r.valid; }));
  }

  /// \cond SKIP_IN_MANUAL
  std::vector<std::uint32_t> m_start; // records never exceed the corners, which fit in 32 bits
  std::vector<std::uint32_t> m_patch;
  std::vector<Curvature_record> m_records;
  /// \endcond
};

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_CURVATURE_RECORD_H
