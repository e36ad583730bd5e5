// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Paper section 2.2, the G2 partition (Algorithm 1, step 2), on every G1 patch:
//   - the settings of every mode                               (g2_settings.h)
//   - region growing by directional curvature, Algorithm 2.2   (g2_region_growing.h)
//   - the automatic mode's policy, beyond the paper            (g2_automatic.h)
// run_g2_stage() below reads as the step: per domain, the user's markers, the paper's single
// pass or the automatic mode; then the split at creases. g2_partition() is the free function.

#ifndef CGAL_SURFACE_PARTITIONING_G2_PARTITION_H
#define CGAL_SURFACE_PARTITIONING_G2_PARTITION_H

#include <CGAL/Surface_partitioning/g2_settings.h>
#include <CGAL/Surface_partitioning/g2_region_growing.h>
#include <CGAL/Surface_partitioning/g2_automatic.h>
#include <CGAL/Surface_partitioning/vertex_curvatures.h>
#include <CGAL/Surface_partitioning/internal/mesh_state.h>
#include <CGAL/Surface_partitioning/internal/region_growing.h>

#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Splits every patch into its connected components across the barriers: a crease that closes
// a loop with other boundaries separates patches even where no marker splits the curvature
// (two planes meeting at a shallow crease have one curvature). A border of two G1 patches
// that the automatic merge crossed (merge_across_creases) joins its two sides, and so does a
// crease inside a G1 patch that the automatic mode crossed (Patch_set::creases_crossed).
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
      grow_faces</*accept_first=*/true>(a, component, seed, n, [&](Index f, std::size_t c, Index g) {
        return (!st.barrier_corner[c] || st.g1[g] != st.g1[f] ||
                std::binary_search(patches.creases_crossed.begin(), patches.creases_crossed.end(), c)) &&
               patches.labels[g] == p;
      }, queue);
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
// else the single pass or the automatic mode (g2_automatic.h); then, but for G2_mode::OFF,
// the split at creases, and ids in the order of the smallest face. `peak_separation` is
// automatic_peak_separations()'s (the partitioner keeps it).
inline void run_g2_stage(const Mesh_state& st, const G2_settings& s, const Per_curvature_type<double>& peak_separation,
                         Patch_set& patches, std::size_t first_domain, std::vector<Curvature_histogram>& domain_histograms,
                         G2_scratch& scratch)
{
  if(s.mode == G2_mode::AUTOMATIC)
    automatic_g2_partition(st, s, peak_separation, patches, first_domain, domain_histograms, scratch);
  else
    for(std::size_t d = first_domain, domains = patches.size(); d < domains; ++d)
    {
      const auto user = user_markers_of_domain(st, s, patches, d);
      if(user != s.user_markers.end()) split_by_user_markers(st, s, patches, d, user->second, scratch);
      else if(s.mode == G2_mode::SINGLE)
      {
        Curvature_histogram h = patch_histogram(st, patches.faces[d], s.type, s, 0., scratch);
        domain_histograms.push_back(h);
        if(!h.markers.empty()) patches.apply(preview_split(st, patches, d, s.type, h.markers, s.rules, scratch));
      }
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
  G2_settings settings = internal::g2_settings_from(np);
  settings.automatic.merge_across_creases = false; // the given G1 patches' borders stay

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
