// mu = 0: every friction law's force is capped at mu |F_N| = 0, so a run with sliding or sticking friction
// and mu = 0 moves its spheres exactly as one without friction (no torque, the spins stay zero). pdamp
// therefore drops the friction and the rotation for mu = 0 (ModelSetup) and says so. Checked here: the
// premise, bit for bit on the baseline bed (the friction terms are exact zeros, so every sum is unchanged),
// and the choice with its summary line.
#include "engine/system/DemSystem.h"
#include "engine/system/Settler.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

std::vector<Vec3> positionsAfter(const Scenario& s, const ModelSetup& m, const BedState& bed,
                                 FrictionModel friction, long steps) {
  const double omega = 2.0 * M_PI * s.excitation.frequencyHz;
  const SineMotion motion(m.toContainer(s.excitation.direction), s.excitation.amplitude, omega);
  DemSettings settings = m.settings;
  settings.friction = friction;
  settings.mu = 0.0;
  settings.dt = chooseTimeStep(s, m, s.excitation).dt;
  DemSystem sys(toParticleSet(bed, motion.position(0.0), motion.velocity(0.0)), m.table, m.walls, motion,
                settings);
  EXPECT_EQ(sys.rotationIntegrated(), friction != FrictionModel::None);
  sys.run(steps);
  return sys.particles().x;
}

TEST(Frictionless, MuZeroMovesTheSpheresAsNoFriction) {
  const Scenario s = loadScenarioFile(kBaseline);
  const ModelSetup m = makeModelSetup(s);
  PreparedBed bed = prepareBed(s, m);
  // The settled bed keeps the small spins of its preparation (up to 0.05 rad/s). Without friction they
  // never change and never reach the translation (the spin's share of v_rel is tangential), but they
  // change the rounding of v_rel . n, which this chaotic bed amplifies: the bit-for-bit test starts at rest.
  for (Vec3& w : bed.state.w) w.setZero();
  constexpr long kSteps = 20000; // about 3 periods at 100 Hz: hundreds of impacts
  const std::vector<Vec3> none = positionsAfter(s, m, bed.state, FrictionModel::None, kSteps);
  for (FrictionModel f : {FrictionModel::Sliding, FrictionModel::Sticking}) {
    const std::vector<Vec3> x = positionsAfter(s, m, bed.state, f, kSteps);
    ASSERT_EQ(x.size(), none.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      ASSERT_EQ(x[i], none[i]) << "sphere " << i << ", friction model " << static_cast<int>(f);
  }
}

TEST(Frictionless, MuZeroDropsFrictionAndRotation) {
  const Scenario s = loadScenarioFile(kBaseline, {"contact.friction.mu=0"});
  const ModelSetup m = makeModelSetup(s);
  EXPECT_EQ(m.settings.friction, FrictionModel::None);
  EXPECT_TRUE(std::any_of(m.choices.begin(), m.choices.end(), [](const std::string& c) {
    return c.find("mu = 0, so no friction force and rotation is not integrated") != std::string::npos;
  }));
  const ModelSetup withFriction = makeModelSetup(loadScenarioFile(kBaseline));
  EXPECT_EQ(withFriction.settings.friction, FrictionModel::Sliding);
}

} // namespace
} // namespace pdamp
