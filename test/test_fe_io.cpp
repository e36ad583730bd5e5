// Finite element formats: boundary extraction from volume elements, the Gmsh, VTK, Abaqus,
// Nastran and LS-DYNA readers and writers, and the bad-input catalogue for them.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>

#include <cstdio>
#include <fstream>
#include <sstream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;
namespace IO = CGAL::Surface_partitioning::IO;

namespace {

std::string write(const std::string& name, const std::string& text)
{
  std::ofstream(name, std::ios::binary) << text;
  return name;
}

IO::Input_summary read(const std::string& name, const std::string& text, Mesh& m)
{
  const std::string path = write(name, text);
  IO::Input_summary s = IO::read_polygon_mesh_in_order(path, m);
  std::remove(path.c_str());
  return s;
}

void read_fails(const std::string& name, const std::string& text, const std::string& message)
{
  const std::string path = write(name, text);
  Mesh m;
  CHECK_THROWS_WITH(IO::read_polygon_mesh_in_order(path, m), Catch::Contains(message));
  std::remove(path.c_str());
}

// Signed volume enclosed by the polygons (fans): positive iff they are oriented outward.
double enclosed_volume(const IO::Input_summary& s)
{
  double v = 0.;
  for(const auto& p : s.polygons)
    for(std::size_t i = 1; i + 1 < p.size(); ++i)
    {
      const auto &a = s.points[p[0]], &b = s.points[p[i]], &c = s.points[p[i + 1]];
      v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.;
    }
  return v;
}

// Two unit cubes side by side, as hexahedra (Abaqus/Gmsh/VTK node order), ids 11 and 12.
const std::string two_hex_nodes =
  "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n"
  "9 2 0 0\n10 2 1 0\n11 2 0 1\n12 2 1 1\n";
const std::string two_hex_msh22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n12\n" + two_hex_nodes +
                                  "$EndNodes\n$Elements\n3\n11 5 2 0 1 1 2 3 4 5 6 7 8\n12 5 2 0 1 2 9 10 3 6 11 12 7\n"
                                  "13 1 2 0 1 1 2\n$EndElements\n";

} // namespace

TEST_CASE("boundary of volume elements: shared faces go, the rest face outward", "[fe]")
{
  Mesh m;
  const IO::Input_summary s = read("sp_fe_two_hex.msh", two_hex_msh22, m);
  CHECK(s.from_volume);
  CHECK(s.number_of_volume_elements == 2);
  CHECK(s.number_of_ignored_elements == 1); // the line element
  CHECK(s.number_of_polygons == 10);        // 12 hexahedron faces, minus the shared one twice
  CHECK(s.number_of_quads == 10);
  CHECK(num_faces(m) == 10);
  CHECK(enclosed_volume(s) == Approx(2.0));
  // each face names its element and Abaqus face: element 11's face S4 (nodes 2 3 7 6) is shared
  for(std::size_t f = 0; f < s.number_of_polygons; ++f)
  {
    CHECK((s.polygon_element_ids[f] == 11 || s.polygon_element_ids[f] == 12));
    CHECK(!(s.polygon_element_ids[f] == 11 && s.polygon_local_faces[f] == 3));
    CHECK(!(s.polygon_element_ids[f] == 12 && s.polygon_local_faces[f] == 5));
  }
  // node ids come from the file
  CHECK(s.point_ids.size() == 12);
  CHECK(s.point_ids.front() == 1);
}

TEST_CASE("every volume shape, inverted or not, gives an outward closed surface", "[fe]")
{
  // tetrahedron, prism, pyramid: one element each, in VTK legacy form
  struct Case { const char* name; int type; std::string points; std::string cell; std::size_t faces; double volume; };
  const Case cases[] = {
    {"tetrahedron", 10, "0 0 0 1 0 0 0 1 0 0 0 1", "4 0 1 2 3", 4, 1. / 6.},
    {"tetrahedron, inverted", 10, "0 0 0 1 0 0 0 1 0 0 0 1", "4 0 2 1 3", 4, 1. / 6.},
    {"prism", 13, "0 0 0 1 0 0 0 1 0 0 0 1 1 0 1 0 1 1", "6 0 1 2 3 4 5", 5, 0.5},
    {"pyramid", 14, "0 0 0 1 0 0 1 1 0 0 1 0 0.5 0.5 1", "5 0 1 2 3 4", 5, 1. / 3.},
  };
  for(const Case& c : cases)
  {
    INFO(c.name);
    std::size_t n = 0;
    std::istringstream is(c.points);
    for(double x; is >> x;) ++n;
    const std::size_t cell_size = std::size_t(std::count(c.cell.begin(), c.cell.end(), ' ')) + 1;
    Mesh m;
    const IO::Input_summary s = read("sp_fe_shape.vtk",
      "# vtk DataFile Version 3.0\nshape\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " + std::to_string(n / 3) + " double\n" + c.points +
      "\nCELLS 1 " + std::to_string(cell_size) + "\n" + c.cell + "\nCELL_TYPES 1\n" + std::to_string(c.type) + "\n", m);
    CHECK(s.number_of_polygons == c.faces);
    CHECK(enclosed_volume(s) == Approx(c.volume));
    CHECK(CGAL::is_closed(m));
  }
}

TEST_CASE("Gmsh 4.1 ASCII and binary, 2.2, VTK legacy 5.1 and .vtu read the same model", "[fe]")
{
  Mesh m;
  const IO::Input_summary ref = read("sp_fe_ref.msh", two_hex_msh22, m);

  const std::string v41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 0 1\n1 0 0 0 2 1 1 0 0\n$EndEntities\n"
    "$Nodes\n1 12 1 12\n3 1 0 12\n1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n2 0 0\n2 1 0\n2 0 1\n2 1 1\n$EndNodes\n"
    "$Elements\n1 2 11 12\n3 1 5 2\n11 1 2 3 4 5 6 7 8\n12 2 9 10 3 6 11 12 7\n$EndElements\n";
  const IO::Input_summary a = read("sp_fe_41.msh", v41, m);
  CHECK(a.polygons == ref.polygons);
  CHECK(a.polygon_element_ids == ref.polygon_element_ids);

  // binary 4.1: the same model, little-endian
  std::string b = "$MeshFormat\n4.1 1 8\n";
  auto put = [&b](const auto& v) { b.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(std::int32_t(1));
  b += "\n$EndMeshFormat\n$Nodes\n";
  for(std::uint64_t v : {1, 12, 1, 12}) put(v);
  put(std::int32_t(3)); put(std::int32_t(1)); put(std::int32_t(0)); put(std::uint64_t(12));
  for(std::uint64_t t = 1; t <= 12; ++t) put(t);
  const double xyz[12][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {2, 0, 0}, {2, 1, 0}, {2, 0, 1}, {2, 1, 1}};
  for(const auto& p : xyz) for(double x : p) put(x);
  b += "\n$EndNodes\n$Elements\n";
  for(std::uint64_t v : {1, 2, 11, 12}) put(v);
  put(std::int32_t(3)); put(std::int32_t(1)); put(std::int32_t(5)); put(std::uint64_t(2));
  for(std::uint64_t v : {11, 1, 2, 3, 4, 5, 6, 7, 8, 12, 2, 9, 10, 3, 6, 11, 12, 7}) put(v);
  b += "\n$EndElements\n";
  const IO::Input_summary bin = read("sp_fe_41b.msh", b, m);
  CHECK(bin.polygons == ref.polygons);
  CHECK(bin.polygon_element_ids == ref.polygon_element_ids);

  // VTK legacy 5.1 (OFFSETS / CONNECTIVITY); ids are positions + 1
  const std::string vtk5 =
    "# vtk DataFile Version 5.1\nm\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 12 float\n"
    "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1 2 0 0 2 1 0 2 0 1 2 1 1\n"
    "CELLS 3 16\nOFFSETS vtktypeint64\n0 8 16\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7 1 8 9 2 5 10 11 6\n"
    "CELL_TYPES 2\n12 12\nCELL_DATA 2\n";
  const IO::Input_summary v = read("sp_fe_5.vtk", vtk5, m);
  CHECK(v.polygons == ref.polygons);
  CHECK(v.polygon_element_ids.front() == 1);

  const std::string vtu =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n<UnstructuredGrid>\n"
    "<Piece NumberOfPoints=\"12\" NumberOfCells=\"2\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
    "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1 2 0 0 2 1 0 2 0 1 2 1 1\n</DataArray>\n</Points>\n<Cells>\n"
    "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7 1 8 9 2 5 10 11 6</DataArray>\n"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8 16</DataArray>\n"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12 12</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  const IO::Input_summary u = read("sp_fe.vtu", vtu, m);
  CHECK(u.polygons == ref.polygons);
}

TEST_CASE("Abaqus decks: continuation lines, quadratic elements by their corners, unknown types skipped", "[fe]")
{
  // one C3D20 over two lines, its corners being a unit cube; a beam that is skipped
  const std::string deck =
    "*HEADING\ncube\n** a comment\n*NODE, NSET=ALL\n"
    "1, 0., 0., 0.\n2, 1., 0., 0.\n3, 1., 1., 0.\n4, 0., 1., 0.\n5, 0., 0., 1.\n6, 1., 0., 1.\n7, 1., 1., 1.\n8, 0., 1., 1.\n"
    "9, .5, 0, 0\n10, 1, .5, 0\n11, .5, 1, 0\n12, 0, .5, 0\n13, .5, 0, 1\n14, 1, .5, 1\n15, .5, 1, 1\n16, 0, .5, 1\n"
    "17, 0, 0, .5\n18, 1, 0, .5\n19, 1, 1, .5\n20, 0, 1, .5\n"
    "*ELEMENT, TYPE=C3D20R, ELSET=E\n100, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,\n16, 17, 18, 19, 20\n"
    "*ELEMENT, TYPE=B31\n200, 1, 2\n*MATERIAL, NAME=M\n*ELASTIC\n1, 0.3\n";
  Mesh m;
  const IO::Input_summary s = read("sp_fe_cube.inp", deck, m);
  CHECK(s.number_of_polygons == 6);
  CHECK(s.number_of_points == 8); // mid-side nodes are not surface points
  CHECK(s.number_of_ignored_elements == 1);
  CHECK(enclosed_volume(s) == Approx(1.0));
  for(std::size_t f = 0; f < 6; ++f) CHECK(s.polygon_element_ids[f] == 100);

  // shells are a surface: S3 and S4R
  const IO::Input_summary shells = read("sp_fe_shells.inp",
    "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,2,0,0\n*ELEMENT,TYPE=S4R\n7,1,2,3,4\n*ELEMENT,TYPE=S3\n8,2,5,3\n", m);
  CHECK(!shells.from_volume);
  CHECK(shells.number_of_quads == 1);
  CHECK(shells.number_of_triangles == 1);
  CHECK(shells.polygon_element_ids == std::vector<long long>{7, 8});
}

TEST_CASE("FE bad-input catalogue: each case gets a clear error", "[fe][bad-input]")
{
  read_fails("sp_fe_bad.msh", "", "missing $MeshFormat");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "version 3.0 is not supported");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n2 1 0", "truncated");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
                              "$Elements\n1\n1 2 0 1 2 9\n$EndElements\n", "uses node 9, which is not defined");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 nan 0\n$EndNodes\n"
                              "$Elements\n1\n1 2 0 1 2 3\n$EndElements\n", "non-finite");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n99999999999\n1 0 0 0\n", "more than the file can hold");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n"
                              "$Elements\n1\n1 2 0 1 1 1\n$EndElements\n", "defined twice");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
                              "$Elements\n1\n1 77 0 1 2 3\n$EndElements\n", "unknown type 77");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 15 0 1\n$EndElements\n",
             "no surface or volume elements");
  read_fails("sp_fe_bad.msh", "$MeshFormat\n4.1 1 8\n\x01\x00", "truncated");
  static const char huge_binary[] = "$MeshFormat\n4.1 1 8\n\x01\x00\x00\x00\n$EndMeshFormat\n$Nodes\n\xff\xff\xff\xff\xff\xff\xff\x7f";
  read_fails("sp_fe_bad.msh", std::string(huge_binary, sizeof huge_binary - 1), "too large");
  read_fails("sp_fe_bad.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n", "not supported");
  read_fails("sp_fe_bad.vtk", "not vtk\n", "not a legacy VTK file");
  read_fails("sp_fe_bad.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 float\n0 0 0 1 nan 0 0 1 0\n"
                              "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\n", "node 2 has a non-finite coordinate");
  read_fails("sp_fe_bad.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                              "CELLS 1 4\n3 0 1 -2\nCELL_TYPES 1\n5\n", "out of range");
  read_fails("sp_fe_bad.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                              "CELLS 1 4\n7 0 1 2\nCELL_TYPES 1\n5\n", "overruns");
  read_fails("sp_fe_bad.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 1000000000 float\n\x01\x02", "more than the file can hold");
  read_fails("sp_fe_bad.vtu", "<VTKFile type=\"PolyData\">", "not supported");
  read_fails("sp_fe_bad.vtu", "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"3\" NumberOfCells=\"1\">"
                              "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points>"
                              "<Cells><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Cells></Piece>", "missing DataArray connectivity");
  read_fails("sp_fe_bad.vtu", "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"3\" NumberOfCells=\"1\">"
                              "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">!!!!!!!!!!!!</DataArray></Points><Cells></Cells></Piece>", "base64");
  read_fails("sp_fe_bad.inp", "1, 0, 0, 0\n", "not an Abaqus/CalculiX deck");
  read_fails("sp_fe_bad.inp", "*INCLUDE, INPUT=other.inp\n", "*INCLUDE is not supported");
  read_fails("sp_fe_bad.inp", "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n*ELEMENT, TYPE=S3\n1, 1, 2, 3, 4\n", "too many nodes");
  read_fails("sp_fe_bad.inp", "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n*ELEMENT, TYPE=S3\n1, 1, 2\n", "too few nodes");
  read_fails("sp_fe_bad.inp", "*NODE\n1, 0, 0, x\n", "malformed coordinate");
  read_fails("sp_fe_bad.inp", "*NODE\n1, 0, 0, inf\n", "non-finite");
  read_fails("sp_fe_bad.inp", "*ELEMENT\n1, 1, 2, 3\n", "without TYPE");
}

TEST_CASE("writers: .msh, .vtu and .inp round-trip through our readers", "[fe]")
{
  Mesh m;
  const IO::Input_summary s = read("sp_fe_rt.msh", two_hex_msh22, m);
  std::vector<long> labels(s.number_of_polygons);
  for(std::size_t f = 0; f < labels.size(); ++f) labels[f] = long(f % 3);
  for(const char* name : {"sp_fe_rt_out.msh", "sp_fe_rt_out.vtu"})
  {
    INFO(name);
    IO::write_partitioned_mesh(name, s, labels);
    Mesh back;
    const IO::Input_summary r = IO::read_polygon_mesh_in_order(name, back);
    CHECK(r.number_of_polygons == s.number_of_polygons);
    // .msh groups the faces by patch; .vtu keeps their order
    auto sorted = [](std::vector<std::vector<std::size_t>> p) { std::sort(p.begin(), p.end()); return p; };
    CHECK(sorted(r.polygons.to_vectors()) == sorted(s.polygons.to_vectors()));
    if(std::string(name).find(".vtu") != std::string::npos) CHECK(r.polygons == s.polygons);
    CHECK(!r.from_volume);
    std::remove(name);
  }
  IO::write_partitioned_mesh("sp_fe_rt_out.inp", s, labels);
  {
    std::ifstream in("sp_fe_rt_out.inp");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("*ELEMENT, TYPE=C3D8, ELSET=EALL") != std::string::npos); // the .msh model is written
    CHECK(text.find("*SURFACE, NAME=PATCH_2, TYPE=ELEMENT") != std::string::npos);
    CHECK(text.find("*NSET, NSET=PATCH_0") != std::string::npos);
    Mesh back;
    const IO::Input_summary r = IO::read_polygon_mesh_in_order("sp_fe_rt_out.inp", back);
    CHECK(r.polygons == s.polygons);
    CHECK(r.polygon_local_faces == s.polygon_local_faces);
  }
  std::remove("sp_fe_rt_out.inp");
  CHECK_THROWS_WITH(IO::write_partitioned_mesh("sp_fe_rt_out.xyz", s, labels), Catch::Contains("unknown output format"));
  CHECK_THROWS_WITH(IO::write_partitioned_mesh("sp_fe_rt_out.msh", s, std::vector<long>(3, 0)), Catch::Contains("one label per input face"));
  IO::Partition_fields bad;
  bad.point_reals = {{"k1", std::vector<double>(2, 0.)}};
  CHECK_THROWS_WITH(IO::write_partitioned_mesh("sp_fe_rt_out.vtu", s, labels, bad), Catch::Contains("one value per input point"));
  // the vtu fields reach the file
  IO::Partition_fields fields;
  fields.g1_labels.assign(s.number_of_polygons, 0);
  fields.face_reals = {{"mean_curvature", std::vector<double>(s.number_of_polygons, 0.5)}};
  fields.point_reals = {{"k1", std::vector<double>(s.points.size(), 1.0)}};
  IO::write_partitioned_mesh("sp_fe_rt_fields.vtu", s, labels, fields);
  {
    std::ifstream in("sp_fe_rt_fields.vtu");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for(const char* name : {"Name=\"patch\"", "Name=\"g1_patch\"", "Name=\"mean_curvature\"", "Name=\"k1\""})
      CHECK(text.find(name) != std::string::npos);
  }
  std::remove("sp_fe_rt_fields.vtu");
}

namespace {

// Nastran small field: field 1 left-justified in 8 columns, data fields right-justified.
std::string small_field(const std::vector<std::string>& f)
{
  std::string line;
  for(std::size_t i = 0; i < f.size(); ++i)
    line += i == 0 ? f[i] + std::string(8 - f[i].size(), ' ') : std::string(8 - f[i].size(), ' ') + f[i];
  return line + "\n";
}

std::string text_of(const std::string& path)
{
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

} // namespace

TEST_CASE("Nastran bulk data: small, large and free fields, continuations, INCLUDE, solids by their corners", "[fe][nastran]")
{
  // the two unit cubes of two_hex_nodes as CHEXA, every form of card once
  write("sp_fe_nas_grids.bdf", "$ grids 9-12, included\n" + small_field({"GRID", "9", "", "2.", "0.", "0."}) +
                               "GRID,10,,2.0,1.0,0.0\n"
                               "GRID*,11,,2.0,0.0\n*,1.0\n" +
                               small_field({"GRID", "12", "0", "20.-1", "1.", ".1+1"}));
  const std::string deck =
    "SOL 101\nCEND\nTITLE = two cubes\nBEGIN BULK\n" + small_field({"GRID", "1", "", "0.", "0.", "0."}) +
    small_field({"GRID", "2", "", "1.", "0.", "0."}) + small_field({"GRID", "3", "", "1.", "1.", "0."}) +
    small_field({"GRID", "4", "", "0.", "1.", "0."}) + small_field({"GRID", "5", "", "0.", "0.", "1."}) +
    // large field: GRID* with a '*' continuation, 16 columns
    "GRID*                  6                              1.              0.\n*                     1.\n" +
    small_field({"GRID", "7", "", "1.", "1.", "1.D0"}) + "GRID,8,,0.,1.,1. $ free field\n"
    "INCLUDE 'sp_fe_nas_grids.bdf'\n" +
    // a continuation marked '+' in field 10 and field 1
    small_field({"CHEXA", "11", "1", "1", "2", "3", "4", "5", "6", "+A"}) + small_field({"+A", "7", "8"}) +
    // a free-field card continued by a line that starts with a comma
    "CHEXA,12,1,2,9,10,3,6,11\n,12,7\n" +
    small_field({"CBAR", "20", "1", "1", "2"}) + small_field({"PSOLID", "1", "1"}) + "ENDDATA\n" +
    small_field({"GRID", "99", "", "9.", "9.", "9."});
  Mesh m;
  const IO::Input_summary s = read("sp_fe_two_hex.bdf", deck, m);
  std::remove("sp_fe_nas_grids.bdf");
  CHECK(s.from_volume);
  CHECK(s.number_of_volume_elements == 2);
  CHECK(s.number_of_polygons == 10); // the shared face is inside
  CHECK(s.number_of_points == 12);   // grid 99 is after ENDDATA
  CHECK(s.number_of_ignored_elements == 1);
  CHECK(s.fe_model->ignored_element_types == std::vector<std::string>{"CBAR"});
  CHECK(s.fe_model->element_groups == std::vector<long long>{1, 1});
  CHECK(enclosed_volume(s) == Approx(2.0)); // 20.-1 = 2.0 and .1+1 = 1.0
  for(long long id : s.polygon_element_ids) CHECK((id == 11 || id == 12));

  // shells: CTRIA6 and CQUAD8 by their corners, a blank PID is the element id
  const IO::Input_summary shells = read("sp_fe_shells.nas",
    "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,1.,1.,0.\nGRID,4,,0.,1.,0.\nGRID,5,,2.,0.,0.\n"
    "GRID,6,,.5,0.,0.\nGRID,7,,1.,.5,0.\nGRID,8,,.5,1.,0.\nGRID,9,,0.,.5,0.\nGRID,10,,1.5,0.,0.\nGRID,11,,1.5,.5,0.\n"
    "CQUAD8,7,3,1,2,3,4,6,7,+\n+,8,9\nCTRIA6,8,,2,5,3,10,11,7\n", m);
  CHECK(!shells.from_volume);
  CHECK(shells.number_of_quads == 1);
  CHECK(shells.number_of_triangles == 1);
  CHECK(shells.polygon_element_ids == std::vector<long long>{7, 8});
  CHECK(shells.fe_model->element_groups == std::vector<long long>{3, 8});
}

TEST_CASE("LS-DYNA keyword files: fixed and comma forms, *PART titles, *INCLUDE, degenerate solids", "[fe][lsdyna]")
{
  // written by hand from the keyword manual's layouts: *NODE nid (8) x y z (16 each) tc rc;
  // *ELEMENT_SOLID eid pid n1..n8 (8 each); *PART a title line, then pid secid mid (10 each)
  write("sp_fe_dyna_nodes.k", "*KEYWORD\n*NODE\n       9             2.0             0.0             0.0\n"
                              "10,2.0,1.0,0.0\n11,2.0,0.0,1.0\n12,2.0,1.0,1.0\n*END\n");
  const std::string deck =
    "*KEYWORD\n$ two cubes: one hexahedron, one hexahedron written as two prisms\n*PART\nleft cube\n"
    "         1         1         1\n*PART\nright cube\n         2         1         1\n*NODE\n"
    "$#   nid               x               y               z      tc      rc\n"
    "       1             0.0             0.0             0.0       0       0\n"
    "       2             1.0             0.0             0.0\n       3             1.0             1.0             0.0\n"
    "       4             0.0             1.0             0.0\n       5             0.0             0.0             1.0\n"
    "       6           1.e+0             0.0             1.0\n       7             1.0             1.0             1.0\n"
    "8,0.0,1.0,1.0\n*INCLUDE\nsp_fe_dyna_nodes.k\n*ELEMENT_SOLID\n"
    "      11       1       1       2       3       4       5       6       7       8\n"
    // the right cube as two prisms, n5 = n6 and n7 = n8: triangles (n1 n2 n5) and (n4 n3 n7) are
    // 2 9 10 / 6 11 12 and 2 10 3 / 6 12 7 (the second in the two-line form)
    "      12       2       2       9      11       6      10      10      12      12\n"
    "*ELEMENT_SOLID\n      13       2\n       2      10      12       6       3       3       7       7\n"
    "*ELEMENT_BEAM\n      20       1       1       2\n*END\n*NODE\n      99             9.0             9.0             9.0\n";
  Mesh m;
  const IO::Input_summary s = read("sp_fe_two_cubes.k", deck, m);
  std::remove("sp_fe_dyna_nodes.k");
  CHECK(s.from_volume);
  CHECK(s.number_of_volume_elements == 3);
  CHECK(s.fe_model->element_shapes == std::vector<IO::Element_shape>{IO::Element_shape::HEXAHEDRON, IO::Element_shape::PRISM,
                                                                      IO::Element_shape::PRISM});
  CHECK(s.fe_model->element_groups == std::vector<long long>{1, 2, 2});
  CHECK(s.fe_model->group_names.at(2) == "right cube");
  CHECK(s.fe_model->ignored_element_types == std::vector<std::string>{"ELEMENT_BEAM"});
  CHECK(s.number_of_points == 12); // node 99 is after *END
  CHECK(enclosed_volume(s) == Approx(2.0));
  CHECK(s.number_of_polygons == 5 + 4 + 3); // the left cube's 5 outer quads; the prisms' 4 triangles, 3 outer quads

  // a tetrahedron written as a hexahedron, and a pyramid
  const IO::Input_summary t = read("sp_fe_tet.key",
    "*KEYWORD\n*NODE\n1,0,0,0\n2,1,0,0\n3,0,1,0\n4,0,0,1\n5,1,1,0\n*ELEMENT_SOLID\n1,1,1,2,3,4,4,4,4,4\n"
    "*ELEMENT_SOLID\n2,1,2,5,3,3,4,4,4,4\n*END\n", m);
  CHECK(t.fe_model->element_shapes == std::vector<IO::Element_shape>{IO::Element_shape::TETRAHEDRON, IO::Element_shape::TETRAHEDRON});
  const IO::Input_summary p = read("sp_fe_pyramid.dyn",
    "*KEYWORD\n*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,.5,.5,1\n*ELEMENT_SOLID\n1,1,1,2,3,4,5,5,5,5\n*END\n", m);
  CHECK(p.fe_model->element_shapes == std::vector<IO::Element_shape>{IO::Element_shape::PYRAMID});
  CHECK(enclosed_volume(p) == Approx(1. / 3.));

  // shells: a quad, a triangle as n3 = n4, one with a blank n4, the _THICKNESS option's extra line
  const IO::Input_summary shells = read("sp_fe_shells.k",
    "*KEYWORD\n*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,2,0,0\n6,2,1,0\n*ELEMENT_SHELL\n"
    "       7       3       1       2       3       4\n       8       3       2       5       3       3\n"
    "*ELEMENT_SHELL_THICKNESS\n9,4,5,6,3\n     0.1     0.1     0.1     0.1\n*END\n", m);
  CHECK(shells.number_of_quads == 1);
  CHECK(shells.number_of_triangles == 2);
  CHECK(shells.polygon_element_ids == std::vector<long long>{7, 8, 9});
  CHECK(shells.fe_model->element_groups == std::vector<long long>{3, 3, 4});
}

TEST_CASE("Nastran and LS-DYNA bad input: each case gets a clear error", "[fe][bad-input]")
{
  const std::string grids = "BEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,0.,1.,0.\n";
  read_fails("sp_fe_bad.bdf", grids + "CTRIA3,1,1,1,2\nENDDATA\n", "has 2 grids, 3 needed");
  read_fails("sp_fe_bad.bdf", grids + "CTRIA3,1,1,1,2,7\nENDDATA\n", "uses grid 7, which is not defined");
  read_fails("sp_fe_bad.bdf", grids + "CTRIA3,1,1,1,2,3\nCTRIA3,1,1,3,2,1\nENDDATA\n", "element 1 is defined twice");
  read_fails("sp_fe_bad.bdf", grids + "GRID,2,,1.,1.,0.\nENDDATA\n", "grid 2 is defined twice");
  read_fails("sp_fe_bad.bdf", "GRID,1,5,0.,0.,0.\n", "coordinate system 5");
  read_fails("sp_fe_bad.bdf", "GRID,1,,0.,x,0.\n", "malformed coordinate");
  read_fails("sp_fe_bad.bdf", "GRID,1,,0.,nan,0.\n", "non-finite");
  read_fails("sp_fe_bad.bdf", "GRID,a,,0.,0.,0.\n", "malformed or missing grid id");
  read_fails("sp_fe_bad.bdf", "INCLUDE 'sp_fe_missing.bdf'\n", "sp_fe_missing.bdf");
  read_fails("sp_fe_bad.bdf", "+,1,2\n", "a continuation line before any card");
  read_fails("sp_fe_bad.bdf", "PSHELL,1,1,1.\n", "no surface or volume elements");
  const std::string nodes = "*KEYWORD\n*NODE\n1,0,0,0\n2,1,0,0\n3,0,1,0\n4,0,0,1\n";
  read_fails("sp_fe_bad.k", nodes + "*ELEMENT_SHELL\n1,1,1,2\n", "at least 3 nodes");
  read_fails("sp_fe_bad.k", nodes + "*ELEMENT_SHELL\n1,1,1,2,9\n", "uses node 9, which is not defined");
  read_fails("sp_fe_bad.k", nodes + "*ELEMENT_SHELL\n1,1,1,2,3\n1,1,3,2,4\n", "element 1 is defined twice");
  read_fails("sp_fe_bad.k", nodes + "*NODE\n2,5,5,5\n", "node 2 is defined twice");
  read_fails("sp_fe_bad.k", nodes + "*ELEMENT_SOLID\n1,1,1,2,3,3,4,1,4,2\n", "no tetrahedron, pyramid or prism");
  read_fails("sp_fe_bad.k", nodes + "*ELEMENT_SOLID\n1,1,1,2,3\n", "fewer than 4 nodes");
  read_fails("sp_fe_bad.k", nodes + "*ELEMENT_SHELL_OFFSET\n1,1,1,2,3\n", "OFFSET is not supported");
  read_fails("sp_fe_bad.k", "*KEYWORD\n*NODE\n1,0,zero,0\n", "malformed coordinate");
  read_fails("sp_fe_bad.k", "*KEYWORD\n*INCLUDE\nsp_fe_missing.k\n", "sp_fe_missing.k");
  read_fails("sp_fe_bad.k", "1,0,0,0\n", "not an LS-DYNA keyword file");
  read_fails("sp_fe_bad.k", "*KEYWORD\n*END\n", "not an LS-DYNA keyword file");
  read_fails("sp_fe_bad.bdf", "INCLUDE '/dev/zero'\n", "is not a regular file");
  read_fails("sp_fe_bad.k", "*KEYWORD\n*INCLUDE\n/dev/zero\n", "is not a regular file");
  // an INCLUDE of itself ends, with a message
  read_fails("sp_fe_self.bdf", "INCLUDE 'sp_fe_self.bdf'\n", "nested more than 16 deep");
}

TEST_CASE("writers: .bdf and .k keep the ids and give one property, part or set per patch", "[fe][nastran][lsdyna]")
{
  Mesh m;
  const IO::Input_summary solid = read("sp_fe_rt.msh", two_hex_msh22, m);
  std::vector<long> labels(solid.number_of_polygons);
  for(std::size_t f = 0; f < labels.size(); ++f) labels[f] = long(f % 3);
  for(const char* name : {"sp_fe_rt_out.bdf", "sp_fe_rt_out.k"})
  {
    INFO(name);
    IO::write_partitioned_mesh(name, solid, labels);
    const std::string text = text_of(name);
    Mesh back;
    const IO::Input_summary r = IO::read_polygon_mesh_in_order(name, back);
    CHECK(r.from_volume);
    CHECK(r.polygons == solid.polygons);
    CHECK(r.point_ids == solid.point_ids);
    CHECK(r.polygon_element_ids == solid.polygon_element_ids);
    const bool nastran = std::string(name).find(".bdf") != std::string::npos;
    std::size_t sets = 0;
    for(std::size_t at = 0; (at = text.find(nastran ? "\nSET1" : "\n*SET_SEGMENT", at)) != std::string::npos; ++at) ++sets;
    CHECK(sets == 3);
    std::remove(name);
  }
  // shells: the patch is the property (Nastran) or the part (LS-DYNA)
  const IO::Input_summary shells = read("sp_fe_shells.k",
    "*KEYWORD\n*PART\nplate\n         7\n*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,2,0,0\n6,2,1,0\n*ELEMENT_SHELL\n"
    "11,7,1,2,3,4\n12,7,2,5,3,3\n13,7,5,6,3,3\n*END\n", m);
  const std::vector<long> shell_labels{0, 1, 1};
  for(const char* name : {"sp_fe_shells_out.bdf", "sp_fe_shells_out.k"})
  {
    INFO(name);
    IO::write_partitioned_mesh(name, shells, shell_labels);
    Mesh back;
    const IO::Input_summary r = IO::read_polygon_mesh_in_order(name, back);
    CHECK(r.polygons == shells.polygons);
    CHECK(r.polygon_element_ids == std::vector<long long>{11, 12, 13});
    CHECK(r.fe_model->element_groups == std::vector<long long>{1, 2, 2}); // patch + 1
    const std::string text = text_of(name);
    if(std::string(name).find(".k") != std::string::npos)
    {
      CHECK(text.find("*SET_SHELL_LIST") != std::string::npos); // the original part 7 as a set
      CHECK(text.find("original part 7 (plate)") != std::string::npos);
      CHECK(r.fe_model->group_names.at(2) == "patch_1");
    }
    else
      CHECK(text.find("\nPSHELL         2") != std::string::npos);
    std::remove(name);
  }
}
