// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one table of file formats: extension, how it is read, how a partition is written to it,
// and what it carries. The read and write dispatch (polygon_mesh_io.h), the tool's --help and
// the Python module's docstrings all come from it. A new format is a reader or a writer in
// its own header and a row here.

#ifndef CGAL_SURFACE_PARTITIONING_IO_MESH_FORMATS_H
#define CGAL_SURFACE_PARTITIONING_IO_MESH_FORMATS_H

#include <CGAL/Surface_partitioning/IO/abaqus_inp.h>
#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/gmsh_msh.h>
#include <CGAL/Surface_partitioning/IO/input_summary.h>
#include <CGAL/Surface_partitioning/IO/lsdyna_k.h>
#include <CGAL/Surface_partitioning/IO/nastran_bdf.h>
#include <CGAL/Surface_partitioning/IO/partition_writers.h>
#include <CGAL/Surface_partitioning/IO/vtk.h>

#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief how the surface of a file format is read.
 */
enum class Surface_reader
{
  NONE,              ///< not read
  OFF,               ///< the package's OFF reader (parallel, by lines)
  CGAL_POLYGON_SOUP, ///< `CGAL::IO::read_polygon_soup()`
  FE_MODEL           ///< a finite element model (`Mesh_format::read_model`): its surface elements and the boundary of its volume elements
};

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief one file format of the package (a row of `mesh_formats()`).
 */
struct Mesh_format
{
  const char* extension;  ///< with its dot, lower case
  const char* name;       ///< for people
  Surface_reader reader;  ///< how its surface is read
  /// the model of a file, when `reader` is `Surface_reader::FE_MODEL`
  FE_model (*read_model)(const std::string& path);
  /// writes the input surface with one label per input face; null when not written
  void (*write_partition)(std::ostream& out, const Input_summary& in, const std::vector<long>& labels,
                          const Partition_fields& fields);
  bool binary_output;     ///< the output stream is opened in binary mode
  const char* carries;    ///< what the package reads from it and writes to it

  bool readable() const { return reader != Surface_reader::NONE; }   ///< the package reads it
  bool writable() const { return write_partition != nullptr; }       ///< the package writes partitions to it
};

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief every format the package reads or writes, surface formats first.
 */
inline const std::vector<Mesh_format>& mesh_formats()
{
  static const std::vector<Mesh_format> formats{
    {".off", "OFF", Surface_reader::OFF, nullptr, &internal::write_partition_off, false,
     "polygons; out: face colours"},
    {".obj", "Wavefront OBJ", Surface_reader::CGAL_POLYGON_SOUP, nullptr, nullptr, false, "polygons"},
    {".ply", "PLY", Surface_reader::CGAL_POLYGON_SOUP, nullptr, &internal::write_partition_ply, true,
     "polygons; out: binary, an int `patch` and colours per face"},
    {".stl", "STL", Surface_reader::CGAL_POLYGON_SOUP, nullptr, nullptr, false, "triangles (ASCII or binary)"},
    {".msh", "Gmsh 2.2 / 4.1", Surface_reader::FE_MODEL, &read_gmsh_msh, &internal::write_partition_msh, false,
     "nodes, elements and their ids; out: Gmsh 4.1, one physical group patch_<id> per patch"},
    {".vtk", "VTK legacy", Surface_reader::FE_MODEL, &read_vtk_legacy, nullptr, false, "unstructured grid cells"},
    {".vtu", "VTK XML", Surface_reader::FE_MODEL, &read_vtu, &internal::write_partition_vtu, false,
     "unstructured grid cells; out: cell arrays patch, g1_patch and curvature fields"},
    {".inp", "Abaqus / CalculiX", Surface_reader::FE_MODEL, &read_abaqus_inp, &internal::write_partition_inp, false,
     "nodes, elements and their ids; out: per patch a *SURFACE or *ELSET and an *NSET PATCH_<id>"},
    {".bdf", "Nastran bulk data", Surface_reader::FE_MODEL, &read_nastran_bdf, &internal::write_partition_bdf, false,
     "GRID, shells and solids, their ids; out: per patch a PSHELL (shells) or a SET1 of elements (solids)"},
    {".nas", "Nastran bulk data", Surface_reader::FE_MODEL, &read_nastran_bdf, &internal::write_partition_bdf, false,
     "as .bdf"},
    {".fem", "Nastran bulk data", Surface_reader::FE_MODEL, &read_nastran_bdf, &internal::write_partition_bdf, false,
     "as .bdf"},
    {".dat", "Nastran bulk data", Surface_reader::FE_MODEL, &read_nastran_bdf, &internal::write_partition_bdf, false,
     "as .bdf"},
    {".k", "LS-DYNA keyword", Surface_reader::FE_MODEL, &read_lsdyna_k, &internal::write_partition_k, false,
     "*NODE, *ELEMENT_SHELL, *ELEMENT_SOLID, their ids; out: per patch a *PART (shells) or a *SET_SEGMENT (solids)"},
    {".key", "LS-DYNA keyword", Surface_reader::FE_MODEL, &read_lsdyna_k, &internal::write_partition_k, false, "as .k"},
    {".dyn", "LS-DYNA keyword", Surface_reader::FE_MODEL, &read_lsdyna_k, &internal::write_partition_k, false, "as .k"},
  };
  return formats;
}

/// the format of extension `extension` (with its dot, any case), or null
inline const Mesh_format* find_mesh_format(const std::string& extension)
{
  const std::string e = internal::lower_case(extension);
  for(const Mesh_format& f : mesh_formats())
    if(e == f.extension) return &f;
  return nullptr;
}

/// the extensions read (`writable` false) or written (true), as ".a, .b or .c"; with
/// `with_dots` false, without their dots
inline std::string format_extensions(bool writable, bool with_dots = true)
{
  std::vector<std::string> list;
  for(const Mesh_format& f : mesh_formats())
    if(writable ? f.writable() : f.readable()) list.push_back(with_dots ? f.extension : f.extension + 1);
  std::string text;
  for(std::size_t i = 0; i < list.size(); ++i)
    text += (i == 0 ? "" : i + 1 == list.size() ? " or " : ", ") + list[i];
  return text;
}

/// the table as text, one line per format: extension, name, read and/or written, what it
/// carries (for `--help` and docstrings); each line starts with `indent`
inline std::string format_table_text(const std::string& indent = "  ")
{
  std::string text;
  for(const Mesh_format& f : mesh_formats())
  {
    std::string line = indent + f.extension;
    line.resize(indent.size() + 6, ' ');
    line += f.name;
    line.resize(indent.size() + 25, ' ');
    line += f.readable() && f.writable() ? "in, out  " : f.readable() ? "in       " : "out      ";
    text += line + f.carries + "\n";
  }
  return text;
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_MESH_FORMATS_H
