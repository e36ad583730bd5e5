// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a read found in its input (Input_summary): counts, repairs, the maps between the input
// and the mesh, and the finite element ids that the writers carry over.

#ifndef CGAL_SURFACE_PARTITIONING_IO_INPUT_SUMMARY_H
#define CGAL_SURFACE_PARTITIONING_IO_INPUT_SUMMARY_H

#include <CGAL/Surface_partitioning/IO/polygon_list.h>
#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/internal/file_scanner.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// the extension of `path` with its dot, in lower case (empty if there is none)
inline std::string file_extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string();
  return internal::lower_case(path.substr(dot));
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief what `read_polygon_mesh_in_order()` found in the input file.
 */
struct Input_summary
{
  std::size_t number_of_points = 0;             ///< vertices of the file
  std::size_t number_of_polygons = 0;           ///< faces of the file
  std::size_t number_of_triangles = 0;          ///< faces with 3 corners
  std::size_t number_of_quads = 0;              ///< faces with 4 corners
  std::size_t number_of_other_polygons = 0;     ///< faces with more corners
  std::size_t number_of_non_manifold_edges = 0; ///< edges of more than two faces (split into borders)
  std::size_t number_of_dropped_faces = 0;      ///< faces with fewer than 3 distinct vertices
  std::size_t number_of_reoriented_faces = 0;   ///< faces flipped to make the orientation consistent
  std::size_t number_of_duplicated_vertices = 0;///< vertices duplicated to make the mesh manifold
  /// `face_of_polygon[i]`: the mesh face index of input face i, or -1 if it was dropped
  std::vector<long> face_of_polygon;
  /// the input polygons (as read), for writing outputs in input order
  Polygon_list polygons;
  /// the input points
  std::vector<std::array<double, 3>> points;
  /// `vertex_of_point[i]`: the mesh vertex of input point i, when `read_polygon_mesh_in_local_order()`
  /// renumbered them; empty when mesh vertex i is input point i
  std::vector<std::uint32_t> vertex_of_point;
  /// the mesh vertex of input point `i`
  std::size_t mesh_vertex(std::size_t i) const { return vertex_of_point.empty() ? i : vertex_of_point[i]; }

  /// \name Finite element input (`.msh`, `.vtk`, `.vtu`, `.inp`)
  /// @{
  std::string format;                         ///< the input's extension without the dot, lower case
  std::shared_ptr<const FE_model> fe_model;   ///< the model read, or null for surface formats
  bool from_volume = false;                   ///< the polygons bound volume elements
  std::size_t number_of_volume_elements = 0;  ///< volume elements of the model
  std::size_t number_of_ignored_elements = 0; ///< points, lines, and surface elements next to volumes
  std::vector<long long> point_ids;           ///< the model's node id of each point (index + 1 for surface formats)
  std::vector<long long> polygon_element_ids; ///< the model's element id of each polygon (index + 1 for surface formats)
  std::vector<std::int8_t> polygon_local_faces; ///< face of that element from 0 (Abaqus order), -1 for surface elements
  /// @}

  /// frees what only `write_partitioned_mesh()` reads: `points`, `point_ids`,
  /// `polygon_element_ids`, `polygon_local_faces`, `fe_model`, and `polygons` unless faces were
  /// dropped (`labels_in_input_order()` labels those from their neighbours). The counts and the
  /// maps stay. For callers that only want labels: the tool's `partition --labels` on a
  /// 2M-face part holds about 80 MB less at its peak. Writing the mesh afterwards throws.
  void release_input_geometry()
  {
    std::vector<std::array<double, 3>>().swap(points);
    std::vector<long long>().swap(point_ids);
    std::vector<long long>().swap(polygon_element_ids);
    std::vector<std::int8_t>().swap(polygon_local_faces);
    fe_model.reset();
    if(number_of_dropped_faces == 0) polygons = Polygon_list();
    geometry_released = true;
  }
  /// whether `release_input_geometry()` was called
  bool geometry_released = false;
};

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_INPUT_SUMMARY_H
