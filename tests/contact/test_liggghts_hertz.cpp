// The liggghts-hertz law through the full DemSystem, against an independent integration of the same ODE
//   m* x'' = -(k x^(3/2) + c_n x^(1/4) x'),  k = 4/3 E* sqrt(R*),
//   c_n = -2 sqrt(5/6) beta sqrt(2 E* sqrt(R*) m*),  beta = ln e / sqrt(ln^2 e + pi^2)
// (LIGGGHTS 3.8 normal_model_hertz.h), written out here from the material constants and solved by RK4 with
// 2e5 steps per contact. The contact ends when x returns to zero (no clamp of the tensile force).
#include "engine/particles/MaterialLibrary.h"
#include "engine/system/BinaryImpact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pdamp {
namespace {

struct Reference {
  double restitution, contactTime;
};

Reference rk4Impact(double mStar, double rStar, double eStar, double e, double v) {
  const double l = std::log(e);
  const double beta = l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  const double k = 4.0 / 3.0 * eStar * std::sqrt(rStar);
  const double cn = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * eStar * std::sqrt(rStar) * mStar);
  auto acc = [&](double x, double u) {
    const double d = std::max(x, 0.0);
    return -(k * d * std::sqrt(d) + cn * std::sqrt(std::sqrt(d)) * u) / mStar;
  };
  // Elastic Hertz time as the scale of the step only.
  const double tHertz = 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
  const double h = tHertz / 2e5;
  double x = 0.0, u = v, t = 0.0;
  for (;;) {
    const double k1x = u, k1u = acc(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = acc(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = acc(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = acc(x + h * k3x, u + h * k3u);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double un = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (t > 0.0 && xn <= 0.0) {
      const double f = x / (x - xn); // linear interpolation of the zero crossing
      return {-(u + f * (un - u)) / v, t + f * h};
    }
    x = xn;
    u = un;
    t += h;
  }
}

double effectiveModulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                (1.0 - b.poissonRatio * b.poissonRatio) / b.youngsModulus);
}

struct Case {
  BinaryImpactPair pair;
  double e, v;
};

class LiggghtsHertzImpact : public ::testing::TestWithParam<Case> {};

TEST_P(LiggghtsHertzImpact, RestitutionAndContactTimeMatchIndependentRk4) {
  const Case c = GetParam();
  const Material steel = *builtinMaterial("S235");
  const Material aluminium = *builtinMaterial("AL6060");
  const bool wall = c.pair == BinaryImpactPair::SphereWall;
  const double r = 0.005;
  const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * steel.density;
  const Reference ref = rk4Impact(wall ? m : 0.5 * m, wall ? r : 0.5 * r,
                                  effectiveModulus(steel, wall ? aluminium : steel), c.e, c.v);

  BinaryImpactSetup s;
  s.pair = c.pair;
  s.sphere = steel;
  s.wall = aluminium;
  s.radius = r;
  s.restitution = std::make_shared<ConstantRestitution>(c.e);
  s.speed = c.v;
  s.law = NormalLaw::LiggghtsHertz;
  // The damping ~ d^(1/4) has an unbounded slope at touch, so both schemes converge at about first order;
  // Verlet also feeds the dashpot a velocity half a step old, which ends the contact early by ~1.5 % at the
  // auto step for e = 0.3 (docs/engine.md). Bounds: about 1.3 x the largest error measured for e in
  // [0.3, 0.8] at the auto step (20 per contact) and at a quarter of it; a sign or factor error in gamma_n
  // moves e and t_c by far more.
  struct Bounds {
    IntegratorChoice integrator;
    double e, eFine, tc, tcFine;
  };
  for (const Bounds b : {Bounds{IntegratorChoice::Gear5, 6e-3, 1.5e-3, 2e-3, 1e-3},
                         Bounds{IntegratorChoice::VelocityVerlet, 1.2e-2, 3e-3, 2.5e-2, 7e-3}}) {
    s.integrator = b.integrator;
    const BinaryImpactResult coarse = simulateBinaryImpact(s);
    EXPECT_NEAR(coarse.restitution, ref.restitution, b.e) << "coarse, dt " << coarse.dt;
    EXPECT_NEAR(coarse.contactTime / ref.contactTime, 1.0, b.tc) << "coarse";
    s.dt = coarse.dt / 4.0;
    const BinaryImpactResult fine = simulateBinaryImpact(s);
    EXPECT_NEAR(fine.restitution, ref.restitution, b.eFine) << "fine";
    EXPECT_NEAR(fine.contactTime / ref.contactTime, 1.0, b.tcFine) << "fine";
    s.dt.reset();
  }
}

INSTANTIATE_TEST_SUITE_P(PairsRestitutionsSpeeds, LiggghtsHertzImpact,
                         ::testing::Values(Case{BinaryImpactPair::SphereSphere, 0.8, 1.0},
                                           Case{BinaryImpactPair::SphereSphere, 0.5, 0.1},
                                           Case{BinaryImpactPair::SphereWall, 0.8, 0.5},
                                           Case{BinaryImpactPair::SphereWall, 0.3, 2.0}));

TEST(LiggghtsHertzImpact, ReferenceRestitutionIsTheNominalEAtEverySpeed) {
  // Damping ~ d^(1/4) makes the ODE scale-free in v, and the factor 2 sqrt(5/6) makes the unclamped law's
  // restitution equal to the input e (Tsuji et al. 1992): a check of the reference integration itself.
  for (double e : {0.3, 0.8, 0.95}) {
    for (double v : {0.01, 5.0}) EXPECT_NEAR(rk4Impact(1e-3, 2.5e-3, 1e11, e, v).restitution, e, 1e-5);
  }
}

} // namespace
} // namespace pdamp
