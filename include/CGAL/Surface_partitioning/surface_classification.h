// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Beyond the paper: each patch is classified as plane, cylinder, cone, sphere, torus or
// freeform by the primitive that fits its nodes (the paper's Figure 3 reads the type from the
// nodal curvatures; see classify_patch), with the primitive's parameters: normal, radius,
// axis, apex, half angle.

#ifndef CGAL_SURFACE_PARTITIONING_SURFACE_CLASSIFICATION_H
#define CGAL_SURFACE_PARTITIONING_SURFACE_CLASSIFICATION_H

#include <CGAL/Surface_partitioning/internal/mesh_state.h>
#include <CGAL/Surface_partitioning/internal/primitive_fit.h>
#include <CGAL/Surface_partitioning/curvature_histogram.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the surface types of the report: the primitives of the paper's feature map (Figure 3)
 * and freeform.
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

// The signed distance of p to the primitive that `s` reports (0 for freeform).
inline double surface_distance(const Patch_surface& s, const Vec3& p)
{
  const Vec3 d = sub(p, s.point);
  const double along = dot(d, s.axis), across = norm(sub(d, scale(s.axis, along)));
  switch(s.type)
  {
    case Surface_type::PLANE: return dot(d, s.normal);
    case Surface_type::SPHERE: return norm(d) - s.radius;
    case Surface_type::CYLINDER: return across - s.radius;
    case Surface_type::CONE:
    {
      const double t = s.half_angle * CGAL_PI / 180.;
      return across * std::cos(t) - along * std::sin(t);
    }
    case Surface_type::TORUS: return std::hypot(across - s.major_radius, along) - s.radius;
    case Surface_type::FREEFORM: return 0.;
  }
  return 0.;
}

// What the classification reads from a patch: its nodes, the principal curvatures of its
// interior nodes, and its faces' centroids and normals.
struct Patch_samples
{
  std::vector<Vec3> points;            // the patch's nodes
  std::vector<Eigen::Vector3d> fit_points, fit_normals; // nodes with a valid record, and its normal: what the fits read
  std::vector<double> k1, k2;          // valid records, interior nodes preferred
  std::vector<Vec3> face_points, face_normals; // area-weighted face normals stand in for node normals
  Vec3 mean_normal{{0., 0., 0.}}, centroid{{0., 0., 0.}};
  double area = 0.;

  double rms_to(const std::function<double(const Vec3&)>& distance) const
  {
    double e = 0.;
    for(const Vec3& p : points)
    {
      const double d = distance(p);
      e += d * d;
    }
    return std::sqrt(e / double(points.size()));
  }
};

// How gather_node_samples() finds a patch's distinct nodes and its faces: by sorting them, or
// by marking them in bit sets of all the records and faces of the mesh. Both give the nodes
// in the order of their records (records are numbered vertex by vertex), hence the same samples.
enum class Node_gathering { AUTOMATIC, BY_SORTING, BY_MARKING };

// Nodes of the patch, interior ones (all faces in the patch) preferred for the curvatures:
// border nodes take in-between values. A patch with a good share of the mesh marks its records
// and faces in bit sets; a small one sorts them, which costs nothing in the mesh's size (the
// one patch of the 4M-face torus: sorting its corners and searching its faces took most of
// the 2.8 s of its classification).
inline void gather_node_samples(const Mesh_state& st, const std::vector<Index>& faces, Patch_samples& out,
                                Node_gathering how = Node_gathering::AUTOMATIC)
{
  const Face_graph_arrays& a = st.arrays;
  const std::vector<std::uint32_t>& record_start = st.curvatures.m_start;
  const std::size_t number_of_records = st.curvatures.m_records.size();
  std::size_t corners = 0;
  for(Index f : faces) corners += a.face_start[f + 1] - a.face_start[f];
  if(how == Node_gathering::AUTOMATIC)
    how = 16 * corners >= number_of_records + a.number_of_faces ? Node_gathering::BY_MARKING : Node_gathering::BY_SORTING;

  std::vector<std::uint32_t> interior_records, border_records;
  auto add_node = [&](Index v, std::uint32_t record, bool interior) {
    const Vec3 p = a.point(v);
    out.points.push_back(p);
    (interior ? interior_records : border_records).push_back(record);
    const Curvature_record& rec = st.curvatures.m_records[record];
    if(!rec.valid) return;
    const Vec3 n = rec.normal();
    out.fit_points.emplace_back(p[0], p[1], p[2]);
    out.fit_normals.emplace_back(n[0], n[1], n[2]);
  };
  if(how == Node_gathering::BY_MARKING)
  {
    std::vector<std::uint64_t> record_marked((number_of_records + 63) / 64, 0), face_marked((a.number_of_faces + 63) / 64, 0);
    auto marked = [](const std::vector<std::uint64_t>& bits, std::size_t i) { return (bits[i / 64] >> (i % 64)) & 1u; };
    for(Index f : faces)
    {
      face_marked[f / 64] |= std::uint64_t(1) << (f % 64);
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        record_marked[st.corner_record[c] / 64] |= std::uint64_t(1) << (st.corner_record[c] % 64);
    }
    Index v = 0; // the vertex of the records in turn
    for(std::size_t word = 0; word < record_marked.size(); ++word)
      for(std::size_t bit = 0; bit < 64 && (record_marked[word] >> bit) != 0; ++bit) // up to the highest bit set
      {
        if(((record_marked[word] >> bit) & 1u) == 0) continue;
        const std::uint32_t r = std::uint32_t(64 * word + bit);
        while(record_start[v + 1] <= r) ++v;
        bool interior = true;
        for(std::size_t i = a.vertex_start[v]; i < a.vertex_start[v + 1] && interior; ++i)
          interior = marked(face_marked, a.vertex_faces[i]) != 0;
        add_node(v, r, interior);
      }
  }
  else
  {
    std::vector<std::pair<Index, std::uint32_t>> node_records;
    node_records.reserve(corners);
    for(Index f : faces)
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        node_records.emplace_back(a.corner_vertex[c], st.corner_record[c]);
    std::sort(node_records.begin(), node_records.end());
    node_records.erase(std::unique(node_records.begin(), node_records.end()), node_records.end());
    std::vector<Index> sorted_faces(faces.begin(), faces.end());
    std::sort(sorted_faces.begin(), sorted_faces.end());
    for(const auto& x : node_records)
    {
      bool interior = true;
      for(std::size_t i = a.vertex_start[x.first]; i < a.vertex_start[x.first + 1] && interior; ++i)
        interior = std::binary_search(sorted_faces.begin(), sorted_faces.end(), a.vertex_faces[i]);
      add_node(x.first, x.second, interior);
    }
  }
  if(interior_records.size() < 6)
    interior_records.insert(interior_records.end(), border_records.begin(), border_records.end());
  for(std::uint32_t r : interior_records)
  {
    const Curvature_record& rec = st.curvatures.m_records[r];
    if(!rec.valid) continue;
    out.k1.push_back(rec.k1);
    out.k2.push_back(rec.k2);
  }
}

inline void gather_face_samples(const Mesh_state& st, const std::vector<Index>& faces, Patch_samples& out)
{
  const Face_graph_arrays& a = st.arrays;
  for(Index f : faces)
  {
    if(is_degenerate(st.normals[f])) continue;
    Vec3 c{0., 0., 0.};
    for(std::size_t k = a.face_start[f]; k < a.face_start[f + 1]; ++k) c = add(c, a.point(a.corner_vertex[k]));
    c = scale(c, 1. / double(a.degree(f)));
    out.face_points.push_back(c);
    out.face_normals.push_back(st.normals[f]);
    out.mean_normal = add(out.mean_normal, scale(st.normals[f], st.areas[f]));
    out.centroid = add(out.centroid, scale(c, st.areas[f]));
    out.area += st.areas[f];
  }
  if(out.area > 0.) out.centroid = scale(out.centroid, 1. / out.area);
}

// The Gauss-Newton steps by which the report's cylinders, cones and tori are refined from
// their algebraic fits (refine_fit; the automatic G2 mode's default too).
constexpr std::size_t report_refinement_steps = 3;
// A patch is reported as a primitive when the nodes' RMS distance to it is within this share
// of its mean edge length (session 25: 0.02, 0.05 and 0.1 gave 97.9, 96.5 and 94.0 % of the
// area of random coarse the CAD type, 97.8, 98.2 and 98.0 % of random medium; coarse B-spline
// faces fit cylinders within 0.05).
constexpr double report_fit_tolerance = 0.02;
// Fits within this share of the mean edge length pass through the nodes (to the file's
// precision, as G2's exact_primitive_residual); two of them are told apart by their normals.
constexpr double report_exact_residual = 1e-4;

// The parameters of a patch of type `type` from the least-squares fit of that kind
// (internal/primitive_fit.h, the fits of G2 too) to its nodes and their normals (the
// cylinder's axis from `cylinder_axis_normals` when given), and the RMS distance of all of
// its nodes to them. False when the fit fails.
inline bool fit_surface(const Patch_samples& x, Surface_type type, Patch_surface& s,
                        const std::vector<Eigen::Vector3d>* cylinder_axis_normals = nullptr)
{
  Fitted_primitive::Kind kind = Fitted_primitive::NONE;
  switch(type)
  {
    case Surface_type::PLANE: kind = Fitted_primitive::PLANE; break;
    case Surface_type::SPHERE: kind = Fitted_primitive::SPHERE; break;
    case Surface_type::CYLINDER: kind = Fitted_primitive::CYLINDER; break;
    case Surface_type::CONE: kind = Fitted_primitive::REVOLVED_LINE; break;
    case Surface_type::TORUS: kind = Fitted_primitive::REVOLVED_CIRCLE; break;
    case Surface_type::FREEFORM: return false;
  }
  const Fitted_primitive f = fit_primitive_of_kind(
    x.fit_points, kind == Fitted_primitive::CYLINDER && cylinder_axis_normals ? *cylinder_axis_normals : x.fit_normals,
    kind, report_refinement_steps);
  if(f.kind != kind) return false;
  auto unscaled = [&](const Eigen::Vector3d& q) { return to_vec(f.origin + f.scale * q); };
  s.type = type;
  switch(kind)
  {
    case Fitted_primitive::PLANE:
      s.normal = normalized(to_vec(f.a));
      if(dot(s.normal, x.mean_normal) < 0.) s.normal = scale(s.normal, -1.); // outward
      s.point = x.centroid;
      break;
    case Fitted_primitive::SPHERE:
      s.point = unscaled(f.c);
      s.radius = f.scale * f.r;
      break;
    case Fitted_primitive::CYLINDER:
    {
      s.axis = normalized(to_vec(f.a.cross(f.b)));
      const Vec3 on_axis = unscaled(f.centre2[0] * f.a + f.centre2[1] * f.b);
      s.point = add(on_axis, scale(s.axis, dot(sub(x.centroid, on_axis), s.axis))); // the axis point nearest the centroid
      s.radius = f.scale * f.r;
      break;
    }
    case Fitted_primitive::REVOLVED_LINE: // the meridian (distance from the axis, height) is a line
    {
      if(!(std::abs(f.normal2[1]) > 1e-12)) return false; // a plane across the axis, or a cylinder: no apex
      const double apex_height = f.mean2[1] + f.mean2[0] * f.normal2[0] / f.normal2[1];
      s.point = unscaled(f.c + apex_height * f.a);
      s.axis = normalized(to_vec(f.a));
      if(dot(sub(x.centroid, s.point), s.axis) < 0.) s.axis = scale(s.axis, -1.); // from the apex into the patch
      s.half_angle = std::atan2(std::abs(f.normal2[1]), std::abs(f.normal2[0])) * 180. / CGAL_PI;
      break;
    }
    case Fitted_primitive::REVOLVED_CIRCLE: // the meridian is a circle: the tube's
    {
      const Eigen::Vector2d tube_centre = f.mean2 + f.centre2;
      s.axis = normalized(to_vec(f.a));
      s.point = unscaled(f.c + tube_centre[1] * f.a);
      s.major_radius = f.scale * tube_centre[0];
      s.radius = f.scale * f.r;
      break;
    }
    case Fitted_primitive::NONE: return false;
  }
  s.rms_residual = x.rms_to([&](const Vec3& p) { return surface_distance(s, p); });
  return true;
}

// A freeform surface with the medians of `s` (a fit that failed leaves nothing else).
inline Patch_surface freeform(const Patch_surface& s)
{
  Patch_surface f;
  f.median_k1 = s.median_k1;
  f.median_k2 = s.median_k2;
  return f;
}

// The unit normal at p of the primitive that `s` reports, up to sign (zero for freeform).
inline Vec3 surface_normal(const Patch_surface& s, const Vec3& p)
{
  const Vec3 d = sub(p, s.point), radial = normalized(sub(d, scale(s.axis, dot(d, s.axis))));
  switch(s.type)
  {
    case Surface_type::PLANE: return s.normal;
    case Surface_type::SPHERE: return normalized(d);
    case Surface_type::CYLINDER: return radial;
    case Surface_type::CONE:
    {
      const double t = s.half_angle * CGAL_PI / 180.;
      return sub(scale(radial, std::cos(t)), scale(s.axis, std::sin(t)));
    }
    case Surface_type::TORUS: return normalized(sub(d, scale(radial, s.major_radius)));
    case Surface_type::FREEFORM: break;
  }
  return {0., 0., 0.};
}

// The mean of 1 - |cos| between the primitive's normals and the faces' own at their centroids.
inline double normal_disagreement(const Patch_surface& s, const Patch_samples& x)
{
  double sum = 0.;
  for(std::size_t i = 0; i < x.face_points.size(); ++i)
    sum += 1. - std::abs(dot(surface_normal(s, x.face_points[i]), normalized(x.face_normals[i])));
  return sum / double((std::max)(x.face_points.size(), std::size_t(1)));
}

// Whether `candidate`, a primitive with more parameters, fits clearly better than `best`: by
// half the RMS residual; or, when both pass through the nodes (within `exact`), by normals
// that agree with the faces' better, by 0.001 of the mean 1 - |cos| (2.6 degrees everywhere),
// as the fits of G2 tell exact fits apart (fits_better): the nodes of a CAD tessellation's
// hole wall lie on its two end circles, and so does a sphere, whose normals at the slivers'
// centroids tilt by 5 degrees on a wall half as high as its radius. G2's margin, 0.01, left
// 31 such walls of the tessellations spheres.
inline bool clearly_closer(const Patch_surface& candidate, const Patch_surface& best, double exact, const Patch_samples& x)
{
  if(best.rms_residual <= exact)
    return candidate.rms_residual <= exact && normal_disagreement(candidate, x) < normal_disagreement(best, x) - 0.001;
  return candidate.rms_residual < 0.5 * best.rms_residual;
}

inline double mean_edge_length(const Mesh_state& st, const std::vector<Index>& faces)
{
  const Face_graph_arrays& a = st.arrays;
  double sum = 0.;
  std::size_t edges = 0;
  for(Index f : faces)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c, ++edges)
      sum += norm(sub(a.point(a.corner_vertex[next_corner(a, f, c)]), a.point(a.corner_vertex[c])));
  return edges == 0 ? 0. : sum / double(edges);
}

// A patch's surface: the simplest primitive (plane, sphere, cylinder, cone, torus: by their
// numbers of parameters) whose RMS distance to the nodes is within `report_fit_tolerance` of
// the patch's mean edge length, a more complex one only where it fits clearly better
// (clearly_closer); freeform when none is within it. The cylinder is fitted with its axis from
// the nodes' estimated normals and from the faces' own (a hole wall's sharp ends tilt the
// nodes' normals along the axis; see fit_primitive). A patch of fewer than 6 nodes with an
// estimate is no fit: a plane (the mean normal through the centroid) when its curvatures are
// flat, else freeform.
inline Patch_surface classify_patch(const Mesh_state& st, const std::vector<Index>& faces)
{
  Patch_surface s;
  Patch_samples x;
  gather_node_samples(st, faces, x);
  gather_face_samples(st, faces, x);
  if(x.k1.empty() || x.face_points.empty() || !(x.area > 0.)) return s;
  s.median_k1 = quantile(x.k1, 0.5);
  s.median_k2 = quantile(x.k2, 0.5);
  if(x.fit_points.size() < 6)
  {
    Bounding_box box;
    for(const Vec3& p : x.points) box.add(p);
    const double flat = 0.05 / (std::max)(box.diagonal(), 1e-300); // a bend of under 3 degrees over the patch
    if((std::max)(std::abs(s.median_k1), std::abs(s.median_k2)) >= flat) return s;
    s.type = Surface_type::PLANE;
    s.normal = normalized(x.mean_normal);
    s.point = x.centroid;
    s.rms_residual = x.rms_to([&](const Vec3& p) { return surface_distance(s, p); });
    return s;
  }
  const double edge = mean_edge_length(st, faces), tolerance = report_fit_tolerance * edge,
               exact = report_exact_residual * edge;
  std::vector<Eigen::Vector3d> face_normals;
  for(const Vec3& n : x.face_normals) face_normals.push_back(to_eigen(normalized(n)));
  Patch_surface best = freeform(s);
  auto consider = [&](Surface_type type, const std::vector<Eigen::Vector3d>* axis_normals) {
    Patch_surface candidate = freeform(s);
    if(fit_surface(x, type, candidate, axis_normals) && candidate.rms_residual <= tolerance &&
       (best.type == Surface_type::FREEFORM || clearly_closer(candidate, best, exact, x)))
      best = candidate;
  };
  consider(Surface_type::PLANE, nullptr);
  consider(Surface_type::SPHERE, nullptr);
  consider(Surface_type::CYLINDER, nullptr);
  consider(Surface_type::CYLINDER, &face_normals);
  consider(Surface_type::CONE, nullptr);
  consider(Surface_type::TORUS, nullptr);
  return best;
}

} // namespace internal
/// \endcond

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_SURFACE_CLASSIFICATION_H
