// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every step's free function does with its named parameters and property maps: check
// an angle, build the face arrays from the mesh and its maps, and write per-face or per-edge
// results back. Kept apart from the steps so that none of them includes another for these.

#ifndef CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_PARAMETERS_H
#define CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_PARAMETERS_H

#include <CGAL/Surface_partitioning/parameters.h>
#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

// The G1 angle of every step, in degrees, and the crease angle (`dihedral_angle_threshold`).
constexpr double default_dihedral_angle_threshold = 30.;

// An angle named parameter, in degrees.
inline double checked_angle(double degrees, const char* name)
{
  if(!std::isfinite(degrees) || degrees < 0. || degrees > 180.)
    throw Invalid_input(std::string(name) + " must be in [0, 180] degrees, got " + std::to_string(degrees));
  return degrees;
}

template <typename NamedParameters>
double read_dihedral_angle_threshold(const NamedParameters& np)
{
  return checked_angle(parameters::choose_parameter(parameters::get_parameter(np, internal_np::dihedral_angle_threshold),
                                                    default_dihedral_angle_threshold),
                       "dihedral_angle_threshold");
}

// Builds the arrays from the mesh and the CGAL parameters of `np` (vertex_point_map,
// vertex_index_map, face_index_map).
template <typename PolygonMesh, typename NamedParameters>
void build_arrays_from_parameters(const PolygonMesh& pmesh, const NamedParameters& np, Face_graph_arrays& a,
                                  bool with_vertex_faces = true)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typename GetVertexPointMap<PolygonMesh, NamedParameters>::const_type vpm =
    choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, pmesh));
  build_face_graph_arrays(pmesh, vpm, CGAL::get_initialized_vertex_index_map(pmesh, np),
                          CGAL::get_initialized_face_index_map(pmesh, np), a, with_vertex_faces);
}

// Writes per-face values (in face index order) to a face property map.
template <typename PolygonMesh, typename NamedParameters, typename FaceMap, typename Values>
void write_face_values(const PolygonMesh& pmesh, const NamedParameters& np, FaceMap map, const Values& values)
{
  typedef typename boost::property_traits<FaceMap>::value_type Value;
  auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
  for(auto f : faces(pmesh))
    put(map, f, static_cast<Value>(values[static_cast<std::size_t>(get(fim, f))]));
}

// Writes one flag per corner (the order of build_face_graph_arrays) to an edge map.
template <typename PolygonMesh, typename NamedParameters, typename EdgeMap>
void write_corner_flags_to_edges(const PolygonMesh& pmesh, const NamedParameters& np, EdgeMap eif,
                                 const Face_graph_arrays& a, const std::vector<char>& flags)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor> by_index(a.number_of_faces);
  auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
  for(auto f : faces(pmesh)) by_index[static_cast<std::size_t>(get(fim, f))] = f;
  for(auto e : edges(pmesh)) put(eif, e, false);
  std::size_t c = 0;
  for(std::size_t fi = 0; fi < a.number_of_faces; ++fi)
    for(auto h : CGAL::halfedges_around_face(halfedge(by_index[fi], pmesh), pmesh))
    {
      if(flags[c] == 1) put(eif, edge(h, pmesh), true);
      ++c;
    }
}

template <typename FaceMap>
void check_face_id_map()
{
  typedef typename boost::property_traits<FaceMap>::value_type Value;
  static_assert(std::is_integral<Value>::value,
                "Surface_partitioning: the face patch id map must have an integral value type");
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_INTERNAL_MESH_PARAMETERS_H
