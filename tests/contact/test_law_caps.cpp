// Where a stability cap acts, the laws say so and return the power the uncapped law would have dissipated at
// the same state minus what the capped law dissipated (engine/contact/CapTally.h). The reference numbers
// here are the formulas of Eq. 12 and Eq. 15 written out with std::tanh, and the uncapped law itself
// (an infinite cap).
#include "engine/contact/FrictionLaws.h"
#include "engine/contact/GonthierLaw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pdamp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kK = 1e9, kOverlap = 1e-6, kPerSpeed = 2.0; // F_el = 1 N, c_req = 2 N s/m

TEST(LawCaps, GonthierDeficitIsTheWithheldDashpotWhileCompressed) {
  CapTally caps;
  const double rate = 0.3, cap = 0.5; // c_req = 2 > 0.5
  const NormalForce f = gonthierForce(kK, kOverlap, rate, kPerSpeed, cap, caps);
  EXPECT_TRUE(f.capped);
  EXPECT_NEAR(f.force, 1.0 + cap * rate, 1e-12);
  // (c_req - c_cap) d_dot^2
  EXPECT_NEAR(f.capDeficit, (2.0 - cap) * rate * rate, 1e-12);
  EXPECT_EQ(caps.normal, 1);
  EXPECT_DOUBLE_EQ(caps.normalDeficit, f.capDeficit);
}

TEST(LawCaps, GonthierDeficitFollowsTheZeroClampWhileOpening) {
  CapTally caps;
  // Opening at 1 m/s: the uncapped law, 1 - 2 * 1 < 0, clamps to zero; the capped one pushes 1 - 0.5.
  const double rate = -1.0, cap = 0.5;
  const NormalForce f = gonthierForce(kK, kOverlap, rate, kPerSpeed, cap, caps);
  const NormalForce exact = gonthierLaw(kK, kOverlap, rate, kPerSpeed, kInf);
  EXPECT_NEAR(exact.force, 0.0, 0.0);
  EXPECT_NEAR(f.force, 0.5, 1e-12);
  EXPECT_NEAR(f.capDeficit, exact.dissipatedPower - f.dissipatedPower, 1e-12);
  EXPECT_NEAR(f.capDeficit, (0.0 - 0.5) * rate, 1e-12); // (F_exact - F_cap) d_dot
  EXPECT_GT(f.capDeficit, 0.0);
}

TEST(LawCaps, GonthierBelowTheCapIsUntouched) {
  CapTally caps;
  const NormalForce f = gonthierForce(kK, kOverlap, 0.3, kPerSpeed, 2.5, caps);
  EXPECT_FALSE(f.capped);
  EXPECT_EQ(f.capDeficit, 0.0);
  EXPECT_EQ(caps.normal, 0);
}

TEST(LawCaps, SlidingDeficitIsEq15MinusTheCappedTanh) {
  constexpr double kMu = 0.1, kTau = 1000.0, kFn = 2.0;
  const Vec3 vt(0.01, -0.002, 0.0);
  const double speed = vt.norm();
  const double capLimit = 50.0; // tau mu F_N = 200 > 50: tau_eff = 250 s/m
  CapTally caps;
  double power = 0.0;
  slidingFriction(vt, kFn, kMu, kTau, capLimit, power, caps);
  EXPECT_EQ(caps.friction, 1);
  const double tauEff = capLimit / (kMu * kFn);
  const double expected = kMu * kFn * (std::tanh(kTau * speed) - std::tanh(tauEff * speed)) * speed;
  EXPECT_NEAR(caps.frictionDeficit, expected, 1e-12 * kMu * kFn * speed); // fastTanh: a few ulp
  // and the uncapped law's power minus the capped one's
  const TangentialForce<double> exact = slidingLaw(vt, kFn, kMu, kTau, kInf);
  EXPECT_FALSE(exact.capped);
  EXPECT_NEAR(caps.frictionDeficit, exact.power - power, 1e-15);
}

TEST(LawCaps, SlidingWithoutSlipOrLoadOrBelowTheCapIsUntouched) {
  constexpr double kMu = 0.1, kTau = 1000.0;
  CapTally caps;
  double power = 0.0;
  slidingFriction(Vec3::Zero(), 2.0, kMu, kTau, 50.0, power, caps);          // no slip
  slidingFriction(Vec3(0.01, 0.0, 0.0), 0.0, kMu, kTau, 50.0, power, caps);  // no load
  slidingFriction(Vec3(0.01, 0.0, 0.0), 2.0, kMu, kTau, 500.0, power, caps); // tau mu F_N = 200 < 500
  EXPECT_EQ(caps.friction, 0);
  EXPECT_EQ(caps.frictionDeficit, 0.0);
}

} // namespace
} // namespace pdamp
