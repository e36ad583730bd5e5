// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Algorithm 1, hybrid surface partitioning, end to end:
//   1. automatic partitioning by G1 discontinuity        (g1_partition.h)
//      optional planar sub-regions                       (planar_regions.h)
//   2. partitioning by G2 discontinuity:
//      nodal curvatures per G1 patch                     (vertex_curvatures.h)
//      local histograms and markers, Algorithm 2.1       (curvature_histogram.h)
//      region growing, Algorithm 2.2                     (g2_partition.h)
// Hybrid_partitioner keeps what steps 1 and 2 compute, so that the interactive loop of the
// paper (histogram, markers, preview, apply, recurse) re-runs only one patch's growing;
// hybrid_partition() is the one-off call, and runs the same code.

#ifndef CGAL_SURFACE_PARTITIONING_HYBRID_PARTITION_H
#define CGAL_SURFACE_PARTITIONING_HYBRID_PARTITION_H

#include <CGAL/Surface_partitioning/parameters.h>
#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/g1_partition.h>
#include <CGAL/Surface_partitioning/planar_regions.h>
#include <CGAL/Surface_partitioning/vertex_curvatures.h>
#include <CGAL/Surface_partitioning/curvature_histogram.h>
#include <CGAL/Surface_partitioning/g2_partition.h>
#include <CGAL/Surface_partitioning/internal/mesh_state.h>
#include <CGAL/Surface_partitioning/surface_classification.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the G2 stage of `hybrid_partition()`.
 */
enum class G2_mode
{
  OFF,       ///< G1 (and planar regions) only
  SINGLE,    ///< the paper's single pass: one curvature type, 5% thresholds, Algorithm 2.2 as written
  AUTOMATIC  ///< our default: the recursion with guards and snapping of the manual ("Automatic mode")
};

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
 * \brief all settings of the pipeline; read from named parameters by `Hybrid_partitioner`.
 */
struct Hybrid_settings
{
  double dihedral_angle_threshold = 30.;        ///< G1 threshold, degrees
  bool use_planar_regions = false;              ///< run the planar sub-region step
  double planar_angle_threshold = 5.;           ///< beta, degrees
  double planar_curvature_threshold = -1.;      ///< negative: beta / the patch diagonal
  std::size_t minimum_planar_region_size = 10;  ///< smaller planar regions are dropped
  Curvature_estimator estimator = Curvature_estimator::QUADRIC; ///< nodal curvature estimator
  G2_mode mode = G2_mode::AUTOMATIC;            ///< G2 mode
  Curvature_type type = Curvature_type::MEAN;   ///< single pass: the curvature type
  std::size_t number_of_bins = 50;              ///< histogram bins
  Marker_settings markers;                      ///< single pass: the paper's 5%; automatic: 1%
  G2_growing_rules rules;                       ///< single pass: paper(); automatic: automatic()
  /// the automatic mode tries these types in turn on every patch (the first that splits wins)
  std::vector<Curvature_type> automatic_types{Curvature_type::MEAN, Curvature_type::GAUSSIAN,
                                              Curvature_type::MAXIMUM_PRINCIPAL, Curvature_type::MINIMUM_PRINCIPAL};
  double peak_separation_factor = 0.3;          ///< automatic: delta = factor * 98% quantile of |value| over the mesh
  double spread_guard_factor = 0.1;             ///< automatic: no split below this fraction of the largest |value|
  std::size_t maximum_depth = 8;                ///< automatic: recursion depth
  /// automatic: a split is kept only if the curvature variance between its pieces is at
  /// least this fraction of the patch's total variance (a jump, not a continuous ramp)
  double minimum_separability = 0.85;
  double crease_margin = 30.;
  std::map<std::size_t, std::vector<double>> user_markers; ///< G1 patch -> markers (single pass with them)
};

/// \cond SKIP_IN_MANUAL
namespace internal {
inline double TUNE(const char* n, double d) { const char* e = std::getenv(n); return e ? std::atof(e) : d; }

template <typename NamedParameters>
Hybrid_settings hybrid_settings_from(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  Hybrid_settings s;
  s.dihedral_angle_threshold = checked_angle(
    choose_parameter(get_parameter(np, internal_np::dihedral_angle_threshold), 30.), "dihedral_angle_threshold");
  s.use_planar_regions = choose_parameter(get_parameter(np, internal_np::use_planar_regions), false);
  const Planar_settings ps = planar_settings_from(np);
  s.planar_angle_threshold = ps.angle_degrees;
  s.planar_curvature_threshold = ps.curvature_threshold;
  s.minimum_planar_region_size = ps.minimum_size;
  s.estimator = choose_parameter(get_parameter(np, internal_np::curvature_estimator), Curvature_estimator::QUADRIC);
  s.mode = choose_parameter(get_parameter(np, internal_np::g2_mode), G2_mode::AUTOMATIC);
  s.type = choose_parameter(get_parameter(np, internal_np::curvature_type), Curvature_type::MEAN);
  s.number_of_bins = choose_parameter(get_parameter(np, internal_np::number_of_bins), std::size_t(50));
  if(s.number_of_bins < 3 || s.number_of_bins > 100000)
    throw Invalid_input("number_of_bins must be in [3, 100000]");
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
  s.crease_margin = TUNE("CREASE_MARGIN", s.crease_margin);
  s.minimum_separability = TUNE("SEPARABILITY", s.minimum_separability);
  s.spread_guard_factor = TUNE("SPREAD_GUARD", s.spread_guard_factor);
  s.peak_separation_factor = TUNE("PEAK_SEP", s.peak_separation_factor);
  if(s.mode == G2_mode::AUTOMATIC) {
  s.markers.peak_concavity_ratio = TUNE("CONCAVITY", s.markers.peak_concavity_ratio);
  s.markers.peak_population_ratio = TUNE("POPULATION", s.markers.peak_population_ratio);
  s.rules.minimum_cluster_size = std::size_t(TUNE("CLUSTER_SIZE", double(s.rules.minimum_cluster_size)));
  s.rules.minimum_cluster_ratio = TUNE("CLUSTER_RATIO", s.rules.minimum_cluster_ratio);
  s.rules.snapping_layers = int(TUNE("SNAP", s.rules.snapping_layers));
  }
  for(const auto& um : s.user_markers) check_markers(um.second);
  return s;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningRef
 *
 * \brief the stateful partitioner for interactive use (paper, section 2.2.2 item 4), in
 * the style of geometry-central's solvers.
 *
 * The constructor runs Algorithm 1 once: G1 partition, optional planar regions, nodal
 * curvatures, and the G2 stage chosen by `g2_mode`. Afterwards, the histogram of any
 * patch for any curvature type, and a preview of a patch split by any markers, cost only
 * that patch's work. Faces are addressed by their index in the face index map.
 */
class Hybrid_partitioner
{
public:
  typedef internal::Index Index; ///< face and patch indices (32 bits)

  /*!
   * runs Algorithm 1 on `pmesh`. The named parameters are those of `hybrid_partition()`.
   * \throws Invalid_input on invalid input
   */
  template <typename PolygonMesh, typename NamedParameters = parameters::Default_named_parameters>
  explicit Hybrid_partitioner(const PolygonMesh& pmesh, const NamedParameters& np = parameters::default_values())
    : m_settings(internal::hybrid_settings_from(np))
  {
    internal::build_arrays_from_parameters(pmesh, np, m_state.arrays);
    initialize();
  }

  /// the settings in use
  const Hybrid_settings& settings() const { return m_settings; }
  /// the number of faces
  std::size_t number_of_faces() const { return m_state.arrays.number_of_faces; }
  /// the current number of patches
  std::size_t number_of_patches() const { return m_number_of_patches; }
  /// the current patch of each face
  const std::vector<Index>& face_patches() const { return m_labels; }
  /// the G1 patch of each face
  const std::vector<Index>& face_g1_patches() const { return m_state.g1; }
  /// the number of G1 patches
  std::size_t number_of_g1_patches() const { return m_state.number_of_g1_patches; }
  /// whether each face lies in a planar region
  const std::vector<char>& face_is_planar() const { return m_planar; }
  /// the area of each face (from its Newell normal; 0 for degenerate faces)
  const std::vector<double>& face_areas() const { return m_state.areas; }
  /// the counts of the G1 stage
  const Partition_statistics& statistics() const { return m_state.statistics; }
  /// the nodal curvature records, per (vertex, G1 patch)
  const Patch_curvatures& curvatures() const { return m_state.curvatures; }
  /// the G1 patch each current patch lies in
  std::size_t parent_g1_patch(std::size_t patch) const { return m_state.g1[first_face(patch)]; }
  /// the curvature type and markers that made each current patch (empty when none)
  const std::vector<double>& patch_markers(std::size_t patch) const { check_patch(patch); return m_patch_markers[patch].second; }
  /// the curvature type of those markers
  Curvature_type patch_marker_type(std::size_t patch) const { check_patch(patch); return m_patch_markers[patch].first; }
  /// the faces of a patch, in increasing order
  std::vector<std::size_t> faces_of(std::size_t patch) const
  {
    check_patch(patch);
    return std::vector<std::size_t>(m_patch_faces[patch].begin(), m_patch_faces[patch].end());
  }

  /*!
   * the local histogram of the nodal values of `type` on `patch`, with its automatic
   * markers (Algorithm 2.1 with the thresholds of the current mode).
   */
  Curvature_histogram histogram(std::size_t patch, Curvature_type type) const
  {
    check_patch(patch);
    return domain_histogram(faces_as_index(patch), type, false);
  }

  /*!
   * the split of `patch` by `markers` of `type` (strictly increasing, finite), computed with
   * the growing rules of the current mode; nothing changes until `apply()`.
   * \throws Invalid_input if the patch does not exist or the markers are not sorted
   */
  G2_preview preview(std::size_t patch, Curvature_type type, const std::vector<double>& markers) const
  {
    check_patch(patch);
    internal::check_markers(markers);
    G2_preview p;
    p.patch = patch;
    p.type = type;
    p.markers = markers;
    const std::vector<Index>& faces = m_patch_faces[patch];
    std::vector<Index>& cluster = m_cluster; // scratch: only the patch's entries are touched
    cluster.resize(m_labels.size(), internal::NO_FACE);
    p.number_of_sub_patches = internal::g2_grow_domain(m_state, faces, m_labels, static_cast<Index>(patch), type,
                                                       markers, m_settings.rules, cluster);
    p.faces.assign(faces.begin(), faces.end());
    p.sub_patch.reserve(faces.size());
    for(Index f : faces) p.sub_patch.push_back(cluster[f]);
    return p;
  }

  /// replaces the preview's patch by its sub-patches: sub-patch 0 keeps the patch id, the
  /// others get new ids at the end. Clears the redo history.
  void apply(const G2_preview& p)
  {
    check_patch(p.patch);
    if(p.faces.size() != p.sub_patch.size() || p.faces.size() != m_patch_faces[p.patch].size())
      throw Invalid_input("the preview does not match the current patches (made before another apply?)");
    for(std::size_t s : p.sub_patch)
      if(s >= p.number_of_sub_patches) throw Invalid_input("malformed preview: sub-patch id out of range");
    for(std::size_t f : p.faces)
      if(f >= m_labels.size() || m_labels[f] != p.patch) throw Invalid_input("the preview does not match the current patches");
    m_undo.push_back(snapshot());
    m_redo.clear();
    apply_without_history(p);
  }

  /// undoes the last `apply()`; returns false if there is nothing to undo
  bool undo()
  {
    if(m_undo.empty()) return false;
    m_redo.push_back(snapshot());
    restore(m_undo.back());
    m_undo.pop_back();
    return true;
  }
  /// redoes the last undone `apply()`; returns false if there is nothing to redo
  bool redo()
  {
    if(m_redo.empty()) return false;
    m_undo.push_back(snapshot());
    restore(m_redo.back());
    m_redo.pop_back();
    return true;
  }

  /// renumbers the patches in the order of their smallest face (what `hybrid_partition()` returns)
  void renumber()
  {
    std::vector<Index> map(m_number_of_patches, internal::NO_FACE);
    std::vector<std::pair<Curvature_type, std::vector<double>>> markers(m_number_of_patches);
    Index n = 0;
    for(Index& l : m_labels)
    {
      if(map[l] == internal::NO_FACE) { map[l] = n; markers[n] = m_patch_markers[l]; ++n; }
      l = map[l];
    }
    m_number_of_patches = n;
    markers.resize(n);
    m_patch_markers.swap(markers);
    rebuild_patch_faces();
  }

  /// the surface type and fitted primitive of a patch (beyond the paper; see `Patch_surface`)
  Patch_surface surface(std::size_t patch) const
  {
    check_patch(patch);
    return internal::classify_patch(m_state, m_patch_faces[patch]);
  }

  /// the histograms computed on the top-level G2 domains, with their markers
  const std::vector<Curvature_histogram>& domain_histograms() const { return m_domain_histograms; }

private:
  struct Snapshot
  {
    std::vector<Index> labels;
    std::size_t number_of_patches;
    std::vector<std::pair<Curvature_type, std::vector<double>>> markers;
  };
  Snapshot snapshot() const { return {m_labels, m_number_of_patches, m_patch_markers}; }
  void restore(const Snapshot& s)
  {
    m_labels = s.labels;
    m_number_of_patches = s.number_of_patches;
    m_patch_markers = s.markers;
    rebuild_patch_faces();
  }
  void rebuild_patch_faces()
  {
    std::vector<Index> sizes(m_number_of_patches, 0);
    for(Index label : m_labels) ++sizes[label];
    m_patch_faces.assign(m_number_of_patches, {});
    for(std::size_t p = 0; p < m_number_of_patches; ++p) m_patch_faces[p].reserve(sizes[p]); // exact: no growth slack
    for(Index f = 0; f < m_labels.size(); ++f) m_patch_faces[m_labels[f]].push_back(f);
  }
  void apply_without_history(const G2_preview& p)
  {
    const std::size_t base = m_number_of_patches;
    m_number_of_patches = base + (p.number_of_sub_patches > 0 ? p.number_of_sub_patches - 1 : 0);
    m_patch_faces.resize(m_number_of_patches);
    m_patch_faces[p.patch].clear();
    for(std::size_t i = 0; i < p.faces.size(); ++i)
    {
      const Index id = p.sub_patch[i] == 0 ? Index(p.patch) : Index(base + p.sub_patch[i] - 1);
      m_labels[p.faces[i]] = id;
      m_patch_faces[id].push_back(Index(p.faces[i]));
    }
    m_patch_markers.resize(m_number_of_patches, {p.type, p.markers});
    m_patch_markers[p.patch] = {p.type, p.markers};
  }

  void check_patch(std::size_t patch) const
  {
    if(patch >= m_number_of_patches)
      throw Invalid_input("patch " + std::to_string(patch) + " does not exist (there are " +
                          std::to_string(m_number_of_patches) + " patches)");
  }
  std::size_t first_face(std::size_t patch) const
  {
    check_patch(patch);
    return m_patch_faces[patch].front();
  }
  const std::vector<Index>& faces_as_index(std::size_t patch) const { return m_patch_faces[patch]; }

  Marker_settings marker_settings_for(Curvature_type type, bool automatic_guards) const
  {
    Marker_settings s = m_settings.markers;
    if(automatic_guards) s.minimum_peak_separation = m_peak_separation[std::size_t(type)];
    return s;
  }

  Curvature_histogram domain_histogram(const std::vector<Index>& faces, Curvature_type type, bool guards) const
  {
    std::vector<char>& seen = m_seen;
    Curvature_histogram h = compute_curvature_histogram(internal::domain_values(m_state, faces, type, seen), type,
                                                        m_settings.number_of_bins);
    detect_curvature_markers(h, marker_settings_for(type, guards || m_settings.mode == G2_mode::AUTOMATIC));
    return h;
  }

  void initialize()
  {
    using namespace internal;
    Mesh_state& st = m_state;
    compute_newell_normals<CGAL::Parallel_if_available_tag>(st.arrays, st.normals, &st.areas);
    // Algorithm 1, step 1: G1.
    st.number_of_g1_patches = g1_partition_on_arrays(st.arrays, st.normals, m_settings.dihedral_angle_threshold,
                                                     st.g1, st.statistics, &st.barrier_corner);
    keep_standing_out_creases(st.arrays, st.normals, st.g1, m_settings.crease_margin, st.barrier_corner);
    // Step 2.2.1: nodal curvatures inside each G1 patch, never across a sharp edge.
    estimate_curvatures_on_arrays<CGAL::Parallel_if_available_tag>(st.arrays, st.g1, st.barrier_corner, st.normals,
                                                                   st.areas, estimator_settings(m_settings.estimator, 0),
                                                                   st.curvatures, st.corner_record);
    m_seen.assign(st.curvatures.m_records.size(), 0);

    // Optional planar sub-regions; the rest of each G1 patch is split into its connected
    // components, which are the domains of the G2 stage.
    const std::size_t nf = st.arrays.number_of_faces;
    m_planar.assign(nf, 0);
    std::vector<Index> planar_region(nf, NO_FACE);
    std::size_t number_of_planar = 0;
    if(m_settings.use_planar_regions)
    {
      Planar_settings ps;
      ps.angle_degrees = m_settings.planar_angle_threshold;
      ps.curvature_threshold = m_settings.planar_curvature_threshold;
      ps.minimum_size = m_settings.minimum_planar_region_size;
      number_of_planar = planar_regions_on_arrays(st.arrays, st.normals, st.areas, st.g1, st.number_of_g1_patches,
                                                  st.curvatures, st.corner_record, ps, planar_region);
      for(Index f = 0; f < nf; ++f) m_planar[f] = planar_region[f] != NO_FACE;
    }
    m_labels.assign(nf, NO_FACE);
    for(Index f = 0; f < nf; ++f)
      if(planar_region[f] != NO_FACE) m_labels[f] = planar_region[f];
    Index next = static_cast<Index>(number_of_planar);
    std::vector<Index> queue;
    for(Index seed = 0; seed < nf; ++seed)
    {
      if(m_labels[seed] != NO_FACE) continue;
      m_labels[seed] = next;
      queue.assign(1, seed);
      for(std::size_t head = 0; head < queue.size(); ++head)
        for(std::size_t c = st.arrays.face_start[queue[head]]; c < st.arrays.face_start[queue[head] + 1]; ++c)
        {
          const Index g = st.arrays.corner_neighbor[c];
          if(g == NO_FACE || m_labels[g] != NO_FACE || st.g1[g] != st.g1[seed]) continue;
          m_labels[g] = next;
          queue.push_back(g);
        }
      ++next;
    }
    std::vector<Index>().swap(planar_region); // released before the G2 stage, which peaks the memory
    std::vector<Index>().swap(queue);
    m_number_of_patches = next;
    m_patch_markers.assign(m_number_of_patches, {m_settings.type, {}});
    rebuild_patch_faces();

    // Peak separation of the automatic mode: a fixed fraction of the 98% quantile of
    // |value| over the whole mesh, per type, fixed for the whole recursion.
    m_peak_separation.assign(5, 0.);
    if(m_settings.mode == G2_mode::AUTOMATIC)
      for(Curvature_type t : m_settings.automatic_types)
      {
        std::vector<double> v;
        v.reserve(st.curvatures.m_records.size());
        for(const Curvature_record& r : st.curvatures.m_records)
          if(r.valid) v.push_back(std::abs(r.value(t)));
        m_peak_separation[std::size_t(t)] = m_settings.peak_separation_factor * quantile(std::move(v), 0.98);
      }

    // Algorithm 1, step 2: G2 on every non-planar domain (user markers apply in every mode).
    const std::size_t domains = m_number_of_patches;
    for(std::size_t d = number_of_planar; d < domains; ++d)
    {
      const std::vector<Index> faces = faces_as_index(d);
      const std::size_t g1 = st.g1[faces.front()];
      auto um = m_settings.user_markers.find(g1);
      if(um != m_settings.user_markers.end())
      {
        apply_split(d, m_settings.type, um->second);
        continue;
      }
      if(m_settings.mode == G2_mode::OFF) continue;
      if(m_settings.mode == G2_mode::SINGLE)
      {
        Curvature_histogram h = domain_histogram(faces, m_settings.type, false);
        m_domain_histograms.push_back(h);
        if(!h.markers.empty()) apply_split(d, m_settings.type, h.markers);
      }
      else
        automatic_split(d);
    }
    renumber();
  }

  // Splits patch d with markers and returns the ids of its pieces.
  std::vector<std::size_t> apply_split(std::size_t d, Curvature_type type, const std::vector<double>& markers)
  {
    const G2_preview p = preview(d, type, markers);
    const std::size_t before = m_number_of_patches;
    apply_without_history(p);
    std::vector<std::size_t> pieces{d};
    for(std::size_t i = before; i < m_number_of_patches; ++i) pieces.push_back(i);
    return pieces;
  }

  // The automatic mode (beyond the paper, method.md "Automatic mode"): split a patch with
  // the first curvature type whose histogram has markers and whose split yields several
  // pieces, then recurse on each piece. Guards: no split of a near-constant patch, and
  // peaks at least the peak separation apart.
  void automatic_split(std::size_t root)
  {
    std::vector<std::pair<std::size_t, std::size_t>> work{{root, 0}};
    bool first = true;
    while(!work.empty())
    {
      const std::size_t patch = work.back().first, depth = work.back().second;
      work.pop_back();
      const std::vector<Index> faces = faces_as_index(patch); // a copy: apply() below changes the lists
      if(depth >= m_settings.maximum_depth || faces.size() < 2 * m_settings.rules.minimum_cluster_size) continue;
      const double diagonal = domain_diagonal(faces);
      const double beta = m_settings.planar_angle_threshold * CGAL_PI / 180.;
      for(Curvature_type t : m_settings.automatic_types)
      {
        std::vector<double> values = internal::domain_values(m_state, faces, t, m_seen);
        values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                     values.end());
        if(values.size() < 3) break;
        double largest = 0.;
        for(double v : values) largest = (std::max)(largest, std::abs(v));
        // the 2% and 98% quantiles of `values`, found in place (it is ours)
        const std::size_t last = values.size() - 1;
        const std::size_t low = std::min(last, std::size_t(0.02 * double(last) + 0.5));
        const std::size_t high = std::min(last, std::size_t(0.98 * double(last) + 0.5));
        std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(high), values.end());
        const double upper = values[high];
        std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(low), values.begin() + std::ptrdiff_t(high));
        const double spread = upper - values[low];
        values = std::vector<double>(); // no longer needed during the preview below
        const double floor_curvature = diagonal > 0. ? beta / diagonal : 0.;
        const double floor_value = t == Curvature_type::GAUSSIAN ? floor_curvature * floor_curvature : floor_curvature;
        if(std::getenv("SP_DEBUG")) std::fprintf(stderr, "patch %zu depth %zu faces %zu type %d spread %g floor %g largest %g\n", patch, depth, faces.size(), int(t), spread, floor_value, largest);
        if(spread < (std::max)(floor_value, m_settings.spread_guard_factor * largest)) continue;
        Curvature_histogram h = domain_histogram(faces, t, true);
        if(first) { m_domain_histograms.push_back(h); first = false; }
        if(std::getenv("SP_DEBUG")) { std::fprintf(stderr, "  range [%g %g] peaks", h.minimum, h.maximum); for(auto pk : h.peaks) std::fprintf(stderr, " %g(%zu)", h.centers[pk], h.counts[pk]); std::fprintf(stderr, " sep %g\n", m_peak_separation[std::size_t(t)]); }
        if(h.markers.empty()) continue;
        const G2_preview p = preview(patch, t, h.markers);
        if(std::getenv("SP_DEBUG")) std::fprintf(stderr, "  pieces %zu separability %g\n", p.number_of_sub_patches, separability(p, t));
        if(p.number_of_sub_patches < 2) continue;
        if(separability(p, t) < m_settings.minimum_separability) continue;
        const std::size_t before = m_number_of_patches;
        apply_without_history(p);
        work.emplace_back(patch, depth + 1);
        for(std::size_t i = before; i < m_number_of_patches; ++i) work.emplace_back(i, depth + 1);
        break;
      }
    }
  }

  // Between-piece share of the variance of the face values (Otsu's criterion): near 1 when
  // the pieces have distinct, nearly constant curvatures; 0.75 for a uniform ramp cut in two.
  double separability(const G2_preview& p, Curvature_type type) const
  {
    if(TUNE_ROBUST) return robust_separability(p, type);
    return plain_separability(p, type);
  }
  static inline const bool TUNE_ROBUST = std::getenv("ROBUST_SEP") != nullptr;
  // Robust between-piece share: piece medians against the pieces' median absolute deviations,
  // so that the in-between values at G2 boundaries (smeared by the fits) do not count as spread.
  double robust_separability(const G2_preview& p, Curvature_type type) const
  {
    std::vector<std::vector<double>> piece(p.number_of_sub_patches);
    std::vector<double> all;
    for(std::size_t i = 0; i < p.faces.size(); ++i)
    {
      const double v = internal::face_value(m_state, Index(p.faces[i]), type);
      if(!std::isfinite(v)) continue;
      piece[p.sub_patch[i]].push_back(v);
      all.push_back(v);
    }
    if(all.size() < 2) return 0.;
    const double center = internal::quantile(all, 0.5);
    double between = 0., within = 0.;
    for(std::vector<double>& v : piece)
    {
      if(v.empty()) continue;
      const double m = internal::quantile(v, 0.5);
      for(double& x : v) x = std::abs(x - m);
      const double spread = 1.4826 * internal::quantile(v, 0.5);
      between += double(v.size()) * (m - center) * (m - center);
      within += double(v.size()) * spread * spread;
    }
    return between + within > 0. ? between / (between + within) : 0.;
  }
  double plain_separability(const G2_preview& p, Curvature_type type) const
  {
    std::vector<double> sum(p.number_of_sub_patches, 0.), count(p.number_of_sub_patches, 0.);
    std::vector<double> value(p.faces.size());
    double total = 0., n = 0.;
    for(std::size_t i = 0; i < p.faces.size(); ++i)
    {
      value[i] = internal::face_value(m_state, Index(p.faces[i]), type);
      if(!std::isfinite(value[i])) continue;
      sum[p.sub_patch[i]] += value[i];
      count[p.sub_patch[i]] += 1.;
      total += value[i];
      n += 1.;
    }
    if(n < 2.) return 0.;
    const double mean = total / n;
    double within = 0., all = 0.;
    for(std::size_t i = 0; i < p.faces.size(); ++i)
    {
      if(!std::isfinite(value[i])) continue;
      const double group_mean = sum[p.sub_patch[i]] / count[p.sub_patch[i]];
      within += (value[i] - group_mean) * (value[i] - group_mean);
      all += (value[i] - mean) * (value[i] - mean);
    }
    return all > 0. ? 1. - within / all : 0.;
  }

  double domain_diagonal(const std::vector<Index>& faces) const
  {
    const double inf = std::numeric_limits<double>::infinity();
    internal::Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for(Index f : faces)
      for(std::size_t c = m_state.arrays.face_start[f]; c < m_state.arrays.face_start[f + 1]; ++c)
      {
        const internal::Vec3 p = m_state.arrays.point(m_state.arrays.corner_vertex[c]);
        for(int i = 0; i < 3; ++i) { lo[i] = (std::min)(lo[i], p[i]); hi[i] = (std::max)(hi[i], p[i]); }
      }
    return faces.empty() ? 0. : internal::norm(internal::sub(hi, lo));
  }

  Hybrid_settings m_settings;
  internal::Mesh_state m_state;
  std::vector<Index> m_labels;
  std::vector<std::vector<Index>> m_patch_faces;
  mutable std::vector<Index> m_cluster;
  std::vector<char> m_planar;
  std::size_t m_number_of_patches = 0;
  std::vector<std::pair<Curvature_type, std::vector<double>>> m_patch_markers;
  std::vector<double> m_peak_separation;
  std::vector<Curvature_histogram> m_domain_histograms;
  std::vector<Snapshot> m_undo, m_redo;
  mutable std::vector<char> m_seen;
};

/*!
 * \ingroup PkgSurfacePartitioningRef
 *
 * \brief partitions a polygon mesh into patches along G1 and G2 discontinuities
 * (Algorithm 1 of the paper): G1 partition, optional planar sub-regions, nodal curvatures,
 * local histograms and markers, and G2 region growing.
 *
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam FacePatchIdMap a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and an integral value type
 * \tparam NamedParameters a sequence of named parameters
 *
 * \param pmesh the polygon mesh
 * \param face_patch_id_map receives the final patch of each face, from 0 to n-1, in the order of their smallest face
 * \param np an optional sequence of named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{dihedral_angle_threshold}
 *     \cgalParamDescription{the G1 angle, in degrees (see `g1_partition()`)}
 *     \cgalParamType{`double`, in [0, 180]}
 *     \cgalParamDefault{30}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{use_planar_regions}
 *     \cgalParamDescription{whether planar sub-regions are separated before G2 (see `detect_planar_regions()`); they stay whole}
 *     \cgalParamType{`bool`}
 *     \cgalParamDefault{`false` (the paper makes them optional: they over-segment freeform parts)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{planar_angle_threshold, planar_curvature_threshold, minimum_planar_region_size}
 *     \cgalParamDescription{as for `detect_planar_regions()`; beta also sets the automatic mode's spread guard}
 *     \cgalParamDefault{5, beta / patch diagonal, 10}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{curvature_estimator}
 *     \cgalParamDescription{the nodal curvature estimator}
 *     \cgalParamType{`Curvature_estimator`}
 *     \cgalParamDefault{`Curvature_estimator::QUADRIC`}
 *   \cgalParamNEnd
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
 *   \cgalParamNBegin{peak_concavity_ratio, peak_population_ratio, plateau_tolerance}
 *     \cgalParamDescription{the thresholds of Eq. (2), Eq. (3) and of the plateau rule}
 *     \cgalParamType{`double`, in [0, 1)}
 *     \cgalParamDefault{0.05 each in the single pass (the paper's); 0.01, 0.01, 0.05 in the automatic mode}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_cluster_size, minimum_cluster_ratio}
 *     \cgalParamDescription{clusters below max(size, ratio * faces of the patch) merge into a neighbour}
 *     \cgalParamType{`std::size_t`, `double`}
 *     \cgalParamDefault{1 and 0.05 in the single pass; 20 and 0.01 in the automatic mode}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{user_markers}
 *     \cgalParamDescription{markers given by the user, per G1 patch id: these patches get one pass with these markers}
 *     \cgalParamType{`std::map<std::size_t, std::vector<double>>`}
 *     \cgalParamDefault{none}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_g1_patch_id_map}
 *     \cgalParamDescription{receives the G1 patch of each face}
 *     \cgalParamType{a model of `WritablePropertyMap` with face descriptors as key type and an integral value type}
 *     \cgalParamDefault{not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_is_planar_map}
 *     \cgalParamDescription{receives whether each face lies in a planar region}
 *     \cgalParamType{a model of `WritablePropertyMap` with face descriptors as key type and `bool` as value type}
 *     \cgalParamDefault{not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{patch_parent_output}
 *     \cgalParamDescription{receives the G1 patch of each final patch}
 *     \cgalParamType{`std::reference_wrapper<std::vector<std::size_t>>`}
 *     \cgalParamDefault{not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{histograms_output}
 *     \cgalParamDescription{receives the histograms (with peaks and markers) of the top-level G2 domains}
 *     \cgalParamType{`std::reference_wrapper<std::vector<Curvature_histogram>>`}
 *     \cgalParamDefault{not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{partition_statistics}
 *     \cgalParamDescription{receives the counts of the G1 stage}
 *     \cgalParamType{`std::reference_wrapper<Partition_statistics>`}
 *     \cgalParamDefault{not written}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map, vertex_index_map, face_index_map}
 *     \cgalParamDescription{as for `g1_partition()`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the number of patches
 * \throws Invalid_input on invalid input
 */
template <typename PolygonMesh, typename FacePatchIdMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t hybrid_partition(const PolygonMesh& pmesh, FacePatchIdMap face_patch_id_map,
                             const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::get_parameter_reference;
  using parameters::is_default_parameter;
  internal::check_face_id_map<FacePatchIdMap>();
  Hybrid_partitioner partitioner(pmesh, np);
  internal::write_face_values(pmesh, np, face_patch_id_map, partitioner.face_patches());

  if constexpr(!is_default_parameter<NamedParameters, internal_np::face_g1_patch_id_t>::value)
    internal::write_face_values(pmesh, np, get_parameter(np, internal_np::face_g1_patch_id), partitioner.face_g1_patches());
  if constexpr(!is_default_parameter<NamedParameters, internal_np::face_is_planar_t>::value)
    internal::write_face_values(pmesh, np, get_parameter(np, internal_np::face_is_planar), partitioner.face_is_planar());
  if constexpr(!is_default_parameter<NamedParameters, internal_np::patch_parent_output_t>::value)
  {
    std::vector<std::size_t>& parents = get_parameter_reference(np, internal_np::patch_parent_output);
    parents.assign(partitioner.number_of_patches(), 0);
    for(std::size_t f = 0; f < partitioner.number_of_faces(); ++f)
      parents[partitioner.face_patches()[f]] = partitioner.face_g1_patches()[f];
  }
  if constexpr(!is_default_parameter<NamedParameters, internal_np::histograms_output_t>::value)
    get_parameter_reference(np, internal_np::histograms_output) = partitioner.domain_histograms();
  if constexpr(!is_default_parameter<NamedParameters, internal_np::partition_statistics_t>::value)
    get_parameter_reference(np, internal_np::partition_statistics) = partitioner.statistics();
  return partitioner.number_of_patches();
}

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_HYBRID_PARTITION_H

