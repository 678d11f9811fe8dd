// The container's path: exactly X sin(Omega t), or advanced by V cos(Omega t) dt per step as LIGGGHTS's
// `fix move/mesh wiggle` moves its mesh (ContainerPath::VelocitySteps).
#include "tests/system/SceneHelpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pdamp {
namespace {

constexpr double kX = 1e-4;                              // amplitude [m]
constexpr double kOmega = 2.0 * std::numbers::pi * 40.0; // 40 Hz
constexpr double kDt = 1e-5;
constexpr long kPerPeriod = 2500; // 1 / (40 Hz * kDt)

// One sphere floating in the middle of a 4 cm box without gravity: no contact, only the container moves.
DemSystem floatingSphere(ContainerPath path) {
  ParticleSet p;
  p.add(0.005, 7800.0, 0, Vec3::Zero(), Vec3(kX * kOmega, 0, 0));
  DemSettings s;
  s.friction = FrictionModel::None;
  s.dt = kDt;
  s.gravity = Vec3::Zero();
  s.containerPath = path;
  return DemSystem(std::move(p), test::steelOnAluminium(0.8), BoxWalls{Vec3::Constant(0.02)},
                   SineMotion(Vec3(1, 0, 0), kX, kOmega), s);
}

TEST(ContainerPath, ExactFollowsTheSine) {
  DemSystem sys = floatingSphere(ContainerPath::Exact);
  for (long n = 1; n <= kPerPeriod; ++n) {
    sys.step();
    ASSERT_EQ(sys.containerPosition().x(), kX * std::sin(kOmega * sys.time())) << "step " << n;
  }
}

TEST(ContainerPath, VelocityStepsSumTheVelocityAndDriftByVdt) {
  DemSystem sys = floatingSphere(ContainerPath::VelocitySteps);
  EXPECT_EQ(sys.containerPosition().x(), 0.0); // the start position, not advanced by the initial evaluation
  double sum = 0.0;
  for (long n = 1; n <= kPerPeriod / 2; ++n) {
    sys.step();
    sum += kDt * (kX * kOmega * std::cos(kOmega * sys.time()));
    ASSERT_NEAR(sys.containerPosition().x(), sum, 1e-12 * kX) << "step " << n;
  }
  // The right-hand sum of V cos(Omega t) dt runs ahead of X sin(Omega t) by (V dt / 2)(cos(Omega t) - 1) to
  // first order in Omega dt (0.0025 here): -V dt after half a period.
  const double drift = sys.containerPosition().x() - kX * std::sin(kOmega * sys.time());
  EXPECT_NEAR(drift / (-kX * kOmega * kDt), 1.0, 0.01);
  EXPECT_EQ(sys.containerSpeed(), kX * kOmega * std::cos(kOmega * sys.time())); // the velocity stays exact
}

} // namespace
} // namespace pdamp
