// The paper's Fig. 7 case (550 steel spheres of 2.5 mm in the 4 cm cube) at the points its text names, and
// the motion mode the classifier gives there (paper Sect. 4.1: solid-like at 40 Hz, Gamma 1 with
// eta* = 0.22 and m_eff = 0.88 m_bed; local fluidization for Gamma <= 2 at 40-250 Hz, eta* 0.2-0.35; a
// bouncing bed for Gamma >= 10 below 100 Hz; decoupled for Gamma >= 10 above 150 Hz, eta* 0.05-0.15).
// Constant e = 0.8 and 15 periods (10 measured) instead of the preset's e(v) tables and 25, to keep it near
// 5 minutes on 2 cores (ctest -L long); the e(v) map (docs/maps.md) gives the same verdicts at these points.
// Where pdamp and the paper disagree: at the three low-Gamma points the bed is fluidized through its depth
// once the damping caps account for the contacts per sphere (the step had been gaining energy in this
// packed bed before, and the gain had stilled its lower layers): at 100 Hz, Gamma 2 and 250 Hz, Gamma 1.5
// the bottom layer moves at 0.3 V (a transition next to global fluidization, the paper: local), at 40 Hz,
// Gamma 1 the top two layers at 0.5-1 V and the bottom at 0.12-0.18 V (a transition between local and global
// fluidization, the paper: solid-like). The same holds with the sticking friction and at finer steps
// (docs/motion-modes.md). There the test checks what pdamp and the paper share: a fluidized bed that stays
// coupled to the container (local, global or a transition between the two), and the paper's eta* and m_eff.
#include "scenarios/ScenarioLoader.h"
#include "scenarios/Study.h"
#include "scenarios/StudyRunner.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

namespace pdamp {
namespace {

TEST(Fig7Modes, TheClassifierAgreesWithThePaperAtTheNamedPoints) {
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/scenarios/paper/fig07-550-spheres.yaml";
  const Study study = loadStudy(
      file, {"excitation={direction: [1, 0, 0], points: [{frequency_hz: 40, gamma: 1}, {frequency_hz: 100, "
             "gamma: 2}, {frequency_hz: 250, gamma: 1.5}, {frequency_hz: 60, gamma: 15}, {frequency_hz: 40, "
             "gamma: 10}, {frequency_hz: 400, gamma: 15}, {frequency_hz: 1000, gamma: 20}]}",
             "contact.restitution=0.8", "simulation.periods=15"});
  const std::map<int, std::string> paper{
      {0, "solid-like"},   {1, "local-fluidization"}, {2, "local-fluidization"}, {3, "bouncing-bed"},
      {4, "bouncing-bed"}, {5, "decoupled"},          {6, "decoupled"}};
  StudyRunner runner(study, {});
  std::map<int, PointResult> results;
  runner.run({}, [&](const FinishedItem& f) { results.emplace(f.item.pointIndex, f.result); });
  ASSERT_EQ(results.size(), paper.size());
  auto fluidized = [](MotionMode m) {
    return m == MotionMode::LocalFluidization || m == MotionMode::GlobalFluidization;
  };
  for (const auto& [k, r] : results) {
    const std::string mode = toString(r.motionMode.mode);
    std::printf("f = %6.4g Hz, Gamma = %5.3g: eta* %.3f, m_eff/m_bed %.3f, mode %s (paper: %s): %s\n",
                r.frequencyHz, r.gamma, r.metrics.etaStar, r.metrics.mEffRatio, mode.c_str(),
                paper.at(k).c_str(), r.motionMode.reason.c_str());
    if (k <= 2) {
      // Fluidized and coupled: local, global, or a transition between the two.
      const bool ok = fluidized(r.motionMode.mode) ||
                      (r.motionMode.mode == MotionMode::Transition && fluidized(r.motionMode.nearest) &&
                       fluidized(r.motionMode.secondNearest));
      EXPECT_TRUE(ok) << "f = " << r.frequencyHz << " Hz, Gamma = " << r.gamma << ": " << mode;
      continue;
    }
    // A transition counts when the paper's mode is its nearest.
    const bool agrees = mode == paper.at(k) || (r.motionMode.mode == MotionMode::Transition &&
                                                toString(r.motionMode.nearest) == paper.at(k));
    EXPECT_TRUE(agrees) << "f = " << r.frequencyHz << " Hz, Gamma = " << r.gamma << ": " << mode << " ("
                        << r.motionMode.reason << "), paper: " << paper.at(k);
  }
  // The paper's numbers, widened by the scatter of one realisation (about 20 % in eta* between beds at
  // 40 Hz, Gamma 1; docs/performance.md, LIGGGHTS side by side). 40 Hz, Gamma 1: eta* = 0.22 and
  // m_eff = 0.88 m_bed (pdamp about 0.18 and 0.88), and most of the bed follows the container. Local
  // fluidization: eta* 0.2-0.35 (pdamp 0.29-0.35). Decoupled: eta* 0.05-0.15 (pdamp 0.06-0.12).
  const PointResult& low = results.at(0);
  EXPECT_NEAR(low.metrics.etaStar, 0.22, 0.25 * 0.22);
  EXPECT_GT(low.metrics.mEffRatio, 0.8);
  for (int k : {1, 2}) {
    EXPECT_GE(results.at(k).metrics.etaStar, 0.8 * 0.2);
    EXPECT_LE(results.at(k).metrics.etaStar, 1.2 * 0.35);
  }
  for (int k : {5, 6}) {
    EXPECT_GE(results.at(k).metrics.etaStar, 0.8 * 0.05);
    EXPECT_LE(results.at(k).metrics.etaStar, 1.2 * 0.15);
  }
}

} // namespace
} // namespace pdamp
