// Hardening curve, radial return and Perzyna increment of J2PerzynaMaterial; the built-in library.
#include "core/Errors.h"
#include "engine/fea/FeaMaterialLibrary.h"
#include "engine/fea/J2PerzynaMaterial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pdamp {
namespace {

TEST(HardeningCurve, InterpolatesAndStaysFlatBeyondTheLastPoint) {
  const HardeningCurve c({{0.0, 100e6}, {0.1, 200e6}, {0.3, 250e6}});
  EXPECT_DOUBLE_EQ(c.yieldStress(0.05), 150e6);
  EXPECT_DOUBLE_EQ(c.slope(0.05), 1e9);
  EXPECT_DOUBLE_EQ(c.yieldStress(0.2), 225e6);
  EXPECT_DOUBLE_EQ(c.slope(0.1), 2.5e8); // right derivative at the kink
  EXPECT_DOUBLE_EQ(c.yieldStress(5.0), 250e6);
  EXPECT_DOUBLE_EQ(c.slope(5.0), 0.0);
}

TEST(HardeningCurve, RejectsBadCurves) {
  EXPECT_THROW(HardeningCurve(std::vector<HardeningCurve::Point>{}), InputError);
  EXPECT_THROW(HardeningCurve({{0.01, 100e6}}), InputError);
  EXPECT_THROW(HardeningCurve({{0.0, 100e6}, {0.1, 90e6}}), InputError); // softening
  EXPECT_THROW(HardeningCurve({{0.0, 100e6}, {0.0, 120e6}}), InputError);
}

TEST(J2Perzyna, RateIndependentIncrementIsExactAcrossSegments) {
  // q_trial - 3 G dp = sigma_y(p_n + dp) solved by hand on the second segment.
  const HardeningCurve c({{0.0, 200e6}, {0.001, 210e6}, {1.001, 1210e6}});
  const J2PerzynaMaterial m("t", 200e9, 0.3, 7800, c);
  const double g3 = 3.0 * m.shearModulus();
  const double q = 600e6;
  // Second segment: sigma = 210e6 + 1e9 (p - 0.001); q - g3 dp = 210e6 + 1e9 (dp - 0.001), from p_n = 0.
  const double expected = (q - 210e6 + 1e9 * 0.001) / (g3 + 1e9);
  EXPECT_NEAR(m.plasticIncrement(q, 0.0, 1e-9), expected, 1e-12 * expected);
  EXPECT_GT(expected, 0.001);
}

TEST(J2Perzyna, PerzynaIncrementSolvesTheOverstressEquation) {
  const J2PerzynaMaterial s235 = FeaMaterialLibrary::s235();
  const double g3 = 3.0 * s235.shearModulus();
  for (double pn : {0.0, 0.01, 0.05})
    for (double ratio : {1.001, 1.5, 4.0})
      for (double dt : {1e-9, 1e-6}) {
        const double q = ratio * s235.hardening().yieldStress(pn);
        const double dp = s235.plasticIncrement(q, pn, dt);
        ASSERT_GT(dp, 0.0);
        const double rhs = s235.dynamicYieldStress(pn + dp, dp / dt);
        EXPECT_NEAR(q - g3 * dp, rhs, 1e-9 * q) << "p_n " << pn << " q/sy " << ratio << " dt " << dt;
      }
}

TEST(J2Perzyna, LinearPerzynaHasClosedForm) {
  // m = 1 and a flat curve: q - 3 G dp = sigma_y (1 + dp/(gamma dt)) -> dp = (q - sy) / (3G + sy/(gamma dt)).
  const J2PerzynaMaterial m("al", 67.7e9, 0.33, 2702, HardeningCurve::perfectlyPlastic(205e6),
                            J2PerzynaMaterial::Perzyna{5548.0, 1.0});
  const double dt = 2e-9, q = 400e6, sy = 205e6;
  const double expected = (q - sy) / (3.0 * m.shearModulus() + sy / (5548.0 * dt));
  EXPECT_NEAR(m.plasticIncrement(q, 0.0, dt), expected, 1e-12 * expected);
}

TEST(J2Perzyna, LargeGammaRecoversRateIndependentReturn) {
  const HardeningCurve c = FeaMaterialLibrary::s235().hardening();
  const J2PerzynaMaterial ri("ri", 208e9, 0.3, 7800, c);
  const J2PerzynaMaterial fast("fast", 208e9, 0.3, 7800, c, J2PerzynaMaterial::Perzyna{1e15, 0.403});
  const double q = 500e6, dt = 1e-9;
  EXPECT_NEAR(fast.plasticIncrement(q, 0.01, dt), ri.plasticIncrement(q, 0.01, dt),
              1e-3 * ri.plasticIncrement(q, 0.01, dt));
}

// Drives one material point in simple shear gamma_rz at a constant rate.
double shearDrive(const J2PerzynaMaterial& m, double rate, double dt, int steps, double& p) {
  double s[4] = {0, 0, 0, 0};
  double sy = m.initialYieldStress();
  p = 0.0;
  const double de[4] = {0, 0, 0, rate * dt};
  for (int k = 0; k < steps; ++k) m.updateStress(s, de, p, sy, dt);
  return s[3];
}

TEST(J2Perzyna, SteadyShearFlowsAtThePerzynaStress) {
  // At steady state the whole shear rate is plastic: pdot = gammadot / sqrt(3), q = sqrt(3) tau, so
  // sqrt(3) tau = sigma_y (1 + (pdot/gamma)^m) (paper Eq. 16). S235 values, flat curve.
  const J2PerzynaMaterial m("s", 208e9, 0.3, 7800, HardeningCurve::perfectlyPlastic(230e6),
                            J2PerzynaMaterial::Perzyna{305.0, 0.403});
  const double rate = 1e4;
  double p = 0.0;
  const double tau = shearDrive(m, rate, 1e-8, 3000, p);
  const double beta = 1.0 + std::pow(rate / std::sqrt(3.0) / 305.0, 0.403);
  EXPECT_NEAR(std::sqrt(3.0) * tau, 230e6 * beta, 1e-3 * 230e6 * beta);
  EXPECT_NEAR(beta, 4.27, 0.01);
}

TEST(J2Perzyna, ShearPlasticStrainMatchesKinematics) {
  // Rate independent: gamma_total = tau/G + sqrt(3) p and sqrt(3) tau = sigma_y(p).
  const J2PerzynaMaterial m = FeaMaterialLibrary::s235().rateIndependent();
  double p = 0.0;
  const double gammaTotal = 0.2;
  const double tau = shearDrive(m, 1.0, gammaTotal / 4000.0, 4000, p);
  EXPECT_NEAR(std::sqrt(3.0) * tau, m.hardening().yieldStress(p), 1e-9 * tau);
  EXPECT_NEAR(gammaTotal, tau / m.shearModulus() + std::sqrt(3.0) * p, 1e-9);
  EXPECT_GT(p, 0.1);
}

TEST(FeaMaterialLibrary, TableOneValues) {
  const J2PerzynaMaterial s = FeaMaterialLibrary::get("S235");
  EXPECT_DOUBLE_EQ(s.youngsModulus(), 208e9);
  EXPECT_DOUBLE_EQ(s.poissonRatio(), 0.3);
  EXPECT_DOUBLE_EQ(s.density(), 7800.0);
  EXPECT_DOUBLE_EQ(s.initialYieldStress(), 230e6);
  ASSERT_TRUE(s.rate());
  EXPECT_DOUBLE_EQ(s.rate()->gamma, 305.0);
  EXPECT_DOUBLE_EQ(s.rate()->exponent, 0.403);
  EXPECT_DOUBLE_EQ(s.hardening().yieldStress(0.015), 230e6); // yield plateau
  EXPECT_GT(s.hardening().yieldStress(0.1), 300e6);
  EXPECT_NEAR(s.waveSpeed(), 5991.0, 1.0); // docs/physics.md 8.4
  const J2PerzynaMaterial a = FeaMaterialLibrary::get("al6060");
  EXPECT_DOUBLE_EQ(a.youngsModulus(), 67.7e9);
  EXPECT_DOUBLE_EQ(a.poissonRatio(), 0.33);
  EXPECT_DOUBLE_EQ(a.density(), 2702.0);
  EXPECT_DOUBLE_EQ(a.initialYieldStress(), 205e6);
  EXPECT_DOUBLE_EQ(a.rate()->gamma, 5548.0);
  EXPECT_DOUBLE_EQ(a.rate()->exponent, 1.0);
  EXPECT_NEAR(a.waveSpeed(), 6093.0, 1.0);
  // Rate factors of docs/physics.md 7.3.
  EXPECT_NEAR(s.rateFactor(1e3), 2.61, 0.01);
  EXPECT_NEAR(a.rateFactor(1e4), 2.80, 0.01);
}

TEST(FeaMaterialLibrary, VariantsAndErrors) {
  EXPECT_TRUE(FeaMaterialLibrary::get("S235-elastic").isElastic());
  EXPECT_FALSE(FeaMaterialLibrary::get("S235-rate-independent").isRateDependent());
  const J2PerzynaMaterial pp = FeaMaterialLibrary::get("AL6060-perfectly-plastic");
  EXPECT_DOUBLE_EQ(pp.hardening().yieldStress(0.5), 205e6);
  EXPECT_EQ(FeaMaterialLibrary::names().size(), 8u);
  EXPECT_THROW(FeaMaterialLibrary::get("S355"), InputError);
  EXPECT_THROW(FeaMaterialLibrary::get("S235-soft"), InputError);
}

} // namespace
} // namespace pdamp
