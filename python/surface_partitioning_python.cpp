// The Python module `surface_partitioning` (pybind11): the library's reader, the whole
// pipeline and the nodal curvatures on numpy arrays, for scripts that hold meshes in memory
// (Gmsh's API, meshio, PyVista). The keyword names follow the command line.
//
//   read_mesh(path) -> (points, faces)
//   partition(points, faces, g1_angle=30, g2="auto", planar=False, planar_angle=5, curvature=None,
//             bins=50, markers=None, estimator="quadric", return_report=False) -> labels [, report]
//   curvatures(points, faces, estimator="quadric", g1_angle=30) -> (n, 5): k1, k2, mean, gaussian, k12
//   write_partition(path, points, faces, labels)   every writable format of IO/mesh_formats.h, as the CLI's -o
//   from_meshio(mesh) -> (points, faces, cells, point_index)   the surface of a meshio.Mesh
//   to_meshio(points, faces, labels) -> meshio.Mesh           with cell data "patch"
//
// Bad input raises ValueError with the library's message; the GIL is released while the
// library computes.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_partitioning/hybrid_partition.h>
#include <CGAL/Surface_partitioning/IO/partition_report.h>
#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace py = pybind11;
namespace SP = CGAL::Surface_partitioning;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace {

struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
};

std::vector<Point> points_from(const py::object& object)
{
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try { a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object); }
  catch(const py::error_already_set&) { a = {}; }
  if(!a || a.ndim() != 2 || a.shape(1) != 3)
    throw SP::Invalid_input("points must be an (n, 3) array of numbers");
  std::vector<Point> points;
  points.reserve(std::size_t(a.shape(0)));
  auto r = a.unchecked<2>();
  for(py::ssize_t i = 0; i < a.shape(0); ++i) points.emplace_back(r(i, 0), r(i, 1), r(i, 2));
  return points;
}

std::size_t index_from(long long v, std::size_t face, const std::string& source)
{
  if(v < 0)
    throw SP::Invalid_input(source + ": face " + std::to_string(face) + " has vertex index " + std::to_string(v) +
                            " (negative)");
  return std::size_t(v);
}

// faces: an (m, k) integer array, or a sequence of sequences (mixed triangles and quads)
std::vector<std::vector<std::size_t>> polygons_from(const py::object& object, const std::string& source)
{
  std::vector<std::vector<std::size_t>> polygons;
  if(py::isinstance<py::array>(object))
  {
    const py::array any = py::reinterpret_borrow<py::array>(object);
    if(any.dtype().kind() != 'i' && any.dtype().kind() != 'u')
      throw SP::Invalid_input("faces must be an integer array or a list of lists of integers");
    if(any.ndim() != 2 || any.shape(1) < 3) throw SP::Invalid_input("faces must be an (m, 3) or (m, 4) array");
    const auto a = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(object);
    auto r = a.unchecked<2>();
    polygons.resize(std::size_t(a.shape(0)));
    for(py::ssize_t i = 0; i < a.shape(0); ++i)
      for(py::ssize_t j = 0; j < a.shape(1); ++j) polygons[std::size_t(i)].push_back(index_from(r(i, j), std::size_t(i), source));
    return polygons;
  }
  if(!py::isinstance<py::sequence>(object) || py::isinstance<py::str>(object))
    throw SP::Invalid_input("faces must be an integer array or a list of lists of integers");
  for(const py::handle face : py::reinterpret_borrow<py::sequence>(object))
  {
    if(!py::isinstance<py::sequence>(face) || py::isinstance<py::str>(face))
      throw SP::Invalid_input("face " + std::to_string(polygons.size()) + " is not a list of vertex indices");
    std::vector<std::size_t> polygon;
    for(const py::handle v : py::reinterpret_borrow<py::sequence>(face))
    {
      if(!py::isinstance<py::int_>(v) && !(py::isinstance<py::array>(v) && py::reinterpret_borrow<py::array>(v).ndim() == 0))
        throw SP::Invalid_input("face " + std::to_string(polygons.size()) + " has a vertex index that is not an integer");
      polygon.push_back(index_from(v.cast<long long>(), polygons.size(), source));
    }
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

Soup soup_from(const py::object& points, const py::object& faces, const std::string& source)
{
  return Soup{points_from(points), polygons_from(faces, source)};
}

py::array_t<std::int32_t> int32_array(const std::vector<long>& v)
{
  py::array_t<std::int32_t> out(py::ssize_t(v.size()));
  auto w = out.mutable_unchecked<1>();
  for(std::size_t i = 0; i < v.size(); ++i) w(py::ssize_t(i)) = std::int32_t(v[i]);
  return out;
}

SP::Curvature_estimator estimator_from(const std::string& name)
{
  SP::Curvature_estimator e;
  if(!SP::parse_curvature_estimator(name, e))
    throw SP::Invalid_input("estimator: unknown estimator '" + name + "' (quadric, quartic, jet2 or jet4)");
  return e;
}

py::tuple read_mesh(const std::string& path)
{
  SP::IO::Input_summary in;
  {
    py::gil_scoped_release release;
    Mesh mesh;
    in = SP::IO::read_polygon_mesh_in_order(path, mesh);
  }
  py::array_t<double> points({py::ssize_t(in.points.size()), py::ssize_t(3)});
  auto p = points.mutable_unchecked<2>();
  for(std::size_t i = 0; i < in.points.size(); ++i)
    for(int k = 0; k < 3; ++k) p(py::ssize_t(i), k) = in.points[i][std::size_t(k)];
  bool uniform = true;
  for(const auto& q : in.polygons) uniform = uniform && q.size() == in.polygons.front().size();
  if(!uniform) return py::make_tuple(points, py::cast(in.polygons.to_vectors()));
  py::array_t<std::int64_t> faces({py::ssize_t(in.polygons.size()), py::ssize_t(in.polygons.front().size())});
  auto f = faces.mutable_unchecked<2>();
  for(std::size_t i = 0; i < in.polygons.size(); ++i)
    for(std::size_t k = 0; k < in.polygons[i].size(); ++k) f(py::ssize_t(i), py::ssize_t(k)) = std::int64_t(in.polygons[i][k]);
  return py::make_tuple(points, faces);
}

py::object partition(const py::object& points, const py::object& faces, double g1_angle, const std::string& g2,
                     bool planar, double planar_angle, const std::optional<std::string>& curvature, std::size_t bins,
                     const std::optional<std::map<std::size_t, std::vector<double>>>& markers,
                     const std::string& estimator, bool return_report)
{
  SP::G2_mode mode = SP::G2_mode::AUTOMATIC;
  if(!SP::parse_g2_mode(g2, mode)) throw SP::Invalid_input("g2 must be 'auto', 'single' or 'off', got '" + g2 + "'");
  SP::Curvature_type type = SP::Curvature_type::MEAN;
  if(curvature && !SP::parse_curvature_type(*curvature, type))
    throw SP::Invalid_input("curvature: unknown type '" + *curvature + "' (gaussian, mean, k1, k2 or k12)");
  const SP::Curvature_estimator e = estimator_from(estimator);
  const std::map<std::size_t, std::vector<double>> user_markers = markers ? *markers : std::map<std::size_t, std::vector<double>>();
  Soup soup = soup_from(points, faces, "partition()");

  std::vector<long> labels;
  std::string report;
  {
    py::gil_scoped_release release;
    Mesh mesh;
    const SP::IO::Input_summary in =
      SP::IO::polygon_soup_to_mesh_in_order(std::move(soup.points), std::move(soup.polygons), mesh, "partition()");
    SP::Partition_options options;
    options.g1_angle = g1_angle;
    options.planar = planar;
    options.planar_angle = planar_angle;
    options.estimator = e;
    options.g2 = mode;
    options.bins = bins;
    options.markers = user_markers;
    options.curvature_given = bool(curvature); // as on the command line, it restricts the automatic mode to it
    options.curvature = type;
    const SP::Hybrid_partitioner partitioner = SP::make_hybrid_partitioner(mesh, options);
    const std::vector<std::size_t> mesh_labels(partitioner.face_patches().begin(), partitioner.face_patches().end());
    labels = SP::IO::labels_in_input_order(in, mesh_labels);
    if(return_report)
    {
      std::ostringstream out;
      SP::IO::write_partition_report(out, SP::IO::Report_context{"<arrays>", bool(curvature), type, {}}, in, partitioner);
      report = out.str();
    }
  }
  py::array_t<std::int32_t> result = int32_array(labels);
  if(!return_report) return std::move(result);
  return py::make_tuple(result, py::module_::import("json").attr("loads")(report));
}

py::array_t<double> curvatures(const py::object& points, const py::object& faces, const std::string& estimator,
                               double g1_angle)
{
  const SP::Curvature_estimator e = estimator_from(estimator);
  Soup soup = soup_from(points, faces, "curvatures()");
  const std::size_t n = soup.points.size();
  std::vector<double> values(n * 5, std::numeric_limits<double>::quiet_NaN());
  {
    py::gil_scoped_release release;
    Mesh mesh;
    SP::IO::polygon_soup_to_mesh_in_order(std::move(soup.points), std::move(soup.polygons), mesh, "curvatures()");
    // as `surface_partitioning curvature`: the curvatures of the pipeline (G1 patches and
    // creases at g1_angle); a vertex on several patches reports the one with the most faces
    SP::Partition_options options;
    options.g1_angle = g1_angle;
    options.estimator = e;
    options.g2 = SP::G2_mode::OFF;
    const SP::Hybrid_partitioner partitioner = SP::make_hybrid_partitioner(mesh, options);
    const std::vector<std::size_t> g1(partitioner.face_g1_patches().begin(), partitioner.face_g1_patches().end());
    const std::vector<const SP::Curvature_record*> records =
      SP::dominant_patch_records(mesh, CGAL::make_property_map(g1), partitioner.curvatures());
    for(std::size_t v = 0; v < n && v < records.size(); ++v)
      if(const SP::Curvature_record* r = records[v])
      {
        const double row[5] = {r->k1, r->k2, r->mean(), r->gaussian(), r->k12()}; // the columns of the docstring
        std::copy(row, row + 5, values.begin() + std::ptrdiff_t(5 * v));
      }
  }
  py::array_t<double> out({py::ssize_t(n), py::ssize_t(5)});
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

void write_partition(const std::string& path, const py::object& points, const py::object& faces, const py::object& labels)
{
  Soup soup = soup_from(points, faces, "write_partition()");
  const auto ids = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(labels);
  if(!ids || ids.ndim() != 1 || std::size_t(ids.shape(0)) != soup.polygons.size())
    throw SP::Invalid_input("labels must be a 1-D integer array with one id per face (" +
                            std::to_string(soup.polygons.size()) + " faces)");
  std::vector<long> patch(ids.data(), ids.data() + ids.shape(0));
  py::gil_scoped_release release;
  // the checks and repairs of the reader, without the halfedge structure: the writer needs none
  const SP::IO::Input_summary in =
    SP::IO::summarize_polygon_soup(std::move(soup.points), std::move(soup.polygons), "write_partition()");
  SP::IO::write_partitioned_mesh(path, in, patch, SP::IO::Partition_fields());
}

// meshio's cell types read by from_meshio(): the shape of their corners (VTK's node order,
// which is the package's; higher-order cells keep their corners)
const std::map<std::string, SP::IO::Element_shape>& meshio_shapes()
{
  typedef SP::IO::Element_shape S;
  static const std::map<std::string, S> shapes{
    {"triangle", S::TRIANGLE}, {"triangle6", S::TRIANGLE}, {"triangle7", S::TRIANGLE},
    {"quad", S::QUADRILATERAL}, {"quad8", S::QUADRILATERAL}, {"quad9", S::QUADRILATERAL},
    {"tetra", S::TETRAHEDRON}, {"tetra10", S::TETRAHEDRON}, {"hexahedron", S::HEXAHEDRON},
    {"hexahedron20", S::HEXAHEDRON}, {"hexahedron27", S::HEXAHEDRON}, {"wedge", S::PRISM}, {"wedge15", S::PRISM},
    {"pyramid", S::PYRAMID}, {"pyramid13", S::PYRAMID}};
  return shapes;
}

py::tuple from_meshio(const py::object& mesh)
{
  if(!py::hasattr(mesh, "points") || !py::hasattr(mesh, "cells"))
    throw SP::Invalid_input("from_meshio() takes a meshio.Mesh (with .points and .cells)");
  SP::IO::FE_model model;
  model.format = "meshio";
  for(const Point& p : points_from(mesh.attr("points")))
  {
    model.nodes.push_back({p.x(), p.y(), p.z()});
    model.node_ids.push_back((long long)model.node_ids.size());
  }
  std::vector<std::array<std::int64_t, 2>> cell_of_element; // meshio block, cell in block
  std::int64_t block = 0;
  for(const py::handle cells : mesh.attr("cells"))
  {
    const std::string type = py::str(cells.attr("type"));
    const auto shape = meshio_shapes().find(type);
    const auto data = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(cells.attr("data"));
    if(!data || data.ndim() != 2) throw SP::Invalid_input("from_meshio(): the cells of type " + type + " are not a 2-D array");
    if(shape == meshio_shapes().end())
    {
      model.number_of_ignored_elements += std::size_t(data.shape(0)); // vertices, lines, polygons, ...
      model.ignored_element_types.push_back(type);
      ++block;
      continue;
    }
    const std::size_t corners = SP::IO::corner_count(shape->second);
    if(std::size_t(data.shape(1)) < corners)
      throw SP::Invalid_input("from_meshio(): cells of type " + type + " with " + std::to_string(data.shape(1)) + " nodes");
    auto d = data.unchecked<2>();
    std::vector<std::size_t> element(corners);
    for(py::ssize_t c = 0; c < data.shape(0); ++c)
    {
      for(std::size_t k = 0; k < corners; ++k)
      {
        const std::int64_t v = d(c, py::ssize_t(k));
        if(v < 0 || std::size_t(v) >= model.nodes.size())
          throw SP::Invalid_input("from_meshio(): cell " + std::to_string(c) + " of type " + type + " has point index " +
                                  std::to_string(v) + " (" + std::to_string(model.nodes.size()) + " points)");
        element[k] = std::size_t(v);
      }
      model.add_element(shape->second, (long long)model.number_of_elements(), element);
      cell_of_element.push_back({block, std::int64_t(c)});
    }
    ++block;
  }
  SP::IO::FE_surface surface;
  {
    py::gil_scoped_release release;
    surface = SP::IO::extract_boundary_surface(model, "from_meshio()");
  }
  py::array_t<double> points({py::ssize_t(surface.points.size()), py::ssize_t(3)});
  auto p = points.mutable_unchecked<2>();
  py::array_t<std::int64_t> point_index(py::ssize_t(surface.points.size()));
  for(std::size_t i = 0; i < surface.points.size(); ++i)
  {
    for(int k = 0; k < 3; ++k) p(py::ssize_t(i), k) = surface.points[i][std::size_t(k)];
    point_index.mutable_at(py::ssize_t(i)) = std::int64_t(surface.point_node[i]);
  }
  py::array_t<std::int64_t> cells({py::ssize_t(surface.polygons.size()), py::ssize_t(3)});
  auto c = cells.mutable_unchecked<2>();
  for(std::size_t f = 0; f < surface.polygons.size(); ++f)
  {
    c(py::ssize_t(f), 0) = cell_of_element[surface.face_element[f]][0];
    c(py::ssize_t(f), 1) = cell_of_element[surface.face_element[f]][1];
    c(py::ssize_t(f), 2) = surface.face_local_face[f];
  }
  bool uniform = true;
  for(const auto& q : surface.polygons) uniform = uniform && q.size() == surface.polygons.front().size();
  py::object faces;
  if(!uniform || surface.polygons.empty()) faces = py::cast(surface.polygons);
  else
  {
    py::array_t<std::int64_t> a({py::ssize_t(surface.polygons.size()), py::ssize_t(surface.polygons.front().size())});
    auto f = a.mutable_unchecked<2>();
    for(std::size_t i = 0; i < surface.polygons.size(); ++i)
      for(std::size_t k = 0; k < surface.polygons[i].size(); ++k) f(py::ssize_t(i), py::ssize_t(k)) = std::int64_t(surface.polygons[i][k]);
    faces = a;
  }
  return py::make_tuple(points, faces, cells, point_index);
}

py::object to_meshio(const py::object& points, const py::object& faces, const py::object& labels)
{
  py::module_ meshio = py::module_::import("meshio"); // ImportError without it
  Soup soup = soup_from(points, faces, "to_meshio()");
  const auto ids = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(labels);
  if(!ids || ids.ndim() != 1 || std::size_t(ids.shape(0)) != soup.polygons.size())
    throw SP::Invalid_input("labels must be a 1-D integer array with one id per face (" +
                            std::to_string(soup.polygons.size()) + " faces)");
  std::vector<std::vector<std::size_t>> by_size[2];
  std::vector<std::int64_t> patch_by_size[2];
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
  {
    const std::size_t n = soup.polygons[f].size();
    if(n != 3 && n != 4) throw SP::Invalid_input("to_meshio(): face " + std::to_string(f) + " has " + std::to_string(n) +
                                                 " corners (meshio blocks of triangles and quads only)");
    by_size[n - 3].push_back(soup.polygons[f]);
    patch_by_size[n - 3].push_back(ids.at(py::ssize_t(f)));
  }
  py::list cells, patch;
  const char* type[2] = {"triangle", "quad"};
  for(int k = 0; k < 2; ++k)
  {
    if(by_size[k].empty()) continue;
    py::array_t<std::int64_t> a({py::ssize_t(by_size[k].size()), py::ssize_t(3 + k)});
    auto w = a.mutable_unchecked<2>();
    for(std::size_t i = 0; i < by_size[k].size(); ++i)
      for(int j = 0; j < 3 + k; ++j) w(py::ssize_t(i), j) = std::int64_t(by_size[k][i][std::size_t(j)]);
    cells.append(py::make_tuple(type[k], a));
    patch.append(py::array_t<std::int64_t>(py::ssize_t(patch_by_size[k].size()), patch_by_size[k].data()));
  }
  py::array_t<double> p({py::ssize_t(soup.points.size()), py::ssize_t(3)});
  auto w = p.mutable_unchecked<2>();
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    for(int k = 0; k < 3; ++k) w(py::ssize_t(i), k) = soup.points[i][k];
  py::dict cell_data;
  cell_data["patch"] = patch;
  return meshio.attr("Mesh")(p, cells, py::arg("cell_data") = cell_data);
}

} // namespace

PYBIND11_MODULE(surface_partitioning, m)
{
  m.doc() = "Hybrid G1/G2 partitioning of finite element surface meshes (CGAL-style C++ package)";
  py::register_exception_translator([](std::exception_ptr p) {
    try { if(p) std::rethrow_exception(p); }
    catch(const SP::Invalid_input& e) { PyErr_SetString(PyExc_ValueError, e.what()); }
  });
  // the docstrings' formats come from the one table of formats (IO/mesh_formats.h)
  static const std::string read_doc =
    "Reads " + SP::IO::format_extensions(false) + " (the boundary of volume elements for finite element meshes).\n"
    "Returns (points, faces): an (n, 3) float64 array, and an (m, 3) or (m, 4) int64 array, or a list\n"
    "of lists for mixed meshes, in the file's order. Formats:\n" + SP::IO::format_table_text();
  static const std::string write_doc =
    "Writes the mesh with one patch id per face, as `surface_partitioning partition -o`: " +
    SP::IO::format_extensions(true) + ";\nwritten to a temporary file, then renamed. Formats:\n" + SP::IO::format_table_text();
  m.def("read_mesh", &read_mesh, py::arg("path"), read_doc.c_str());
  m.def("partition", &partition, py::arg("points"), py::arg("faces"), py::kw_only(), py::arg("g1_angle") = 30.,
        py::arg("g2") = "auto", py::arg("planar") = false, py::arg("planar_angle") = 5.,
        py::arg("curvature") = py::none(), py::arg("bins") = 50, py::arg("markers") = py::none(),
        py::arg("estimator") = "quadric", py::arg("return_report") = false,
        "Partitions a mesh into patches (Algorithm 1). Returns an int32 array of patch ids, one per face\n"
        "(-1 for a face dropped as degenerate); with return_report=True, (labels, report) where report is\n"
        "the dict of `surface_partitioning partition --report`. g2: 'auto', 'single' or 'off'; curvature:\n"
        "None (the automatic choice), 'gaussian', 'mean', 'k1', 'k2' or 'k12'; markers: {G1 patch: [x1, ...]};\n"
        "estimator: 'quadric', 'quartic', 'jet2' or 'jet4'. Angles in degrees.");
  m.def("curvatures", &curvatures, py::arg("points"), py::arg("faces"), py::kw_only(), py::arg("estimator") = "quadric",
        py::arg("g1_angle") = 30.,
        "Nodal curvatures, per G1 patch (a vertex on several reports the one with the most faces around it).\n"
        "Returns an (n, 5) float64 array: k1, k2, mean, gaussian, k12 (convex-positive; NaN where no estimate).");
  m.def("from_meshio", &from_meshio, py::arg("mesh"),
        "The surface of a meshio.Mesh: its surface cells, or the boundary of its volume cells (faces used by\n"
        "one volume cell, outward), as for the finite element formats. Cells: triangle(6, 7), quad(8, 9),\n"
        "tetra(10), hexahedron(20, 27), wedge(15), pyramid(13), by their corners; other types are skipped.\n"
        "Returns (points, faces, cells, point_index): the surface's points (n, 3), its faces ((m, 3), (m, 4)\n"
        "or a list of lists), for each face (meshio cell block, cell in that block, local face from 0 in\n"
        "Abaqus order or -1 for a surface cell) as an (m, 3) int64 array, and each point's index in mesh.points.\n"
        "Together with partition() and to_meshio(), every format meshio reads and writes.");
  m.def("to_meshio", &to_meshio, py::arg("points"), py::arg("faces"), py::arg("labels"),
        "A meshio.Mesh of the faces with their patch ids as cell data 'patch': a block of triangles, then\n"
        "one of quads, each in face order. Needs meshio (Debian: python3-meshio); ImportError without it.");
  m.def("write_partition", &write_partition, py::arg("path"), py::arg("points"), py::arg("faces"), py::arg("labels"),
        write_doc.c_str());
}
