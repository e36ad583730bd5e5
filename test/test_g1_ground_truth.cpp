// The G1 ground truth of ../shared/data/cad (.g1labels) is reproduced exactly on every mesh
// where one threshold separates it: the largest normal angle inside a region is below the
// smallest across a sharp boundary (the data README's table; the cone apex and coarse
// fillets are the known exceptions). Skips with a message when the data is absent.
#include "skip.h"
#include "../benchmark/include/data_files.h" // plain copies of the compressed data

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/g1_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;

namespace {

// true if a and b are the same partition up to renaming
bool same_partition(const std::vector<long>& a, const std::vector<long>& b)
{
  if(a.size() != b.size()) return false;
  std::map<long, long> ab, ba;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    auto x = ab.emplace(a[i], b[i]), y = ba.emplace(b[i], a[i]);
    if(x.first->second != b[i] || y.first->second != a[i]) return false;
  }
  return true;
}

} // namespace

TEST_CASE("G1 partition reproduces the .g1labels ground truth", "[g1][data]")
{
  const std::string dir = std::string(SP_SHARED_DATA_DIR) + "/cad";
  if(!sp_bench::file_exists(dir + "/box_fillet/box_fillet.json"))
  {
    SP_SKIP(dir << " is absent; the G1 ground-truth test did not run");
  }
  int checked = 0, skipped = 0;
  for(const char* part : {"box_chamfer", "box_fillet", "cone", "cylinder", "cylinder_fillet", "fused_primitives",
                          "pipe_elbow", "plate_holes"})
    for(const char* density : {"coarse", "medium", "fine"})
      for(const char* elem : {"tri", "quad"})
      {
        const std::string stem = dir + "/" + part + "/" + part + "_" + density + "_" + elem;
        const std::string off = sp_bench::plain_copy(stem + ".off", ".off");
        if(off.empty()) continue;
        const std::vector<long> truth = SP::IO::read_labels(sp_bench::plain_copy(stem + ".g1labels", ".labels"));
        Mesh m;
        SP::IO::read_polygon_mesh_in_order(off, m);
        REQUIRE(num_faces(m) == truth.size());
        // the separating interval of this mesh
        double inside = 0., across = 180.;
        for(auto e : m.edges())
        {
          if(m.is_border(e)) continue;
          const auto f = m.face(m.halfedge(e)), g = m.face(m.opposite(m.halfedge(e)));
          auto normal = [&m](Mesh::Face_index ff) {
            K::Vector_3 n(0, 0, 0);
            for(auto h : CGAL::halfedges_around_face(m.halfedge(ff), m))
              n = n + CGAL::cross_product(m.point(m.source(h)) - CGAL::ORIGIN, m.point(m.target(h)) - CGAL::ORIGIN);
            return n / std::sqrt(n.squared_length());
          };
          const double ang = std::acos(std::max(-1., std::min(1., normal(f) * normal(g)))) * 180. / CGAL_PI;
          if(truth[f.idx()] == truth[g.idx()]) inside = std::max(inside, ang);
          else across = std::min(across, ang);
        }
        if(!(inside < across))
        {
          ++skipped;
          std::cout << "not separable by one threshold (inside " << inside << " >= across " << across << "): " << stem << "\n";
          continue;
        }
        const double angle = (inside < 30. && 30. < across) ? 30. : 0.5 * (inside + across);
        auto pid = m.add_property_map<Mesh::Face_index, std::size_t>("f:p", 0).first;
        SP::g1_partition(m, pid, SP::parameters::dihedral_angle_threshold(angle));
        std::vector<long> ours(truth.size());
        for(auto f : m.faces()) ours[f.idx()] = long(pid[f]);
        INFO(stem << " at " << angle << " degrees");
        CHECK(same_partition(ours, truth));
        ++checked;
      }
  std::cout << "G1 ground truth: " << checked << " meshes reproduced exactly, " << skipped << " not separable\n";
  CHECK(checked >= 20);
}
