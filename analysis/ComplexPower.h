#pragma once
// Complex power of a harmonically driven damper (paper Sect. 2.2, Eqs. 3-5; docs/physics.md 5).
//
// Phasor convention: a signal x(t) = Re(X^ e^{i Omega t}) has the single-sided complex amplitude X^.
// Force sign: F is the force the container exerts on the bed along the excitation direction (positive along
// the excitation direction), i.e. the drive force minus m_con * a. See docs/complex-power.md.
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace pdamp {

struct ComplexPowerResult {
  std::complex<double> forceAmplitude;    // F^ at Omega, single-sided: f(t) ~ Re(F^ e^{i Omega t})
  std::complex<double> velocityAmplitude; // V^ at Omega
  std::complex<double> power;             // P = 1/2 F^ conj(V^)  (paper Eq. 3)
  double pDiss = 0.0;                     // Re P [W]  (Eq. 4)
  double pMax = 0.0;                      // Im P [W]  (Eq. 5), bed part only
  int periods = 0;                        // whole periods in the window; 0 when not a whole-period window
  std::size_t samples = 0;                // samples in the window (0 when unknown)
};

// Builds the result from two phasors (for amplitudes from SingleBinProjector or an experiment).
ComplexPowerResult complexPowerFromAmplitudes(std::complex<double> forceAmplitude,
                                              std::complex<double> velocityAmplitude, int periods = 0,
                                              std::size_t samples = 0);

// Complex power from samples f_k = f(t0 + k dt), k = 0..N-1, that cover exactly M whole periods of omega:
// one period must be a whole number n >= 3 of steps (|omega dt n - 2 pi| <= 1e-9 * 2 pi) and N = M n.
// Transforms each period of each signal with FFTW (r2c, at full step resolution) and sums the periods'
// fundamentals, which is the window's bin M exactly: X^ = 2 X_M / N, no window function and no leakage,
// rotated by e^{-i omega t0} so that phases refer to t = 0. Throws InputError for mismatched sizes or a
// window that is not whole periods (the message names the fix), NumericalError for non-finite samples.
ComplexPowerResult complexPower(std::span<const double> force, std::span<const double> velocity, double dt,
                                double omega, double startTime = 0.0);

// The same window's complex power, and that of each of its periods alone (period p starts at
// t0 + p n dt, its phases also refer to t = 0), from the same transforms.
struct PeriodResolvedPower {
  ComplexPowerResult window;
  std::vector<ComplexPowerResult> periods;
};
PeriodResolvedPower periodResolvedPower(std::span<const double> force, std::span<const double> velocity,
                                        double dt, double omega, double startTime = 0.0);

// (1/N) sum_k f_k v_k with compensated summation. Over whole periods with a pure-cosine velocity this equals
// Re P of complexPower to rounding (Parseval; docs/physics.md 5.3); the DEM energy ledger checks against
// it. Throws InputError if the sizes differ or are zero.
double meanPower(std::span<const double> force, std::span<const double> velocity);

// Running single-bin projection (Goertzel-type): accumulates S = sum_k f(t_k) e^{-i omega t_k} dt_k step by
// step, so no signal needs to be stored, and dt may vary. amplitude() = 2 S / T_w. Exact (equal to the FFT
// bin) over whole periods with uniform steps; over a window of M_w = T_w/T periods that is not whole, a
// sinusoid leaks into the bin with relative error |sin(omega T_w)| / (omega T_w) <= 1 / (2 pi M_w).
class SingleBinProjector {
public:
  explicit SingleBinProjector(double omega);

  // Adds one sample f at time t, weighted by the step dt (rectangle rule).
  void add(double t, double f, double dt);
  void reset();

  // Single-sided amplitude 2 S / windowLength.
  std::complex<double> amplitude(double windowLength) const;
  // Same, with the window length taken as the sum of the dt passed to add().
  std::complex<double> amplitude() const { return amplitude(accumulatedTime()); }

  std::complex<double> sum() const { return {re_ + reC_, im_ + imC_}; }
  double accumulatedTime() const { return time_ + timeC_; }
  std::size_t count() const { return count_; }
  double omega() const { return omega_; }

private:
  double omega_;
  // Neumaier-compensated running sums (value + compensation) of Re S, Im S and sum dt.
  double re_ = 0.0, reC_ = 0.0;
  double im_ = 0.0, imC_ = 0.0;
  double time_ = 0.0, timeC_ = 0.0;
  std::size_t count_ = 0;
};

} // namespace pdamp
