// Partitions a mesh with the installed package, on a Surface_mesh (face property map) and on a
// Polyhedron_3 (an associative property map), and checks both give the expected patch count.
//   downstream MESH.off EXPECTED_PATCHES
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/properties.h>

#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <boost/property_map/property_map.hpp>

#include <cstdlib>
#include <iostream>
#include <map>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
namespace SP = CGAL::Surface_partitioning;

int main(int argc, char** argv)
{
  if(argc != 3) { std::cerr << "usage: downstream MESH.off EXPECTED_PATCHES\n"; return 2; }
  const std::size_t expected = std::strtoul(argv[2], nullptr, 10);
  try
  {
    Mesh mesh;
    SP::IO::read_polygon_mesh_in_order(argv[1], mesh);
    auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
    const std::size_t on_surface_mesh = SP::hybrid_partition(mesh, patch);

    Polyhedron poly;
    CGAL::copy_face_graph(mesh, poly);
    std::map<boost::graph_traits<Polyhedron>::face_descriptor, int> ids;
    auto poly_patch = boost::make_assoc_property_map(ids);
    const std::size_t on_polyhedron = SP::hybrid_partition(poly, poly_patch);

    std::cout << "Surface_mesh: " << on_surface_mesh << " patches, Polyhedron_3: " << on_polyhedron << " patches ("
              << ids.size() << " faces labelled), expected " << expected << "\n";
    return on_surface_mesh == expected && on_polyhedron == expected && ids.size() == poly.size_of_facets() ? 0 : 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "downstream: " << e.what() << "\n";
    return 1;
  }
}
