// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The automatic G2 mode (beyond the paper; the manual, "Automatic mode"), as a policy on top
// of Algorithm 2.2 (g2_region_growing.h). automatic_g2_partition(), at the end, lists its
// steps in order:
//   1. split every domain recursively: each patch by the first curvature type whose histogram
//      has markers and whose split passes guards 1-3, then each piece again;
//   2. merge neighbours whose union lies on one primitive;
//   3. grow primitives into neighbours that lie on none, then merge again;
//   4. split the patches that lie on no primitive into the primitives that cover them;
//   5. move border faces to the neighbour whose primitive they lie on, then merge again;
//   6. absorb the patches too small to hold a surface.
// Each rule is a function below, and every number it uses is a field of
// G2_automatic_settings (g2_settings.h), with the failure it fixes and how it was chosen.

#ifndef CGAL_SURFACE_PARTITIONING_G2_AUTOMATIC_H
#define CGAL_SURFACE_PARTITIONING_G2_AUTOMATIC_H

#include <CGAL/Surface_partitioning/g2_region_growing.h>
#include <CGAL/Surface_partitioning/g2_settings.h>
#include <CGAL/Surface_partitioning/internal/primitive_fit.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
/// \cond SKIP_IN_MANUAL
namespace internal {

// The scale of a median absolute deviation to a standard deviation for normal data
// (1 / the 75 % quantile of the standard normal distribution).
constexpr double deviations_per_median_absolute_deviation = 1.4826;

// Whether `faces` faces can split into two patches of at least `minimum_faces` each: a
// smaller patch is not tried (its pieces would merge back).
inline bool can_hold_two_patches(std::size_t faces, std::size_t minimum_faces) { return faces >= 2 * minimum_faces; }

// Peak separation of the automatic mode, per type: a fixed fraction of the 98 % quantile of
// |value| over the whole mesh, fixed for the whole recursion (0 for the types not tried).
inline Per_curvature_type<double> automatic_peak_separations(const Mesh_state& st, const G2_settings& s)
{
  Per_curvature_type<double> separation;
  separation.fill(0.);
  if(s.mode != G2_mode::AUTOMATIC) return separation;
  // one type per task: each is a pass and a selection over every record
  for_each_task_with_scratch<CGAL::Parallel_if_available_tag, std::vector<double>>(
    s.automatic.types.size(), [&](std::size_t i, std::vector<double>& v) {
      const Curvature_type t = s.automatic.types[i];
      v.clear();
      v.reserve(st.curvatures.m_records.size());
      for(const Curvature_record& r : st.curvatures.m_records)
        if(r.valid) v.push_back(std::abs(r.value(t)));
      separation[std::size_t(t)] = s.automatic.peak_separation_factor * quantile_in_place(v, s.automatic.peak_separation_quantile);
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
    const double deviation = deviations_per_median_absolute_deviation * quantile_in_place(b, e, 0.5);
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
                                                 scratch.node_seen, s.automatic.primitive_sample_faces);
  }
  mean /= double((std::max)(whole.size(), std::size_t(1)));
  if(mean > s.automatic.maximum_primitive_residual) return false;
  const double residual_of_whole =
    faces_primitive_residual(st.arrays, st.normals, whole, scratch.node_seen, s.automatic.primitive_sample_faces);
  return mean * s.automatic.minimum_primitive_gain <= residual_of_whole;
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

inline Type_trial try_curvature_type(const Mesh_state& st, const G2_settings& s, const Per_curvature_type<double>& peak_separation,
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
    const double q = s.automatic.spread_quantile;
    const double spread = quantile_in_place(values, 1. - q) - quantile_in_place(values, q);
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
  if(split_separability(st, by_piece, t, scratch) < s.automatic.minimum_separability &&
     !pieces_lie_on_primitives(st, by_piece, faces, s, scratch))
    return out;
  out.outcome = Type_trial::SPLIT;
  out.preview = preview_of(split, id, t, out.histogram.markers);
  return out;
}

// The trials in the order of s.automatic.types. With `types_in_parallel`, as many types as
// there are threads are tried at once, and the first that splits wins as it would in turn:
// more work, but a large patch alone in its generation no longer leaves threads idle. A trial
// runs no parallel loop of its own, so no thread leaves one half-way for a task that would
// share its scratch.
inline Automatic_choice choose_automatic_split(const Mesh_state& st, const G2_settings& s,
                                               const Per_curvature_type<double>& peak_separation,
                                               const std::vector<Index>& labels, const std::vector<Index>& faces,
                                               Index id, std::size_t depth, bool want_histogram, G2_scratch& scratch,
                                               Scratch_per_thread<G2_scratch>* types_in_parallel = nullptr)
{
  Automatic_choice out;
  if(depth >= s.automatic.maximum_depth || !can_hold_two_patches(faces.size(), s.rules.minimum_cluster_size)) return out;
  const double diagonal = faces_bbox_diagonal(st.arrays, faces);
  const double flat_curvature = diagonal > 0. ? s.automatic.flatness_angle * CGAL_PI / 180. / diagonal : 0.;
  const std::vector<Curvature_type>& types = s.automatic.types;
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


// The recursion of the automatic mode as a tree: each node a patch, each split patch's children
// its pieces (the first keeps its label). split_domains_recursively() grows it one depth at a
// time; Domain_split then numbers its leaves as a depth-first recursion would.
struct Split_tree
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
  std::vector<Node> nodes; // node k < number of domains is domain k's root
  std::vector<Index> next_label; // per domain: the next temporary label of its range
};

// Decides the split of every patch of one generation, in parallel, reading the labels only.
inline std::vector<Automatic_choice> decide_generation(const Mesh_state& st, const G2_settings& s,
                                                       const Per_curvature_type<double>& peak_separation,
                                                       const std::vector<Index>& labels, const Split_tree& tree,
                                                       const std::vector<std::size_t>& generation,
                                                       Scratch_per_thread<G2_scratch>& scratch)
{
  std::vector<Automatic_choice> choice(generation.size());
  std::size_t generation_faces = 0;
  for(std::size_t x : generation) generation_faces += tree.nodes[x].faces.size();
  for_each_task_with_scratch<CGAL::Parallel_if_available_tag>(generation.size(), [&](std::size_t i, G2_scratch& thread_scratch) {
    if(thread_scratch.cluster.size() != st.arrays.number_of_faces) thread_scratch.resize(st);
    const Split_tree::Node& n = tree.nodes[generation[i]];
    // a patch with more than half of the generation's faces would keep the others waiting
    const bool types_in_parallel = 2 * n.faces.size() > generation_faces && number_of_threads() > 1;
    choice[i] = choose_automatic_split(st, s, peak_separation, labels, n.faces, n.label, n.depth, n.depth == 0,
                                       thread_scratch, types_in_parallel ? &scratch : nullptr);
  }, scratch);
  return choice;
}

// Writes the splits of one generation: new nodes and labels in a fixed order, then the faces
// and labels, in parallel (the patches are disjoint). Returns the next generation.
inline std::vector<std::size_t> apply_generation(std::vector<Automatic_choice>& choice,
                                                 const std::vector<std::size_t>& generation,
                                                 const std::vector<std::size_t>& domains, Split_tree& tree,
                                                 std::vector<Index>& labels, std::vector<Domain_split>& out)
{
  std::vector<std::size_t> next, split;
  for(std::size_t i = 0; i < generation.size(); ++i)
  {
    Automatic_choice& c = choice[i];
    const std::size_t x = generation[i];
    if(c.has_histogram)
    {
      Domain_split& d = out[domains[tree.nodes[x].domain_index]];
      d.has_histogram = true;
      d.first_histogram = std::move(c.first_histogram);
    }
    if(!c.split) continue;
    split.push_back(i);
    for(std::size_t j = 0; j < c.preview.number_of_sub_patches; ++j)
    {
      const std::size_t domain_index = tree.nodes[x].domain_index;
      const Index label = j == 0 ? tree.nodes[x].label : tree.next_label[domain_index]++;
      tree.nodes[x].children.push_back(tree.nodes.size());
      tree.nodes.push_back({domain_index, tree.nodes[x].depth + 1, label, {}, {}, Curvature_type::MEAN, {}});
      next.push_back(tree.nodes[x].children.back());
    }
  }
  for_each_task_with_scratch<CGAL::Parallel_if_available_tag, char>(split.size(), [&](std::size_t k, char&) {
    G2_preview& p = choice[split[k]].preview;
    Split_tree::Node& n = tree.nodes[generation[split[k]]];
    for(std::size_t i = 0; i < p.faces.size(); ++i)
    {
      Split_tree::Node& child = tree.nodes[n.children[p.sub_patch[i]]];
      labels[p.faces[i]] = child.label;
      child.faces.push_back(Index(p.faces[i]));
    }
    n.type = p.type;
    n.markers = std::move(p.markers);
    std::vector<Index>().swap(n.faces);
  });
  return next;
}

// A domain's leaves with the local indices of a depth-first recursion that splits a patch,
// then recurses on its pieces, the last piece first: a split patch keeps its index, its new
// pieces take the next ones. The merge that follows breaks ties by id, so this order counts.
inline void number_in_recursion_order(Split_tree& tree, std::size_t root, Domain_split& d)
{
  d.faces.resize(1);
  d.markers.assign(1, {Curvature_type::MEAN, {}});
  std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}}; // (node, local index)
  while(!stack.empty())
  {
    const std::size_t x = stack.back().first, local = stack.back().second;
    stack.pop_back();
    Split_tree::Node& n = tree.nodes[x];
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

// Step 1: the recursion on many domains at once, one depth (generation) at a time, so that the
// pieces of one domain are split in parallel too (a torus is one domain). Each generation
// first decides every patch's split in parallel, reading the labels only, then writes the
// splits: no patch reads a label that another writes. New patches take temporary labels from
// their domain's range; the ids are then those of a depth-first recursion, on any number of
// threads (tested against one).
inline std::vector<Domain_split> split_domains_recursively(const Mesh_state& st, const G2_settings& s,
                                                           const Per_curvature_type<double>& peak_separation,
                                                           std::vector<Index>& labels,
                                                           const std::vector<std::vector<Index>>& faces_of_patch,
                                                           const std::vector<std::size_t>& domains,
                                                           const std::vector<Index>& first_new_id,
                                                           Scratch_per_thread<G2_scratch>& scratch)
{
  std::vector<Domain_split> out(faces_of_patch.size());
  Split_tree tree;
  std::vector<std::size_t> generation;
  for(std::size_t k = 0; k < domains.size(); ++k)
  {
    const std::size_t d = domains[k];
    tree.nodes.push_back({k, 0, Index(d), faces_of_patch[d], {}, Curvature_type::MEAN, {}});
    tree.next_label.push_back(first_new_id[d]);
    generation.push_back(k);
  }
  while(!generation.empty())
  {
    // the largest first, for the balance of the threads; the order changes no result
    std::stable_sort(generation.begin(), generation.end(), [&](std::size_t x, std::size_t y) {
      return tree.nodes[x].faces.size() > tree.nodes[y].faces.size();
    });
    std::vector<Automatic_choice> choice = decide_generation(st, s, peak_separation, labels, tree, generation, scratch);
    generation = apply_generation(choice, generation, domains, tree, labels, out);
  }
  for(std::size_t k = 0; k < domains.size(); ++k)
  {
    Domain_split& d = out[domains[k]];
    d.domain = Index(domains[k]);
    d.first_new_id = first_new_id[domains[k]];
    number_in_recursion_order(tree, k, d);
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

// Whether face f is in a patch from `first_domain` on, outside G1 patches with user markers:
// the faces the automatic mode's later steps may change.
inline bool in_automatic_domain(const Mesh_state& st, const G2_settings& s, const Patch_set& patches,
                                std::size_t first_domain, Index f)
{
  return patches.labels[f] >= first_domain && s.user_markers.count(st.g1[f]) == 0;
}

// The pairs (p, q), p < q, of patches from `first_domain` on, outside G1 patches with user
// markers, that are neighbours across an edge that growth may cross, or across a border of
// their G1 patches when `merge_across_creases` is set; sorted.
inline std::vector<std::pair<Index, Index>> neighbouring_patches(const Mesh_state& st, const G2_settings& s,
                                                                 const Patch_set& patches, std::size_t first_domain)
{
  const Face_graph_arrays& a = st.arrays;
  auto automatic = [&](Index f) { return in_automatic_domain(st, s, patches, first_domain, f); };
  std::vector<std::pair<Index, Index>> pairs;
  for(Index f = 0; f < a.number_of_faces; ++f)
  {
    if(!automatic(f)) continue;
    const Index p = patches.labels[f];
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index g = a.corner_neighbor[c];
      if(g == NO_FACE || !automatic(g)) continue;
      const bool crossable = st.g1[g] == st.g1[f] ? !st.barrier_corner[c] : s.automatic.merge_across_creases;
      if(!crossable) continue;
      const Index q = patches.labels[g];
      if(q > p) pairs.emplace_back(p, q);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// Whether the edge uw starts at an apex of `primitive`: within a thousandth of the edge's
// length of it (an apex node of a CAD mesh lies on it to rounding).
inline bool edge_from_apex(const Fitted_primitive& primitive, const Vec3& u, const Vec3& w)
{
  const Eigen::Vector3d x(u[0], u[1], u[2]), y(w[0], w[1], w[2]);
  const double tolerance = 1e-3 * (x - y).norm();
  return primitive.is_apex(x, tolerance) || primitive.is_apex(y, tolerance);
}

// Whether every edge between faces of `first` and faces of patch q that is a border of their
// G1 patches is a chord kink of `primitive` (oriented by `side`, see Primitive_alignment):
// the primitive's normal at the edge's midpoint is within `chord_kink_tolerance` times the
// kink of the mean of the two faces' normals. Where both faces are chords of the surface, it
// bisects them: G1 cuts a hole of 6-8 chords, or a fillet of one or two rows, at every node.
// The kink is bounded by `maximum_chord_kink`, except on an edge from a cone's apex: the
// faces of a fan there are chords of any width (cone medium: 55-126 degrees of turn each,
// kinks of 108 degrees between them).
inline bool creases_are_chord_kinks(const Mesh_state& st, const G2_settings& s, const Patch_set& patches,
                                    const std::vector<Index>& first, Index q, const Fitted_primitive& primitive, int side)
{
  const Face_graph_arrays& a = st.arrays;
  for(Index f : first)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index g = a.corner_neighbor[c];
      if(g == NO_FACE || patches.labels[g] != q || st.g1[g] == st.g1[f]) continue;
      const Vec3 u = a.point(a.corner_vertex[c]), w = a.point(a.corner_vertex[next_corner(a, f, c)]);
      const Vec3 nf = normalized(st.normals[f]), ng = normalized(st.normals[g]);
      const double kink = std::acos(std::clamp(dot(nf, ng), -1., 1.));
      const Vec3 mean = normalized(add(nf, ng));
      const Eigen::Vector3d n =
        double(side) * primitive.normal(Eigen::Vector3d(u[0] + w[0], u[1] + w[1], u[2] + w[2]) * 0.5);
      const double off = std::acos(std::clamp(n.dot(Eigen::Vector3d(mean[0], mean[1], mean[2])), -1., 1.));
      if(!(off <= s.automatic.chord_kink_tolerance * kink)) return false;
      if(kink > s.automatic.maximum_chord_kink * CGAL_PI / 180. && !edge_from_apex(primitive, u, w)) return false;
    }
  return true;
}

// A patch's own primitive for the merge, made when first needed (`faces`: the patch's size
// then, 0 for none yet), and whether the patch lies along it on `side` (Primitive_alignment).
struct Own_fit
{
  Patch_fit fit;
  std::size_t faces = 0;
  int side = 1;
  bool along = false;
};

inline Own_fit own_fit_of(const Mesh_state& st, const G2_settings& s, const std::vector<Index>& faces,
                          std::vector<char>& node_seen)
{
  Own_fit own;
  own.faces = faces.size();
  own.fit = fit_patches_primitive(st, faces, std::vector<Index>(), node_seen, s.automatic.primitive_sample_faces,
                                  s.automatic.primitive_refinement_steps);
  if(!(own.fit.mean_edge_length > 0.)) return own;
  const Primitive_alignment alignment =
    alignment_with_primitive(st, faces, own.fit.primitive, std::cos(s.automatic.merge_normal_angle * CGAL_PI / 180.),
                             s.automatic.primitive_sample_faces,
                             fits_exactly_from_enough_nodes(own.fit, s.automatic.exact_primitive_residual));
  own.side = alignment.side();
  own.along = alignment.share_across(own.side) <= 0.1;
  return own;
}

// The larger of patches x and y (x on a tie).
inline Index larger_patch(const Patch_set& patches, Index x, Index y)
{
  return patches.faces[x].size() >= patches.faces[y].size() ? x : y;
}

// Whether the union of p and q is judged by the primitive of its larger part alone: that part
// has at least `own_fit_ratio` times the faces of the other, whose nodes hardly move its fit.
inline bool judged_by_larger_part(const G2_settings& s, const Patch_set& patches, Index p, Index q)
{
  const std::size_t a = patches.faces[p].size(), b = patches.faces[q].size();
  return (std::max)(a, b) >= s.automatic.own_fit_ratio * (std::min)(a, b);
}

// Whether `faces` are a plane of few nodes that ends at kinks: their 4-5 nodes lie on one
// plane within `exact_primitive_residual` of their mean edge length (nodes_on_one_plane; 4
// nodes over-determine a plane but are too few for fit_patches_primitive), and every face
// beside them in their G1 patch turns from that plane by at least 1 degree. An STL rectangle
// of 2 triangles meets its fillet at a chord's kink (5.6 degrees for 16 rows over 90); two
// triangles of a gmsh mesh where a freeform face is flat to 1e-4 of an edge (at an
// inflection, radius over 1000 edges) turn from their neighbours by h/R, under 0.06 degrees
// (`rand_0024` medium: 10 -> 11 patches without the kink test).
inline bool is_plane_of_few_nodes(const Mesh_state& st, const G2_settings& s, const std::vector<Index>& faces)
{
  const Face_graph_arrays& a = st.arrays;
  // a face's nodes lie on its own plane, whatever surface it is on; 5 faces have 6 nodes
  if(faces.size() < 2 || faces.size() > 4) return false;
  const Nodes_on_plane plane = nodes_on_one_plane(a, faces, s.automatic.exact_primitive_residual);
  if(plane.nodes < 4 || plane.nodes >= 6 || !plane.on_plane) return false;
  const double largest_cosine = std::cos(1. * CGAL_PI / 180.);
  for(Index f : faces)
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index g = a.corner_neighbor[c];
      if(g == NO_FACE || st.barrier_corner[c] || st.g1[g] != st.g1[f] ||
         std::find(faces.begin(), faces.end(), g) != faces.end())
        continue;
      const Vec3 n = normalized(st.normals[g]);
      if(std::abs(plane.normal.dot(Eigen::Vector3d(n[0], n[1], n[2]))) > largest_cosine) return false;
    }
  return true;
}

// Whether patch x lies on a primitive of its own exactly (`exact_primitive_residual`), fitted
// from at least 4 nodes per parameter of that primitive (3 for a plane, 4 for a sphere, else
// refinable_parameters): fewer fit some primitive exactly whatever surface they lie on. Or
// it is a plane of few nodes (is_plane_of_few_nodes: an STL rectangle of 2 triangles, which
// with 30 slivers of its tangent fillet fits a cone at 0.014 edge lengths,
// `ps_trimesh_base_interface` STL fine). `own[x]` when made, else fitted here.
inline bool lies_exactly_on_own_primitive(const Mesh_state& st, const G2_settings& s, const Patch_set& patches,
                                          const std::vector<Own_fit>& own, Index x, std::vector<char>& node_seen)
{
  if(is_plane_of_few_nodes(st, s, patches.faces[x])) return true;
  const Own_fit fitted = own[x].faces != 0 ? Own_fit() : own_fit_of(st, s, patches.faces[x], node_seen);
  return fits_exactly_from_enough_nodes((own[x].faces != 0 ? own[x] : fitted).fit, s.automatic.exact_primitive_residual);
}

// The merge's measure for a pair of neighbours, and the exact fit that their union lies on
// when one is known (`faces` 0 for none; see merge_residual).
struct Merge_trial
{
  double residual = std::numeric_limits<double>::infinity();
  Own_fit exact_union;
};

// Whether patch `other` lies exactly on `known`, an exact fit of its neighbour (made from
// enough nodes, see fits_exactly_from_enough_nodes): its nodes within `exact_primitive_residual`
// of the fit's mean edge length, its faces along it on the fit's side (leaning as on an exact
// fit, see alignment_with_primitive). Their union's fit could then only find a primitive as
// exact. `residual` receives the union's measure, the worse of the fit's and the other's.
inline bool lies_exactly_on_known_fit(const Mesh_state& st, const G2_settings& s, const std::vector<Index>& other,
                                      const Own_fit& known, std::vector<char>& node_seen, double& residual)
{
  if(known.faces == 0 || !known.along) return false;
  const double minimum_cosine = std::cos(s.automatic.merge_normal_angle * CGAL_PI / 180.);
  const double rms = nodes_rms_to_primitive(st, other, known.fit.primitive, node_seen, s.automatic.primitive_sample_faces);
  if(!(rms <= s.automatic.exact_primitive_residual * known.fit.mean_edge_length)) return false;
  if(alignment_with_primitive(st, other, known.fit.primitive, minimum_cosine, s.automatic.primitive_sample_faces, true)
       .share_across(known.side) > 0.1)
    return false;
  residual = (std::max)(known.fit.residual_per_edge, rms / known.fit.mean_edge_length);
  return true;
}

// The merge's measure for the neighbours p and q: the residual per edge length of their
// union's primitive (union_primitive_residual_per_edge), infinite unless the creases between
// them that G1 saw are chord kinks of it, and infinite beyond `exact_parts_merge_residual`
// when both parts lie exactly on primitives of their own (lies_exactly_on_own_primitive: a
// plane and its tangent torus fillet fit one torus at 0.04 edge lengths). A union judged by
// its larger part takes that part's own primitive (`own[larger]`, made): the worse of the
// two parts' RMS distances to it over the larger part's mean edge length, and both parts
// along it. Without this, a patch that takes in its many small neighbours one by one refits
// all its pairs each time; with clusters of 1 face, that was 90 % of the automatic mode's time.
// A part with an exact fit known for its faces as they are (`exact`: its own fit, or its
// parts' union fit when they merged) judges the union by it when the other part lies exactly
// on it (lies_exactly_on_known_fit), whatever their sizes: the pieces into which curvature
// cuts one exact primitive are then fitted once each, not once per union (the bench's 20k
// torus: 24 fits of up to 7000 nodes were 2/3 of its automatic G2 stage).
inline Merge_trial merge_residual(const Mesh_state& st, const G2_settings& s, const Patch_set& patches, Index p, Index q,
                                  const std::vector<Own_fit>& own, const std::vector<Own_fit>& exact,
                                  std::vector<char>& node_seen)
{
  const double none = std::numeric_limits<double>::infinity();
  const double minimum_cosine = std::cos(s.automatic.merge_normal_angle * CGAL_PI / 180.);
  const Index larger = larger_patch(patches, p, q), smaller = larger == p ? q : p;
  Merge_trial trial;
  Fitted_primitive primitive;
  int side = 0;
  double residual = none;
  if(lies_exactly_on_known_fit(st, s, patches.faces[smaller], exact[larger], node_seen, residual))
    trial.exact_union = exact[larger];
  else if(lies_exactly_on_known_fit(st, s, patches.faces[larger], exact[smaller], node_seen, residual))
    trial.exact_union = exact[smaller];
  if(trial.exact_union.faces != 0)
  {
    primitive = trial.exact_union.fit.primitive;
    side = trial.exact_union.side;
  }
  else if(judged_by_larger_part(s, patches, p, q))
  {
    const Own_fit& o = own[larger];
    if(!o.along) return trial;
    const double rms = nodes_rms_to_primitive(st, patches.faces[smaller], o.fit.primitive, node_seen,
                                              s.automatic.primitive_sample_faces);
    // the smaller part leans further only when its nodes lie on the exact primitive too
    const bool exact_fit = fits_exactly_from_enough_nodes(o.fit, s.automatic.exact_primitive_residual) &&
                           rms <= s.automatic.exact_primitive_residual * o.fit.mean_edge_length;
    if(alignment_with_primitive(st, patches.faces[smaller], o.fit.primitive, minimum_cosine,
                                s.automatic.primitive_sample_faces, exact_fit).share_across(o.side) > 0.1)
      return trial;
    residual = (std::max)(o.fit.residual_per_edge, rms / o.fit.mean_edge_length);
    primitive = o.fit.primitive;
    side = o.side;
  }
  else
  {
    Patch_fit fit;
    residual = union_primitive_residual_per_edge(st, patches.faces[p], patches.faces[q], node_seen,
                                                 s.automatic.primitive_sample_faces, minimum_cosine, &primitive, &side,
                                                 s.automatic.primitive_refinement_steps, s.automatic.exact_primitive_residual,
                                                 &fit);
    if(residual < none && fits_exactly_from_enough_nodes(fit, s.automatic.exact_primitive_residual))
    {
      trial.exact_union.fit = fit;
      trial.exact_union.faces = patches.faces[p].size() + patches.faces[q].size();
      trial.exact_union.side = side;
      trial.exact_union.along = true; // both parts are (union_primitive_residual_per_edge)
    }
  }
  trial.residual = residual;
  if(!(residual <= s.automatic.maximum_merge_residual)) return trial;
  if(residual > s.automatic.exact_parts_merge_residual && lies_exactly_on_own_primitive(st, s, patches, own, p, node_seen) &&
     lies_exactly_on_own_primitive(st, s, patches, own, q, node_seen))
    trial.residual = none;
  else if(s.automatic.merge_across_creases &&
          !creases_are_chord_kinks(st, s, patches, patches.faces[smaller], larger, primitive, side))
    trial.residual = none;
  return trial;
}

// A pair's measure in the merge, the patch by whose own fit it was judged
// (judged_by_larger_part), or NO_FACE for a fit of the union, and the exact fit the union
// lies on when one is known (Merge_trial).
struct Merge_judgement
{
  double residual;
  Index judge;
  Own_fit exact_union;
};

// The merge's step: q joins p, and the pairs, own fits and judgements follow. The larger
// part's own fit is kept until the patch has grown by a share of 1 / own_fit_ratio since it
// was made; while it is, the larger part's judgements of the neighbours that the smaller part
// did not touch stay as they were. The exact fit that the union lies on, when one is known,
// is the joined patch's (`exact`, see merge_residual).
inline void join_patches(const G2_settings& s, Index p, Index q, Patch_set& patches,
                         std::vector<std::pair<Index, Index>>& pairs, std::vector<Own_fit>& own,
                         std::vector<Own_fit>& exact, std::map<std::pair<Index, Index>, Merge_judgement>& judged)
{
  const Index larger = larger_patch(patches, p, q), smaller = larger == p ? q : p;
  Own_fit kept = own[larger];
  if(double(patches.faces[p].size() + patches.faces[q].size()) >
     double(kept.faces) * (1. + 1. / double(s.automatic.own_fit_ratio)))
    kept = Own_fit();
  own[p] = kept;
  own[q] = Own_fit();
  exact[p] = judged.at({(std::min)(p, q), (std::max)(p, q)}).exact_union;
  if(exact[p].faces != 0) exact[p].faces = patches.faces[p].size() + patches.faces[q].size();
  exact[q] = Own_fit();
  std::vector<Index> neighbours_of_smaller;
  for(const auto& xy : pairs)
    if(xy.first == smaller || xy.second == smaller) neighbours_of_smaller.push_back(xy.first == smaller ? xy.second : xy.first);
  std::sort(neighbours_of_smaller.begin(), neighbours_of_smaller.end());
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
  std::vector<std::pair<std::pair<Index, Index>, Merge_judgement>> still_valid;
  for(auto it = judged.begin(); it != judged.end();)
  {
    const Index x = it->first.first, y = it->first.second;
    if(x != p && y != p && x != q && y != q) { ++it; continue; }
    const Index other = (x == p || x == q) ? y : x;
    if(kept.faces != 0 && it->second.judge == larger && other != smaller &&
       !std::binary_search(neighbours_of_smaller.begin(), neighbours_of_smaller.end(), other))
      still_valid.push_back({{(std::min)(p, other), (std::max)(p, other)}, Merge_judgement{it->second.residual, p, Own_fit()}});
    it = judged.erase(it);
  }
  for(const auto& kv : still_valid) judged.insert(kv);
}

// Beyond the paper (issue 14 item 4, the merge half; the manual, "Automatic mode"): an
// engineer wants one patch per surface, so neighbours in one G1 patch whose union lies on
// one primitive (plane, sphere, cylinder, cone, torus) become one patch, the best-fitting
// union first. The pieces into which curvature cuts a coarse fillet or a torus come together
// this way; a plane and its fillet, or two tangent cylinders of different radii, fit no one
// primitive. So do the G1 patches of a coarse hole, cut at its chords' kinks (see
// merge_residual). Planar regions (ids below `first_domain`) and the patches of G1 patches
// with user markers are kept as they are.
inline void merge_patches_on_one_primitive(const Mesh_state& st, const G2_settings& s, Patch_set& patches,
                                           std::size_t first_domain)
{
  std::vector<std::pair<Index, Index>> pairs = neighbouring_patches(st, s, patches, first_domain);
  if(pairs.empty()) return;

  std::map<std::pair<Index, Index>, Merge_judgement> judged;
  // A patch that absorbs k neighbours one by one refits its pairs each time, O(k^2) fits of
  // unions: those fits are bounded by a multiple of the first pairs, so that no input makes the
  // merge slow; once they are spent, only pairs judged by a part's own fit, or judged already,
  // may still merge. With clusters of 1 face the bound was reached on 37k faces and left 60
  // patches of 4-20 faces on their cylinders, before judgements by own fits were free.
  std::size_t union_fits_left = s.automatic.merge_fits_per_pair * pairs.size() + s.automatic.merge_fit_allowance;
  // The fits of one round are independent: they run in parallel, the same pairs as in turn (the
  // first ones not judged yet, as many as are left). On the 20k torus the merge was 2/3 of the
  // G2 stage.
  Scratch_per_thread<std::vector<char>> node_seen;
  auto sized = [&](std::vector<char>& seen) -> std::vector<char>& {
    if(seen.size() != st.arrays.number_of_vertices) seen.assign(st.arrays.number_of_vertices, 0);
    return seen;
  };
  std::vector<Own_fit> own(patches.size()), exact(patches.size());
  std::vector<Index> to_own;
  std::vector<std::pair<Index, Index>> to_judge;
  std::vector<Merge_trial> trial;
  while(true)
  {
    to_judge.clear();
    for(const auto& pq : pairs)
    {
      if(judged.find(pq) != judged.end()) continue;
      if(judged_by_larger_part(s, patches, pq.first, pq.second)) to_judge.push_back(pq);
      else if(union_fits_left > 0)
      {
        to_judge.push_back(pq);
        --union_fits_left;
      }
    }
    // first the own fits that these pairs need, then the pairs
    to_own.clear();
    for(const auto& pq : to_judge)
      if(judged_by_larger_part(s, patches, pq.first, pq.second) && own[larger_patch(patches, pq.first, pq.second)].faces == 0)
        to_own.push_back(larger_patch(patches, pq.first, pq.second));
    std::sort(to_own.begin(), to_own.end());
    to_own.erase(std::unique(to_own.begin(), to_own.end()), to_own.end());
    // an exact fit known for a patch's faces is as good as its own
    for(Index x : to_own)
      if(exact[x].faces != 0) own[x] = exact[x];
    to_own.erase(std::remove_if(to_own.begin(), to_own.end(), [&](Index x) { return exact[x].faces != 0; }), to_own.end());
    for_each_task_with_scratch<CGAL::Parallel_if_available_tag>(to_own.size(), [&](std::size_t i, std::vector<char>& seen) {
      own[to_own[i]] = own_fit_of(st, s, patches.faces[to_own[i]], sized(seen));
    }, node_seen);
    for(Index x : to_own)
      if(exact[x].faces == 0 && fits_exactly_from_enough_nodes(own[x].fit, s.automatic.exact_primitive_residual))
        exact[x] = own[x];
    trial.assign(to_judge.size(), Merge_trial());
    for_each_task_with_scratch<CGAL::Parallel_if_available_tag>(to_judge.size(), [&](std::size_t i, std::vector<char>& seen) {
      trial[i] = merge_residual(st, s, patches, to_judge[i].first, to_judge[i].second, own, exact, sized(seen));
    }, node_seen);
    for(std::size_t i = 0; i < to_judge.size(); ++i)
    {
      const Index x = to_judge[i].first, y = to_judge[i].second;
      judged.emplace(to_judge[i], Merge_judgement{trial[i].residual,
                                                  judged_by_larger_part(s, patches, x, y) ? larger_patch(patches, x, y) : NO_FACE,
                                                  trial[i].exact_union});
    }
    std::pair<Index, Index> best{NO_FACE, NO_FACE};
    double best_residual = std::numeric_limits<double>::infinity();
    for(const auto& pq : pairs)
    {
      const auto it = judged.find(pq);
      if(it == judged.end()) continue; // no union fits left for it
      const double r = it->second.residual;
      if(r <= s.automatic.maximum_merge_residual && r < best_residual)
      {
        best = pq;
        best_residual = r;
      }
    }
    if(best.first == NO_FACE) break;
    join_patches(s, best.first, best.second, patches, pairs, own, exact, judged);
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

// Whether face f lies on `fit`'s primitive: its nodes within `tolerance` mean edge lengths of
// it, and its own normal within the angle of cosine `minimum_cosine` of the mean of the
// primitive's normals at its nodes. The face's normal, not its nodes' records: on a strip two
// elements wide every node is on a border, and its records mix both surfaces.
inline bool face_lies_on(const Mesh_state& st, Index f, const Patch_fit& fit, double tolerance, double minimum_cosine)
{
  const Face_graph_arrays& a = st.arrays;
  const Vec3& n = st.normals[f];
  const Eigen::Vector3d face_normal(n[0], n[1], n[2]);
  Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
  for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
  {
    const Vec3 p = a.point(a.corner_vertex[c]);
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    if(!(fit.primitive.distance(x) <= tolerance * fit.mean_edge_length)) return false;
    const Eigen::Vector3d m = fit.primitive.normal(x);
    mean_normal += m.dot(face_normal) < 0. ? Eigen::Vector3d(-m) : m; // the primitive's normal has no sign
  }
  return mean_normal.norm() > 0. && face_normal.dot(mean_normal.normalized()) >= minimum_cosine;
}

// The length of face f's longest edge.
inline double longest_edge(const Mesh_state& st, Index f)
{
  const Face_graph_arrays& a = st.arrays;
  double longest = 0.;
  for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    longest = (std::max)(longest, norm(sub(a.point(a.corner_vertex[next_corner(a, f, c)]), a.point(a.corner_vertex[c]))));
  return longest;
}

// The patches' primitive fits, made when first asked for and kept while a patch is unchanged.
class Patch_fits
{
public:
  Patch_fits(const Mesh_state& st, const G2_settings& s, const Patch_set& patches, G2_scratch& scratch)
    : m_st(st), m_s(s), m_patches(patches), m_scratch(scratch),
      m_minimum_faces((std::max<std::size_t>)(s.rules.minimum_cluster_size, 1))
  {}
  std::size_t minimum_faces() const { return m_minimum_faces; }
  Patch_fit fit_of(const std::vector<Index>& faces) const
  {
    return fit_patches_primitive(m_st, faces, std::vector<Index>(), m_scratch.node_seen, m_s.automatic.primitive_sample_faces,
                                 m_s.automatic.primitive_refinement_steps);
  }
  // a patch of `Patch_set` (grown to its size)
  const Patch_fit& operator()(Index p)
  {
    m_fit.resize(m_patches.size());
    m_fitted.resize(m_patches.size(), 0);
    if(!m_fitted[p]) { m_fit[p] = fit_of(m_patches.faces[p]); m_fitted[p] = 1; }
    return m_fit[p];
  }
  void forget(Index p) { if(p < m_fitted.size()) m_fitted[p] = 0; }
  // as the merge judges: a primitive within `maximum_merge_residual` edge lengths, and at
  // least the minimum cluster size
  bool on_one_primitive(Index p)
  {
    return m_patches.faces[p].size() >= m_minimum_faces && (*this)(p).primitive.kind != Fitted_primitive::NONE &&
           (*this)(p).residual_per_edge <= m_s.automatic.maximum_merge_residual;
  }
  bool on_one_primitive(const std::vector<Index>& faces, const Patch_fit& fit) const
  {
    return faces.size() >= m_minimum_faces && fit.residual_per_edge <= m_s.automatic.maximum_merge_residual;
  }

private:
  const Mesh_state& m_st;
  const G2_settings& m_s;
  const Patch_set& m_patches;
  G2_scratch& m_scratch;
  std::size_t m_minimum_faces;
  std::vector<Patch_fit> m_fit;
  std::vector<char> m_fitted;
};

// One growth of `grower` into `misfit`, as piece[f] of the misfit's faces: TAKEN for the faces
// the grower takes, FIRST_PIECE + i for piece i of what is left (every other face NO_FACE).
struct Growth
{
  static constexpr Index TAKEN = 0, FIRST_PIECE = 1;
  Index grower, misfit;
  std::size_t number_of_pieces_left = 0;
};

// The misfit's faces on the grower's primitive `g` and connected to the grower; returns
// whether there are any.
inline bool take_faces_on_primitive(const Mesh_state& st, const G2_settings& s, const Patch_set& patches,
                                    const Growth& growth, const Patch_fit& g, std::vector<Index>& piece,
                                    std::vector<Index>& queue)
{
  const Face_graph_arrays& a = st.arrays;
  const double tolerance = s.automatic.primitive_growth_tolerance * g.mean_edge_length;
  const double minimum_cosine = std::cos(s.automatic.primitive_growth_angle * CGAL_PI / 180.);
  auto on_primitive = [&](Index f) { return face_on_primitive(st, f, g.primitive, tolerance, minimum_cosine); };
  queue.clear();
  for(Index f : patches.faces[growth.misfit])
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index h = a.corner_neighbor[c];
      const bool crossable = h != NO_FACE && !st.barrier_corner[c] && st.g1[h] == st.g1[f];
      if(piece[f] == NO_FACE && crossable && patches.labels[h] == growth.grower && on_primitive(f))
      {
        piece[f] = Growth::TAKEN;
        queue.push_back(f);
      }
    }
  grow_faces_from_queue(a, piece, [&](Index, std::size_t c, Index h) {
    return !st.barrier_corner[c] && patches.labels[h] == growth.misfit && on_primitive(h);
  }, queue);
  return !queue.empty(); // the queue holds the faces taken
}

// Where the two surfaces are tangent, the grower reaches a few rows into the pieces left (a
// cylinder leaves a torus quadratically): the faces taken that lie nearer a piece's own
// primitive go back to it, grown from the piece (without it, the elbow's torus kept 8 % of
// each leg).
inline void give_back_to_pieces(const Mesh_state& st, const Patch_set& patches, const Growth& growth,
                                const std::vector<std::vector<Index>>& pieces_left, const std::vector<Patch_fit>& fit_left,
                                const Patch_fit& g, std::vector<Index>& piece, std::vector<Index>& queue)
{
  const Face_graph_arrays& a = st.arrays;
  const std::vector<Index>& misfit_faces = patches.faces[growth.misfit];
  for(Index f : misfit_faces)
    if(piece[f] == Growth::TAKEN) piece[f] = NO_FACE; // open to the pieces' growth
  queue.clear();
  for(const std::vector<Index>& r : pieces_left) queue.insert(queue.end(), r.begin(), r.end());
  grow_faces_from_queue(a, piece, [&](Index f, std::size_t c, Index h) {
    const Fitted_primitive& own = fit_left[piece[f] - Growth::FIRST_PIECE].primitive;
    return !st.barrier_corner[c] && patches.labels[h] == growth.misfit &&
           face_distance_to_primitive(a, h, own) < face_distance_to_primitive(a, h, g.primitive);
  }, queue);
  for(Index f : misfit_faces)
    if(piece[f] == NO_FACE) piece[f] = Growth::TAKEN;
}

// Tries the growth of `growth.grower` into `growth.misfit` (labels in `piece`, see Growth):
// the faces on the grower's primitive, then what is left in connected pieces, each of which
// must lie on a primitive of its own, then the give-back. Returns whether anything changes.
inline bool try_growth(const Mesh_state& st, const G2_settings& s, const Patch_set& patches, Patch_fits& fits,
                       Growth& growth, std::vector<Index>& piece, std::vector<Index>& queue)
{
  const Face_graph_arrays& a = st.arrays;
  const Patch_fit& g = fits(growth.grower);
  bool accept = take_faces_on_primitive(st, s, patches, growth, g, piece, queue);
  // what is left of the misfit, in connected pieces
  Index next_piece = Growth::FIRST_PIECE;
  std::vector<std::vector<Index>> pieces_left;
  for(Index f : patches.faces[growth.misfit])
  {
    if(piece[f] != NO_FACE) continue;
    grow_faces(a, piece, f, next_piece++, [&](Index, std::size_t c, Index h) {
      return !st.barrier_corner[c] && patches.labels[h] == growth.misfit;
    }, queue);
    pieces_left.emplace_back(queue.begin(), queue.end());
  }
  growth.number_of_pieces_left = pieces_left.size();
  std::vector<Patch_fit> fit_left;
  for(std::vector<Index>& r : pieces_left)
  {
    if(!accept) break;
    std::sort(r.begin(), r.end());
    fit_left.push_back(fits.fit_of(r));
    accept = fits.on_one_primitive(r, fit_left.back());
  }
  if(!accept) return false;
  give_back_to_pieces(st, patches, growth, pieces_left, fit_left, g, piece, queue);
  // nothing changes when all went back and the misfit is still one piece
  return pieces_left.size() > 1 || std::any_of(patches.faces[growth.misfit].begin(), patches.faces[growth.misfit].end(),
                                               [&](Index f) { return piece[f] == Growth::TAKEN; });
}

// Writes a growth: the faces taken join the grower, the first piece left keeps the misfit's
// id, the others get new ids (with the misfit's markers).
inline void apply_growth(const Growth& growth, const std::vector<Index>& piece, Patch_set& patches)
{
  const std::size_t old_size = patches.size();
  for(Index f : patches.faces[growth.misfit])
    if(piece[f] == Growth::TAKEN) patches.labels[f] = growth.grower;
    else if(piece[f] > Growth::FIRST_PIECE) patches.labels[f] = Index(old_size + piece[f] - Growth::FIRST_PIECE - 1);
  const std::size_t n = old_size + growth.number_of_pieces_left - (growth.number_of_pieces_left == 0 ? 0 : 1);
  const std::pair<Curvature_type, std::vector<double>> misfit_markers = patches.markers[growth.misfit];
  patches.markers.resize(n, misfit_markers);
  patches.rebuild_faces(n);
}

// Step 3 (issue 14, tangent primitives whose curvatures overlap: a torus bend between
// cylinders of its tube radius, a torus fillet running into a cylindrical one): a patch that
// lies on one primitive, the largest first, takes from a neighbour that lies on none the
// faces, connected to it, whose nodes lie on its primitive. The move stands only if each
// piece left of the neighbour then lies on a primitive of its own; a freeform neighbour stays
// as it was. One growth per round. Returns whether any faces moved.
inline bool grow_primitives_into_misfits(const Mesh_state& st, const G2_settings& s, Patch_set& patches,
                                         std::size_t first_domain, G2_scratch& scratch)
{
  Patch_fits fits(st, s, patches, scratch);
  const std::size_t maximum_rounds =
    s.automatic.growth_rounds_per_patch * patches.size() + s.automatic.growth_round_allowance;
  std::set<std::pair<Index, Index>> tried; // (grower, misfit) pairs that failed, while both are unchanged
  std::vector<Index> queue, piece(st.arrays.number_of_faces, NO_FACE);
  bool moved = false;
  for(std::size_t round = 0; round < maximum_rounds; ++round)
  {
    // either of two neighbours may grow into the other; the largest growers first: their fits are the surest
    std::vector<std::pair<Index, Index>> candidates;
    for(const auto& pq : neighbouring_patches(st, s, patches, first_domain))
    {
      candidates.push_back(pq);
      candidates.emplace_back(pq.second, pq.first);
    }
    std::sort(candidates.begin(), candidates.end());
    std::stable_sort(candidates.begin(), candidates.end(), [&](const auto& x, const auto& y) {
      return patches.faces[x.first].size() > patches.faces[y.first].size();
    });
    bool applied = false;
    for(const auto& gm : candidates)
    {
      Growth growth{gm.first, gm.second};
      if(tried.count(gm) || !can_hold_two_patches(patches.faces[growth.misfit].size(), fits.minimum_faces())) continue;
      if(!fits.on_one_primitive(growth.grower) || fits.on_one_primitive(growth.misfit)) continue;
      tried.insert(gm);
      applied = try_growth(st, s, patches, fits, growth, piece, queue);
      const std::vector<Index> misfit_faces = patches.faces[growth.misfit];
      if(applied)
      {
        apply_growth(growth, piece, patches);
        fits.forget(growth.grower);
        fits.forget(growth.misfit);
        // pairs with a changed patch may succeed now
        for(auto it = tried.begin(); it != tried.end();)
          it = (it->first == growth.grower || it->second == growth.grower || it->first == growth.misfit ||
                it->second == growth.misfit) ? tried.erase(it) : std::next(it);
      }
      for(Index f : misfit_faces) piece[f] = NO_FACE;
      if(applied) break;
    }
    if(!applied) break;
    moved = true;
  }
  return moved;
}

// Pieces of one smooth (freeform) surface join (the misfit split's last step, and step 5b of
// the automatic mode). `piece` maps a face to its piece while joining (NO_FACE elsewhere; the
// caller clears it); `may_enter(c, g)` says whether a seam may cross corner c into face g.
template <typename MayEnter>
class Smooth_surface_join
{
public:
  Smooth_surface_join(const Mesh_state& st, const G2_settings& s, const Patch_fits& fits, std::vector<Index>& piece,
                      MayEnter may_enter)
    : m_st(st), m_s(s), m_fits(fits), m_piece(piece), m_may_enter(may_enter)
  {}

  // Pieces that meet with continuous curvature on their seam are one smooth (freeform) surface:
  // curvature variation alone is no boundary. The jump is measured, not taken from the
  // pieces' primitives: on a freeform face, each primitive fits its piece only roughly, worst
  // on the seam where its growth stopped (a plane piece and a bump's sphere piece differ by
  // the bump's whole curvature there), while two exact primitives (a fillet and its corner
  // torus) meet with their true jump. It is the norm of the difference of the mean measured
  // shape operators one and two faces either side of the seam, against the largest of the
  // primitives' median curvature on the seam, the two measured ones, and one over the two
  // pieces' size (a jump below that bends neither piece visibly); below
  // `minimum_curvature_jump` of it, the pieces join. Unless their union fits a primitive
  // `distinct_ratio` times worse than either piece its own: then they are two surfaces whose
  // jump is too small to measure (two fillets of one radius along edges a few degrees apart),
  // not one freeform face, whose pieces each fit only roughly (the misfit split passes
  // `distinct_surfaces_fit_ratio`, step 5b `freeform_join_fit_ratio`).
  // Returns `pieces` joined, the two of a pair only when `allowed(fit of one, fit of the
  // other)`; `piece` receives each face's piece.
  template <typename Allowed>
  std::vector<std::vector<Index>> operator()(std::vector<std::vector<Index>> pieces, Allowed allowed, double distinct_ratio)
  {
    const Face_graph_arrays& a = m_st.arrays;
    const std::size_t n = pieces.size();
    std::vector<Patch_fit> fit(n);
    std::vector<Bounding_box> box(n);
    for(std::size_t k = 0; k < n; ++k)
    {
      for(Index f : pieces[k]) m_piece[f] = Index(k);
      fit[k] = m_fits.fit_of(pieces[k]);
      for(Index f : pieces[k])
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c) box[k].add(a.point(a.corner_vertex[c]));
    }
    // each pair of pieces' seam: its nodes with the normal of their record, its faces either side
    struct Seam
    {
      std::vector<std::pair<Index, Vec3>> nodes;
      std::vector<Index> first_faces, second_faces;
    };
    std::map<std::pair<Index, Index>, Seam> seams;
    for(std::size_t k = 0; k < n; ++k)
      for(Index f : pieces[k])
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        {
          const Index g = a.corner_neighbor[c];
          if(g == NO_FACE || !may_cross(c, g) || m_piece[g] <= Index(k)) continue; // each pair once
          Seam& seam = seams[{Index(k), m_piece[g]}];
          const Curvature_record& r = m_st.corner(c);
          if(r.valid) seam.nodes.emplace_back(a.corner_vertex[c], r.normal());
          seam.first_faces.push_back(f);
          seam.second_faces.push_back(g);
        }
    std::vector<Index> root(n);
    for(std::size_t k = 0; k < n; ++k) root[k] = Index(k);
    auto find = [&](Index x) { while(root[x] != x) x = root[x] = root[root[x]]; return x; };
    for(auto& pair_seam : seams)
    {
      const Index i = pair_seam.first.first, j = pair_seam.first.second;
      Seam& seam = pair_seam.second;
      if(fit[i].primitive.kind == Fitted_primitive::NONE || fit[j].primitive.kind == Fitted_primitive::NONE ||
         seam.nodes.empty() || !allowed(fit[i], fit[j]))
        continue;
      std::vector<double> curvature;
      for(const auto& node : seam.nodes)
      {
        const Vec3 p = a.point(node.first);
        const Eigen::Vector3d x(p[0], p[1], p[2]), normal(node.second[0], node.second[1], node.second[2]);
        curvature.push_back((std::max)(fit[i].primitive.shape_operator(x, normal).norm(),
                                       fit[j].primitive.shape_operator(x, normal).norm()));
      }
      for(std::vector<Index>* faces : {&seam.first_faces, &seam.second_faces}) // a face meets a seam at 1-2 corners
      {
        std::sort(faces->begin(), faces->end());
        faces->erase(std::unique(faces->begin(), faces->end()), faces->end());
      }
      const Eigen::Matrix3d measured_i = measured_shape_operator_near(seam.first_faces, i),
                            measured_j = measured_shape_operator_near(seam.second_faces, j);
      Bounding_box both = box[i];
      both.add(box[j].lo);
      both.add(box[j].hi);
      const double scale = (std::max)({quantile_in_place(curvature, 0.5), measured_i.norm(), measured_j.norm(),
                                       1. / both.diagonal()});
      // the union's fit only for the pairs the jump would join
      if((measured_i - measured_j).norm() <= m_s.automatic.minimum_curvature_jump * scale &&
         !two_surfaces(pieces[i], pieces[j], fit[i], fit[j], distinct_ratio))
        root[find(i)] = find(j);
    }
    std::vector<std::vector<Index>> joined;
    std::vector<Index> joined_id(n, NO_FACE);
    for(std::size_t k = 0; k < n; ++k)
    {
      const Index r = find(Index(k));
      if(joined_id[r] == NO_FACE) { joined_id[r] = Index(joined.size()); joined.emplace_back(); }
      std::vector<Index>& out = joined[joined_id[r]];
      out.insert(out.end(), pieces[k].begin(), pieces[k].end());
    }
    for(std::vector<Index>& r : joined) std::sort(r.begin(), r.end());
    return joined;
  }

private:
  bool may_cross(std::size_t c, Index g) const { return m_piece[g] != NO_FACE && m_may_enter(c, g); }

  // Whether the union of two pieces (sorted faces, their fits) fits a primitive of its own
  // `distinct_ratio` times worse than the worse of the two, and beyond
  // `exact_primitive_residual` (two exact pieces of one surface differ by rounding alone).
  bool two_surfaces(const std::vector<Index>& first, const std::vector<Index>& second, const Patch_fit& first_fit,
                    const Patch_fit& second_fit, double distinct_ratio)
  {
    std::vector<Index> both;
    both.reserve(first.size() + second.size());
    std::merge(first.begin(), first.end(), second.begin(), second.end(), std::back_inserter(both));
    const Patch_fit union_fit = m_fits.fit_of(both);
    const double worse = (std::max)(first_fit.residual_per_edge, second_fit.residual_per_edge);
    return union_fit.primitive.kind != Fitted_primitive::NONE &&
           union_fit.residual_per_edge > (std::max)(distinct_ratio * worse,
                                       m_s.automatic.exact_primitive_residual);
  }

  // The mean measured shape operator (k1 d1 d1^T + k2 d2 d2^T of the corners' records) over
  // the faces of piece k one and two faces from `seam_faces`, its faces on a seam; over those
  // when the piece is narrower. Not the seam's own faces: their nodes' fits straddle the seam.
  // `seam_faces` holds each face once.
  Eigen::Matrix3d measured_shape_operator_near(const std::vector<Index>& seam_faces, Index k) const
  {
    const Face_graph_arrays& a = m_st.arrays;
    std::unordered_set<Index> seen(seam_faces.begin(), seam_faces.end());
    std::vector<Index> band, ring = seam_faces, next;
    for(int depth = 1; depth <= 2; ++depth, ring.swap(next))
    {
      next.clear();
      for(Index f : ring)
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        {
          const Index g = a.corner_neighbor[c];
          if(g != NO_FACE && m_piece[g] == k && may_cross(c, g) && seen.insert(g).second) next.push_back(g);
        }
      band.insert(band.end(), next.begin(), next.end());
    }
    const std::vector<Index>& faces = band.empty() ? seam_faces : band;
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    std::size_t records = 0;
    for(Index f : faces)
      for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
      {
        const Curvature_record& r = m_st.corner(c);
        if(!r.valid) continue;
        const Curvature_record::Vector d1 = r.max_direction(), d2 = r.min_direction();
        const Eigen::Vector3d e1(d1[0], d1[1], d1[2]), e2(d2[0], d2[1], d2[2]);
        sum += r.k1 * e1 * e1.transpose() + r.k2 * e2 * e2.transpose();
        ++records;
      }
    return records == 0 ? sum : Eigen::Matrix3d(sum / double(records));
  }

  const Mesh_state& m_st;
  const G2_settings& m_s;
  const Patch_fits& m_fits;
  std::vector<Index>& m_piece;
  MayEnter m_may_enter;
};

// Step 4 (issue 30, "no misfit is left"): a patch that lies on no primitive is either one
// freeform face or several surfaces that curvature could not tell apart (two fillets of one
// radius along different edges, a plane and its fillets in one coarse G1 patch). Such a patch
// is covered by primitives grown one by one from the best-fitting seed, then by the sets of
// free faces that lie on primitives of their own; it splits into them when a few pieces cover
// it, and stays whole (freeform) when they do not.
class Misfit_split
{
public:
  // `piece` is NO_FACE on every face and is left so; `labels` are the patches' labels
  Misfit_split(const Mesh_state& st, const G2_settings& s, Patch_fits& fits, const std::vector<Index>& labels,
               std::vector<Index>& piece, std::vector<Index>& queue)
    : m_st(st), m_s(s), m_fits(fits), m_labels(labels), m_piece(piece), m_queue(queue),
      m_tolerance_per_edge(s.automatic.primitive_growth_tolerance),
      m_minimum_cosine(std::cos(s.automatic.primitive_growth_angle * CGAL_PI / 180.))
  {}

  // The pieces of patch `patch` (its faces `faces`), or none when they do not cover it (see
  // the class). A free face of the patch has piece NO_FACE, a face taken the id of its piece.
  std::vector<std::vector<Index>> operator()(Index patch, const std::vector<Index>& faces)
  {
    m_patch = patch;
    std::vector<std::vector<Index>> pieces;
    const double maximum_left_over = m_s.automatic.maximum_misfit_leftover * double(faces.size());
    bool rejected = false;
    std::size_t free_faces = faces.size(), left_over = 0;
    // each round takes a seed's faces at least, and a rejection ends it early: on a freeform
    // face, the small pieces pass the leftover bound after a few rounds
    while(!rejected && free_faces >= m_fits.minimum_faces())
    {
      std::vector<Index> seed = best_seed(faces, free_faces);
      if(seed.empty()) break;
      std::vector<Index> grown = grow(seed, Index(pieces.size()));
      free_faces -= grown.size();
      if(grown.size() < m_fits.minimum_faces())
      {
        for(Index f : grown) m_piece[f] = LEFT_OVER;
        left_over += grown.size();
        rejected = double(left_over) > maximum_left_over;
        continue;
      }
      pieces.push_back(std::move(grown));
      rejected = pieces.size() > m_s.automatic.maximum_misfit_pieces;
    }
    if(!rejected) free_faces -= keep_free_pieces_on_primitives(faces, pieces);
    rejected = rejected || pieces.size() < 2 || pieces.size() > m_s.automatic.maximum_misfit_pieces ||
               double(left_over + free_faces) > maximum_left_over;
    if(!rejected)
    {
      give_left_over_to_pieces(faces, pieces);
      join_pieces_of_one_smooth_surface(pieces);
    }
    for(Index f : faces) m_piece[f] = NO_FACE;
    if(rejected || pieces.size() < 2) pieces.clear();
    return pieces;
  }

private:
  static constexpr Index LEFT_OVER = NO_FACE - 1, SEEDING = NO_FACE - 2;

  // the growth's test, but for its own: across no barrier, into the patch
  bool may_enter(std::size_t c, Index g) const { return !m_st.barrier_corner[c] && m_labels[g] == m_patch; }

  // The first `misfit_seed_faces` free faces reached breadth-first from the free face f.
  std::vector<Index> neighbourhood(Index f)
  {
    const std::size_t size = m_s.automatic.misfit_seed_faces;
    grow_faces(m_st.arrays, m_piece, f, SEEDING,
               [&](Index, std::size_t c, Index g) { return m_queue.size() < size && may_enter(c, g); }, m_queue);
    for(Index g : m_queue) m_piece[g] = NO_FACE;
    std::vector<Index> out(m_queue.begin(), m_queue.end());
    std::sort(out.begin(), out.end());
    return out;
  }

  // Of evenly spread free faces, the neighbourhood that lies best on a primitive, if any lies
  // on one within the merge's residual.
  std::vector<Index> best_seed(const std::vector<Index>& faces, std::size_t free_faces)
  {
    const std::size_t stride = (std::max<std::size_t>)(1, free_faces / (std::max<std::size_t>)(1, m_s.automatic.misfit_seed_candidates));
    std::vector<Index> best;
    double best_residual = m_s.automatic.maximum_merge_residual;
    std::size_t k = 0;
    for(Index f : faces)
    {
      if(m_piece[f] != NO_FACE || k++ % stride != 0) continue;
      std::vector<Index> around = neighbourhood(f);
      if(around.size() < m_s.automatic.misfit_seed_faces) continue; // at an end of the free faces
      const Patch_fit fit = m_fits.fit_of(around);
      if(fit.primitive.kind != Fitted_primitive::NONE && fit.residual_per_edge <= best_residual)
      {
        best_residual = fit.residual_per_edge;
        best.swap(around);
      }
    }
    return best;
  }

  // Grows piece `id` from `seed` over the free faces on its primitive, refitted as it grows.
  std::vector<Index> grow(const std::vector<Index>& seed, Index id)
  {
    std::vector<Index> region = seed;
    for(Index f : region) m_piece[f] = id;
    for(std::size_t refit = 0; refit < m_s.automatic.misfit_refits; ++refit)
    {
      const Patch_fit fit = m_fits.fit_of(region);
      if(fit.primitive.kind == Fitted_primitive::NONE) break;
      const std::size_t before = region.size();
      m_queue.assign(region.begin(), region.end());
      grow_faces_from_queue(m_st.arrays, m_piece, [&](Index, std::size_t c, Index g) {
        return may_enter(c, g) && face_lies_on(m_st, g, fit, m_tolerance_per_edge, m_minimum_cosine);
      }, m_queue);
      region.assign(m_queue.begin(), m_queue.end());
      std::sort(region.begin(), region.end());
      if(region.size() == before) break;
    }
    return region;
  }

  // The free faces left where no seed fits (a seed has `misfit_seed_faces`): each connected
  // set of them that lies on a primitive of its own is a piece too. A corner blend of 17 faces
  // between three fillets is no seed once the fillets have taken a row of it; the planes of 2
  // triangles that an STL tessellation puts beside a fillet have too few nodes for a fit, but
  // lie on one plane exactly (is_plane_of_few_nodes). Returns the faces the new pieces
  // took.
  std::size_t keep_free_pieces_on_primitives(const std::vector<Index>& faces, std::vector<std::vector<Index>>& pieces)
  {
    std::size_t taken = 0;
    for(Index f : faces)
    {
      if(m_piece[f] != NO_FACE) continue;
      const Index id = Index(pieces.size());
      grow_faces(m_st.arrays, m_piece, f, id, [&](Index, std::size_t c, Index g) { return may_enter(c, g); }, m_queue);
      std::vector<Index> region(m_queue.begin(), m_queue.end());
      std::sort(region.begin(), region.end());
      const Patch_fit fit = m_fits.fit_of(region);
      if((fit.primitive.kind != Fitted_primitive::NONE && fit.residual_per_edge <= m_s.automatic.maximum_merge_residual) ||
         is_plane_of_few_nodes(m_st, m_s, region))
      {
        taken += region.size();
        pieces.push_back(std::move(region));
      }
      else
        for(Index g : region) m_piece[g] = SEEDING; // looked at; freed below
    }
    for(Index f : faces)
      if(m_piece[f] == SEEDING) m_piece[f] = NO_FACE;
    return taken;
  }

  // The faces on no piece's primitive join the piece they touch first, breadth-first from all.
  void give_left_over_to_pieces(const std::vector<Index>& faces, std::vector<std::vector<Index>>& pieces)
  {
    for(Index f : faces)
      if(m_piece[f] == LEFT_OVER) m_piece[f] = NO_FACE;
    m_queue.clear();
    for(const std::vector<Index>& r : pieces) m_queue.insert(m_queue.end(), r.begin(), r.end());
    grow_faces_from_queue(m_st.arrays, m_piece, [&](Index, std::size_t c, Index g) { return may_enter(c, g); }, m_queue);
    for(std::vector<Index>& r : pieces) r.clear();
    for(Index f : faces) pieces[m_piece[f] == NO_FACE ? 0 : m_piece[f]].push_back(f); // unreached: the first piece
  }

  // see Smooth_surface_join
  void join_pieces_of_one_smooth_surface(std::vector<std::vector<Index>>& pieces)
  {
    auto may_cross = [&](std::size_t c, Index g) { return may_enter(c, g); };
    Smooth_surface_join<decltype(may_cross)> join(m_st, m_s, m_fits, m_piece, may_cross);
    pieces = join(std::move(pieces), [](const Patch_fit&, const Patch_fit&) { return true; },
                  m_s.automatic.distinct_surfaces_fit_ratio);
  }

  const Mesh_state& m_st;
  const G2_settings& m_s;
  Patch_fits& m_fits;
  const std::vector<Index>& m_labels;
  std::vector<Index>& m_piece;
  std::vector<Index>& m_queue;
  double m_tolerance_per_edge, m_minimum_cosine;
  Index m_patch = NO_FACE;
};

// Step 4: every patch from `first_domain` on, outside G1 patches with user markers, that lies
// on no primitive is split by Misfit_split when its pieces cover it. Returns whether any split.
inline bool split_misfits(const Mesh_state& st, const G2_settings& s, Patch_set& patches, std::size_t first_domain,
                          G2_scratch& scratch)
{
  Patch_fits fits(st, s, patches, scratch);
  std::vector<Index> piece(st.arrays.number_of_faces, NO_FACE), queue;
  Misfit_split split(st, s, fits, patches.labels, piece, queue);
  const std::size_t old_size = patches.size();
  std::size_t next_id = old_size;
  for(std::size_t p = first_domain; p < old_size; ++p)
  {
    const std::vector<Index>& faces = patches.faces[p];
    if(!can_hold_two_patches(faces.size(), fits.minimum_faces()) || s.user_markers.count(st.g1[faces.front()]) != 0) continue;
    const Patch_fit& whole = fits(Index(p));
    if(whole.primitive.kind != Fitted_primitive::NONE && whole.residual_per_edge <= s.automatic.minimum_misfit_residual)
      continue;
    const std::vector<std::vector<Index>> pieces = split(Index(p), faces);
    for(std::size_t k = 1; k < pieces.size(); ++k, ++next_id)
      for(Index f : pieces[k]) patches.labels[f] = Index(next_id);
  }
  if(next_id == old_size) return false;
  patches.markers.resize(next_id, {Curvature_type::MEAN, {}});
  patches.rebuild_faces(next_id);
  return true;
}

// Gives the faces of patch p that are apart from one another (after faces left it) new ids.
inline void split_into_connected_pieces(const Mesh_state& st, Patch_set& patches, Index p, std::vector<Index>& region,
                                        std::vector<Index>& queue)
{
  const Face_graph_arrays& a = st.arrays;
  const std::vector<Index> faces = patches.faces[p];
  for(Index f : faces) region[f] = NO_FACE;
  Index pieces = 0;
  for(Index seed : faces)
  {
    if(region[seed] != NO_FACE) continue;
    const Index id = pieces == 0 ? p : Index(patches.size());
    grow_faces(a, region, seed, id, [&](Index, std::size_t, Index g) { return patches.labels[g] == p; }, queue);
    if(pieces++ == 0) continue;
    patches.faces.emplace_back();
    patches.markers.push_back(patches.markers[p]);
    for(Index f : queue) patches.faces[id].push_back(f);
  }
  if(pieces < 2) return;
  patches.faces[p].clear();
  for(Index f : faces)
    if(region[f] == p) patches.faces[p].push_back(f);
    else patches.labels[f] = region[f];
  for(std::size_t q = patches.size() - (pieces - 1); q < patches.size(); ++q)
    std::sort(patches.faces[q].begin(), patches.faces[q].end());
}

// Step 5 (issue 30 item 2: strips a few elements wide): a face on a patch's border that lies
// off its patch's primitive (or its patch lies on none) and on a neighbour's joins that
// neighbour, one border layer per round, for at most `border_face_rounds` rounds. Where a
// fillet is two elements wide, curvature cuts it across into pieces of 8-20 faces, each with
// a face or two of the planes beside it; such a piece lies along no one primitive, so its
// neighbours on the fillet cannot merge with it (`rand_0007`: a 538-face fillet in 9 pieces).
// "Lies on": the nodes within the growth's tolerance, the face's normal within
// `merge_normal_angle`; a patch's primitive counts only when the patch lies along it, as the
// merge's own fits. A face that lies on its own primitive only loosely (not within
// `freeform_border_share` of both tolerances) joins a neighbour whose primitive it lies on
// within that share: a tessellated fillet's first row of slivers is 11 degrees off the plane
// beside it and within the plane patch's tolerance, but on the fillet's cylinder exactly
// (session 21: STL coarse recall 0.783 -> 0.812). A face that lies on its own primitive
// strictly still joins a neighbour whose primitive fits it exactly and holds the face's nodes
// far closer (`closer_primitive_ratio`): a fine fillet's first row beside a plane of long
// slivers is within the share of the plane's tolerances, whose unit is the slivers' mean edge
// (session 24: STL coarse recall 0.857 -> 0.864, RI 0.9847 -> 0.9855). A face whose nodes
// lie on its patch's exact primitive within `exact_primitive_residual` lies on it strictly,
// whatever its nodes' estimated normals: on a coarse torus fillet those miss by over the
// share of the angle, and its faces went to the tangent plane beside it (session 28:
// `rand_0035` coarse recall 0.67 -> 0.83). A patch's own primitive counts when the patch
// lies on it and along it (as the merge's own fits): a strip of one row lies on a torus
// through its two circles of nodes, at 90 degrees. It is refitted only when the patch's faces
// change; the face lists stay increasing, so a kept fit is the one a refit would give
// (refitting every patch in every round: 17.0 s against 11.1 s for the whole automatic mode,
// summed over the scorer's 247 meshes, with the same patches). Returns whether any face moved.
// Step 5's tests of a face against a patch's own primitive (see own_fit_of), made when first
// needed and kept in `own` until the patch changes.
class Border_face_tests
{
public:
  Border_face_tests(const Mesh_state& st, const G2_settings& s, const Patch_set& patches, std::vector<Own_fit>& own,
                    G2_scratch& scratch)
    : m_st(st), m_s(s), m_patches(patches), m_own(own), m_scratch(scratch),
      m_tolerance(s.automatic.primitive_growth_tolerance),
      m_minimum_cosine(std::cos(s.automatic.merge_normal_angle * CGAL_PI / 180.)),
      m_share(s.automatic.freeform_border_share),
      m_strict_cosine(std::cos(m_share * s.automatic.merge_normal_angle * CGAL_PI / 180.))
  {}
  // whether `faces` lie on and along their primitive `fit` (fitted when fit.faces is 0)
  bool on_primitive(const std::vector<Index>& faces, Own_fit& fit) const
  {
    if(fit.faces == 0) fit = own_fit_of(m_st, m_s, faces, m_scratch.node_seen);
    return fit.along && fit.fit.primitive.kind != Fitted_primitive::NONE &&
           fit.fit.residual_per_edge <= m_s.automatic.maximum_merge_residual;
  }
  bool lies_on(Index f, const Patch_fit& fit) const { return face_lies_on(m_st, f, fit, m_tolerance, m_minimum_cosine); }
  // within `freeform_border_share` of both tolerances
  bool lies_strictly_on(Index f, const Patch_fit& fit) const
  {
    return m_share > 0. && face_lies_on(m_st, f, fit, m_share * m_tolerance, m_strict_cosine);
  }
  bool lies_on_patch(Index f, Index p) const { return on_primitive(m_patches.faces[p], m_own[p]) && lies_on(f, m_own[p].fit); }
  bool lies_strictly_on_patch(Index f, Index p) const
  {
    return on_primitive(m_patches.faces[p], m_own[p]) && lies_strictly_on(f, m_own[p].fit);
  }
  // p's primitive fits p exactly and holds the nodes of f as closely: then f's estimated
  // normals do not matter (on a coarse fillet, the nodes' quadrics straddle its tangent border)
  bool lies_exactly_on_patch(Index f, Index p) const
  {
    const double exact = m_s.automatic.exact_primitive_residual;
    return on_primitive(m_patches.faces[p], m_own[p]) && m_own[p].fit.residual_per_edge <= exact &&
           face_distance_to_primitive(m_st.arrays, f, m_own[p].fit.primitive) <= exact * m_own[p].fit.mean_edge_length;
  }
  // f lies on q's primitive, which fits its patch exactly, far closer than on p's (see
  // `closer_primitive_ratio`)
  bool lies_much_closer_to(Index f, Index q, Index p) const
  {
    const G2_automatic_settings& a = m_s.automatic;
    if(!(a.closer_primitive_ratio > 0.) || !lies_strictly_on_patch(f, q) || !(m_own[q].fit.residual_per_edge <= a.exact_primitive_residual))
      return false;
    const double to_own = face_distance_to_primitive(m_st.arrays, f, m_own[p].fit.primitive);
    return to_own > a.closer_primitive_floor * longest_edge(m_st, f) &&
           face_distance_to_primitive(m_st.arrays, f, m_own[q].fit.primitive) <= a.closer_primitive_ratio * to_own;
  }

private:
  const Mesh_state& m_st;
  const G2_settings& m_s;
  const Patch_set& m_patches;
  std::vector<Own_fit>& m_own;
  G2_scratch& m_scratch;
  double m_tolerance, m_minimum_cosine, m_share, m_strict_cosine;
};

// Step 5's candidate moves of one round, (face, the patch it joins): each face on a border in
// its G1 patch that lies off its patch's primitive and on a neighbour's, loosely on its own and
// strictly on a neighbour's, or strictly on its own and far closer on an exact neighbour's.
inline std::vector<std::pair<Index, Index>> border_face_moves(const Mesh_state& st, const G2_settings& s,
                                                              const Patch_set& patches, std::size_t first_domain,
                                                              const Border_face_tests& tests)
{
  const Face_graph_arrays& a = st.arrays;
  auto automatic = [&](Index f) { return in_automatic_domain(st, s, patches, first_domain, f); };
  std::vector<std::pair<Index, Index>> moves;
  for(Index f = 0; f < a.number_of_faces; ++f)
  {
    if(!automatic(f)) continue;
    const Index p = patches.labels[f];
    // asked: a neighbour in another patch was met; loosely / strictly: f lies on its own
    // primitive, not within the share / within it
    bool asked = false, loosely = false, strictly = false;
    for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
    {
      const Index g = a.corner_neighbor[c];
      if(g == NO_FACE || !automatic(g) || patches.labels[g] == p || st.g1[g] != st.g1[f] || st.barrier_corner[c]) continue;
      if(!asked)
      {
        asked = true;
        if(tests.lies_on_patch(f, p))
        {
          strictly = tests.lies_strictly_on_patch(f, p) || tests.lies_exactly_on_patch(f, p);
          loosely = !strictly;
        }
      }
      const Index q = patches.labels[g];
      if(strictly ? tests.lies_much_closer_to(f, q, p) : loosely ? tests.lies_strictly_on_patch(f, q) : tests.lies_on_patch(f, q))
      {
        moves.emplace_back(f, q);
        break;
      }
    }
  }
  return moves;
}

inline bool move_border_faces_to_their_primitives(const Mesh_state& st, const G2_settings& s, Patch_set& patches,
                                                  std::size_t first_domain, G2_scratch& scratch)
{
  const Face_graph_arrays& a = st.arrays;
  std::vector<Index> region(a.number_of_faces, NO_FACE), queue;
  std::vector<char> leaving(a.number_of_faces, 0);
  std::vector<Own_fit> own; // each patch's own primitive (see above), kept across rounds
  const Border_face_tests tests(st, s, patches, own, scratch);
  bool moved_any = false;
  for(std::size_t round = 0; round < s.automatic.border_face_rounds; ++round)
  {
    own.resize(patches.size());
    const std::vector<std::pair<Index, Index>> moves = border_face_moves(st, s, patches, first_domain, tests);
    // A patch on no primitive gives only the faces off the primitive of what is left of it,
    // when that lies on one: a fillet's faces next to its tangent neighbours lie on theirs
    // too. When it lies on none, the patch is freeform (a B-spline fillet whose faces next to
    // a plane lie near it) or several surfaces, and gives only the faces that lie on the
    // neighbour's primitive within `freeform_border_share` of the tolerances: a plane's own
    // faces lie on it to the fit's error, a fillet's first row by h^2 / 2r.
    for(const auto& fq : moves) leaving[fq.first] = 1;
    std::vector<Own_fit> rest_fit(patches.size());
    std::vector<char> examined(patches.size(), 0);
    for(const auto& fq : moves)
    {
      const Index p = patches.labels[fq.first];
      if(examined[p]) continue;
      examined[p] = 1;
      if(tests.on_primitive(patches.faces[p], own[p])) continue;
      std::vector<Index> rest;
      for(Index f : patches.faces[p])
        if(!leaving[f]) rest.push_back(f);
      if(!rest.empty() && !tests.on_primitive(rest, rest_fit[p])) rest_fit[p].along = false; // then the strict test
    }
    std::vector<Index> left, joined;
    for(const auto& fq : moves)
    {
      leaving[fq.first] = 0;
      const Index p = patches.labels[fq.first];
      const Own_fit& rest = rest_fit[p];
      if(rest.faces != 0 && (rest.along ? tests.lies_on(fq.first, rest.fit) : !tests.lies_strictly_on(fq.first, own[fq.second].fit)))
        continue;
      left.push_back(p);
      joined.push_back(fq.second);
      patches.labels[fq.first] = fq.second;
    }
    if(left.empty()) break;
    for(Index p : left) own[p] = Own_fit();
    for(Index q : joined) own[q] = Own_fit();
    patches.rebuild_faces(patches.size());
    std::sort(left.begin(), left.end());
    left.erase(std::unique(left.begin(), left.end()), left.end());
    for(Index p : left) split_into_connected_pieces(st, patches, p, region, queue);
    moved_any = true;
  }
  return moved_any;
}

// Before step 4: every plane of few nodes (is_plane_of_few_nodes) that meets a patch of fewer
// than 6 nodes becomes a patch of its own; the plane is the largest connected set of faces of
// one G1 patch, through a face of that small patch, that lies on one plane exactly. The
// recursion cuts an STL tessellation's rectangle of two triangles beside its fillet apart
// (`ps_pyocc_multishape_v3` STL fine: one triangle alone, its partner in the fillet's patch),
// or makes one patch of the rectangle and a sliver of the fillet (`ps_trimesh_base_interface`);
// step 6 then gave it all to the fillet. Joining every patch of too few nodes to a neighbour
// here instead (step 6 before step 4) lost 0.16 of recall on `rand_0008` STL fine.
inline void separate_planes_of_few_nodes(const Mesh_state& st, const G2_settings& s, Patch_set& patches,
                                         std::size_t first_domain)
{
  const Face_graph_arrays& a = st.arrays;
  const std::size_t small_faces = 4; // a patch of fewer than 6 nodes has at most 4 faces
  const double tolerance = s.automatic.exact_primitive_residual;
  std::vector<Index> plane;
  for(std::size_t p = first_domain, patches_before = patches.size(); p < patches_before; ++p)
    for(std::size_t i = 0; i < patches.faces[p].size() && patches.faces[p].size() <= small_faces; ++i)
    {
      if(s.user_markers.count(st.g1[patches.faces[p][i]]) != 0) break;
      // the plane grown face by face over the faces that keep it one plane of few nodes
      plane.assign(1, patches.faces[p][i]);
      bool too_many_nodes = false;
      for(std::size_t k = 0; k < plane.size() && !too_many_nodes; ++k)
        for(std::size_t c = a.face_start[plane[k]]; c < a.face_start[plane[k] + 1] && !too_many_nodes; ++c)
        {
          const Index f = plane[k], g = a.corner_neighbor[c];
          if(g == NO_FACE || st.barrier_corner[c] || st.g1[g] != st.g1[f] || patches.labels[g] < first_domain ||
             std::find(plane.begin(), plane.end(), g) != plane.end())
            continue;
          plane.push_back(g);
          const Nodes_on_plane nodes = nodes_on_one_plane(a, plane, tolerance);
          if(!nodes.on_plane) plane.pop_back();
          else too_many_nodes = nodes.nodes >= 6;
        }
      if(too_many_nodes || !is_plane_of_few_nodes(st, s, plane)) continue;
      std::sort(plane.begin(), plane.end());
      const Index holder = patches.labels[plane.front()];
      if(patches.faces[holder] == plane) continue; // a patch already
      const Index id = Index(patches.size());
      patches.faces.emplace_back();
      patches.markers.push_back(patches.markers[p]);
      for(Index f : plane)
      {
        std::vector<Index>& old = patches.faces[patches.labels[f]];
        old.erase(std::lower_bound(old.begin(), old.end(), f));
        patches.labels[f] = id;
      }
      patches.faces[id] = plane;
      i = std::size_t(-1); // the faces of p moved: look at what is left from its start
    }
}

// Step 5b (issue 30 item 5, one smooth freeform field): neighbouring patches of one G1
// patch, neither of which lies exactly on a primitive of its own (`exact_primitive_residual`)
// and one of which lies on none (beyond `maximum_merge_residual`), join when they meet with
// continuous curvature (Smooth_surface_join, as the misfit split's pieces) and their union
// fits at most `freeform_join_fit_ratio` times worse than the worse of the two. The
// recursion cuts a small freeform face where its curvature varies, and the misfit split
// never sees it whole, since each piece fits some primitive loosely (`rand_0001` medium: a
// B-spline face of 28 faces in two halves that fit cylinders at 0.07 and 0.24 edge lengths,
// their union 0.11). An exact primitive (a gmsh or CAD plane, cylinder, fillet) is a surface
// of its own, whatever its neighbour's curvature. Returns whether any joined.
inline bool join_neighbours_of_one_smooth_surface(const Mesh_state& st, const G2_settings& s, Patch_set& patches,
                                                  std::size_t first_domain, G2_scratch& scratch)
{
  Patch_fits fits(st, s, patches, scratch);
  std::vector<Index> piece(st.arrays.number_of_faces, NO_FACE);
  std::vector<std::vector<Index>> pieces;
  for(std::size_t p = first_domain; p < patches.size(); ++p)
    if(!patches.faces[p].empty() && in_automatic_domain(st, s, patches, first_domain, patches.faces[p].front()))
      pieces.push_back(patches.faces[p]);
  // G1 borders are barriers: the seams stay inside G1 patches
  auto may_enter = [&](std::size_t c, Index) { return !st.barrier_corner[c]; };
  Smooth_surface_join<decltype(may_enter)> join(st, s, fits, piece, may_enter);
  const double exact = s.automatic.exact_primitive_residual, loose = s.automatic.maximum_merge_residual;
  const std::vector<std::vector<Index>> joined = join(pieces, [&](const Patch_fit& x, const Patch_fit& y) {
    return x.residual_per_edge > exact && y.residual_per_edge > exact &&
           (std::max)(x.residual_per_edge, y.residual_per_edge) > loose;
  }, s.automatic.freeform_join_fit_ratio);
  if(joined.size() == pieces.size()) return false;
  for(const std::vector<Index>& faces : joined)
  {
    // the joined patch keeps the id of its largest part
    std::map<Index, std::size_t> parts;
    for(Index f : faces) ++parts[patches.labels[f]];
    if(parts.size() < 2) continue;
    const Index id = std::max_element(parts.begin(), parts.end(), [](const auto& x, const auto& y) {
                       return x.second < y.second;
                     })->first;
    for(const auto& part : parts) patches.faces[part.first].clear();
    for(Index f : faces) patches.labels[f] = id;
    patches.faces[id] = faces;
  }
  return true;
}

// Whether the nodes of `faces` lie on the primitive of the patch `patch` (its faces) within
// the merge's residual of its mean edge length; no when it fits none.
inline bool nodes_lie_on_patch(const Mesh_state& st, const G2_settings& s, const std::vector<Index>& patch,
                               const std::vector<Index>& faces, std::vector<char>& node_seen)
{
  const Patch_fit fit = fit_patches_primitive(st, patch, std::vector<Index>(), node_seen,
                                              s.automatic.primitive_sample_faces, s.automatic.primitive_refinement_steps);
  if(fit.primitive.kind == Fitted_primitive::NONE) return false;
  return nodes_rms_to_primitive(st, faces, fit.primitive, node_seen, s.automatic.primitive_sample_faces) <=
         s.automatic.maximum_merge_residual * fit.mean_edge_length;
}

// Step 6: a patch from `first_domain` on, outside G1 patches with user markers, with fewer
// than 6 nodes holds no primitive of its own (fit_patches_primitive needs 6), so it is no
// surface an engineer could name: it joins the neighbour in its G1 patch with which it shares
// the longest border (ties: the larger one). With clusters of one face, the faces between two
// grown regions stay as patches of 1-2 faces that fit neither neighbour (101 on a 19k-face
// filleted cylinder). A whole G1 patch, such as the two triangles of a tessellated plane, has
// no such neighbour and stays. A plane of few nodes (is_plane_of_few_nodes) joins only a
// neighbour whose primitive holds its nodes (a chord strip of a coarse cylinder), and stays
// when none does: an STL tessellation's rectangle beside its fillet. Returns whether any
// patch joined another.
inline bool absorb_patches_without_a_surface(const Mesh_state& st, const G2_settings& s, Patch_set& patches,
                                             std::size_t first_domain, G2_scratch& scratch)
{
  const Face_graph_arrays& a = st.arrays;
  // a connected set of k >= 5 triangles or quads has at least 6 nodes
  const std::size_t surely_enough_faces = 5, minimum_nodes = 6;
  bool any = false;
  std::vector<Index> nodes;
  std::map<Index, double> border, open_border;
  std::vector<std::size_t>& crossed = patches.creases_crossed;
  std::vector<char>& node_seen = scratch.node_seen;
  // a patch may join a neighbour that is too small itself; the union is looked at again
  for(bool changed = true; changed;)
  {
    changed = false;
    for(std::size_t p = first_domain; p < patches.size(); ++p)
    {
      const std::vector<Index>& faces = patches.faces[p];
      if(faces.empty() || faces.size() >= surely_enough_faces || s.user_markers.count(st.g1[faces.front()]) != 0)
        continue;
      nodes.clear();
      for(Index f : faces)
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c) nodes.push_back(a.corner_vertex[c]);
      std::sort(nodes.begin(), nodes.end());
      if(std::size_t(std::unique(nodes.begin(), nodes.end()) - nodes.begin()) >= minimum_nodes) continue;
      border.clear();
      open_border.clear();
      for(Index f : faces)
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1]; ++c)
        {
          const Index g = a.corner_neighbor[c];
          if(g == NO_FACE || st.g1[g] != st.g1[f] || patches.labels[g] == Index(p) || patches.labels[g] < first_domain)
            continue;
          const double length = norm(sub(a.point(a.corner_vertex[next_corner(a, f, c)]), a.point(a.corner_vertex[c])));
          border[patches.labels[g]] += length;
          if(!st.barrier_corner[c]) open_border[patches.labels[g]] += length;
        }
      // the neighbour of the longest border among those whose primitive holds its nodes, even
      // across a crease inside the G1 patch: a crease that such a patch lies across is none
      Index best = NO_FACE;
      for(const auto& qb : border)
        if((best == NO_FACE || qb.second > border[best]) &&
           nodes_lie_on_patch(st, s, patches.faces[qb.first], faces, node_seen))
          best = qb.first;
      const bool held = best != NO_FACE;
      if(!held)
      { // else the neighbour of the longest border without a crease (ties: the larger one)
        if(is_plane_of_few_nodes(st, s, faces)) continue;
        for(const auto& qb : open_border)
          if(best == NO_FACE || qb.second > open_border[best] ||
             (qb.second == open_border[best] && patches.faces[qb.first].size() > patches.faces[best].size()))
            best = qb.first;
        if(best == NO_FACE) continue;
      }
      for(Index f : faces) // the creases crossed to a holder, on both sides
        for(std::size_t c = a.face_start[f]; c < a.face_start[f + 1] && held; ++c)
        {
          const Index g = a.corner_neighbor[c];
          if(g == NO_FACE || !st.barrier_corner[c] || st.g1[g] != st.g1[f] || patches.labels[g] != best) continue;
          const Index u = a.corner_vertex[c];
          for(std::size_t d = a.face_start[g]; d < a.face_start[g + 1]; ++d)
            if(a.corner_neighbor[d] == f && a.corner_vertex[next_corner(a, g, d)] == u)
            {
              crossed.push_back(c);
              crossed.push_back(d);
            }
        }
      std::vector<Index> both;
      std::merge(patches.faces[best].begin(), patches.faces[best].end(), faces.begin(), faces.end(),
                 std::back_inserter(both));
      for(Index f : faces) patches.labels[f] = best;
      patches.faces[best].swap(both);
      patches.faces[p].clear();
      changed = any = true;
    }
  }
  std::sort(crossed.begin(), crossed.end());
  crossed.erase(std::unique(crossed.begin(), crossed.end()), crossed.end());
  return any;
}

// The automatic mode on the domains from `first_domain` on (Algorithm 1, step 2, beyond the
// paper), step by step. A domain of a G1 patch with user markers gets their one pass instead.
// `peak_separation` is automatic_peak_separations()'s; the histogram of each domain's first
// trial is appended to `domain_histograms`.
inline void automatic_g2_partition(const Mesh_state& st, const G2_settings& s,
                                   const Per_curvature_type<double>& peak_separation, Patch_set& patches,
                                   std::size_t first_domain, std::vector<Curvature_histogram>& domain_histograms,
                                   G2_scratch& scratch)
{
  // 1. Every domain split recursively, the domains and their pieces in parallel, each domain
  //    with new ids from a range of its own (no domain has more patches than faces); then the
  //    domains are committed in order, which numbers the patches as a sequential run would.
  //    The G2 stage of the 2M-face part (14 domains): 0.47 -> 0.28 s on two threads; of the
  //    2M-face torus (one domain): 1.12 -> 0.71-0.85 s.
  const std::size_t domains = patches.size();
  std::vector<std::size_t> automatic_domains;
  std::vector<Index> first_new_id(domains, 0);
  std::size_t next_free = domains;
  for(std::size_t d = first_domain; d < domains; ++d)
  {
    first_new_id[d] = Index(next_free);
    next_free += patches.faces[d].size();
    if(user_markers_of_domain(st, s, patches, d) == s.user_markers.end()) automatic_domains.push_back(d);
  }
  if(next_free >= std::size_t(NO_FACE)) throw Invalid_input("the mesh has too many faces for 32-bit patch ids");
  Scratch_per_thread<G2_scratch> thread_scratch;
  std::vector<Domain_split> splits = split_domains_recursively(st, s, peak_separation, patches.labels, patches.faces,
                                                               automatic_domains, first_new_id, thread_scratch);
  for(std::size_t d = first_domain; d < domains; ++d)
  {
    const auto user = user_markers_of_domain(st, s, patches, d);
    if(user != s.user_markers.end()) split_by_user_markers(st, s, patches, d, user->second, scratch);
    else commit_domain_split(splits[d], patches, &domain_histograms);
  }
  if(!s.automatic.merge_on_one_primitive) return;
  // 2. Neighbours whose union lies on one primitive merge.
  merge_patches_on_one_primitive(st, s, patches, first_domain);
  // 3. Primitives grow into misfits; the growth makes neighbours of pieces of one surface that
  //    a misfit kept apart, so the merge runs again.
  if(s.automatic.grow_primitives && grow_primitives_into_misfits(st, s, patches, first_domain, scratch))
    merge_patches_on_one_primitive(st, s, patches, first_domain);
  // 4. A patch on no primitive splits into the primitives that cover it, unless it is freeform;
  //    first the planes of few nodes that the recursion cut apart, or joined to a sliver of
  //    their neighbour, come out whole.
  separate_planes_of_few_nodes(st, s, patches, first_domain);
  if(s.automatic.split_misfits && split_misfits(st, s, patches, first_domain, scratch))
    merge_patches_on_one_primitive(st, s, patches, first_domain);
  // 5. Border faces go to the neighbour whose primitive they lie on, and the merge runs again.
  if(move_border_faces_to_their_primitives(st, s, patches, first_domain, scratch))
    merge_patches_on_one_primitive(st, s, patches, first_domain);
  //    Neighbours that are pieces of one freeform face join.
  join_neighbours_of_one_smooth_surface(st, s, patches, first_domain, scratch);
  // 6. What is too small to hold a surface joins a neighbour.
  absorb_patches_without_a_surface(st, s, patches, first_domain, scratch);
}

} // namespace internal
/// \endcond
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_G2_AUTOMATIC_H
