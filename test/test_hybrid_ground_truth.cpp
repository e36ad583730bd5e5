// The hybrid pipeline against ground-truth patches: the bundled part (always), and the
// meshes of ../shared/data (cad, random, real_labelled) where present. Bounds are the scores measured when
// the defaults were set (benchmark/score_against_ground_truth), so a regression fails here.
#include "skip.h"

#include "../benchmark/include/data_files.h"         // plain copies of the compressed data
#include "../benchmark/include/partition_scoring.h" // the scores of score_against_ground_truth

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <cstdio>
#include <dirent.h>
#include <cstdlib>
#include <initializer_list>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;

namespace {

sp_bench::Scores score_file(const std::string& off, const std::string& labels, SP::G2_mode mode = SP::G2_mode::AUTOMATIC,
                            const SP::G2_automatic_settings& automatic = SP::G2_automatic_settings())
{
  Mesh m;
  SP::IO::read_polygon_mesh_in_order(off, m);
  const std::vector<long> truth = SP::IO::read_labels(labels);
  REQUIRE(truth.size() == num_faces(m));
  SP::Hybrid_partitioner hp(m, SP::parameters::g2_mode(mode).g2_automatic_settings(automatic));
  std::vector<long> ours(hp.face_patches().begin(), hp.face_patches().end());
  return sp_bench::score(ours, truth, hp.face_areas());
}

// The scores of a mesh of ../shared/data by its path without extension (plain or .gz files).
sp_bench::Scores score_shared_mesh(const std::string& stem)
{
  const std::string off = sp_bench::plain_copy(stem + ".off", ".off");
  const std::string labels = sp_bench::plain_copy(stem + ".labels", ".labels");
  REQUIRE(!off.empty());
  REQUIRE(!labels.empty());
  return score_file(off, labels);
}

// The names in `dir` that end with `suffix`, without it.
std::vector<std::string> names_ending_with(const std::string& dir, const std::string& suffix)
{
  std::vector<std::string> out;
  if(DIR* d = opendir(dir.c_str()))
  {
    while(dirent* e = readdir(d))
    {
      const std::string name = e->d_name;
      if(name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        out.push_back(name.substr(0, name.size() - suffix.size()));
    }
    closedir(d);
  }
  return out;
}

} // namespace

TEST_CASE("bundled part: 16 patches of the CAD model, 7 of them tangent-only", "[hybrid][data]")
{
  const std::string d = SP_EXAMPLE_DATA_DIR;
  const sp_bench::Scores s = score_file(d + "/plate_holes.off", d + "/plate_holes.labels");
  CHECK(s.patches == 16);
  CHECK(s.rand_index > 0.999);        // measured 1.000
  CHECK(s.matched_accuracy > 0.99);   // measured 0.998
  // the paper's single pass with its 5% rules loses the small corner fillets
  const sp_bench::Scores single = score_file(d + "/plate_holes.off", d + "/plate_holes.labels", SP::G2_mode::SINGLE);
  CHECK(single.rand_index > 0.97);
}

TEST_CASE("medium meshes of the development parts", "[hybrid][data]")
{
  const std::string dir = std::string(SP_SHARED_DATA_DIR) + "/cad";
  if(!std::ifstream(dir + "/box_fillet/box_fillet_medium_tri.off"))
  {
    SP_SKIP(dir << " is absent; the hybrid ground-truth test did not run");
  }
  struct Expect { const char* stem; std::size_t patches; double rand_index; };
  // counts and Rand indices measured with the defaults (see the manual), with a small margin
  const Expect cases[] = {
    {"box_fillet/box_fillet_medium_tri", 26, 0.995},      {"box_fillet/box_fillet_medium_quad", 26, 0.995},
    {"cylinder_fillet/cylinder_fillet_medium_tri", 4, 0.98}, {"cylinder_fillet/cylinder_fillet_medium_quad", 4, 0.99},
    {"plate_holes/plate_holes_medium_quad", 16, 0.995},    {"box_chamfer/box_chamfer_medium_tri", 26, 0.999},
    {"cylinder/cylinder_medium_tri", 3, 0.999},            {"fused_primitives/fused_primitives_medium_tri", 14, 0.995},
    // the torus bend between its legs (the growth of primitives into misfits; 0.65 before it)
    {"pipe_elbow/pipe_elbow_medium_tri", 5, 0.975},        {"pipe_elbow/pipe_elbow_coarse_tri", 5, 0.985},
  };
  for(const Expect& e : cases)
  {
    const std::string stem = dir + "/" + e.stem;
    const sp_bench::Scores s = score_file(stem + ".off", stem + ".labels");
    INFO(e.stem << ": " << s.patches << " patches, RI " << s.rand_index);
    CHECK(s.patches == e.patches);
    CHECK(s.rand_index >= e.rand_index);
  }
}

TEST_CASE("random parts: the levels of each family", "[hybrid][data][random]")
{
  const std::string dir = std::string(SP_SHARED_DATA_DIR) + "/random";
  if(!std::ifstream(dir + "/rand_0036/rand_0036_medium_tri.off.gz"))
    SP_SKIP(dir << " is absent; the random-part levels did not run");
  // Mean area-weighted RI per family, measured with the defaults (even seeds tuned, odd seeds
  // checked; the manual's table): automatic 0.987 coarse, 0.996 medium; the single pass 0.861
  // and 0.903. Bounds sit 0.01-0.03 under them, so that a change of the rules that costs one
  // mesh in ten a tenth of its RI fails here. The exact patch count: 10 coarse and 26 medium
  // meshes with the merge (10 and 20 before it); the bounds leave 3 meshes of slack.
  // Per patch (issue 30; session 15, score_against_ground_truth): the automatic mode's mean
  // segment mIoU 0.741 coarse, 0.829 medium, patch recall 0.638 and 0.798; the single pass's
  // recall 0.349 and 0.486. Bounds 0.03 under them: one mesh in ten losing a third of its patches.
  struct Family
  {
    const char* density;
    double automatic, single;
    int minimum_exact;
    double miou, recall;
    double sum[2] = {0., 0.}, miou_sum = 0., recall_sum[2] = {0., 0.};
    int n = 0, exact = 0;
  };
  // With the misfit split (session 16): medium mIoU 0.912, recall 0.884 (coarse unchanged);
  // with the merge across chord kinks and clusters of 5 faces (session 17): coarse RI 0.991,
  // mIoU 0.816, recall 0.719; medium mIoU 0.920, recall 0.888. With clusters of 1 face and the
  // merge's own fits (session 18): coarse mIoU 0.842, recall 0.756; medium 0.937, 0.918. With
  // border faces moved to their primitives (session 20): coarse 0.872, 0.798; medium 0.940,
  // 0.922. With the misfit split's seams judged by measured curvature (session 21): coarse
  // 0.877, 0.794; medium 0.956, 0.940; with border faces that lie on their own primitive
  // only loosely moved too (session 21): coarse 0.897, 0.832; medium 0.961, 0.945. With the
  // fits refined by Gauss-Newton steps and the merge at 0.07 (session 22): coarse 0.921,
  // 0.868; medium 0.965, 0.945. With the misfit split's growth judged by the faces' own
  // normals and the free sets of faces on primitives of their own as pieces (session 23):
  // coarse 0.941, 0.903; medium 0.968, 0.948. The bounds follow, 0.02-0.03 under.
  Family families[] = {{"coarse", 0.98, 0.83, 7, 0.92, 0.87}, {"medium", 0.985, 0.88, 23, 0.94, 0.92}};
  for(int seed = 0; seed < 40; ++seed)
    for(Family& fam : families)
      for(const char* elem : {"tri", "quad"})
      {
        char name[32];
        std::snprintf(name, sizeof name, "rand_%04d", seed);
        const std::string stem = dir + "/" + name + "/" + name + "_" + fam.density + "_" + elem;
        const std::string off = sp_bench::plain_copy(stem + ".off", ".off");
        if(off.empty()) continue;
        const std::string labels = sp_bench::plain_copy(stem + ".labels", ".labels");
        REQUIRE(!labels.empty());
        const sp_bench::Scores a = score_file(off, labels);
        const sp_bench::Scores p = score_file(off, labels, SP::G2_mode::SINGLE);
        fam.sum[0] += a.rand_index;
        fam.sum[1] += p.rand_index;
        fam.miou_sum += a.segment_miou;
        fam.recall_sum[0] += a.patch_recall;
        fam.recall_sum[1] += p.patch_recall;
        fam.exact += (a.patches == a.truth_patches);
        ++fam.n;
      }
  for(const Family& fam : families)
  {
    INFO(fam.density << ": " << fam.n << " meshes, automatic " << fam.sum[0] / fam.n << ", single " << fam.sum[1] / fam.n
                     << ", exact patch count " << fam.exact << ", mIoU " << fam.miou_sum / fam.n << ", recall "
                     << fam.recall_sum[0] / fam.n << " (single " << fam.recall_sum[1] / fam.n << ")");
    REQUIRE(fam.n > 50);
    CHECK(fam.sum[0] / fam.n >= fam.automatic);
    CHECK(fam.sum[1] / fam.n >= fam.single);
    CHECK(fam.sum[0] >= fam.sum[1]); // the automatic mode is never below the paper's single pass
    CHECK(fam.exact >= fam.minimum_exact);
    CHECK(fam.miou_sum / fam.n >= fam.miou);
    CHECK(fam.recall_sum[0] / fam.n >= fam.recall);
    CHECK(fam.recall_sum[0] >= fam.recall_sum[1]); // nor below its recall
  }
}

TEST_CASE("fillets that curvature cannot tell apart come apart by their primitives", "[hybrid][data][random]")
{
  // Freeform tops with the four vertical edges filleted: curvature leaves the four fillets in
  // one patch (7 patches of 10, recall 0.6, measured without the misfit split); that patch
  // lies on no primitive, and the primitives grown over it are the four fillets (10 of 10,
  // recall 1.0 on both). Without the split the bound fails, so the test can fail.
  const std::string dir = std::string(SP_SHARED_DATA_DIR) + "/random";
  if(!std::ifstream(dir + "/rand_0026/rand_0026_medium_tri.off.gz"))
    SP_SKIP(dir << " is absent; the misfit split on data did not run");
  for(const char* name : {"rand_0024", "rand_0026"})
  {
    const std::string stem = dir + "/" + name + "/" + name + "_medium_tri";
    const std::string off = sp_bench::plain_copy(stem + ".off", ".off");
    const std::string labels = sp_bench::plain_copy(stem + ".labels", ".labels");
    REQUIRE(!off.empty());
    REQUIRE(!labels.empty());
    for(bool split : {true, false})
    {
      SP::G2_automatic_settings automatic;
      automatic.split_misfits = split;
      const sp_bench::Scores s = score_file(off, labels, SP::G2_mode::AUTOMATIC, automatic);
      INFO(name << (split ? " with" : " without") << " the misfit split: " << s.patches << " patches, recall " << s.patch_recall);
      if(split)
      {
        CHECK(s.patches == 10);
        CHECK(s.patch_recall >= 0.99);
      }
      else CHECK(s.patch_recall < 0.7);
    }
  }
}

TEST_CASE("real parts: segment mIoU and patch recall of each family", "[hybrid][data][real]")
{
  // 19 real STEP parts (../shared/data/real_labelled), per ground-truth patch whatever its
  // area (issue 30). Measured in session 15 (score_against_ground_truth): automatic mIoU 0.812
  // coarse, 0.935 medium, recall 0.777 and 0.913; the single pass's recall 0.728 and 0.839.
  // With the merge across chord kinks and clusters of 5 faces (session 17): mIoU 0.875
  // coarse, 0.951 medium, recall 0.864 and 0.929. With clusters of 1 face (session 18):
  // mIoU 0.881 and 0.959, recall 0.870 and 0.937. With the normal-curvature fit on patches of
  // too few points for the quadric (session 19): coarse mIoU 0.911, recall 0.895. With border
  // faces moved to their primitives (session 20): mIoU 0.917 and 0.964, recall 0.899 and 0.951.
  // Bounds 0.02-0.03 under them (one part in ten losing a quarter of its patches).
  const std::string dir = std::string(SP_SHARED_DATA_DIR) + "/real_labelled/meshes";
  if(!std::ifstream(dir + "/ps_b123d_m6_countersunk_screw_coarse_tri.off"))
    SP_SKIP(dir << " is absent; the real-part levels did not run");
  // the parts: the names of the coarse meshes
  const std::vector<std::string> parts = names_ending_with(dir, "_coarse_tri.off");
  for(const char* density : {"coarse", "medium"})
  {
    double miou = 0., recall[2] = {0., 0.};
    int n = 0;
    for(const std::string& part : parts)
    {
      const std::string stem = dir + "/" + part + "_" + density + "_tri";
      const std::string off = sp_bench::plain_copy(stem + ".off", ".off");
      const std::string labels = sp_bench::plain_copy(stem + ".labels", ".labels");
      REQUIRE(!off.empty());
      REQUIRE(!labels.empty());
      const sp_bench::Scores a = score_file(off, labels);
      const sp_bench::Scores p = score_file(off, labels, SP::G2_mode::SINGLE);
      miou += a.segment_miou;
      recall[0] += a.patch_recall;
      recall[1] += p.patch_recall;
      ++n;
    }
    INFO(density << ": " << n << " meshes, mIoU " << miou / n << ", recall " << recall[0] / n << " (single " << recall[1] / n << ")");
    REQUIRE(n == 19);
    const bool coarse = std::string(density) == "coarse";
    CHECK(miou / n >= (coarse ? 0.89 : 0.94));
    CHECK(recall[0] / n >= (coarse ? 0.87 : 0.93));
    CHECK(recall[0] >= recall[1]); // the automatic mode finds at least the single pass's patches
  }
}

TEST_CASE("plates whose fillets are one or two elements wide: the planes come apart", "[hybrid][data][random]")
{
  // Coarse quad meshes of plates with fillets of radius 0.65 and 0.91: every fillet node lies
  // on a G2 boundary, the pieces of the split mix curvatures and guard 3's separability
  // rejected it (RI 0.323 with 1 patch, 0.728); its primitive test keeps it (0.940, 0.994).
  const std::string dir = std::string(SP_SHARED_DATA_DIR) + "/random";
  if(!std::ifstream(dir + "/rand_0016/rand_0016_coarse_quad.off.gz"))
    SP_SKIP(dir << " is absent; the narrow-fillet plates did not run");
  const struct { const char* name; double rand_index; } cases[] = {{"rand_0016", 0.92}, {"rand_0023", 0.98}};
  for(const auto& c : cases)
  {
    const sp_bench::Scores s = score_shared_mesh(dir + "/" + c.name + "/" + c.name + "_coarse_quad");
    INFO(c.name << ": " << s.patches << " patches, RI " << s.rand_index);
    CHECK(s.rand_index >= c.rand_index);
  }
}

TEST_CASE("a plane and its tangent torus fillet, each exact, do not merge on a loose torus", "[hybrid][data][random]")
{
  // A plane and the torus fillet tangent to it: the union fits one torus at 0.04 mean edge
  // lengths, within the merge's 0.07, while each part fits its own primitive to 1e-8. Until
  // session 25 they merged (rand_0017 coarse 9 patches, recall 0.80; rand_0035 medium 11,
  // 0.92); two exact parts now merge only within exact_parts_merge_residual (0.01).
  const std::string dir = std::string(SP_SHARED_DATA_DIR) + "/random";
  if(!std::ifstream(dir + "/rand_0017/rand_0017_coarse_tri.off.gz"))
    SP_SKIP(dir << " is absent; the tangent torus fillets did not run");
  for(const char* name : {"rand_0017/rand_0017_coarse_tri", "rand_0035/rand_0035_medium_tri"})
  {
    const sp_bench::Scores s = score_shared_mesh(dir + "/" + name);
    INFO(name << ": " << s.patches << " patches (truth " << s.truth_patches << "), recall " << s.patch_recall);
    CHECK(s.patches == s.truth_patches);
    CHECK(s.patch_recall >= 0.95);
  }
}

namespace {

// Each mesh of `stems` (under `shared`) comes out with the truth's patch count and at least
// `minimum_recall` of patch recall.
void check_exact_counts(const std::string& shared, std::initializer_list<const char*> stems, double minimum_recall)
{
  for(const char* stem : stems)
  {
    const sp_bench::Scores s = score_shared_mesh(shared + "/" + stem);
    INFO(stem << ": " << s.patches << " patches for " << s.truth_patches << ", recall " << s.patch_recall);
    CHECK(s.patches == s.truth_patches);
    CHECK(s.patch_recall >= minimum_recall);
  }
}

} // namespace

TEST_CASE("coarse corner spheres cut by a crease of their chords: each sphere whole", "[hybrid][data][random]")
{
  // gmsh's coarse meshes of corner blends: an octant of a sphere in 6 triangles, whose chords
  // turn by 43 degrees where the fillets around them turn by 11, so that mark_creases finds a
  // crease inside the G1 patch. The 2 triangles behind it, too few nodes for a fit, went to a
  // fillet ("freeform"), although their nodes lie on the sphere across the crease to 3e-8.
  // Before session 28: box_fillet recall 0.69 (all 8 spheres), rand_0018 0.90, rand_0036 0.90.
  const std::string shared = SP_SHARED_DATA_DIR;
  if(!std::ifstream(shared + "/cad/box_fillet/box_fillet_coarse_tri.off") ||
     !std::ifstream(shared + "/random/rand_0036/rand_0036_coarse_tri.off.gz"))
    SP_SKIP(shared << " is absent; the coarse corner spheres did not run");
  // measured 1.000 on all three
  check_exact_counts(shared, {"cad/box_fillet/box_fillet_coarse_tri", "random/rand_0018/rand_0018_coarse_tri",
                              "random/rand_0036/rand_0036_coarse_tri"}, 0.99);
}

TEST_CASE("freeform faces cut by their curvature variation: each whole again", "[hybrid][data][random]")
{
  // B-spline faces that the recursion cut where their curvature varies, into pieces that each
  // fit some primitive loosely (one of them beyond the merge's residual): step 5b joins them.
  // Before session 29: rand_0001 49 patches for 48 (a 28-face face in two halves), rand_0020
  // 11 for 10, rand_0027 11 for 10.
  const std::string shared = SP_SHARED_DATA_DIR;
  if(!std::ifstream(shared + "/random/rand_0001/rand_0001_medium_tri.off.gz"))
    SP_SKIP(shared << " is absent; the freeform faces did not run");
  // measured 1.000, 1.000 and 1.000
  check_exact_counts(shared, {"random/rand_0001/rand_0001_medium_tri", "random/rand_0020/rand_0020_medium_tri",
                              "random/rand_0027/rand_0027_medium_tri"}, 0.97);
}

TEST_CASE("border faces that lie exactly on their own primitive stay, whatever their nodes' normals", "[hybrid][data][random]")
{
  // rand_0035 coarse: a torus fillet of radius 2.6 meshed with edges of 2, whose nodes'
  // quadric normals miss the torus's by over 5 degrees (the strict test of step 5), though
  // its faces lie on it to 1e-8. Step 5 moved them to the tangent plane beside it, whose fit
  // (with 3 of them, a torus at 6e-5 edge lengths) held them loosely; the merge then joined
  // the plane and the fillet again, a "freeform" patch of both (11 patches for 12, recall
  // 0.67 before session 28). The same on ps_trimesh_base_interface's STL coarse export
  // (recall 0.83 before).
  const std::string shared = SP_SHARED_DATA_DIR;
  if(!std::ifstream(shared + "/random/rand_0035/rand_0035_coarse_tri.off.gz") ||
     !std::ifstream(shared + "/tessellated/real/ps_trimesh_base_interface_stl_coarse_tri.off"))
    SP_SKIP(shared << " is absent; the exact border faces did not run");
  const struct { const char* stem; double recall; } cases[] = {
    {"random/rand_0035/rand_0035_coarse_tri", 0.8},                       // measured 0.833
    {"tessellated/real/ps_trimesh_base_interface_stl_coarse_tri", 0.95}}; // measured 1.000
  for(const auto& c : cases)
  {
    const sp_bench::Scores s = score_shared_mesh(shared + "/" + c.stem);
    INFO(c.stem << ": " << s.patches << " patches for " << s.truth_patches << ", recall " << s.patch_recall);
    CHECK(s.patches == s.truth_patches);
    CHECK(s.patch_recall >= c.recall);
  }
}

TEST_CASE("a tessellation's fillets and corner tori in one patch that fits a sphere loosely: it splits", "[hybrid][data][tessellated]")
{
  // rand_0007's STL fine export: cylindrical fillets of 32 faces and the tori they run into,
  // one radius, in one patch of 337 faces that fits a sphere at 0.012 mean edge lengths
  // (RMS), while each of its pieces fits its own primitive to 1e-4. The misfit split looked
  // only beyond 0.05 and left it whole: recall 0.52; from 0.005 it splits: 0.70.
  const std::string stem = std::string(SP_SHARED_DATA_DIR) + "/tessellated/random/rand_0007_stl_fine_tri";
  if(!std::ifstream(stem + ".off")) SP_SKIP(stem << ".off is absent; the loose misfit did not run");
  const sp_bench::Scores s = score_file(stem + ".off", stem + ".labels");
  INFO(s.patches << " patches, RI " << s.rand_index << ", recall " << s.patch_recall);
  CHECK(s.patch_recall >= 0.65);
}

TEST_CASE("STL rectangles of two triangles beside their fillets: each its own patch", "[hybrid][data][tessellated]")
{
  // ps_pyocc_multishape_v3's STL exports: an arch (a cylinder of 64 slivers) runs tangent into
  // two planes, each a rectangle of 2 triangles whose 4 nodes are too few for a fit. Before
  // session 27 the arch and its planes were one "freeform" patch (26 patches for 28 on
  // both exports, recall 0.89); the recursion also cut one triangle out of a rectangle.
  for(const char* variant : {"stl_fine", "stl_coarse"})
  {
    const std::string stem = std::string(SP_SHARED_DATA_DIR) + "/tessellated/real/ps_pyocc_multishape_v3_" + variant + "_tri";
    if(!std::ifstream(stem + ".off")) SP_SKIP(stem << ".off is absent; the rectangles did not run");
    const sp_bench::Scores s = score_file(stem + ".off", stem + ".labels");
    INFO(variant << ": " << s.patches << " patches for " << s.truth_patches << ", recall " << s.patch_recall);
    CHECK(s.patches == s.truth_patches);
    CHECK(s.patch_recall >= 0.95);
  }
}

TEST_CASE("CAD tessellations: segment mIoU and patch recall of each family", "[hybrid][data][tessellated]")
{
  // The STL exports of the development parts (../shared/data/tessellated: cad, 12 of random,
  // all of real_labelled; 39 meshes per variant). Measured in session 17
  // (score_against_ground_truth): automatic RI / mIoU / recall 0.958 / 0.865 / 0.846 fine,
  // 0.920 / 0.801 / 0.713 coarse; session 18 (clusters of 1 face): 0.958 / 0.868 / 0.855 and
  // 0.943 / 0.821 / 0.730; session 19 (the normal-curvature fit where the quadric is poorly
  // posed on sliver rows): 0.970 / 0.882 / 0.864 and 0.955 / 0.838 / 0.743; session 20
  // (border faces moved to their primitives): 0.988 / 0.899 / 0.885 and 0.970 / 0.852 / 0.783;
  // session 21: 0.992 / 0.903 / 0.887 and 0.975 / 0.859 / 0.812; session 22 (refined fits):
  // 0.993 / 0.905 / 0.889 and 0.976 / 0.857 / 0.811; session 23 (the misfit split's free sets
  // on primitives of their own): 0.993 / 0.908 / 0.892 and 0.984 / 0.871 / 0.820; session 24
  // (exact fits told apart by the faces' normals; a face strictly on its own primitive joins
  // an exact neighbour's): 0.995 / 0.923 / 0.911 and 0.986 / 0.896 / 0.864; session 25 (the
  // misfit split from 0.005 edge lengths): 0.995 / 0.926 / 0.915 and 0.986 / 0.899 / 0.869;
  // session 27 (planes of 4-5 nodes): 0.996 / 0.938 / 0.929 and 0.986 / 0.914 / 0.886.
  // Before session 18, 0.927 / 0.773 / 0.749 and 0.894 / 0.726 / 0.659:
  // a union of too few nodes for a fit (the two triangles of a plane) had residual 0 and
  // merged, faces across the primitive (a disk whose nodes are on its cylinder's rim) were
  // not looked at, and clusters below 20 faces (a fillet of a few rows) merged away. Bounds
  // 0.02-0.03 under today's.
  const std::string dir = std::string(SP_SHARED_DATA_DIR) + "/tessellated";
  if(!std::ifstream(dir + "/cad/box_fillet_stl_fine_tri.off"))
    SP_SKIP(dir << " is absent; the tessellation levels did not run");
  for(const char* variant : {"stl_fine", "stl_coarse"})
  {
    const std::string suffix = std::string("_") + variant + "_tri";
    double rand_index[2] = {0., 0.}, miou = 0., recall[2] = {0., 0.};
    int n = 0;
    for(const char* family : {"cad", "random", "real"})
      for(const std::string& part : names_ending_with(dir + "/" + family, suffix + ".off"))
      {
        const std::string stem = dir + "/" + family + "/" + part + suffix;
        const sp_bench::Scores a = score_file(stem + ".off", stem + ".labels");
        const sp_bench::Scores p = score_file(stem + ".off", stem + ".labels", SP::G2_mode::SINGLE);
        rand_index[0] += a.rand_index;
        rand_index[1] += p.rand_index;
        miou += a.segment_miou;
        recall[0] += a.patch_recall;
        recall[1] += p.patch_recall;
        ++n;
      }
    INFO(variant << ": " << n << " meshes, RI " << rand_index[0] / n << " (single " << rand_index[1] / n << "), mIoU "
                 << miou / n << ", recall " << recall[0] / n << " (single " << recall[1] / n << ")");
    REQUIRE(n == 39);
    const bool fine = std::string(variant) == "stl_fine";
    CHECK(rand_index[0] / n >= (fine ? 0.97 : 0.96));
    CHECK(miou / n >= (fine ? 0.90 : 0.87));
    CHECK(recall[0] / n >= (fine ? 0.88 : 0.84));
    CHECK(rand_index[0] >= rand_index[1]); // issue 31: never below the paper's single pass
    CHECK(recall[0] >= recall[1]);
  }
}
