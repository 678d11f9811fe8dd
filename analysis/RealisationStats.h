#pragma once
// Statistics over the realisations of one excitation point (independently filled beds), and the
// stationarity check of one run. A shaken bed is chaotic and can be multi-stable: one run is one sample.
#include <vector>

namespace pdamp {

struct SampleStats {
  int n = 0;
  double mean = 0;
  double stddev = 0;      // sample standard deviation (n - 1); 0 for one sample
  double ciHalfWidth = 0; // half width of the 95 % confidence interval of the mean (Student t); 0 for one
  double min = 0, max = 0;
};
SampleStats sampleStats(const std::vector<double>& values);

// Two-sided 95 % quantile of Student's t with `dof` degrees of freedom (dof >= 1).
double studentT95(int dof);

// Trend of a per-period series (e.g. eta* of each measured period): least-squares slope per period, and the
// drift it implies over the whole window relative to the mean. A window whose drift exceeds `tolerance`
// (and the scatter of the periods about the line, which a trend shorter than the noise does not beat) is
// not stationary: run more periods.
struct TrendCheck {
  double slopePerPeriod = 0;
  double relativeDrift = 0; // slope x periods / |mean|
  double scatter = 0;       // standard deviation about the line, relative to |mean|
  bool stationary = true;
};
TrendCheck trendCheck(const std::vector<double>& perPeriod, double tolerance = 0.1);

} // namespace pdamp
