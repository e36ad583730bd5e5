// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Paper section 2.2.3, Algorithm 2.2: surface partitioning by G2 discontinuity. Inside one
// domain (a G1 patch, or what remains of it beside its planar regions), the curvature
// markers split the curvature axis into regions; faces are grown breadth-first while the
// directional nodal curvature stays in the current region (step 1.4); the remaining faces
// are grouped by connectivity (step 1.5), and small clusters are merged into a neighbour
// (2.2.2 (3)): g2_grow_domain(). Below it, what every G2 mode shares: the patches of the
// stage (Patch_set), a split and its preview, the domains, a patch's histogram.
// The automatic mode's policy, built on this, is g2_automatic.h.

#ifndef CGAL_SURFACE_PARTITIONING_G2_REGION_GROWING_H
#define CGAL_SURFACE_PARTITIONING_G2_REGION_GROWING_H

#include <CGAL/Surface_partitioning/curvature_histogram.h>
#include <CGAL/Surface_partitioning/g2_settings.h>
#include <CGAL/Surface_partitioning/vertex_curvatures.h>
#include <CGAL/Surface_partitioning/internal/mesh_state.h>
#include <CGAL/Surface_partitioning/internal/region_growing.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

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
  if(type != Curvature_type::K12) // the only type that depends on the direction: the others skip the points
    return curvature_region(markers, r.value(type)) == region;
  const Vec3 dir = sub(st.arrays.point(st.arrays.corner_vertex[other]), st.arrays.point(st.arrays.corner_vertex[c]));
  return curvature_region(markers, r.directional_value(type, dir)) == region;
}

// corner_in_region() for one growth: the types other than k12 do not depend on the direction,
// so each record's region is computed once per call, and the tests compare bytes (the
// preview of a 200k-face patch: 15 ms before, 13 ms after, same machine and session).
// When, moreover, faces across an edge share their records at its ends
// (Mesh_state::records_shared_across_edges), growth into a face g across an edge is allowed
// exactly when all of g's corners lie in the region: one byte per face decides (by_face()).
class Corner_regions
{
public:
  static constexpr std::uint8_t INVALID = 255;
  Corner_regions(const Mesh_state& st, const std::vector<Index>& faces, Curvature_type type,
                 const std::vector<double>& markers, std::vector<std::uint8_t>& region_of_record,
                 std::vector<std::uint8_t>* region_of_face = nullptr)
    : m_st(st), m_type(type), m_markers(markers), m_region_of_record(region_of_record),
      m_region_of_face(region_of_face),
      m_cached(type != Curvature_type::K12 && markers.size() + 1 < INVALID),
      m_by_face(m_cached && region_of_face != nullptr && st.records_shared_across_edges)
  {
    if(!m_cached) return;
    m_region_of_record.resize(st.curvatures.m_records.size());
    if(m_by_face) m_region_of_face->resize(st.arrays.number_of_faces);
    for(Index f : faces)
    {
      std::uint8_t face_region = 0;
      for(std::size_t c = st.arrays.face_start[f]; c < st.arrays.face_start[f + 1]; ++c)
      {
        const std::uint32_t r = st.corner_record[c];
        const Curvature_record& rec = st.curvatures.m_records[r];
        const std::uint8_t region = rec.valid ? std::uint8_t(curvature_region(markers, rec.value(type))) : INVALID;
        m_region_of_record[r] = region;
        face_region = c == st.arrays.face_start[f] || face_region == region ? region : INVALID;
      }
      if(m_by_face) (*m_region_of_face)[f] = face_region;
    }
  }
  bool operator()(std::size_t c, std::size_t other, std::size_t region) const
  {
    if(m_cached) return m_region_of_record[m_st.corner_record[c]] == region;
    return corner_in_region(m_st, c, other, m_type, m_markers, region);
  }
  bool by_face() const { return m_by_face; }
  // the region of all of f's corners, or INVALID; only when by_face()
  std::uint8_t face_region(Index f) const { return (*m_region_of_face)[f]; }

private:
  const Mesh_state& m_st;
  Curvature_type m_type;
  const std::vector<double>& m_markers;
  std::vector<std::uint8_t>& m_region_of_record;
  std::vector<std::uint8_t>* m_region_of_face;
  bool m_cached;
  bool m_by_face;
};

// Step (1.4.1.1): every vertex of the face, along both of its edges in the face, is in the region.
template <typename CornerInRegion>
bool face_in_region(const Mesh_state& st, Index f, Curvature_type type, const CornerInRegion& in_region, std::size_t region)
{
  const Face_graph_arrays& a = st.arrays;
  for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
  {
    if(!in_region(c, next_corner(a, f, c), region)) return false;
    if(type == Curvature_type::K12 && !in_region(c, previous_corner(a, f, c), region)) return false;
  }
  return true;
}

// Step (1.4.1.2): growth from f across its edge at corner c into g continues when the
// directional value at both edge ends (along the edge) and at g's other nodes (along g's
// edges) lies in the region.
template <typename CornerInRegion>
bool may_cross(const Mesh_state& st, Index f, std::size_t c, Index g, const CornerInRegion& in_region, std::size_t region)
{
  const Face_graph_arrays& a = st.arrays;
  const std::size_t c2 = next_corner(a, f, c);
  if(!in_region(c, c2, region) || !in_region(c2, c, region)) return false;
  const Index u = a.corner_vertex[c], w = a.corner_vertex[c2];
  for(std::size_t d = a.face_start[g]; d < a.face_start[g + 1]; ++d)
  {
    const Index x = a.corner_vertex[d];
    if(x == u || x == w) continue;
    if(!in_region(d, next_corner(a, g, d), region)) return false;
  }
  return true;
}

// The faces of one G2 domain and the edges growth may cross: none across a sharp edge, even
// one that ends inside the domain.
struct Domain_view
{
  const Mesh_state& st;
  const std::vector<Index>& faces; // increasing
  const std::vector<Index>& domain_of;
  Index domain;

  bool contains(Index g) const { return g != NO_FACE && domain_of[g] == domain; }
  // the face across the edge at corner c inside the domain, or NO_FACE
  Index neighbor_across(std::size_t c) const
  {
    const Index g = st.barrier_corner[c] ? NO_FACE : st.arrays.corner_neighbor[c];
    return contains(g) ? g : NO_FACE;
  }
};

// Beyond the paper: up to `layers` layers of leftover faces next to grown clusters snap to the
// one whose median value they match best (nodes on a G2 boundary get in-between values).
inline void snap_leftover_faces(const Domain_view& d, Curvature_type type, int layers, Index number_of_clusters,
                                std::vector<Index>& cluster)
{
  const Face_graph_arrays& a = d.st.arrays;
  std::vector<std::vector<double>> values(number_of_clusters);
  for(Index f : d.faces)
    if(cluster[f] != NO_FACE)
    {
      const double v = face_value(d.st, f, type);
      if(std::isfinite(v)) values[cluster[f]].push_back(v);
    }
  std::vector<double> median(number_of_clusters, 0.);
  for(Index i = 0; i < number_of_clusters; ++i)
    if(!values[i].empty())
    {
      auto mid = values[i].begin() + values[i].size() / 2;
      std::nth_element(values[i].begin(), mid, values[i].end());
      median[i] = *mid;
    }
  std::vector<std::pair<Index, Index>> moves;
  for(int layer = 0; layer < layers; ++layer)
  {
    moves.clear();
    for(Index f : d.faces)
    {
      if(cluster[f] != NO_FACE) continue;
      const double v = face_value(d.st, f, type);
      Index best = NO_FACE;
      double best_gap = std::numeric_limits<double>::infinity();
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
      {
        const Index g = d.neighbor_across(c);
        if(g == NO_FACE || cluster[g] == NO_FACE) continue;
        const double gap = std::isfinite(v) ? std::abs(v - median[cluster[g]]) : 0.;
        if(gap < best_gap || (gap == best_gap && cluster[g] < best)) { best_gap = gap; best = cluster[g]; }
      }
      if(best != NO_FACE) moves.emplace_back(f, best);
    }
    if(moves.empty()) break;
    for(const auto& mv : moves) cluster[mv.first] = mv.second;
  }
}

// Paper 2.2.2 (3): clusters below `minimum` faces merge into the neighbour with the longest
// shared border, smallest first. A cluster without neighbours stays.
inline void merge_small_clusters(const Domain_view& d, std::size_t minimum, Index number_of_clusters,
                                 std::vector<Index>& cluster)
{
  const Face_graph_arrays& a = d.st.arrays;
  std::vector<std::vector<Index>> members(number_of_clusters);
  for(Index f : d.faces) members[cluster[f]].push_back(f);
  for(bool merged = true; merged;)
  {
    merged = false;
    std::vector<Index> order;
    for(Index i = 0; i < number_of_clusters; ++i)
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
          const Index g = d.neighbor_across(c);
          if(g == NO_FACE || cluster[g] == i) continue;
          const Vec3 e = sub(a.point(a.corner_vertex[next_corner(a, f, c)]), a.point(a.corner_vertex[c]));
          border[cluster[g]] += norm(e);
        }
      if(border.empty()) continue;
      Index target = border.begin()->first;
      for(const auto& b : border)
        if(b.second > border[target]) target = b.first;
      for(Index f : members[i]) cluster[f] = target;
      members[target].insert(members[target].end(), members[i].begin(), members[i].end());
      members[i].clear();
      merged = true;
    }
  }
}

// Cluster ids in the order of each cluster's smallest face; returns their number.
inline std::size_t renumber_clusters(const std::vector<Index>& faces, Index number_of_clusters,
                                     std::vector<Index>& cluster)
{
  std::vector<Index> renumber(number_of_clusters, NO_FACE);
  Index r = 0;
  for(Index f : faces)
  {
    if(renumber[cluster[f]] == NO_FACE) renumber[cluster[f]] = r++;
    cluster[f] = renumber[cluster[f]];
  }
  return r;
}

// Algorithm 2.2 on one domain (faces with domain_of[f] == domain): writes cluster ids 0..r-1
// (in the order of their smallest face) to cluster[f] for the domain's faces, and returns r.
// `faces` lists the domain's faces in increasing order.
// `region_of_record` is scratch for Corner_regions.
inline std::size_t g2_grow_domain(const Mesh_state& st, const std::vector<Index>& faces,
                                  const std::vector<Index>& domain_of, Index domain, Curvature_type type,
                                  const std::vector<double>& markers, const G2_growing_rules& rules,
                                  std::vector<Index>& cluster, std::vector<std::uint8_t>& region_of_record,
                                  std::vector<std::uint8_t>& region_of_face)
{
  const Face_graph_arrays& a = st.arrays;
  const Domain_view d{st, faces, domain_of, domain};
  const Corner_regions in_region(st, faces, type, markers, region_of_record, &region_of_face);
  for(Index f : faces) cluster[f] = NO_FACE;
  const std::size_t m = markers.size() + 1; // curvature regions
  const std::size_t grown_regions = rules.grow_last_region ? m : m - 1;
  std::vector<Index> queue;
  Index next_id = 0;

  // Step (1.4): each curvature region in turn, from left to right.
  for(std::size_t k = 0; k < grown_regions; ++k)
    for(Index seed : faces)                                                     // (1.4.1.3)
    {
      if(cluster[seed] != NO_FACE) continue;
      if(in_region.by_face()) // the same tests, one byte per face (Corner_regions)
      {
        if(in_region.face_region(seed) != k) continue;
        grow_faces(a, cluster, seed, next_id++, [&](Index, std::size_t c, Index g) {
          return !st.barrier_corner[c] && d.contains(g) && in_region.face_region(g) == k;
        }, queue);
        continue;
      }
      if(!face_in_region(st, seed, type, in_region, k)) continue;                            // (1.4.1.1)
      grow_faces(a, cluster, seed, next_id++, [&](Index f, std::size_t c, Index g) {        // (1.4.1.2)
        return !st.barrier_corner[c] && d.contains(g) && may_cross(st, f, c, g, in_region, k);
      }, queue);
    }

  if(rules.snapping_layers > 0 && next_id > 0) snap_leftover_faces(d, type, rules.snapping_layers, next_id, cluster);

  // Step (1.5): the remaining faces, grouped by connectivity.
  for(Index seed : faces)
    if(cluster[seed] == NO_FACE)
      grow_faces(a, cluster, seed, next_id++, [&](Index, std::size_t c, Index g) {
        return !st.barrier_corner[c] && d.contains(g); // the barrier first: across it lies another domain
      }, queue);

  const std::size_t minimum =
    (std::max)(rules.minimum_cluster_size, std::size_t(std::ceil(rules.minimum_cluster_ratio * double(faces.size()))));
  merge_small_clusters(d, minimum, next_id, cluster);
  return renumber_clusters(faces, next_id, cluster);
}

// Nodal values of the records used by a domain's faces (each record once), into `values`;
// `used` is scratch. Reused buffers keep their memory: on the 4M-face torus, each trial of the
// automatic mode allocated 32 MB afresh here, and faulted it in.
inline void domain_values(const Mesh_state& st, const std::vector<Index>& faces, Curvature_type type,
                          std::vector<char>& seen, std::vector<std::uint32_t>& used, std::vector<double>& values)
{
  values.clear();
  used.clear();
  values.reserve(faces.size()); // more than the records of a triangle mesh, about those of a quad mesh
  used.reserve(faces.size());   // (reserved, not grown: growth faulted in each size it passed)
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
}

inline std::vector<double> domain_values(const Mesh_state& st, const std::vector<Index>& faces, Curvature_type type,
                                         std::vector<char>& seen)
{
  std::vector<double> values;
  std::vector<std::uint32_t> used;
  domain_values(st, faces, type, seen, used, values);
  return values;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief a tentative G2 split of one patch, as returned by `Hybrid_partitioner::preview()`.
 */
struct G2_preview
{
  std::size_t patch = 0;                      ///< the patch that was split
  Curvature_type type = Curvature_type::MEAN; ///< the curvature type of the markers
  std::vector<double> markers;                ///< the markers used
  std::vector<std::size_t> faces;             ///< the faces of the patch (face indices, increasing)
  std::vector<std::size_t> sub_patch;         ///< the sub-patch of each of `faces`, from 0
  std::size_t number_of_sub_patches = 0;      ///< number of sub-patches
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// A split written into a list of patches: the first piece keeps p.patch, the others are
// appended; each face gets the label id(its patch's index).
template <typename IdOfPatch>
void apply_split(const G2_preview& p, std::vector<std::vector<Index>>& faces,
                 std::vector<std::pair<Curvature_type, std::vector<double>>>& markers, std::vector<Index>& labels,
                 const IdOfPatch& id)
{
  const std::size_t base = faces.size();
  const std::size_t n = base + (p.number_of_sub_patches > 0 ? p.number_of_sub_patches - 1 : 0);
  faces.resize(n);
  faces[p.patch].clear();
  for(std::size_t i = 0; i < p.faces.size(); ++i)
  {
    const std::size_t local = p.sub_patch[i] == 0 ? p.patch : base + p.sub_patch[i] - 1;
    labels[p.faces[i]] = id(local);
    faces[local].push_back(Index(p.faces[i]));
  }
  markers.resize(n, {p.type, p.markers});
  markers[p.patch] = {p.type, p.markers};
}

// The current patches: the patch of each face, the faces of each patch (increasing), and the
// curvature type and markers that made each patch.
struct Patch_set
{
  std::vector<Index> labels;
  std::vector<std::vector<Index>> faces;
  std::vector<std::pair<Curvature_type, std::vector<double>>> markers;
  // corners (both sides, sorted) of creases inside G1 patches that the automatic mode found
  // to be none (absorb_patches_without_a_surface); split_at_creases does not split there
  std::vector<std::size_t> creases_crossed;

  std::size_t size() const { return faces.size(); }

  void rebuild_faces(std::size_t number_of_patches)
  {
    std::vector<Index> sizes(number_of_patches, 0);
    for(Index label : labels) ++sizes[label];
    faces.assign(number_of_patches, {});
    for(std::size_t p = 0; p < number_of_patches; ++p) faces[p].reserve(sizes[p]); // exact: no growth slack
    for(Index f = 0; f < labels.size(); ++f) faces[labels[f]].push_back(f);
  }

  // Sub-patch 0 keeps the patch id, the others get new ids at the end.
  void apply(const G2_preview& p)
  {
    apply_split(p, faces, markers, labels, [](std::size_t i) { return Index(i); });
  }

  // Ids in the order of each patch's smallest face.
  void renumber()
  {
    std::vector<Index> map(size(), NO_FACE);
    std::vector<std::pair<Curvature_type, std::vector<double>>> renumbered(size());
    Index n = 0;
    for(Index& l : labels)
    {
      if(map[l] == NO_FACE) { map[l] = n; renumbered[n] = markers[l]; ++n; }
      l = map[l];
    }
    renumbered.resize(n);
    markers.swap(renumbered);
    rebuild_faces(n);
  }
};

// Scratch arrays of the G2 stage, sized once per mesh; each use touches only a patch's entries.
struct G2_scratch
{
  std::vector<Index> cluster; // per face
  std::vector<char> seen;     // per curvature record
  std::vector<char> node_seen; // per vertex
  std::vector<std::uint8_t> region_of_record; // per curvature record, for Corner_regions
  std::vector<std::uint8_t> region_of_face;   // per face, for Corner_regions
  // Buffers of the automatic mode's trials, as large as a patch, and kept between them: on the
  // 4M-face torus, each trial allocated and faulted in its arrays of 16-32 MB afresh. Two
  // buffers of values (nodal or per face), a patch's records, its faces by piece of a split.
  std::vector<double> values, other_values;
  std::vector<std::uint32_t> used_records;
  std::vector<Index> faces_by_piece;
  std::vector<std::size_t> piece_start;
  void resize(const Mesh_state& st)
  {
    cluster.assign(st.arrays.number_of_faces, NO_FACE);
    seen.assign(st.curvatures.m_records.size(), 0);
    node_seen.assign(st.arrays.number_of_vertices, 0);
  }
};

// The G2 domains (Algorithm 1, step 2): the planar regions (ids 0..number_of_planar-1, kept
// whole) and the connected components of the rest of each G1 patch.
inline void build_g2_domains(const Mesh_state& st, const std::vector<Index>& planar_region, std::size_t number_of_planar,
                             Patch_set& patches)
{
  const Face_graph_arrays& a = st.arrays;
  patches.labels = planar_region;
  Index next = static_cast<Index>(number_of_planar);
  for(Index seed = 0; seed < a.number_of_faces; ++seed)
  {
    if(patches.labels[seed] != NO_FACE) continue;
    const Index id = next++;
    grow_faces(a, patches.labels, seed, id, [&](Index, std::size_t, Index g) { return st.g1[g] == st.g1[seed]; });
  }
  patches.markers.assign(next, {Curvature_type::MEAN, {}});
  patches.creases_crossed.clear();
  patches.rebuild_faces(next);
}

// The histogram of a patch's nodal values (domain_values()) with its markers.
inline Curvature_histogram patch_histogram(const std::vector<double>& values, Curvature_type type, const G2_settings& s,
                                           double peak_separation)
{
  Curvature_histogram h = compute_curvature_histogram(values, type, s.number_of_bins, s.histogram_outlier_fraction);
  Marker_settings m = s.markers;
  m.minimum_peak_separation = peak_separation;
  detect_curvature_markers(h, m);
  return h;
}

inline Curvature_histogram patch_histogram(const Mesh_state& st, const std::vector<Index>& faces, Curvature_type type,
                                           const G2_settings& s, double peak_separation, G2_scratch& scratch)
{
  return patch_histogram(domain_values(st, faces, type, scratch.seen), type, s, peak_separation);
}

// The pieces of a split as the automatic mode's guards read them, without a copy: the patch's
// faces, and the piece of each face f in piece_of[f] (a G2_preview holds both as 64-bit copies:
// 64 MB for the 4M-face torus, for each trial).
struct Split_pieces
{
  const std::vector<Index>& faces;
  const std::vector<Index>& piece_of;
  std::size_t number_of_pieces;
};

inline G2_preview preview_of(const Split_pieces& split, Index id, Curvature_type type, const std::vector<double>& markers)
{
  G2_preview p;
  p.patch = id;
  p.type = type;
  p.markers = markers;
  p.number_of_sub_patches = split.number_of_pieces;
  p.faces.assign(split.faces.begin(), split.faces.end());
  p.sub_patch.reserve(split.faces.size());
  for(Index f : split.faces) p.sub_patch.push_back(split.piece_of[f]);
  return p;
}

// The split of the patch `faces` (labelled `id` in `labels`) by the markers; p.patch is `id`.
inline G2_preview preview_split(const Mesh_state& st, const std::vector<Index>& faces, const std::vector<Index>& labels,
                                Index id, Curvature_type type, const std::vector<double>& markers,
                                const G2_growing_rules& rules, G2_scratch& scratch)
{
  const std::size_t pieces = g2_grow_domain(st, faces, labels, id, type, markers, rules, scratch.cluster,
                                            scratch.region_of_record, scratch.region_of_face);
  return preview_of(Split_pieces{faces, scratch.cluster, pieces}, id, type, markers);
}

inline G2_preview preview_split(const Mesh_state& st, const Patch_set& patches, std::size_t patch, Curvature_type type,
                                const std::vector<double>& markers, const G2_growing_rules& rules, G2_scratch& scratch)
{
  return preview_split(st, patches.faces[patch], patches.labels, static_cast<Index>(patch), type, markers, rules, scratch);
}


// The user's markers for domain d (a domain lies in one G1 patch), or s.user_markers.end().
inline std::map<std::size_t, std::vector<double>>::const_iterator user_markers_of_domain(const Mesh_state& st,
                                                                                         const G2_settings& s,
                                                                                         const Patch_set& patches,
                                                                                         std::size_t d)
{
  return s.user_markers.find(st.g1[patches.faces[d].front()]);
}

// Interactive refinement, in every mode: domain d split once by the user's markers.
inline void split_by_user_markers(const Mesh_state& st, const G2_settings& s, Patch_set& patches, std::size_t d,
                                  const std::vector<double>& markers, G2_scratch& scratch)
{
  patches.apply(preview_split(st, patches, d, s.type, markers, s.rules, scratch));
}

} // namespace internal
/// \endcond

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_G2_REGION_GROWING_H
