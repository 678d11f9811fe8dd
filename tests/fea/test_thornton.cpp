// Thornton (1997) e(v) against docs/physics.md 7.1 and against the energy construction it rests on.
#include "engine/fea/FeaMaterialLibrary.h"
#include "engine/fea/ThorntonModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pdamp {
namespace {

constexpr double kPi = std::numbers::pi;

// S235 r 5 mm vs S235 r 5 mm, p_y = 1.6 sigma_y quasi-static (docs/physics.md 7.1 worked numbers).
ThorntonModel steelPair() {
  const auto s235 = FeaMaterialLibrary::s235();
  return ThorntonModel::forPair(s235, 5e-3, s235, 5e-3, /*rateScaled=*/false);
}

TEST(Thornton, EffectivePropertiesOfSteelPair) {
  const ThorntonModel m = steelPair();
  EXPECT_NEAR(m.effectiveRadius(), 2.5e-3, 1e-12);
  EXPECT_NEAR(m.effectiveMass(), 2.042e-3, 1e-6);
  EXPECT_NEAR(m.effectiveModulus(), 114.3e9, 0.05e9);
  EXPECT_NEAR(m.limitingPressure(1.0), 368e6, 1e-3);
  EXPECT_NEAR(m.yieldVelocity(1.0), 1.76e-3, 0.005e-3);
}

TEST(Thornton, SteelSteelTableOfPhysicsReference) {
  const ThorntonModel m = steelPair();
  const double v[] = {0.01, 0.1, 0.3, 1.0, 3.0};
  const double e[] = {0.75, 0.43, 0.33, 0.24, 0.18};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(m.restitution(v[k]), e[k], 0.006) << "v = " << v[k];
}

TEST(Thornton, SteelAluminiumWallTableOfPhysicsReference) {
  // The aluminium yields first and sets p_y = 1.6 * 205 MPa; v_y = 10.6 mm/s.
  const ThorntonModel m =
      ThorntonModel::forPair(FeaMaterialLibrary::s235(), 5e-3, FeaMaterialLibrary::al6060(), 0.0, false);
  EXPECT_NEAR(m.limitingPressure(1.0), 328e6, 1e-3);
  EXPECT_NEAR(m.yieldVelocity(1.0), 10.6e-3, 0.05e-3);
  const double v[] = {0.01, 0.1, 0.3, 1.0, 3.0};
  const double e[] = {1.0, 0.67, 0.51, 0.38, 0.29};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(m.restitution(v[k]), e[k], 0.006) << "v = " << v[k];
}

TEST(Thornton, ClosedFormEqualsEnergyConstruction) {
  // Independent route: loading work = Hertz to yield + linear plastic loading; rebound energy = Hertzian
  // unloading from F* with contact radius a*^2 = R* delta*: W = 3 F*^2 / (10 E* a*).
  const double r = 2.5e-3, m = 2.042e-3, es = 114.3e9, p = 368e6;
  const ThorntonModel model(r, m, es, p);
  for (double v : {0.003, 0.02, 0.5, 4.0}) {
    const double a = model.maxContactRadius(v, p);
    const double delta = a * a / r;
    const double dy = kPi * kPi * r * p * p / (4 * es * es);
    const double fy = std::pow(kPi, 3) * r * r * p * p * p / (6 * es * es);
    const double f = fy + kPi * p * r * (delta - dy);
    const double e2 = 3 * f * f / (10 * es * a) / (0.5 * m * v * v);
    EXPECT_NEAR(model.restitution(v), std::sqrt(e2), 1e-9) << "v = " << v;
  }
}

TEST(Thornton, ContinuousAtYieldAndQuarterPowerAsymptote) {
  const double r = 2.5e-3, m = 2.042e-3, es = 114.3e9, p = 368e6;
  const double vy = thorntonYieldVelocity(r, m, es, p);
  EXPECT_DOUBLE_EQ(thorntonRestitution(0.5 * vy, r, m, es, p), 1.0);
  EXPECT_NEAR(thorntonRestitution(1.0001 * vy, r, m, es, p), 1.0, 1e-3);
  // e -> 1.185 (v_y/v)^(1/4): local slope -> -1/4.
  const double v = 1e4 * vy;
  EXPECT_NEAR(thorntonRestitution(v, r, m, es, p) / std::pow(vy / v, 0.25), 1.185, 0.005);
  const double slope =
      std::log(thorntonRestitution(1.1 * v, r, m, es, p) / thorntonRestitution(v, r, m, es, p)) /
      std::log(1.1);
  EXPECT_NEAR(slope, -0.25, 0.002);
}

TEST(Thornton, RateScalingRaisesYieldVelocity) {
  // S235 at the contact strain rate v/a ~ 6e3 1/s: beta about 4 (docs/physics.md 7.3), v_y ~ beta^(5/2).
  const auto s235 = FeaMaterialLibrary::s235();
  const ThorntonModel qs = ThorntonModel::forPair(s235, 5e-3, s235, 5e-3, false);
  const ThorntonModel rs = ThorntonModel::forPair(s235, 5e-3, s235, 5e-3, true);
  const double beta = rs.limitingPressure(1.0) / qs.limitingPressure(1.0);
  EXPECT_GT(beta, 2.5);
  EXPECT_LT(beta, 5.5);
  EXPECT_NEAR(rs.yieldVelocity(1.0) / qs.yieldVelocity(1.0), std::pow(beta, 2.5), 1e-6);
  EXPECT_GT(rs.restitution(1.0), qs.restitution(1.0) + 0.1);
}

} // namespace
} // namespace pdamp
