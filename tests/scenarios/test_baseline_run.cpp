// The paper's validation case end to end: energy balance, complex power against the ledger, determinism,
// state export/import, and the failure a far too large time step must produce.
#include "core/Errors.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/StateFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

struct BaselineOutcome {
  Scenario scenario;
  PointResult result;
};

BaselineOutcome runBaseline(const std::vector<std::string>& overrides = {}) {
  Scenario s = loadScenarioFile(kBaseline, overrides);
  const ModelSetup m = makeModelSetup(s);
  const PreparedBed bed = prepareBed(s, m);
  PointResult r = simulatePoint(s, m, bed.state, s.excitation);
  return {std::move(s), r};
}

TEST(BaselineRun, EnergyBalanceClosesAndComplexPowerMatchesLedger) {
  const BaselineOutcome run = runBaseline();
  const PointResult& r = run.result;
  ASSERT_GT(r.balance.dissipated(), 0.0);
  // |W_container - dE - E_dissipated| / E_dissipated < 1 %
  EXPECT_LT(std::abs(r.balance.residual()) / r.balance.dissipated(), 0.01);
  // Complex-power E_diss against the ledger over the same window: they differ by the bed's change of energy
  // dE (a few per cent of a short window, as the bed is never exactly periodic), and by nothing else beyond
  // the residual.
  const double periods = r.measuredPeriods;
  EXPECT_NEAR(r.metrics.eDissPerCycle * periods, r.balance.dissipated() + r.balance.deltaEnergy,
              std::abs(r.balance.residual()) + 1e-6 * r.balance.dissipated());
  EXPECT_NEAR(r.metrics.eDissPerCycle / r.eDissLedgerPerCycle, 1.0, 0.05);
  // The container's work per cycle is the complex power's P_diss T exactly (prescribed cosine velocity,
  // Parseval): both sum the same samples.
  EXPECT_NEAR(r.containerWorkPerCycle / r.metrics.eDissPerCycle, 1.0, 1e-6);
  EXPECT_GT(r.normalPerCycle, 0.0);
  EXPECT_GT(r.frictionPerCycle, 0.0);
  // Physically sensible ranges for this fluidised point (paper Fig. 6 region): 0 < eta* < 4/pi.
  EXPECT_GT(r.metrics.etaStar, 0.0);
  EXPECT_LT(r.metrics.etaStar, 4.0 / 3.14159265);
  // At this fluidised point the bed hardly follows the container: m_eff/m_bed is near zero, and its sign
  // changes between initial states (single realisations vary by about +-0.1).
  EXPECT_GT(r.metrics.mEffRatio, -0.3);
  EXPECT_LT(r.metrics.mEffRatio, 1.2);
  EXPECT_EQ(r.timeStep.stepsPerPeriod * 25, r.steps);
  // Two x = 0 crossings per measured period feed the motion-mode classifier.
  EXPECT_EQ(r.modeSnapshots, 2 * 20);
  // The step loop is part of the point's time (set-up and analysis are the rest).
  EXPECT_GT(r.stepSeconds, 0.0);
  EXPECT_LE(r.stepSeconds, r.wallSeconds);
}

// The other normal laws on the same bed: each closes its own ledger (its stored energy is its own: 2/5 k
// d^(5/2) for the Hertz laws, 1/2 k d^2 for the linear one) as tightly as Gonthier's does.
TEST(BaselineRun, EveryNormalLawClosesItsEnergyLedger) {
  const std::vector<std::vector<std::string>> laws = {
      {"contact.normal=liggghts-hertz", "contact.friction.model=history"},
      {"contact.normal=linear"},
  };
  for (const auto& law : laws) {
    std::vector<std::string> o = law;
    o.push_back("simulation.periods=10");
    o.push_back("simulation.discard_periods=2");
    const PointResult r = runBaseline(o).result;
    ASSERT_GT(r.balance.dissipated(), 0.0) << law[0];
    EXPECT_LT(std::abs(r.balance.residual()) / r.balance.dissipated(), 0.01) << law[0];
    EXPECT_GT(r.normalPerCycle, 0.0) << law[0];
    EXPECT_GT(r.frictionPerCycle, 0.0) << law[0];
    EXPECT_GT(r.metrics.etaStar, 0.0) << law[0];
    EXPECT_LT(r.metrics.etaStar, 4.0 / 3.14159265) << law[0];
  }
}

TEST(BaselineRun, SameSeedSameNumbers) {
  const auto a = runBaseline({"simulation.periods=4", "simulation.discard_periods=1"});
  const auto b = runBaseline({"simulation.periods=4", "simulation.discard_periods=1"});
  EXPECT_EQ(a.result.metrics.etaStar, b.result.metrics.etaStar);
  EXPECT_EQ(a.result.metrics.mEffRatio, b.result.metrics.mEffRatio);
  EXPECT_EQ(a.result.eDissLedgerPerCycle, b.result.eDissLedgerPerCycle);
}

TEST(BaselineRun, ExportedStateRestartsTheSameRun) {
  Scenario s = loadScenarioFile(kBaseline, {"simulation.periods=3", "simulation.discard_periods=1"});
  const ModelSetup m = makeModelSetup(s);
  const PreparedBed bed = prepareBed(s, m);
  const std::string path = std::string(PDAMP_BINARY_DIR) + "/baseline_state_test.csv";
  writeStateFile(path, bed.state);
  Scenario fromFile = loadScenarioFile(kBaseline, {"simulation.periods=3", "simulation.discard_periods=1",
                                                   "initial_state={file: " + path + "}"});
  const PreparedBed reread = prepareBed(fromFile, m);
  ASSERT_EQ(reread.state.size(), bed.state.size());
  for (std::size_t i = 0; i < bed.state.size(); ++i) {
    EXPECT_EQ(reread.state.x[i], bed.state.x[i]);
    EXPECT_EQ(reread.state.v[i], bed.state.v[i]);
  }
  const PointResult a = simulatePoint(s, m, bed.state, s.excitation);
  const PointResult b = simulatePoint(fromFile, m, reread.state, fromFile.excitation);
  EXPECT_EQ(a.metrics.etaStar, b.metrics.etaStar);
  std::filesystem::remove(path);
}

TEST(BaselineRun, TwentyTimesTooLargeStepStopsWithTheFix) {
  Scenario s = loadScenarioFile(kBaseline);
  const ModelSetup m = makeModelSetup(s);
  const PreparedBed bed = prepareBed(s, m);
  const double dtAuto = chooseTimeStep(s, m, s.excitation).dt;
  Scenario big = loadScenarioFile(kBaseline, {"simulation.dt=" + std::to_string(20.0 * dtAuto)});
  try {
    simulatePoint(big, m, bed.state, big.excitation);
    FAIL() << "a time step 20x too large must not produce a result";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("time step"), std::string::npos) << what;
    EXPECT_NE(what.find("dt: auto"), std::string::npos) << what;
  }
}

} // namespace
} // namespace pdamp
