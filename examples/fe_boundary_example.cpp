// A finite element model: the boundary of a tetrahedral Gmsh mesh is extracted, partitioned,
// and written back in the model's own numbering: Gmsh physical groups patch_<id>, and
// CalculiX/Abaqus *SURFACE and *NSET PATCH_<id> that a deck can *INCLUDE.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : std::string(SP_EXAMPLE_DATA_DIR) + "/plate_holes_tet.msh";
  const std::string output = argc > 2 ? argv[2] : "plate_holes_patches";
  try
  {
    Mesh mesh;
    const SP::IO::Input_summary in = SP::IO::read_polygon_mesh_in_order(input, mesh);
    std::cout << input << ": " << in.number_of_volume_elements << " volume elements, boundary of "
              << in.number_of_polygons << " faces\n";

    SP::Hybrid_partitioner partitioner(mesh);
    const std::vector<std::size_t> mesh_labels(partitioner.face_patches().begin(), partitioner.face_patches().end());
    const std::vector<long> labels = SP::IO::labels_in_input_order(in, mesh_labels);

    // each patch in the model's numbering: the first element face of each patch
    std::map<long, std::pair<long long, int>> first_face;
    for(std::size_t f = 0; f < labels.size(); ++f)
      first_face.emplace(labels[f], std::make_pair(in.polygon_element_ids[f], int(in.polygon_local_faces[f]) + 1));
    for(const auto& p : first_face)
      std::cout << "  PATCH_" << p.first << " (" << SP::surface_type_name(partitioner.surface(std::size_t(p.first)).type)
                << "): starts with element " << p.second.first << " face S" << p.second.second << "\n";

    SP::IO::write_partitioned_mesh(output + ".msh", in, labels); // physical groups patch_<id>
    SP::IO::write_partitioned_mesh(output + ".inp", in, labels); // *SURFACE / *NSET PATCH_<id>
    std::cout << "wrote " << output << ".msh and " << output << ".inp (" << partitioner.number_of_patches() << " patches)\n";
  }
  catch(const std::exception& e) // the library throws SP::Invalid_input, naming the problem
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
