#pragma once
// What the results tests write and how they compare it: a header and points whose every field differs from
// every other and from point to point, exact comparison (NaN included), and the InputError a bad file gives.
#include "core/Errors.h"
#include "results/ResultsFile.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace pdamp {

// Exact equality of doubles, NaN included (same bits).
inline bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

#define EXPECT_SAME(a, b) EXPECT_TRUE(same((a), (b))) << #a << " = " << (a) << " vs " << (b)

inline ResultsHeader testHeader() {
  ResultsHeader h;
  h.programVersion = "0.1.0-test";
  h.scenarioName = "baseline";
  h.scenarioFile = "scenarios/baseline.yaml";
  h.scenarioText = "name: baseline\n# a long text with \"quotes\", tabs\t and UTF-8: Γ η*\n" +
                   std::string(100000, 'x') + "\nend\n";
  return h;
}

// Every field distinct from every other and from point to point (k = point index).
inline PointRecord testPoint(int k) {
  const double b = 1.0 + k / 7.0;
  PointRecord p;
  p.frequencyHz = 10.0 * b + 0.1;
  p.gamma = 2.0 * b + 0.2;
  p.amplitude = 1e-3 * b + 0.3e-6;
  p.direction = Vec3(std::sqrt(0.5) * b, -0.25 * b, 1.0 / 3.0 + k);
  p.caseParameters = k == 0 ? "" : "{\"fill\": " + std::to_string(0.1 * k) + ", \"material\": \"steel\"}";
  p.seed = k == 1 ? std::numeric_limits<std::uint64_t>::max() : 12345u + static_cast<std::uint64_t>(k);
  p.etaStar = 0.4 * b + 0.01;
  p.lossFactor = 0.05 * b + 0.02;
  p.mEffRatio = 0.7 * b + 0.03;
  p.eDissPerCycle = 1e-4 * b + 0.04e-6;
  p.eDissLedgerPerCycle = 1.01e-4 * b + 0.05e-6;
  p.normalPerCycle = 0.9e-4 * b + 0.06e-6;
  p.frictionPerCycle = 0.1e-4 * b + 0.07e-6;
  p.containerWorkPerCycle = 1.02e-4 * b + 0.08e-6;
  p.ledgerResidualRatio = 1e-6 * b + 0.09e-9;
  p.motionMode = k % 2 ? "bouncing bed" : "Leidenfrost \"fluid\"\nline 2";
  p.motionModeMetrics = "{\"flight\": " + std::to_string(k) + ", \"phase\": 0.5}";
  p.dt = 1e-7 * b + 0.11e-9;
  p.steps = (k == 2 ? std::numeric_limits<std::int64_t>::max() : 2'500'000 + k);
  p.wallSeconds = 12.5 * b + 0.12;
  p.itemId = 100 - k; // rows need not come in item order
  p.caseIndex = k / 2;
  p.pointIndex = k % 2;
  p.realisation = k % 3;
  p.caseLabel = k == 0 ? "" : "gravity=[0, 0, " + std::to_string(-k) + "]";
  p.etaStarDrift = -0.01 * k + 1e-17;
  if (k == 3) { // non-finite values survive too
    p.lossFactor = std::numeric_limits<double>::quiet_NaN();
    p.mEffRatio = -std::numeric_limits<double>::infinity();
  }
  return p;
}

inline void expectSamePoint(const PointRecord& a, const PointRecord& b) {
  EXPECT_SAME(a.frequencyHz, b.frequencyHz);
  EXPECT_SAME(a.gamma, b.gamma);
  EXPECT_SAME(a.amplitude, b.amplitude);
  for (int i = 0; i < 3; ++i) EXPECT_SAME(a.direction[i], b.direction[i]);
  EXPECT_EQ(a.caseParameters, b.caseParameters);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_SAME(a.etaStar, b.etaStar);
  EXPECT_SAME(a.lossFactor, b.lossFactor);
  EXPECT_SAME(a.mEffRatio, b.mEffRatio);
  EXPECT_SAME(a.eDissPerCycle, b.eDissPerCycle);
  EXPECT_SAME(a.eDissLedgerPerCycle, b.eDissLedgerPerCycle);
  EXPECT_SAME(a.normalPerCycle, b.normalPerCycle);
  EXPECT_SAME(a.frictionPerCycle, b.frictionPerCycle);
  EXPECT_SAME(a.containerWorkPerCycle, b.containerWorkPerCycle);
  EXPECT_SAME(a.ledgerResidualRatio, b.ledgerResidualRatio);
  EXPECT_EQ(a.motionMode, b.motionMode);
  EXPECT_EQ(a.motionModeMetrics, b.motionModeMetrics);
  EXPECT_SAME(a.dt, b.dt);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_SAME(a.wallSeconds, b.wallSeconds);
  EXPECT_EQ(a.itemId, b.itemId);
  EXPECT_EQ(a.caseIndex, b.caseIndex);
  EXPECT_EQ(a.pointIndex, b.pointIndex);
  EXPECT_EQ(a.realisation, b.realisation);
  EXPECT_EQ(a.caseLabel, b.caseLabel);
  EXPECT_SAME(a.etaStarDrift, b.etaStarDrift);
}

inline void expectSameValues(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(same(a[i], b[i])) << what << "[" << i << "]";
}

inline void expectSameVectors(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) ASSERT_TRUE(same(a[i][c], b[i][c])) << what << "[" << i << "][" << c << "]";
}

// The InputError `call` throws names `file` and contains `fragment`.
template <class F> void expectInputError(F call, const std::string& file, const std::string& fragment) {
  try {
    call();
    FAIL() << "no InputError for " << file;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

} // namespace pdamp
