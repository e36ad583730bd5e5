// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Paper section 2.1 (optional step after G1): planar sub-regions, found by a second round
// of breadth-first searches inside each G1 patch with a smaller angle beta, and an element
// curvature threshold that keeps low-curvature regions from being taken for planes.

#ifndef CGAL_SURFACE_PARTITIONING_PLANAR_REGIONS_H
#define CGAL_SURFACE_PARTITIONING_PLANAR_REGIONS_H

#include <CGAL/Surface_partitioning/parameters.h>
#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/vertex_curvatures.h>
#include <CGAL/Surface_partitioning/internal/region_growing.h>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Planar_settings
{
  double angle_degrees = 5.;        // beta (paper default)
  double curvature_threshold = -1.; // negative: beta (radians) / the patch's bounding-box diagonal
  std::size_t minimum_size = 10;    // faces
};

// Element curvature (manual, section 2 "Planar sub-regions"): the mean over the face's nodes of max(|k1|, |k2|), read
// from the records of the face's corners. Infinite when no node has a valid record.
inline void element_curvatures(const Face_graph_arrays& a, const Patch_curvatures& curv,
                               const std::vector<std::uint32_t>& corner_record, std::vector<double>& out)
{
  out.assign(a.number_of_faces, std::numeric_limits<double>::infinity());
  for(Index f = 0; f < a.number_of_faces; ++f)
  {
    double sum = 0.;
    int n = 0;
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Curvature_record* r = &curv.records()[corner_record[c]];
      if(!r->valid) continue;
      sum += (std::max)(std::abs(r->k1), std::abs(r->k2));
      ++n;
    }
    if(n > 0) out[f] = sum / n;
  }
}

// Bounding-box diagonal of each patch.
inline std::vector<double> patch_diagonals(const Face_graph_arrays& a, const std::vector<Index>& patch,
                                           std::size_t number_of_patches)
{
  std::vector<Bounding_box> box(number_of_patches);
  for(Index f = 0; f < a.number_of_faces; ++f)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c) box[patch[f]].add(a.point(a.corner_vertex[c]));
  std::vector<double> d(number_of_patches, 0.);
  for(std::size_t p = 0; p < number_of_patches; ++p) d[p] = box[p].diagonal();
  return d;
}

// Grows planar regions inside the patches; region[f] is the region id of f (0..n-1, in the
// order of their seeds) or NO_FACE. Returns n.
inline std::size_t planar_regions_on_arrays(const Face_graph_arrays& a, const std::vector<Vec3>& normals,
                                            const std::vector<double>& areas, const std::vector<Index>& patch,
                                            std::size_t number_of_patches, const Patch_curvatures& curv,
                                            const std::vector<std::uint32_t>& corner_record,
                                            const Planar_settings& settings, std::vector<Index>& region)
{
  const std::size_t nf = a.number_of_faces;
  const double beta = settings.angle_degrees * CGAL_PI / 180.;
  const double cos_beta = std::cos(beta) - 1e-12;
  std::vector<double> kappa_face;
  element_curvatures(a, curv, corner_record, kappa_face);
  std::vector<double> kappa_patch(number_of_patches, settings.curvature_threshold);
  if(settings.curvature_threshold < 0.)
  {
    const std::vector<double> diag = patch_diagonals(a, patch, number_of_patches);
    for(std::size_t p = 0; p < number_of_patches; ++p) kappa_patch[p] = diag[p] > 0. ? beta / diag[p] : 0.;
  }

  region.assign(nf, NO_FACE);
  std::vector<char> tried(nf, 0);
  std::vector<Index> queue;
  std::size_t n = 0;
  for(Index seed = 0; seed < nf; ++seed)
  {
    if(region[seed] != NO_FACE || tried[seed] || is_degenerate(normals[seed])) continue;
    const Index p = patch[seed];
    if(!(kappa_face[seed] <= kappa_patch[p])) continue;
    const Index id = static_cast<Index>(n);
    Vec3 sum = scale(normals[seed], areas[seed]); // the region's area-weighted normal, as it grows
    grow_faces(a, region, seed, id, [&](Index f, std::size_t, Index g) {
      if(patch[g] != p || is_degenerate(normals[g]) || !(kappa_face[g] <= kappa_patch[p])) return false;
      // both tests of the manual (section 2 "Planar sub-regions"): the neighbour, and the region's mean normal (no drift)
      if(dot(normals[f], normals[g]) < cos_beta || dot(normalized(sum), normals[g]) < cos_beta) return false;
      sum = add(sum, scale(normals[g], areas[g]));
      return true;
    }, queue);
    if(queue.size() >= settings.minimum_size) { ++n; continue; }
    for(Index f : queue) { region[f] = NO_FACE; tried[f] = 1; } // too small: never a seed again
  }
  return n;
}

template <typename NamedParameters>
Planar_settings planar_settings_from(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Planar_settings s;
  s.angle_degrees = checked_angle(choose_parameter(get_parameter(np, internal_np::planar_angle_threshold), s.angle_degrees),
                                  "planar_angle_threshold");
  s.curvature_threshold = choose_parameter(get_parameter(np, internal_np::planar_curvature_threshold), s.curvature_threshold);
  if(std::isnan(s.curvature_threshold))
    throw Invalid_input("planar_curvature_threshold must be a number");
  s.minimum_size = choose_parameter(get_parameter(np, internal_np::minimum_planar_region_size), s.minimum_size);
  if(s.minimum_size == 0) s.minimum_size = 1;
  return s;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningRef
 *
 * \brief finds the planar sub-regions of each patch (paper, section 2.1), without ever
 * crossing a patch boundary.
 *
 * Regions grow breadth-first from seed faces. A neighbour B of a region face A joins when
 * the angle between the normals of A and B, and the angle between B and the region's
 * area-weighted mean normal, are both at most `planar_angle_threshold` (so a region cannot
 * drift along a slowly curving surface), and when the element curvature of B, the mean
 * over its nodes of max(|k1|, |k2|) (nodal curvatures of `estimate_patch_vertex_curvatures()`
 * with the same named parameters), is at most `planar_curvature_threshold`. Regions smaller than
 * `minimum_planar_region_size` are dropped.
 *
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam FacePatchIdMap a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and an integral value type
 * \tparam FacePlanarRegionMap a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and an integral value type
 * \tparam NamedParameters a sequence of named parameters
 *
 * \param pmesh the polygon mesh
 * \param face_patch_id_map the patch of each face, for example from `g1_partition()`
 * \param face_planar_region_map receives the planar region of each face, from 0 to n-1, or
 *        the largest value of its value type for faces in no planar region
 * \param np an optional sequence of named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{planar_angle_threshold}
 *     \cgalParamDescription{the angle beta, in degrees}
 *     \cgalParamType{`double`, in [0, 180]}
 *     \cgalParamDefault{5 (the paper's)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{planar_curvature_threshold}
 *     \cgalParamDescription{the largest element curvature of a planar face, in inverse length units}
 *     \cgalParamType{`double`}
 *     \cgalParamDefault{beta in radians divided by the bounding-box diagonal of the face's patch}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_planar_region_size}
 *     \cgalParamDescription{the smallest number of faces of a planar region}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{10}
 *   \cgalParamNEnd
  *   \cgalParamNBegin{dihedral_angle_threshold}
 *     \cgalParamDescription{the crease angle of the curvature estimation, in degrees (see `estimate_patch_vertex_curvatures()`)}
 *     \cgalParamType{`double`, in [0, 180]}
 *     \cgalParamDefault{30}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{curvature_estimator}
 *     \cgalParamDescription{the nodal curvature estimator of the element curvature}
 *     \cgalParamType{`Curvature_estimator`}
 *     \cgalParamDefault{`Curvature_estimator::QUADRIC`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_fit_points}
 *     \cgalParamDescription{see `estimate_patch_vertex_curvatures()`}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{6 for the degree-2 estimators, 18 for the degree-4 ones}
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
 * \returns the number of planar regions
 * \throws Invalid_input on an empty mesh, a non-finite coordinate or a parameter out of range
 */
template <typename PolygonMesh, typename FacePatchIdMap, typename FacePlanarRegionMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t detect_planar_regions(const PolygonMesh& pmesh, FacePatchIdMap face_patch_id_map,
                                  FacePlanarRegionMap face_planar_region_map,
                                  const NamedParameters& np = parameters::default_values())
{
  internal::check_face_id_map<FacePlanarRegionMap>();
  const internal::Planar_settings settings = internal::planar_settings_from(np);
  internal::Mesh_state st;
  internal::build_state_from_patches<CGAL::Parallel_if_available_tag>(pmesh, face_patch_id_map, np, st);
  std::vector<internal::Index> region;
  const std::size_t n = internal::planar_regions_on_arrays(st.arrays, st.normals, st.areas, st.g1, st.number_of_g1_patches,
                                                           st.curvatures, st.corner_record, settings, region);

  typedef typename boost::property_traits<FacePlanarRegionMap>::value_type Value;
  std::vector<Value> values(region.size());
  for(std::size_t f = 0; f < region.size(); ++f)
    values[f] = region[f] == internal::NO_FACE ? (std::numeric_limits<Value>::max)() : static_cast<Value>(region[f]);
  internal::write_face_values(pmesh, np, face_planar_region_map, values);
  return n;
}

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_PLANAR_REGIONS_H
