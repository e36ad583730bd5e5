// The interactive loop of the paper with Hybrid_partitioner: pick a patch, read its
// histogram and automatic markers, preview a split with chosen markers, apply, undo.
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
    // G1 only: the G2 stage is left to "the user" below.
    SP::Hybrid_partitioner partitioner(mesh, SP::parameters::g2_mode(SP::G2_mode::OFF));
    std::size_t largest = 0;
    for(std::size_t p = 0; p < partitioner.number_of_patches(); ++p)
      if(partitioner.faces_of(p).size() > partitioner.faces_of(largest).size()) largest = p;
    const SP::Curvature_histogram h = partitioner.histogram(largest, SP::Curvature_type::MEAN);
    std::cout << "patch " << largest << ": mean curvature in [" << h.minimum << ", " << h.maximum << "], "
              << h.peaks.size() << " peaks, " << h.markers.size() << " automatic markers\n";
    const SP::G2_preview preview = partitioner.preview(largest, SP::Curvature_type::MEAN, h.markers);
    std::cout << "preview: " << preview.number_of_sub_patches << " sub-patches\n";
    partitioner.apply(preview);
    std::cout << "after apply: " << partitioner.number_of_patches() << " patches\n";
    partitioner.undo();
    std::cout << "after undo: " << partitioner.number_of_patches() << " patches\n";
  }
  catch(const std::exception& e) // the library throws SP::Invalid_input, naming the problem
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
