// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading meshes with their input order kept, and writing partitions: the dispatch over the
// table of formats (mesh_formats.h). The jobs behind it have their own headers:
//   - the OFF reader                                   (internal/off_reader.h)
//   - the soup's topology and direct build             (internal/soup_topology.h)
//   - the soup's checks and repairs, the mesh           (internal/soup_repair.h)
//   - the local order of shuffled soups                (internal/local_order.h)
//   - the finite element readers                       (gmsh_msh.h, vtk.h, abaqus_inp.h)
//   - the writers, the labels                          (partition_writers.h)
// Every output is written to a temporary file next to the target and renamed into place, so
// that a failed or interrupted run never leaves a half-written file and never touches the input.

#ifndef CGAL_SURFACE_PARTITIONING_IO_POLYGON_MESH_IO_H
#define CGAL_SURFACE_PARTITIONING_IO_POLYGON_MESH_IO_H

#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/IO/input_summary.h>
#include <CGAL/Surface_partitioning/IO/mesh_formats.h>
#include <CGAL/Surface_partitioning/IO/partition_writers.h>
#include <CGAL/Surface_partitioning/IO/polygon_list.h>
#include <CGAL/Surface_partitioning/IO/write_atomically.h>
#include <CGAL/Surface_partitioning/IO/internal/local_order.h>
#include <CGAL/Surface_partitioning/IO/internal/off_reader.h>
#include <CGAL/Surface_partitioning/IO/internal/soup_repair.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh.h>

#include <memory>
#include <ostream>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The surface of a finite element model into `points` and `polygons`, its ids into `s`.
template <typename Point>
void read_fe_surface(const std::string& path, const Mesh_format& format, std::vector<Point>& points,
                     Polygon_list& polygons, Input_summary& s)
{
  std::shared_ptr<FE_model> model = std::make_shared<FE_model>(format.read_model(path));
  FE_surface surface = extract_boundary_surface(*model, path);
  s.from_volume = surface.from_volume;
  s.number_of_volume_elements = model->number_of_volume_elements();
  s.number_of_ignored_elements = model->number_of_ignored_elements + surface.number_of_ignored_surface_elements;
  for(std::size_t n : surface.point_node) s.point_ids.push_back(model->node_ids[n]);
  for(std::size_t e : surface.face_element) s.polygon_element_ids.push_back(model->element_ids[e]);
  s.polygon_local_faces = std::move(surface.face_local_face);
  for(const auto& x : surface.points) points.emplace_back(x[0], x[1], x[2]);
  polygons = polygon_list_from(path, surface.polygons);
  s.fe_model = std::move(model);
}

template <typename Point>
void read_cgal_polygon_soup(const std::string& path, const Mesh_format& format, std::vector<Point>& points,
                            Polygon_list& polygons)
{
  std::vector<std::vector<std::size_t>> soup;
  bool ok = false;
  try { ok = CGAL::IO::read_polygon_soup(path, points, soup, CGAL::parameters::verbose(false)); }
  catch(const std::exception& e) { throw Invalid_input(path + ": cannot be read (" + e.what() + ")"); }
  if(!ok) throw Invalid_input(path + ": cannot be read as " + std::string(format.extension + 1) + " (malformed or truncated)");
  polygons = polygon_list_from(path, soup);
}

template <typename Mesh>
Input_summary read_polygon_mesh(const std::string& path, Mesh& mesh, bool local_order)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  Input_summary s;
  struct stat st;
  if(::stat(path.c_str(), &st) != 0) throw Invalid_input(path + ": no such file");
  if(S_ISDIR(st.st_mode)) throw Invalid_input(path + ": is a directory, not a mesh file");
  const std::string ext = file_extension(path);
  const Mesh_format* format = find_mesh_format(ext);
  if(format == nullptr || !format->readable())
    throw Invalid_input(path + ": unknown format '" + ext + "' (expected " + format_extensions(false) + ")");
  s.format = ext.substr(1);

  std::vector<Point> points;
  Polygon_list polygons;
  switch(format->reader)
  {
    case Surface_reader::OFF: read_off_soup(path, points, polygons); break;
    case Surface_reader::FE_MODEL: read_fe_surface(path, *format, points, polygons, s); break;
    case Surface_reader::CGAL_POLYGON_SOUP: read_cgal_polygon_soup(path, *format, points, polygons); break;
    case Surface_reader::NONE: break;
  }
  soup_to_mesh_in_order(path, std::move(points), std::move(polygons), &mesh, s, local_order);
  return s;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads any readable format of `mesh_formats()` (OFF, OBJ, PLY, STL and the finite
 * element formats, whose surface is that of `extract_boundary_surface()`) into `mesh` (a
 * `CGAL::Surface_mesh`), keeping the input
 * order: mesh face i comes from the i-th kept input face, and mesh vertex i is input vertex
 * i (vertices duplicated to repair non-manifold spots come after).
 *
 * Repairs: repeated consecutive indices are removed; faces left with fewer than 3 distinct
 * vertices are dropped (`face_of_polygon` says -1); orientation is made consistent and
 * non-manifold edges and vertices are split by `CGAL::Polygon_mesh_processing::orient_polygon_soup()`.
 * \throws Invalid_input naming the file and the problem: unreadable or unknown format,
 * no faces, an index out of range, a non-finite coordinate
 */
template <typename Mesh>
Input_summary read_polygon_mesh_in_order(const std::string& path, Mesh& mesh)
{
  return internal::read_polygon_mesh(path, mesh, false);
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads like `read_polygon_mesh_in_order()`, with the same checks, repairs and
 * errors, but when the file numbers its vertices far from locally (a shuffled file of at
 * least 65536 vertices), the mesh's vertices follow a space-filling curve and its faces
 * follow their vertices. Every later stage then finds a face's neighbours close in memory.
 * `face_of_polygon` and `vertex_of_point` map the input to the mesh, so that
 * `labels_in_input_order()` and `write_partitioned_mesh()` still work in input order. The
 * partition of a renumbered mesh may differ from that of the file's order where ties are
 * broken by face order.
 *
 * Renumbering needs the direct build: for a `Mesh` other than `CGAL::Surface_mesh`, and for
 * files that need repairs, this is `read_polygon_mesh_in_order()`.
 * \throws Invalid_input as `read_polygon_mesh_in_order()`
 */
template <typename Mesh>
Input_summary read_polygon_mesh_in_local_order(const std::string& path, Mesh& mesh)
{
  return internal::read_polygon_mesh(path, mesh, true);
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief builds `mesh` (a `CGAL::Surface_mesh`) from a polygon soup with the checks and
 * repairs of `read_polygon_mesh_in_order()`, keeping the order: mesh face i comes from the
 * i-th kept polygon, mesh vertex i is point i. For callers that hold arrays (the Python
 * module, meshes made in memory by a mesher).
 * \param points the points (moved in)
 * \param polygons the polygons, indices into `points` from 0 (moved in)
 * \param mesh receives the mesh (cleared first)
 * \param source names the input in the messages
 * \returns the counts and repairs, as for a file (`format` is "soup")
 * \throws Invalid_input naming `source` and the problem: no faces, an index out of range, a
 * non-finite coordinate, faces that cannot be assembled
 */
template <typename Mesh>
Input_summary polygon_soup_to_mesh_in_order(
  std::vector<typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type> points,
  std::vector<std::vector<std::size_t>> polygons, Mesh& mesh, const std::string& source = "the mesh")
{
  Input_summary s;
  s.format = "soup";
  internal::soup_to_mesh_in_order(source, std::move(points), internal::polygon_list_from(source, polygons), &mesh, s);
  return s;
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief the summary `polygon_soup_to_mesh_in_order()` returns, with the same checks and
 * repairs, without building a mesh: what `write_partitioned_mesh()` needs for a soup whose
 * labels are known.
 * \throws Invalid_input as `polygon_soup_to_mesh_in_order()`, except for the final assembly
 */
template <typename Point>
Input_summary summarize_polygon_soup(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons,
                                     const std::string& source = "the mesh")
{
  Input_summary s;
  s.format = "soup";
  internal::soup_to_mesh_in_order(source, std::move(points), internal::polygon_list_from(source, polygons),
                                  static_cast<void*>(nullptr), s);
  return s;
}


/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes the input surface (input order) with one label per input face to a stream,
 * in `format` (an extension without the dot, as for the file overload below: `ply`, `off`,
 * `msh`, `vtu` or `inp`). Open `out` in binary mode for `ply`. Dropped faces are omitted.
 * \throws Invalid_input on an unknown format or arrays of the wrong size
 */
inline void write_partitioned_mesh(std::ostream& out, const std::string& format, const Input_summary& in,
                                   const std::vector<long>& labels, const Partition_fields& fields = Partition_fields())
{
  internal::check_partition_output("output", in, labels, fields);
  const Mesh_format* f = find_mesh_format("." + format);
  if(f == nullptr || !f->writable())
    throw Invalid_input("unknown output format '" + format + "' (expected " + format_extensions(true, false) + ")");
  f->write_partition(out, in, labels, fields);
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes the input surface (input order) with one label per input face. The format
 * follows the extension of `path`, among the writable formats of `mesh_formats()`:
 * - `.ply`: binary, with a per-face `int patch` and `uchar red, green, blue`;
 * - `.off`: face colours;
 * - `.msh`: Gmsh 4.1, one physical surface group `patch_<id>` per patch, the model's node and
 *   element ids where the input had them (`write_gmsh_msh()`);
 * - `.vtu`: cell arrays `patch`, `g1_patch` and `fields`, for ParaView (`write_vtu()`);
 * - `.inp`: per patch a `*SURFACE` (faces of volume elements) or `*ELSET` (surface elements)
 *   and an `*NSET` named `PATCH_<id>`; unless the input was an `.inp` deck, the mesh itself
 *   is written first (`write_abaqus_patches()`).
 *
 * Dropped faces are omitted. The file is written atomically.
 * \throws Invalid_input on an unknown extension, arrays of the wrong size, or a failed write
 */
inline void write_partitioned_mesh(const std::string& path, const Input_summary& in, const std::vector<long>& labels,
                                   const Partition_fields& fields = Partition_fields())
{
  internal::check_partition_output(path, in, labels, fields);
  const std::string ext = file_extension(path);
  const std::string format = ext.empty() ? ext : ext.substr(1);
  const Mesh_format* f = find_mesh_format(ext);
  if(f == nullptr || !f->writable())
    throw Invalid_input(path + ": unknown output format '" + ext + "' (expected " + format_extensions(true) + ")");
  try
  {
    write_atomically(path, [&](std::ostream& out) { write_partitioned_mesh(out, format, in, labels, fields); },
                     f->binary_output);
  }
  catch(const Invalid_input& e)
  {
    const std::string what = e.what();
    if(what.compare(0, path.size(), path) == 0) throw;
    throw Invalid_input(path + ": " + what);
  }
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_POLYGON_MESH_IO_H
