// The package's named parameters mix with CGAL's in one pack (the pattern of CGAL's
// BGL/test/BGL/test_cgal_bgl_named_params.cpp: one distinct type per parameter).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <CGAL/Surface_partitioning/parameters.h>
#include <CGAL/Surface_partitioning/g1_partition.h>

#include "analytic_meshes.h"

#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <type_traits>

namespace SP = CGAL::Surface_partitioning;

template <int i> struct A { int v; };

TEST_CASE("ours and CGAL's parameters in one chain, in either order", "[parameters]")
{
  auto np = SP::parameters::dihedral_angle_threshold(A<1>{1}).number_of_bins(A<2>{2}).vertex_point_map(A<3>{3});
  using CGAL::parameters::get_parameter;
  static_assert(std::is_same<decltype(get_parameter(np, SP::internal_np::dihedral_angle_threshold)), A<1>>::value, "");
  static_assert(std::is_same<decltype(get_parameter(np, SP::internal_np::number_of_bins)), A<2>>::value, "");
  static_assert(std::is_same<decltype(get_parameter(np, CGAL::internal_np::vertex_point)), A<3>>::value, "");
  static_assert(std::is_same<decltype(get_parameter(np, SP::internal_np::curvature_type)),
                             CGAL::internal_np::Param_not_found>::value, "");
  CHECK(get_parameter(np, SP::internal_np::dihedral_angle_threshold).v == 1);
  CHECK(get_parameter(np, CGAL::internal_np::vertex_point).v == 3);

  auto cgal_first = CGAL::parameters::geom_traits(A<4>{4});
  auto both = SP::parameters::combine(cgal_first, SP::parameters::number_of_bins(A<5>{5}), SP::parameters::number_of_bins(A<6>{6}));
  CHECK(get_parameter(both, CGAL::internal_np::geom_traits).v == 4);
  CHECK(get_parameter(both, SP::internal_np::number_of_bins).v == 6); // the last occurrence wins
}

TEST_CASE("a mixed pack goes into CGAL functions and ours", "[parameters]")
{
  sp_test::Mesh m;
  CGAL::make_tetrahedron(sp_test::Point(0, 0, 0), sp_test::Point(1, 0, 0), sp_test::Point(0, 1, 0), sp_test::Point(0, 0, 1), m);
  auto vpm = get(CGAL::vertex_point, m);
  auto mixed = SP::parameters::combine(CGAL::parameters::vertex_point_map(vpm), SP::parameters::dihedral_angle_threshold(10.));
  auto normals = m.add_property_map<sp_test::Mesh::Face_index, sp_test::Vector>("f:n").first;
  CGAL::Polygon_mesh_processing::compute_face_normals(m, normals, SP::parameters::as_cgal(mixed));
  auto pid = m.add_property_map<sp_test::Mesh::Face_index, int>("f:p", 0).first;
  CHECK(SP::g1_partition(m, pid, mixed) == 4);
  CHECK(SP::g1_partition(m, pid, SP::parameters::dihedral_angle_threshold(180.).vertex_point_map(vpm)) == 1);
}
