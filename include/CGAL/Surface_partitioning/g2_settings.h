// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Every setting of the G2 stage (paper section 2.2), in one place: the mode, the rules of
// Algorithm 2.2, every number of the automatic mode (G2_automatic_settings: default, range,
// the failure it fixes and the measurement that chose it), and how the named parameters of
// `g2_partition()` and `hybrid_partition()` set them.

#ifndef CGAL_SURFACE_PARTITIONING_G2_SETTINGS_H
#define CGAL_SURFACE_PARTITIONING_G2_SETTINGS_H

#include <CGAL/Surface_partitioning/curvature_histogram.h>
#include <CGAL/Surface_partitioning/curvature_record.h>
#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/parameters.h>
#include <CGAL/Surface_partitioning/internal/mesh_parameters.h>

#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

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
 * \brief every number of the automatic G2 mode (`G2_mode::AUTOMATIC`), with its default,
 * its range, the failure it fixes, and the measurement that chose it.
 *
 * Unless said otherwise, a value was tuned on the even seeds of `../shared/data/random`
 * (coarse and medium, triangles and quads) and then read on the odd seeds and on
 * `../shared/data/cad`; the manual's section "Automatic mode" has the figures. No value
 * names a file or a part type. The named parameters that set a field are given with it;
 * the others are for experiments in C++ (`G2_settings::automatic`).
 */
struct G2_automatic_settings
{
  /// \name Markers and growth (Algorithm 2.1 and 2.2 inside the recursion)
  /// @{

  /// the thresholds of Eq. (2) and (3), in [0, 1) (named parameters `peak_concavity_ratio`,
  /// `peak_population_ratio`): the paper's 5 % misses the peaks of small fillets on a large patch
  double peak_concavity_ratio = 0.01;
  double peak_population_ratio = 0.01; ///< see `peak_concavity_ratio`
  /// clusters below this many faces merge into a neighbour (named parameter `minimum_cluster_size`;
  /// the minimum patch size). No share of the patch: a 1 % share merged away every small fillet
  /// of a large patch (14 fillets of r = 0.66 on a 55k-face patch of `rand_0022`). 5, not 20
  /// (session 17): the merge puts the pieces of one surface together again, and a fillet of one
  /// or two rows has 10-30 faces (coarse recall: random 0.668 -> 0.719, real 0.800 -> 0.864;
  /// 3 and 1 gained more, at 1.6 and 5.7 times the automatic mode's time on ../shared/data)
  std::size_t minimum_cluster_size = 1;
  /// layers of leftover faces that snap to the neighbouring grown region whose median they
  /// match best, >= 0: nodes on a G2 boundary take in-between values, which otherwise make
  /// extra strips (48 patches instead of 26 on the filleted box without it)
  int snapping_layers = 2;
  /// @}

  /// \name The recursion and its guards
  /// @{

  /// the types tried in turn on every patch; the first that splits wins. k1 separates planes
  /// from fillets and corners, only K separates corners from fillets (the filleted box)
  std::vector<Curvature_type> types{Curvature_type::MEAN, Curvature_type::GAUSSIAN,
                                    Curvature_type::MAXIMUM_PRINCIPAL, Curvature_type::MINIMUM_PRINCIPAL};
  /// recursion depth, >= 0: a safety bound; no mesh of `../shared/data` reaches it (8 and
  /// unlimited give the same labels, tested)
  std::size_t maximum_depth = 8;
  /// guard 1, near-constant patches: no split of a patch whose spread of values (between the
  /// `spread_quantile` and 1 - `spread_quantile` quantiles) is below this angle, in degrees in
  /// [0, 180], over its bounding-box diagonal (squared for K). Named parameter
  /// `planar_angle_threshold` (one angle for "bends less than this": the planar regions' beta)
  double flatness_angle = 5.;
  /// guard 1: the quantiles of the spread, in [0, 0.5): 2-98 % ignores the few extreme
  /// values next to a boundary. The former extra term, 10 % of the largest |value|, was set by
  /// one outlier (a freeform top of `rand_0024` stayed whole); medium tuning half 0.9644 -> 0.9929
  double spread_quantile = 0.02;
  /// guard 2, comb-shaped histograms of swept surfaces: peaks closer than this factor times
  /// the `peak_separation_quantile` quantile of |value| over the whole mesh merge (fixed for
  /// the recursion). 0.15 and 0.5 scored lower on the tuning half
  double peak_separation_factor = 0.3;
  /// guard 2: the quantile of |value| that scales the separation, in [0, 1]: the largest
  /// values are those of the smallest fillets, which a maximum would let dominate
  double peak_separation_quantile = 0.98;
  /// guard 3, continuous ramps: a split is kept when the pieces' medians explain at least
  /// this share of the spread against their median absolute deviations, in [0, 1]. A ramp cut
  /// in two scores 0.65, a true jump near 1; scores were flat from 0.8 to 0.9 and fell at 0.95
  /// (coarse tuning half 0.955 -> 0.842)
  double minimum_separability = 0.85;
  /// guard 3's exception: a split below `minimum_separability` is kept when the mean RMS
  /// residual of the pieces' best primitives, over their diagonals, is at most this (named
  /// parameter `maximum_primitive_residual`, >= 0)...
  double maximum_primitive_residual = 0.01;
  /// ...and this many times below the whole patch's, >= 1 (fillets one or two elements wide:
  /// every node is on a G2 boundary, the pieces mix curvatures, yet each is nearly one plane).
  /// Bounds 0.5-1 % and gains 3-5 scored alike (coarse 0.957 -> 0.981), a gain of 8 lost it;
  /// `rand_0016` needs 0.0049, so the bound stays away from it
  double minimum_primitive_gain = 5.;
  /// @}

  /// \name Primitives: the merge and the growth
  /// @{

  /// merge neighbours of one G1 patch whose union lies on one primitive (plane, sphere,
  /// cylinder, cone, torus): curvature cuts a torus, or a coarse fillet, into pieces
  bool merge_on_one_primitive = true;
  /// the merge also joins neighbours across a border of their G1 patches where every edge
  /// between them is a chord kink of the union's primitive (`chord_kink_tolerance`): G1 cuts a
  /// coarse hole of 6-8 chords, or a fillet of one or two rows, at every node. Only
  /// `hybrid_partition()`: `g2_partition()` keeps the borders of the G1 patches it is given.
  /// A patch may then lie in several G1 patches; its parent is the G1 patch of its smallest
  /// face. Coarse meshes' patch recall: random 0.638 -> 0.667, real 0.777 -> 0.800
  bool merge_across_creases = true;
  /// an edge between the two is a chord kink when the union's primitive's normal at its
  /// midpoint is within this share of the kink angle of the mean of the two faces' normals,
  /// in [0, 1]: chords of the primitive on both sides make it 0. The fits' error made 1/8
  /// lose 0.012 of the coarse random recall; 1/4 lost none, 3/8 let an STL tessellation's
  /// cones and annuli join their cylinders (a torus passes through any three circles of nodes)
  double chord_kink_tolerance = 0.25;
  /// ...and its kink is at most this angle, in degrees in [0, 180]: a pentagon's 72 degrees may
  /// be a hole of five chords, a square is a pocket. Bounds of 50-89 degrees scored alike;
  /// without one, the annuli at the ends of tessellated cylinders (90 degrees) joined them.
  /// Not on an edge from a cone's apex, where the fan's faces are chords of any width
  double maximum_chord_kink = 75.;
  /// the faces of a merge lie along the union's primitive: at most a tenth of each part's area
  /// has a normal further than this angle from the primitive's normal at the face's centroid,
  /// or on its other side; in degrees in [0, 90]. Chords of a surface cut at 60 degrees are 10
  /// degrees off at their centroids; 10-45 degrees scored within 0.004 on the gmsh families,
  /// and 20 best on the tessellations. A primitive fitted exactly (`exact_primitive_residual`,
  /// from at least 4 nodes per parameter) allows each face half the turn of its normal across
  /// the face more, at most half this angle: the wide chord faces of a small fillet lean by
  /// more than it (`rand_0007` medium: 56 -> 48 patches, truth 46)
  double merge_normal_angle = 20.;
  /// the merge's test: the RMS distance of each of the two to the union's primitive, in mean
  /// edge lengths, is at most this (named parameter `maximum_merge_residual`, >= 0). Session 15,
  /// without the refinement below: on the even seeds, 65 % of the 204 pairs on one B-rep
  /// surface were below 0.05, and 4 of the 1058 pairs on two (odd seeds: 49 % of 271, 9 of
  /// 1631). With it (session 22, refining the best candidate only), 0.03, 0.05, 0.07, 0.1 and
  /// 0.14 gave the random coarse recall 0.797, 0.844, 0.880, 0.877 and 0.888, the cad coarse
  /// 0.969 up to 0.07, then 0.959 and 0.949; the medium and tessellated families moved by at
  /// most 0.006
  double maximum_merge_residual = 0.07;
  /// two neighbours that each lie on a primitive of their own exactly (within
  /// `exact_primitive_residual`, from at least 4 nodes per parameter of that primitive) merge
  /// only when their union's residual is at most this, not `maximum_merge_residual`: a
  /// plane and the torus fillet tangent to it fit one torus at 0.04 edge lengths, while each
  /// fits its own to 1e-8 (`rand_0017` coarse, `rand_0035` medium). 0.003 and 0.01 scored alike
  /// on `../shared/data` (random coarse recall 0.908 -> 0.914, 5 meshes better, none worse), >= 0
  double exact_parts_merge_residual = 0.01;
  /// the fits of the merge, the growth and guard 3 use at most this many faces of a patch,
  /// evenly spread, >= 1: a fit then costs the same on 2M faces as on 20k
  std::size_t primitive_sample_faces = 2000;
  /// the merge's, the growth's and the misfit split's candidate cylinders, cones and tori (of
  /// at least 4 nodes per parameter) are refined by at most this many Gauss-Newton steps on
  /// the nodes' distances before the best is chosen (0: the algebraic fits alone). Those take
  /// the axis from the nodes' estimated normals, a few degrees off on coarse meshes: a fillet
  /// of radius 2.5 whose nodes lie on it fitted a cone of radius 2.1 at 0.036 mean edge
  /// lengths, 0.008 refined. 1, 3 and 6 steps of the best candidate gave the random coarse
  /// recall 0.840, 0.844 and 0.844 (0 steps: 0.832), at the merge residual 0.05; 4 steps of
  /// every candidate lost a patch of the cad coarse family against 3
  std::size_t primitive_refinement_steps = 3;
  /// the merge fits at most this many times its first pairs (plus `merge_fit_allowance`):
  /// a patch that absorbs k neighbours one by one would refit O(k^2) pairs. Never reached on
  /// `../shared/data` (same scores without it)
  std::size_t merge_fits_per_pair = 8;
  std::size_t merge_fit_allowance = 64; ///< see `merge_fits_per_pair`
  /// a union whose larger part has at least this many times the faces of the other is judged
  /// by the larger part's own primitive, made once and kept until the part has grown by a
  /// share of 1 / `own_fit_ratio`, >= 2: the nodes of a small part hardly move the fit, and a
  /// patch that takes in its small neighbours one by one no longer refits all its pairs
  std::size_t own_fit_ratio = 16;
  /// after the merge, a patch on one primitive takes from a neighbour on none the faces on
  /// its primitive when what is left of the neighbour lies on primitives piece by piece (a
  /// torus bend between cylinders of its tube radius); the merge then runs again
  bool grow_primitives = true;
  /// the growth takes faces whose nodes are within this many mean edge lengths of the
  /// primitive (named parameter `primitive_growth_tolerance`, >= 0)...
  double primitive_growth_tolerance = 0.1;
  /// ...and whose nodes' normals are within this angle of it, in degrees in [0, 90].
  /// Tolerances 0.05-0.2 and angles 5-20 degrees scored within 0.0006; we kept the middle.
  /// Without the angle, a torus fillet took a fifth of its cylinder (`rand_0010` coarse)
  double primitive_growth_angle = 10.;
  /// the growth stops after this many rounds per patch (plus `growth_round_allowance`): a
  /// bound that makes it end on any input; never reached on `../shared/data`
  std::size_t growth_rounds_per_patch = 4;
  std::size_t growth_round_allowance = 16; ///< see `growth_rounds_per_patch`
  /// after the misfits are split, a face on a patch's border that lies off its patch's
  /// primitive and on a neighbour's (the growth's tolerance, `merge_normal_angle` for its own
  /// normal) joins the neighbour, one border layer per round, for at most this many rounds
  /// (0: never); the merge then runs again. A face that lies on its own patch's primitive only
  /// loosely (not within `freeform_border_share` of both tolerances) joins a neighbour whose
  /// primitive it lies on within that share: a tessellated fillet's first row beside its
  /// plane. A patch on no primitive gives only the faces off the primitive of what it keeps
  /// when that lies on one, else only the faces within `freeform_border_share` of both
  /// tolerances of the neighbour's primitive. Where curvature
  /// cuts a fillet two elements wide across into pieces that each hold a face or two of the
  /// planes beside it. Rounds 4, 16 and 64 gave the random coarse recall 0.781, 0.794 and
  /// 0.798, the STL fine 0.868, 0.875 and 0.885 (RI 0.973, 0.979, 0.988). The bound ends
  /// the step on any input; on `../shared/data` 1000 rounds change one mesh (`rand_0027`
  /// medium tri, recall 1.0 -> 0.9, since session 21's loose faces)
  std::size_t border_face_rounds = 64;
  /// see `border_face_rounds`, in [0, 1] (0: such a patch gives none, and no face leaves a
  /// primitive it lies on). At 4 rounds, 0.1, 0.25 and 0.5 gave the STL coarse recall 0.742,
  /// 0.770 and 0.769, the STL fine 0.870, 0.868 and 0.859; a B-spline fillet's first row lies
  /// within the whole tolerances of its plane on medium meshes
  double freeform_border_share = 0.25;
  /// a face that lies on its own patch's primitive strictly (within `freeform_border_share`)
  /// still joins a neighbour whose primitive fits the neighbour exactly (RMS within
  /// `exact_primitive_residual` mean edge lengths), and which it lies on strictly too, when its
  /// nodes are at most this share of their distance to its own primitive from the neighbour's,
  /// and that distance is over `closer_primitive_floor` of the face's longest edge (the
  /// width across it, a smaller floor, moved the two-triangle planes of `box_fillet` STL fine
  /// onto their fillets: recall 1.0 -> 0.65). A CAD tessellation's plane is a few long
  /// slivers: the first row of a fine torus fillet round a hole is 3 degrees off the plane and
  /// 0.001 of its mean edge from it, strictly on it, while its nodes lie on the torus to 1e-8
  /// (`rand_0003` STL fine: the plane's patch held a row of each of its four hole fillets, and
  /// was reported freeform).
  /// Ratios 0.1, 0.25 and 0.5 and floors 0.002 and 0.005 scored alike on `../shared/data`
  /// (0: no such move).
  double closer_primitive_ratio = 0.25;
  double closer_primitive_floor = 0.005;   ///< see `closer_primitive_ratio`
  /// see `closer_primitive_ratio`: 1e-3 let a freeform bump's patches of 7-20 faces, which fit
  /// a torus to 1e-3, take faces from their neighbour (`rand_0024` medium quad, 11 -> 12
  /// patches); 1e-4 and 1e-5 did not
  double exact_primitive_residual = 1e-4;
  /// @}

  /// \name Misfits: the patches that lie on no primitive (issue 30)
  /// @{

  /// split the patches that lie on no primitive: after the growth, a patch whose primitive
  /// misses it by more than `minimum_misfit_residual` mean edge lengths (RMS) is covered by
  /// primitives grown one by one, each from the best-fitting seed among the free faces (within
  /// `maximum_merge_residual`) over the faces on it (the growth's tolerance and angle, the
  /// angle against each face's own normal), refitted as it grows; then each connected set of the
  /// free faces that lies on a primitive within `maximum_merge_residual` is a piece too. It
  /// splits into them when at most `maximum_misfit_pieces` pieces of the
  /// minimum cluster size leave at most `maximum_misfit_leftover` of its faces off every
  /// primitive, and stays whole (freeform) otherwise
  bool split_misfits = true;
  double minimum_misfit_residual = 0.005;   ///< see `split_misfits`, >= 0
  std::size_t maximum_misfit_pieces = 64;   ///< see `split_misfits`, >= 2
  double maximum_misfit_leftover = 0.1;     ///< see `split_misfits`, in [0, 1]
  std::size_t misfit_seed_faces = 16;       ///< faces of a seed, >= 6
  std::size_t misfit_seed_candidates = 32;  ///< seeds tried per piece, evenly spread, >= 1
  std::size_t misfit_refits = 6;            ///< refits of a growing piece, >= 1
  /// pieces whose measured shape operators, one and two faces either side of their seam,
  /// differ by less than this share of the larger curvature are one smooth surface and join
  /// again, in [0, 2] (see the manual, "the misfit split")
  double minimum_curvature_jump = 0.45;
  /// ...unless they are two surfaces: pieces whose union fits its best primitive more than this
  /// many times worse (RMS, mean edge lengths) than the worse of the two fits its own, and
  /// beyond `exact_primitive_residual`, stay apart whatever the measured jump, >= 1. Two fillets
  /// of one radius along edges 10 degrees apart meet with a jump of 0.25 of their curvature,
  /// which the measured shape operators cannot tell from a freeform face's variation; their
  /// union misfits 30 times worse than either (`rand_0008` medium: 0.24 against 0.008 edge
  /// lengths), while a freeform face's pieces fit 2-5 times better than their union. Ratios 10,
  /// 15 and 20 scored alike (random medium recall 0.955 -> 0.959, real coarse 0.916 -> 0.937,
  /// no mesh worse); 5 and 7 split a freeform face of `rand_0019`, 40 lost half of the gain
  double distinct_surfaces_fit_ratio = 15.;
  /// neighbouring patches of one G1 patch, neither on a primitive exactly and one of them on
  /// none (beyond `maximum_merge_residual`), are pieces of one freeform face and join when they
  /// meet as the misfit split's pieces do (`minimum_curvature_jump`) and their union fits its
  /// best primitive at most this many times worse than the worse of the two, >= 1 (step 5b;
  /// the manual, "the misfit split"). Pieces of one freeform face fit about as well together
  /// as the worse alone (0.4-1.0 times on `random`); a misfit beside a tangent face of its own
  /// fits worse with it (1.07-1.7 on `ps_occt_linkrods` and `rand_0031` medium). 1.05 and 1.25
  /// gave the random medium exact count 0.72 -> 0.78 alike, but at 1.25 and 15 the real medium
  /// recall fell 0.960 -> 0.955 (linkrods), against 0.957 at 1.05 (a countersunk screw's thread)
  double freeform_join_fit_ratio = 1.05;
  /// @}

};

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief how G2 region growing (Algorithm 2.2) treats one domain.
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
  /// the rules of the automatic mode and of user markers: all regions grown, with the
  /// snapping layers and the minimum cluster size of `a`, and no share of the patch
  static G2_growing_rules automatic(const G2_automatic_settings& a = G2_automatic_settings())
  {
    G2_growing_rules r;
    r.grow_last_region = true;
    r.snapping_layers = a.snapping_layers;
    r.minimum_cluster_size = a.minimum_cluster_size;
    r.minimum_cluster_ratio = 0.;
    return r;
  }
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
  Marker_settings markers;                    ///< single pass: the paper's 5%; automatic: `automatic`'s
  G2_growing_rules rules;                     ///< single pass: paper(); automatic: automatic(`automatic`)
  G2_automatic_settings automatic;            ///< the automatic mode's numbers
  std::map<std::size_t, std::vector<double>> user_markers; ///< G1 patch -> markers (single pass with them)
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The ranges that G2_automatic_settings documents; Invalid_input names the first field out of its range.
inline void check_automatic_settings(const G2_automatic_settings& a)
{
  auto in = [](double x, double lo, double hi) { return x >= lo && x <= hi; }; // false for NaN
  const double inf = std::numeric_limits<double>::infinity();
  const struct { const char* name; bool ok; } checks[] = {
    {"peak_concavity_ratio", in(a.peak_concavity_ratio, 0., 1.)}, {"peak_population_ratio", in(a.peak_population_ratio, 0., 1.)},
    {"flatness_angle", in(a.flatness_angle, 0., 180.)}, {"spread_quantile", in(a.spread_quantile, 0., 0.5)},
    {"peak_separation_factor", in(a.peak_separation_factor, 0., inf) && a.peak_separation_factor < inf},
    {"peak_separation_quantile", in(a.peak_separation_quantile, 0., 1.)},
    {"minimum_separability", in(a.minimum_separability, 0., 1.)},
    {"minimum_primitive_gain", in(a.minimum_primitive_gain, 1., inf) && a.minimum_primitive_gain < inf},
    {"chord_kink_tolerance", in(a.chord_kink_tolerance, 0., 1.)}, {"maximum_chord_kink", in(a.maximum_chord_kink, 0., 180.)},
    {"merge_normal_angle", in(a.merge_normal_angle, 0., 90.)},
    {"primitive_growth_angle", in(a.primitive_growth_angle, 0., 90.)}, {"primitive_sample_faces", a.primitive_sample_faces >= 1},
    {"snapping_layers", a.snapping_layers >= 0}, {"types", !a.types.empty()},
    {"minimum_misfit_residual", in(a.minimum_misfit_residual, 0., inf) && a.minimum_misfit_residual < inf},
    {"maximum_misfit_pieces", a.maximum_misfit_pieces >= 2}, {"maximum_misfit_leftover", in(a.maximum_misfit_leftover, 0., 1.)},
    {"misfit_seed_faces", a.misfit_seed_faces >= 6}, {"misfit_seed_candidates", a.misfit_seed_candidates >= 1},
    {"misfit_refits", a.misfit_refits >= 1}, {"own_fit_ratio", a.own_fit_ratio >= 2},
    {"minimum_curvature_jump", in(a.minimum_curvature_jump, 0., 2.)},
    {"distinct_surfaces_fit_ratio", in(a.distinct_surfaces_fit_ratio, 1., inf)},
    {"freeform_join_fit_ratio", in(a.freeform_join_fit_ratio, 1., inf)},
    {"freeform_border_share", in(a.freeform_border_share, 0., 1.)},
    {"closer_primitive_ratio", in(a.closer_primitive_ratio, 0., 1.)}, {"closer_primitive_floor", in(a.closer_primitive_floor, 0., inf)},
    {"exact_primitive_residual", in(a.exact_primitive_residual, 0., inf)},
    {"exact_parts_merge_residual", in(a.exact_parts_merge_residual, 0., inf)}};
  for(const auto& c : checks)
    if(!c.ok) throw Invalid_input(std::string("G2_automatic_settings::") + c.name + " is out of its range (see its documentation)");
}

template <typename NamedParameters>
G2_settings g2_settings_from(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  G2_settings s;
  // every number of the automatic mode at once; the named parameters below override theirs
  s.automatic = choose_parameter(get_parameter(np, internal_np::g2_automatic_settings), s.automatic);
  G2_automatic_settings& a = s.automatic;
  s.mode = choose_parameter(get_parameter(np, internal_np::g2_mode), s.mode);
  s.type = choose_parameter(get_parameter(np, internal_np::curvature_type), s.type);
  s.number_of_bins = choose_parameter(get_parameter(np, internal_np::number_of_bins), s.number_of_bins);
  if(s.number_of_bins < 3 || s.number_of_bins > 100000)
    throw Invalid_input("number_of_bins must be in [3, 100000]");
  a.flatness_angle = checked_angle(choose_parameter(get_parameter(np, internal_np::planar_angle_threshold), a.flatness_angle),
                                   "planar_angle_threshold");
  a.maximum_primitive_residual =
    choose_parameter(get_parameter(np, internal_np::maximum_primitive_residual), a.maximum_primitive_residual);
  a.maximum_merge_residual = choose_parameter(get_parameter(np, internal_np::maximum_merge_residual), a.maximum_merge_residual);
  a.primitive_growth_tolerance =
    choose_parameter(get_parameter(np, internal_np::primitive_growth_tolerance), a.primitive_growth_tolerance);
  for(double t : {a.maximum_primitive_residual, a.maximum_merge_residual, a.primitive_growth_tolerance})
    if(!(t >= 0. && t < std::numeric_limits<double>::infinity()))
      throw Invalid_input("maximum_primitive_residual, maximum_merge_residual and primitive_growth_tolerance must be finite and >= 0");
  s.markers = marker_settings_from(np);
  if(s.mode == G2_mode::AUTOMATIC)
  {
    if(is_default_parameter<NamedParameters, internal_np::peak_concavity_ratio_t>::value)
      s.markers.peak_concavity_ratio = a.peak_concavity_ratio;
    if(is_default_parameter<NamedParameters, internal_np::peak_population_ratio_t>::value)
      s.markers.peak_population_ratio = a.peak_population_ratio;
    // With an explicit curvature type, the automatic mode uses that type only.
    if(!is_default_parameter<NamedParameters, internal_np::curvature_type_t>::value) a.types = {s.type};
    a.minimum_cluster_size = choose_parameter(get_parameter(np, internal_np::minimum_cluster_size), a.minimum_cluster_size);
    s.rules = G2_growing_rules::automatic(a);
  }
  s.rules.minimum_cluster_ratio =
    choose_parameter(get_parameter(np, internal_np::minimum_cluster_ratio), s.rules.minimum_cluster_ratio);
  s.rules.minimum_cluster_size =
    choose_parameter(get_parameter(np, internal_np::minimum_cluster_size), s.rules.minimum_cluster_size);
  if(!(s.rules.minimum_cluster_ratio >= 0. && s.rules.minimum_cluster_ratio <= 1.))
    throw Invalid_input("minimum_cluster_ratio must be in [0, 1]");
  check_automatic_settings(a); // after the named parameters that override its fields
  s.user_markers = choose_parameter(get_parameter(np, internal_np::user_markers), s.user_markers);
  for(const auto& um : s.user_markers) check_markers(um.second);
  return s;
}

} // namespace internal
/// \endcond

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_G2_SETTINGS_H
