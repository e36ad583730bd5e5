// Scores of a partition against ground-truth labels, area-weighted (benchmark helper).
#ifndef SP_BENCHMARK_PARTITION_SCORING_H
#define SP_BENCHMARK_PARTITION_SCORING_H

#include <algorithm>
#include <map>
#include <vector>

namespace sp_bench {

struct Scores
{
  double rand_index = 0.;       // area-weighted Rand index (pairs of surface points)
  double matched_accuracy = 0.; // area share of the best one-to-one patch matching
  std::size_t patches = 0, truth_patches = 0;
};

// Hungarian algorithm (maximisation) on a dense rows x cols matrix; returns the best total.
inline double best_matching(const std::vector<std::vector<double>>& w)
{
  const std::size_t n = std::max(w.size(), w.empty() ? 0 : w[0].size());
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
    if(p[j] >= 1 && p[j] <= w.size() && j <= w[p[j] - 1].size()) total += w[p[j] - 1][j - 1];
  return total;
}

inline Scores score(const std::vector<long>& result, const std::vector<long>& truth, const std::vector<double>& area)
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
  return s;
}

} // namespace sp_bench

#endif
