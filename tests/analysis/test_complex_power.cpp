// complexPower and periodResolvedPower (FFTW), meanPower and SingleBinProjector on synthetic drive forces
// whose complex power is known in closed form (docs/physics.md 5.1-5.3).
#include "analysis/ComplexPower.h"
#include "analysis/DamperMetrics.h"
#include "analysis/WindowMetrics.h"
#include "core/Errors.h"

#include <fftw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

namespace pdamp {
namespace {

constexpr double kPi = std::numbers::pi;

// Deterministic noise: splitmix64 mapped to a uniform variate of zero mean and standard deviation sigma.
class Noise {
public:
  explicit Noise(std::uint64_t seed) : state_(seed) {}
  double next(double sigma) {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    const double u = static_cast<double>(z >> 11) * 0x1.0p-53; // [0, 1)
    return sigma * std::sqrt(3.0) * (2.0 * u - 1.0);
  }

private:
  std::uint64_t state_;
};

// F = m a + c v + harmonics (2 Omega, 3 Omega) + DC + noise, with v = V cos(Omega t), a = -V Omega sin(Omega
// t).
struct Synthetic {
  double omega = 2.0 * kPi * 50.0;
  double speed = 1e-3 * 2.0 * kPi * 50.0; // X = 1 mm: V = 0.314159 m/s
  double mass = 0.2;                      // kg
  double damping = 3.0;                   // N s/m
  double dc = 1.5;                        // N
  double a2 = 5.0, phase2 = 0.7;          // N, rad
  double a3 = 2.0, phase3 = -1.3;
  double noise = 0.0; // N, standard deviation

  double velocity(double t) const { return speed * std::cos(omega * t); }
  double force(double t) const {
    const double a = -speed * omega * std::sin(omega * t);
    return mass * a + damping * velocity(t) + dc + a2 * std::cos(2.0 * omega * t + phase2) +
           a3 * std::cos(3.0 * omega * t + phase3);
  }
  std::complex<double> forceAmplitude() const { return speed * std::complex<double>(damping, omega * mass); }
  double pDiss() const { return 0.5 * damping * speed * speed; }
  std::complex<double> effectiveMass() const { return {mass, -damping / omega}; }
};

struct Signals {
  std::vector<double> t, f, v, noise;
};

Signals sample(const Synthetic& s, double dt, std::size_t count, double t0 = 0.0,
               std::uint64_t seed = 12345) {
  Signals out;
  Noise noise(seed);
  for (std::size_t k = 0; k < count; ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    const double e = s.noise > 0.0 ? noise.next(s.noise) : 0.0;
    out.t.push_back(t);
    out.f.push_back(s.force(t) + e);
    out.v.push_back(s.velocity(t));
    out.noise.push_back(e);
  }
  return out;
}

// Direct O(N) DFT bin of x over whole periods: (2/N) sum x_k e^{-i Omega t_k}.
std::complex<double> directBin(const std::vector<double>& x, const std::vector<double>& t, double omega) {
  std::complex<double> sum = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) sum += x[k] * std::polar(1.0, -omega * t[k]);
  return 2.0 / static_cast<double>(x.size()) * sum;
}

double relErr(std::complex<double> got, std::complex<double> want) {
  return std::abs(got - want) / std::abs(want);
}

class WholePeriods : public ::testing::TestWithParam<int> {};

// Test 1, noise-free: harmonics and DC fall in other bins, so P_diss = 1/2 c V^2 and M_eff = m - i c/Omega
// are recovered to rounding.
TEST_P(WholePeriods, RecoversDampingAndMassWithHarmonicsAndDc) {
  const Synthetic s;
  const int n = GetParam();
  const int periods = 20;
  const double dt = 2.0 * kPi / (s.omega * n);
  const Signals sig = sample(s, dt, static_cast<std::size_t>(n * periods));
  const ComplexPowerResult cp = complexPower(sig.f, sig.v, dt, s.omega);

  EXPECT_EQ(cp.periods, periods);
  EXPECT_EQ(cp.samples, static_cast<std::size_t>(n * periods));
  EXPECT_LT(relErr(cp.velocityAmplitude, s.speed), 1e-12);
  EXPECT_NEAR(std::abs(cp.velocityAmplitude), 0.314159, 5e-7); // docs/physics.md 5.2
  EXPECT_LT(relErr(cp.forceAmplitude, s.forceAmplitude()), 1e-9);
  EXPECT_NEAR(cp.pDiss, s.pDiss(), 1e-9 * s.pDiss());
  EXPECT_NEAR(cp.pMax, 0.5 * s.omega * s.mass * s.speed * s.speed, 1e-9 * cp.pMax);
  EXPECT_DOUBLE_EQ(cp.power.real(), cp.pDiss);
  EXPECT_DOUBLE_EQ(cp.power.imag(), cp.pMax);

  const DamperMetrics m = damperMetrics(cp, s.omega, s.speed, s.mass, 0.0);
  EXPECT_NEAR(m.effectiveMass.real(), s.mass, 1e-9 * s.mass);
  EXPECT_NEAR(m.effectiveMass.imag(), -s.damping / s.omega, 1e-9 * s.damping / s.omega);
  EXPECT_NEAR(m.effectiveMass.imag(), -0.00955, 5e-6); // docs/physics.md 5.1: 0.2 - 0.00955 i
}

// Test 1 with noise: the error is exactly the noise's own projection onto the bin (linearity), and that is
// within 5 standard deviations of white-noise leakage: sd(Re dF^) = sigma sqrt(2/N), so
// sd(dP_diss) = V sigma / sqrt(2 N) and sd(dM_eff) = sigma sqrt(2/N) / (Omega V) per component.
TEST_P(WholePeriods, NoiseLeaksOnlyItsOwnProjection) {
  Synthetic s;
  s.noise = 0.5;
  const int n = GetParam();
  const std::size_t count = static_cast<std::size_t>(n) * 20;
  const double dt = 2.0 * kPi / (s.omega * n);
  const Signals sig = sample(s, dt, count);
  const ComplexPowerResult cp = complexPower(sig.f, sig.v, dt, s.omega);
  const DamperMetrics m = damperMetrics(cp, s.omega, s.speed, s.mass, 0.0);

  const std::complex<double> noiseBin = directBin(sig.noise, sig.t, s.omega);
  EXPECT_NEAR(std::abs(cp.forceAmplitude - s.forceAmplitude() - noiseBin), 0.0,
              1e-9 * std::abs(s.forceAmplitude()));
  const double dP = cp.pDiss - s.pDiss();
  EXPECT_NEAR(dP, 0.5 * s.speed * noiseBin.real(), 1e-9 * s.pDiss());

  const double N = static_cast<double>(count);
  const double sdP = s.speed * s.noise / std::sqrt(2.0 * N);
  const double sdM = s.noise * std::sqrt(2.0 / N) / (s.omega * s.speed);
  std::printf("[measured] noise sigma = 0.5 N, N = %zu: dP_diss = %.3e W (sd %.3e), dM_eff = %.2e%+.2ei kg "
              "(sd %.2e)\n",
              count, dP, sdP, m.effectiveMass.real() - s.mass, m.effectiveMass.imag() + s.damping / s.omega,
              sdM);
  EXPECT_LT(std::abs(dP), 5.0 * sdP) << "dP_diss = " << dP << ", sd = " << sdP;
  EXPECT_LT(std::abs(m.effectiveMass.real() - s.mass), 5.0 * sdM);
  EXPECT_LT(std::abs(m.effectiveMass.imag() + s.damping / s.omega), 5.0 * sdM);
  // The noise is white, not zero: it does move the result (so this test sees a broken projection).
  EXPECT_GT(std::abs(noiseBin), 1e-3 * 0.5 * std::sqrt(2.0 / N));
}

INSTANTIATE_TEST_SUITE_P(SamplesPerPeriod, WholePeriods, ::testing::Values(400, 10000));

// Phases refer to t = 0 when the window starts at startTime: the same signal seen from t0 = 0.3 T.
TEST(ComplexPower, StartTimeRotatesPhasesToAbsoluteTime) {
  const Synthetic s;
  const int n = 400;
  const double dt = 2.0 * kPi / (s.omega * n);
  const double t0 = 0.3 * 2.0 * kPi / s.omega;
  const Signals sig = sample(s, dt, static_cast<std::size_t>(n) * 20, t0);
  const ComplexPowerResult cp = complexPower(sig.f, sig.v, dt, s.omega, t0);
  EXPECT_LT(relErr(cp.velocityAmplitude, s.speed), 1e-12);
  EXPECT_LT(relErr(cp.forceAmplitude, s.forceAmplitude()), 1e-9);
  // Without the start time, P is unchanged but the phasors are rotated by Omega t0 = 0.6 pi.
  const ComplexPowerResult raw = complexPower(sig.f, sig.v, dt, s.omega);
  EXPECT_NEAR(std::arg(raw.velocityAmplitude), 0.6 * kPi, 1e-9);
  EXPECT_LT(relErr(raw.power, cp.power), 1e-12);
}

// Test 3: Parseval. With v a pure cosine over whole periods, (1/N) sum f v = Re P, whatever else f contains.
TEST(ComplexPower, MeanPowerEqualsRealPartOfPower) {
  Synthetic s;
  s.noise = 0.5;
  for (int n : {400, 10000}) {
    const double dt = 2.0 * kPi / (s.omega * n);
    const Signals sig = sample(s, dt, static_cast<std::size_t>(n) * 20);
    const ComplexPowerResult cp = complexPower(sig.f, sig.v, dt, s.omega);
    const double mean = meanPower(sig.f, sig.v);
    EXPECT_NEAR(mean, cp.pDiss, 1e-12 * std::abs(cp.pDiss)) << "n = " << n;
    // And both differ from the noise-free 1/2 c V^2 by the noise's share of the bin (docs/physics.md 5.1).
    EXPECT_GT(std::abs(mean - s.pDiss()), 1e-7);
  }
}

// meanPower is not Re P when v has harmonics: the 2 Omega content of v pairs with that of f.
TEST(ComplexPower, MeanPowerCountsVelocityHarmonicsButPowerDoesNot) {
  const Synthetic s;
  const int n = 400;
  const double dt = 2.0 * kPi / (s.omega * n);
  Signals sig = sample(s, dt, static_cast<std::size_t>(n) * 20);
  const double b2 = 0.01; // m/s at 2 Omega, in phase with the force harmonic
  for (std::size_t k = 0; k < sig.v.size(); ++k)
    sig.v[k] += b2 * std::cos(2.0 * s.omega * sig.t[k] + s.phase2);
  const ComplexPowerResult cp = complexPower(sig.f, sig.v, dt, s.omega);
  EXPECT_NEAR(cp.pDiss, s.pDiss(), 1e-9 * s.pDiss());
  EXPECT_NEAR(meanPower(sig.f, sig.v), s.pDiss() + 0.5 * s.a2 * b2, 1e-9 * s.pDiss());
}

// The projector is an independent method: over whole periods with uniform steps it is the FFT bin.
TEST(SingleBinProjector, EqualsFftOverWholePeriods) {
  Synthetic s;
  s.noise = 0.5;
  const int n = 400;
  const double dt = 2.0 * kPi / (s.omega * n);
  const Signals sig = sample(s, dt, static_cast<std::size_t>(n) * 20);
  const ComplexPowerResult cp = complexPower(sig.f, sig.v, dt, s.omega);
  SingleBinProjector pf(s.omega), pv(s.omega);
  for (std::size_t k = 0; k < sig.t.size(); ++k) {
    pf.add(sig.t[k], sig.f[k], dt);
    pv.add(sig.t[k], sig.v[k], dt);
  }
  EXPECT_EQ(pf.count(), sig.t.size());
  EXPECT_NEAR(pf.accumulatedTime(), 20.0 * 2.0 * kPi / s.omega, 1e-15);
  EXPECT_LT(relErr(pf.amplitude(), cp.forceAmplitude), 1e-12);
  EXPECT_LT(relErr(pv.amplitude(), cp.velocityAmplitude), 1e-12);
  const ComplexPowerResult byProjector = complexPowerFromAmplitudes(pf.amplitude(), pv.amplitude());
  EXPECT_NEAR(byProjector.pDiss, cp.pDiss, 1e-10 * cp.pDiss);
  EXPECT_EQ(byProjector.periods, 0);
  pf.reset();
  EXPECT_EQ(pf.count(), 0u);
  EXPECT_EQ(pf.sum(), std::complex<double>(0.0, 0.0));
}

// Test 2 (refusal part): windows that are not whole periods are refused with the fix named.
TEST(ComplexPower, RefusesWindowsThatAreNotWholePeriods) {
  const Synthetic s;
  const double period = 2.0 * kPi / s.omega;
  {
    const double dt = period / 400.3; // T/dt not an integer
    const Signals sig = sample(s, dt, 8006);
    try {
      complexPower(sig.f, sig.v, dt, s.omega);
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("Snap dt"), std::string::npos) << what;
      EXPECT_NE(what.find("400.3"), std::string::npos) << what;
    }
  }
  {
    const double dt = period / 400;
    const Signals sig = sample(s, dt, 8200); // 20.5 periods
    try {
      complexPower(sig.f, sig.v, dt, s.omega);
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("20.5 periods"), std::string::npos) << what;
      EXPECT_NE(what.find("whole periods"), std::string::npos) << what;
    }
  }
  // Within the 1e-9 tolerance a snapped dt is accepted; just outside it is not.
  const Signals ok = sample(s, period / 400, 8000);
  EXPECT_NO_THROW(complexPower(ok.f, ok.v, period / 400 * (1.0 + 5e-10), s.omega));
  EXPECT_THROW(complexPower(ok.f, ok.v, period / 400 * (1.0 + 5e-9), s.omega), InputError);
}

TEST(ComplexPower, RejectsBadInput) {
  const Synthetic s;
  const double period = 2.0 * kPi / s.omega;
  Signals sig = sample(s, period / 400, 8000);
  const std::vector<double> shorter(sig.v.begin(), sig.v.end() - 1);
  EXPECT_THROW(complexPower(sig.f, shorter, period / 400, s.omega), InputError);
  EXPECT_THROW(complexPower(std::span<const double>{}, std::span<const double>{}, period / 400, s.omega),
               InputError);
  EXPECT_THROW(complexPower(sig.f, sig.v, period / 2, s.omega), InputError); // fundamental at Nyquist
  EXPECT_THROW(complexPower(sig.f, sig.v, -1.0, s.omega), InputError);
  EXPECT_THROW(complexPower(sig.f, sig.v, period / 400, 0.0), InputError);
  EXPECT_THROW(meanPower(sig.f, shorter), InputError);
  EXPECT_THROW(SingleBinProjector(-1.0), InputError);
  EXPECT_THROW(SingleBinProjector(1.0).amplitude(0.0), InputError);
  sig.f[17] = std::nan("");
  EXPECT_THROW(complexPower(sig.f, sig.v, period / 400, s.omega), NumericalError);
}

// periodResolvedPower against a direct DFT of each period (an independent method), with an odd number of
// steps per period, and with the velocity in an array of the force's alignment and of another one (the two
// ways the velocity is transformed). The inputs are read in place and must come back unchanged.
TEST(PeriodResolvedPower, EachPeriodIsItsDirectBinAndTheWindowTheirMean) {
  Synthetic s;
  s.noise = 0.5;
  const int n = 401, periods = 7;
  const double dt = 2.0 * kPi / (s.omega * n);
  const double t0 = 0.25 * 2.0 * kPi / s.omega;
  const Signals sig = sample(s, dt, static_cast<std::size_t>(n * periods), t0);
  for (std::size_t shift : {0u, 1u}) {
    // velocity at `shift` doubles into its buffer: the same alignment as the force's, or another.
    std::vector<double> buffer(shift + sig.v.size());
    std::copy(sig.v.begin(), sig.v.end(), buffer.begin() + static_cast<std::ptrdiff_t>(shift));
    const std::span<const double> velocity(buffer.data() + shift, sig.v.size());
    // Both ways are taken: the velocity's alignment is the force's only without the shift.
    EXPECT_EQ(fftw_alignment_of(const_cast<double*>(velocity.data())) ==
                  fftw_alignment_of(const_cast<double*>(sig.f.data())),
              shift == 0);
    const std::vector<double> forceBefore = sig.f;
    const PeriodResolvedPower r = periodResolvedPower(sig.f, velocity, dt, s.omega, t0);
    EXPECT_EQ(sig.f, forceBefore);
    EXPECT_TRUE(std::equal(velocity.begin(), velocity.end(), sig.v.begin()));

    ASSERT_EQ(r.periods.size(), static_cast<std::size_t>(periods));
    std::complex<double> meanForce = 0.0;
    for (int p = 0; p < periods; ++p) {
      const auto from = static_cast<std::ptrdiff_t>(p * n);
      const std::vector<double> f(sig.f.begin() + from, sig.f.begin() + from + n);
      const std::vector<double> v(sig.v.begin() + from, sig.v.begin() + from + n);
      const std::vector<double> t(sig.t.begin() + from, sig.t.begin() + from + n);
      const ComplexPowerResult& one = r.periods[static_cast<std::size_t>(p)];
      EXPECT_EQ(one.periods, 1);
      EXPECT_EQ(one.samples, static_cast<std::size_t>(n));
      EXPECT_LT(relErr(one.forceAmplitude, directBin(f, t, s.omega)), 1e-12) << "period " << p;
      EXPECT_LT(relErr(one.velocityAmplitude, directBin(v, t, s.omega)), 1e-12) << "period " << p;
      meanForce += one.forceAmplitude / static_cast<double>(periods);
    }
    EXPECT_LT(relErr(r.window.forceAmplitude, directBin(sig.f, sig.t, s.omega)), 1e-12);
    EXPECT_LT(relErr(r.window.velocityAmplitude, directBin(sig.v, sig.t, s.omega)), 1e-12);
    EXPECT_LT(relErr(r.window.forceAmplitude, meanForce), 1e-12);
    EXPECT_EQ(r.window.periods, periods);
  }
}

// windowMetrics takes the steps per period from its caller and refuses a count that omega dt contradicts
// (its per-period eta* would cut the window at the wrong places).
TEST(WindowMetrics, RefusesStepsPerPeriodThatOmegaDtContradicts) {
  const Synthetic s;
  const int n = 400;
  const double dt = 2.0 * kPi / (s.omega * n);
  const Signals sig = sample(s, dt, static_cast<std::size_t>(n) * 4);
  EXPECT_NO_THROW(windowMetrics(sig.f, sig.v, dt, s.omega, 0.0, n, s.speed, s.mass, 0.0));
  EXPECT_THROW(windowMetrics(sig.f, sig.v, dt, s.omega, 0.0, n / 2, s.speed, s.mass, 0.0), InputError);
}

// FFTW plan creation is serialised; concurrent calls (the runner's threads) give the serial answer.
TEST(ComplexPower, ConcurrentCallsAgreeWithSerial) {
  Synthetic s;
  s.noise = 0.5;
  const int n = 1000;
  const double dt = 2.0 * kPi / (s.omega * n);
  const Signals sig = sample(s, dt, static_cast<std::size_t>(n) * 20);
  const ComplexPowerResult serial = complexPower(sig.f, sig.v, dt, s.omega);
  std::vector<ComplexPowerResult> results(8);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < results.size(); ++i) {
    threads.emplace_back([&, i] {
      for (int repeat = 0; repeat < 5; ++repeat) results[i] = complexPower(sig.f, sig.v, dt, s.omega);
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& r : results) {
    EXPECT_LT(relErr(r.forceAmplitude, serial.forceAmplitude), 1e-13);
    EXPECT_LT(relErr(r.velocityAmplitude, serial.velocityAmplitude), 1e-13);
  }
}

} // namespace
} // namespace pdamp
