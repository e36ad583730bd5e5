// Algorithm 1 end to end: G1, curvatures, histograms and markers, G2; prints each patch.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_partitioning/hybrid_partition.h>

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
    auto g1 = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:g1", 0).first;
    std::vector<std::size_t> parent;
    const std::size_t n = SP::hybrid_partition(mesh, patch,
                                               SP::parameters::face_g1_patch_id_map(g1)
                                                 .patch_parent_output(std::ref(parent)));
    std::vector<std::size_t> size(n, 0);
    for(auto f : mesh.faces()) ++size[patch[f]];
    std::cout << filename << ": " << n << " patches\n";
    for(std::size_t p = 0; p < n; ++p)
      std::cout << "  patch " << p << ": " << size[p] << " faces, in G1 patch " << parent[p] << "\n";
  }
  catch(const std::exception& e) // the library throws SP::Invalid_input, naming the problem
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
