// The hybrid pipeline against ground-truth patches: the bundled part (always), and the
// medium meshes of ../shared/data/cad where present. Bounds are the scores measured when
// the defaults were set (benchmark/score_against_ground_truth), so a regression fails here.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "partition_scoring.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <fstream>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;

namespace {

sp_bench::Scores score_file(const std::string& off, const std::string& labels, SP::G2_mode mode = SP::G2_mode::AUTOMATIC)
{
  Mesh m;
  SP::IO::read_polygon_mesh_in_order(off, m);
  std::vector<long> truth;
  std::ifstream in(labels);
  for(long x; in >> x;) truth.push_back(x);
  REQUIRE(truth.size() == num_faces(m));
  SP::Hybrid_partitioner hp(m, SP::parameters::g2_mode(mode));
  std::vector<long> ours(hp.face_patches().begin(), hp.face_patches().end());
  return sp_bench::score(ours, truth, hp.face_areas());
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
    WARN("SKIPPED: " << dir << " is absent; the hybrid ground-truth test did not run");
    return;
  }
  struct Expect { const char* stem; std::size_t patches; double rand_index; };
  // counts and Rand indices measured with the defaults (see the manual), with a small margin
  const Expect cases[] = {
    {"box_fillet/box_fillet_medium_tri", 26, 0.995},      {"box_fillet/box_fillet_medium_quad", 26, 0.995},
    {"cylinder_fillet/cylinder_fillet_medium_tri", 4, 0.98}, {"cylinder_fillet/cylinder_fillet_medium_quad", 4, 0.99},
    {"plate_holes/plate_holes_medium_quad", 16, 0.995},    {"box_chamfer/box_chamfer_medium_tri", 26, 0.999},
    {"cylinder/cylinder_medium_tri", 3, 0.999},            {"fused_primitives/fused_primitives_medium_tri", 14, 0.995},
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
