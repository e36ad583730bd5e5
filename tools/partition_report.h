// The partition report (JSON) of `surface_partitioning partition --report` and of the
// interactive tool's export: input counts, parameters, and per patch its faces, area, parent
// G1 patch, curvature type and markers, and surface type with the fitted primitive.

#ifndef SURFACE_PARTITIONING_TOOLS_PARTITION_REPORT_H
#define SURFACE_PARTITIONING_TOOLS_PARTITION_REPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace Surface_partitioning_tool {

namespace SP = CGAL::Surface_partitioning;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

/// what the report says about the run besides the partitioner's own state
struct Report_context
{
  std::string input_file;
  std::string g2 = "auto";                 ///< auto, single or off
  bool curvature_given = false;            ///< --curvature restricted the automatic mode
  SP::Curvature_type type = SP::Curvature_type::MEAN;
  std::vector<std::pair<std::string, double>> timings; ///< stage, seconds
};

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

inline void write_partition_report(std::ostream& out, const Report_context& c, const SP::IO::Input_summary& in,
                                   const Mesh& mesh, const SP::Hybrid_partitioner& partitioner)
{
  const SP::Partition_statistics& st = partitioner.statistics();
  std::size_t border_edges = 0;
  for(auto e : mesh.edges()) border_edges += mesh.is_border(e);
  const std::size_t np = partitioner.number_of_patches();
  std::vector<std::size_t> faces(np, 0);
  std::vector<double> area(np, 0.);
  std::vector<char> planar(np, 1);
  const auto& mesh_labels = partitioner.face_patches();
  for(std::size_t f = 0; f < mesh_labels.size(); ++f)
  {
    ++faces[mesh_labels[f]];
    area[mesh_labels[f]] += partitioner.face_areas()[f];
    if(!partitioner.face_is_planar()[f]) planar[mesh_labels[f]] = 0;
  }
  out.precision(10);
  out << "{\n  \"input\": {\"file\": \"" << json_escape(c.input_file) << "\", \"format\": \"" << in.format
      << "\", \"volume_elements\": " << in.number_of_volume_elements
      << ", \"boundary_of_volume\": " << (in.from_volume ? "true" : "false")
      << ", \"ignored_elements\": " << in.number_of_ignored_elements << ", \"vertices\": " << in.number_of_points
      << ", \"faces\": " << in.number_of_polygons << ", \"triangles\": " << in.number_of_triangles
      << ", \"quads\": " << in.number_of_quads << ", \"other_polygons\": " << in.number_of_other_polygons
      << ", \"border_edges\": " << border_edges << ", \"non_manifold_edges\": " << in.number_of_non_manifold_edges
      << ", \"degenerate_faces\": " << st.number_of_degenerate_faces + in.number_of_dropped_faces
      << ", \"dropped_faces\": " << in.number_of_dropped_faces
      << ", \"reoriented_faces\": " << in.number_of_reoriented_faces
      << ", \"duplicated_vertices\": " << in.number_of_duplicated_vertices
      << ", \"isolated_vertices\": " << st.number_of_isolated_vertices << "},\n";
  const SP::Hybrid_settings& s = partitioner.settings();
  out << "  \"parameters\": {\"g1_angle_deg\": " << s.dihedral_angle_threshold << ", \"planar\": "
      << (s.use_planar_regions ? "true" : "false") << ", \"planar_angle_deg\": " << s.planar_angle_threshold
      << ", \"g2\": \"" << c.g2 << "\", \"curvature\": \"" << (c.curvature_given ? SP::curvature_type_name(c.type) : "auto")
      << "\", \"estimator\": \"" << SP::curvature_estimator_name(s.estimator) << "\", \"bins\": " << s.number_of_bins
      << ", \"peak_concavity_ratio\": " << s.markers.peak_concavity_ratio
      << ", \"peak_population_ratio\": " << s.markers.peak_population_ratio
      << ", \"plateau_tolerance\": " << s.markers.plateau_tolerance
      << ", \"minimum_cluster_size\": " << s.rules.minimum_cluster_size
      << ", \"minimum_cluster_ratio\": " << s.rules.minimum_cluster_ratio << "},\n";
  out << "  \"g1_patches\": " << partitioner.number_of_g1_patches() << ",\n  \"patches\": [\n";
  for(std::size_t p = 0; p < np; ++p)
  {
    out << "    {\"id\": " << p << ", \"faces\": " << faces[p] << ", \"area\": " << area[p]
        << ", \"g1_patch\": " << partitioner.parent_g1_patch(p) << ", \"planar\": " << (planar[p] ? "true" : "false")
        << ", \"curvature\": \"" << SP::curvature_type_name(partitioner.patch_marker_type(p)) << "\", \"markers\": [";
    const auto& mk = partitioner.patch_markers(p);
    for(std::size_t i = 0; i < mk.size(); ++i) out << (i ? ", " : "") << mk[i];
    const SP::Patch_surface s = partitioner.surface(p);
    auto vec = [&out](const std::array<double, 3>& v) { out << '[' << v[0] << ", " << v[1] << ", " << v[2] << ']'; };
    auto num = [&out](double x) { if(std::isfinite(x)) out << x; else out << "null"; };
    out << "], \"surface\": {\"type\": \"" << SP::surface_type_name(s.type) << "\", \"median_k1\": " << s.median_k1
        << ", \"median_k2\": " << s.median_k2;
    if(s.type == SP::Surface_type::PLANE) { out << ", \"normal\": "; vec(s.normal); out << ", \"point\": "; vec(s.point); }
    if(s.type == SP::Surface_type::SPHERE) { out << ", \"center\": "; vec(s.point); }
    if(s.type == SP::Surface_type::CYLINDER || s.type == SP::Surface_type::TORUS) { out << ", \"axis\": "; vec(s.axis); out << ", \"axis_point\": "; vec(s.point); }
    if(s.type == SP::Surface_type::CONE) { out << ", \"axis\": "; vec(s.axis); out << ", \"apex\": "; vec(s.point); out << ", \"half_angle_deg\": "; num(s.half_angle); }
    if(s.type == SP::Surface_type::SPHERE || s.type == SP::Surface_type::CYLINDER || s.type == SP::Surface_type::TORUS) { out << ", \"radius\": "; num(s.radius); }
    if(s.type == SP::Surface_type::TORUS) { out << ", \"major_radius\": "; num(s.major_radius); }
    if(s.type != SP::Surface_type::FREEFORM && s.type != SP::Surface_type::TORUS) { out << ", \"rms_residual\": "; num(s.rms_residual); }
    out << "}}" << (p + 1 < np ? "," : "") << "\n";
  }
  out << "  ],\n  \"timings_s\": {";
  for(std::size_t i = 0; i < c.timings.size(); ++i)
    out << (i ? ", " : "") << '"' << c.timings[i].first << "\": " << c.timings[i].second;
  out << "}\n}\n";
}

} // namespace Surface_partitioning_tool

#endif // SURFACE_PARTITIONING_TOOLS_PARTITION_REPORT_H
