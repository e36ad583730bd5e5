// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters of the package, one line each:
//   X(tag type, tag value, function name)
// Tag, chaining member and free function are generated from this list by
// <CGAL/Surface_partitioning/parameters.h>. Add new parameters here only, and never
// reuse a name from CGAL's own list (CGAL 5.5.1 and 6.x): a CGAL-named parameter
// would then be silently read by the wrong function.
// No include guard: this file is an X-macro list.

#define CGAL_SURFACE_PARTITIONING_NAMED_PARAMETERS(X)                                          \
  /* G1 partition (paper section 2.1) */                                                      \
  X(dihedral_angle_threshold_t, dihedral_angle_threshold, dihedral_angle_threshold)           \
  X(edge_is_feature_t, edge_is_feature, edge_is_feature_map)                                  \
  X(partition_statistics_t, partition_statistics, partition_statistics)                       \
  /* planar sub-regions (paper section 2.1) */                                                \
  X(planar_angle_threshold_t, planar_angle_threshold, planar_angle_threshold)                 \
  X(planar_curvature_threshold_t, planar_curvature_threshold, planar_curvature_threshold)     \
  X(minimum_planar_region_size_t, minimum_planar_region_size, minimum_planar_region_size)     \
  /* nodal curvatures (paper section 2.2.1) */                                                \
  X(curvature_estimator_t, curvature_estimator, curvature_estimator)                          \
  X(minimum_fit_points_t, minimum_fit_points, minimum_fit_points)                             \
  /* histograms and markers (paper section 2.2.2, Algorithm 2.1) */                           \
  X(curvature_type_t, curvature_type, curvature_type)                                         \
  X(number_of_bins_t, number_of_bins, number_of_bins)                                         \
  X(peak_concavity_ratio_t, peak_concavity_ratio, peak_concavity_ratio)                       \
  X(peak_population_ratio_t, peak_population_ratio, peak_population_ratio)                    \
  X(plateau_tolerance_t, plateau_tolerance, plateau_tolerance)                                \
  /* G2 partition (paper section 2.2.3, Algorithm 2.2) and the pipeline (Algorithm 1) */      \
  X(g2_mode_t, g2_mode, g2_mode)                                                              \
  X(minimum_cluster_ratio_t, minimum_cluster_ratio, minimum_cluster_ratio)                    \
  X(minimum_cluster_size_t, minimum_cluster_size, minimum_cluster_size)                       \
  X(user_markers_t, user_markers, user_markers)                                               \
  /* the automatic G2 mode: all its numbers, then its primitive tolerances (G2_automatic_settings) */ \
  X(g2_automatic_settings_t, g2_automatic_settings, g2_automatic_settings)                    \
  X(maximum_primitive_residual_t, maximum_primitive_residual, maximum_primitive_residual)     \
  X(maximum_merge_residual_t, maximum_merge_residual, maximum_merge_residual)                 \
  X(primitive_growth_tolerance_t, primitive_growth_tolerance, primitive_growth_tolerance)     \
  X(use_planar_regions_t, use_planar_regions, use_planar_regions)               \
  X(face_g1_patch_id_t, face_g1_patch_id, face_g1_patch_id_map)                               \
  X(face_is_planar_t, face_is_planar, face_is_planar_map)                                     \
  X(patch_parent_output_t, patch_parent_output, patch_parent_output)                          \
  X(histograms_output_t, histograms_output, histograms_output)                                \
  X(stage_callback_t, stage_callback, stage_callback)
