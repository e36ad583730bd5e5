// surface_partitioning: the command-line tool over the Surface_partitioning headers.
//
//   surface_partitioning partition INPUT [-o OUTPUT] [--labels FILE] [--report FILE]
//   surface_partitioning partition INPUT... --out-dir DIR [--out-format EXT] [-j N]   (many files)
//                        [--g1-angle DEG] [--planar] [--planar-angle DEG] [--g2 auto|single|off]
//                        [--curvature TYPE] [--bins N] [--markers P:x1,x2,...] [--estimator E] [--quiet]
//   surface_partitioning curvature INPUT -o FILE [--estimator quadric|quartic|jet2|jet4] [--g1-angle DEG]
//   surface_partitioning histogram INPUT --patch P [--curvature TYPE] [--bins N] [--g1-angle DEG] -o FILE.json|FILE.svg
//
// Exit status: 0 success, 1 bad input (the message names the file and the problem), 2 bad usage.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>

#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>
#include <CGAL/Surface_partitioning/IO/histogram_io.h>
#include <CGAL/Surface_partitioning/IO/partition_report.h>

#include "interactive_session.h"

#include <httplib.h>

#include <mutex>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace SP = CGAL::Surface_partitioning;
namespace tool = Surface_partitioning_tool;
using tool::Mesh;

namespace {

struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };

// "a|b|c" of a list of names
template <typename Names>
std::string alternatives(const Names& names)
{
  std::string text;
  for(const std::string& n : names) text += (text.empty() ? "" : "|") + n;
  return text;
}

std::string usage_text()
{
  std::vector<std::string> outputs, types;
  for(const SP::IO::Mesh_format& f : SP::IO::mesh_formats())
    if(f.writable()) outputs.push_back(f.extension);
  for(std::size_t t = 0; t < SP::number_of_curvature_types; ++t)
    types.push_back(SP::curvature_type_name(SP::Curvature_type(t)));
  const std::string type_list = alternatives(types);
  return "usage:\n"
         "  surface_partitioning partition INPUT [-o OUTPUT" + alternatives(outputs) + "] [--labels FILE] [--report FILE.json]\n"
         "  surface_partitioning partition INPUT... --out-dir DIR [--out-format EXT] [-j N]\n"
         "                       [--g1-angle DEG] [--planar] [--planar-angle DEG] [--g2 auto|single|off]\n"
         "                       [--curvature " + type_list + "] [--bins N] [--markers P:x1,x2,...]\n"
         "                       [--estimator quadric|quartic|jet2|jet4] [--quiet]\n"
         "  surface_partitioning curvature INPUT -o FILE [--estimator quadric|quartic|jet2|jet4] [--g1-angle DEG]\n"
         "  surface_partitioning serve INPUT [--port N (8080; 0: any)] [--host H (127.0.0.1)] [--web-dir DIR] [partition options]\n"
         "  surface_partitioning histogram INPUT --patch P [--curvature TYPE] [--bins N] [--g1-angle DEG] -o FILE.json|FILE.svg\n"
         "Many inputs: each is partitioned with the same options, N files at a time (-j, default 1), into\n"
         "DIR/NAME.EXT (EXT: --out-format, else the input's own extension when it is written, else .vtu);\n"
         "a bad file gives its error line, the others are still written, and the exit status is 1.\n"
         "Patch ids P of --markers and --patch are G1 patch ids. Formats (INPUT: in; OUTPUT: out; the\n"
         "boundary of volume elements is the surface of a finite element mesh):\n" +
         SP::IO::format_table_text();
}

extern "C" void on_signal(int sig)
{
  for(const std::string& f : SP::IO::internal::pending_temporary_files()) std::remove(f.c_str());
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

double parse_number(const std::string& opt, const std::string& s)
{
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if(s.empty() || *end != '\0' || !std::isfinite(v)) throw Usage_error(opt + ": not a number: '" + s + "'");
  return v;
}

std::size_t parse_count(const std::string& opt, const std::string& s)
{
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if(s.empty() || *end != '\0' || v < 0) throw Usage_error(opt + ": not a non-negative integer: '" + s + "'");
  return std::size_t(v);
}

struct Options
{
  std::string command, input, output, labels, report;
  std::vector<std::string> more_inputs; // `partition INPUT... --out-dir DIR`
  std::string out_dir, out_format;
  std::size_t jobs = 1;
  SP::Partition_options pipeline; // the partition options, as the library reads them
  bool quiet = false;
  long patch = -1;
  int port = 8080;
  std::string host = "127.0.0.1", web_dir = SP_WEB_DIR;
};

Options parse(int argc, char** argv)
{
  if(argc < 2) throw Usage_error("missing command");
  Options o;
  o.command = argv[1];
  if(o.command == "-h" || o.command == "--help") { std::cout << usage_text(); std::exit(0); }
  if(o.command != "partition" && o.command != "curvature" && o.command != "histogram" && o.command != "serve")
    throw Usage_error("unknown command '" + o.command + "'");
  const bool partition_like = o.command == "partition" || o.command == "serve";
  for(int i = 2; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw Usage_error(a + " needs a value");
      return argv[++i];
    };
    if(a == "-o") o.output = value();
    else if(a == "--out-dir" && o.command == "partition") o.out_dir = value();
    else if(a == "--out-format" && o.command == "partition") o.out_format = value();
    else if(a == "-j" && o.command == "partition")
    {
      o.jobs = parse_count(a, value());
      if(o.jobs == 0) throw Usage_error("-j must be at least 1");
    }
    else if(a == "--labels" && o.command == "partition") o.labels = value();
    else if(a == "--report" && o.command == "partition") o.report = value();
    else if(a == "--g1-angle") o.pipeline.g1_angle = parse_number(a, value());
    else if(a == "--planar" && partition_like) o.pipeline.planar = true;
    else if(a == "--planar-angle" && partition_like) o.pipeline.planar_angle = parse_number(a, value());
    else if(a == "--g2" && partition_like)
    {
      if(!SP::parse_g2_mode(value(), o.pipeline.g2)) throw Usage_error("--g2 must be auto, single or off");
    }
    else if(a == "--curvature" && o.command != "curvature")
    {
      const std::string t = value();
      if(!SP::parse_curvature_type(t, o.pipeline.curvature)) throw Usage_error("--curvature: unknown type '" + t + "'");
      o.pipeline.curvature_given = true;
    }
    else if(a == "--estimator")
    {
      const std::string e = value();
      if(!SP::parse_curvature_estimator(e, o.pipeline.estimator)) throw Usage_error("--estimator: unknown estimator '" + e + "'");
    }
    else if(a == "--bins" && o.command != "curvature") o.pipeline.bins = parse_count(a, value());
    else if(a == "--patch" && o.command == "histogram") o.patch = long(parse_count(a, value()));
    else if(a == "--markers" && partition_like)
    {
      const std::string v = value();
      const std::size_t colon = v.find(':');
      if(colon == std::string::npos) throw Usage_error("--markers must be P:x1,x2,...");
      const std::size_t p = parse_count(a, v.substr(0, colon));
      std::vector<double> xs;
      std::stringstream ss(v.substr(colon + 1));
      for(std::string item; std::getline(ss, item, ',');) xs.push_back(parse_number(a, item));
      o.pipeline.markers[p] = xs;
    }
    else if(a == "--quiet") o.quiet = true;
    else if(a == "--port" && o.command == "serve")
    {
      const std::size_t port = parse_count(a, value());
      if(port > 65535) throw Usage_error("--port must be in [0, 65535] (0: any free port)");
      o.port = int(port);
    }
    else if(a == "--host" && o.command == "serve") o.host = value();
    else if(a == "--web-dir" && o.command == "serve") o.web_dir = value();
    else if(!a.empty() && a[0] == '-') throw Usage_error("unknown option '" + a + "' for " + o.command);
    else if(o.input.empty()) o.input = a;
    else if(o.command == "partition") o.more_inputs.push_back(a);
    else throw Usage_error("unexpected argument '" + a + "'");
  }
  if(o.input.empty()) throw Usage_error("missing INPUT");
  if(!o.more_inputs.empty() && o.out_dir.empty()) throw Usage_error("several inputs need --out-dir DIR");
  if(!o.out_dir.empty() && (!o.output.empty() || !o.labels.empty() || !o.report.empty()))
    throw Usage_error("--out-dir names the outputs itself: no -o, --labels or --report with it");
  if(o.out_dir.empty() && (!o.out_format.empty() || o.jobs != 1)) throw Usage_error("--out-format and -j go with --out-dir");
  if(!o.out_format.empty())
  {
    if(o.out_format[0] != '.') o.out_format = "." + o.out_format;
    const SP::IO::Mesh_format* f = SP::IO::find_mesh_format(o.out_format);
    if(f == nullptr || !f->writable()) throw Usage_error("--out-format: " + o.out_format + " is not written (" + SP::IO::format_extensions(true) + ")");
  }
  if((o.command == "curvature" || o.command == "histogram") && o.output.empty()) throw Usage_error("-o FILE is required");
  if(o.command == "histogram" && o.patch < 0) throw Usage_error("--patch P is required");
  if(o.pipeline.bins < 3) throw Usage_error("--bins must be at least 3");
  for(double d : {o.pipeline.g1_angle, o.pipeline.planar_angle})
    if(d < 0. || d > 180.) throw Usage_error("angles must be in [0, 180] degrees");
  return o;
}

// Times the stages of `partition` (read, G1, curvatures, planar, G2, write) for the report's
// `timings_s`, and shows them: on a terminal, one stderr line rewritten in place as each
// stage starts and ends; elsewhere, a line for each stage slower than 1 s; nothing with --quiet.
struct Stage_clock
{
  enum class Display { NONE, SLOW_STAGES, PROGRESS_LINE };
  Display display = Display::NONE;
  std::vector<std::pair<std::string, double>> stages;
  std::string current;
  CGAL::Real_timer timer;
  bool ended = false;

  ~Stage_clock()
  {
    if(display == Display::PROGRESS_LINE && !ended) std::cerr << "\n"; // an error message follows on its own line
  }

  void start(const std::string& stage)
  {
    finish();
    current = stage;
    timer.reset();
    timer.start();
    if(display == Display::PROGRESS_LINE)
      std::cerr << "\rsurface_partitioning: " << finished() << (stages.empty() ? "" : ", ") << current << " ...\x1b[K"
                << std::flush;
  }
  void finish()
  {
    if(current.empty()) return;
    timer.stop();
    stages.emplace_back(current, timer.time());
    if(display == Display::SLOW_STAGES && timer.time() > 1.)
      std::cerr << "surface_partitioning: " << current << " took " << timer.time() << " s\n";
    current.clear();
  }
  void end()
  {
    finish();
    ended = true;
    if(display == Display::PROGRESS_LINE) std::cerr << "\rsurface_partitioning: " << finished() << "\x1b[K\n" << std::flush;
  }
  std::string finished() const
  {
    std::string text;
    for(const auto& s : stages)
    {
      char t[32];
      std::snprintf(t, sizeof t, " %.2f s", s.second);
      text += (text.empty() ? "" : ", ") + s.first + t;
    }
    return text;
  }
};

// The pipeline of the options (the library's make_hybrid_partitioner()), timed by `clock`;
// errors name the input. MeshArgument: `const Mesh&`, or `Mesh` (moved in) when the caller
// no longer needs the mesh.
template <typename MeshArgument>
SP::Hybrid_partitioner partition(const std::string& input, SP::Partition_options options, MeshArgument&& mesh,
                                 Stage_clock* clock = nullptr)
{
  if(clock)
    options.stage_callback = [clock](const char* stage) {
      if(std::string(stage) == "done") clock->finish();
      else clock->start(stage);
    };
  try { return SP::make_hybrid_partitioner(std::forward<MeshArgument>(mesh), options); }
  catch(const SP::Invalid_input& e) { throw SP::Invalid_input(input + ": " + e.what()); }
}

// The interactive tool: the page in --web-dir and the JSON API of Interactive_session.
int run_serve(const Options& o)
{
  struct stat st;
  if(::stat((o.web_dir + "/index.html").c_str(), &st) != 0)
    throw SP::Invalid_input(o.web_dir + ": no index.html (give the page's folder with --web-dir)");
  if(::stat((o.web_dir + "/node_modules/three/build/three.module.js").c_str(), &st) != 0)
    std::cerr << "surface_partitioning: warning: " << o.web_dir << "/node_modules/three is missing (run scripts/setup_web.sh)\n";
  Mesh mesh;
  SP::IO::Input_summary in = SP::IO::read_polygon_mesh_in_local_order(o.input, mesh);
  SP::Hybrid_partitioner partitioner = partition(o.input, o.pipeline, mesh);
  tool::Interactive_session session(tool::Report_context{o.input, o.pipeline.curvature_given, o.pipeline.curvature, {}}, std::move(mesh),
                                    std::move(in), std::move(partitioner));

  httplib::Server server;
  std::mutex session_mutex; // one request at a time: the partitioner is not shared
  auto forward = [&](const httplib::Request& request, httplib::Response& response) {
    tool::Interactive_session::Query query;
    for(const auto& p : request.params) query.emplace(p.first, p.second);
    tool::Http_response r;
    {
      std::lock_guard<std::mutex> lock(session_mutex);
      r = session.handle(request.method, request.path, query, request.body);
    }
    response.status = r.status;
    response.set_content(r.body, r.content_type.c_str());
    response.set_header("Cache-Control", "no-store");
  };
  server.Get("/api/.*", forward);
  server.Post("/api/.*", forward);
  server.set_payload_max_length(1 << 20);
  // No response compression: httplib 0.11 brotli-compresses at its highest quality whenever
  // the client accepts it (measured 65 s for the 30 MB mesh of a 500k-face part, against
  // 1.8 s uncompressed); on loopback it only costs. httplib decides from the request's
  // Accept-Encoding and offers no switch, so that header is dropped before routing.
  server.set_pre_routing_handler([](const httplib::Request& request, httplib::Response&) {
    const_cast<httplib::Request&>(request).headers.erase("Accept-Encoding");
    return httplib::Server::HandlerResponse::Unhandled;
  });
  if(!server.set_mount_point("/", o.web_dir)) throw SP::Invalid_input(o.web_dir + ": cannot be served");
  const int port = o.port == 0 ? server.bind_to_any_port(o.host) : (server.bind_to_port(o.host, o.port) ? o.port : -1);
  if(port < 0) throw SP::Invalid_input("cannot listen on " + o.host + ":" + std::to_string(o.port) + " (in use, or a bad host?)");
  std::cout << "surface_partitioning: serving " << o.input << " on http://" << o.host << ':' << port << "/" << std::endl;
  if(!server.listen_after_bind()) throw SP::Invalid_input("the server stopped unexpectedly");
  return 0;
}

// The .vtu arrays besides the patch ids: G1 patches, curvatures per point (of the vertex's
// dominant G1 patch) and the mean curvature per face (in its own G1 patch), in input order.
SP::IO::Partition_fields vtu_fields(const SP::IO::Input_summary& in, const Mesh& mesh, const SP::Hybrid_partitioner& partitioner)
{
  SP::IO::Partition_fields fields;
  const std::vector<std::size_t> g1(partitioner.face_g1_patches().begin(), partitioner.face_g1_patches().end());
  fields.g1_labels = SP::IO::labels_in_input_order(in, g1);
  const auto records = SP::dominant_patch_records(mesh, CGAL::make_property_map(g1), partitioner.curvatures());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> k1(in.points.size(), nan), k2(in.points.size(), nan), mean(in.points.size(), nan), gauss(in.points.size(), nan);
  for(std::size_t i = 0; i < in.points.size(); ++i)
  {
    const std::size_t v = in.mesh_vertex(i);
    if(v < records.size() && records[v])
    {
      k1[i] = records[v]->k1;
      k2[i] = records[v]->k2;
      mean[i] = records[v]->mean();
      gauss[i] = records[v]->gaussian();
    }
  }
  fields.point_reals = {{"k1", k1}, {"k2", k2}, {"mean_curvature", mean}, {"gaussian_curvature", gauss}};
  const std::vector<double> face_mean = partitioner.face_curvatures(SP::Curvature_type::MEAN);
  std::vector<double> input_face_mean(in.polygons.size(), nan);
  for(std::size_t i = 0; i < in.polygons.size(); ++i)
    if(in.face_of_polygon[i] >= 0) input_face_mean[i] = face_mean[std::size_t(in.face_of_polygon[i])];
  fields.face_reals = {{"mean_curvature", input_face_mean}};
  return fields;
}

// Every command reads in local order (a shuffled file is renumbered), so that the G1 ids of
// `histogram --patch` and `--markers` agree; outputs are mapped back to input order.
// One input: partitions it, writes what the options ask for, and returns the summary lines.
std::string partition_file(const Options& o, Stage_clock::Display display)
{
  // never the input itself: the user's file is not modified
  for(const std::string* output : {&o.output, &o.labels, &o.report})
  {
    std::error_code error;
    if(!output->empty() && std::filesystem::exists(*output) && std::filesystem::equivalent(o.input, *output, error))
      throw SP::Invalid_input(*output + ": is the input itself; the input is never written (choose another output)");
  }
  Stage_clock clock;
  clock.display = display;
  clock.start("read");
  Mesh mesh;
  SP::IO::Input_summary in = SP::IO::read_polygon_mesh_in_local_order(o.input, mesh);
  // Only a .vtu output needs the mesh afterwards; otherwise it goes to the partitioner, which
  // frees it before the stages that peak the memory, and a run without a mesh output frees
  // the summary's copy of the input geometry too.
  const bool vtu_output = SP::IO::file_extension(o.output) == ".vtu";
  if(o.output.empty()) in.release_input_geometry();
  SP::Hybrid_partitioner partitioner =
    vtu_output ? partition(o.input, o.pipeline, mesh, &clock) : partition(o.input, o.pipeline, std::move(mesh), &clock);

  clock.start("write");
  {
    const std::vector<long> labels = SP::IO::labels_in_input_order(in, partitioner.face_patches());
    if(!o.labels.empty()) SP::IO::write_labels(o.labels, labels);
    if(!o.output.empty())
    {
      SP::IO::Partition_fields fields;
      if(vtu_output) fields = vtu_fields(in, mesh, partitioner);
      SP::IO::write_partitioned_mesh(o.output, in, labels, fields);
    }
  } // the labels are freed before the report's surface fits
  clock.end();

  const std::size_t np = partitioner.number_of_patches();
  if(!o.report.empty())
  {
    const tool::Report_context context{o.input, o.pipeline.curvature_given, o.pipeline.curvature, clock.stages};
    SP::IO::write_atomically(o.report, [&](std::ostream& out) { SP::IO::write_partition_report(out, context, in, partitioner); });
  }
  std::ostringstream summary;
  summary << o.input << ": " << in.number_of_polygons << " faces, " << partitioner.number_of_g1_patches() << " G1 patches, "
          << np << " patches\n";
  if(in.number_of_dropped_faces || partitioner.statistics().number_of_degenerate_faces)
    summary << "  degenerate faces: " << in.number_of_dropped_faces + partitioner.statistics().number_of_degenerate_faces << "\n";
  if(in.number_of_ignored_elements && in.fe_model && !in.fe_model->ignored_element_types.empty())
  {
    summary << "  skipped " << in.number_of_ignored_elements << " elements of the types";
    for(const std::string& t : in.fe_model->ignored_element_types) summary << " " << t;
    summary << "\n";
  }
  return summary.str();
}

int run_partition(const Options& o)
{
  const std::string summary = partition_file(o, o.quiet ? Stage_clock::Display::NONE
                                                : ::isatty(STDERR_FILENO) ? Stage_clock::Display::PROGRESS_LINE
                                                                          : Stage_clock::Display::SLOW_STAGES);
  if(!o.quiet) std::cout << summary;
  return 0;
}

// `partition INPUT... --out-dir DIR`: every input with the same options, `-j` at a time. A
// file that fails prints its error and the others go on; the status is 1 if any failed.
int run_partition_files(const Options& o)
{
  std::vector<std::string> inputs{o.input};
  inputs.insert(inputs.end(), o.more_inputs.begin(), o.more_inputs.end());
  std::error_code error;
  std::filesystem::create_directories(o.out_dir, error);
  if(!std::filesystem::is_directory(o.out_dir)) throw SP::Invalid_input(o.out_dir + ": not a directory, and cannot be made one");
  std::vector<std::string> outputs;
  std::map<std::string, std::string> input_of_output;
  for(const std::string& input : inputs)
  {
    std::string extension = o.out_format.empty() ? SP::IO::file_extension(input) : o.out_format;
    const SP::IO::Mesh_format* f = SP::IO::find_mesh_format(extension);
    if(f == nullptr || !f->writable()) extension = ".vtu";
    const std::filesystem::path out = std::filesystem::path(o.out_dir) / (std::filesystem::path(input).stem().string() + extension);
    const auto taken = input_of_output.emplace(out.lexically_normal().string(), input);
    if(!taken.second) throw Usage_error(taken.first->second + " and " + input + " would both be written to " + out.string());
    outputs.push_back(out.string());
  }
  const bool terminal = !o.quiet && ::isatty(STDERR_FILENO);
  std::mutex print;
  std::atomic<std::size_t> next{0};
  std::size_t done = 0, failed = 0;
  auto work = [&]() {
    for(std::size_t i; (i = next++) < inputs.size();)
    {
      Options one = o;
      one.input = inputs[i];
      one.output = outputs[i];
      std::string summary, problem;
      try
      {
        summary = partition_file(one, Stage_clock::Display::NONE);
      }
      catch(const std::bad_alloc&) { problem = one.input + ": out of memory"; }
      catch(const std::exception& e) { problem = e.what(); }
      std::lock_guard<std::mutex> lock(print);
      ++done;
      if(terminal) std::cerr << "\r\x1b[K";
      if(!problem.empty())
      {
        ++failed;
        std::cerr << "surface_partitioning: " << problem << "\n";
      }
      else if(!o.quiet) std::cout << summary << std::flush;
      if(terminal)
        std::cerr << "surface_partitioning: " << done << " of " << inputs.size() << " files" << (failed ? ", " : "")
                  << (failed ? std::to_string(failed) + " failed" : std::string()) << std::flush;
    }
  };
  std::vector<std::thread> workers;
  for(std::size_t t = 1; t < (std::min)(o.jobs, inputs.size()); ++t) workers.emplace_back(work);
  work();
  for(std::thread& w : workers) w.join();
  if(terminal) std::cerr << "\n";
  if(failed) std::cerr << "surface_partitioning: " << failed << " of " << inputs.size() << " files failed\n";
  return failed ? 1 : 0;
}


int run_curvature(const Options& o)
{
  Mesh mesh;
  const SP::IO::Input_summary in = SP::IO::read_polygon_mesh_in_local_order(o.input, mesh);
  // the curvatures of `partition` with the same options: G1 patches and creases at --g1-angle
  SP::Partition_options g1_only = o.pipeline;
  g1_only.g2 = SP::G2_mode::OFF;
  const SP::Hybrid_partitioner partitioner = partition(o.input, g1_only, mesh);
  const std::vector<std::size_t> g1(partitioner.face_g1_patches().begin(), partitioner.face_g1_patches().end());
  // A vertex on several G1 patches reports the patch with the most faces around it.
  const std::vector<const SP::Curvature_record*> records =
    SP::dominant_patch_records(mesh, CGAL::make_property_map(g1), partitioner.curvatures());
  std::size_t invalid = 0;
  SP::IO::write_atomically(o.output, [&](std::ostream& out) {
    out.precision(10);
    out << "# k1 k2 mean gaussian k12 (convex-positive; estimator " << SP::curvature_estimator_name(o.pipeline.estimator)
        << ", G1 angle " << o.pipeline.g1_angle << " deg)\n";
    for(std::size_t v = 0; v < in.number_of_points; ++v)
    {
      const SP::Curvature_record* best = records[in.mesh_vertex(v)];
      if(best == nullptr) { ++invalid; out << "nan nan nan nan nan\n"; continue; }
      out << best->k1 << ' ' << best->k2 << ' ' << best->mean() << ' ' << best->gaussian() << ' ' << best->k12() << '\n';
    }
  });
  if(invalid) std::cerr << "surface_partitioning: " << invalid << " vertices without a valid estimate (written as nan)\n";
  return 0;
}

int run_histogram(const Options& o)
{
  Mesh mesh;
  SP::IO::read_polygon_mesh_in_local_order(o.input, mesh);
  SP::Partition_options g1_only = o.pipeline; // the G1 patches and curvatures of `partition`, with --estimator
  g1_only.g2 = SP::G2_mode::OFF;
  const SP::Hybrid_partitioner partitioner = partition(o.input, g1_only, mesh);
  if(std::size_t(o.patch) >= partitioner.number_of_patches())
    throw SP::Invalid_input(o.input + ": there is no G1 patch " + std::to_string(o.patch) + " (there are " +
                            std::to_string(partitioner.number_of_patches()) + ")");
  const SP::Curvature_histogram h = partitioner.histogram(std::size_t(o.patch), o.pipeline.curvature);
  const std::string ext = SP::IO::file_extension(o.output);
  if(ext == ".svg") SP::IO::write_histogram_svg(o.output, h, "G1 patch " + std::to_string(o.patch));
  else if(ext == ".json") SP::IO::write_histogram_json(o.output, h);
  else throw Usage_error("-o must end in .json or .svg");
  return 0;
}

// glibc's malloc with transparent huge pages, and large blocks kept in its heap instead of
// unmapped and faulted in again: page faults are most of a fresh process's read in this VM.
// Measured with `partition --labels` (wall time, the same binary, in turn): the shuffled
// 2M-face part 4.6-6.0 s -> 3.0-3.6 s, the 199k torus 0.78 s -> 0.40 s. glibc reads its
// tunables at start-up only, hence one exec of ourselves; GLIBC_TUNABLES that already tune
// malloc (the user's, or ours after the exec) are left alone, and a failed exec runs on as is.
void restart_with_malloc_tunables(char** argv)
{
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SP_TOOL_UNDER_ASAN 1 // clang's spelling; GCC defines __SANITIZE_ADDRESS__
#endif
#endif
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(SP_TOOL_UNDER_ASAN)
  const char* set = std::getenv("GLIBC_TUNABLES");
  if(set != nullptr && std::strstr(set, "glibc.malloc.") != nullptr) return;
  std::string tunables = "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=4294967295";
  if(set != nullptr && *set != '\0') tunables = std::string(set) + ":" + tunables;
  if(::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) == 0) ::execv("/proc/self/exe", argv);
#else
  (void)argv;
#endif
}

} // namespace

int main(int argc, char** argv)
{
  restart_with_malloc_tunables(argv);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Options o;
  try { o = parse(argc, argv); }
  catch(const Usage_error& e)
  {
    std::cerr << "surface_partitioning: " << e.what() << "\n" << usage_text();
    return 2;
  }
  try
  {
    if(o.command == "partition") return o.out_dir.empty() ? run_partition(o) : run_partition_files(o);
    if(o.command == "serve") return run_serve(o);
    if(o.command == "curvature") return run_curvature(o);
    return run_histogram(o);
  }
  catch(const Usage_error& e)
  {
    std::cerr << "surface_partitioning: " << e.what() << "\n" << usage_text();
    return 2;
  }
  catch(const SP::Invalid_input& e)
  {
    std::cerr << "surface_partitioning: " << e.what() << "\n";
    return 1;
  }
  catch(const std::bad_alloc&)
  {
    std::cerr << "surface_partitioning: " << o.input << ": out of memory\n";
    return 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "surface_partitioning: " << o.input << ": " << e.what() << "\n";
    return 1;
  }
}
