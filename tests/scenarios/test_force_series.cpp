// `pdamp metrics` (scenarios/ForceSeries): a container-force series read from a file is cut to the scenario's
// measured window and analysed by the code `pdamp run` uses. A synthetic series with a known effective mass
// gives that mass, whatever the discarded part of the series holds; pdamp's own recorded series, written to a
// file and read back, gives the run's own numbers; series that do not fit the time step are refused.
#include "core/Errors.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/ForceSeries.h"
#include "scenarios/PointRecorder.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

std::string tempFile(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "pdamp_test_force_series";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string g17(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A linear bed with known effective mass: F = m_r a + c v (+ a harmonic and DC, which carry no power), so
// M_eff = m_r - i c / Omega: eta* = c / (Omega m_bed), m_eff/m_bed = m_r / m_bed (docs/complex-power.md).
struct SyntheticBed {
  double mr = 0.15, c = 2.0; // [kg], [N s/m]
  double force(double t, double omega, double V) const {
    const double v = V * std::cos(omega * t), a = -V * omega * std::sin(omega * t);
    return mr * a + c * v + 0.3 * std::sin(3 * omega * t + 0.4) + 0.05;
  }
};

class SyntheticSeries : public ::testing::Test {
protected:
  // 100 Hz at dt = 1e-5 s: 1000 steps per period; 4 periods, the first discarded.
  Scenario s = loadScenarioFile(
      kBaseline, {"simulation.dt=1e-5", "simulation.periods=4", "simulation.discard_periods=1"});
  ModelSetup m = makeModelSetup(s);
  double omega = 2.0 * std::numbers::pi * s.excitation.frequencyHz;
  double V = s.excitation.amplitude * omega;

  // Steps from..to; the discarded part (before the window) holds a large transient that must not count.
  std::string write(const std::string& name, long from, long to, bool velocity, double dt = 1e-5,
                    long skip = -1) const {
    const std::string path = tempFile(name);
    std::ofstream out(path);
    out << "# synthetic bed\n" << (velocity ? "time_s,bed_force_N,velocity_m_s\n" : "time_s,bed_force_N\n");
    const SyntheticBed bed;
    for (long j = from; j <= to; ++j) {
      if (j == skip) continue;
      const double t = static_cast<double>(j) * dt;
      const double f = j <= 1000 ? 50.0 * std::sin(7.3 * omega * t) : bed.force(t, omega, V);
      out << g17(t) << "," << g17(f);
      if (velocity) out << "," << g17(V * std::cos(omega * t));
      out << "\n";
    }
    return path;
  }
};

TEST_F(SyntheticSeries, GivesTheKnownEffectiveMassOverTheMeasuredWindowOnly) {
  const SyntheticBed bed;
  for (bool velocity : {true, false}) {
    const SeriesPointMetrics r =
        seriesMetrics(s, m, readForceSeries(write("synthetic.csv", 0, 4000, velocity)));
    EXPECT_EQ(r.timeStep.stepsPerPeriod, 1000);
    EXPECT_EQ(r.firstStep, 1001);
    EXPECT_EQ(r.lastStep, 4000);
    EXPECT_EQ(r.measuredPeriods, 3);
    EXPECT_EQ(r.prescribedVelocity, !velocity);
    // Whole periods at full resolution: exact to rounding (complexPower's own tests: 1e-9).
    EXPECT_NEAR(r.window.metrics.etaStar, bed.c / (omega * m.bedMass), 1e-9 * bed.c / (omega * m.bedMass));
    EXPECT_NEAR(r.window.metrics.mEffRatio, bed.mr / m.bedMass, 1e-9);
    ASSERT_EQ(r.window.etaStarPerPeriod.size(), 3u);
    for (double e : r.window.etaStarPerPeriod) EXPECT_NEAR(e, r.window.metrics.etaStar, 1e-9);
    EXPECT_TRUE(r.window.trend.stationary);
  }
}

TEST_F(SyntheticSeries, RefusesSeriesThatDoNotFitTheTimeStep) {
  auto expectError = [&](const std::string& path, const std::string& fragment) {
    try {
      seriesMetrics(s, m, readForceSeries(path));
      ADD_FAILURE() << "no InputError for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError(write("gap.csv", 0, 4000, false, 1e-5, 2500), "no sample at step 2500");
  expectError(write("short.csv", 0, 3990, false), "10 steps before the measured window does");
  expectError(write("other_dt.csv", 0, 4000, false, 1.5e-5), "is not a whole step of the scenario's dt");
  const std::string bad = tempFile("bad_header.csv");
  std::ofstream(bad) << "t,F\n0,1\n";
  try {
    readForceSeries(bad);
    ADD_FAILURE() << "no InputError for a wrong header";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("time_s,bed_force_N"), std::string::npos) << e.what();
  }
}

// pdamp's own recorded series, written out and read back, is analysed exactly as the run analysed it.
TEST(ForceSeriesOfARun, ReproducesTheRunsOwnMetrics) {
  const Scenario s = loadScenarioFile(kBaseline, {"simulation.periods=3", "simulation.discard_periods=1"});
  const ModelSetup m = makeModelSetup(s);
  const BedState bed = prepareBed(s, m).state;
  OutputSpec spec;
  spec.series = true;
  spec.seriesStride = 1;
  PointRecorder recorder(spec);
  const PointResult run = simulatePoint(s, m, bed, s.excitation, &recorder);
  const PointSeries& p = recorder.series();
  for (bool velocity : {true, false}) {
    const std::string path = tempFile("run.csv");
    {
      std::ofstream out(path);
      out << (velocity ? "time_s,bed_force_N,velocity_m_s\n" : "time_s,bed_force_N\n");
      for (std::size_t k = 0; k < p.t.size(); ++k) {
        out << g17(p.t[k]) << "," << g17(p.containerForce[k]);
        if (velocity) out << "," << g17(p.containerVelocity[k]);
        out << "\n";
      }
    }
    const SeriesPointMetrics r = seriesMetrics(s, m, readForceSeries(path));
    EXPECT_EQ(r.timeStep.dt, run.timeStep.dt);
    // The same samples and code: equal to rounding of the printed numbers (with the file's velocity) or of
    // the prescribed cosine at j dt against the run's accumulated time (without).
    const double tol = velocity ? 1e-12 : 1e-9;
    EXPECT_NEAR(r.window.metrics.etaStar, run.metrics.etaStar, tol * std::abs(run.metrics.etaStar));
    EXPECT_NEAR(r.window.metrics.mEffRatio, run.metrics.mEffRatio, tol);
    EXPECT_NEAR(r.window.metrics.lossFactor, run.metrics.lossFactor, tol * std::abs(run.metrics.lossFactor));
    ASSERT_EQ(r.window.etaStarPerPeriod.size(), run.etaStarPerPeriod.size());
    for (std::size_t k = 0; k < run.etaStarPerPeriod.size(); ++k)
      EXPECT_NEAR(r.window.etaStarPerPeriod[k], run.etaStarPerPeriod[k],
                  tol * std::abs(run.etaStarPerPeriod[k]) + 1e-15);
  }
  EXPECT_GT(run.metrics.etaStar, 0.01); // a real, dissipating bed, not a trivial zero
}

} // namespace
} // namespace pdamp
