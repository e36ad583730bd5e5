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
#include <CGAL/Surface_partitioning/vertex_curvatures.h>
#include <CGAL/Surface_partitioning/internal/mesh_state.h>
#include <CGAL/Surface_partitioning/internal/primitive_fit.h>
#include <CGAL/Surface_partitioning/internal/region_growing.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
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
  /// layers, clusters below 20 faces merged. No share of the patch: a 1 % share merged away
  /// every small fillet of a large patch (measured on ../shared/data/random, see the manual)
  static G2_growing_rules automatic()
  {
    G2_growing_rules r;
    r.grow_last_region = true;
    r.snapping_layers = 2;
    r.minimum_cluster_size = 20;
    r.minimum_cluster_ratio = 0.;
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
 * \brief the G2 stage of `g2_partition()` and `hybrid_partition()`.
 */
enum class G2_mode
{
  OFF,       ///< G1 (and planar regions) only
  SINGLE,    ///< the paper's single pass: one curvature type, 5% thresholds, Algorithm 2.2 as written
  AUTOMATIC  ///< our default: the recursion with guards and snapping, then the merge of neighbours on one primitive and the growth of primitives into misfits (manual, "Automatic mode")
};

/// the name used by the command-line tool and the reports: off, single, auto.
inline const char* g2_mode_name(G2_mode m)
{
  switch(m)
  {
    case G2_mode::OFF: return "off";
    case G2_mode::SINGLE: return "single";
    case G2_mode::AUTOMATIC: return "auto";
  }
  return "unknown";
}

/// parses a name of `g2_mode_name()`; returns false if unknown.
inline bool parse_g2_mode(const std::string& s, G2_mode& m)
{
  if(s == "off") m = G2_mode::OFF;
  else if(s == "single") m = G2_mode::SINGLE;
  else if(s == "auto") m = G2_mode::AUTOMATIC;
  else return false;
  return true;
}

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

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the settings of the G2 stage, read from the named parameters of `g2_partition()`.
 */
struct G2_settings
{
  G2_mode mode = G2_mode::AUTOMATIC;          ///< G2 mode
  Curvature_type type = Curvature_type::MEAN; ///< single pass: the curvature type
  std::size_t number_of_bins = 50;            ///< histogram bins
  /// the share of values left out at each end of a histogram's range (they fall in the end
  /// bins; see `compute_curvature_histogram()`); 0, the paper's [min, max], in both modes:
  /// 0.2-1 % scored lower on the tuning half of `../shared/data/random` (manual, "Automatic mode")
  double histogram_outlier_fraction = 0.;
  Marker_settings markers;                    ///< single pass: the paper's 5%; automatic: 1%
  G2_growing_rules rules;                     ///< single pass: paper(); automatic: automatic()
  /// the automatic mode tries these types in turn on every patch (the first that splits wins)
  std::vector<Curvature_type> automatic_types{Curvature_type::MEAN, Curvature_type::GAUSSIAN,
                                              Curvature_type::MAXIMUM_PRINCIPAL, Curvature_type::MINIMUM_PRINCIPAL};
  double peak_separation_factor = 0.3; ///< automatic: delta = factor * 98% quantile of |value| over the mesh
  /// automatic: no split of a patch whose 2-98 % spread of values is below this angle (degrees)
  /// over its bounding-box diagonal (squared for K): a patch that bends less is one surface
  double flatness_angle = 5.;
  std::size_t maximum_depth = 8; ///< automatic: recursion depth
  /// automatic: a split is kept only if the pieces' medians explain at least this share of
  /// the curvature spread, against the pieces' median absolute deviations (a jump, not a ramp)
  double minimum_separability = 0.85;
  /// automatic: a split below `minimum_separability` is kept all the same when its pieces lie
  /// on primitives (plane, sphere, cylinder): the mean RMS residual of the pieces' best fits,
  /// over their diagonals, is at most this...
  double maximum_primitive_residual = 0.01;
  /// ...and this many times below the residual of the whole patch (a box of planes whose
  /// fillets are one or two elements wide: their nodes take in-between values, the pieces
  /// mix curvatures, yet each piece is nearly one plane and the whole is not)
  double minimum_primitive_gain = 5.;
  /// automatic: neighbours in one G1 patch whose union lies on one primitive (plane, sphere,
  /// cylinder, cone, torus) are merged
  bool merge_on_one_primitive = true;
  /// automatic: ...that is, when the RMS distance of the nodes of each of the two to the best
  /// primitive of the union is at most this many mean edge lengths. Pairs of neighbours on
  /// one B-rep surface and on two, on the even seeds of `../shared/data/random`: 65 % of the
  /// 204 pairs on one surface are below 0.05, 4 of the 1058 pairs on two (manual, "Automatic mode")
  double maximum_merge_residual = 0.05;
  /// automatic: the fits of the merge, of the growth and of guard 3 use at most this many
  /// faces of each patch, evenly spread
  std::size_t primitive_sample_faces = 2000;
  /// automatic, after the merge (so only with `merge_on_one_primitive`): a patch on one
  /// primitive takes from a neighbour on none the faces on its primitive, when what is left
  /// of the neighbour lies on primitives piece by piece; the merge then runs again
  bool grow_primitives = true;
  /// automatic: ...faces whose nodes are within this many mean edge lengths of the primitive
  double primitive_growth_tolerance = 0.1;
  /// automatic: ...and whose nodes' normals are within this angle (degrees) of the primitive's
  double primitive_growth_angle = 10.;
  std::map<std::size_t, std::vector<double>> user_markers; ///< G1 patch -> markers (single pass with them)
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <typename NamedParameters>
G2_settings g2_settings_from(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  G2_settings s;
  s.mode = choose_parameter(get_parameter(np, internal_np::g2_mode), s.mode);
  s.type = choose_parameter(get_parameter(np, internal_np::curvature_type), s.type);
  s.number_of_bins = choose_parameter(get_parameter(np, internal_np::number_of_bins), s.number_of_bins);
  if(s.number_of_bins < 3 || s.number_of_bins > 100000)
    throw Invalid_input("number_of_bins must be in [3, 100000]");
  s.flatness_angle = checked_angle(choose_parameter(get_parameter(np, internal_np::planar_angle_threshold), s.flatness_angle),
                                   "planar_angle_threshold");
  s.markers = marker_settings_from(np);
  if(s.mode == G2_mode::AUTOMATIC)
  {
    s.rules = G2_growing_rules::automatic();
    if(is_default_parameter<NamedParameters, internal_np::peak_concavity_ratio_t>::value) s.markers.peak_concavity_ratio = 0.01;
    if(is_default_parameter<NamedParameters, internal_np::peak_population_ratio_t>::value) s.markers.peak_population_ratio = 0.01;
    // With an explicit curvature type, the automatic mode uses that type only.
    if(!is_default_parameter<NamedParameters, internal_np::curvature_type_t>::value) s.automatic_types = {s.type};
  }
  s.rules.minimum_cluster_ratio =
    choose_parameter(get_parameter(np, internal_np::minimum_cluster_ratio), s.rules.minimum_cluster_ratio);
  s.rules.minimum_cluster_size =
    choose_parameter(get_parameter(np, internal_np::minimum_cluster_size), s.rules.minimum_cluster_size);
  if(!(s.rules.minimum_cluster_ratio >= 0. && s.rules.minimum_cluster_ratio <= 1.))
    throw Invalid_input("minimum_cluster_ratio must be in [0, 1]");
  s.user_markers = choose_parameter(get_parameter(np, internal_np::user_markers), s.user_markers);
  for(const auto& um : s.user_markers) check_markers(um.second);
  return s;
}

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

// Peak separation of the automatic mode, per type: a fixed fraction of the 98 % quantile of
// |value| over the whole mesh, fixed for the whole recursion (0 for the types not tried).
inline std::array<double, 5> automatic_peak_separations(const Mesh_state& st, const G2_settings& s)
{
  std::array<double, 5> separation{{0., 0., 0., 0., 0.}};
  if(s.mode != G2_mode::AUTOMATIC) return separation;
  // one type per task: each is a pass and a selection over every record
  for_each_task_with_scratch<CGAL::Parallel_if_available_tag, std::vector<double>>(
    s.automatic_types.size(), [&](std::size_t i, std::vector<double>& v) {
      const Curvature_type t = s.automatic_types[i];
      v.clear();
      v.reserve(st.curvatures.m_records.size());
      for(const Curvature_record& r : st.curvatures.m_records)
        if(r.valid) v.push_back(std::abs(r.value(t)));
      separation[std::size_t(t)] = s.peak_separation_factor * quantile_in_place(v, 0.98);
    });
  return separation;
}

// A split's faces piece by piece, each piece's in the order of the patch's faces: piece k's
// are faces[start[k]] to faces[start[k + 1] - 1]. Views of the scratch that holds them, built
// once for both tests of guard 3.
struct Faces_by_piece
{
  const std::vector<Index>& faces;
  const std::vector<std::size_t>& start;
  std::size_t number_of_pieces() const { return start.size() - 1; }
};

inline Faces_by_piece group_faces_by_piece(const Split_pieces& split, G2_scratch& scratch)
{
  std::vector<std::size_t>& start = scratch.piece_start;
  start.assign(split.number_of_pieces + 1, 0);
  for(Index f : split.faces) ++start[split.piece_of[f] + 1];
  for(std::size_t k = 0; k < split.number_of_pieces; ++k) start[k + 1] += start[k];
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  scratch.faces_by_piece.resize(split.faces.size());
  for(Index f : split.faces) scratch.faces_by_piece[next[split.piece_of[f]]++] = f;
  return Faces_by_piece{scratch.faces_by_piece, scratch.piece_start};
}

// Between-piece share of the spread of the face values, robustly: the pieces' medians
// against their median absolute deviations (scaled to standard deviations), so that the
// in-between values the fits give next to a G2 boundary do not count as spread. Near 1 when
// the pieces have distinct, nearly constant curvatures; 0.65 for a uniform ramp cut in two.
// A quantile is the value of a rank, whatever the order of the values: the finite face values
// are taken piece by piece, and all of them (for the centre) are a copy.
inline double split_separability(const Mesh_state& st, const Faces_by_piece& pieces, Curvature_type type,
                                 G2_scratch& scratch)
{
  const std::size_t n = pieces.number_of_pieces();
  std::vector<double>& by_piece = scratch.values;
  std::vector<double>& all = scratch.other_values;
  std::vector<std::size_t> piece_end(n, 0);
  by_piece.clear();
  by_piece.reserve(pieces.faces.size());
  for(std::size_t k = 0; k < n; ++k)
  {
    for(std::size_t i = pieces.start[k]; i < pieces.start[k + 1]; ++i)
    {
      const double v = face_value(st, pieces.faces[i], type);
      if(std::isfinite(v)) by_piece.push_back(v);
    }
    piece_end[k] = by_piece.size();
  }
  if(by_piece.size() < 2) return 0.;
  all.assign(by_piece.begin(), by_piece.end());
  const double center = quantile_in_place(all, 0.5);
  double between = 0., within = 0.;
  for(std::size_t k = 0; k < n; ++k)
  {
    double* const b = by_piece.data() + (k == 0 ? 0 : piece_end[k - 1]);
    double* const e = by_piece.data() + piece_end[k];
    if(b == e) continue;
    const double median = quantile_in_place(b, e, 0.5);
    for(double* x = b; x != e; ++x) *x = std::abs(*x - median);
    const double deviation = 1.4826 * quantile_in_place(b, e, 0.5);
    const double size = double(e - b);
    between += size * (median - center) * (median - center);
    within += size * deviation * deviation;
  }
  return between + within > 0. ? between / (between + within) : 0.;
}

// Whether the pieces of a split lie on primitives much better than the whole patch does
// (issue 14 item 4; the manual, "Automatic mode", guard 3): the face-weighted mean of the
// pieces' relative residuals against that of the whole patch, whose faces are `whole`.
inline bool pieces_lie_on_primitives(const Mesh_state& st, const Faces_by_piece& pieces, const std::vector<Index>& whole,
                                     const G2_settings& s, G2_scratch& scratch)
{
  struct Faces_of_piece // what faces_primitive_residual() reads of a list of faces
  {
    const Index* first;
    std::size_t n;
    std::size_t size() const { return n; }
    Index operator[](std::size_t i) const { return first[i]; }
  };
  double mean = 0.;
  for(std::size_t k = 0; k < pieces.number_of_pieces(); ++k)
  {
    const std::size_t b = pieces.start[k], n = pieces.start[k + 1] - b;
    mean += double(n) * faces_primitive_residual(st.arrays, st.normals, Faces_of_piece{pieces.faces.data() + b, n},
                                                 scratch.node_seen, s.primitive_sample_faces);
  }
  mean /= double((std::max)(whole.size(), std::size_t(1)));
  if(mean > s.maximum_primitive_residual) return false;
  const double residual_of_whole =
    faces_primitive_residual(st.arrays, st.normals, whole, scratch.node_seen, s.primitive_sample_faces);
  return mean * s.minimum_primitive_gain <= residual_of_whole;
}

// One G2 domain's patches while the automatic mode splits it, apart from the others so that
// domains can be split in parallel. Patch 0 is the domain (global id `domain`); patch i > 0
// is labelled first_new_id + i - 1 in the shared labels until commit_domain_split() gives it
// its id in the order a sequential run would have (the merge that follows breaks ties by id).
struct Domain_split
{
  Index domain = 0;
  Index first_new_id = 0;
  std::vector<std::vector<Index>> faces;
  std::vector<std::pair<Curvature_type, std::vector<double>>> markers;
  bool has_histogram = false;
  Curvature_histogram first_histogram; // of the domain, when its first type passed guard 1

  Index id(std::size_t i) const { return i == 0 ? domain : Index(first_new_id + i - 1); }
  // Patch_set::apply() on these patches; p.patch is a local index here
  void apply(const G2_preview& p, std::vector<Index>& labels)
  {
    apply_split(p, faces, markers, labels, [this](std::size_t i) { return id(i); });
  }
};

// One patch of the automatic mode (beyond the paper, manual "Automatic mode"): the split by
// the first curvature type whose histogram has markers and whose split passes the guards.
// The patch is `faces`, labelled `id` in `labels`, which it only reads.
struct Automatic_choice
{
  bool split = false;
  G2_preview preview;          // the split, when `split`
  bool has_histogram = false;  // when asked for: the first histogram built (guard 1 passed)
  Curvature_histogram first_histogram;
};

// One curvature type's trial on a patch: NEXT_TYPE when a guard or the markers reject it, or
// STOP when the patch has too few values for any type.
struct Type_trial
{
  enum Outcome { NEXT_TYPE, STOP, SPLIT } outcome = NEXT_TYPE;
  bool has_histogram = false; // guard 1 passed
  Curvature_histogram histogram;
  G2_preview preview;         // when SPLIT
};

inline Type_trial try_curvature_type(const Mesh_state& st, const G2_settings& s, const std::array<double, 5>& peak_separation,
                                     const std::vector<Index>& labels, const std::vector<Index>& faces, Index id,
                                     Curvature_type t, double flat_curvature, G2_scratch& scratch)
{
  Type_trial out;
  { // the values, once for both guards
    std::vector<double>& nodal_values = scratch.values;
    domain_values(st, faces, t, scratch.seen, scratch.used_records, nodal_values);
    std::vector<double>& values = scratch.other_values;
    values.clear();
    values.reserve(nodal_values.size());
    for(double v : nodal_values)
      if(std::isfinite(v)) values.push_back(v);
    if(values.size() < 3) { out.outcome = Type_trial::STOP; return out; }
    // Guard 1, near-constant patches: the 2-98 % spread of the values.
    const double spread = quantile_in_place(values, 0.98) - quantile_in_place(values, 0.02);
    if(spread < (t == Curvature_type::GAUSSIAN ? flat_curvature * flat_curvature : flat_curvature)) return out;
    // Guard 2, comb-shaped histograms of swept surfaces: peaks closer than the separation merge.
    out.histogram = patch_histogram(nodal_values, t, s, peak_separation[std::size_t(t)]);
    out.has_histogram = true;
  }
  if(out.histogram.markers.empty()) return out;
  const std::size_t pieces = g2_grow_domain(st, faces, labels, id, t, out.histogram.markers, s.rules, scratch.cluster,
                                            scratch.region_of_record, scratch.region_of_face);
  if(pieces < 2) return out;
  const Split_pieces split{faces, scratch.cluster, pieces};
  // Guard 3, continuous ramps: the pieces must differ, not just cut a ramp, unless they
  // lie on primitives where the whole does not.
  const Faces_by_piece by_piece = group_faces_by_piece(split, scratch);
  if(split_separability(st, by_piece, t, scratch) < s.minimum_separability &&
     !pieces_lie_on_primitives(st, by_piece, faces, s, scratch))
    return out;
  out.outcome = Type_trial::SPLIT;
  out.preview = preview_of(split, id, t, out.histogram.markers);
  return out;
}

// The trials in the order of s.automatic_types. With `types_in_parallel`, as many types as
// there are threads are tried at once, and the first that splits wins as it would in turn:
// more work, but a large patch alone in its generation no longer leaves threads idle. A trial
// runs no parallel loop of its own, so no thread leaves one half-way for a task that would
// share its scratch.
inline Automatic_choice choose_automatic_split(const Mesh_state& st, const G2_settings& s,
                                               const std::array<double, 5>& peak_separation,
                                               const std::vector<Index>& labels, const std::vector<Index>& faces,
                                               Index id, std::size_t depth, bool want_histogram, G2_scratch& scratch,
                                               Scratch_per_thread<G2_scratch>* types_in_parallel = nullptr)
{
  Automatic_choice out;
  if(depth >= s.maximum_depth || faces.size() < 2 * s.rules.minimum_cluster_size) return out;
  const double diagonal = faces_bbox_diagonal(st.arrays, faces);
  const double flat_curvature = diagonal > 0. ? s.flatness_angle * CGAL_PI / 180. / diagonal : 0.;
  const std::vector<Curvature_type>& types = s.automatic_types;
  const std::size_t step = types_in_parallel ? (std::min)(number_of_threads(), types.size()) : 1;
  std::vector<Type_trial> trials;
  for(std::size_t first = 0; first < types.size(); first += step)
  {
    const std::size_t n = (std::min)(step, types.size() - first);
    trials.assign(n, Type_trial());
    if(n == 1) trials[0] = try_curvature_type(st, s, peak_separation, labels, faces, id, types[first], flat_curvature, scratch);
    else
      for_each_task_with_scratch<CGAL::Parallel_if_available_tag>(n, [&](std::size_t i, G2_scratch& thread_scratch) {
        if(thread_scratch.cluster.size() != st.arrays.number_of_faces) thread_scratch.resize(st);
        trials[i] = try_curvature_type(st, s, peak_separation, labels, faces, id, types[first + i], flat_curvature, thread_scratch);
      }, *types_in_parallel);
    for(Type_trial& trial : trials)
    {
      if(trial.outcome == Type_trial::STOP) return out;
      if(want_histogram && trial.has_histogram)
      {
        out.has_histogram = true;
        out.first_histogram = std::move(trial.histogram);
        want_histogram = false;
      }
      if(trial.outcome == Type_trial::SPLIT)
      {
        out.split = true;
        out.preview = std::move(trial.preview);
        return out;
      }
    }
  }
  return out;
}

// The automatic mode on one domain, one patch at a time: split a patch (choose_automatic_split()),
// then recurse on each piece, the last piece first (a stack); the first histogram built is
// kept. This order defines the ids; automatic_split_in_parallel() gives the same. It writes
// only the labels of the domain's faces, and reads only those and the planar regions' (growth
// never crosses a barrier, and another domain lies across one), so domains are independent.
inline Domain_split automatic_split(const Mesh_state& st, const G2_settings& s, const std::array<double, 5>& peak_separation,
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
    out.apply(c.preview, labels);
    work.emplace_back(patch, depth + 1);
    for(std::size_t i = before; i < out.faces.size(); ++i) work.emplace_back(i, depth + 1);
  }
  return out;
}

// automatic_split() on many domains at once, one depth (generation) at a time, so that the
// pieces of one domain are split in parallel too (a torus is one domain). Each generation
// first decides every patch's split in parallel, reading the labels only, then writes the
// splits: no patch reads a label that another writes. New patches take temporary labels from
// their domain's range; the ids are then given in the order of automatic_split()'s stack, so
// the result is its result, on any number of threads.
inline std::vector<Domain_split> automatic_split_in_parallel(const Mesh_state& st, const G2_settings& s,
                                                             const std::array<double, 5>& peak_separation,
                                                             std::vector<Index>& labels,
                                                             const std::vector<std::vector<Index>>& faces_of_patch,
                                                             const std::vector<std::size_t>& domains,
                                                             const std::vector<Index>& first_new_id,
                                                             Scratch_per_thread<G2_scratch>& scratch)
{
  struct Node
  {
    std::size_t domain_index; // in `domains`
    std::size_t depth;
    Index label;
    std::vector<Index> faces;          // until it is split
    std::vector<std::size_t> children; // one node per sub-patch; the first keeps the label
    Curvature_type type = Curvature_type::MEAN;
    std::vector<double> markers;       // of its split
  };
  std::vector<Domain_split> out(faces_of_patch.size());
  std::vector<Node> nodes;
  std::vector<std::size_t> generation;
  std::vector<Index> next_label(domains.size());
  for(std::size_t k = 0; k < domains.size(); ++k)
  {
    const std::size_t d = domains[k];
    nodes.push_back({k, 0, Index(d), faces_of_patch[d], {}, Curvature_type::MEAN, {}});
    generation.push_back(k);
    next_label[k] = first_new_id[d];
  }
  std::vector<Automatic_choice> choice;
  while(!generation.empty())
  {
    // the largest first, for the balance of the threads; the order changes no result
    std::stable_sort(generation.begin(), generation.end(),
                     [&](std::size_t x, std::size_t y) { return nodes[x].faces.size() > nodes[y].faces.size(); });
    choice.assign(generation.size(), Automatic_choice());
    std::size_t generation_faces = 0;
    for(std::size_t x : generation) generation_faces += nodes[x].faces.size();
    for_each_task_with_scratch<CGAL::Parallel_if_available_tag>(generation.size(), [&](std::size_t i, G2_scratch& thread_scratch) {
      if(thread_scratch.cluster.size() != st.arrays.number_of_faces) thread_scratch.resize(st);
      const Node& n = nodes[generation[i]];
      // a patch with more than half of the generation's faces would keep the others waiting
      const bool types_in_parallel = 2 * n.faces.size() > generation_faces && number_of_threads() > 1;
      choice[i] = choose_automatic_split(st, s, peak_separation, labels, n.faces, n.label, n.depth, n.depth == 0,
                                         thread_scratch, types_in_parallel ? &scratch : nullptr);
    }, scratch);
    // new nodes and labels, in a fixed order; then the faces, in parallel (disjoint)
    std::vector<std::size_t> next, split;
    for(std::size_t i = 0; i < generation.size(); ++i)
    {
      Automatic_choice& c = choice[i];
      const std::size_t x = generation[i];
      if(c.has_histogram)
      {
        Domain_split& d = out[domains[nodes[x].domain_index]];
        d.has_histogram = true;
        d.first_histogram = std::move(c.first_histogram);
      }
      if(!c.split) continue;
      split.push_back(i);
      for(std::size_t j = 0; j < c.preview.number_of_sub_patches; ++j)
      {
        nodes[x].children.push_back(nodes.size());
        const Index label = j == 0 ? nodes[x].label : next_label[nodes[x].domain_index]++;
        nodes.push_back({nodes[x].domain_index, nodes[x].depth + 1, label, {}, {}, Curvature_type::MEAN, {}});
        next.push_back(nodes[x].children.back());
      }
    }
    for_each_task_with_scratch<CGAL::Parallel_if_available_tag, char>(split.size(), [&](std::size_t k, char&) {
      G2_preview& p = choice[split[k]].preview;
      Node& n = nodes[generation[split[k]]];
      for(std::size_t i = 0; i < p.faces.size(); ++i)
      {
        Node& child = nodes[n.children[p.sub_patch[i]]];
        labels[p.faces[i]] = child.label;
        child.faces.push_back(Index(p.faces[i]));
      }
      n.type = p.type;
      n.markers = std::move(p.markers);
      std::vector<Index>().swap(n.faces);
    });
    generation.swap(next);
  }
  // The local indices in the order of automatic_split()'s stack: a split patch keeps its
  // index, its new pieces take the next ones, and the last piece is visited first.
  for(std::size_t k = 0; k < domains.size(); ++k)
  {
    Domain_split& d = out[domains[k]];
    d.domain = Index(domains[k]);
    d.first_new_id = first_new_id[domains[k]];
    d.faces.resize(1);
    d.markers.assign(1, {Curvature_type::MEAN, {}});
    std::vector<std::pair<std::size_t, std::size_t>> stack{{k, 0}}; // (node, local index)
    while(!stack.empty())
    {
      const std::size_t x = stack.back().first, local = stack.back().second;
      stack.pop_back();
      Node& n = nodes[x];
      if(n.children.empty()) { d.faces[local] = std::move(n.faces); continue; }
      d.markers[local] = {n.type, n.markers};
      stack.emplace_back(n.children[0], local);
      for(std::size_t j = 1; j < n.children.size(); ++j)
      {
        stack.emplace_back(n.children[j], d.faces.size());
        d.faces.emplace_back();
        d.markers.push_back({n.type, n.markers});
      }
    }
  }
  return out;
}

// Appends a domain's new patches to `patches` with the next ids, as a sequential run numbers them.
inline void commit_domain_split(Domain_split& d, Patch_set& patches, std::vector<Curvature_histogram>* histograms)
{
  patches.faces[d.domain] = std::move(d.faces[0]);
  patches.markers[d.domain] = std::move(d.markers[0]);
  for(std::size_t i = 1; i < d.faces.size(); ++i)
  {
    const Index id = Index(patches.faces.size());
    for(Index f : d.faces[i]) patches.labels[f] = id;
    patches.faces.push_back(std::move(d.faces[i]));
    patches.markers.push_back(std::move(d.markers[i]));
  }
  if(histograms && d.has_histogram) histograms->push_back(std::move(d.first_histogram));
}

// The pairs (p, q), p < q, of patches from `first_domain` on, outside G1 patches with user
// markers, that are neighbours across an edge that growth may cross; sorted.
inline std::vector<std::pair<Index, Index>> neighbouring_patches(const Mesh_state& st, const G2_settings& s,
                                                                 const Patch_set& patches, std::size_t first_domain)
{
  const Face_graph_arrays& a = st.arrays;
  std::vector<std::pair<Index, Index>> pairs;
  for(Index f = 0; f < a.number_of_faces; ++f)
  {
    const Index p = patches.labels[f];
    if(p < first_domain || s.user_markers.count(st.g1[f]) != 0) continue;
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index g = a.corner_neighbor[c];
      if(g == NO_FACE || st.barrier_corner[c] || st.g1[g] != st.g1[f]) continue;
      const Index q = patches.labels[g];
      if(q > p) pairs.emplace_back(p, q);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// Beyond the paper (issue 14 item 4, the merge half; the manual, "Automatic mode"): an
// engineer wants one patch per surface, so neighbours in one G1 patch whose union lies on
// one primitive (plane, sphere, cylinder, cone, torus) become one patch, the best-fitting
// union first. The pieces into which curvature cuts a coarse fillet or a torus come together
// this way; a plane and its fillet, or two tangent cylinders of different radii, fit no one
// primitive. Planar regions (ids below `first_domain`) and the patches of G1 patches with
// user markers are kept as they are.
inline void merge_patches_on_one_primitive(const Mesh_state& st, const G2_settings& s, Patch_set& patches,
                                           std::size_t first_domain)
{
  std::vector<std::pair<Index, Index>> pairs = neighbouring_patches(st, s, patches, first_domain);
  if(pairs.empty()) return;

  std::map<std::pair<Index, Index>, double> union_residual;
  // A patch that absorbs k neighbours one by one refits its pairs each time, O(k^2) fits: the
  // fits are bounded by a multiple of the first pairs, so that no input makes the merge slow;
  // once they are spent, only pairs already fitted may still merge. On ../shared/data the
  // bound is never reached (the scores are the same without it).
  std::size_t fits_left = 8 * pairs.size() + 64;
  // The fits of one round are independent: they run in parallel, the same pairs as in turn (the
  // first ones not fitted yet, as many as are left). On the 20k torus the merge was 2/3 of the
  // G2 stage.
  Scratch_per_thread<std::vector<char>> node_seen;
  std::vector<std::pair<Index, Index>> to_fit;
  std::vector<double> residual;
  while(true)
  {
    to_fit.clear();
    for(const auto& pq : pairs)
      if(to_fit.size() < fits_left && union_residual.find(pq) == union_residual.end()) to_fit.push_back(pq);
    fits_left -= to_fit.size();
    residual.assign(to_fit.size(), 0.);
    for_each_task_with_scratch<CGAL::Parallel_if_available_tag>(to_fit.size(), [&](std::size_t i, std::vector<char>& seen) {
      if(seen.size() != st.arrays.number_of_vertices) seen.assign(st.arrays.number_of_vertices, 0);
      residual[i] = union_primitive_residual_per_edge(st, patches.faces[to_fit[i].first], patches.faces[to_fit[i].second],
                                                      seen, s.primitive_sample_faces);
    }, node_seen);
    for(std::size_t i = 0; i < to_fit.size(); ++i) union_residual.emplace(to_fit[i], residual[i]);
    std::pair<Index, Index> best{NO_FACE, NO_FACE};
    double best_residual = std::numeric_limits<double>::infinity();
    for(const auto& pq : pairs)
    {
      const auto it = union_residual.find(pq);
      if(it == union_residual.end()) continue; // no fits left for it
      const double r = it->second;
      if(r <= s.maximum_merge_residual && r < best_residual)
      {
        best = pq;
        best_residual = r;
      }
    }
    if(best.first == NO_FACE) break;
    // q joins p
    const Index p = best.first, q = best.second;
    std::vector<Index> both;
    std::merge(patches.faces[p].begin(), patches.faces[p].end(), patches.faces[q].begin(), patches.faces[q].end(),
               std::back_inserter(both));
    for(Index f : patches.faces[q]) patches.labels[f] = p;
    patches.faces[p].swap(both);
    patches.faces[q] = std::vector<Index>();
    std::vector<std::pair<Index, Index>> renamed;
    for(const auto& xy : pairs)
    {
      const Index x = xy.first == q ? p : xy.first, y = xy.second == q ? p : xy.second;
      if(x != y) renamed.emplace_back((std::min)(x, y), (std::max)(x, y));
    }
    std::sort(renamed.begin(), renamed.end());
    renamed.erase(std::unique(renamed.begin(), renamed.end()), renamed.end());
    pairs.swap(renamed);
    for(auto it = union_residual.begin(); it != union_residual.end();)
      it = (it->first.first == p || it->first.second == p || it->first.first == q || it->first.second == q)
             ? union_residual.erase(it) : std::next(it);
  }
}

// Whether the nodes of face f lie within `tolerance` of `primitive`, with their estimated
// normals within the angle of cosine `minimum_cosine` of the primitive's.
inline bool face_on_primitive(const Mesh_state& st, Index f, const Fitted_primitive& primitive, double tolerance,
                              double minimum_cosine)
{
  const Face_graph_arrays& a = st.arrays;
  for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
  {
    const Vec3 p = a.point(a.corner_vertex[c]);
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    if(!(primitive.distance(x) <= tolerance)) return false;
    const Curvature_record& r = st.corner(c);
    if(!r.valid) continue;
    const Vec3 n = r.normal();
    if(!(std::abs(primitive.normal(x).dot(Eigen::Vector3d(n[0], n[1], n[2]))) >= minimum_cosine)) return false;
  }
  return true;
}

// Beyond the paper (issue 14, tangent primitives whose curvatures overlap: a torus bend
// between cylinders of its tube radius, a torus fillet running into a cylindrical one): a
// patch that lies on one primitive takes from a neighbour that lies on none the faces,
// connected to it, whose nodes lie on its primitive. The move stands only if each piece left
// of the neighbour then lies on a primitive of its own; a freeform neighbour stays as it was.
// Returns whether any faces moved.
inline bool grow_primitives_into_misfits(const Mesh_state& st, const G2_settings& s, Patch_set& patches,
                                         std::size_t first_domain, G2_scratch& scratch)
{
  const Face_graph_arrays& a = st.arrays;
  const std::size_t minimum_faces = (std::max<std::size_t>)(s.rules.minimum_cluster_size, 1);
  const double minimum_cosine = std::cos(s.primitive_growth_angle * CGAL_PI / 180.);
  auto crossable = [&](Index f, std::size_t c, Index g) {
    return g != NO_FACE && !st.barrier_corner[c] && st.g1[g] == st.g1[f];
  };
  auto fit_of = [&](const std::vector<Index>& faces) {
    return fit_patches_primitive(st, faces, std::vector<Index>(), scratch.node_seen, s.primitive_sample_faces);
  };
  bool moved = false;
  const std::size_t maximum_rounds = 4 * patches.size() + 16;
  std::set<std::pair<Index, Index>> tried; // (grower, misfit) pairs that failed, while both are unchanged
  std::vector<Index> queue, piece(a.number_of_faces, NO_FACE);
  // the patches' fits, made when first asked for, kept while a patch is unchanged
  std::vector<Patch_fit> fit;
  std::vector<char> fitted;
  auto fit_patch = [&](Index p) -> const Patch_fit& {
    if(!fitted[p]) { fit[p] = fit_of(patches.faces[p]); fitted[p] = 1; }
    return fit[p];
  };
  auto fits_one_primitive = [&](Index p) {
    return patches.faces[p].size() >= minimum_faces && fit_patch(p).primitive.kind != Fitted_primitive::NONE &&
           fit_patch(p).residual_per_edge <= s.maximum_merge_residual;
  };
  for(std::size_t round = 0; round < maximum_rounds; ++round)
  {
    fit.resize(patches.size());
    fitted.resize(patches.size(), 0);
    // either of two neighbours may grow into the other
    std::vector<std::pair<Index, Index>> candidates;
    for(const auto& pq : neighbouring_patches(st, s, patches, first_domain))
    {
      candidates.push_back(pq);
      candidates.emplace_back(pq.second, pq.first);
    }
    std::sort(candidates.begin(), candidates.end());
    // the largest growers first: their fits are the surest
    std::stable_sort(candidates.begin(), candidates.end(), [&](const auto& x, const auto& y) {
      return patches.faces[x.first].size() > patches.faces[y.first].size();
    });
    bool applied = false;
    for(const auto& gm : candidates)
    {
      const Index grower = gm.first, misfit = gm.second;
      if(tried.count(gm) || patches.faces[misfit].size() < 2 * minimum_faces) continue;
      if(!fits_one_primitive(grower) || fits_one_primitive(misfit)) continue;
      tried.insert(gm);
      const Patch_fit& g = fit_patch(grower);
      const double tolerance = s.primitive_growth_tolerance * g.mean_edge_length;
      auto on_primitive = [&](Index f) { return face_on_primitive(st, f, g.primitive, tolerance, minimum_cosine); };
      // the misfit's faces on the grower's primitive, connected to the grower
      const Index taken = 0, left = 1;
      queue.clear();
      for(Index f : patches.faces[misfit])
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        {
          const Index h = a.corner_neighbor[c];
          if(piece[f] == NO_FACE && crossable(f, c, h) && patches.labels[h] == grower && on_primitive(f))
          {
            piece[f] = taken;
            queue.push_back(f);
          }
        }
      grow_faces_from_queue(a, piece, [&](Index, std::size_t c, Index h) {
        return !st.barrier_corner[c] && patches.labels[h] == misfit && on_primitive(h);
      }, queue);
      bool accept = !queue.empty(); // the queue holds the faces taken
      // what is left of the misfit, in connected pieces
      Index pieces = left;
      std::vector<std::vector<Index>> rest;
      for(Index f : patches.faces[misfit])
      {
        if(piece[f] != NO_FACE) continue;
        grow_faces(a, piece, f, pieces++, [&](Index, std::size_t c, Index h) {
          return !st.barrier_corner[c] && patches.labels[h] == misfit;
        }, queue);
        rest.emplace_back(queue.begin(), queue.end());
      }
      std::vector<Patch_fit> rest_fit;
      for(std::vector<Index>& r : rest)
      {
        if(!accept) break;
        std::sort(r.begin(), r.end());
        rest_fit.push_back(fit_of(r));
        accept = r.size() >= minimum_faces && rest_fit.back().residual_per_edge <= s.maximum_merge_residual;
      }
      if(accept)
      {
        // Where the two surfaces are tangent, the grower reaches a few rows into the pieces
        // left; the faces taken that lie nearer a piece's own primitive go back to it.
        queue.clear();
        for(std::size_t i = 0; i < rest.size(); ++i)
          for(Index f : rest[i]) queue.push_back(f);
        for(std::size_t head = 0; head < queue.size(); ++head)
        {
          const Index f = queue[head];
          const Fitted_primitive& own = rest_fit[piece[f] - left].primitive;
          for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
          {
            const Index h = a.corner_neighbor[c];
            if(h == NO_FACE || st.barrier_corner[c] || patches.labels[h] != misfit || piece[h] != taken) continue;
            if(!(face_distance_to_primitive(a, h, own) < face_distance_to_primitive(a, h, g.primitive))) continue;
            piece[h] = piece[f];
            queue.push_back(h);
          }
        }
        // nothing changes when all went back and the misfit is still one piece
        accept = rest.size() > 1 || std::any_of(patches.faces[misfit].begin(), patches.faces[misfit].end(),
                                                [&](Index f) { return piece[f] == taken; });
      }
      if(accept)
      {
        for(Index f : patches.faces[misfit])
          if(piece[f] == taken) patches.labels[f] = grower;
          else if(piece[f] > left) patches.labels[f] = Index(patches.size() + piece[f] - left - 1);
        const std::size_t n = patches.size() + rest.size() - (rest.empty() ? 0 : 1);
        const std::pair<Curvature_type, std::vector<double>> misfit_markers = patches.markers[misfit];
        patches.markers.resize(n, misfit_markers);
        for(Index f : patches.faces[misfit]) piece[f] = NO_FACE;
        patches.rebuild_faces(n);
        fitted[grower] = fitted[misfit] = 0;
        // pairs with a changed patch may succeed now
        for(auto it = tried.begin(); it != tried.end();)
          it = (it->first == grower || it->second == grower || it->first == misfit || it->second == misfit)
                 ? tried.erase(it) : std::next(it);
        moved = applied = true;
        break;
      }
      for(Index f : patches.faces[misfit]) piece[f] = NO_FACE;
    }
    if(!applied) break;
  }
  return moved;
}

// Splits every patch into its connected components across the barriers: a crease that closes
// a loop with other boundaries separates patches even where no marker splits the curvature
// (two planes meeting at a shallow crease have one curvature).
inline void split_at_creases(const Mesh_state& st, Patch_set& patches)
{
  // Each patch's components in parallel (numbered in the patch by their smallest face), then
  // ids for all in the order of their smallest face: the labels of one breadth-first pass
  // over all faces, which took 0.09-0.14 s of the G2 stage alone on the 2M-face part.
  const Face_graph_arrays& a = st.arrays;
  const std::size_t np = patches.size();
  std::vector<Index> component(a.number_of_faces, NO_FACE), number_of_components(np, 0);
  for_each_task_with_scratch<CGAL::Parallel_if_available_tag, std::vector<Index>>(np, [&](std::size_t p, std::vector<Index>& queue) {
    Index n = 0;
    for(Index seed : patches.faces[p])
    {
      if(component[seed] != NO_FACE) continue;
      component[seed] = n;
      queue.assign(1, seed);
      for(std::size_t head = 0; head < queue.size(); ++head)
        for(std::size_t c = a.face_start[queue[head]]; c < a.face_start[queue[head] + 1]; ++c)
        {
          const Index g = a.corner_neighbor[c];
          // the label before the component: another thread may be writing the component of g
          if(g == NO_FACE || st.barrier_corner[c] || patches.labels[g] != p || component[g] != NO_FACE) continue;
          component[g] = n;
          queue.push_back(g);
        }
      ++n;
    }
    number_of_components[p] = n;
  });
  std::vector<Index> first(np + 1, 0);
  for(std::size_t p = 0; p < np; ++p) first[p + 1] = first[p] + number_of_components[p];
  std::vector<Index> id(first[np], NO_FACE);
  std::vector<std::pair<Curvature_type, std::vector<double>>> markers;
  markers.reserve(first[np]);
  for(Index f = 0; f < a.number_of_faces; ++f)
  {
    const Index p = patches.labels[f];
    Index& i = id[first[p] + component[f]];
    if(i == NO_FACE) { i = Index(markers.size()); markers.push_back(patches.markers[p]); }
    component[f] = i;
  }
  patches.labels.swap(component);
  patches.markers.swap(markers);
  patches.rebuild_faces(patches.markers.size());
}

// Algorithm 1, step 2, on every domain from `first_domain` on: user markers (every mode),
// else the single pass or the automatic recursion, whose patches then merge and grow on their
// primitives; then, but for G2_mode::OFF, the split at creases, and ids in the order of the
// smallest face. `peak_separation` is automatic_peak_separations()'s (the partitioner keeps it).
inline void run_g2_stage(const Mesh_state& st, const G2_settings& s, const std::array<double, 5>& peak_separation,
                         Patch_set& patches, std::size_t first_domain, std::vector<Curvature_histogram>& domain_histograms,
                         G2_scratch& scratch)
{
  const std::size_t domains = patches.size();
  auto user_markers_of = [&](std::size_t d) { return s.user_markers.find(st.g1[patches.faces[d].front()]); };
  // The automatic domains and their pieces are split in parallel (automatic_split_in_parallel()),
  // each domain with new ids from a range of its own (no domain has more patches than faces);
  // then every domain is committed in order, which numbers the patches as a sequential run
  // would. With the split at creases in parallel too, the G2 stage of the 2M-face part
  // (14 domains) fell from 0.47 s to 0.28 s on two threads (0.37 s on one: the peak
  // separations are no longer computed twice). Splitting the pieces of a domain in parallel,
  // with the growth's test by face, took the 2M-face torus's (one domain) from 1.12 s to
  // 0.71-0.85 s on two threads (same session, runs alternated).
  std::vector<Domain_split> splits;
  if(s.mode == G2_mode::AUTOMATIC)
  {
    std::vector<std::size_t> automatic_domains;
    std::vector<Index> first_new_id(domains, 0);
    std::size_t next_free = domains;
    for(std::size_t d = first_domain; d < domains; ++d)
    {
      first_new_id[d] = Index(next_free);
      next_free += patches.faces[d].size();
      if(user_markers_of(d) == s.user_markers.end()) automatic_domains.push_back(d);
    }
    if(next_free >= std::size_t(NO_FACE)) throw Invalid_input("the mesh has too many faces for 32-bit patch ids");
    Scratch_per_thread<G2_scratch> thread_scratch;
    splits = automatic_split_in_parallel(st, s, peak_separation, patches.labels, patches.faces, automatic_domains,
                                         first_new_id, thread_scratch);
  }
  for(std::size_t d = first_domain; d < domains; ++d)
  {
    const auto user = user_markers_of(d);
    if(user != s.user_markers.end())
      patches.apply(preview_split(st, patches, d, s.type, user->second, s.rules, scratch));
    else if(s.mode == G2_mode::SINGLE)
    {
      Curvature_histogram h = patch_histogram(st, patches.faces[d], s.type, s, 0., scratch);
      domain_histograms.push_back(h);
      if(!h.markers.empty()) patches.apply(preview_split(st, patches, d, s.type, h.markers, s.rules, scratch));
    }
    else if(s.mode == G2_mode::AUTOMATIC)
      commit_domain_split(splits[d], patches, &domain_histograms);
  }
  if(s.mode == G2_mode::AUTOMATIC && s.merge_on_one_primitive)
  {
    merge_patches_on_one_primitive(st, s, patches, first_domain);
    // the growth makes neighbours of pieces of one surface that a misfit kept apart
    if(s.grow_primitives && grow_primitives_into_misfits(st, s, patches, first_domain, scratch))
      merge_patches_on_one_primitive(st, s, patches, first_domain);
  }
  if(s.mode != G2_mode::OFF) split_at_creases(st, patches); // numbers them by their smallest face
  else patches.renumber();
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningRef
 *
 * \brief partitions the G1 patches of a polygon mesh along G2 discontinuities (paper,
 * section 2.2): nodal curvatures per G1 patch, local histograms and markers (Algorithm 2.1)
 * and region growing by directional curvature (Algorithm 2.2), in the mode `g2_mode`.
 *
 * Curvatures are estimated here, inside each G1 patch and never across a crease: an edge of
 * a patch whose normal angle exceeds `dihedral_angle_threshold` more than the edges around it
 * (an open crease, which ends inside its patch) is a barrier for the fits and for the growth.
 * `hybrid_partition()` runs the same stage after its G1 step; call this function when the G1
 * patches come from elsewhere (a CAD model's faces, `g1_partition()` with other settings).
 *
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam FaceG1PatchMap a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and an integral value type
 * \tparam FacePatchIdMap a model of `WritablePropertyMap` with the same key type and an integral value type
 * \tparam NamedParameters a sequence of named parameters
 *
 * \param pmesh the polygon mesh
 * \param face_g1_patch_map the G1 patch of each face (ids from 0, for example from `g1_partition()`)
 * \param face_patch_map receives the patch of each face, from 0 to n-1, in the order of their smallest face
 * \param np an optional sequence of named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{g2_mode}
 *     \cgalParamDescription{the G2 stage}
 *     \cgalParamType{`G2_mode`}
 *     \cgalParamDefault{`G2_mode::AUTOMATIC`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{curvature_type}
 *     \cgalParamDescription{the curvature of the histograms; in the automatic mode, when given, the only type tried}
 *     \cgalParamType{`Curvature_type`}
 *     \cgalParamDefault{`Curvature_type::MEAN`; the automatic mode tries mean, Gaussian, k1, k2 in turn}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_bins}
 *     \cgalParamDescription{the bins of each local histogram}
 *     \cgalParamType{`std::size_t`, in [3, 100000]}
 *     \cgalParamDefault{50 (the paper's)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{peak_concavity_ratio}
 *     \cgalParamDescription{the threshold of Eq. (2), corrected (see `Marker_settings`)}
 *     \cgalParamType{`double`, in [0, 1)}
 *     \cgalParamDefault{0.05 in the single pass (the paper's); 0.01 in the automatic mode}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{peak_population_ratio}
 *     \cgalParamDescription{the threshold of Eq. (3)}
 *     \cgalParamType{`double`, in [0, 1)}
 *     \cgalParamDefault{0.05 in the single pass (the paper's); 0.01 in the automatic mode}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{plateau_tolerance}
 *     \cgalParamDescription{the bins of a plateau stay within this fraction of its maximum}
 *     \cgalParamType{`double`, in [0, 1)}
 *     \cgalParamDefault{0.05}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_cluster_size}
 *     \cgalParamDescription{clusters below max(`minimum_cluster_size`, `minimum_cluster_ratio` * faces of the patch) merge into a neighbour}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{1 in the single pass; 20 in the automatic mode}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_cluster_ratio}
 *     \cgalParamDescription{see `minimum_cluster_size`}
 *     \cgalParamType{`double`, in [0, 1]}
 *     \cgalParamDefault{0.05 in the single pass (the paper's 5 %); 0 in the automatic mode}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{planar_angle_threshold}
 *     \cgalParamDescription{the automatic mode's flatness guard, in degrees: no split of a patch that bends less over its diagonal}
 *     \cgalParamType{`double`, in [0, 180]}
 *     \cgalParamDefault{5}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{user_markers}
 *     \cgalParamDescription{markers given by the user, per G1 patch id: these patches get one pass with these markers}
 *     \cgalParamType{`std::map<std::size_t, std::vector<double>>`}
 *     \cgalParamDefault{none}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{dihedral_angle_threshold}
 *     \cgalParamDescription{the crease angle, in degrees: an edge inside a G1 patch is a barrier when its normal angle exceeds that of the edges around it by this much}
 *     \cgalParamType{`double`, in [0, 180]}
 *     \cgalParamDefault{30 (the G1 angle of `g1_partition()`)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{curvature_estimator}
 *     \cgalParamDescription{the nodal curvature estimator}
 *     \cgalParamType{`Curvature_estimator`}
 *     \cgalParamDefault{`Curvature_estimator::QUADRIC`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_fit_points}
 *     \cgalParamDescription{see `estimate_patch_vertex_curvatures()`}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{6 for the degree-2 estimators, 18 for the degree-4 ones}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{histograms_output}
 *     \cgalParamDescription{receives the histograms (with peaks and markers) of the G1 patches}
 *     \cgalParamType{`std::reference_wrapper<std::vector<Curvature_histogram>>`}
 *     \cgalParamDefault{not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and a 3D point as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map}
 *     \cgalParamDescription{a property map associating to each vertex of `pmesh` a unique index between 0 and `num_vertices(pmesh) - 1`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and `std::size_t` as value type}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{a property map associating to each face of `pmesh` a unique index between 0 and `num_faces(pmesh) - 1`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor` as key type and `std::size_t` as value type}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the number of patches
 * \throws Invalid_input on invalid input (no face, a non-finite coordinate, a negative G1 id, a bad setting)
 */
template <typename PolygonMesh, typename FaceG1PatchMap, typename FacePatchIdMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t g2_partition(const PolygonMesh& pmesh, FaceG1PatchMap face_g1_patch_map, FacePatchIdMap face_patch_map,
                         const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::get_parameter_reference;
  using parameters::is_default_parameter;
  internal::check_face_id_map<FacePatchIdMap>();
  const G2_settings settings = internal::g2_settings_from(np);

  internal::Mesh_state st;
  internal::build_state_from_patches<CGAL::Parallel_if_available_tag>(pmesh, face_g1_patch_map, np, st);

  internal::Patch_set patches;
  internal::build_g2_domains(st, std::vector<internal::Index>(st.arrays.number_of_faces, internal::NO_FACE), 0, patches);
  internal::G2_scratch scratch;
  scratch.resize(st);
  std::vector<Curvature_histogram> histograms;
  internal::run_g2_stage(st, settings, internal::automatic_peak_separations(st, settings), patches, 0, histograms, scratch);

  internal::write_face_values(pmesh, np, face_patch_map, patches.labels);
  if constexpr(!is_default_parameter<NamedParameters, internal_np::histograms_output_t>::value)
    get_parameter_reference(np, internal_np::histograms_output) = std::move(histograms);
  return patches.size();
}

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_G2_PARTITION_H
