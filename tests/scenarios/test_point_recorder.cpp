// Recording a point for the results file (scenario key `output`): the keys are validated like every other,
// recording never changes the simulation, the full-resolution series reproduces the point's complex power and
// energy ledger, and snapshots sit at the asked-for phases with velocities relative to the container's
// motion.
#include "analysis/ComplexPower.h"
#include "core/Errors.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/PointRecorder.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

// --- the keys ------------------------------------------------------------------------------------------

const std::string kText = "name: test\n"                                                             // 1
                          "container: {size: [0.04, 0.04, 0.04], material: AL6060}\n"                // 2
                          "particles: [{count: 8, radius: 0.005, material: AL6060}]\n"               // 3
                          "materials:\n"                                                             // 4
                          "  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}\n" // 5
                          "excitation: {frequency_hz: 100, gamma: 10}\n"                             // 6
                          "output:\n"                                                                // 7
                          "  series: true\n"                                                         // 8
                          "  series_stride: 4\n"                                                     // 9
                          "  snapshots: crossings\n";                                                // 10

Scenario load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return loadScenarioText(text, "test.yaml", "", overrides);
}

std::string edited(const std::string& from, const std::string& to) {
  std::string text = kText;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expectError(const std::string& text, const std::vector<std::string>& overrides, int line,
                 const std::string& key, const std::string& fragment) {
  try {
    load(text, overrides);
    ADD_FAILURE() << "no InputError for key " << key;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(e.key(), key) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(OutputKeys, DefaultsRecordNothing) {
  const Scenario s = loadScenarioFile(kBaseline);
  EXPECT_FALSE(s.output.series);
  EXPECT_EQ(s.output.seriesStride, 10);
  EXPECT_EQ(s.output.snapshots, SnapshotTiming::None);
}

TEST(OutputKeys, ValuesAndOverrides) {
  const Scenario s = load(kText);
  EXPECT_TRUE(s.output.series);
  EXPECT_EQ(s.output.seriesStride, 4);
  EXPECT_EQ(s.output.snapshots, SnapshotTiming::Crossings);
  const Scenario n = load(kText, {"output.snapshots=16", "output.series=false"});
  EXPECT_FALSE(n.output.series);
  EXPECT_EQ(n.output.snapshots, SnapshotTiming::PerPeriod);
  EXPECT_EQ(n.output.snapshotsPerPeriod, 16);
  EXPECT_EQ(load(kText, {"output.snapshots=none"}).output.snapshots, SnapshotTiming::None);
  // What `pdamp run --series --snapshots N` sets, in a file without an output section.
  const Scenario cli = loadScenarioFile(kBaseline, {"output.series=true", "output.snapshots=4"});
  EXPECT_TRUE(cli.output.series);
  EXPECT_EQ(cli.output.snapshotsPerPeriod, 4);
}

TEST(OutputKeys, BadValuesNameTheLineAndWhatIsAllowed) {
  expectError(edited("  series_stride: 4\n", "  stride: 4\n"), {}, 9, "output.stride",
              "allowed: series, series_stride, snapshots");
  expectError(edited("series: true", "series: yes"), {}, 8, "output.series", "must be true or false");
  expectError(edited("series: true", "series: \"true\""), {}, 8, "output.series", "must be true or false");
  expectError(edited("series_stride: 4", "series_stride: 0"), {}, 9, "output.series_stride", "integer >= 1");
  expectError(edited("series_stride: 4", "series_stride: 2.5"), {}, 9, "output.series_stride",
              "integer >= 1");
  for (const char* bad : {"sometimes", "0", "-2", "2.5", "\"8\"", "[1, 2]"})
    expectError(edited("snapshots: crossings", std::string("snapshots: ") + bad), {}, 10, "output.snapshots",
                "must be none, crossings or an integer N >= 1 (snapshots per period)");
  expectError(kText, {"output.snapshots=often"}, 0, "output.snapshots", "--set output.snapshots=often");
  expectError(kText + "  extra: 1\n", {}, 11, "output.extra", "unknown key 'extra'");
}

// --- recording a short baseline run --------------------------------------------------------------------

class Recording : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    scenario_.emplace(loadScenarioFile(kBaseline, {"simulation.periods=3", "simulation.discard_periods=1"}));
    model_.emplace(makeModelSetup(*scenario_));
    bed_.emplace(prepareBed(*scenario_, *model_).state);
    plain_.emplace(simulatePoint(*scenario_, *model_, *bed_, scenario_->excitation));
  }
  static void TearDownTestSuite() {
    plain_.reset();
    bed_.reset();
    model_.reset();
    scenario_.reset();
  }
  static PointResult run(PointRecorder& recorder) {
    return simulatePoint(*scenario_, *model_, *bed_, scenario_->excitation, &recorder);
  }
  static double dt() { return plain_->timeStep.dt; }
  static long perPeriod() { return plain_->timeStep.stepsPerPeriod; }
  static double period() { return 1.0 / scenario_->excitation.frequencyHz; }
  static double windowStart() {
    return static_cast<double>(scenario_->simulation.discardPeriods * perPeriod()) * dt();
  }

  static std::optional<Scenario> scenario_;
  static std::optional<ModelSetup> model_;
  static std::optional<BedState> bed_;
  static std::optional<PointResult> plain_;
};
std::optional<Scenario> Recording::scenario_;
std::optional<ModelSetup> Recording::model_;
std::optional<BedState> Recording::bed_;
std::optional<PointResult> Recording::plain_;

TEST_F(Recording, FullSeriesReproducesTheComplexPowerAndTheLedgerAndChangesNothing) {
  OutputSpec spec;
  spec.series = true;
  spec.seriesStride = 1;
  spec.snapshots = SnapshotTiming::Crossings;
  PointRecorder recorder(spec);
  const PointResult r = run(recorder);
  // Recording only reads the system: the same numbers, bit for bit.
  EXPECT_EQ(r.metrics.etaStar, plain_->metrics.etaStar);
  EXPECT_EQ(r.metrics.mEffRatio, plain_->metrics.mEffRatio);
  EXPECT_EQ(r.eDissLedgerPerCycle, plain_->eDissLedgerPerCycle);

  const PointSeries& s = recorder.series();
  const std::size_t steps =
      static_cast<std::size_t>(perPeriod()) * static_cast<std::size_t>(r.measuredPeriods);
  ASSERT_EQ(s.t.size(), steps + 1); // the window's start, then every step
  EXPECT_NEAR(s.t.front(), windowStart(), 1e-3 * dt());
  EXPECT_NEAR(s.t.back() - s.t.front(), static_cast<double>(steps) * dt(), 1e-6 * dt());
  // The samples after the start are the signal the complex power analysed: same result exactly.
  const std::vector<double> force(s.containerForce.begin() + 1, s.containerForce.end());
  const std::vector<double> velocity(s.containerVelocity.begin() + 1, s.containerVelocity.end());
  const double omega = 2.0 * std::numbers::pi * scenario_->excitation.frequencyHz;
  const ComplexPowerResult cp = complexPower(force, velocity, dt(), omega, s.t[1]);
  EXPECT_EQ(cp.pDiss, r.metrics.pDiss);
  // Cumulative ledger columns: zero at the start, the point's window totals at the end.
  EXPECT_EQ(s.containerWork.front(), 0.0);
  EXPECT_EQ(s.normalDissipation.front(), 0.0);
  EXPECT_DOUBLE_EQ(s.containerWork.back(), r.balance.containerWork);
  EXPECT_DOUBLE_EQ(s.normalDissipation.back(), r.balance.normalDissipation);
  EXPECT_DOUBLE_EQ(s.frictionDissipation.back(), r.balance.frictionDissipation);
  // The work column is the integral of force x velocity (trapezoid rule, independent of the ledger).
  double work = 0.0;
  for (std::size_t k = 1; k < s.t.size(); ++k)
    work += 0.5 *
            (s.containerForce[k] * s.containerVelocity[k] +
             s.containerForce[k - 1] * s.containerVelocity[k - 1]) *
            (s.t[k] - s.t[k - 1]);
  EXPECT_NEAR(work / r.balance.containerWork, 1.0, 1e-3);
  // Container motion columns are the prescribed sine's.
  const double X = scenario_->excitation.amplitude;
  for (std::size_t k = 0; k < s.t.size(); k += 997) {
    EXPECT_NEAR(s.containerVelocity[k], X * omega * std::cos(omega * s.t[k]), 1e-12);
    EXPECT_NEAR(s.containerAcceleration[k], -X * omega * omega * std::sin(omega * s.t[k]), 1e-9);
    EXPECT_GT(s.kineticEnergy[k], 0.0);
  }
}

TEST_F(Recording, StrideSamplesEveryNthStep) {
  OutputSpec spec;
  spec.series = true;
  spec.seriesStride = 10;
  PointRecorder recorder(spec);
  const PointResult r = run(recorder);
  const long steps = perPeriod() * r.measuredPeriods;
  const PointSeries& s = recorder.series();
  ASSERT_EQ(s.t.size(), static_cast<std::size_t>(steps / 10 + 1));
  for (std::size_t k = 1; k < s.t.size(); ++k) EXPECT_NEAR(s.t[k] - s.t[k - 1], 10 * dt(), 1e-6 * dt());
  EXPECT_EQ(recorder.snapshotCount(), 0u);
}

TEST_F(Recording, SnapshotsAtTheCrossingsHoldTheBedAndItsRelativeVelocity) {
  OutputSpec spec;
  spec.snapshots = SnapshotTiming::Crossings;
  PointRecorder recorder(spec);
  const PointResult r = run(recorder);
  EXPECT_TRUE(recorder.series().t.empty());
  const auto& snaps = recorder.snapshots();
  // The same states the motion-mode classifier sampled: two per measured period.
  ASSERT_EQ(snaps.size(), static_cast<std::size_t>(r.modeSnapshots));
  ASSERT_EQ(snaps.size(), 2u * static_cast<std::size_t>(r.measuredPeriods));
  const ExcitationSpec& e = scenario_->excitation;
  const double omega = 2.0 * std::numbers::pi * e.frequencyHz;
  const Vec3 half = 0.5 * scenario_->container.size;
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    const ParticleSnapshot& s = snaps[k];
    SCOPED_TRACE("snapshot " + std::to_string(k));
    // At the step nearest each half period, never before it.
    const double crossing = windowStart() + 0.5 * static_cast<double>(k + 1) * period();
    EXPECT_GE(s.time, crossing - 1e-3 * dt());
    EXPECT_LE(s.time, crossing + dt());
    ASSERT_EQ(s.position.size(), bed_->size());
    const Vec3 c = e.amplitude * std::sin(omega * s.time) * e.direction;
    const Vec3 vc = e.amplitude * omega * std::cos(omega * s.time) * e.direction;
    const double V = e.amplitude * omega;
    for (std::size_t i = 0; i < s.position.size(); ++i) {
      const Vec3 local = s.position[i] - c;
      for (int a = 0; a < 3; ++a)
        EXPECT_LE(std::abs(local[a]), half[a] - s.radius[i] + 1e-4) << "particle " << i;
      EXPECT_LT((s.relativeVelocity[i] - (s.velocity[i] - vc)).norm(), 1e-12);
      EXPECT_NEAR(s.speedRatio[i], s.velocity[i].norm() / V, 1e-12);
      EXPECT_NEAR(s.relativeSpeedRatio[i], s.relativeVelocity[i].norm() / V, 1e-12);
    }
  }
}

TEST_F(Recording, NPerPeriodGoToTheSinkEvenlySpaced) {
  OutputSpec spec;
  spec.snapshots = SnapshotTiming::PerPeriod;
  spec.snapshotsPerPeriod = 5;
  std::vector<double> times;
  int batches = 0;
  PointRecorder recorder(spec, [&](std::span<const ParticleSnapshot> batch) {
    ++batches;
    for (const ParticleSnapshot& s : batch) times.push_back(s.time);
  });
  const PointResult r = run(recorder);
  EXPECT_TRUE(recorder.snapshots().empty()); // handed to the sink, not kept
  EXPECT_EQ(batches, 1);                     // a small bed's snapshots fit one batch
  ASSERT_EQ(times.size(), 5u * static_cast<std::size_t>(r.measuredPeriods));
  EXPECT_EQ(recorder.snapshotCount(), times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double at = windowStart() + static_cast<double>(k + 1) * period() / 5.0;
    EXPECT_GE(times[k], at - 1e-3 * dt());
    EXPECT_LE(times[k], at + dt());
  }
}

TEST_F(Recording, MoreSnapshotsPerPeriodThanStepsIsAnInputError) {
  OutputSpec spec;
  spec.snapshots = SnapshotTiming::PerPeriod;
  spec.snapshotsPerPeriod = static_cast<int>(perPeriod()) + 1;
  PointRecorder recorder(spec);
  try {
    run(recorder);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.snapshots");
    EXPECT_NE(std::string(e.what()).find(std::to_string(perPeriod()) + " time steps"), std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace pdamp
