// One sphere resting on the floor of the baseline cube, shaken horizontally at 40 Hz: its response is
// periodic (after a transient of a fraction of a period), so eta* and m_eff have one value, which the rigid
// Coulomb model predicts. This is the periodic case of the LIGGGHTS side by side (docs/performance.md),
// checked here against an independent solution of that model for every friction law.
//
// The rigid model: a sphere (I = 2/5 m r^2) on a floor with acceleration a_f = -Gamma g sin(Omega t). The
// slip speed of the contact point over the floor, u = v - r w_y - v_f, obeys du/dt = 3.5 F/m - a_f. Sliding,
// F = -mu m g sign(u); sticking (u = 0), F = m a_f / 3.5, possible while |a_f| <= 3.5 mu g. Below
// Gamma = 3.5 mu the sphere rolls and m_eff = 2/7 m; above it, it slides for part of each period, and at
// Gamma = 1 (once the start has passed) for all of it.
#include "scenarios/ModelSetup.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";
constexpr double kG = 9.81, kMu = 0.1, kF = 40.0;

struct Response {
  double etaStar, mEffRatio;
};

// The rigid model from rest relative to the floor at t = 0 (as pdamp starts a bed), stepped in n steps per
// period with the floor's acceleration integrated exactly over each step; eta* and m_eff from the force's
// fundamental over periods [5, 25), as the point's analysis takes them. First order in 1/n: n = 20 000
// moves both by less than 1e-4 relative.
Response rigidCoulomb(double gamma) {
  const double omega = 2.0 * M_PI * kF, period = 1.0 / kF, speed = gamma * kG / omega; // V = X Omega
  const int n = 20000, periods = 25, discard = 5;
  const double h = period / n, c = 3.5 * kMu * kG;
  auto floorAcceleration = [&](double t) { return -gamma * kG * std::sin(omega * t); };
  double u = 0.0, sign = 0.0;
  bool stuck = true;
  std::complex<double> fHat = 0.0; // of F/m
  for (long k = 0; k < static_cast<long>(periods) * n; ++k) {
    const double t0 = static_cast<double>(k) * h, t1 = t0 + h, tm = t0 + 0.5 * h;
    double f = 0.0;
    if (stuck && std::abs(floorAcceleration(tm)) <= c) {
      f = floorAcceleration(tm) / 3.5;
    } else {
      if (stuck) { // breaks away: the floor outruns the contact point, so u takes the sign of -a_f
        stuck = false;
        u = 0.0;
        sign = floorAcceleration(tm) > 0.0 ? -1.0 : 1.0;
      }
      f = -kMu * kG * sign;
      // u(t1) = u(t0) - c sign h - integral of a_f over the step
      const double next =
          u - c * sign * h - gamma * kG / omega * (std::cos(omega * t1) - std::cos(omega * t0));
      if ((next > 0.0) != (sign > 0.0)) { // u crosses zero: it sticks if friction can hold it
        if (std::abs(floorAcceleration(t1)) <= c) {
          stuck = true;
          u = 0.0;
        } else {
          sign = -sign;
          u = next;
        }
      } else {
        u = next;
      }
    }
    if (k >= static_cast<long>(discard) * n) fHat += f * std::exp(std::complex<double>(0.0, -omega * tm)) * h;
  }
  fHat *= 2.0 / ((periods - discard) * period);
  const std::complex<double> mEff = fHat / (std::complex<double>(0.0, omega) * speed); // per unit bed mass
  return {-mEff.imag(), mEff.real()};
}

Response pdampResponse(const std::vector<std::string>& contact, double gamma) {
  std::vector<std::string> overrides = {"particles=[{count: 1, radius: 0.005, material: S235}]",
                                        "excitation.frequency_hz=40",
                                        "excitation.gamma=" + std::to_string(gamma)};
  overrides.insert(overrides.end(), contact.begin(), contact.end());
  const Scenario s = loadScenarioFile(kBaseline, overrides);
  const ModelSetup m = makeModelSetup(s);
  // At rest on the floor, 10 mm behind the cube's centre along x: from there the drift of the spheres's
  // centre (it keeps 5/7 of the start speed V on average: its angular momentum about the contact point is
  // conserved) stays clear of the walls for the 25 periods (17.5 mm at Gamma = 1).
  BedState bed;
  bed.add(0.005, 7800.0, 0, Vec3(-0.01, 0.0, -0.02 + 0.005));
  const PointResult r = simulatePoint(s, m, bed, s.excitation);
  return {r.metrics.etaStar, r.metrics.mEffRatio};
}

struct Law {
  const char* name;
  std::vector<std::string> contact;
  // The elastic tangential laws take some 40 us to turn the friction force round (the spring's travel of
  // 2 mu F_N / k_t at the slip acceleration), where the rigid model flips it at once; that delays the
  // force's phase by about Omega * 20 us = 5e-3 rad, which moves m_eff by about 1 % and eta* by less
  // (measured: at most 0.4 % and 0.9 %). The regularised sliding law turns it round over the speed 1/tau
  // (measured: 0.8 % and 2.0 %). A wrong rolling inertia (I = 1/2 m r^2) moves m_eff by 17 % at pure
  // rolling, a wrong mu moves eta* in proportion.
  double etaTolerance, mEffTolerance;
  std::vector<double> gammas;
};

TEST(ShakenSphere, EtaStarAndEffectiveMassAreTheRigidCoulombModels) {
  const std::vector<Law> laws = {
      {"liggghts-hertz, history",
       {"contact={normal: liggghts-hertz, restitution: 0.8, friction: {mu: 0.1}}"},
       0.01,
       0.02,
       {0.5, 1.0}},
      {"gonthier, sticking", {"contact.friction.model=sticking"}, 0.01, 0.02, {0.5, 1.0}},
      // Not at Gamma = 0.5, where the rigid sphere sticks for most of a period: the sliding law cannot
      // stick, it creeps at up to 1/tau = 1 mm/s (5 % of V) under the full friction force, and dissipates
      // 48 % more than the rigid model. That is what the sticking law is for.
      {"gonthier, sliding", {}, 0.015, 0.03, {1.0}},
  };
  for (const Law& law : laws) {
    for (const double gamma : law.gammas) {
      const Response ref = rigidCoulomb(gamma);
      const Response got = pdampResponse(law.contact, gamma);
      EXPECT_NEAR(got.etaStar / ref.etaStar, 1.0, law.etaTolerance) << law.name << ", Gamma " << gamma;
      EXPECT_NEAR(got.mEffRatio / ref.mEffRatio, 1.0, law.mEffTolerance) << law.name << ", Gamma " << gamma;
    }
  }
}

TEST(ShakenSphere, RollingSphereCouplesTwoSeventhsAndDissipatesNothing) {
  // Gamma = 0.3 < 3.5 mu: the sphere rolls without slipping, as the rigid model says.
  const Response ref = rigidCoulomb(0.3);
  EXPECT_NEAR(ref.mEffRatio, 2.0 / 7.0, 1e-6);
  const Response got = pdampResponse({"contact.friction.model=sticking"}, 0.3);
  EXPECT_NEAR(got.mEffRatio, 2.0 / 7.0, 1e-3);
  EXPECT_LT(std::abs(got.etaStar), 1e-4);
}

} // namespace
} // namespace pdamp
