// Global convergence order on the undamped oscillator x'' = -x from exact start values: Gear5 at least 4.5,
// velocity Verlet 2 +- 0.2 (docs/physics.md 4.2: the 3/16 corrector set is of fifth order).
#include "engine/integrator/Gear5.h"
#include "engine/integrator/VelocityVerlet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace pdamp {
namespace {

double globalError(Integrator& integ, double dt, bool exactStart) {
  ParticleSet p;
  // Unit mass: density so that 4/3 pi r^3 rho = 1 with r = 1.
  p.add(1.0, 3.0 / (4.0 * std::numbers::pi), 0, Vec3(1, 0, 0), Vec3(0, 0, 0));
  const double k = 1.0;
  p.force[0] = -k * p.x[0];
  integ.initialize(p, dt, false);
  if (exactStart)
    if (auto* g = dynamic_cast<Gear5*>(&integ))
      g->setHigherDerivatives(0, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0));
  const double tEnd = 10.0;
  const long steps = std::lround(tEnd / dt);
  for (long s = 0; s < steps; ++s) {
    integ.predict(p);
    p.force[0] = -k * p.x[0];
    integ.correct(p);
  }
  return std::hypot(p.x[0].x() - std::cos(tEnd), p.v[0].x() + std::sin(tEnd));
}

double measuredOrder(Integrator& a, Integrator& b, double dt) {
  return std::log2(globalError(a, dt, true) / globalError(b, dt / 2, true));
}

TEST(ConvergenceOrder, Gear5AtLeastFourAndAHalf) {
  for (double dt : {0.1, 0.05}) {
    Gear5 a, b;
    const double order = measuredOrder(a, b, dt);
    std::printf("gear5 order between dt = %g and %g: %.3f\n", dt, dt / 2, order);
    EXPECT_GE(order, 4.5) << "dt = " << dt;
    EXPECT_LE(order, 6.5) << "dt = " << dt;
  }
}

TEST(ConvergenceOrder, VelocityVerletSecondOrder) {
  for (double dt : {0.1, 0.05, 0.025}) {
    VelocityVerlet a, b;
    const double order = measuredOrder(a, b, dt);
    std::printf("verlet order between dt = %g and %g: %.3f\n", dt, dt / 2, order);
    EXPECT_NEAR(order, 2.0, 0.2) << "dt = " << dt;
  }
}

TEST(Gear5, TimeStepChangeKeepsTrajectory) {
  // Rescaling the Nordsieck vector on a step change must not disturb the solution.
  ParticleSet p;
  p.add(1.0, 3.0 / (4.0 * std::numbers::pi), 0, Vec3(1, 0, 0), Vec3(0, 0, 0));
  Gear5 g;
  p.force[0] = -p.x[0];
  g.initialize(p, 0.01, false);
  g.setHigherDerivatives(0, Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero());
  for (int s = 0; s < 300; ++s) {
    g.predict(p);
    p.force[0] = -p.x[0];
    g.correct(p);
  }
  g.setTimeStep(0.005);
  for (int s = 0; s < 600; ++s) {
    g.predict(p);
    p.force[0] = -p.x[0];
    g.correct(p);
  }
  EXPECT_NEAR(p.x[0].x(), std::cos(6.0), 1e-9);
}

} // namespace
} // namespace pdamp
