// The tangential history model that comes with liggghts-hertz: the law on prescribed motions (spring force
// k_t u below the Coulomb limit, the limit mu |F_N| above it, hysteresis on reversal, projection of the
// history when the normal turns), and a sphere sliding on a wall through the full DemSystem.
#include "engine/contact/HistoryFriction.h"
#include "tests/system/SceneHelpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace pdamp {
namespace {

constexpr double kKt = 2.0e5;    // N/m, a tangential stiffness of the order of a 5 mm steel contact
constexpr double kGammaT = 0.05; // N s/m
constexpr double kFn = 1.0;      // N
constexpr double kMu = 0.3;
constexpr double kDt = 1e-7;

TEST(HistoryFriction, SmallOscillationBelowTheLimitIsSpringPlusDamper) {
  // u(t) = A sin(w t) with k_t A = 0.5 mu F_N: never slides, so F_t = -k_t u - gamma_t u' at every step
  // (the history sums the exact increments of u, so only rounding separates the two).
  const double a = 0.5 * kMu * kFn / kKt, w = 2.0 * std::numbers::pi * 1000.0;
  const Vec3 n(0, 0, 1);
  SpringState s;
  double power = 0.0, uPrev = 0.0, worst = 0.0;
  for (int k = 1; k <= 20000; ++k) { // two periods
    const double u = a * std::sin(w * k * kDt);
    const Vec3 vt((u - uPrev) / kDt, 0, 0);
    const Vec3 f = historyFriction(s, n, vt, kFn, kMu, kKt, kGammaT, kDt, power);
    const double expected = -kKt * u - kGammaT * vt.x();
    worst = std::max(worst, std::abs(f.x() - expected));
    EXPECT_EQ(f.y(), 0.0);
    uPrev = u;
  }
  EXPECT_LT(worst, 1e-9 * kMu * kFn);
  EXPECT_GT(power, 0.0); // the damper dissipates; the spring gives back what it stored
}

TEST(HistoryFriction, SlidingIsCappedAtMuFnAndTheHistoryUnloadsOnReversal) {
  const Vec3 n(0, 0, 1);
  SpringState s;
  double power = 0.0;
  const double v = 0.1; // m/s: passes the limit u = mu F_N / k_t = 1.5 um in 15 us = 150 steps
  for (int k = 0; k < 1000; ++k) historyFriction(s, n, Vec3(v, 0, 0), kFn, kMu, kKt, kGammaT, kDt, power);
  // Sliding: the spring force alone is capped (no damping added), |F_t| = mu |F_N|.
  const Vec3 sliding = historyFriction(s, n, Vec3(v, 0, 0), kFn, kMu, kKt, kGammaT, kDt, power);
  EXPECT_NEAR(sliding.x(), -kMu * kFn, 1e-12);
  // Reverse by du = 1e-7 m at rest speed (one step at -1 m/s * 1e-7 s): the spring, truncated to the limit,
  // unloads by k_t du, and the damper acts again because it sticks.
  const double du = 1e-7, vBack = -du / kDt;
  const Vec3 back = historyFriction(s, n, Vec3(vBack, 0, 0), kFn, kMu, kKt, kGammaT, kDt, power);
  EXPECT_NEAR(back.x(), -(kMu * kFn / kKt - du) * kKt - kGammaT * vBack, 1e-9);
  // A tensile normal force carries friction too: the limit is mu |F_N|.
  SpringState t;
  for (int k = 0; k < 1000; ++k) historyFriction(t, n, Vec3(v, 0, 0), -kFn, kMu, kKt, kGammaT, kDt, power);
  EXPECT_NEAR(historyFriction(t, n, Vec3(v, 0, 0), -kFn, kMu, kKt, kGammaT, kDt, power).x(), -kMu * kFn,
              1e-12);
}

TEST(HistoryFriction, TurningNormalProjectsTheHistoryWithoutRestoringItsLength) {
  SpringState s;
  double power = 0.0;
  const double u = 1e-6;
  historyFriction(s, Vec3(0, 0, 1), Vec3(u / kDt, 0, 0), kFn, 10.0, kKt, 0.0, kDt, power);
  const double theta = 0.3; // normal turned about y
  const Vec3 n(std::sin(theta), 0, std::cos(theta));
  const Vec3 f = historyFriction(s, n, Vec3::Zero(), kFn, 10.0, kKt, 0.0, kDt, power);
  EXPECT_NEAR(f.norm(), kKt * u * std::cos(theta), 1e-12 * kKt * u);
  EXPECT_NEAR(f.dot(n), 0.0, 1e-15);
}

// A steel sphere pushed along an aluminium floor: while it slides the wall's tangential force is exactly
// mu times its normal force; it decelerates at mu g and rolls off at 5/7 of its speed (Coulomb, rigid body).
TEST(HistoryFriction, SphereSlidingOnAWallReachesMuFn) {
  const double r = 0.005, g = 9.81, mu = 0.1, v0 = 0.5;
  const BoxWalls box{Vec3(0.2, 0.05, 0.02)};
  ParticleSet p;
  p.add(r, 7800.0, 0, Vec3(-0.15, 0, -box.half.z() + r), Vec3(v0, 0, 0));
  DemSettings s;
  s.normalLaw = NormalLaw::LiggghtsHertz;
  s.friction = FrictionModel::History;
  s.mu = mu;
  s.dt = 1e-6;
  s.gravity = Vec3(0, 0, -g);
  DemSystem sys(std::move(p), test::steelOnAluminium(0.8), box, SineMotion(), s);
  sys.run(5000); // the first touch settles under gravity
  const double t0 = sys.time(), vA = sys.particles().v[0].x();
  double worst = 0.0;
  for (int k = 0; k < 50000; ++k) { // well inside the 146 ms slide
    sys.step();
    const Vec3 f = sys.bedForce();
    ASSERT_GT(f.z(), 0.0);
    worst = std::max(worst, std::abs(std::hypot(f.x(), f.y()) / f.z() - mu));
  }
  EXPECT_LT(worst, 1e-9);
  const double deceleration = (vA - sys.particles().v[0].x()) / (sys.time() - t0);
  EXPECT_NEAR(deceleration / (mu * g), 1.0, 0.02);
  sys.run(250000);
  EXPECT_NEAR(sys.particles().v[0].x() / v0, 5.0 / 7.0, 0.02 * 5.0 / 7.0);
}

// A sphere resting on a floor that oscillates along x, far below the Coulomb limit (2/7 m a = 0.45 mu F_N)
// and far below the contact's tangential resonance (200 Hz against 7 kHz): it rolls with the floor, and the
// wall's tangential force is the spring k_t u plus the damper gamma_t u', where u is the contact point's
// displacement relative to the floor, computed here from the positions and the integrated spin about the
// law's lever arm r - delta/2 (LIGGGHTS' contact point, mid-overlap).
TEST(HistoryFriction, SphereOnAnOscillatingFloorFeelsTheSpringForce) {
  const double r = 0.005, g = 9.81, mu = 1.0, amplitude = 1e-5, omega = 2.0 * std::numbers::pi * 200.0;
  const double dt = 1e-6;
  const BoxWalls box{Vec3(0.02, 0.02, 0.02)};
  const SineMotion motion(Vec3(1, 0, 0), amplitude, omega);
  ParticleSet p;
  p.add(r, 7800.0, 0, Vec3(0, 0, -box.half.z() + r), motion.velocity(0.0));
  DemSettings s;
  s.normalLaw = NormalLaw::LiggghtsHertz;
  s.friction = FrictionModel::History;
  s.mu = mu;
  s.dt = dt;
  s.gravity = Vec3(0, 0, -g);
  const PairTable table = test::steelOnAluminium(0.8);
  DemSystem sys(std::move(p), table, box, motion, s);
  sys.run(20000); // the normal contact settles, the start-up transient of the spring dies out
  const double m = test::sphereMass(r, 7800.0);
  const double gStar = table.get(0, 1).gStar;
  const double l = std::log(0.8), minusBeta = -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  auto relative = [&]() { return sys.particles().x[0].x() - motion.position(sys.time()).x(); };
  // u is known up to the spring's stretch when recording starts; over whole periods of a force with zero
  // mean it has zero mean, which fixes that constant.
  const double x0 = relative();
  // The contact point's travel from the spin, (r - delta/2) w integrated by the trapezoid rule.
  auto spinSpeed = [&]() { return (r - 0.5 * sys.wallOverlap(0, 4)) * sys.particles().w[0].y(); };
  double rolled = 0.0, sPrev = spinSpeed();
  std::vector<double> u, kt, force;
  for (int k = 0; k < 10000; ++k) { // two periods
    sys.step();
    const double sNow = spinSpeed();
    rolled += 0.5 * (sNow + sPrev) * dt;
    sPrev = sNow;
    u.push_back(relative() - x0 - rolled);
    kt.push_back(8.0 * gStar * std::sqrt(r * sys.wallOverlap(0, 4)));
    force.push_back(sys.bedForce().x());
  }
  double mean = 0.0;
  for (double x : u) mean += x / static_cast<double>(u.size());
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 1; k < u.size(); ++k) {
    const double gammaT = 2.0 * std::sqrt(5.0 / 6.0) * minusBeta * std::sqrt(kt[k] * m);
    const double expected = -kt[k] * (u[k] - mean) - gammaT * (u[k] - u[k - 1]) / dt;
    worst = std::max(worst, std::abs(force[k] - expected));
    peak = std::max(peak, std::abs(force[k]));
  }
  // Rolling with the floor needs 2/7 m X w^2 = 0.018 N; the spring carries it.
  EXPECT_NEAR(peak, 2.0 / 7.0 * m * amplitude * omega * omega, 0.05 * peak);
  // The test's u (trapezoid spin, corrected positions) and the engine's history (v_t dt at the predicted
  // state) differ by about u' dt / 2 against u, i.e. omega dt / 2 = 6e-4 of the force (measured 6.3e-4).
  EXPECT_LT(worst, 3e-3 * peak) << worst / peak;
}

} // namespace
} // namespace pdamp
