// libFuzzer target for one reader: the bytes become a file with the extension SP_FUZZ_EXTENSION
// (set per target by CMake) and go through read_polygon_mesh_in_order(), which runs the format's
// reader, the boundary extraction for FE models, the soup checks and repairs, and the mesh build.
// With SP_FUZZ_PARTITION the mesh is then partitioned by the whole pipeline.
// Every input must either succeed or throw Invalid_input; anything else is a finding.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_partitioning/IO/polygon_mesh_io.h>
#ifdef SP_FUZZ_PARTITION
#include <CGAL/Surface_partitioning/hybrid_partition.h>
#endif

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SP = CGAL::Surface_partitioning;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const std::string path = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/sp_fuzz_" +
                                  std::to_string(getpid()) + "." SP_FUZZ_EXTENSION;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  Mesh mesh;
  try
  {
    SP::IO::Input_summary in = SP::IO::read_polygon_mesh_in_order(path, mesh);
#ifdef SP_FUZZ_PARTITION
    if(num_faces(mesh) > 20000) return 0; // keep each run short
    SP::Hybrid_partitioner p(mesh);
    std::vector<std::size_t> labels(p.face_patches().begin(), p.face_patches().end());
    const std::vector<long> out = SP::IO::labels_in_input_order(in, labels);
    if(out.size() != in.number_of_polygons) __builtin_trap();
    for(std::size_t q = 0; q < p.number_of_patches(); ++q) p.surface(q);
#else
    (void)in;
#endif
  }
  catch(const SP::Invalid_input&) {}
  return 0;
}
