// DamperMetrics (paper Eqs. 6-10) against closed forms: a linear spring-dashpot "bed" integrated to steady
// state, the worked example of docs/physics.md 5.4, and the pure-mass limit.
#include "analysis/ComplexPower.h"
#include "analysis/DamperMetrics.h"
#include "core/Errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

namespace pdamp {
namespace {

constexpr double kPi = std::numbers::pi;
using Complex = std::complex<double>;

// A point mass m coupled to the container x_c = X sin(Omega t) by a spring k and dashpot c. The force the
// container exerts on it is F = k (x_c - y) + c (v_c - y') = m y''. In steady state
//   Y^ = (k + i Omega c) / (k - m Omega^2 + i Omega c) X^,  F^ = -m Omega^2 Y^,  A^ = -Omega^2 X^, so
//   M_eff = F^/A^ = m (k + i Omega c) / (k - m Omega^2 + i Omega c),
//   P_diss = -1/2 Omega Im(M_eff) V^2,  eta = -Im(M_eff) / (Re(M_eff) + m_con),  eta* = -Im(M_eff) / m.
struct SpringDashpotBed {
  double mass, stiffness, damping;
  Complex effectiveMass(double omega) const {
    const Complex num(stiffness, omega * damping);
    return mass * num / (num - mass * omega * omega);
  }
};

SpringDashpotBed makeBed(double mass, double naturalHz, double dampingRatio) {
  const double wn = 2.0 * kPi * naturalHz;
  return {mass, mass * wn * wn, 2.0 * dampingRatio * mass * wn};
}

struct Recording {
  std::vector<double> force, velocity, dashpotPower;
  double dt = 0.0, startTime = 0.0;
};

// Classical RK4 at dt = T/n from rest; the first `settle` periods (transient ~ e^{-zeta omega_n t}) are
// dropped, then F, v_c and the dashpot's dissipation rate c (v_c - y')^2 are recorded at every step.
Recording integrate(const SpringDashpotBed& bed, double omega, double amplitude, int n, int settle,
                    int measure) {
  const double dt = 2.0 * kPi / (omega * n);
  auto xc = [&](double t) { return amplitude * std::sin(omega * t); };
  auto vc = [&](double t) { return amplitude * omega * std::cos(omega * t); };
  auto force = [&](double t, double y, double u) {
    return bed.stiffness * (xc(t) - y) + bed.damping * (vc(t) - u);
  };
  Recording rec;
  rec.dt = dt;
  double y = 0.0, u = 0.0;
  const long total = static_cast<long>(n) * (settle + measure);
  for (long k = 0; k < total; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (k >= static_cast<long>(n) * settle) {
      if (rec.force.empty()) rec.startTime = t;
      rec.force.push_back(force(t, y, u));
      rec.velocity.push_back(vc(t));
      rec.dashpotPower.push_back(bed.damping * (vc(t) - u) * (vc(t) - u));
    }
    const double m = bed.mass;
    const double k1y = u, k1u = force(t, y, u) / m;
    const double k2y = u + 0.5 * dt * k1u,
                 k2u = force(t + 0.5 * dt, y + 0.5 * dt * k1y, u + 0.5 * dt * k1u) / m;
    const double k3y = u + 0.5 * dt * k2u,
                 k3u = force(t + 0.5 * dt, y + 0.5 * dt * k2y, u + 0.5 * dt * k2u) / m;
    const double k4y = u + dt * k3u, k4u = force(t + dt, y + dt * k3y, u + dt * k3u) / m;
    y += dt / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
    u += dt / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
  }
  return rec;
}

struct LinearCase {
  const char* name;
  double naturalHz, dampingRatio;
};

class LinearBed : public ::testing::TestWithParam<std::tuple<LinearCase, int>> {};

// Test 4: the whole pipeline (samples -> FFT -> metrics) recovers the analytic loss factor and effective
// mass. Required: 0.5 %. RK4 with omega_n dt <= 0.024 is accurate to ~1e-8, so 1e-6 is asserted as well.
TEST_P(LinearBed, RecoversAnalyticLossFactorAndEffectiveMass) {
  const auto [lc, n] = GetParam();
  const double omega = 2.0 * kPi * 100.0;
  const double amplitude = 0.2485e-3;
  const double speed = amplitude * omega;
  const double containerMass = 0.165;
  const SpringDashpotBed bed = makeBed(0.2369, lc.naturalHz, lc.dampingRatio);
  const Recording rec = integrate(bed, omega, amplitude, n, 40, 20);
  const ComplexPowerResult cp = complexPower(rec.force, rec.velocity, rec.dt, omega, rec.startTime);
  const DamperMetrics m = damperMetrics(cp, omega, speed, bed.mass, containerMass);

  const Complex mEff = bed.effectiveMass(omega);
  const double eta = -mEff.imag() / (mEff.real() + containerMass);
  const double etaStar = -mEff.imag() / bed.mass;
  const double pDiss = -0.5 * omega * mEff.imag() * speed * speed;
  std::printf(
      "[measured] %s, n = %d: M_eff = %.6f%+.6fi (analytic %.6f%+.6fi), eta = %.6f (%.6f), eta* = %.6f "
      "(%.6f), rel. error |dM_eff|/|M_eff| = %.1e\n",
      lc.name, n, m.effectiveMass.real(), m.effectiveMass.imag(), mEff.real(), mEff.imag(), m.lossFactor, eta,
      m.etaStar, etaStar, std::abs(m.effectiveMass - mEff) / std::abs(mEff));

  for (double tol : {5e-3, 1e-6}) {
    EXPECT_LT(std::abs(m.effectiveMass - mEff), tol * std::abs(mEff));
    EXPECT_NEAR(m.lossFactor, eta, tol * std::abs(eta));
    EXPECT_NEAR(m.etaStar, etaStar, tol * etaStar);
    EXPECT_NEAR(m.mEffRatio, mEff.real() / bed.mass, tol * std::abs(mEff) / bed.mass);
    EXPECT_NEAR(m.pDiss, pDiss, tol * pDiss);
  }
  EXPECT_NEAR(m.pMax, 0.5 * omega * (mEff.real() + containerMass) * speed * speed, 1e-6 * std::abs(m.pMax));
  EXPECT_NEAR(m.etaStar, -m.effectiveMass.imag() / bed.mass, 1e-12); // |V^| = V over whole periods
  EXPECT_NEAR(m.eDissPerRad, m.pDiss / omega, 1e-15);

  // Energy ledger: the mean input power equals Re P exactly (Parseval), and the dashpot's mean dissipation
  // rate to the integration error (steady state: no change of stored energy over whole periods).
  EXPECT_NEAR(meanPower(rec.force, rec.velocity), cp.pDiss, 1e-12 * cp.pDiss);
  double dissipated = 0.0;
  for (double p : rec.dashpotPower) dissipated += p;
  dissipated /= static_cast<double>(rec.dashpotPower.size());
  EXPECT_NEAR(dissipated, cp.pDiss, 1e-6 * cp.pDiss);
}

INSTANTIATE_TEST_SUITE_P(
    SteadyState, LinearBed,
    ::testing::Combine(::testing::Values(LinearCase{"below resonance (150 Hz, zeta 0.1)", 150.0, 0.1},
                                         LinearCase{"above resonance (70 Hz, zeta 0.3)", 70.0, 0.3}),
                       ::testing::Values(400, 10000)));

// Test 5: docs/physics.md 5.4 worked example. 58 steel spheres, r = 5 mm, rho = 7800: m_bed = 0.2369 kg;
// f = 100 Hz, Gamma = 10: X = 0.2485 mm, V = 0.1561 m/s, 1/2 m_bed V^2 = 2.89 mJ; with Re P = 0.5 W,
// E_diss = 0.796 mJ/rad, 5.0 mJ/cycle, eta* = 0.276.
TEST(DamperMetrics, WorkedExampleFromPhysicsReference) {
  const double radius = 5e-3;
  const double bedMass = 58.0 * 4.0 / 3.0 * kPi * radius * radius * radius * 7800.0;
  const double omega = 2.0 * kPi * 100.0;
  const double amplitude = 10.0 * 9.81 / (omega * omega);
  const double speed = amplitude * omega;
  const double kinetic = 0.5 * bedMass * speed * speed;
  EXPECT_NEAR(bedMass, 0.2369, 0.5e-4);
  EXPECT_NEAR(amplitude, 0.2485e-3, 0.5e-7);
  EXPECT_NEAR(speed, 0.1561, 0.5e-4);
  EXPECT_NEAR(kinetic, 2.89e-3, 0.5e-5);

  // A bed force with Re P = 0.5 W (dashpot c = 1/V^2), 0.88 m_bed in phase with a, and an impulsive-looking
  // 5 Omega harmonic; container mass 0.165 kg (the paper's box).
  const double damping = 1.0 / (speed * speed);
  const double containerMass = 0.165;
  const int n = 10000;
  const double dt = 2.0 * kPi / (omega * n);
  std::vector<double> force, velocity;
  for (int k = 0; k < 20 * n; ++k) {
    const double t = k * dt;
    const double v = speed * std::cos(omega * t);
    force.push_back(-0.88 * bedMass * speed * omega * std::sin(omega * t) + damping * v +
                    0.3 * std::cos(5.0 * omega * t + 0.2));
    velocity.push_back(v);
  }
  const ComplexPowerResult cp = complexPower(force, velocity, dt, omega);
  const DamperMetrics m = damperMetrics(cp, omega, speed, bedMass, containerMass);
  EXPECT_NEAR(m.pDiss, 0.5, 1e-9);
  EXPECT_NEAR(m.eDissPerRad, 0.796e-3, 0.5e-6);
  EXPECT_NEAR(m.eDissPerRad, 0.5 / 628.3185, 1e-9);
  EXPECT_NEAR(m.eDissPerCycle, 5.0e-3, 1e-11); // 0.5 W / 100 Hz
  EXPECT_NEAR(m.etaStar, 0.276, 0.5e-3);
  EXPECT_NEAR(m.etaStar, m.eDissPerRad / kinetic, 1e-12);
  EXPECT_NEAR(m.mEffRatio, 0.88, 1e-9);
  const double pMax = 0.5 * omega * (0.88 * bedMass + containerMass) * speed * speed;
  EXPECT_NEAR(m.pMax, pMax, 1e-9 * pMax);
  EXPECT_NEAR(m.lossFactor, 0.5 / pMax, 1e-9);
  // The container term is purely reactive: P_diss and eta* do not depend on it, eta does.
  const DamperMetrics bare = damperMetrics(cp, omega, speed, bedMass, 0.0);
  EXPECT_DOUBLE_EQ(bare.pDiss, m.pDiss);
  EXPECT_DOUBLE_EQ(bare.etaStar, m.etaStar);
  EXPECT_GT(bare.lossFactor, m.lossFactor * 1.5);
  std::printf("[measured] worked example: m_bed = %.5f kg, X = %.5e m, V = %.5f m/s, 1/2 m V^2 = %.4e J, "
              "E_diss = %.4e J/rad, %.4e J/cycle, eta* = %.4f, eta = %.4f\n",
              bedMass, amplitude, speed, kinetic, m.eDissPerRad, m.eDissPerCycle, m.etaStar, m.lossFactor);
}

// Pure mass: the paper's Eq. 10 read literally (F/(V Omega)) gives i m, not m. pdamp divides by A^ = i Omega
// V^.
TEST(DamperMetrics, PureMassIsFullyCoupledAndLossless) {
  const double omega = 2.0 * kPi * 40.0;
  const double speed = 0.2;
  const double mass = 0.24;
  const int n = 500;
  const double dt = 2.0 * kPi / (omega * n);
  std::vector<double> force, velocity;
  for (int k = 0; k < 20 * n; ++k) {
    const double t = k * dt;
    force.push_back(-mass * speed * omega * std::sin(omega * t));
    velocity.push_back(speed * std::cos(omega * t));
  }
  const ComplexPowerResult cp = complexPower(force, velocity, dt, omega);
  const DamperMetrics m = damperMetrics(cp, omega, speed, mass, 0.1);
  const Complex literalEq10 = cp.forceAmplitude / (omega * cp.velocityAmplitude);
  EXPECT_NEAR(literalEq10.real(), 0.0, 1e-12);
  EXPECT_NEAR(literalEq10.imag(), mass, 1e-12);
  EXPECT_NEAR(m.mEffRatio, 1.0, 1e-12);
  EXPECT_NEAR(m.mEffAbsRatio, 1.0, 1e-12);
  EXPECT_NEAR(m.etaStar, 0.0, 1e-12);
  EXPECT_NEAR(m.lossFactor, 0.0, 1e-12);
  EXPECT_NEAR(m.pMax, 0.5 * omega * (mass + 0.1) * speed * speed, 1e-12);
}

TEST(DamperMetrics, RejectsBadInput) {
  const ComplexPowerResult cp = complexPowerFromAmplitudes({1.0, 2.0}, {0.1, 0.0});
  EXPECT_THROW(damperMetrics(cp, 0.0, 0.1, 0.2, 0.1), InputError);
  EXPECT_THROW(damperMetrics(cp, 100.0, -0.1, 0.2, 0.1), InputError);
  EXPECT_THROW(damperMetrics(cp, 100.0, 0.1, 0.0, 0.1), InputError);
  EXPECT_THROW(damperMetrics(cp, 100.0, 0.1, 0.2, -0.1), InputError);
  EXPECT_NO_THROW(damperMetrics(cp, 100.0, 0.1, 0.2, 0.0));
  const ComplexPowerResult still = complexPowerFromAmplitudes({1.0, 2.0}, {0.0, 0.0});
  EXPECT_THROW(damperMetrics(still, 100.0, 0.1, 0.2, 0.1), NumericalError);
}

} // namespace
} // namespace pdamp
