// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The partition report (JSON) of `surface_partitioning partition --report`, of the interactive
// tool's export and of the Python module: input counts, parameters, and per patch its faces,
// area, parent G1 patch, curvature type and markers, and surface type with the fitted primitive.

#ifndef CGAL_SURFACE_PARTITIONING_IO_PARTITION_REPORT_H
#define CGAL_SURFACE_PARTITIONING_IO_PARTITION_REPORT_H

#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief what a report says about the run besides the partitioner's own state.
 */
struct Report_context
{
  std::string input_file;                  ///< the input's name, as given
  bool curvature_given = false;            ///< a curvature type restricted the automatic mode
  Curvature_type type = Curvature_type::MEAN; ///< that type
  std::vector<std::pair<std::string, double>> timings; ///< stage, seconds
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline std::string json_escape(const std::string& s)
{
  std::string o;
  for(char c : s)
  {
    if(c == '"' || c == '\\') { o += '\\'; o += c; }
    else if(static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
    else o += c;
  }
  return o;
}

inline void write_report_input(std::ostream& out, const Report_context& c, const Input_summary& in,
                               const Partition_statistics& st)
{
  out << "  \"input\": {\"file\": \"" << json_escape(c.input_file) << "\", \"format\": \"" << in.format
      << "\", \"volume_elements\": " << in.number_of_volume_elements
      << ", \"boundary_of_volume\": " << (in.from_volume ? "true" : "false")
      << ", \"ignored_elements\": " << in.number_of_ignored_elements << ", \"vertices\": " << in.number_of_points
      << ", \"faces\": " << in.number_of_polygons << ", \"triangles\": " << in.number_of_triangles
      << ", \"quads\": " << in.number_of_quads << ", \"other_polygons\": " << in.number_of_other_polygons
      << ", \"border_edges\": " << st.number_of_border_edges << ", \"non_manifold_edges\": " << in.number_of_non_manifold_edges
      << ", \"degenerate_faces\": " << st.number_of_degenerate_faces + in.number_of_dropped_faces
      << ", \"dropped_faces\": " << in.number_of_dropped_faces
      << ", \"reoriented_faces\": " << in.number_of_reoriented_faces
      << ", \"duplicated_vertices\": " << in.number_of_duplicated_vertices
      << ", \"isolated_vertices\": " << st.number_of_isolated_vertices << "},\n";
}

inline void write_report_parameters(std::ostream& out, const Report_context& c, const Hybrid_settings& s)
{
  out << "  \"parameters\": {\"g1_angle_deg\": " << s.dihedral_angle_threshold << ", \"planar\": "
      << (s.use_planar_regions ? "true" : "false") << ", \"planar_angle_deg\": " << s.planar_angle_threshold
      << ", \"g2\": \"" << g2_mode_name(s.mode) << "\", \"curvature\": \"" << (c.curvature_given ? curvature_type_name(c.type) : "auto")
      << "\", \"estimator\": \"" << curvature_estimator_name(s.estimator) << "\", \"bins\": " << s.number_of_bins
      << ", \"peak_concavity_ratio\": " << s.markers.peak_concavity_ratio
      << ", \"peak_population_ratio\": " << s.markers.peak_population_ratio
      << ", \"plateau_tolerance\": " << s.markers.plateau_tolerance
      << ", \"minimum_cluster_size\": " << s.rules.minimum_cluster_size
      << ", \"minimum_cluster_ratio\": " << s.rules.minimum_cluster_ratio << "},\n";
}

inline void write_report_surface(std::ostream& out, const Patch_surface& s)
{
  auto vec = [&out](const std::array<double, 3>& v) { out << '[' << v[0] << ", " << v[1] << ", " << v[2] << ']'; };
  auto num = [&out](double x) { if(std::isfinite(x)) out << x; else out << "null"; };
  out << "{\"type\": \"" << surface_type_name(s.type) << "\", \"median_k1\": " << s.median_k1
      << ", \"median_k2\": " << s.median_k2;
  if(s.type == Surface_type::PLANE) { out << ", \"normal\": "; vec(s.normal); out << ", \"point\": "; vec(s.point); }
  if(s.type == Surface_type::SPHERE) { out << ", \"center\": "; vec(s.point); }
  if(s.type == Surface_type::CYLINDER || s.type == Surface_type::TORUS) { out << ", \"axis\": "; vec(s.axis); out << ", \"axis_point\": "; vec(s.point); }
  if(s.type == Surface_type::CONE) { out << ", \"axis\": "; vec(s.axis); out << ", \"apex\": "; vec(s.point); out << ", \"half_angle_deg\": "; num(s.half_angle); }
  if(s.type == Surface_type::SPHERE || s.type == Surface_type::CYLINDER || s.type == Surface_type::TORUS) { out << ", \"radius\": "; num(s.radius); }
  if(s.type == Surface_type::TORUS) { out << ", \"major_radius\": "; num(s.major_radius); }
  if(s.type != Surface_type::FREEFORM) { out << ", \"rms_residual\": "; num(s.rms_residual); }
  out << '}';
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes the partition report as JSON: `input` (the counts of `in` and of the G1
 * stage), `parameters`, `g1_patches`, `patches` (one object per `Patch_summary`) and
 * `timings_s`.
 */
inline void write_partition_report(std::ostream& out, const Report_context& c, const Input_summary& in,
                                   const Hybrid_partitioner& partitioner)
{
  out.precision(10);
  out << "{\n";
  internal::write_report_input(out, c, in, partitioner.statistics());
  internal::write_report_parameters(out, c, partitioner.settings());
  out << "  \"g1_patches\": " << partitioner.number_of_g1_patches() << ",\n  \"patches\": [\n";
  const std::vector<Patch_summary> patches = partitioner.patch_summaries();
  for(std::size_t p = 0; p < patches.size(); ++p)
  {
    const Patch_summary& s = patches[p];
    out << "    {\"id\": " << p << ", \"faces\": " << s.number_of_faces << ", \"area\": " << s.area
        << ", \"g1_patch\": " << s.g1_patch << ", \"planar\": " << (s.planar ? "true" : "false")
        << ", \"curvature\": \"" << curvature_type_name(s.curvature) << "\", \"markers\": [";
    for(std::size_t i = 0; i < s.markers.size(); ++i) out << (i ? ", " : "") << s.markers[i];
    out << "], \"surface\": ";
    internal::write_report_surface(out, s.surface);
    out << '}' << (p + 1 < patches.size() ? "," : "") << "\n";
  }
  out << "  ],\n  \"timings_s\": {";
  for(std::size_t i = 0; i < c.timings.size(); ++i)
    out << (i ? ", " : "") << '"' << internal::json_escape(c.timings[i].first) << "\": " << c.timings[i].second;
  out << "}\n}\n";
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_PARTITION_REPORT_H
