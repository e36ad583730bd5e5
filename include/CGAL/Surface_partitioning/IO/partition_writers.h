// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The writers of a partitioned mesh, one per output format (each with the signature of
// Mesh_format::write_partition, mesh_formats.h), and the label files and the map of labels
// back to the input order.

#ifndef CGAL_SURFACE_PARTITIONING_IO_PARTITION_WRITERS_H
#define CGAL_SURFACE_PARTITIONING_IO_PARTITION_WRITERS_H

#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/IO/abaqus_inp.h>
#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/gmsh_msh.h>
#include <CGAL/Surface_partitioning/IO/input_summary.h>
#include <CGAL/Surface_partitioning/IO/lsdyna_k.h>
#include <CGAL/Surface_partitioning/IO/nastran_bdf.h>
#include <CGAL/Surface_partitioning/IO/vtk.h>
#include <CGAL/Surface_partitioning/IO/write_atomically.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <ostream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// a distinct colour for each patch id (golden-ratio hues)
inline std::array<unsigned char, 3> patch_color(std::size_t id)
{
  const double h = std::fmod(0.61803398875 * double(id) + 0.1, 1.0) * 6.;
  const double s = 0.65, v = (id % 2) ? 0.95 : 0.8;
  const int i = int(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch(i % 6)
  {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  return {static_cast<unsigned char>(r * 255), static_cast<unsigned char>(g * 255), static_cast<unsigned char>(b * 255)};
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief optional arrays written next to the patch ids (`.vtu` output): each per input face
 * or per input point, in input order.
 */
struct Partition_fields
{
  std::vector<long> g1_labels;                                          ///< G1 patch of each input face
  std::vector<std::pair<std::string, std::vector<double>>> face_reals;  ///< e.g. mean curvature per face
  std::vector<std::pair<std::string, std::vector<double>>> point_reals; ///< e.g. k1, k2 per point
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_partition_output(const std::string& name, const Input_summary& in, const std::vector<long>& labels,
                                   const Partition_fields& fields)
{
  if(in.geometry_released) throw Invalid_input(name + ": the input geometry was released (release_input_geometry())");
  if(labels.size() != in.polygons.size()) throw Invalid_input(name + ": one label per input face is needed");
  if(!fields.g1_labels.empty() && fields.g1_labels.size() != in.polygons.size())
    throw Invalid_input(name + ": one G1 label per input face is needed");
  for(const auto& a : fields.face_reals)
    if(a.second.size() != in.polygons.size()) throw Invalid_input(name + ": field " + a.first + " needs one value per input face");
  for(const auto& a : fields.point_reals)
    if(a.second.size() != in.points.size()) throw Invalid_input(name + ": field " + a.first + " needs one value per input point");
}

inline std::size_t number_of_kept_faces(const Input_summary& in)
{
  std::size_t kept = 0;
  for(long f : in.face_of_polygon) kept += (f >= 0);
  return kept;
}

inline void write_partition_ply(std::ostream& out, const Input_summary& in, const std::vector<long>& labels,
                                const Partition_fields&)
{
  out << "ply\nformat binary_little_endian 1.0\ncomment Surface_partitioning patches\n"
      << "element vertex " << in.points.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << number_of_kept_faces(in) << "\nproperty list uchar int vertex_indices\nproperty int patch\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for(const auto& p : in.points) out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(double));
  for(std::size_t i = 0; i < in.polygons.size(); ++i)
  {
    if(in.face_of_polygon[i] < 0) continue;
    const unsigned char k = static_cast<unsigned char>(std::min<std::size_t>(in.polygons[i].size(), 255));
    out.write(reinterpret_cast<const char*>(&k), 1);
    for(std::size_t j = 0; j < k; ++j)
    {
      const std::int32_t v = static_cast<std::int32_t>(in.polygons[i][j]);
      out.write(reinterpret_cast<const char*>(&v), 4);
    }
    const std::int32_t id = static_cast<std::int32_t>(labels[i]);
    out.write(reinterpret_cast<const char*>(&id), 4);
    const auto c = patch_color(std::size_t(labels[i] < 0 ? 0 : labels[i]));
    out.write(reinterpret_cast<const char*>(c.data()), 3);
  }
}

inline void write_partition_off(std::ostream& out, const Input_summary& in, const std::vector<long>& labels,
                                const Partition_fields&)
{
  out.precision(17);
  out << "OFF\n" << in.points.size() << ' ' << number_of_kept_faces(in) << " 0\n";
  for(const auto& p : in.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(std::size_t i = 0; i < in.polygons.size(); ++i)
  {
    if(in.face_of_polygon[i] < 0) continue;
    out << in.polygons[i].size();
    for(std::size_t v : in.polygons[i]) out << ' ' << v;
    const auto c = patch_color(std::size_t(labels[i] < 0 ? 0 : labels[i]));
    out << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << '\n';
  }
}

// The kept faces of the input, with their labels and model ids, in input order (the FE formats).
struct Kept_faces
{
  std::vector<std::vector<std::size_t>> faces;
  std::vector<long> patch, g1;
  std::vector<long long> element_ids;
  std::vector<std::int8_t> local_faces;
  std::vector<std::size_t> input_index;

  Kept_faces(const Input_summary& in, const std::vector<long>& labels, const Partition_fields& fields)
  {
    for(std::size_t i = 0; i < in.polygons.size(); ++i)
    {
      if(in.face_of_polygon[i] < 0) continue;
      input_index.push_back(i);
      faces.push_back(in.polygons[i].to_vector());
      patch.push_back(labels[i]);
      element_ids.push_back(in.polygon_element_ids[i]);
      local_faces.push_back(in.polygon_local_faces[i]);
      if(!fields.g1_labels.empty()) g1.push_back(fields.g1_labels[i]);
    }
  }
};

inline void write_partition_msh(std::ostream& out, const Input_summary& in, const std::vector<long>& labels,
                                const Partition_fields& fields)
{
  const Kept_faces k(in, labels, fields);
  // new elements for faces of volume elements; the model's tags for surface elements
  std::vector<long long> tags = k.element_ids;
  if(in.from_volume)
    for(std::size_t f = 0; f < tags.size(); ++f) tags[f] = (long long)f + 1;
  write_gmsh_msh(out, in.points, in.point_ids, k.faces, tags, k.patch);
}

inline void write_partition_vtu(std::ostream& out, const Input_summary& in, const std::vector<long>& labels,
                                const Partition_fields& fields)
{
  const Kept_faces k(in, labels, fields);
  Vtu_fields vf;
  vf.cell_integers.emplace_back("patch", k.patch);
  if(!k.g1.empty()) vf.cell_integers.emplace_back("g1_patch", k.g1);
  for(const auto& a : fields.face_reals)
  {
    std::vector<double> v;
    for(std::size_t i : k.input_index) v.push_back(a.second[i]);
    vf.cell_reals.emplace_back(a.first, std::move(v));
  }
  vf.point_reals = fields.point_reals;
  write_vtu(out, in.points, k.faces, vf);
}

inline void write_partition_inp(std::ostream& out, const Input_summary& in, const std::vector<long>& labels,
                                const Partition_fields& fields)
{
  const Kept_faces k(in, labels, fields);
  const FE_model* mesh_to_write = in.format == "inp" ? nullptr : in.fe_model.get();
  FE_model surface_model; // surface formats: the surface as S3/S4 shells
  if(!in.fe_model)
  {
    surface_model.nodes = in.points;
    surface_model.node_ids = in.point_ids;
    for(std::size_t f = 0; f < k.faces.size(); ++f)
    {
      if(k.faces[f].size() > 4) throw Invalid_input("an .inp mesh cannot hold polygons with more than 4 corners");
      surface_model.add_element(k.faces[f].size() == 3 ? Element_shape::TRIANGLE : Element_shape::QUADRILATERAL,
                                k.element_ids[f], k.faces[f]);
    }
    mesh_to_write = &surface_model;
  }
  write_abaqus_patches(out, mesh_to_write, in.point_ids, k.faces, k.element_ids, k.local_faces, k.patch);
}

// The kept faces as a model of shells (triangles and quads; a larger polygon is refused by
// the writers), with the input's node and element ids.
inline FE_model surface_as_shells(const Input_summary& in, const Kept_faces& k)
{
  FE_model shells;
  shells.nodes = in.points;
  shells.node_ids = in.point_ids;
  for(std::size_t f = 0; f < k.faces.size(); ++f)
    shells.add_element(k.faces[f].size() == 3 ? Element_shape::TRIANGLE : Element_shape::QUADRILATERAL, k.element_ids[f],
                       k.faces[f]);
  return shells;
}

// Nastran: a solid model as read, with one SET1 per patch; any surface as CTRIA3 / CQUAD4
// shells with one PSHELL per patch (the ids of a shell model kept).
inline void write_partition_bdf(std::ostream& out, const Input_summary& in, const std::vector<long>& labels,
                                const Partition_fields& fields)
{
  const Kept_faces k(in, labels, fields);
  if(in.from_volume && in.fe_model)
  {
    write_nastran_patches(out, *in.fe_model, true, k.element_ids, k.patch);
    return;
  }
  write_nastran_patches(out, surface_as_shells(in, k), false, k.element_ids, k.patch);
}

// LS-DYNA: a solid model as read, with one *SET_SEGMENT per patch; any surface as shells with
// one *PART per patch (the ids of a shell model kept, its parts as *SET_SHELL_LIST).
inline void write_partition_k(std::ostream& out, const Input_summary& in, const std::vector<long>& labels,
                              const Partition_fields& fields)
{
  const Kept_faces k(in, labels, fields);
  std::vector<std::vector<long long>> face_nodes(k.faces.size());
  for(std::size_t f = 0; f < k.faces.size(); ++f)
    for(std::size_t v : k.faces[f]) face_nodes[f].push_back(in.point_ids[v]);
  if(in.from_volume && in.fe_model)
  {
    write_lsdyna_patches(out, *in.fe_model, true, face_nodes, k.patch);
    return;
  }
  FE_model surface_model = surface_as_shells(in, k);
  if(in.fe_model && in.fe_model->element_groups.size() == in.fe_model->number_of_elements())
  {
    // the original part of each kept shell, by its element id
    std::unordered_map<long long, long long> part_of;
    for(std::size_t e = 0; e < in.fe_model->number_of_elements(); ++e)
      part_of[in.fe_model->element_ids[e]] = in.fe_model->element_groups[e];
    for(long long id : k.element_ids) surface_model.element_groups.push_back(part_of.count(id) ? part_of[id] : 1);
    surface_model.group_names = in.fe_model->group_names;
  }
  write_lsdyna_patches(out, surface_model, false, face_nodes, k.patch);
}


} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief maps labels of mesh faces back to the input faces; a dropped input face takes the
 * label of the first kept face sharing one of its vertices (0 if none).
 * \tparam LabelRange a random access range of integral labels indexed by mesh face index,
 *         such as `std::vector<std::size_t>` or `Hybrid_partitioner::face_patches()`
 */
template <typename LabelRange>
std::vector<long> labels_in_input_order(const Input_summary& in, const LabelRange& mesh_face_labels)
{
  std::vector<long> out(in.face_of_polygon.size(), -1);
  for(std::size_t i = 0; i < out.size(); ++i)
    if(in.face_of_polygon[i] >= 0) out[i] = long(mesh_face_labels[std::size_t(in.face_of_polygon[i])]);
  if(std::find(out.begin(), out.end(), -1L) == out.end()) return out; // no dropped face
  std::vector<long> vertex_label((std::max)(in.number_of_points, in.points.size()), -1);
  for(std::size_t i = 0; i < out.size(); ++i)
    if(in.face_of_polygon[i] >= 0)
      for(std::size_t v : in.polygons[i])
        if(vertex_label[v] < 0) vertex_label[v] = out[i];
  for(std::size_t i = 0; i < out.size(); ++i)
    if(out[i] < 0)
    {
      out[i] = 0;
      for(std::size_t v : in.polygons[i])
        if(v < vertex_label.size() && vertex_label[v] >= 0) { out[i] = vertex_label[v]; break; }
    }
  return out;
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads a label file: one integer per line, as `write_labels()` writes and as the
 * `.labels` files of the ground-truth data are.
 * \throws Invalid_input if the file cannot be opened or holds anything but integers
 */
inline std::vector<long> read_labels(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw Invalid_input(path + ": cannot be opened");
  std::vector<long> labels;
  for(long x; in >> x;) labels.push_back(x);
  if(!in.eof()) throw Invalid_input(path + ": not a label file (one integer per line) near label " + std::to_string(labels.size()));
  return labels;
}

/// writes one integer per line, atomically
inline void write_labels(const std::string& path, const std::vector<long>& labels)
{
  write_atomically(path, [&](std::ostream& out) {
    std::string buffer;
    buffer.reserve(labels.size() * 4);
    for(long l : labels) { buffer += std::to_string(l); buffer += '\n'; }
    out << buffer;
  });
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_PARTITION_WRITERS_H
