// Algorithm 2.1 on synthetic histograms, and the spline of Eq. (1).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <CGAL/Surface_partitioning/curvature_histogram.h>
#include <CGAL/Surface_partitioning/IO/histogram_io.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace SP = CGAL::Surface_partitioning;

namespace {

// A histogram with given counts over [0, n) (bin i centred at i + 0.5).
SP::Curvature_histogram from_counts(const std::vector<std::size_t>& counts)
{
  std::vector<double> values;
  for(std::size_t i = 0; i < counts.size(); ++i)
    for(std::size_t k = 0; k < counts[i]; ++k) values.push_back(double(i) + 0.5);
  SP::Curvature_histogram h = SP::compute_curvature_histogram(values, SP::Curvature_type::MEAN, counts.size());
  // pin the range to [0, n] so that bin i is centred at i + 0.5
  h.minimum = 0.;
  h.maximum = double(counts.size());
  h.bin_width = 1.;
  for(std::size_t i = 0; i < counts.size(); ++i) h.centers[i] = double(i) + 0.5;
  h.counts = counts;
  h.second_derivatives = SP::internal::natural_spline_second_derivatives(std::vector<double>(counts.begin(), counts.end()), 1.);
  SP::detect_curvature_markers(h);
  return h;
}

std::vector<std::size_t> gaussian_bumps(std::size_t n, const std::vector<std::pair<double, double>>& centres_heights,
                                        double width = 2.)
{
  std::vector<std::size_t> c(n, 0);
  for(std::size_t i = 0; i < n; ++i)
  {
    double y = 0.;
    for(const auto& ch : centres_heights) y += ch.second * std::exp(-0.5 * std::pow((double(i) - ch.first) / width, 2));
    c[i] = std::size_t(std::lround(y));
  }
  return c;
}

} // namespace

TEST_CASE("spline second derivatives reproduce a known cubic's", "[histogram]")
{
  // The outer knots count as 0 (method.md), so no single cubic matches the end conditions:
  // check the defining tridiagonal system, then the interior y'' of a parabola and a cubic,
  // where the end effects have decayed (they decay by a factor 2 - sqrt(3) per knot).
  const std::size_t n = 9;
  std::vector<double> y(n);
  for(std::size_t i = 0; i < n; ++i) y[i] = 3. + 0.5 * double(i) * double(i); // y'' = 1 inside
  const double h = 0.25;
  const std::vector<double> d2 = SP::internal::natural_spline_second_derivatives(y, h);
  auto Y = [&](long k) { return (k < 0 || k >= long(n)) ? 0. : y[std::size_t(k)]; };
  auto D = [&](long k) { return (k < 0 || k >= long(n)) ? 0. : d2[std::size_t(k)]; };
  for(long i = 0; i < long(n); ++i)
    CHECK(D(i - 1) + 4. * D(i) + D(i + 1) == Approx(6. * (Y(i + 1) - 2. * Y(i) + Y(i - 1)) / (h * h)));
  // A cubic sampled on many knots: interior second derivatives match 6 a x + 2 b.
  std::vector<double> c(41);
  for(std::size_t i = 0; i < c.size(); ++i) { const double x = double(i); c[i] = 0.01 * x * x * x - 0.2 * x * x + 100.; }
  const std::vector<double> dc = SP::internal::natural_spline_second_derivatives(c, 1.);
  for(std::size_t i = 15; i <= 25; ++i) CHECK(dc[i] == Approx(0.06 * double(i) - 0.4).margin(1e-3));
}

TEST_CASE("spline interpolates the counts at the bin centres", "[histogram]")
{
  const SP::Curvature_histogram h = from_counts({1, 5, 9, 4, 2, 7, 3});
  for(std::size_t i = 0; i < h.number_of_bins(); ++i) CHECK(h.spline(h.centers[i]) == Approx(double(h.counts[i])).margin(1e-9));
}

TEST_CASE("Algorithm 2.1: bimodal and trimodal histograms", "[histogram]")
{
  const SP::Curvature_histogram b = from_counts(gaussian_bumps(50, {{10., 100.}, {38., 80.}}));
  REQUIRE(b.peaks.size() == 2);
  CHECK(b.peaks[0] == 10);
  CHECK(b.peaks[1] == 38);
  REQUIRE(b.markers.size() == 1);
  CHECK(b.markers[0] > 15.);
  CHECK(b.markers[0] < 33.);
  const SP::Curvature_histogram t = from_counts(gaussian_bumps(50, {{6., 100.}, {24., 80.}, {42., 90.}}));
  REQUIRE(t.peaks.size() == 3);
  REQUIRE(t.markers.size() == 2);
  CHECK(t.markers[0] < t.markers[1]); // postcondition: ordered
  CHECK(t.markers[0] > 6.5);
  CHECK(t.markers[1] < 42.5);
}

TEST_CASE("Algorithm 2.1: a plateau is one peak at its middle", "[histogram]")
{
  std::vector<std::size_t> c(30, 2);
  for(std::size_t i = 10; i <= 16; ++i) c[i] = 100 - (i % 2) * 3; // within 5%
  for(std::size_t i = 24; i <= 26; ++i) c[i] = 60;
  c[25] = 80;
  const SP::Curvature_histogram h = from_counts(c);
  REQUIRE(h.peaks.size() == 2);
  CHECK(h.peaks[0] == 13); // middle of 10..16
  CHECK(h.peaks[1] == 25);
  REQUIRE(h.markers.size() == 1);
  CHECK(h.markers[0] > 16.);
  CHECK(h.markers[0] < 25.);
}

TEST_CASE("Algorithm 2.1: a peak in an end bin", "[histogram]")
{
  std::vector<std::size_t> c = gaussian_bumps(20, {{12., 50.}});
  c[0] = 90;
  c[1] = 30;
  const SP::Curvature_histogram h = from_counts(c);
  REQUIRE(h.peaks.size() == 2);
  CHECK(h.peaks[0] == 0);
  CHECK(h.markers.size() == 1);
}

TEST_CASE("Algorithm 2.1: a flat histogram has no markers", "[histogram]")
{
  const SP::Curvature_histogram h = from_counts(std::vector<std::size_t>(20, 10));
  CHECK(h.markers.empty());
  CHECK(h.peaks.size() <= 1);
}

TEST_CASE("Algorithm 2.1: a spike below 5% is not a peak (Eq. 3)", "[histogram]")
{
  std::vector<std::size_t> c = gaussian_bumps(40, {{10., 200.}});
  c[32] = 20; // well below 5% of the ~1000 nodes
  const SP::Curvature_histogram h = from_counts(c);
  CHECK(h.peaks.size() == 1);
  CHECK(h.markers.empty());
  // with a 1% population threshold it becomes a peak
  SP::Curvature_histogram h2 = h;
  SP::Marker_settings s;
  s.peak_population_ratio = 0.01;
  SP::detect_curvature_markers(h2, s);
  CHECK(h2.peaks.size() == 2);
}

TEST_CASE("Algorithm 2.1: two peaks with a tied valley take the bin nearest the midpoint", "[histogram]")
{
  std::vector<std::size_t> c(21, 0);
  c[2] = 50; c[1] = 20; c[3] = 20;
  c[18] = 50; c[17] = 20; c[19] = 20;
  for(std::size_t i = 4; i <= 16; ++i) c[i] = 5; // every valley bin ties
  const SP::Curvature_histogram h = from_counts(c);
  REQUIRE(h.peaks.size() == 2);
  REQUIRE(h.markers.size() == 1);
  CHECK(h.markers[0] == Approx(10.5)); // the centre of bin 10, the midpoint of bins 2 and 18
}

TEST_CASE("histogram edge cases", "[histogram][bad-input]")
{
  // all values equal: one bin holds them all, no markers
  SP::Curvature_histogram h = SP::compute_curvature_histogram(std::vector<double>(30, 0.25), SP::Curvature_type::K12);
  SP::detect_curvature_markers(h);
  CHECK(h.number_of_values == 30);
  CHECK(h.markers.empty());
  CHECK(h.counts[h.bin_of(0.25)] == 30);
  // NaN values are excluded and counted
  std::vector<double> v{0.1, std::numeric_limits<double>::quiet_NaN(), 0.2, std::numeric_limits<double>::infinity()};
  h = SP::compute_curvature_histogram(v, SP::Curvature_type::MEAN, 50);
  CHECK(h.number_of_values == 2);
  CHECK(h.number_of_excluded == 2);
  // fewer values than bins: the two end bins are the two peaks
  SP::detect_curvature_markers(h);
  CHECK(h.markers.size() == 1);
  // nothing valid at all
  h = SP::compute_curvature_histogram({std::numeric_limits<double>::quiet_NaN()}, SP::Curvature_type::MEAN);
  CHECK(SP::detect_curvature_markers(h) == 0);
  CHECK_THROWS_AS(SP::compute_curvature_histogram(v, SP::Curvature_type::MEAN, 0), SP::Invalid_input);
  CHECK_THROWS_WITH(SP::internal::check_markers({0.2, 0.1}), Catch::Contains("increasing"));
  CHECK_THROWS_AS(SP::internal::check_markers({std::numeric_limits<double>::quiet_NaN()}), SP::Invalid_input);
}

TEST_CASE("a quantile range keeps a few outliers from squeezing the peaks", "[histogram][outliers]")
{
  std::vector<double> v;
  for(int i = 0; i < 1000; ++i) v.push_back(i < 500 ? 0. : 1.); // two levels
  for(int i = 0; i < 5; ++i) v.push_back(100.);                   // 0.5 % extreme estimates
  const SP::Curvature_histogram whole = SP::compute_curvature_histogram(v, SP::Curvature_type::MEAN, 50);
  CHECK(whole.maximum == 100.);
  CHECK(whole.bin_of(0.) == whole.bin_of(1.)); // both levels fall in the first bin
  const SP::Curvature_histogram clipped = SP::compute_curvature_histogram(v, SP::Curvature_type::MEAN, 50, 0.01);
  CHECK(clipped.minimum == 0.);
  CHECK(clipped.maximum == 1.);
  CHECK(clipped.number_of_values == v.size());       // nothing is dropped:
  CHECK(clipped.counts.back() == 500 + 5);            // the outliers join the end bin
  CHECK(clipped.bin_of(0.) != clipped.bin_of(1.));
  CHECK_THROWS_AS(SP::compute_curvature_histogram(v, SP::Curvature_type::MEAN, 50, 0.5), SP::Invalid_input);
  CHECK_THROWS_AS(SP::compute_curvature_histogram(v, SP::Curvature_type::MEAN, 50, -0.1), SP::Invalid_input);
}

TEST_CASE("the histogram JSON: one schema, spline samples, no NaN", "[histogram][io]")
{
  const SP::Curvature_histogram h = from_counts(gaussian_bumps(50, {{12., 40.}, {35., 30.}}));
  std::ostringstream out;
  SP::IO::write_histogram_json(out, h);
  const std::string j = out.str();
  for(const char* key : {"\"curvature\"", "\"minimum\"", "\"maximum\"", "\"bin_width\"", "\"number_of_values\"",
                         "\"number_of_excluded\"", "\"centers\"", "\"counts\"", "\"second_derivatives\"", "\"spline_x\"",
                         "\"spline_y\"", "\"peaks\"", "\"markers\""})
    CHECK(j.find(key) != std::string::npos);
  std::vector<double> xs, ys;
  SP::IO::internal::sample_histogram_spline(h, xs, ys);
  CHECK(xs.size() == 8 * 50 + 1);
  CHECK(ys.size() == xs.size());
  CHECK(xs.front() == Approx(-0.5));
  CHECK(xs.back() == Approx(50.5));
  // an empty histogram (no valid value) writes null, never nan, which JSON does not allow
  SP::Curvature_histogram empty = SP::compute_curvature_histogram({}, SP::Curvature_type::MEAN, 50);
  empty.minimum = std::numeric_limits<double>::quiet_NaN();
  std::ostringstream e;
  SP::IO::write_histogram_json(e, empty);
  CHECK(e.str().find("nan") == std::string::npos);
  CHECK(e.str().find("\"minimum\": null") != std::string::npos);
}
