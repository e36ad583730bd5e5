// Scores the partition against the ground-truth labels of ../shared/data: for every mesh, the
// G1 stage (against .g1labels), the hybrid pipeline in the automatic mode and in the paper's
// single pass (against .labels), CGAL's PMP::sharp_edges_segmentation (against .labels: it
// cannot split tangent fillets) and CGAL's Shape_detection region growing with plane fits (it
// finds the planes, and cuts curved surfaces into strips).
//
// Two kinds of score. By area: the Rand index (RI) and the matched accuracy (MA, best one-to-one
// matching). Per ground-truth patch, whatever its area (issue 30: a small fillet merged into
// its wall costs nothing by area, and the engineer has lost a face): segment mIoU (patches
// matched one to one on their IoU, the mean over ground-truth patches, 0 when unmatched) and
// patch recall (the share of ground-truth patches matched with an IoU of at least 0.8), and the
// recall by patch size (<10, 10-29, 30-99, 100-299, >=300 faces).
//
// Prints every mesh, then per family (data folder and density): the means of each method,
// and the automatic mode's recall by size.
//
//   build/bin/score_against_ground_truth [DATA_DIR ...] [--planar] [--fine] [--filter SUBSTRING] [--dump DIR]
//                                        [--automatic-only] [--set FIELD=VALUE ...]
// --automatic-only scores the automatic mode alone (the other columns read "-"); --set changes a
// number of G2_automatic_settings by its field name (experiments: tune on some parts, check on others).
//   (default folders: ../shared/data/cad ../shared/data/random ../shared/data/real_labelled
//   ../shared/data/tessellated)
//
// A folder is searched recursively for meshes named <part>_<density>_<elem>.off(.gz) with a
// .labels file next to them (density coarse, medium, fine, large, stl_coarse, stl_fine; elem tri
// or quad). Fine and large meshes only with --fine.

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
#include <sys/stat.h>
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

// The sums of one family (a data folder and a density), per method.
struct Family_scores
{
  static constexpr int methods = 4; // automatic, single pass, CGAL sharp edges, CGAL planes
  double rand_index[methods] = {0., 0., 0., 0.};
  double miou[methods] = {0., 0., 0., 0.};
  double recall[methods] = {0., 0., 0., 0.};
  int exact[methods] = {0, 0, 0, 0}; // RI >= 0.99 with the exact patch count
  int meshes = 0;
  // the automatic mode's ground-truth patches by size class: found (IoU >= 0.8) and all
  static constexpr int size_classes = 5;
  std::size_t found_by_size[size_classes] = {0, 0, 0, 0, 0}, all_by_size[size_classes] = {0, 0, 0, 0, 0};
  // the automatic mode's misses: split, merged inside a smooth region, merged across a sharp edge, other
  std::size_t missed[4] = {0, 0, 0, 0};
  static int size_class(std::size_t faces) { return faces < 10 ? 0 : faces < 30 ? 1 : faces < 100 ? 2 : faces < 300 ? 3 : 4; }
  static const char* size_class_name(int k)
  {
    static const char* names[size_classes] = {"<10", "10-29", "30-99", "100-299", ">=300"};
    return names[k];
  }
  void add(int method, const sp_bench::Scores& s)
  {
    rand_index[method] += s.rand_index;
    miou[method] += s.segment_miou;
    recall[method] += s.patch_recall;
    exact[method] += (s.patches == s.truth_patches && s.rand_index >= 0.99);
    if(method != 0) return;
    missed[0] += s.missed_split;
    missed[1] += s.missed_merged_smooth;
    missed[2] += s.missed_merged_sharp;
    missed[3] += s.missed_other;
    for(std::size_t j = 0; j < s.truth_faces.size(); ++j)
    {
      const int k = size_class(s.truth_faces[j]);
      ++all_by_size[k];
      found_by_size[k] += s.truth_iou[j] >= sp_bench::found_patch_iou;
    }
  }
};

// A mesh of the data: its path without .off(.gz), its part, density and element type.
struct Mesh_file
{
  std::string stem, part, density, elem;
};

// The meshes below `dir` with a label file, by the naming of ../shared/data (see the top).
void find_meshes(const std::string& dir, std::vector<Mesh_file>& out)
{
  std::vector<std::string> names;
  if(DIR* d = opendir(dir.c_str()))
  {
    while(dirent* e = readdir(d))
      if(e->d_name[0] != '.') names.push_back(e->d_name);
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  for(const std::string& name : names)
  {
    const std::string path = dir + "/" + name;
    struct stat st;
    if(::stat(path.c_str(), &st) != 0) continue;
    if(S_ISDIR(st.st_mode)) { find_meshes(path, out); continue; }
    std::string stem = path;
    if(stem.size() > 7 && stem.compare(stem.size() - 7, 7, ".off.gz") == 0) stem.resize(stem.size() - 7);
    else if(stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".off") == 0) stem.resize(stem.size() - 4);
    else continue;
    if(!sp_bench::file_exists(stem + ".labels") && !sp_bench::file_exists(stem + ".labels.gz")) continue;
    const std::string base = stem.substr(stem.find_last_of('/') + 1);
    const std::size_t e = base.find_last_of('_');
    if(e == std::string::npos) continue;
    Mesh_file m{stem, "", "", base.substr(e + 1)};
    std::size_t d = base.find_last_of('_', e - 1);
    if(d == std::string::npos) continue;
    m.density = base.substr(d + 1, e - d - 1);
    if(d >= 4 && base.compare(d - 4, 4, "_stl") == 0) { m.density = "stl_" + m.density; d -= 4; }
    m.part = base.substr(0, d);
    if(!out.empty() && out.back().stem == m.stem) continue; // both .off and .off.gz
    out.push_back(m);
  }
}

// Sets the field `name` of the automatic settings; false if there is no such number.
bool set_automatic_field(SP::G2_automatic_settings& a, const std::string& name, double value)
{
  const std::map<std::string, double*> reals{
    {"peak_concavity_ratio", &a.peak_concavity_ratio}, {"peak_population_ratio", &a.peak_population_ratio},
    {"flatness_angle", &a.flatness_angle}, {"spread_quantile", &a.spread_quantile},
    {"peak_separation_factor", &a.peak_separation_factor}, {"peak_separation_quantile", &a.peak_separation_quantile},
    {"minimum_separability", &a.minimum_separability}, {"maximum_primitive_residual", &a.maximum_primitive_residual},
    {"minimum_primitive_gain", &a.minimum_primitive_gain}, {"maximum_merge_residual", &a.maximum_merge_residual},
    {"primitive_growth_tolerance", &a.primitive_growth_tolerance}, {"primitive_growth_angle", &a.primitive_growth_angle},
    {"minimum_misfit_residual", &a.minimum_misfit_residual}, {"maximum_misfit_leftover", &a.maximum_misfit_leftover},
    {"minimum_curvature_jump", &a.minimum_curvature_jump}, {"distinct_surfaces_fit_ratio", &a.distinct_surfaces_fit_ratio},
    {"freeform_join_fit_ratio", &a.freeform_join_fit_ratio},
    {"chord_kink_tolerance", &a.chord_kink_tolerance},
    {"maximum_chord_kink", &a.maximum_chord_kink}, {"merge_normal_angle", &a.merge_normal_angle},
    {"freeform_border_share", &a.freeform_border_share}, {"closer_primitive_ratio", &a.closer_primitive_ratio},
    {"closer_primitive_floor", &a.closer_primitive_floor}, {"exact_primitive_residual", &a.exact_primitive_residual},
    {"exact_parts_merge_residual", &a.exact_parts_merge_residual}};
  const std::map<std::string, std::size_t*> counts{
    {"minimum_cluster_size", &a.minimum_cluster_size}, {"maximum_depth", &a.maximum_depth},
    {"primitive_sample_faces", &a.primitive_sample_faces}, {"maximum_misfit_pieces", &a.maximum_misfit_pieces},
    {"primitive_refinement_steps", &a.primitive_refinement_steps},
    {"misfit_seed_faces", &a.misfit_seed_faces}, {"misfit_seed_candidates", &a.misfit_seed_candidates},
    {"misfit_refits", &a.misfit_refits}, {"own_fit_ratio", &a.own_fit_ratio},
    {"merge_fits_per_pair", &a.merge_fits_per_pair}, {"merge_fit_allowance", &a.merge_fit_allowance},
    {"border_face_rounds", &a.border_face_rounds}};
  if(reals.count(name)) *reals.at(name) = value;
  else if(counts.count(name)) *counts.at(name) = std::size_t(value);
  else if(name == "snapping_layers") a.snapping_layers = int(value);
  else if(name == "merge_on_one_primitive") a.merge_on_one_primitive = value != 0.;
  else if(name == "merge_across_creases") a.merge_across_creases = value != 0.;
  else if(name == "grow_primitives") a.grow_primitives = value != 0.;
  else if(name == "split_misfits") a.split_misfits = value != 0.;
  else return false;
  return true;
}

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
  bool planar = false, with_fine = false, automatic_only = false;
  SP::G2_automatic_settings automatic;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--planar") planar = true;
    else if(a == "--fine") with_fine = true;
    else if(a == "--filter" && i + 1 < argc) filter = argv[++i];
    else if(a == "--dump" && i + 1 < argc) dump = argv[++i];
    else if(a == "--automatic-only") automatic_only = true;
    else if(a == "--set" && i + 1 < argc)
    {
      const std::string field = argv[++i];
      const std::size_t eq = field.find('=');
      char* end = nullptr;
      const double value = eq == std::string::npos ? 0. : std::strtod(field.c_str() + eq + 1, &end);
      if(eq == std::string::npos || end == field.c_str() + eq + 1 || *end != '\0' ||
         !set_automatic_field(automatic, field.substr(0, eq), value))
      {
        std::cerr << "--set takes FIELD=NUMBER with a field of G2_automatic_settings, not " << field << "\n";
        return 2;
      }
    }
    else if(a.rfind("--", 0) == 0) { std::cerr << "unknown option " << a << "\n"; return 2; }
    else dirs.push_back(a);
  }
  const bool default_dirs = dirs.empty(); // a default folder that is absent is skipped
  if(dirs.empty())
    dirs = {"../shared/data/cad", "../shared/data/random", "../shared/data/real_labelled", "../shared/data/tessellated"};
  std::map<std::string, Family_scores> families;
  std::printf("%-34s %-10s %-5s %7s | %-22s | %-30s | %-24s | %-14s | %-14s | %6s\n", "part", "density", "elem",
              "faces", "G1 RI / MA / n (truth)", "automatic RI / mIoU / rec / n", "single RI / mIoU / rec", "CGAL sharp RI",
              "CGAL planes RI", "auto s");
  for(const std::string& dir : dirs)
  {
    std::vector<Mesh_file> meshes;
    find_meshes(dir, meshes);
    if(meshes.empty() && default_dirs) { std::cerr << "no data in " << dir << " (skipped)\n"; continue; }
    if(meshes.empty()) { std::cerr << "no data in " << dir << "\n"; return 1; }
    for(const Mesh_file& mf : meshes)
    {
      if((mf.density == "fine" || mf.density == "large") && !with_fine) continue;
      if(!filter.empty() && mf.stem.find(filter) == std::string::npos) continue;
      const std::string off = sp_bench::plain_copy(mf.stem + ".off", ".off");
      if(off.empty()) continue;
      const std::vector<long> truth = read_labels(sp_bench::plain_copy(mf.stem + ".labels", ".labels"));
      const std::vector<long> g1truth = read_labels(sp_bench::plain_copy(mf.stem + ".g1labels", ".g1labels"));
      Mesh mesh;
      SP::IO::Input_summary in;
      try { in = SP::IO::read_polygon_mesh_in_order(off, mesh); }
      catch(const std::exception& e) { std::cerr << e.what() << "\n"; continue; }
      if(truth.size() != num_faces(mesh)) { std::cerr << mf.stem << ": the labels do not match the faces\n"; continue; }
      CGAL::Real_timer t;
      t.start();
      SP::Hybrid_partitioner hp(mesh, SP::parameters::g2_mode(SP::G2_mode::AUTOMATIC)
                                        .use_planar_regions(planar)
                                        .g2_automatic_settings(automatic));
      t.stop();
      const std::vector<double>& area = hp.face_areas();
      std::vector<long> hybrid(hp.face_patches().begin(), hp.face_patches().end());
      std::vector<long> g1(hp.face_g1_patches().begin(), hp.face_g1_patches().end());
      // the peers, unless --automatic-only (their columns then read "-")
      std::vector<long> paper, sharp(automatic_only ? 0 : hybrid.size(), 0), planes;
      if(!automatic_only)
      {
        SP::Hybrid_partitioner single(mesh, SP::parameters::g2_mode(SP::G2_mode::SINGLE).use_planar_regions(planar));
        paper.assign(single.face_patches().begin(), single.face_patches().end());
        auto pid = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:pid", 0).first;
        auto eif = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
        PMP::sharp_edges_segmentation(mesh, 30., eif, pid);
        for(auto f : mesh.faces()) sharp[f.idx()] = long(pid[f]);
        planes = cgal_plane_regions(mesh);
      }

      const std::string name = mf.part + "_" + mf.density + "_" + mf.elem;
      if(!dump.empty())
      {
        // one line per face: our patch, the truth, the face area, our G1 patch (for offline analysis)
        std::ofstream out(dump + "/" + name + ".txt");
        for(std::size_t f = 0; f < hybrid.size(); ++f)
          out << hybrid[f] << ' ' << truth[f] << ' ' << area[f] << ' ' << g1[f] << '\n';
      }
      const sp_bench::Scores sh = sp_bench::score(hybrid, truth, area, g1truth);
      sp_bench::Scores ss, sc, sp;
      if(!automatic_only)
      {
        ss = sp_bench::score(paper, truth, area, g1truth);
        sc = sp_bench::score(sharp, truth, area);
        sp = sp_bench::score(planes, truth, area);
      }
      char a[64], b[64], c[64] = "-", e[64] = "-", g[64] = "-";
      if(g1truth.size() == truth.size())
      {
        const sp_bench::Scores sg = sp_bench::score(g1, g1truth, area);
        std::snprintf(a, sizeof a, "%.3f / %.3f / %zu (%zu)", sg.rand_index, sg.matched_accuracy, sg.patches, sg.truth_patches);
      }
      else std::snprintf(a, sizeof a, "-");
      std::snprintf(b, sizeof b, "%.3f / %.3f / %.3f / %zu (%zu)", sh.rand_index, sh.segment_miou, sh.patch_recall,
                    sh.patches, sh.truth_patches);
      if(!automatic_only)
      {
        std::snprintf(c, sizeof c, "%.3f / %.3f / %.3f", ss.rand_index, ss.segment_miou, ss.patch_recall);
        std::snprintf(e, sizeof e, "%.3f / %.3f", sc.rand_index, sc.segment_miou);
        std::snprintf(g, sizeof g, "%.3f / %.3f", sp.rand_index, sp.segment_miou);
      }
      std::printf("%-34s %-10s %-5s %7zu | %-22s | %-30s | %-24s | %-14s | %-14s | %6.2f\n", mf.part.c_str(),
                  mf.density.c_str(), mf.elem.c_str(), in.polygons.size(), a, b, c, e, g, t.time());
      Family_scores& fam = families[folder_name(dir) + " " + mf.density];
      fam.add(0, sh);
      if(!automatic_only)
      {
        fam.add(1, ss);
        fam.add(2, sc);
        fam.add(3, sp);
      }
      ++fam.meshes;
    }
  }
  std::printf("\nmeans per family: area-weighted Rand index / segment mIoU / patch recall (IoU >= %.1f)\n",
              sp_bench::found_patch_iou);
  std::printf("%-24s %6s | %-20s | %-20s | %-20s | %-20s\n", "family", "meshes", "automatic", "single pass",
              "CGAL G1 (30 deg)", "CGAL planes");
  for(const auto& f : families)
  {
    const Family_scores& fs = f.second;
    std::printf("%-24s %6d |", f.first.c_str(), fs.meshes);
    for(int m = 0; m < Family_scores::methods; ++m)
      if(m > 0 && automatic_only) std::printf(" %-18s |", "-");
      else std::printf(" %.4f %.3f %.3f |", fs.rand_index[m] / fs.meshes, fs.miou[m] / fs.meshes, fs.recall[m] / fs.meshes);
    std::printf("\n");
  }
  std::printf("\nautomatic mode: patch recall by ground-truth patch size (found / all); the misses: split,\n"
              "merged inside a smooth region, merged across a sharp edge G1 does not see, other\n");
  std::printf("%-24s", "family");
  for(int k = 0; k < Family_scores::size_classes; ++k) std::printf(" | %-16s", Family_scores::size_class_name(k));
  std::printf(" | %-6s %-6s %-6s %-6s\n", "split", "smooth", "sharp", "other");
  for(const auto& f : families)
  {
    const Family_scores& fs = f.second;
    std::printf("%-24s", f.first.c_str());
    for(int k = 0; k < Family_scores::size_classes; ++k)
    {
      char cell[32];
      std::snprintf(cell, sizeof cell, "%.2f (%zu/%zu)", fs.all_by_size[k] ? double(fs.found_by_size[k]) / fs.all_by_size[k] : 0.,
                    fs.found_by_size[k], fs.all_by_size[k]);
      std::printf(" | %-16s", cell);
    }
    std::printf(" | %-6zu %-6zu %-6zu %-6zu\n", fs.missed[0], fs.missed[1], fs.missed[2], fs.missed[3]);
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
