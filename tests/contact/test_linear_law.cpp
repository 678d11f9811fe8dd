// The linear spring-dashpot law through the full DemSystem. Its stiffness makes the contact time pi/omega_d
// equal to the Hertz contact time at the reference speed, and its dashpot gives the damped oscillator's
// restitution exp(-zeta pi / sqrt(1 - zeta^2)) = e exactly, at every impact speed.
#include "engine/particles/MaterialLibrary.h"
#include "engine/system/BinaryImpact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pdamp {
namespace {

BinaryImpactSetup linearImpact(BinaryImpactPair pair, double e, double v, double vRef) {
  BinaryImpactSetup s;
  s.pair = pair;
  s.sphere = *builtinMaterial("S235");
  s.wall = *builtinMaterial("AL6060");
  s.radius = 0.005;
  s.restitution = std::make_shared<ConstantRestitution>(e);
  s.speed = v;
  s.law = NormalLaw::Linear;
  s.linearReferenceSpeed = vRef;
  return s;
}

// Hertz contact time written out from the material constants (docs/physics.md 2).
double hertzTime(BinaryImpactPair pair, double v) {
  const Material a = *builtinMaterial("S235");
  const Material b = pair == BinaryImpactPair::SphereWall ? *builtinMaterial("AL6060") : a;
  const double eStar = 1.0 / ((1 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                              (1 - b.poissonRatio * b.poissonRatio) / b.youngsModulus);
  const double r = 0.005, m = 4.0 / 3.0 * std::numbers::pi * r * r * r * a.density;
  const bool wall = pair == BinaryImpactPair::SphereWall;
  const double mStar = wall ? m : 0.5 * m, rStar = wall ? r : 0.5 * r;
  return 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
}

struct Case {
  BinaryImpactPair pair;
  double e, v, vRef;
};
class LinearLawImpact : public ::testing::TestWithParam<Case> {};

TEST_P(LinearLawImpact, RestitutionIsEAndContactTimeIsPiOverOmegaD) {
  const Case c = GetParam();
  BinaryImpactSetup s = linearImpact(c.pair, c.e, c.v, c.vRef);
  const double tc = hertzTime(c.pair, c.vRef); // = pi / omega_d by construction, whatever the impact speed
  const double l = std::log(c.e), zeta = -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  const double omega0 = std::numbers::pi / tc / std::sqrt(1.0 - zeta * zeta);
  for (auto integrator : {IntegratorChoice::Gear5, IntegratorChoice::VelocityVerlet}) {
    s.integrator = integrator;
    const BinaryImpactResult r = simulateBinaryImpact(s);
    EXPECT_NEAR(r.lawContactTime / tc, 1.0, 1e-12);
    s.dt = r.dt / 4.0;
    const BinaryImpactResult fine = simulateBinaryImpact(s);
    s.dt.reset();
    if (integrator == IntegratorChoice::Gear5) {
      // Second order here (the dashpot's force jumps at touch): measured at most 1.6e-3 on e and 1.1e-4 on
      // t_c at 20 steps per contact (e = 0.3), 16 times less at a quarter of the step.
      EXPECT_NEAR(r.restitution, c.e, 2.5e-3) << "dt " << r.dt;
      EXPECT_NEAR(r.contactTime / tc, 1.0, 2e-4);
      EXPECT_NEAR(fine.restitution, c.e, 2.5e-3 / 10.0);
      EXPECT_NEAR(fine.contactTime / tc, 1.0, 2e-5);
    } else {
      // Velocity Verlet feeds the dashpot a velocity half a step old: first order, the contact ends early
      // by about zeta omega_0 dt / 2 (relative), and e errs by as much (measured up to 1.2 x that lag).
      const double lag = 0.5 * zeta * omega0 * r.dt;
      EXPECT_NEAR(r.contactTime / tc, 1.0 - lag, 0.3 * lag);
      EXPECT_NEAR(fine.contactTime / tc, 1.0 - lag / 4.0, 0.3 * lag / 4.0);
      EXPECT_NEAR(r.restitution, c.e, 1.5 * lag);
      EXPECT_NEAR(fine.restitution, c.e, 1.5 * lag / 4.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PairsRestitutionsSpeeds, LinearLawImpact,
                         ::testing::Values(Case{BinaryImpactPair::SphereSphere, 0.8, 1.0, 1.0},
                                           Case{BinaryImpactPair::SphereSphere, 0.5, 0.1, 1.0},
                                           Case{BinaryImpactPair::SphereWall, 0.8, 2.0, 0.5},
                                           Case{BinaryImpactPair::SphereWall, 0.3, 0.5, 0.5}));

} // namespace
} // namespace pdamp
