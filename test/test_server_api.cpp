// The interactive tool's API handlers, called directly (no sockets): answers, state changes,
// and a 4xx with a message for every malformed request.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "../tools/interactive_session.h"

#include <nlohmann/json.hpp>

namespace SP = CGAL::Surface_partitioning;
namespace tool = Surface_partitioning_tool;
using nlohmann::json;

namespace {

tool::Interactive_session make_session(SP::G2_mode mode = SP::G2_mode::OFF)
{
  const std::string input = std::string(SP_EXAMPLE_DATA_DIR) + "/plate_holes.off";
  tool::Mesh mesh;
  SP::IO::Input_summary in = SP::IO::read_polygon_mesh_in_order(input, mesh);
  SP::Hybrid_partitioner p(mesh, SP::parameters::g2_mode(mode));
  return tool::Interactive_session(tool::Report_context{input, false, SP::Curvature_type::MEAN, {}}, std::move(mesh),
                                   std::move(in), std::move(p));
}

json get(tool::Interactive_session& s, const std::string& path, const tool::Interactive_session::Query& q = {}, int status = 200)
{
  const tool::Http_response r = s.handle("GET", path, q, "");
  INFO(path << ": " << r.body.substr(0, 200));
  REQUIRE(r.status == status);
  return json::parse(r.body);
}

json post(tool::Interactive_session& s, const std::string& path, const std::string& body, int status = 200)
{
  const tool::Http_response r = s.handle("POST", path, {}, body);
  INFO(path << " " << body << ": " << r.body.substr(0, 200));
  REQUIRE(r.status == status);
  return json::parse(r.body);
}

} // namespace

TEST_CASE("mesh, histogram, preview, apply, undo, redo, export", "[server]")
{
  tool::Interactive_session s = make_session();
  const json mesh = get(s, "/api/mesh");
  const std::size_t faces = mesh["face_offsets"].size() - 1;
  CHECK(faces == mesh["labels"].size());
  CHECK(mesh["vertices"].size() % 3 == 0);
  CHECK(mesh["g1_edges"].size() % 2 == 0);
  CHECK(mesh["g1_edges"].size() > 0);
  const std::size_t n0 = mesh["number_of_patches"];
  CHECK(n0 == s.partitioner().number_of_g1_patches()); // --g2 off: patches are G1 patches

  // the histogram with automatic markers, and a preview with them that matches the partitioner
  const json h = get(s, "/api/histogram", {{"patch", "1"}, {"type", "mean"}});
  CHECK(h["counts"].size() == 50);
  CHECK(h["spline_x"].size() == h["spline_y"].size());
  REQUIRE(!h["markers"].empty());
  const json request = {{"patch", 1}, {"type", "mean"}, {"markers", h["markers"]}};
  const json p = post(s, "/api/preview", request.dump());
  const SP::G2_preview direct = s.partitioner().preview(1, SP::Curvature_type::MEAN, h["markers"].get<std::vector<double>>());
  CHECK(p["number_of_sub_patches"] == direct.number_of_sub_patches);
  CHECK(p["sub_patch"].get<std::vector<std::size_t>>() == direct.sub_patch);
  CHECK(direct.number_of_sub_patches >= 2);

  const json applied = post(s, "/api/apply", request.dump());
  CHECK(applied["number_of_patches"] == n0 + direct.number_of_sub_patches - 1);
  CHECK(post(s, "/api/undo", "")["number_of_patches"] == n0);
  CHECK(post(s, "/api/undo", "")["changed"] == false);
  CHECK(post(s, "/api/redo", "")["number_of_patches"] == n0 + direct.number_of_sub_patches - 1);

  const tool::Http_response labels = s.handle("GET", "/api/export", {{"format", "labels"}}, "");
  CHECK(labels.status == 200);
  CHECK(std::count(labels.body.begin(), labels.body.end(), '\n') == long(faces));
  const tool::Http_response ply = s.handle("GET", "/api/export", {{"format", "ply"}}, "");
  CHECK(ply.status == 200);
  CHECK(ply.body.compare(0, 4, "ply\n") == 0);
  const json report = json::parse(s.handle("GET", "/api/export", {{"format", "report"}}, "").body);
  CHECK(report["patches"].size() == n0 + direct.number_of_sub_patches - 1);
}

TEST_CASE("malformed requests get a 4xx and a message, and change nothing", "[server][bad-input]")
{
  tool::Interactive_session s = make_session();
  const std::size_t n0 = s.partitioner().number_of_patches();
  for(const std::string body : {"", "{", "[1,2]", "null", "{\"patch\": 1}", "{\"patch\": -1, \"type\": \"mean\", \"markers\": []}",
                                "{\"patch\": 99999, \"type\": \"mean\", \"markers\": []}", "{\"patch\": 1.5, \"type\": \"mean\", \"markers\": []}",
                                "{\"patch\": 1, \"type\": \"curly\", \"markers\": []}", "{\"patch\": 1, \"type\": \"mean\", \"markers\": 3}",
                                "{\"patch\": 1, \"type\": \"mean\", \"markers\": [\"a\"]}", "{\"patch\": 1, \"type\": \"mean\", \"markers\": [0.02, 0.01]}",
                                "{\"patch\": 1, \"type\": \"mean\", \"markers\": [0.01, 0.01]}"})
  {
    const json e1 = post(s, "/api/preview", body, 400);
    CHECK(e1.contains("error"));
    post(s, "/api/apply", body, 400);
  }
  CHECK(s.partitioner().number_of_patches() == n0);
  get(s, "/api/histogram", {{"patch", "x"}, {"type", "mean"}}, 400);
  get(s, "/api/histogram", {{"patch", "1"}}, 400);
  get(s, "/api/histogram", {{"patch", "100"}, {"type", "k1"}}, 400);
  get(s, "/api/export", {{"format", "docx"}}, 400);
  get(s, "/api/nothing", {}, 404);
  CHECK(s.handle("DELETE", "/api/mesh", {}, "").status == 404);
}
