// Partitions a mesh by G1 discontinuities and prints the patch count.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_partitioning/g1_partition.h>

#include <exception>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;

int main(int argc, char* argv[])
{
  const std::string filename = argc > 1 ? argv[1] : std::string(SP_EXAMPLE_DATA_DIR) + "/plate_holes.off";
  try
  {
    Mesh mesh;
    if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(filename, mesh) || faces(mesh).empty())
    {
      std::cerr << "cannot read " << filename << "\n";
      return 1;
    }
    auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
    auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    SP::Partition_statistics stats;
    const std::size_t n = SP::g1_partition(mesh, patch,
                                           SP::parameters::dihedral_angle_threshold(30.)
                                             .edge_is_feature_map(sharp)
                                             .partition_statistics(std::ref(stats)));
    std::cout << filename << ": " << n << " G1 patches, " << stats.number_of_g1_edges << " G1 edges, "
              << stats.number_of_border_edges << " border edges\n";
  }
  catch(const std::exception& e) // the library throws SP::Invalid_input, naming the problem
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
