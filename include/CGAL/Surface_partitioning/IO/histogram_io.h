// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writing a Curvature_histogram as JSON, or as an SVG drawing like the paper's Figure 4(d):
// bars, the spline of Eq. (1), the peaks and the markers, with labelled axes.

#ifndef CGAL_SURFACE_PARTITIONING_IO_HISTOGRAM_IO_H
#define CGAL_SURFACE_PARTITIONING_IO_HISTOGRAM_IO_H

#include <CGAL/Surface_partitioning/curvature_histogram.h>
#include <CGAL/Surface_partitioning/IO/write_atomically.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The spline of Eq. (1) sampled 8 times per bin, from one bin before the first centre to one
// after the last: what a plot draws.
inline void sample_histogram_spline(const Curvature_histogram& h, std::vector<double>& xs, std::vector<double>& ys)
{
  xs.clear();
  ys.clear();
  if(h.centers.empty()) return;
  const std::size_t samples = 8 * h.counts.size() + 1;
  const double lo = h.centers.front() - h.bin_width, hi = h.centers.back() + h.bin_width;
  for(std::size_t i = 0; i < samples && hi > lo; ++i)
  {
    const double x = lo + (hi - lo) * double(i) / double(samples - 1);
    xs.push_back(x);
    ys.push_back(h.spline(x));
  }
}

} // namespace internal
/// \endcond

/// writes the histogram as JSON: curvature type, range, bins, counts, the spline's second
/// derivatives and samples (`spline_x`, `spline_y`), peaks and markers. Non-finite numbers are
/// written as null. The interactive tool's `/api/histogram` answers with the same object.
inline void write_histogram_json(std::ostream& out, const Curvature_histogram& h)
{
  out.precision(12);
  auto number = [&out](double x) {
    if(std::isfinite(x)) out << x;
    else out << "null";
  };
  auto list = [&](const auto& v) {
    out << '[';
    for(std::size_t i = 0; i < v.size(); ++i)
    {
      if(i) out << ", ";
      number(double(v[i]));
    }
    out << ']';
  };
  std::vector<double> spline_x, spline_y;
  internal::sample_histogram_spline(h, spline_x, spline_y);
  out << "{\n  \"curvature\": \"" << curvature_type_name(h.type) << "\",\n  \"minimum\": ";
  number(h.minimum);
  out << ",\n  \"maximum\": ";
  number(h.maximum);
  out << ",\n  \"bin_width\": ";
  number(h.bin_width);
  out << ",\n  \"number_of_values\": " << h.number_of_values << ",\n  \"number_of_excluded\": " << h.number_of_excluded
      << ",\n  \"centers\": ";
  list(h.centers);
  out << ",\n  \"counts\": ";
  list(h.counts);
  out << ",\n  \"second_derivatives\": ";
  list(h.second_derivatives);
  out << ",\n  \"spline_x\": ";
  list(spline_x);
  out << ",\n  \"spline_y\": ";
  list(spline_y);
  out << ",\n  \"peaks\": ";
  list(h.peaks);
  out << ",\n  \"markers\": ";
  list(h.markers);
  out << "\n}\n";
}

inline void write_histogram_json(const std::string& path, const Curvature_histogram& h)
{
  write_atomically(path, [&](std::ostream& out) { write_histogram_json(out, h); });
}

/// writes the histogram as a stand-alone SVG picture
inline void write_histogram_svg(std::ostream& out, const Curvature_histogram& h, const std::string& title)
{
  const double W = 720, H = 420, left = 70, right = 40, top = 40, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  double ymax = 1.;
  for(std::size_t c : h.counts) ymax = (std::max)(ymax, double(c));
  for(std::size_t i = 0; i <= 200; ++i)
    ymax = (std::max)(ymax, h.spline(h.minimum + (h.maximum - h.minimum) * double(i) / 200.));
  ymax *= 1.05;
  const double range = h.maximum > h.minimum ? h.maximum - h.minimum : 1.;
  auto X = [&](double x) { return left + (x - h.minimum) / range * pw; };
  auto Y = [&](double y) { return top + ph - (std::max)(0., y) / ymax * ph; };
  char buf[256];
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
      << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << title << ": "
      << curvature_type_name(h.type) << " curvature histogram (" << h.number_of_bins() << " bins, "
      << h.number_of_values << " nodes)</text>\n";
  const double bw = pw / double((std::max)(std::size_t(1), h.number_of_bins()));
  for(std::size_t i = 0; i < h.number_of_bins(); ++i)
  {
    std::snprintf(buf, sizeof buf, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#9ecae1\" stroke=\"#4a90c0\" stroke-width=\"0.5\"/>\n",
                  left + bw * double(i), Y(double(h.counts[i])), bw, top + ph - Y(double(h.counts[i])));
    out << buf;
  }
  out << "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.8\" points=\"";
  for(std::size_t i = 0; i <= 400; ++i)
  {
    const double x = h.minimum + range * double(i) / 400.;
    std::snprintf(buf, sizeof buf, "%.2f,%.2f ", X(x), Y(h.spline(x)));
    out << buf;
  }
  out << "\"/>\n";
  for(std::size_t p : h.peaks)
  {
    std::snprintf(buf, sizeof buf, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"4\" fill=\"#2ca02c\"><title>peak %.6g</title></circle>\n",
                  X(h.centers[p]), Y(double(h.counts[p])), h.centers[p]);
    out << buf;
  }
  for(double m : h.markers)
  {
    std::snprintf(buf, sizeof buf, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"black\" stroke-width=\"2\" stroke-dasharray=\"6,3\"/>"
                  "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">marker %.4g</text>\n",
                  X(m), top, X(m), top + ph, X(m), top - 4, m);
    out << buf;
  }
  // axes, ticks and labels
  std::snprintf(buf, sizeof buf, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"black\"/>"
                "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"black\"/>\n",
                left, top + ph, left + pw, top + ph, left, top, left, top + ph);
  out << buf;
  for(int i = 0; i <= 5; ++i)
  {
    double x = h.minimum + range * i / 5.;
    if(std::abs(x) < 1e-9 * range) x = 0.; // no "-5.8e-16" tick labels
    const double y = ymax * i / 5.;
    std::snprintf(buf, sizeof buf, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%.4g</text>"
                  "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%.0f</text>\n",
                  X(x), top + ph + 18, x, left - 6, Y(y) + 4, y);
    out << buf;
  }
  out << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 15 << "\" text-anchor=\"middle\">" << curvature_type_name(h.type)
      << " curvature (convex-positive)</text>\n"
      << "<text x=\"18\" y=\"" << top + ph / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " << top + ph / 2
      << ")\">vertices per bin</text>\n</svg>\n";
}

inline void write_histogram_svg(const std::string& path, const Curvature_histogram& h, const std::string& title)
{
  write_atomically(path, [&](std::ostream& out) { write_histogram_svg(out, h, title); });
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_HISTOGRAM_IO_H
