// Speed of every stage of the hybrid pipeline against peers measured in the same run, on
// the same meshes: CGAL::IO::read_polygon_mesh, PMP::sharp_edges_segmentation, and
// CGAL::Monge_via_jet_fitting (degree 2 and 4) on the same neighbourhoods as ours.
//
//   build/bin/bench_pipeline [--quick] [--large PATH.off(.gz)] [--tessellated PATH.off(.gz)]
//                            [--large-only] [--threads N]
//
// --large: the large mesh (default: the 2M-face part of ../shared/data, skipped when absent),
// an OFF file or a gzipped one (decompressed into a private temporary file, removed at exit);
// it is read once before the first row, so that a bad file fails at once. --tessellated: a
// CAD "export STL" of about as many faces (default: build/bench_data/fused_primitives_stl_2M.off,
// the same part's B-rep tessellated by scripts/make_tessellated_bench_mesh.sh; skipped when
// absent), checked the same way: its time per face is to be compared with the gmsh mesh's.
// --large-only: the rows of those two meshes only.
//
// Prints, per mesh and stage: the best wall time over repetitions (best_time()), items per second, the
// process's peak resident memory after the stage, and the ratio to the peer. Run it as
// `GLIBC_TUNABLES=glibc.malloc.hugetlb=1 build/bin/bench_pipeline` for the allocator of the
// command line (which sets it itself).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include "../test/include/analytic_meshes.h"
#include "include/data_files.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

double peak_rss_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.;
}

// Linux: the current and the peak resident size since the last reset_peak() (VmRSS, VmHWM).
double status_mb(const char* key)
{
  std::ifstream in("/proc/self/status");
  for(std::string line; std::getline(in, line);)
    if(line.compare(0, std::strlen(key), key) == 0) return std::atof(line.c_str() + std::strlen(key) + 1) / 1024.;
  return 0.;
}
void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

// Memory a stage needs beyond what is resident before it: its peak minus the resident size before.
double stage_memory_mb(const std::function<void()>& f)
{
  malloc_trim(0); // freed memory goes back to the system, so that the stage's growth is seen
  const double before = status_mb("VmRSS:");
  reset_peak();
  f();
  return std::max(0., status_mb("VmHWM:") - before);
}

// The fastest of at least `reps` runs, and of more while they take under a quarter of a second in
// all (at most 50): the minimum is the statistic least moved by other load, and millisecond
// stages get enough runs for it (the 20k torus's floor moved by 15 % between binaries with a
// median of 3). Every ratio of the bench compares the same statistic.
double best_time(int reps, const std::function<void()>& f)
{
  double best = std::numeric_limits<double>::infinity(), total = 0.;
  for(int i = 0; i < reps || (total < 0.25 && i < 50); ++i)
  {
    CGAL::Real_timer timer;
    timer.start();
    f();
    timer.stop();
    best = std::min(best, timer.time());
    total += timer.time();
  }
  return best;
}

void row(const std::string& mesh, const std::string& stage, std::size_t items, const char* unit, double seconds,
         double peer_seconds = 0., const std::string& peer = "")
{
  std::printf("%-22s %-34s %9.4f s %9.3f M%s/s %8.0f MB", mesh.c_str(), stage.c_str(), seconds,
              double(items) / seconds / 1e6, unit, peak_rss_mb());
  if(peer_seconds > 0.) std::printf("   %6.2fx vs %s", peer_seconds / seconds, peer.c_str());
  std::printf("\n");
  std::fflush(stdout);
}

struct Case { std::string name, path; };

// The floor of any OFF reader: the file tokenized into flat arrays (points, corners, face
// offsets) with std::from_chars, no validation, no halfedges. Returns the number of faces.
std::size_t parse_off_floor(const std::string& path, std::vector<double>& points, std::vector<std::uint32_t>& corners,
                            std::vector<std::uint32_t>& offsets)
{
  std::string text;
  if(FILE* file = std::fopen(path.c_str(), "rb"))
  {
    std::fseek(file, 0, SEEK_END);
    text.resize(std::size_t(std::ftell(file)));
    std::fseek(file, 0, SEEK_SET);
    text.resize(std::fread(&text[0], 1, text.size(), file));
    std::fclose(file);
  }
  const char* p = text.data();
  const char* end = p + text.size();
  auto skip = [&] { while(p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p; };
  auto next_size = [&] { skip(); std::size_t v = 0; p = std::from_chars(p, end, v).ptr; return v; };
  p += 3; // "OFF"
  const std::size_t nv = next_size(), nf = next_size();
  next_size();
  points.resize(3 * nv);
  for(double& x : points) { skip(); p = std::from_chars(p, end, x).ptr; }
  corners.clear();
  corners.reserve(3 * nf);
  offsets.assign(1, 0);
  offsets.reserve(nf + 1);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const std::size_t k = next_size();
    for(std::size_t i = 0; i < k; ++i) corners.push_back(std::uint32_t(next_size()));
    offsets.push_back(std::uint32_t(corners.size()));
  }
  return nf;
}

// An output file of this process in /tmp, removed when it ends: two runs at once share none.
std::string scratch_output(const std::string& suffix)
{
  const std::string path = "/tmp/sp_bench_" + std::to_string(::getpid()) + suffix;
  sp_bench::temporary_copies().paths.insert(path);
  return path;
}

// The command line `partition INPUT --labels FILE --quiet` run as a child process: its wall
// time and peak resident memory. The peak is the child's VmHWM, sampled every 2 ms until it
// exits: ru_maxrss would count the pages the fork shares with this large process before exec.
bool run_cli(const std::string& tool, const std::string& input, double& seconds, double& peak_mb)
{
  const std::string cli_labels = scratch_output(".cli.labels");
  CGAL::Real_timer timer;
  timer.start();
  const pid_t pid = fork();
  if(pid < 0) return false;
  if(pid == 0)
  {
    ::unsetenv("GLIBC_TUNABLES"); // the tool sets its own
    execl(tool.c_str(), tool.c_str(), "partition", input.c_str(), "--labels", cli_labels.c_str(), "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string status_file = "/proc/" + std::to_string(pid) + "/status", exe_link = "/proc/" + std::to_string(pid) + "/exe";
  // Until its exec, the child is a copy of this process, and its VmHWM counts the pages it
  // shares with it: a sample taken then read 721 MB for a tool whose peak is 365 MB. Samples
  // count only once the child runs the tool.
  char tool_path[4096] = {0};
  if(!::realpath(tool.c_str(), tool_path)) return false;
  peak_mb = 0.;
  int status = 0;
  for(;;)
  {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if(done == pid) break;
    if(done < 0) return false;
    char exe[4096] = {0};
    const ssize_t length = ::readlink(exe_link.c_str(), exe, sizeof exe - 1);
    if(length <= 0 || std::string(exe, std::size_t(length)) != tool_path) { usleep(200); continue; }
    std::ifstream in(status_file);
    for(std::string line; std::getline(in, line);)
      if(line.compare(0, 6, "VmHWM:") == 0) peak_mb = std::max(peak_mb, std::atof(line.c_str() + 6) / 1024.);
    usleep(2000);
  }
  timer.stop();
  seconds = timer.time();
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}


struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };

bool ends_with(const std::string& s, const std::string& end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// The large mesh as a plain OFF file, checked by a full read: `large` itself, or a private
// decompressed copy of a .gz. Throws naming `large` when it is missing or not an OFF mesh;
// `option` is the option that gave it.
std::string checked_large_mesh(const std::string& large, const std::string& option = "--large")
{
  if(!sp_bench::file_exists(large)) throw SP::Invalid_input(large + ": no such file (" + option + " takes PATH.off or PATH.off.gz)");
  std::string path = large;
  if(ends_with(large, ".gz"))
  {
    path = sp_bench::decompressed_copy(large, ".off");
    if(path.empty()) throw SP::Invalid_input(large + ": not a gzip file (" + option + " takes PATH.off or PATH.off.gz)");
  }
  else if(!ends_with(large, ".off")) throw SP::Invalid_input(large + ": not an .off or .off.gz file");
  try
  {
    Mesh check;
    SP::IO::read_polygon_mesh_in_order(path, check);
  }
  catch(const SP::Invalid_input& e)
  {
    const std::string what = e.what();
    throw SP::Invalid_input(path == large ? what : large + ": " + what.substr(what.find(": ") + 2));
  }
  return path;
}

// An irregular torus of 2 n^2 faces as an OFF file in /tmp, kept between runs (written
// atomically: an interrupted run leaves no partial file for the next).
std::string torus_file(int n)
{
  const std::string path = "/tmp/sp_bench_torus_" + std::to_string(n) + ".off";
  if(sp_bench::file_exists(path)) return path;
  const sp_test::Soup s = sp_test::torus_soup(3., 1., n, n, 0.3, 3);
  SP::IO::write_atomically(path, [&](std::ostream& out) {
    out.precision(17);
    out << "OFF\n" << s.points.size() << ' ' << s.faces.size() << " 0\n";
    for(const auto& p : s.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for(const auto& f : s.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  });
  return path;
}

int run(int argc, char** argv)
{
  // The command line's allocator settings (tools/surface_partitioning.cpp), as far as they can
  // be set in a running process: large blocks stay in the heap and are reused instead of being
  // unmapped and faulted in again by the next stage (huge pages need GLIBC_TUNABLES at start).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  bool quick = false, large_only = false, large_given = false, tessellated_given = false;
  const std::string self = argv[0];
  const std::string tool = self.substr(0, self.find_last_of('/') + 1) + "surface_partitioning";
  std::string large = "../shared/data/cad/fused_primitives/fused_primitives_large_tri.off.gz";
  std::string tessellated = "build/bench_data/fused_primitives_stl_2M.off";
  int threads = 0;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw Usage_error(a + " needs a value");
      return argv[++i];
    };
    if(a == "--quick") quick = true;
    else if(a == "--large") { large = value(); large_given = true; }
    else if(a == "--tessellated") { tessellated = value(); tessellated_given = true; }
    else if(a == "--large-only") large_only = true;
    else if(a == "--threads") threads = std::atoi(value().c_str());
    else throw Usage_error("unknown option '" + a + "'");
  }
  if(large_only && !large_given && !tessellated_given) throw Usage_error("--large-only needs --large or --tessellated PATH");
  // Meshes: irregular tori from ~20k to 2M faces (4M without --quick), then the large mesh,
  // which is checked first.
  std::string large_path;
  if(large_given || (!quick && !large_only && sp_bench::file_exists(large))) large_path = checked_large_mesh(large);
  std::string tessellated_path;
  if(tessellated_given || (!quick && !large_only && sp_bench::file_exists(tessellated)))
    tessellated_path = checked_large_mesh(tessellated, "--tessellated");
  std::vector<Case> cases;
  const std::vector<int> sizes =
    large_only ? std::vector<int>{} : quick ? std::vector<int>{100, 316} : std::vector<int>{100, 316, 1000, 1414};
  for(int n : sizes) cases.push_back({"torus_" + std::to_string(2 * n * n / 1000) + "k", torus_file(n)});
  if(!large_path.empty()) cases.push_back({large_given ? "large" : "fused_primitives_2M", large_path});
  if(!tessellated_path.empty())
    cases.push_back({tessellated_given ? "tessellated" : "fused_primitives_stl_2M", tessellated_path});

#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit;
  if(threads > 0) limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, std::size_t(threads)));
#endif

  // Accuracy and speed of the four estimators side by side, on the same irregular meshes
  // and the same neighbourhoods (quadric/jet2: adaptive 1-ring; quartic/jet4: adaptive 2-ring).
  if(!large_only)
  {
    std::printf("%-26s %-8s %9s %12s %12s %12s\n", "surface (irregular)", "estim.", "vertices", "RMS error", "max error", "Mvert/s 1T");
    struct Surface { std::string name; sp_test::Soup soup; std::function<sp_test::Exact_curvature(const sp_test::Point&)> exact; };
    std::vector<Surface> surfaces;
    surfaces.push_back({"unit sphere", sp_test::icosphere_soup(1., quick ? 6 : 7, 0.3),
                        [](const sp_test::Point&) { return sp_test::Exact_curvature{1., 1.}; }});
    const int n = quick ? 128 : 256;
    surfaces.push_back({"torus R=3 r=1", sp_test::torus_soup(3., 1., 3 * n, n, 0.3, 5),
                        [](const sp_test::Point& p) { return sp_test::torus_curvature(3., 1., p); }});
    for(const Surface& sf : surfaces)
    {
      const Mesh m = sp_test::to_mesh(sf.soup);
      auto one = get(CGAL::dynamic_face_property_t<int>(), m);
      for(auto f : m.faces()) put(one, f, 0);
      for(SP::Curvature_estimator e : {SP::Curvature_estimator::QUADRIC, SP::Curvature_estimator::JET2,
                                       SP::Curvature_estimator::QUARTIC, SP::Curvature_estimator::JET4})
      {
        SP::Patch_curvatures c;
        const double t = best_time(1, [&] {
          c = SP::estimate_patch_vertex_curvatures<CGAL::Sequential_tag>(m, one, SP::parameters::curvature_estimator(e)); });
        double se = 0., mx = 0.;
        std::size_t k = 0;
        for(auto v : m.vertices())
        {
          const SP::Curvature_record* r = c.find(v.idx(), 0);
          if(!r || !r->valid) continue;
          const sp_test::Exact_curvature x = sf.exact(m.point(v));
          const double e1 = r->k1 - x.k1, e2 = r->k2 - x.k2;
          se += e1 * e1 + e2 * e2;
          mx = std::max({mx, std::abs(e1), std::abs(e2)});
          k += 2;
        }
        std::printf("%-26s %-8s %9zu %12.3e %12.3e %12.3f\n", sf.name.c_str(), SP::curvature_estimator_name(e),
                    std::size_t(num_vertices(m)), std::sqrt(se / double(k)), mx, double(num_vertices(m)) / t / 1e6);
      }
    }
    std::printf("\n");
  }

  std::printf("%-22s %-34s %11s %14s %11s   %s\n", "mesh", "stage", "best", "rate", "peak RSS", "ratio to peer");
  struct Scaling { std::string mesh; double g2_off_ns, full_ns; std::size_t patches; };
  std::vector<Scaling> per_face;
  for(const Case& c : cases)
  {
    Mesh mesh;
    const int reps = 3;
    const double t_cgal_read = best_time(reps, [&] { Mesh m; CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(c.path, m); });
    SP::IO::Input_summary in;
    const double t_read = best_time(reps, [&] { Mesh m; in = SP::IO::read_polygon_mesh_in_order(c.path, m); mesh = std::move(m); });
    const std::size_t nf = num_faces(mesh), nv = num_vertices(mesh);
    row(c.name, "peer: PMP::IO::read_polygon_mesh", nf, "faces", t_cgal_read);
    row(c.name, "read (ours: + order, repair map)", nf, "faces", t_read, t_cgal_read, "CGAL read");
    std::vector<double> floor_points;
    std::vector<std::uint32_t> floor_corners, floor_offsets;
    const double t_floor = best_time(reps, [&] { parse_off_floor(c.path, floor_points, floor_corners, floor_offsets); });
    row(c.name, "floor: tokenize into flat arrays", nf, "faces", t_floor, t_read, "our read");
    std::printf("%-22s %-34s %8.1fx the floor (goal <= 3x)\n", c.name.c_str(), "read / floor", t_read / t_floor);
    // the command line's read: a shuffled file renumbered along a space-filling curve
    bool renumbered = false;
    const double t_local = best_time(reps, [&] {
      Mesh m;
      renumbered = !SP::IO::read_polygon_mesh_in_local_order(c.path, m).vertex_of_point.empty();
    });
    row(c.name, renumbered ? "read in local order (renumbered)" : "read in local order (kept as is)", nf, "faces", t_local,
        t_cgal_read, "CGAL read");
    std::printf("%-22s %-34s %8.1fx the floor (goal <= 3x)\n", c.name.c_str(), "local read / floor", t_local / t_floor);

    auto pid = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:pid", 0).first;
    auto eif = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    const double t_sharp = best_time(reps, [&] { PMP::sharp_edges_segmentation(mesh, 30., eif, pid); });
    const double t_g1_seq = best_time(reps, [&] { SP::g1_partition<CGAL::Sequential_tag>(mesh, pid); });
    const double t_g1 = best_time(reps, [&] { SP::g1_partition(mesh, pid); });
    row(c.name, "peer: PMP::sharp_edges_segmentation", nf, "faces", t_sharp);
    row(c.name, "G1 partition (30 deg), 1 thread", nf, "faces", t_g1_seq, t_sharp, "sharp_edges_segmentation");
    row(c.name, "G1 partition (30 deg), all threads", nf, "faces", t_g1, t_sharp, "sharp_edges_segmentation");

    const double t_q1 = best_time(reps, [&] { SP::estimate_patch_vertex_curvatures<CGAL::Sequential_tag>(mesh, pid); });
    const double t_qp = best_time(reps, [&] { SP::estimate_patch_vertex_curvatures<CGAL::Parallel_if_available_tag>(mesh, pid); });
    const double t_4 = best_time(1, [&] {
      SP::estimate_patch_vertex_curvatures<CGAL::Sequential_tag>(mesh, pid, SP::parameters::curvature_estimator(SP::Curvature_estimator::QUARTIC)); });
    double t_j2 = 0., t_j4 = 0.;
    if(nv <= 120000)
    {
      t_j2 = best_time(1, [&] {
        SP::estimate_patch_vertex_curvatures<CGAL::Sequential_tag>(mesh, pid, SP::parameters::curvature_estimator(SP::Curvature_estimator::JET2)); });
      t_j4 = best_time(1, [&] {
        SP::estimate_patch_vertex_curvatures<CGAL::Sequential_tag>(mesh, pid, SP::parameters::curvature_estimator(SP::Curvature_estimator::JET4)); });
      row(c.name, "peer: jet2 (Monge 2/2, 1 thread)", nv, "vert", t_j2);
      row(c.name, "peer: jet4 (Monge 4/4, 1 thread)", nv, "vert", t_j4);
    }
    row(c.name, "curvatures quadric, 1 thread", nv, "vert", t_q1, t_j2, "jet2");
    row(c.name, "curvatures quadric, all threads", nv, "vert", t_qp, t_q1, "quadric 1 thread");
    row(c.name, "curvatures quartic, 1 thread", nv, "vert", t_4, t_j4, "jet4");

    SP::Hybrid_partitioner* keep = nullptr;
    std::unique_ptr<SP::Hybrid_partitioner> hp;
    const double t_g1only = best_time(reps, [&] { hp.reset(new SP::Hybrid_partitioner(mesh, SP::parameters::g2_mode(SP::G2_mode::OFF))); });
    // the automatic runs, with the stages of the fastest one (those the command line's report times)
    std::map<std::string, double> fastest_stages;
    double fastest = std::numeric_limits<double>::infinity();
    const double t_hybrid = best_time(reps, [&] {
      std::map<std::string, double> stage_seconds;
      std::string stage;
      CGAL::Real_timer clock;
      clock.start();
      double last = 0.;
      hp.reset(new SP::Hybrid_partitioner(mesh, SP::parameters::stage_callback([&](const char* next) {
        if(!stage.empty()) stage_seconds[stage] += clock.time() - last;
        last = clock.time();
        stage = next;
      })));
      if(clock.time() < fastest) { fastest = clock.time(); fastest_stages = stage_seconds; }
    });
    keep = hp.get();
    const double t_planar = best_time(1, [&] {
      SP::Hybrid_partitioner p(mesh, SP::parameters::use_planar_regions(true)); });
    row(c.name, "pipeline G1+curvatures (G2 off)", nf, "faces", t_g1only, t_cgal_read, "CGAL read");
    row(c.name, "  histograms+markers+G2 (auto-off)", nf, "faces", std::max(1e-9, t_hybrid - t_g1only));
    row(c.name, "pipeline G1+curv+hist+G2 (auto)", nf, "faces", t_hybrid, t_cgal_read, "CGAL read");
    row(c.name, "pipeline with planar regions", nf, "faces", t_planar, t_hybrid, "pipeline without");
    std::printf("%-22s %-34s %8.2fx G1+curvatures (goal <= 1x)\n", c.name.c_str(), "automatic G2 / (G1+curvatures)",
                std::max(1e-9, t_hybrid - t_g1only) / t_g1only);
    std::printf("%-22s %-34s %8.2fx the G1 and curvature stages (G1 %.4f s, curvatures %.4f s, G2 %.4f s)\n",
                c.name.c_str(), "G2 stage alone / (G1+curvatures)",
                fastest_stages["G2"] / (fastest_stages["G1"] + fastest_stages["curvatures"]), fastest_stages["G1"],
                fastest_stages["curvatures"], fastest_stages["G2"]);
#ifdef CGAL_LINKED_WITH_TBB
    { // the same pipeline on one thread (issue 15: two threads at least 1.6x one)
      std::unique_ptr<SP::Hybrid_partitioner> one_thread_run;
      double t_one = 0.;
      {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        t_one = best_time(reps, [&] { one_thread_run.reset(new SP::Hybrid_partitioner(mesh)); });
      }
      row(c.name, "pipeline (auto), 1 thread", nf, "faces", t_one, t_hybrid, "all threads");
      std::printf("%-22s %-34s %8.2fx one thread, on %d threads (goal >= 1.6x on 2)\n", c.name.c_str(),
                  "pipeline speed-up on all threads", t_one / t_hybrid, int(SP::internal::number_of_threads()));
    }
#endif
    per_face.push_back({c.name, t_g1only / double(nf) * 1e9, t_hybrid / double(nf) * 1e9, keep->number_of_patches()});

    // memory: the Surface_mesh itself, and what the pipeline needs beyond it
    hp.reset();
    const double pipeline_mb = stage_memory_mb([&] { hp.reset(new SP::Hybrid_partitioner(mesh)); });
    double mesh_mb = 0.;
    {
      malloc_trim(0);
      const double before = status_mb("VmRSS:");
      Mesh copy = mesh; // a Surface_mesh of this size, resident
      mesh_mb = status_mb("VmRSS:") - before;
    }
    keep = hp.get();
    std::printf("%-22s %-34s %8.0f MB Surface_mesh, %8.0f MB pipeline peak beyond the mesh: %.2fx the mesh\n",
                c.name.c_str(), "memory", mesh_mb, pipeline_mb, pipeline_mb / std::max(1., mesh_mb));

    // the interactive preview: the largest patch, with its automatic markers
    std::size_t largest = 0;
    for(std::size_t p = 0; p < keep->number_of_patches(); ++p)
      if(keep->faces_of(p).size() > keep->faces_of(largest).size()) largest = p;
    const std::size_t pf = keep->faces_of(largest).size();
    SP::Curvature_histogram h;
    const double t_hist = best_time(reps, [&] { h = keep->histogram(largest, SP::Curvature_type::MEAN); });
    std::vector<double> markers = h.markers;
    if(markers.empty()) markers = {0.5 * (h.minimum + h.maximum)};
    const double t_prev = best_time(reps, [&] { keep->preview(largest, SP::Curvature_type::MEAN, markers); });
    row(c.name, "histogram of the largest patch", pf, "faces", t_hist);
    row(c.name, "preview of the largest patch", pf, "faces", t_prev);

    std::vector<long> labels(nf);
    for(std::size_t f = 0; f < nf; ++f) labels[f] = long(keep->face_patches()[f]);
    const double t_write = best_time(reps, [&] { SP::IO::write_labels(scratch_output(".labels"), labels); });
    const double t_ply = best_time(reps, [&] { SP::IO::write_partitioned_mesh(scratch_output(".ply"), in, labels); });
    row(c.name, "write labels", nf, "faces", t_write);
    row(c.name, "write PLY", nf, "faces", t_ply);
    // the FE formats' readers on the same mesh as shells, against our .msh read (goal <= 1.5x)
    {
      double t_msh = 0.;
      for(const char* extension : {".msh", ".bdf", ".k"})
      {
        const std::string path = scratch_output(std::string("_fe") + extension);
        SP::IO::write_partitioned_mesh(path, in, labels);
        const double t = best_time(reps, [&] { Mesh m; SP::IO::read_polygon_mesh_in_order(path, m); });
        if(t_msh == 0.) t_msh = t;
        row(c.name, std::string("read ") + extension + " (shells)", nf, "faces", t, t_msh, "our .msh read");
        std::remove(path.c_str());
      }
    }
    const double t_cli = t_read + t_hybrid + t_write + t_ply;
    row(c.name, "read+pipeline+write (CLI work)", nf, "faces", t_cli, t_cgal_read, "CGAL read");
    double cli_seconds = 0., cli_mb = 0.;
    if(run_cli(tool, c.path, cli_seconds, cli_mb))
    {
      std::printf("%-22s %-34s %9.4f s, %8.0f MB peak RSS: %.2fx CGAL read (goal <= 0.4x), %.2fx the Surface_mesh\n",
                  c.name.c_str(), "CLI partition --labels (process)", cli_seconds, cli_mb, cli_seconds / t_cgal_read,
                  cli_mb / std::max(1., mesh_mb));
    }
    else
      std::printf("%-22s %-34s not run (%s missing or failed)\n", c.name.c_str(), "CLI partition --labels (process)", tool.c_str());
  }
  // The automatic G2 stage does more work when it finds more patches (its recursion), so
  // the output size is printed next to the time per face.
  std::printf("\nlinear scaling: pipeline time per face\n");
  std::printf("  %-22s %16s %16s %10s\n", "mesh", "G1+curvatures", "whole (auto G2)", "patches");
  for(const auto& p : per_face)
    std::printf("  %-22s %11.1f ns/f %11.1f ns/f %10zu\n", p.mesh.c_str(), p.g2_off_ns, p.full_ns, p.patches);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try { return run(argc, argv); }
  catch(const Usage_error& e)
  {
    std::cerr << "bench_pipeline: " << e.what() << "\nusage: bench_pipeline [--quick] [--large PATH.off(.gz)] [--large-only] [--threads N]\n";
    return 2;
  }
  catch(const std::exception& e)
  {
    std::cerr << "bench_pipeline: " << e.what() << "\n";
    return 1;
  }
}
