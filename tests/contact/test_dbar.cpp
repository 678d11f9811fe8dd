// dbar(e) of the Gonthier law: the exact relation, checked against the table of docs/physics.md 1.3 and
// against an independent ODE integration of the impact.
#include "engine/contact/DbarSolver.h"
#include "engine/contact/GonthierLaw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace pdamp {
namespace {

TEST(Dbar, MatchesReferenceTable) {
  // docs/physics.md 1.3 (4 decimals shown there)
  const double e[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.98, 0.99};
  const double d[] = {0.9998, 0.9838, 0.9261, 0.8330, 0.7164, 0.5849, 0.4444,
                      0.2985, 0.2244, 0.1498, 0.0750, 0.0300, 0.0150};
  for (int k = 0; k < 13; ++k) EXPECT_NEAR(solveDbar(e[k]), d[k], 6e-5) << "e = " << e[k];
}

TEST(Dbar, RelationIsInvertedExactly) {
  // Below e = 0.05 dbar is 1 to six digits and the inverse is ill-conditioned.
  for (double e = 0.05; e < 0.999; e += 0.0137) EXPECT_NEAR(restitutionFromDbar(solveDbar(e)), e, 1e-9) << e;
}

// Independent check: integrate m x'' = -k x^n (1 + (dbar/e) x'/v0) with RK4 (k = m = v0 = 1) and measure the
// rebound speed. It must equal e to 1e-6 for Hertz (n = 3/2) and, since n drops out, for Hooke (n = 1).
double reboundSpeed(double e, double n) {
  const double a = solveDbar(e) / e;
  auto acc = [&](double x, double v) {
    const double f = std::pow(std::max(x, 0.0), n) * (1.0 + a * v);
    return -std::max(f, 0.0);
  };
  const double h = 2e-5;
  double x = 0.0, v = 1.0;
  while (true) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0.0 && vn < 0.0) return -vn; // free flight after this: speed is constant
    x = xn;
    v = vn;
  }
}

TEST(Dbar, OdeImpactReboundsWithTargetRestitution) {
  for (double e : {0.3, 0.5, 0.8, 0.95}) {
    EXPECT_NEAR(reboundSpeed(e, 1.5), e, 2e-5) << "Hertz, e = " << e;
    EXPECT_NEAR(reboundSpeed(e, 1.0), e, 2e-5) << "Hooke, e = " << e;
  }
}

TEST(Dbar, RejectsRestitutionOutsideOpenInterval) {
  EXPECT_THROW(solveDbar(0.0), std::exception);
  EXPECT_THROW(solveDbar(1.0), std::exception);
}

TEST(Gonthier, ClampsTensionAndDissipatesNonNegativePower) {
  CapTally caps;
  // Separating faster than d_dot_a e/dbar: the law would pull; the clamp returns zero force.
  const NormalForce f = gonthierForce(1e9, 1e-6, -10.0, 1.0, 1e300, caps);
  EXPECT_EQ(f.force, 0.0);
  EXPECT_GT(f.dissipatedPower, 0.0);
  const NormalForce g = gonthierForce(1e9, 1e-6, 0.5, 1.0, 1e300, caps);
  EXPECT_NEAR(g.force, 1e9 * 1e-9 * 1.5, 1e-12);
  EXPECT_NEAR(g.dissipatedPower, 1e9 * 1e-9 * 0.5 * 0.5, 1e-12);
  EXPECT_EQ(caps.normal, 0);
  EXPECT_EQ(caps.normalDeficit, 0.0);
}

} // namespace
} // namespace pdamp
