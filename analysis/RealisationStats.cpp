#include "analysis/RealisationStats.h"

#include <algorithm>
#include <cmath>

namespace pdamp {

double studentT95(int dof) {
  // Two-sided 95 % points (t_{0.975}); beyond 30 the normal value with the first correction term.
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return 0.0;
  if (dof <= 30) return table[dof - 1];
  const double z = 1.959964;
  return z + (z * z * z + z) / (4.0 * dof);
}

SampleStats sampleStats(const std::vector<double>& v) {
  SampleStats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  if (s.n > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.stddev = std::sqrt(ss / (s.n - 1));
    s.ciHalfWidth = studentT95(s.n - 1) * s.stddev / std::sqrt(static_cast<double>(s.n));
  }
  return s;
}

TrendCheck trendCheck(const std::vector<double>& y, double tolerance) {
  TrendCheck t;
  const std::size_t n = y.size();
  if (n < 3) return t;
  double mx = 0.5 * static_cast<double>(n - 1), my = 0.0;
  for (double v : y) my += v;
  my /= static_cast<double>(n);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sxy += (static_cast<double>(k) - mx) * (y[k] - my);
    sxx += (static_cast<double>(k) - mx) * (static_cast<double>(k) - mx);
  }
  t.slopePerPeriod = sxy / sxx;
  double ss = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = y[k] - (my + t.slopePerPeriod * (static_cast<double>(k) - mx));
    ss += r * r;
  }
  const double scale = std::max(std::abs(my), 1e-300);
  t.relativeDrift = t.slopePerPeriod * static_cast<double>(n) / scale;
  t.scatter = std::sqrt(ss / static_cast<double>(n - 2)) / scale;
  // The slope's own uncertainty: a drift within two standard errors of zero is not evidence of a trend.
  const double slopeError = std::sqrt(ss / static_cast<double>(n - 2) / sxx) * static_cast<double>(n) / scale;
  t.stationary = std::abs(t.relativeDrift) <= tolerance || std::abs(t.relativeDrift) <= 2.0 * slopeError;
  return t;
}

} // namespace pdamp
