// Realisation statistics and the stationarity check against hand-computed values.
#include "analysis/RealisationStats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pdamp {
namespace {

TEST(RealisationStats, MeanSpreadAndConfidenceInterval) {
  const SampleStats s = sampleStats({0.20, 0.24, 0.22, 0.26});
  EXPECT_EQ(s.n, 4);
  EXPECT_NEAR(s.mean, 0.23, 1e-15);
  // Sample variance: (0.03^2 + 0.01^2 + 0.01^2 + 0.03^2) / 3 = 0.002 / 3.
  EXPECT_NEAR(s.stddev, std::sqrt(0.002 / 3.0), 1e-15);
  EXPECT_NEAR(s.ciHalfWidth, 3.182 * std::sqrt(0.002 / 3.0) / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 0.20);
  EXPECT_DOUBLE_EQ(s.max, 0.26);
  const SampleStats one = sampleStats({0.5});
  EXPECT_EQ(one.stddev, 0.0);
  EXPECT_EQ(one.ciHalfWidth, 0.0);
}

TEST(RealisationStats, StudentTApproachesTheNormalQuantile) {
  EXPECT_DOUBLE_EQ(studentT95(1), 12.706);
  EXPECT_DOUBLE_EQ(studentT95(30), 2.042);
  EXPECT_NEAR(studentT95(40), 2.021, 2e-3);  // tabulated 2.021
  EXPECT_NEAR(studentT95(120), 1.980, 1e-3); // tabulated 1.980
}

TEST(TrendCheck, AFlatNoisySeriesIsStationaryAndADriftIsNot) {
  std::vector<double> flat, drifting;
  for (int k = 0; k < 20; ++k) {
    const double noise = 0.01 * std::sin(1.7 * k); // bounded, zero-mean-ish scatter
    flat.push_back(0.3 + noise);
    drifting.push_back(0.3 * (1.0 + 0.02 * k) + noise); // +40 % over the window
  }
  EXPECT_TRUE(trendCheck(flat).stationary);
  const TrendCheck d = trendCheck(drifting);
  EXPECT_FALSE(d.stationary);
  EXPECT_NEAR(d.slopePerPeriod, 0.006, 1e-3);
  // A straight line: slope exact, no scatter.
  std::vector<double> line;
  for (int k = 0; k < 10; ++k) line.push_back(1.0 + 0.5 * k);
  const TrendCheck l = trendCheck(line);
  EXPECT_NEAR(l.slopePerPeriod, 0.5, 1e-12);
  EXPECT_NEAR(l.scatter, 0.0, 1e-12);
  EXPECT_NEAR(l.relativeDrift, 0.5 * 10 / 3.25, 1e-12);
}

} // namespace
} // namespace pdamp
