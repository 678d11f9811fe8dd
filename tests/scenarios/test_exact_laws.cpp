// The stability caps at the baseline point (58 spheres, 100 Hz, Gamma 10): at the automatic step they act in
// a large share of the evaluations and withhold far more than 1 % of the dissipation (28.6 % and 60.8 % of
// the evaluations, 18 % of E_diss over the full 25 periods), so simulation.exact_laws stops the point and
// names the fix. A cap's limit grows as 1/dt, so at four times the steps per contact fewer evaluations are
// capped and the deficit shrinks (asserted: at least by half). 3 periods, one discarded, from one settled
// bed: a few seconds.
#include "core/Errors.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace pdamp {
namespace {

struct Baseline {
  Scenario s;
  ModelSetup m;
  PreparedBed bed;
};

const Baseline& baseline() {
  static const Baseline b = [] {
    const Scenario s = loadScenarioFile(std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml",
                                        {"simulation.periods=3", "simulation.discard_periods=1"});
    ModelSetup m = makeModelSetup(s);
    PreparedBed bed = prepareBed(s, m);
    return Baseline{s, std::move(m), std::move(bed)};
  }();
  return b;
}

PointResult run(double stepsPerContact, bool exact) {
  const Baseline& b = baseline();
  Scenario s = b.s;
  s.simulation.dt.reset();
  s.simulation.stepsPerContact = stepsPerContact;
  s.simulation.exactLaws = exact;
  return simulatePoint(s, b.m, b.bed.state, s.excitation);
}

TEST(ExactLaws, TheCapsAreCountedAndTheirDeficitShrinksWithTheStep) {
  const PointResult coarse = run(20.0, false), fine = run(80.0, false);
  EXPECT_GT(coarse.dampingCaps, coarse.contactEvaluations / 20) << "normal caps";
  EXPECT_GT(coarse.frictionCaps, coarse.contactEvaluations / 5) << "friction caps";
  EXPECT_GT(coarse.normalCapDeficitPerCycle, 0.0);
  EXPECT_GT(coarse.frictionCapDeficitPerCycle, 0.0);
  EXPECT_GT(coarse.capDeficitRatio, kCapDeficitFlag);
  EXPECT_NEAR(coarse.capDeficitRatio,
              (coarse.normalCapDeficitPerCycle + coarse.frictionCapDeficitPerCycle) /
                  coarse.eDissLedgerPerCycle,
              1e-12);
  // Four times the steps: the caps' limits four times higher.
  EXPECT_LT(static_cast<double>(fine.dampingCaps) / static_cast<double>(fine.contactEvaluations),
            0.5 * static_cast<double>(coarse.dampingCaps) / static_cast<double>(coarse.contactEvaluations));
  EXPECT_LT(fine.capDeficitRatio, 0.5 * coarse.capDeficitRatio);
}

TEST(ExactLaws, StopsAPointTheCapsChangedAndNamesTheFix) {
  try {
    run(20.0, true);
    FAIL() << "simulation.exact_laws let a capped point through";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("simulation.exact_laws"), std::string::npos) << what;
    EXPECT_NE(what.find("% of E_diss"), std::string::npos) << what;
    EXPECT_NE(what.find("simulation.dt: {steps_per_contact: "), std::string::npos) << what;
  }
}

} // namespace
} // namespace pdamp
