// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Paper section 2.2.2: the local histogram of nodal curvatures of one patch, its cubic
// spline (Eq. 1), and the automatic curvature markers (Algorithm 2.1, with the errata of
// the manual, section 2 "Histogram and markers": Eq. (2) reads y_i'' / min{y_j'' < 0} > threshold, and it selects peaks).

#ifndef CGAL_SURFACE_PARTITIONING_CURVATURE_HISTOGRAM_H
#define CGAL_SURFACE_PARTITIONING_CURVATURE_HISTOGRAM_H

#include <CGAL/Surface_partitioning/parameters.h>
#include <CGAL/Surface_partitioning/errors.h>
#include <CGAL/Surface_partitioning/curvature_record.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief the local curvature histogram of one patch, with its spline, peaks and markers.
 *
 * Bins are equal and cover [`minimum`, `maximum`] of the patch's valid nodal values; bin i
 * is centred at `centers[i]`. The spline interpolates (centre, count) with the bins beyond
 * the ends counting as 0; `second_derivatives[i]` is y_i'' of Eq. (1). `peaks` are bin
 * indices in increasing order and `markers` the curvature values between them (one fewer).
 */
struct Curvature_histogram
{
  Curvature_type type = Curvature_type::MEAN;  ///< the curvature type of the values
  double minimum = 0.;                         ///< left end of the first bin
  double maximum = 0.;                         ///< right end of the last bin
  double bin_width = 0.;                       ///< (maximum - minimum) / number of bins
  std::vector<double> centers;                 ///< bin centres
  std::vector<std::size_t> counts;             ///< values per bin
  std::vector<double> second_derivatives;      ///< y_i'' of the natural spline, Eq. (1)
  std::vector<std::size_t> peaks;              ///< peak bins (Algorithm 2.1)
  std::vector<double> markers;                 ///< automatic markers, increasing (valleys between peaks)
  std::size_t number_of_values = 0;   ///< valid values counted
  std::size_t number_of_excluded = 0; ///< NaN or infinite values left out (invalid records)

  /// the number of bins
  std::size_t number_of_bins() const { return counts.size(); }

  /// the bin of a value, clamped to the range
  std::size_t bin_of(double x) const
  {
    if(counts.empty() || !(bin_width > 0.)) return 0;
    const double t = std::floor((x - minimum) / bin_width);
    if(!(t > 0.)) return 0;
    return (std::min)(std::size_t(t), counts.size() - 1);
  }

  /// the spline of Eq. (1) at `x` (0 outside the outer knots)
  double spline(double x) const
  {
    const std::size_t n = counts.size();
    if(n == 0 || !(bin_width > 0.)) return 0.;
    const double h = bin_width;
    const double t = (x - (centers[0] - h)) / h; // knot -1 at centers[0] - h
    if(t < 0. || t > double(n + 1)) return 0.;
    const std::size_t i = (std::min)(std::size_t(t), n); // interval [knot i, knot i+1]
    auto y = [&](std::size_t k) { return (k == 0 || k == n + 1) ? 0. : double(counts[k - 1]); };
    auto d2 = [&](std::size_t k) { return (k == 0 || k == n + 1) ? 0. : second_derivatives[k - 1]; };
    const double A = double(i + 1) - t, B = 1. - A;
    return A * y(i) + B * y(i + 1) + ((A * A * A - A) * d2(i) + (B * B * B - B) * d2(i + 1)) * h * h / 6.;
  }
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Natural cubic spline on uniform knots (Numerical Recipes form): y''_{-1} = y''_n = 0 at
// the outer zero knots; solves y''_{i-1} + 4 y''_i + y''_{i+1} = 6 (y_{i+1} - 2 y_i + y_{i-1}) / h^2
// with the Thomas algorithm. Boost.Math's cubic B-spline does not give these y''.
inline std::vector<double> natural_spline_second_derivatives(const std::vector<double>& y, double h)
{
  const std::size_t n = y.size();
  std::vector<double> d2(n, 0.);
  if(n == 0 || !(h > 0.)) return d2;
  auto Y = [&](std::ptrdiff_t k) { return (k < 0 || k >= std::ptrdiff_t(n)) ? 0. : y[std::size_t(k)]; };
  std::vector<double> c(n, 0.), r(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
    r[i] = 6. * (Y(std::ptrdiff_t(i) + 1) - 2. * Y(std::ptrdiff_t(i)) + Y(std::ptrdiff_t(i) - 1)) / (h * h);
  // forward sweep of the tridiagonal (1, 4, 1) system
  double b = 4.;
  c[0] = 1. / b;
  d2[0] = r[0] / b;
  for(std::size_t i = 1; i < n; ++i)
  {
    b = 4. - c[i - 1];
    c[i] = 1. / b;
    d2[i] = (r[i] - d2[i - 1]) / b;
  }
  for(std::size_t i = n - 1; i-- > 0;) d2[i] -= c[i] * d2[i + 1];
  return d2;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief settings of Algorithm 2.1, with the paper's defaults.
 */
struct Marker_settings
{
  double peak_concavity_ratio = 0.05;  ///< Eq. (2), corrected: y_i'' / min{y_j'' < 0} must exceed it
  double peak_population_ratio = 0.05; ///< Eq. (3): y_i / sum y must exceed it
  double plateau_tolerance = 0.05;     ///< a plateau's bins stay within this fraction of its maximum
  double minimum_peak_separation = 0.; ///< peaks closer than this (curvature units) merge into the higher one (beyond the paper; 0 = off)
};

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief builds the histogram of `values` (paper, section 2.2.2) and fills its spline.
 * NaN and infinite values (invalid records) are excluded and counted. When all values are
 * equal, the range is widened symmetrically so that every value falls in the middle bin.
 *
 * With `outlier_fraction` > 0 (beyond the paper), the range runs from the `outlier_fraction`
 * to the 1 - `outlier_fraction` quantile of the values instead of their minimum and maximum,
 * and the values outside fall into the end bins: a few extreme estimates no longer squeeze
 * every true peak into a handful of bins.
 * \throws Invalid_input if `number_of_bins` is 0 or `outlier_fraction` is not in [0, 0.5)
 */
inline Curvature_histogram compute_curvature_histogram(const std::vector<double>& values, Curvature_type type,
                                                       std::size_t number_of_bins = 50,
                                                       double outlier_fraction = 0.)
{
  if(number_of_bins == 0) throw Invalid_input("number_of_bins must be at least 1");
  if(!(outlier_fraction >= 0. && outlier_fraction < 0.5)) throw Invalid_input("outlier_fraction must be in [0, 0.5)");
  Curvature_histogram h;
  h.type = type;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<double> finite;
  if(outlier_fraction > 0.) finite.reserve(values.size());
  for(double v : values)
  {
    if(!std::isfinite(v)) { ++h.number_of_excluded; continue; }
    lo = (std::min)(lo, v);
    hi = (std::max)(hi, v);
    ++h.number_of_values;
    if(outlier_fraction > 0.) finite.push_back(v);
  }
  if(outlier_fraction > 0. && finite.size() > 2)
  {
    const std::size_t last = finite.size() - 1;
    const std::size_t low = std::size_t(outlier_fraction * double(last) + 0.5), high = last - low;
    std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(high), finite.end());
    hi = finite[high];
    std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(low), finite.begin() + std::ptrdiff_t(high));
    lo = finite[low];
  }
  h.counts.assign(number_of_bins, 0);
  h.centers.assign(number_of_bins, 0.);
  h.second_derivatives.assign(number_of_bins, 0.);
  if(h.number_of_values == 0) return h;
  if(!(hi - lo > 1e-12 * (std::max)(1., (std::max)(std::abs(lo), std::abs(hi)))))
  {
    const double d = (std::max)(1e-9 * std::abs(lo), 1e-12);
    lo -= d;
    hi += d;
  }
  h.minimum = lo;
  h.maximum = hi;
  h.bin_width = (hi - lo) / double(number_of_bins);
  for(std::size_t i = 0; i < number_of_bins; ++i) h.centers[i] = lo + (double(i) + 0.5) * h.bin_width;
  for(double v : values)
    if(std::isfinite(v)) ++h.counts[h.bin_of(v)]; // values beyond the quantile range: end bins
  std::vector<double> y(h.counts.begin(), h.counts.end());
  h.second_derivatives = internal::natural_spline_second_derivatives(y, h.bin_width);
  return h;
}

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief finds the peaks and the markers of a histogram (Algorithm 2.1 with the errata of
 * the manual) and stores them in `h.peaks` and `h.markers`.
 *
 * Plateaus are found first: a maximal run of at least 2 bins whose counts stay within
 * `plateau_tolerance` of the run's maximum, with lower bins on both sides, is one peak at
 * its middle bin; Eq. (3) applies to the run's total count. Other bins are peaks when
 * y_i'' < 0, Eq. (2), Eq. (3) and Eq. (4) hold. Between two consecutive peaks, the marker is
 * the centre of the lowest bin; ties go to the bin nearest the midpoint of the two peaks.
 * \returns the number of markers
 */
inline std::size_t detect_curvature_markers(Curvature_histogram& h, const Marker_settings& s = Marker_settings())
{
  h.peaks.clear();
  h.markers.clear();
  const std::size_t n = h.counts.size();
  if(n == 0 || h.number_of_values == 0) return 0;
  auto y = [&](std::ptrdiff_t i) { return (i < 0 || i >= std::ptrdiff_t(n)) ? 0. : double(h.counts[std::size_t(i)]); };
  const double total = double(h.number_of_values);
  double min_negative = 0.;
  for(double d : h.second_derivatives) min_negative = (std::min)(min_negative, d);

  std::vector<char> in_plateau(n, 0);
  // Plateaus (the step inserted before step (1)).
  for(std::size_t b = 0; b < n;)
  {
    std::size_t e = b;
    double run_max = y(std::ptrdiff_t(b)), run_min = run_max;
    while(e + 1 < n)
    {
      const double next = y(std::ptrdiff_t(e + 1));
      const double mx = (std::max)(run_max, next), mn = (std::min)(run_min, next);
      if(!(mn >= (1. - s.plateau_tolerance) * mx) || mx <= 0.) break;
      run_max = mx;
      run_min = mn;
      ++e;
    }
    if(e > b && run_min > 0. && y(std::ptrdiff_t(b) - 1) < run_min && y(std::ptrdiff_t(e) + 1) < run_min)
    {
      double run_total = 0.;
      for(std::size_t i = b; i <= e; ++i) { run_total += y(std::ptrdiff_t(i)); in_plateau[i] = 1; }
      if(run_total / total > s.peak_population_ratio) h.peaks.push_back((b + e) / 2);
    }
    b = e + 1;
  }
  // Step (1): peaks.
  for(std::size_t i = 0; i < n; ++i)
  {
    if(in_plateau[i]) continue;
    const double d2 = h.second_derivatives[i];
    if(!(d2 < 0.)) continue;                                   // (1.1)
    if(!(d2 / min_negative > s.peak_concavity_ratio)) continue; // Eq. (2), corrected
    if(!(y(std::ptrdiff_t(i)) / total > s.peak_population_ratio)) continue; // Eq. (3)
    if(!(y(std::ptrdiff_t(i)) > y(std::ptrdiff_t(i) - 1) && y(std::ptrdiff_t(i)) > y(std::ptrdiff_t(i) + 1))) continue; // Eq. (4)
    h.peaks.push_back(i);
  }
  std::sort(h.peaks.begin(), h.peaks.end());
  // Beyond the paper: peaks closer than the separation merge into the higher one.
  if(s.minimum_peak_separation > 0. && h.peaks.size() > 1)
  {
    std::vector<std::size_t> kept;
    for(std::size_t p : h.peaks)
    {
      if(!kept.empty() && h.centers[p] - h.centers[kept.back()] < s.minimum_peak_separation)
      {
        if(h.counts[p] > h.counts[kept.back()]) kept.back() = p;
        continue;
      }
      kept.push_back(p);
    }
    h.peaks.swap(kept);
  }
  // Step (2): one valley between consecutive peaks.
  for(std::size_t j = 0; j + 1 < h.peaks.size(); ++j)
  {
    const std::size_t p = h.peaks[j], q = h.peaks[j + 1];
    if(q <= p + 1) { h.markers.push_back(0.5 * (h.centers[p] + h.centers[q])); continue; }
    std::size_t lowest = h.counts[p + 1];
    for(std::size_t i = p + 1; i < q; ++i) lowest = (std::min)(lowest, h.counts[i]); // (2.1.1)
    const double mid = 0.5 * double(p + q);
    std::size_t best = p + 1;
    double best_distance = std::numeric_limits<double>::infinity();
    for(std::size_t i = p + 1; i < q; ++i)                                            // (2.1.2)
      if(h.counts[i] == lowest && std::abs(double(i) - mid) < best_distance)
      {
        best = i;
        best_distance = std::abs(double(i) - mid);
      }
    h.markers.push_back(h.centers[best]);                                             // (2.1.3)
  }
  return h.markers.size();
}

/// \cond SKIP_IN_MANUAL
namespace internal {

template <typename NamedParameters>
Marker_settings marker_settings_from(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Marker_settings s;
  s.peak_concavity_ratio = choose_parameter(get_parameter(np, internal_np::peak_concavity_ratio), s.peak_concavity_ratio);
  s.peak_population_ratio = choose_parameter(get_parameter(np, internal_np::peak_population_ratio), s.peak_population_ratio);
  s.plateau_tolerance = choose_parameter(get_parameter(np, internal_np::plateau_tolerance), s.plateau_tolerance);
  for(double r : {s.peak_concavity_ratio, s.peak_population_ratio, s.plateau_tolerance})
    if(!(r >= 0. && r < 1.))
      throw Invalid_input("peak_concavity_ratio, peak_population_ratio and plateau_tolerance must be in [0, 1)");
  return s;
}

// The q-quantile (nearest rank) of the values in [first, last), whose order it changes (not
// the values); 0 for an empty range. Below, the same on a vector, and on a copy of a vector.
inline double quantile_in_place(double* first, double* last, double q)
{
  if(first == last) return 0.;
  const std::size_t n = std::size_t(last - first);
  const std::size_t k = std::min(n - 1, std::size_t(q * double(n - 1) + 0.5));
  std::nth_element(first, first + k, last);
  return first[k];
}

inline double quantile_in_place(std::vector<double>& v, double q) { return quantile_in_place(v.data(), v.data() + v.size(), q); }

inline double quantile(std::vector<double> v, double q) { return quantile_in_place(v, q); }

// Markers given by a user: finite and strictly increasing, else Invalid_input.
inline void check_markers(const std::vector<double>& markers)
{
  for(std::size_t i = 0; i < markers.size(); ++i)
  {
    if(!std::isfinite(markers[i])) throw Invalid_input("curvature markers must be finite numbers");
    if(i > 0 && !(markers[i - 1] < markers[i]))
      throw Invalid_input("curvature markers must be strictly increasing, got " + std::to_string(markers[i - 1]) +
                          " before " + std::to_string(markers[i]));
  }
}

} // namespace internal
/// \endcond

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_CURVATURE_HISTOGRAM_H
