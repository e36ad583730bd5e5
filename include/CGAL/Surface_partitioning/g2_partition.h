// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Paper section 2.2.3, Algorithm 2.2: surface partitioning by G2 discontinuity. Inside one
// domain (a G1 patch, or what remains of it beside its planar regions), the curvature
// markers split the curvature axis into regions; faces are grown breadth-first while the
// directional nodal curvature stays in the current region; the remaining faces are grouped
// by connectivity, and small clusters are merged into a neighbour.

#ifndef CGAL_SURFACE_PARTITIONING_G2_PARTITION_H
#define CGAL_SURFACE_PARTITIONING_G2_PARTITION_H

#include <CGAL/Surface_partitioning/curvature_histogram.h>
#include <CGAL/Surface_partitioning/internal/mesh_state.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief how G2 region growing treats one domain.
 */
struct G2_growing_rules
{
  /// grow the last curvature region too; the paper (step 1.4) leaves it to step (1.5)
  bool grow_last_region = false;
  /// layers of leftover faces that snap to the neighbouring grown region whose median
  /// curvature they match best (beyond the paper: nodes on a G2 boundary get in-between values)
  int snapping_layers = 0;
  /// clusters below max(minimum_cluster_size, minimum_cluster_ratio * domain faces) merge
  /// into the neighbour with the longest shared border
  std::size_t minimum_cluster_size = 1;
  double minimum_cluster_ratio = 0.05; ///< see `minimum_cluster_size`

  /// the paper's single pass, Algorithm 2.2 as written, with its 5% rule
  static G2_growing_rules paper() { return G2_growing_rules(); }
  /// our rules for the automatic mode and for user markers: all regions grown, two snapping
  /// layers, clusters below 20 faces or 1% merged (measured on ../shared/data, see the manual)
  static G2_growing_rules automatic()
  {
    G2_growing_rules r;
    r.grow_last_region = true;
    r.snapping_layers = 2;
    r.minimum_cluster_size = 20;
    r.minimum_cluster_ratio = 0.01;
    return r;
  }
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The curvature region of a value: 0 below the first marker, m above the last.
inline std::size_t curvature_region(const std::vector<double>& markers, double x)
{
  return std::size_t(std::upper_bound(markers.begin(), markers.end(), x) - markers.begin());
}

// Mean of a face's valid nodal values.
inline double face_value(const Mesh_state& st, Index f, Curvature_type type)
{
  double s = 0.;
  int n = 0;
  for(std::size_t c = st.arrays.face_start[f]; c < st.arrays.face_start[f + 1]; ++c)
  {
    const Curvature_record& r = st.corner(c);
    if(r.valid) { s += r.value(type); ++n; }
  }
  return n ? s / n : std::numeric_limits<double>::quiet_NaN();
}

// Directional value of corner c along the edge to corner `other`, and whether it lies in `region`.
inline bool corner_in_region(const Mesh_state& st, std::size_t c, std::size_t other, Curvature_type type,
                             const std::vector<double>& markers, std::size_t region)
{
  const Curvature_record& r = st.corner(c);
  if(!r.valid) return false;
  const Vec3 dir = sub(st.arrays.point(st.arrays.corner_vertex[other]), st.arrays.point(st.arrays.corner_vertex[c]));
  return curvature_region(markers, r.directional_value(type, dir)) == region;
}

// Step (1.4.1.1): every vertex of the face, along both of its edges in the face, is in the region.
inline bool face_in_region(const Mesh_state& st, Index f, Curvature_type type, const std::vector<double>& markers,
                           std::size_t region)
{
  const Face_graph_arrays& a = st.arrays;
  for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
  {
    if(!corner_in_region(st, c, next_corner(a, f, c), type, markers, region)) return false;
    if(type == Curvature_type::K12 && !corner_in_region(st, c, previous_corner(a, f, c), type, markers, region))
      return false;
  }
  return true;
}

// Corner of face g at the vertex v (or face_start[g+1] if none).
inline std::size_t corner_of_vertex(const Face_graph_arrays& a, Index g, Index v)
{
  for(std::size_t c = a.face_start[g]; c < a.face_start[g + 1]; ++c)
    if(a.corner_vertex[c] == v) return c;
  return a.face_start[g + 1];
}

// Step (1.4.1.2): growth from f across its edge at corner c into g continues when the
// directional value at both edge ends (along the edge) and at g's other nodes (along g's
// edges) lies in the region.
inline bool may_cross(const Mesh_state& st, Index f, std::size_t c, Index g, Curvature_type type,
                      const std::vector<double>& markers, std::size_t region)
{
  const Face_graph_arrays& a = st.arrays;
  const std::size_t c2 = next_corner(a, f, c);
  if(!corner_in_region(st, c, c2, type, markers, region) || !corner_in_region(st, c2, c, type, markers, region))
    return false;
  const Index u = a.corner_vertex[c], w = a.corner_vertex[c2];
  for(std::size_t d = a.face_start[g]; d < a.face_start[g + 1]; ++d)
  {
    const Index x = a.corner_vertex[d];
    if(x == u || x == w) continue;
    if(!corner_in_region(st, d, next_corner(a, g, d), type, markers, region)) return false;
  }
  return true;
}

// Splits one domain (faces with domain_of[f] == domain) into clusters; writes cluster ids
// 0..r-1 (in the order of their smallest face) to cluster[f] for the domain's faces, and
// returns r. `faces` lists the domain's faces in increasing order.
inline std::size_t g2_grow_domain(const Mesh_state& st, const std::vector<Index>& faces,
                                  const std::vector<Index>& domain_of, Index domain, Curvature_type type,
                                  const std::vector<double>& markers, const G2_growing_rules& rules,
                                  std::vector<Index>& cluster)
{
  const Face_graph_arrays& a = st.arrays;
  for(Index f : faces) cluster[f] = NO_FACE;
  const std::size_t m = markers.size() + 1; // curvature regions
  const std::size_t grown_regions = rules.grow_last_region ? m : m - 1;
  std::vector<std::size_t> region_of_cluster;
  std::vector<Index> queue;
  Index next_id = 0;
  auto in_domain = [&](Index g) { return g != NO_FACE && domain_of[g] == domain; };
  // No growth, snapping or merging across a sharp edge, even one that ends inside the domain.
  auto neighbor_across = [&](std::size_t c) { return st.barrier_corner[c] ? NO_FACE : a.corner_neighbor[c]; };

  // Step (1.4): each curvature region in turn, from left to right.
  for(std::size_t k = 0; k < grown_regions; ++k)
    for(Index seed : faces)                                                     // (1.4.1.3)
    {
      if(cluster[seed] != NO_FACE || !face_in_region(st, seed, type, markers, k)) continue; // (1.4.1.1)
      const Index id = next_id++;
      region_of_cluster.push_back(k);
      cluster[seed] = id;
      queue.assign(1, seed);
      for(std::size_t head = 0; head < queue.size(); ++head)                     // (1.4.1.2)
      {
        const Index f = queue[head];
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        {
          const Index g = neighbor_across(c);
          if(!in_domain(g) || cluster[g] != NO_FACE) continue;
          if(!may_cross(st, f, c, g, type, markers, k)) continue;
          cluster[g] = id;
          queue.push_back(g);
        }
      }
    }

  // Beyond the paper: leftover faces next to grown regions snap to the best-matching one.
  if(rules.snapping_layers > 0 && next_id > 0)
  {
    std::vector<std::vector<double>> values(next_id);
    for(Index f : faces)
      if(cluster[f] != NO_FACE)
      {
        const double v = face_value(st, f, type);
        if(std::isfinite(v)) values[cluster[f]].push_back(v);
      }
    std::vector<double> median(next_id, 0.);
    for(Index i = 0; i < next_id; ++i)
      if(!values[i].empty())
      {
        auto mid = values[i].begin() + values[i].size() / 2;
        std::nth_element(values[i].begin(), mid, values[i].end());
        median[i] = *mid;
      }
    std::vector<std::pair<Index, Index>> moves;
    for(int layer = 0; layer < rules.snapping_layers; ++layer)
    {
      moves.clear();
      for(Index f : faces)
      {
        if(cluster[f] != NO_FACE) continue;
        const double v = face_value(st, f, type);
        Index best = NO_FACE;
        double best_gap = std::numeric_limits<double>::infinity();
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        {
          const Index g = neighbor_across(c);
          if(!in_domain(g) || cluster[g] == NO_FACE) continue;
          const double gap = std::isfinite(v) ? std::abs(v - median[cluster[g]]) : 0.;
          if(gap < best_gap || (gap == best_gap && cluster[g] < best)) { best_gap = gap; best = cluster[g]; }
        }
        if(best != NO_FACE) moves.emplace_back(f, best);
      }
      if(moves.empty()) break;
      for(const auto& mv : moves) cluster[mv.first] = mv.second;
    }
  }

  // Step (1.5): the remaining faces, grouped by connectivity.
  for(Index seed : faces)
  {
    if(cluster[seed] != NO_FACE) continue;
    const Index id = next_id++;
    cluster[seed] = id;
    queue.assign(1, seed);
    for(std::size_t head = 0; head < queue.size(); ++head)
      for(std::size_t c = a.face_start[queue[head]]; c < a.face_start[queue[head] + 1]; ++c)
      {
        const Index g = neighbor_across(c);
        if(!in_domain(g) || cluster[g] != NO_FACE) continue;
        cluster[g] = id;
        queue.push_back(g);
      }
  }

  // Paper 2.2.2 (3): clusters with a small population are merged into the neighbour with the
  // longest shared border, smallest first.
  std::vector<std::vector<Index>> members(next_id);
  for(Index f : faces) members[cluster[f]].push_back(f);
  const std::size_t minimum =
    (std::max)(rules.minimum_cluster_size, std::size_t(std::ceil(rules.minimum_cluster_ratio * double(faces.size()))));
  for(bool merged = true; merged;)
  {
    merged = false;
    std::vector<Index> order;
    for(Index i = 0; i < next_id; ++i)
      if(!members[i].empty() && members[i].size() < minimum) order.push_back(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](Index x, Index y) { return members[x].size() < members[y].size(); });
    for(Index i : order)
    {
      if(members[i].empty() || members[i].size() >= minimum) continue;
      std::map<Index, double> border;
      for(Index f : members[i])
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        {
          const Index g = neighbor_across(c);
          if(!in_domain(g) || cluster[g] == i) continue;
          const Vec3 e = sub(a.point(a.corner_vertex[next_corner(a, f, c)]), a.point(a.corner_vertex[c]));
          border[cluster[g]] += norm(e);
        }
      if(border.empty()) continue; // an isolated cluster stays
      Index target = border.begin()->first;
      for(const auto& b : border)
        if(b.second > border[target]) target = b.first;
      for(Index f : members[i]) cluster[f] = target;
      members[target].insert(members[target].end(), members[i].begin(), members[i].end());
      members[i].clear();
      merged = true;
    }
  }

  // Ids in the order of each cluster's smallest face.
  std::vector<Index> renumber(next_id, NO_FACE);
  Index r = 0;
  for(Index f : faces)
  {
    if(renumber[cluster[f]] == NO_FACE) renumber[cluster[f]] = r++;
    cluster[f] = renumber[cluster[f]];
  }
  return r;
}

// Nodal values of the records used by a domain's faces (each record once).
inline std::vector<double> domain_values(const Mesh_state& st, const std::vector<Index>& faces, Curvature_type type,
                                         std::vector<char>& seen)
{
  std::vector<double> values;
  std::vector<std::uint32_t> used;
  for(Index f : faces)
    for(std::size_t c = st.arrays.face_start[f]; c < st.arrays.face_start[f + 1]; ++c)
    {
      const std::uint32_t r = st.corner_record[c];
      if(seen[r]) continue;
      seen[r] = 1;
      used.push_back(r);
      const Curvature_record& rec = st.curvatures.m_records[r];
      values.push_back(rec.valid ? rec.value(type) : std::numeric_limits<double>::quiet_NaN());
    }
  for(std::uint32_t r : used) seen[r] = 0;
  return values;
}

} // namespace internal
/// \endcond

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_G2_PARTITION_H
