// Test helpers that check the library's internal state: kept out of the headers, which never call them.

#ifndef SP_TEST_STATE_CHECKS_H
#define SP_TEST_STATE_CHECKS_H

#include <CGAL/Surface_partitioning/g2_automatic.h>
#include <CGAL/Surface_partitioning/vertex_curvatures.h>

#include <atomic>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {

// Whether the faces across every edge that is no barrier have the same records at the edge's
// ends, checked corner by corner. build_record_sectors() joins the sectors across such edges,
// and says so (Record_sectors::joined_across_every_edge) at no cost: the G2 growth relies on
// it to test one region per face (Corner_regions). This check is the tests' oracle.
template <typename ConcurrencyTag>
bool records_shared_across_edges(const Mesh_state& st)
{
  const Face_graph_arrays& a = st.arrays;
  std::atomic<bool> shared(true);
  for_each_index<ConcurrencyTag>(a.number_of_faces, [&](std::size_t b, std::size_t e) {
    for(std::size_t f = b; f < e && shared.load(std::memory_order_relaxed); ++f)
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
      {
        const Index g = a.corner_neighbor[c];
        if(g == NO_FACE || st.barrier_corner[c]) continue;
        const std::size_t c2 = next_corner(a, Index(f), c);
        for(std::size_t d = a.face_start[g]; d < a.face_start[g + 1]; ++d)
        {
          const Index x = a.corner_vertex[d];
          if((x == a.corner_vertex[c] && st.corner_record[d] != st.corner_record[c]) ||
             (x == a.corner_vertex[c2] && st.corner_record[d] != st.corner_record[c2]))
            shared.store(false, std::memory_order_relaxed);
        }
      }
  });
  return shared.load();
}

} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // SP_TEST_STATE_CHECKS_H
