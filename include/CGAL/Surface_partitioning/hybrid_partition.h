// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Algorithm 1, hybrid surface partitioning, end to end (Hybrid_partitioner::run_algorithm_1
// reads like it):
//   1. automatic partitioning by G1 discontinuity        (g1_partition.h)
//   2. partitioning by G2 discontinuity:
//      nodal curvatures per G1 patch                     (vertex_curvatures.h)
//      optional planar sub-regions                       (planar_regions.h)
//      local histograms and markers, Algorithm 2.1       (curvature_histogram.h)
//      region growing, Algorithm 2.2                     (g2_region_growing.h)
//      and the automatic mode, beyond the paper          (g2_automatic.h; both run by g2_partition.h)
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
#include <array>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief all settings of the pipeline; read from named parameters by `Hybrid_partitioner`.
 * The G2 settings are those of `g2_partition()`.
 */
struct Hybrid_settings : G2_settings
{
  double dihedral_angle_threshold = internal::default_dihedral_angle_threshold; ///< G1 threshold, degrees; also the crease angle (see `g2_partition()`)
  bool use_planar_regions = false;              ///< run the planar sub-region step
  double planar_angle_threshold = 5.;           ///< beta, degrees
  double planar_curvature_threshold = -1.;      ///< negative: beta / the patch diagonal
  std::size_t minimum_planar_region_size = 10;  ///< smaller planar regions are dropped
  Curvature_estimator estimator = Curvature_estimator::QUADRIC; ///< nodal curvature estimator
  std::size_t minimum_fit_points = 0;           ///< 0: the estimator's default (see `estimate_patch_vertex_curvatures()`)
  /// called with the name of each stage of Algorithm 1 as it starts ("G1", "curvatures",
  /// "planar", "G2") and with "done" at the end: for progress displays; empty: not called
  std::function<void(const char*)> stage_callback;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <typename NamedParameters>
Hybrid_settings hybrid_settings_from(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Hybrid_settings s;
  static_cast<G2_settings&>(s) = g2_settings_from(np);
  s.dihedral_angle_threshold = checked_angle(
    choose_parameter(get_parameter(np, internal_np::dihedral_angle_threshold), s.dihedral_angle_threshold),
    "dihedral_angle_threshold");
  s.use_planar_regions = choose_parameter(get_parameter(np, internal_np::use_planar_regions), s.use_planar_regions);
  const Planar_settings ps = planar_settings_from(np);
  s.planar_angle_threshold = ps.angle_degrees;
  s.planar_curvature_threshold = ps.curvature_threshold;
  s.minimum_planar_region_size = ps.minimum_size;
  s.estimator = choose_parameter(get_parameter(np, internal_np::curvature_estimator), s.estimator);
  s.minimum_fit_points = choose_parameter(get_parameter(np, internal_np::minimum_fit_points), s.minimum_fit_points);
  s.stage_callback = choose_parameter(get_parameter(np, internal_np::stage_callback), s.stage_callback);
  return s;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief what a report says about one patch (see `Hybrid_partitioner::patch_summaries()`).
 */
struct Patch_summary
{
  std::size_t number_of_faces = 0; ///< faces of the patch
  double area = 0.;                ///< their area
  std::size_t g1_patch = 0;        ///< the G1 patch it lies in
  bool planar = true;              ///< all its faces lie in planar regions
  Curvature_type curvature = Curvature_type::MEAN; ///< the curvature type of the markers that made it
  std::vector<double> markers;     ///< those markers (empty when none)
  Patch_surface surface;           ///< its surface type and fitted primitive
};

/*!
 * \ingroup PkgSurfacePartitioningRef
 *
 * \brief the stateful partitioner for interactive use (paper, section 2.2.2 item 4), in
 * the style of geometry-central's solvers.
 *
 * The constructor runs Algorithm 1 once: G1 partition, nodal curvatures, optional planar
 * regions, and the G2 stage chosen by `g2_mode`. Afterwards, the histogram of any patch for
 * any curvature type, and a preview of a patch split by any markers, cost only that patch's
 * work. Faces are addressed by their index in the face index map.
 *
 * Thread safety: the const functions share scratch arrays, so one partitioner serves one
 * thread at a time (the interactive tool guards its partitioner with a mutex); distinct
 * partitioners are independent.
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
    run_algorithm_1();
    m_settings.stage_callback = nullptr; // it may refer to the caller's locals
  }

  /*!
   * runs Algorithm 1 like the constructor above, on a mesh that the caller hands over
   * (`std::move(mesh)`): the partitioner copies what it needs, then destroys `pmesh`'s
   * contents, which leaves it empty, before the stages that use the most memory. Nothing of the
   * partitioner needs the mesh afterwards. For callers that only want the labels: the tool's
   * `partition` without a `.vtu` output frees the `Surface_mesh` of a 2M-face part (about
   * 130 MB) this way before the curvature stage.
   * \throws Invalid_input on invalid input
   */
  template <typename PolygonMesh, typename NamedParameters = parameters::Default_named_parameters,
            typename = std::enable_if_t<!std::is_reference<PolygonMesh>::value && !std::is_const<PolygonMesh>::value>>
  explicit Hybrid_partitioner(PolygonMesh&& pmesh, const NamedParameters& np = parameters::default_values())
    : m_settings(internal::hybrid_settings_from(np))
  {
    internal::build_arrays_from_parameters(pmesh, np, m_state.arrays);
    { const PolygonMesh released(std::move(pmesh)); } // the moved-to local frees the contents now
    pmesh = PolygonMesh();                             // and the moved-from mesh is a plain empty one
    run_algorithm_1();
    m_settings.stage_callback = nullptr;
  }

  /// the settings in use
  const Hybrid_settings& settings() const { return m_settings; }
  /// the number of faces
  std::size_t number_of_faces() const { return m_state.arrays.number_of_faces; }
  /// the current number of patches
  std::size_t number_of_patches() const { return m_patches.size(); }
  /// the current patch of each face
  const std::vector<Index>& face_patches() const { return m_patches.labels; }
  /// the G1 patch of each face
  const std::vector<Index>& face_g1_patches() const { return m_state.g1; }
  /// the number of G1 patches
  std::size_t number_of_g1_patches() const { return m_state.number_of_g1_patches; }
  /// whether each face lies in a planar region
  const std::vector<char>& face_is_planar() const { return m_planar; }
  /// the area of each face (from its Newell normal; 0 for degenerate faces)
  const std::vector<double>& face_areas() const { return m_state.areas; }
  /// the counts of the G1 stage
  const Partition_statistics& statistics() const { return m_statistics; }
  /// the nodal curvature records, per (vertex, G1 patch), and per side of an open crease
  const Patch_curvatures& curvatures() const { return m_state.curvatures; }
  /// the G1 patch each current patch lies in: of its smallest face, where the automatic merge
  /// joined patches across chord kinks that G1 saw (`G2_automatic_settings::merge_across_creases`)
  std::size_t parent_g1_patch(std::size_t patch) const { check_patch(patch); return m_state.g1[m_patches.faces[patch].front()]; }
  /// the curvature type and markers that made each current patch (empty when none)
  const std::vector<double>& patch_markers(std::size_t patch) const { check_patch(patch); return m_patches.markers[patch].second; }
  /// the curvature type of those markers
  Curvature_type patch_marker_type(std::size_t patch) const { check_patch(patch); return m_patches.markers[patch].first; }
  /// the faces of a patch, in increasing order
  std::vector<std::size_t> faces_of(std::size_t patch) const
  {
    check_patch(patch);
    return std::vector<std::size_t>(m_patches.faces[patch].begin(), m_patches.faces[patch].end());
  }

  /*!
   * the local histogram of the nodal values of `type` on `patch`, with its automatic
   * markers (Algorithm 2.1 with the thresholds of the current mode).
   */
  Curvature_histogram histogram(std::size_t patch, Curvature_type type) const
  {
    check_patch(patch);
    return internal::patch_histogram(m_state, m_patches.faces[patch], type, m_settings,
                                     m_peak_separation[std::size_t(type)], m_scratch);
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
    return internal::preview_split(m_state, m_patches, patch, type, markers, m_settings.rules, m_scratch);
  }

  /// replaces the preview's patch by its sub-patches: sub-patch 0 keeps the patch id, the
  /// others get new ids at the end. Clears the redo history.
  void apply(const G2_preview& p)
  {
    check_patch(p.patch);
    if(p.faces.size() != p.sub_patch.size() || p.faces.size() != m_patches.faces[p.patch].size())
      throw Invalid_input("the preview does not match the current patches (made before another apply?)");
    for(std::size_t s : p.sub_patch)
      if(s >= p.number_of_sub_patches) throw Invalid_input("malformed preview: sub-patch id out of range");
    for(std::size_t f : p.faces)
      if(f >= m_patches.labels.size() || m_patches.labels[f] != p.patch)
        throw Invalid_input("the preview does not match the current patches");
    m_undo.push_back(m_patches);
    m_redo.clear();
    m_patches.apply(p);
  }

  /// undoes the last `apply()`; returns false if there is nothing to undo
  bool undo() { return step_history(m_undo, m_redo); }
  /// redoes the last undone `apply()`; returns false if there is nothing to redo
  bool redo() { return step_history(m_redo, m_undo); }

  /// renumbers the patches in the order of their smallest face (what `hybrid_partition()` returns)
  void renumber() { m_patches.renumber(); }

  /// the surface type and fitted primitive of a patch (beyond the paper; see `Patch_surface`)
  Patch_surface surface(std::size_t patch) const
  {
    check_patch(patch);
    return internal::classify_patch(m_state, m_patches.faces[patch]);
  }

  /// per face, the mean of the valid nodal values of `type` at its corners, each taken in the
  /// face's G1 patch and on its side of an open crease; NaN for a face without one
  std::vector<double> face_curvatures(Curvature_type type) const
  {
    std::vector<double> out(number_of_faces());
    for(std::size_t f = 0; f < out.size(); ++f) out[f] = internal::face_value(m_state, Index(f), type);
    return out;
  }

  /// the edges that bound G1 patches (borders and G1 discontinuities), each once, as pairs of
  /// vertex indices (of the vertex index map) in the order of the faces
  std::vector<std::array<std::size_t, 2>> g1_boundary_edges() const
  {
    const internal::Face_graph_arrays& a = m_state.arrays;
    std::vector<std::array<std::size_t, 2>> out;
    for(Index f = 0; f < a.number_of_faces; ++f)
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
      {
        const Index g = a.corner_neighbor[c];
        if(g != internal::NO_FACE && (g < f || m_state.g1[g] == m_state.g1[f])) continue; // once, and bounding only
        out.push_back({{a.corner_vertex[c], a.corner_vertex[internal::next_corner(a, f, c)]}});
      }
    return out;
  }

  /// per current patch, its faces, area, parent G1 patch, markers and surface (what the
  /// tool's report and the interactive page show)
  std::vector<Patch_summary> patch_summaries() const
  {
    std::vector<Patch_summary> out(number_of_patches());
    for(std::size_t f = 0; f < m_patches.labels.size(); ++f)
    {
      Patch_summary& p = out[m_patches.labels[f]];
      ++p.number_of_faces;
      p.area += m_state.areas[f];
      if(!m_planar[f]) p.planar = false;
    }
    for(std::size_t p = 0; p < out.size(); ++p)
    {
      out[p].g1_patch = parent_g1_patch(p);
      out[p].curvature = patch_marker_type(p);
      out[p].markers = patch_markers(p);
      out[p].surface = surface(p);
    }
    return out;
  }

  /// the histograms computed on the top-level G2 domains, with their markers
  const std::vector<Curvature_histogram>& domain_histograms() const { return m_domain_histograms; }

private:
  // Algorithm 1.
  void run_algorithm_1()
  {
    announce("G1");
    partition_by_g1_discontinuity();          // step 1
    announce("curvatures");
    estimate_nodal_curvatures();              // step 2.2.1 (before the planar step, which reads them)
    if(m_settings.use_planar_regions) announce("planar");
    const std::size_t number_of_planar = separate_planar_regions(); // step 1, optional
    announce("G2");
    partition_by_g2_discontinuity(number_of_planar);                // step 2.2.2-2.2.3
    announce("done");
  }

  void announce(const char* stage) const
  {
    if(m_settings.stage_callback) m_settings.stage_callback(stage);
  }

  void partition_by_g1_discontinuity()
  {
    internal::Mesh_state& st = m_state;
    internal::compute_newell_normals<CGAL::Parallel_if_available_tag>(st.arrays, st.normals, &st.areas);
    st.number_of_g1_patches = internal::g1_partition_on_arrays(st.arrays, st.normals, m_settings.dihedral_angle_threshold,
                                                               st.g1, m_statistics, &st.barrier_corner);
  }

  void estimate_nodal_curvatures()
  {
    internal::estimate_curvatures_without_crossing_creases(
      m_state, m_settings.dihedral_angle_threshold,
      internal::estimator_settings(m_settings.estimator, m_settings.minimum_fit_points));
  }

  // The planar regions get ids 0..n-1 in `m_planar_region`; returns n.
  std::size_t separate_planar_regions()
  {
    const internal::Mesh_state& st = m_state;
    const std::size_t nf = st.arrays.number_of_faces;
    m_planar_region.assign(nf, internal::NO_FACE);
    m_planar.assign(nf, 0);
    if(!m_settings.use_planar_regions) return 0;
    internal::Planar_settings ps;
    ps.angle_degrees = m_settings.planar_angle_threshold;
    ps.curvature_threshold = m_settings.planar_curvature_threshold;
    ps.minimum_size = m_settings.minimum_planar_region_size;
    const std::size_t n = internal::planar_regions_on_arrays(st.arrays, st.normals, st.areas, st.g1,
                                                             st.number_of_g1_patches, st.curvatures, st.corner_record,
                                                             ps, m_planar_region);
    for(std::size_t f = 0; f < nf; ++f) m_planar[f] = m_planar_region[f] != internal::NO_FACE;
    return n;
  }

  void partition_by_g2_discontinuity(std::size_t number_of_planar)
  {
    internal::build_g2_domains(m_state, m_planar_region, number_of_planar, m_patches);
    std::vector<Index>().swap(m_planar_region); // released before the G2 stage, which peaks the memory
    m_scratch.resize(m_state);
    m_peak_separation = internal::automatic_peak_separations(m_state, m_settings);
    internal::run_g2_stage(m_state, m_settings, m_peak_separation, m_patches, number_of_planar, m_domain_histograms, m_scratch);
  }

  bool step_history(std::vector<internal::Patch_set>& from, std::vector<internal::Patch_set>& to)
  {
    if(from.empty()) return false;
    to.push_back(std::move(m_patches));
    m_patches = std::move(from.back());
    from.pop_back();
    return true;
  }

  void check_patch(std::size_t patch) const
  {
    if(patch >= m_patches.size())
      throw Invalid_input("patch " + std::to_string(patch) + " does not exist (there are " +
                          std::to_string(m_patches.size()) + " patches)");
  }

  Hybrid_settings m_settings;
  internal::Mesh_state m_state;
  Partition_statistics m_statistics;
  internal::Patch_set m_patches;
  std::vector<Index> m_planar_region;
  std::vector<char> m_planar;
  Per_curvature_type<double> m_peak_separation{};
  std::vector<Curvature_histogram> m_domain_histograms;
  std::vector<internal::Patch_set> m_undo, m_redo;
  mutable internal::G2_scratch m_scratch; // see the class's thread-safety note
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
 *     \cgalParamDescription{the G1 angle, in degrees (see `g1_partition()`); also the crease angle of `g2_partition()`}
 *     \cgalParamType{`double`, in [0, 180]}
 *     \cgalParamDefault{30}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{use_planar_regions}
 *     \cgalParamDescription{whether planar sub-regions are separated before G2 (see `detect_planar_regions()`); they stay whole}
 *     \cgalParamType{`bool`}
 *     \cgalParamDefault{`false` (the paper makes them optional: they over-segment freeform parts)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{planar_angle_threshold}
 *     \cgalParamDescription{beta of `detect_planar_regions()`, in degrees; also the automatic mode's flatness guard (see `g2_partition()`)}
 *     \cgalParamType{`double`, in [0, 180]}
 *     \cgalParamDefault{5}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{planar_curvature_threshold}
 *     \cgalParamDescription{the element-curvature threshold of `detect_planar_regions()`}
 *     \cgalParamType{`double`; negative means beta / the patch's bounding-box diagonal}
 *     \cgalParamDefault{-1}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_planar_region_size}
 *     \cgalParamDescription{planar regions with fewer faces are dropped}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{10}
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
 *     \cgalParamDefault{1 in the single pass; 5 in the automatic mode}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_cluster_ratio}
 *     \cgalParamDescription{see `minimum_cluster_size`}
 *     \cgalParamType{`double`, in [0, 1]}
 *     \cgalParamDefault{0.05 in the single pass (the paper's 5 %); 0 in the automatic mode}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{g2_automatic_settings}
 *     \cgalParamDescription{every number of the automatic mode at once (experiments, tuning); the named parameters of single fields, given too, override theirs}
 *     \cgalParamType{`G2_automatic_settings`, each field in the range it documents}
 *     \cgalParamDefault{`G2_automatic_settings()`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_primitive_residual}
 *     \cgalParamDescription{the automatic mode's guard 3: a split whose pieces' mean relative RMS residual to their best primitives is at most this is kept even when its curvatures overlap (see `G2_automatic_settings`)}
 *     \cgalParamType{`double`, >= 0}
 *     \cgalParamDefault{0.01}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_merge_residual}
 *     \cgalParamDescription{the automatic mode's primitive tolerance, in mean edge lengths: neighbours merge when each lies within it of their union's primitive, and a patch counts as lying on one primitive within it}
 *     \cgalParamType{`double`, >= 0}
 *     \cgalParamDefault{0.07}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{primitive_growth_tolerance}
 *     \cgalParamDescription{the automatic mode's growth of primitives into misfits takes faces whose nodes lie within this many mean edge lengths of the primitive}
 *     \cgalParamType{`double`, >= 0}
 *     \cgalParamDefault{0.1}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_fit_points}
 *     \cgalParamDescription{see `estimate_patch_vertex_curvatures()`}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{6 for the degree-2 estimators, 18 for the degree-4 ones}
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
 *     \cgalParamDescription{receives the G1 patch of each final patch (of its smallest face: see `Hybrid_partitioner::parent_g1_patch()`)}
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
 *   \cgalParamNBegin{stage_callback}
 *     \cgalParamDescription{called with the name of each stage as it starts: "G1", "curvatures", "planar" (with `use_planar_regions`), "G2", then "done"; for progress displays}
 *     \cgalParamType{a callable `void(const char*)`}
 *     \cgalParamDefault{not called}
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
    for(std::size_t p = 0; p < parents.size(); ++p) parents[p] = partitioner.parent_g1_patch(p);
  }
  if constexpr(!is_default_parameter<NamedParameters, internal_np::histograms_output_t>::value)
    get_parameter_reference(np, internal_np::histograms_output) = partitioner.domain_histograms();
  if constexpr(!is_default_parameter<NamedParameters, internal_np::partition_statistics_t>::value)
    get_parameter_reference(np, internal_np::partition_statistics) = partitioner.statistics();
  return partitioner.number_of_patches();
}

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the pipeline's options as plain values, for programs that read them at run time (a
 * command line, a form, Python keywords): `make_hybrid_partitioner()` turns them into named
 * parameters. The command-line tool, its interactive server and the Python module use it.
 */
struct Partition_options
{
  double g1_angle = internal::default_dihedral_angle_threshold; ///< `dihedral_angle_threshold`, degrees
  bool planar = false;                                          ///< `use_planar_regions`
  double planar_angle = 5.;                                     ///< `planar_angle_threshold`, degrees
  G2_mode g2 = G2_mode::AUTOMATIC;                              ///< `g2_mode`
  /// `curvature_type`; false: the default (the automatic mode tries its types in turn)
  bool curvature_given = false;
  Curvature_type curvature = Curvature_type::MEAN;              ///< see `curvature_given`
  std::size_t bins = 50;                                        ///< `number_of_bins`
  std::map<std::size_t, std::vector<double>> markers;           ///< `user_markers`, per G1 patch id
  Curvature_estimator estimator = Curvature_estimator::QUADRIC; ///< `curvature_estimator`
  std::function<void(const char*)> stage_callback;              ///< `stage_callback`; empty: none
};

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief runs Algorithm 1 on `mesh` with `options` (see `Partition_options`), and checks that
 * the G1 patches its markers name exist.
 * \tparam MeshArgument `const PolygonMesh&`, or `PolygonMesh` moved in (see the constructors of `Hybrid_partitioner`)
 * \throws Invalid_input on invalid input, or markers for a G1 patch that does not exist
 */
template <typename MeshArgument>
Hybrid_partitioner make_hybrid_partitioner(MeshArgument&& mesh, const Partition_options& options)
{
  const auto np = parameters::dihedral_angle_threshold(options.g1_angle)
                    .use_planar_regions(options.planar)
                    .planar_angle_threshold(options.planar_angle)
                    .curvature_estimator(options.estimator)
                    .g2_mode(options.g2)
                    .number_of_bins(options.bins)
                    .user_markers(options.markers)
                    .stage_callback(options.stage_callback);
  // an explicit curvature type restricts the automatic mode to it: a named parameter given or not
  Hybrid_partitioner partitioner = options.curvature_given
                                     ? Hybrid_partitioner(std::forward<MeshArgument>(mesh), np.curvature_type(options.curvature))
                                     : Hybrid_partitioner(std::forward<MeshArgument>(mesh), np);
  for(const auto& m : options.markers)
    if(m.first >= partitioner.number_of_g1_patches())
      throw Invalid_input("markers name G1 patch " + std::to_string(m.first) + " but there are " +
                          std::to_string(partitioner.number_of_g1_patches()));
  return partitioner;
}

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_HYBRID_PARTITION_H

