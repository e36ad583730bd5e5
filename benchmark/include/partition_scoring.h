// Scores of a partition against ground-truth labels (benchmark and test helper): by area (the
// Rand index, the matched accuracy) and per ground-truth patch, whatever its area (segment
// mIoU and patch recall, as the primitive-segmentation literature reports them: ParSeNet, HPNet).
#ifndef SP_BENCHMARK_PARTITION_SCORING_H
#define SP_BENCHMARK_PARTITION_SCORING_H

#include <algorithm>
#include <map>
#include <vector>

namespace sp_bench {

// The IoU at which a ground-truth patch counts as found (patch recall).
constexpr double found_patch_iou = 0.8;

struct Scores
{
  double rand_index = 0.;       // area-weighted Rand index (pairs of surface points)
  double matched_accuracy = 0.; // area share of the best one-to-one patch matching
  std::size_t patches = 0, truth_patches = 0;
  // per ground-truth patch: predicted and truth patches matched one to one by the Hungarian
  // algorithm on their IoU (by area); a patch left unmatched scores 0
  double segment_miou = 0.;     // the mean matched IoU over the ground-truth patches
  double patch_recall = 0.;     // the share of ground-truth patches with a matched IoU >= found_patch_iou
  std::vector<std::size_t> truth_faces; // per ground-truth patch: its faces
  std::vector<double> truth_iou;        // per ground-truth patch: its matched IoU
  // the ground-truth patches not found, by why (issue 30): no predicted patch holds 80 % of it
  // (split); else the predicted patch holding most of it holds most of another ground-truth
  // patch's area in the same sharp-edge region (merged inside a smooth region), or in another one
  // (merged across a true sharp edge that G1 does not see); `other`: it is held, but matched elsewhere
  std::size_t missed_split = 0, missed_merged_smooth = 0, missed_merged_sharp = 0, missed_other = 0;
};

// Hungarian algorithm (maximisation) on a dense rows x cols matrix; returns the best total, and
// with `column_of_row` the column matched to each row (-1 for none).
inline double best_matching(const std::vector<std::vector<double>>& w, std::vector<long>* column_of_row = nullptr)
{
  const std::size_t n = std::max(w.size(), w.empty() ? 0 : w[0].size());
  if(column_of_row) column_of_row->assign(w.size(), -1);
  if(n == 0) return 0.;
  std::vector<std::vector<double>> a(n + 1, std::vector<double>(n + 1, 0.));
  double big = 0.;
  for(const auto& r : w) for(double x : r) big = std::max(big, x);
  for(std::size_t i = 0; i < w.size(); ++i)
    for(std::size_t j = 0; j < w[i].size(); ++j) a[i + 1][j + 1] = big - w[i][j];
  for(std::size_t i = w.size(); i < n; ++i) for(std::size_t j = 0; j < n; ++j) a[i + 1][j + 1] = big;
  for(std::size_t i = 0; i < n; ++i) for(std::size_t j = (i < w.size() ? w[i].size() : 0); j < n; ++j) a[i + 1][j + 1] = big;
  std::vector<double> u(n + 1, 0.), v(n + 1, 0.);
  std::vector<std::size_t> p(n + 1, 0), way(n + 1, 0);
  for(std::size_t i = 1; i <= n; ++i)
  {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(n + 1, 1e300);
    std::vector<char> used(n + 1, 0);
    do
    {
      used[j0] = 1;
      const std::size_t i0 = p[j0];
      double delta = 1e300;
      std::size_t j1 = 0;
      for(std::size_t j = 1; j <= n; ++j)
        if(!used[j])
        {
          const double cur = a[i0][j] - u[i0] - v[j];
          if(cur < minv[j]) { minv[j] = cur; way[j] = j0; }
          if(minv[j] < delta) { delta = minv[j]; j1 = j; }
        }
      for(std::size_t j = 0; j <= n; ++j)
        if(used[j]) { u[p[j]] += delta; v[j] -= delta; }
        else minv[j] -= delta;
      j0 = j1;
    } while(p[j0] != 0);
    do { const std::size_t j1 = way[j0]; p[j0] = p[j1]; j0 = j1; } while(j0);
  }
  double total = 0.;
  for(std::size_t j = 1; j <= n; ++j)
    if(p[j] >= 1 && p[j] <= w.size() && j <= w[p[j] - 1].size())
    {
      total += w[p[j] - 1][j - 1];
      if(column_of_row) (*column_of_row)[p[j] - 1] = long(j - 1);
    }
  return total;
}

// `g1_truth` (the sharp-edge regions of the truth, per face; may be empty) sorts the misses.
inline Scores score(const std::vector<long>& result, const std::vector<long>& truth, const std::vector<double>& area,
                    const std::vector<long>& g1_truth = {})
{
  std::map<long, std::size_t> ri, ti;
  for(long r : result) ri.emplace(r, ri.size());
  for(long t : truth) ti.emplace(t, ti.size());
  std::vector<std::vector<double>> n(ri.size(), std::vector<double>(ti.size(), 0.));
  std::vector<double> a(ri.size(), 0.), b(ti.size(), 0.);
  double T = 0.;
  for(std::size_t f = 0; f < result.size(); ++f)
  {
    const std::size_t i = ri[result[f]], j = ti[truth[f]];
    n[i][j] += area[f]; a[i] += area[f]; b[j] += area[f]; T += area[f];
  }
  double sn = 0., sa = 0., sb = 0.;
  for(auto& r : n) for(double x : r) sn += x * x;
  for(double x : a) sa += x * x;
  for(double x : b) sb += x * x;
  Scores s;
  s.rand_index = 1. - (sa + sb - 2. * sn) / (T * T);
  s.matched_accuracy = best_matching(n) / T;
  s.patches = ri.size();
  s.truth_patches = ti.size();
  // per patch: IoU by area, matched with the truth as rows
  std::vector<std::vector<double>> iou(ti.size(), std::vector<double>(ri.size(), 0.));
  for(std::size_t i = 0; i < ri.size(); ++i)
    for(std::size_t j = 0; j < ti.size(); ++j)
      if(n[i][j] > 0.) iou[j][i] = n[i][j] / (a[i] + b[j] - n[i][j]);
  std::vector<long> match;
  best_matching(iou, &match);
  s.truth_faces.assign(ti.size(), 0);
  for(long t : truth) ++s.truth_faces[ti[t]];
  s.truth_iou.assign(ti.size(), 0.);
  for(std::size_t j = 0; j < ti.size(); ++j)
  {
    s.truth_iou[j] = match[j] >= 0 ? iou[j][std::size_t(match[j])] : 0.;
    s.segment_miou += s.truth_iou[j];
    s.patch_recall += s.truth_iou[j] >= found_patch_iou;
  }
  if(!ti.empty())
  {
    s.segment_miou /= double(ti.size());
    s.patch_recall /= double(ti.size());
  }
  // the misses, by why
  std::vector<long> region_of_truth(ti.size(), -1);
  if(g1_truth.size() == truth.size())
    for(std::size_t f = 0; f < truth.size(); ++f) region_of_truth[ti[truth[f]]] = g1_truth[f];
  for(std::size_t j = 0; j < ti.size(); ++j)
  {
    if(s.truth_iou[j] >= found_patch_iou) continue;
    std::size_t holder = 0;
    for(std::size_t i = 1; i < ri.size(); ++i)
      if(n[i][j] > n[holder][j]) holder = i;
    if(n[holder][j] < found_patch_iou * b[j]) { ++s.missed_split; continue; }
    std::size_t other = j;
    for(std::size_t k = 0; k < ti.size(); ++k)
      if(k != j && (other == j || n[holder][k] > n[holder][other])) other = k;
    if(other == j || n[holder][other] <= 0.) { ++s.missed_other; continue; }
    if(region_of_truth[j] >= 0 && region_of_truth[j] != region_of_truth[other]) ++s.missed_merged_sharp;
    else ++s.missed_merged_smooth;
  }
  return s;
}

} // namespace sp_bench

#endif
