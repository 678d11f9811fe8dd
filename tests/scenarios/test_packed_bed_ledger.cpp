// A packed bed at the automatic time step: 550 spheres of 2.5 mm on the ordered layers of the 4 cm cube
// (the paper's Fig. 7 bed), at rest under gravity and shaken gently (40 Hz, Gamma 1), so that nearly every
// contact is a lasting one, its damping held by the stability caps. Each sphere has 6-12 such contacts;
// the caps shrink with that count (DemSystem::scaleDampingCaps). Without the scaling this run gained 3.2 %
// of its dissipation at dt = t_c/20 (the random bed 9 %, and pdamp stopped it), with it the energy ledger
// closes to 2e-6. Asserted: to 1e-3, the truncation level of Gear5 at 20 steps per contact (its restitution
// error is about 4e-4, docs/physics.md 4.5); 3 periods, one discarded, about 10 s.
#include "scenarios/ScenarioLoader.h"
#include "scenarios/Study.h"
#include "scenarios/StudyRunner.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace pdamp {
namespace {

TEST(PackedBedLedger, ClosesAtTheAutomaticTimeStep) {
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/scenarios/paper/fig07-550-spheres.yaml";
  const Study study =
      loadStudy(file, {"excitation={direction: [1, 0, 0], points: [{frequency_hz: 40, gamma: 1}]}",
                       "contact.restitution=0.8", "simulation.periods=3", "simulation.discard_periods=1",
                       "initial_state={fill: ordered}"});
  StudyRunner runner(study, {});
  std::vector<PointResult> results;
  runner.run({}, [&](const FinishedItem& f) { results.push_back(f.result); });
  ASSERT_EQ(results.size(), 1u);
  const PointResult& r = results.front();
  EXPECT_NEAR(r.timeStep.stepsPerContact, 20.0, 0.5)
      << r.timeStep.reason;                        // the rule's default, not a finer dt
  EXPECT_GT(r.contactEvaluations, 500L * r.steps); // a packed bed: about two contacts per sphere and step
  EXPECT_GT(r.dampingCaps, r.contactEvaluations / 100); // the caps are what this test is about
  EXPECT_LT(r.ledgerResidualRatio, 1e-3) << "container work " << r.balance.containerWork;
}

} // namespace
} // namespace pdamp
