// `simulation.dt: {steps_per_contact: N}`: the step is the Hertz contact time of the stiffest contact at the
// excitation's reference impact speed divided by N, checked against t_c computed here by hand from the
// baseline's materials.
#include "engine/system/TimeStepRule.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

// Baseline: S235 spheres r = 5 mm in an AL6060 box, 100 Hz, Gamma 10, g = 9.81.
double baselineContactTime() {
  const double pi = std::numbers::pi;
  const double r = 0.005;
  const double m = 7800.0 * 4.0 / 3.0 * pi * r * r * r;
  const double eSteel = 208e9 / (1.0 - 0.30 * 0.30);
  const double eAl = 67.7e9 / (1.0 - 0.33 * 0.33);
  const double omega = 2.0 * pi * 100.0;
  const double v = 2.0 * (10.0 * 9.81 / (omega * omega)) * omega + std::sqrt(2.0 * 9.81 * 2.0 * r);
  const auto tc = [v](double mStar, double rStar, double eStar) {
    return 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
  };
  const double pair = tc(m / 2.0, r / 2.0, eSteel / 2.0);         // two equal spheres
  const double wall = tc(m, r, 1.0 / (1.0 / eSteel + 1.0 / eAl)); // sphere on the immovable wall
  return std::min(pair, wall);
}

TEST(TimeStepForms, StepsPerContactIsTheContactTimeOverN) {
  const double tc = baselineContactTime();
  for (double n : {10.0, 50.0, 200.0}) {
    const Scenario s =
        loadScenarioFile(kBaseline, {"simulation.dt={steps_per_contact: " + std::to_string(n) + "}"});
    const TimeStepChoice c = chooseTimeStep(s, makeModelSetup(s), s.excitation);
    EXPECT_NEAR(c.contactTime, tc, 1e-9 * tc) << n;
    // Snapped down to a whole number of steps per period: at most one step in stepsPerPeriod shorter.
    EXPECT_LE(c.dt, tc / n * (1.0 + 1e-12)) << n;
    EXPECT_GE(c.dt, tc / n * (1.0 - 1.0 / c.stepsPerPeriod)) << n;
    EXPECT_NEAR(c.dt * c.stepsPerPeriod, 0.01, 1e-15) << n;
  }
}

// At e = 0.8 the auto rule's damping term 23 dbar/e (dbar = 0.299: 8.6) stays below 20, so auto is t_c / 20.
TEST(TimeStepForms, TwentyStepsPerContactIsWhatAutoPicksAtTheBaseline) {
  const Scenario automatic = loadScenarioFile(kBaseline);
  const Scenario twenty = loadScenarioFile(kBaseline, {"simulation.dt={steps_per_contact: 20}"});
  const double a = chooseTimeStep(automatic, makeModelSetup(automatic), automatic.excitation).dt;
  const double b = chooseTimeStep(twenty, makeModelSetup(twenty), twenty.excitation).dt;
  EXPECT_EQ(a, b);
  EXPECT_NEAR(a, baselineContactTime() / 20.0, baselineContactTime() / 20.0 / 6000.0);
}

} // namespace
} // namespace pdamp
