// A CAD "export STL" of a B-rep, for the benchmark's tessellated row (issue 31): the
// OpenCASCADE incremental mesher, as the tessellated data of ../shared/data were made
// (BRepMesh_IncrementalMesh, deflections relative to the bounding-box diagonal), written as
// one OFF surface. Not part of the package: scripts/make_tessellated_bench_mesh.sh builds and runs it.
//
//   tessellate_brep IN.brep OUT.off LINEAR_DEFLECTION_SHARE ANGULAR_DEFLECTION_RAD
//
// Nodes shared by two faces come from the same edge polygon, so they are merged by their
// exact coordinates. Faces of reversed orientation have their triangles flipped.

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  if(argc != 5)
  {
    std::cerr << "usage: tessellate_brep IN.brep OUT.off LINEAR_DEFLECTION_SHARE ANGULAR_DEFLECTION_RAD\n";
    return 2;
  }
  const double linear_share = std::atof(argv[3]), angular = std::atof(argv[4]);
  if(!(linear_share > 0.) || !(angular > 0.))
  {
    std::cerr << "tessellate_brep: the deflections must be positive numbers\n";
    return 2;
  }
  TopoDS_Shape shape;
  BRep_Builder builder;
  if(!BRepTools::Read(shape, argv[1], builder) || shape.IsNull())
  {
    std::cerr << "tessellate_brep: cannot read the B-rep " << argv[1] << "\n";
    return 1;
  }
  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  const double diagonal = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
  BRepMesh_IncrementalMesh mesher(shape, linear_share * diagonal, false, angular, true);

  std::map<std::array<double, 3>, std::size_t> node_index;
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  for(TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next())
  {
    const TopoDS_Face face = TopoDS::Face(e.Current());
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(face, location);
    if(t.IsNull()) continue;
    std::vector<std::size_t> index(static_cast<std::size_t>(t->NbNodes()) + 1);
    for(int i = 1; i <= t->NbNodes(); ++i)
    {
      const gp_Pnt p = t->Node(i).Transformed(location.Transformation());
      const std::array<double, 3> key{{p.X(), p.Y(), p.Z()}};
      const auto found = node_index.emplace(key, points.size());
      if(found.second) points.push_back(key);
      index[std::size_t(i)] = found.first->second;
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for(int i = 1; i <= t->NbTriangles(); ++i)
    {
      int a, b, c;
      t->Triangle(i).Get(a, b, c);
      if(reversed) std::swap(b, c);
      const std::array<std::size_t, 3> tri{{index[std::size_t(a)], index[std::size_t(b)], index[std::size_t(c)]}};
      if(tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) triangles.push_back(tri);
    }
  }
  if(triangles.empty())
  {
    std::cerr << "tessellate_brep: no triangles (is " << argv[1] << " a solid or a shell?)\n";
    return 1;
  }
  const std::string out = argv[2], partial = out + ".partial";
  {
    std::ofstream os(partial);
    os.precision(17);
    os << "OFF\n" << points.size() << " " << triangles.size() << " 0\n";
    for(const auto& p : points) os << p[0] << " " << p[1] << " " << p[2] << "\n";
    for(const auto& t : triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    if(!os)
    {
      std::cerr << "tessellate_brep: cannot write " << partial << "\n";
      return 1;
    }
  }
  if(std::rename(partial.c_str(), out.c_str()) != 0)
  {
    std::cerr << "tessellate_brep: cannot rename " << partial << " to " << out << "\n";
    return 1;
  }
  std::cout << out << ": " << points.size() << " nodes, " << triangles.size() << " triangles\n";
  return 0;
}
