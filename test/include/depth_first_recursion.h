// The automatic mode's recursion written as the plain depth-first recursion it must equal: the
// reference of the tests for split_domains_recursively() (g2_automatic.h), which splits all
// patches of one depth at once and then numbers them in this order.

#ifndef SP_TEST_DEPTH_FIRST_RECURSION_H
#define SP_TEST_DEPTH_FIRST_RECURSION_H

#include <CGAL/Surface_partitioning/g2_automatic.h>

#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace internal {


// The automatic mode on one domain, one patch at a time: split a patch (choose_automatic_split()),
// then recurse on each piece, the last piece first (a stack); the first histogram built is
// kept. This order defines the ids; split_domains_recursively() must give the same. It writes
// only the labels of the domain's faces, and reads only those and the planar regions' (growth
// never crosses a barrier, and another domain lies across one), so domains are independent.
inline Domain_split automatic_split(const Mesh_state& st, const G2_settings& s, const Per_curvature_type<double>& peak_separation,
                                    std::vector<Index>& labels, const std::vector<Index>& domain_faces, Index domain,
                                    Index first_new_id, G2_scratch& scratch)
{
  Domain_split out;
  out.domain = domain;
  out.first_new_id = first_new_id;
  out.faces.push_back(domain_faces);
  out.markers.push_back({Curvature_type::MEAN, {}});
  std::vector<std::pair<std::size_t, std::size_t>> work{{0, 0}};
  while(!work.empty())
  {
    const std::size_t patch = work.back().first, depth = work.back().second;
    work.pop_back();
    Automatic_choice c = choose_automatic_split(st, s, peak_separation, labels, out.faces[patch], out.id(patch), depth,
                                                !out.has_histogram, scratch);
    if(c.has_histogram) { out.has_histogram = true; out.first_histogram = std::move(c.first_histogram); }
    if(!c.split) continue;
    const std::size_t before = out.faces.size();
    c.preview.patch = patch;
    apply_split(c.preview, out.faces, out.markers, labels, [&out](std::size_t i) { return out.id(i); });
    work.emplace_back(patch, depth + 1);
    for(std::size_t i = before; i < out.faces.size(); ++i) work.emplace_back(i, depth + 1);
  }
  return out;
}
} // namespace internal
} // namespace Surface_partitioning
} // namespace CGAL

#endif // SP_TEST_DEPTH_FIRST_RECURSION_H
