// Scores the partition against the ground-truth labels of ../shared/data (cad/ and random/): for every
// part, density and element type, the G1 stage (against .g1labels), the hybrid pipeline
// (against .labels), CGAL's PMP::sharp_edges_segmentation (against .labels: it cannot
// split tangent fillets) and CGAL's Shape_detection region growing with plane fits (the
// reference issue 14 names: it finds the planes, and cuts curved surfaces into strips).
// Area-weighted Rand index (RI), matched accuracy (MA, best one-to-one matching), and patch
// counts.
//
// Prints every mesh, then the mean per family (data folder and density) for the automatic
// mode, the single pass, CGAL's sharp edges and CGAL's plane region growing.
//
//   build/bin/score_against_ground_truth [DATA_DIR ...] [--planar] [--fine] [--filter SUBSTRING] [--dump DIR]
//   (default folders: ../shared/data/cad ../shared/data/random)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing_on_polygon_mesh.h>

#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include "include/data_files.h"
#include "include/partition_scoring.h"

#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;
namespace PMP = CGAL::Polygon_mesh_processing;

// A label file that is absent reads as no labels (that mesh is skipped).
static std::vector<long> read_labels(const std::string& path)
{
  return path.empty() ? std::vector<long>() : SP::IO::read_labels(path);
}

namespace {

// CGAL's Shape_detection on the mesh: region growing over faces with least-squares planes,
// within 0.2 % of the bounding-box diagonal and 15 degrees (our choice: CGAL's defaults, 1
// unit and 25 degrees, depend on the model's units). Faces left out get a region each.
std::vector<long> cgal_plane_regions(const Mesh& mesh)
{
  namespace RG = CGAL::Shape_detection::Polygon_mesh;
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  RG::One_ring_neighbor_query<Mesh> neighbors(mesh);
  const auto points = get(CGAL::vertex_point, mesh);
  RG::Least_squares_plane_fit_region<K, Mesh> planes(mesh, 0.002 * diagonal, 15., 1, points);
  RG::Least_squares_plane_fit_sorting<K, Mesh, RG::One_ring_neighbor_query<Mesh>> sorting(mesh, neighbors, points);
  sorting.sort();
  // Region_growing keeps a reference to its input range: it must outlive the object
  const Mesh::Face_range face_range = faces(mesh);
  CGAL::Shape_detection::Region_growing<Mesh::Face_range, RG::One_ring_neighbor_query<Mesh>,
                                        RG::Least_squares_plane_fit_region<K, Mesh>, decltype(sorting.seed_map())>
    growing(face_range, neighbors, planes, sorting.seed_map());
  std::vector<std::vector<std::size_t>> regions;
  growing.detect(std::back_inserter(regions));
  std::vector<long> label(num_faces(mesh), -1);
  long n = 0;
  for(const std::vector<std::size_t>& r : regions)
  {
    for(std::size_t f : r) label[f] = n;
    ++n;
  }
  for(long& l : label)
    if(l < 0) l = n++;
  return label;
}

// Mean Rand index and exact counts of one family (a data folder and a density), per method.
struct Family_scores
{
  double rand_index[4] = {0., 0., 0., 0.}; // automatic, single pass, CGAL sharp edges, CGAL planes
  int exact[4] = {0, 0, 0, 0};             // RI >= 0.99 with the exact patch count
  int meshes = 0;
  void add(int method, const sp_bench::Scores& s)
  {
    rand_index[method] += s.rand_index;
    exact[method] += (s.patches == s.truth_patches && s.rand_index >= 0.99);
  }
};

std::string folder_name(const std::string& dir)
{
  std::string d = dir;
  while(!d.empty() && d.back() == '/') d.pop_back();
  return d.substr(d.find_last_of('/') + 1);
}

} // namespace

int run(int argc, char** argv)
{
  std::vector<std::string> dirs;
  std::string filter, dump;
  bool planar = false, with_fine = false;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--planar") planar = true;
    else if(a == "--fine") with_fine = true;
    else if(a == "--filter" && i + 1 < argc) filter = argv[++i];
    else if(a == "--dump" && i + 1 < argc) dump = argv[++i];
    else if(a.rfind("--", 0) == 0) { std::cerr << "unknown option " << a << "\n"; return 2; }
    else dirs.push_back(a);
  }
  if(dirs.empty()) dirs = {"../shared/data/cad", "../shared/data/random"};
  std::map<std::string, Family_scores> families;
  std::printf("%-18s %-7s %-5s %7s | %-24s | %-24s | %-24s | %-18s | %-18s | %6s\n", "part", "density", "elem",
              "faces", "G1 RI / MA / n (truth)", "automatic RI / MA / n", "single RI / MA / n", "CGAL sharp RI / n",
              "CGAL planes RI / n", "auto s");
  for(const std::string& dir : dirs)
  {
    std::vector<std::string> parts;
    if(DIR* d = opendir(dir.c_str()))
    {
      while(dirent* e = readdir(d))
        if(e->d_name[0] != '.') parts.push_back(e->d_name);
      closedir(d);
    }
    if(parts.empty()) { std::cerr << "no data in " << dir << "\n"; return 1; }
    std::sort(parts.begin(), parts.end());
    for(const std::string& part : parts)
      for(const char* density : {"coarse", "medium", "fine"})
        for(const char* elem : {"tri", "quad"})
        {
          if(std::string(density) == "fine" && !with_fine) continue;
          const std::string stem = dir + "/" + part + "/" + part + "_" + density + "_" + elem;
          if(!filter.empty() && stem.find(filter) == std::string::npos) continue;
          const std::string off = sp_bench::plain_copy(stem + ".off", ".off");
          if(off.empty()) continue;
          const std::vector<long> truth = read_labels(sp_bench::plain_copy(stem + ".labels", ".labels"));
          const std::vector<long> g1truth = read_labels(sp_bench::plain_copy(stem + ".g1labels", ".g1labels"));
          Mesh mesh;
          SP::IO::Input_summary in;
          try { in = SP::IO::read_polygon_mesh_in_order(off, mesh); }
          catch(const std::exception& e) { std::cerr << e.what() << "\n"; continue; }
          CGAL::Real_timer t;
          t.start();
          SP::Hybrid_partitioner hp(mesh, SP::parameters::g2_mode(SP::G2_mode::AUTOMATIC).use_planar_regions(planar));
          t.stop();
          SP::Hybrid_partitioner single(mesh, SP::parameters::g2_mode(SP::G2_mode::SINGLE).use_planar_regions(planar));
          const std::vector<double>& area = hp.face_areas();
          std::vector<long> hybrid(hp.face_patches().begin(), hp.face_patches().end());
          std::vector<long> paper(single.face_patches().begin(), single.face_patches().end());
          std::vector<long> g1(hp.face_g1_patches().begin(), hp.face_g1_patches().end());

          auto pid = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:pid", 0).first;
          auto eif = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
          PMP::sharp_edges_segmentation(mesh, 30., eif, pid);
          std::vector<long> sharp(in.polygons.size());
          for(auto f : mesh.faces()) sharp[f.idx()] = long(pid[f]);
          const std::vector<long> planes = cgal_plane_regions(mesh);

          if(!dump.empty())
          {
            // one line per face: our patch, the truth, the face area (for offline analysis)
            std::ofstream out(dump + "/" + part + "_" + density + "_" + elem + ".txt");
            for(std::size_t f = 0; f < hybrid.size(); ++f) out << hybrid[f] << ' ' << truth[f] << ' ' << area[f] << '\n';
          }
          const sp_bench::Scores sg = sp_bench::score(g1, g1truth, area);
          const sp_bench::Scores sh = sp_bench::score(hybrid, truth, area);
          const sp_bench::Scores ss = sp_bench::score(paper, truth, area);
          const sp_bench::Scores sc = sp_bench::score(sharp, truth, area);
          const sp_bench::Scores sp = sp_bench::score(planes, truth, area);
          char a[64], b[64], c[64], e[64], g[64];
          std::snprintf(a, sizeof a, "%.3f / %.3f / %zu (%zu)", sg.rand_index, sg.matched_accuracy, sg.patches, sg.truth_patches);
          std::snprintf(b, sizeof b, "%.3f / %.3f / %zu (%zu)", sh.rand_index, sh.matched_accuracy, sh.patches, sh.truth_patches);
          std::snprintf(c, sizeof c, "%.3f / %.3f / %zu", ss.rand_index, ss.matched_accuracy, ss.patches);
          std::snprintf(e, sizeof e, "%.3f / %zu", sc.rand_index, sc.patches);
          std::snprintf(g, sizeof g, "%.3f / %zu", sp.rand_index, sp.patches);
          std::printf("%-18s %-7s %-5s %7zu | %-24s | %-24s | %-24s | %-18s | %-18s | %6.2f\n", part.c_str(), density,
                      elem, in.polygons.size(), a, b, c, e, g, t.time());
          Family_scores& fam = families[folder_name(dir) + " " + density];
          fam.add(0, sh);
          fam.add(1, ss);
          fam.add(2, sc);
          fam.add(3, sp);
          ++fam.meshes;
        }
  }
  std::printf("\nmean area-weighted Rand index per family (meshes with RI >= 0.99 and the exact patch count)\n");
  std::printf("%-16s %6s | %-16s | %-16s | %-16s | %-16s\n", "family", "meshes", "automatic", "single pass",
              "CGAL G1 (30 deg)", "CGAL planes");
  for(const auto& f : families)
  {
    const Family_scores& s = f.second;
    std::printf("%-16s %6d |", f.first.c_str(), s.meshes);
    for(int m = 0; m < 4; ++m) std::printf(" %.4f (%3d)     |", s.rand_index[m] / s.meshes, s.exact[m]);
    std::printf("\n");
  }
  return 0;
}

int main(int argc, char** argv)
{
  try { return run(argc, argv); }
  catch(const std::exception& e)
  {
    std::cerr << "score_against_ground_truth: " << e.what() << "\n";
    return 1;
  }
}
