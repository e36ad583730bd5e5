// The JSON API of `surface_partitioning serve`, without sockets: one session holds the mesh
// and a Hybrid_partitioner, and `handle()` answers one request. The HTTP server only forwards
// requests here, and the tests call `handle()` directly. There is no partitioning logic in
// this file: every answer comes from the partitioner.
//
//   GET  /api/mesh                       vertices, faces, G1 edges, labels, patches
//   GET  /api/patches                    labels and patches
//   GET  /api/histogram?patch=P&type=T   the histogram of a patch, with its spline and automatic markers
//   POST /api/preview  {"patch","type","markers"}   the split, not applied: one sub-patch per face of the patch
//   POST /api/apply    {"patch","type","markers"}   applies that split
//   POST /api/undo, /api/redo
//   GET  /api/export?format=labels|ply|report

#ifndef SURFACE_PARTITIONING_TOOLS_INTERACTIVE_SESSION_H
#define SURFACE_PARTITIONING_TOOLS_INTERACTIVE_SESSION_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/histogram_io.h>
#include <CGAL/Surface_partitioning/IO/partition_report.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace Surface_partitioning_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
using CGAL::Surface_partitioning::IO::Report_context;

struct Http_response
{
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

class Interactive_session
{
public:
  typedef std::map<std::string, std::string> Query;

  Interactive_session(Report_context context, Mesh mesh, CGAL::Surface_partitioning::IO::Input_summary input,
                      CGAL::Surface_partitioning::Hybrid_partitioner partitioner)
    : m_context(std::move(context)), m_mesh(std::move(mesh)), m_input(std::move(input)), m_partitioner(std::move(partitioner))
  {}

  const CGAL::Surface_partitioning::Hybrid_partitioner& partitioner() const { return m_partitioner; }

  /// answers one request; never throws
  Http_response handle(const std::string& method, const std::string& path, const Query& query, const std::string& body)
  {
    try
    {
      if(method == "GET" && path == "/api/mesh") return json(mesh_json());
      if(method == "GET" && path == "/api/patches") return json(patches_json());
      if(method == "GET" && path == "/api/histogram") return json(histogram_json(query));
      if(method == "POST" && path == "/api/preview") return json(preview_json(parse(body)));
      if(method == "POST" && path == "/api/apply")
      {
        const nlohmann::json request = parse(body);
        m_partitioner.apply(preview_of(request));
        return json(patches_json());
      }
      if(method == "POST" && (path == "/api/undo" || path == "/api/redo"))
      {
        const bool done = path == "/api/undo" ? m_partitioner.undo() : m_partitioner.redo();
        nlohmann::json j = patches_json();
        j["changed"] = done;
        return json(j);
      }
      if(method == "GET" && path == "/api/export") return export_response(query);
      if(path.compare(0, 5, "/api/") == 0) return error(404, "no endpoint " + method + " " + path);
      return error(404, "not found: " + path);
    }
    catch(const Bad_request& e) { return error(400, e.what()); }
    catch(const CGAL::Surface_partitioning::Invalid_input& e) { return error(400, e.what()); }
    catch(const nlohmann::json::exception& e) { return error(400, std::string("bad request: ") + e.what()); }
    catch(const std::exception& e) { return error(500, e.what()); }
  }

private:
  struct Bad_request : std::runtime_error { using std::runtime_error::runtime_error; };
  typedef CGAL::Surface_partitioning::Curvature_type Curvature_type;

  static Http_response json(const nlohmann::json& j) { return {200, "application/json", j.dump()}; }
  static Http_response error(int status, const std::string& message)
  {
    return {status, "application/json", nlohmann::json{{"error", message}}.dump()};
  }

  static nlohmann::json parse(const std::string& body)
  {
    nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
    if(j.is_discarded()) throw Bad_request("the request body is not valid JSON");
    if(!j.is_object()) throw Bad_request("the request body must be a JSON object");
    return j;
  }

  std::size_t patch_of(const nlohmann::json& value) const
  {
    long long p = -1;
    if(value.is_number_integer()) p = value.get<long long>();
    else if(value.is_string())
    {
      const std::string s = value.get<std::string>();
      char* end = nullptr;
      p = std::strtoll(s.c_str(), &end, 10);
      if(s.empty() || *end != '\0') p = -1;
    }
    if(p < 0 || std::size_t(p) >= m_partitioner.number_of_patches())
      throw Bad_request("patch must be an integer in [0, " + std::to_string(m_partitioner.number_of_patches()) + ")");
    return std::size_t(p);
  }

  static Curvature_type type_of(const nlohmann::json& value)
  {
    Curvature_type t;
    if(!value.is_string() || !CGAL::Surface_partitioning::parse_curvature_type(value.get<std::string>(), t))
      throw Bad_request("type must be one of gaussian, mean, k1, k2, k12");
    return t;
  }

  CGAL::Surface_partitioning::G2_preview preview_of(const nlohmann::json& request) const
  {
    if(!request.contains("patch") || !request.contains("type") || !request.contains("markers"))
      throw Bad_request("expected {\"patch\": P, \"type\": T, \"markers\": [x, ...]}");
    const nlohmann::json& m = request["markers"];
    if(!m.is_array()) throw Bad_request("markers must be an array of numbers");
    std::vector<double> markers;
    for(const auto& x : m)
    {
      if(!x.is_number()) throw Bad_request("markers must be an array of numbers");
      markers.push_back(x.get<double>());
    }
    if(markers.size() > 1000) throw Bad_request("at most 1000 markers");
    return m_partitioner.preview(patch_of(request["patch"]), type_of(request["type"]), markers);
  }

  nlohmann::json preview_json(const nlohmann::json& request) const
  {
    CGAL::Real_timer t;
    t.start();
    const CGAL::Surface_partitioning::G2_preview p = preview_of(request);
    t.stop();
    // sub-patches in the order of the patch's faces (increasing face index), as the page knows them
    return {{"patch", p.patch}, {"type", CGAL::Surface_partitioning::curvature_type_name(p.type)}, {"markers", p.markers},
            {"number_of_sub_patches", p.number_of_sub_patches}, {"sub_patch", p.sub_patch}, {"elapsed_ms", 1000. * t.time()}};
  }

  // the library's histogram JSON, with the patch
  nlohmann::json histogram_json(const Query& q) const
  {
    const auto p = q.find("patch"), t = q.find("type");
    if(p == q.end() || t == q.end()) throw Bad_request("expected ?patch=P&type=T");
    const std::size_t patch = patch_of(p->second);
    std::ostringstream out;
    CGAL::Surface_partitioning::IO::write_histogram_json(out, m_partitioner.histogram(patch, type_of(t->second)));
    nlohmann::json j = nlohmann::json::parse(out.str());
    j["patch"] = patch;
    return j;
  }

  nlohmann::json patches_json() const
  {
    nlohmann::json patches = nlohmann::json::array();
    const auto summaries = m_partitioner.patch_summaries();
    for(std::size_t p = 0; p < summaries.size(); ++p)
    {
      const CGAL::Surface_partitioning::Patch_summary& s = summaries[p];
      patches.push_back({{"id", p}, {"faces", s.number_of_faces}, {"area", s.area}, {"g1_patch", s.g1_patch},
                         {"curvature", CGAL::Surface_partitioning::curvature_type_name(s.curvature)},
                         {"markers", s.markers}, {"surface", CGAL::Surface_partitioning::surface_type_name(s.surface.type)}});
    }
    return {{"labels", m_partitioner.face_patches()}, {"patches", patches}, {"number_of_patches", summaries.size()}};
  }

  nlohmann::json mesh_json() const
  {
    std::vector<float> xyz;
    xyz.reserve(3 * num_vertices(m_mesh));
    for(auto v : m_mesh.vertices())
    {
      const auto& p = m_mesh.point(v);
      xyz.push_back(float(p.x()));
      xyz.push_back(float(p.y()));
      xyz.push_back(float(p.z()));
    }
    std::vector<std::uint32_t> corners, offsets{0};
    for(auto f : m_mesh.faces())
    {
      for(auto v : vertices_around_face(m_mesh.halfedge(f), m_mesh)) corners.push_back(std::uint32_t(v));
      offsets.push_back(std::uint32_t(corners.size()));
    }
    std::vector<std::uint32_t> g1_edges;
    for(const auto& e : m_partitioner.g1_boundary_edges())
    {
      g1_edges.push_back(std::uint32_t(e[0]));
      g1_edges.push_back(std::uint32_t(e[1]));
    }
    nlohmann::json j = patches_json();
    j["file"] = m_context.input_file;
    j["vertices"] = xyz;
    j["face_corners"] = corners;
    j["face_offsets"] = offsets;
    j["g1_edges"] = g1_edges;
    j["g1_labels"] = m_partitioner.face_g1_patches();
    j["number_of_g1_patches"] = m_partitioner.number_of_g1_patches();
    return j;
  }

  std::vector<long> input_order_labels() const
  {
    const std::vector<std::size_t> labels(m_partitioner.face_patches().begin(), m_partitioner.face_patches().end());
    return CGAL::Surface_partitioning::IO::labels_in_input_order(m_input, labels);
  }

  Http_response export_response(const Query& q) const
  {
    const auto f = q.find("format");
    const std::string format = f == q.end() ? "" : f->second;
    if(format == "labels")
    {
      std::string text;
      for(long l : input_order_labels()) { text += std::to_string(l); text += '\n'; }
      return {200, "text/plain", text};
    }
    if(format == "report")
    {
      std::ostringstream out;
      CGAL::Surface_partitioning::IO::write_partition_report(out, m_context, m_input, m_partitioner);
      return {200, "application/json", out.str()};
    }
    if(format == "ply")
    {
      std::ostringstream out(std::ios::out | std::ios::binary);
      CGAL::Surface_partitioning::IO::write_partitioned_mesh(out, "ply", m_input, input_order_labels());
      const std::string bytes = out.str();
      return {200, "application/octet-stream", bytes};
    }
    throw Bad_request("format must be labels, ply or report");
  }

  Report_context m_context;
  Mesh m_mesh;
  CGAL::Surface_partitioning::IO::Input_summary m_input;
  CGAL::Surface_partitioning::Hybrid_partitioner m_partitioner;
};

} // namespace Surface_partitioning_tool

#endif // SURFACE_PARTITIONING_TOOLS_INTERACTIVE_SESSION_H
