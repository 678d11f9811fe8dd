#include "analysis/ComplexPower.h"

#include "core/Errors.h"

#include <fftw3.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace pdamp {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kPeriodTolerance = 1e-9; // relative, on omega dt n = 2 pi

// FFTW's planner is not thread safe; only fftw_execute is. Plan creation and destruction go through this.
std::mutex& fftwPlannerMutex() {
  static std::mutex mutex;
  return mutex;
}

struct PlanDeleter {
  void operator()(fftw_plan_s* plan) const {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());
    fftw_destroy_plan(plan);
  }
};
using PlanPtr = std::unique_ptr<fftw_plan_s, PlanDeleter>;

// Neumaier's variant of Kahan summation: value + compensation.
inline void addCompensated(double& sum, double& compensation, double x) {
  const double t = sum + x;
  if (std::abs(sum) >= std::abs(x)) {
    compensation += (sum - t) + x;
  } else {
    compensation += (x - t) + sum;
  }
  sum = t;
}

void checkFinite(std::span<const double> signal, const char* name) {
  for (std::size_t k = 0; k < signal.size(); ++k) {
    if (!std::isfinite(signal[k])) {
      throw NumericalError(std::string("complexPower: ") + name + " sample " + std::to_string(k) +
                           " is not finite; the simulation diverged before or inside the measured window");
    }
  }
}

std::string formatNumber(double x) {
  std::ostringstream out;
  out.precision(12);
  out << x;
  return out.str();
}

} // namespace

ComplexPowerResult complexPowerFromAmplitudes(std::complex<double> forceAmplitude,
                                              std::complex<double> velocityAmplitude, int periods,
                                              std::size_t samples) {
  ComplexPowerResult r;
  r.forceAmplitude = forceAmplitude;
  r.velocityAmplitude = velocityAmplitude;
  r.power = 0.5 * forceAmplitude * std::conj(velocityAmplitude); // paper Eq. (3)
  r.pDiss = r.power.real();                                      // Eq. (4)
  r.pMax = r.power.imag();                                       // Eq. (5)
  r.periods = periods;
  r.samples = samples;
  return r;
}

PeriodResolvedPower periodResolvedPower(std::span<const double> force, std::span<const double> velocity,
                                        double dt, double omega, double startTime) {
  if (!(std::isfinite(omega) && omega > 0.0)) {
    throw InputError("complexPower: omega must be finite and > 0, got " + formatNumber(omega));
  }
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw InputError("complexPower: dt must be finite and > 0, got " + formatNumber(dt));
  }
  if (!std::isfinite(startTime)) throw InputError("complexPower: startTime must be finite");
  if (force.size() != velocity.size()) {
    throw InputError("complexPower: force has " + std::to_string(force.size()) +
                     " samples but velocity has " + std::to_string(velocity.size()) +
                     "; record both at every step of the same window");
  }
  if (force.empty()) throw InputError("complexPower: no samples");

  // One period must be a whole number of steps, else the fundamental falls between FFT bins and leaks.
  const double stepsPerPeriod = kTwoPi / (omega * dt);
  const double nRounded = std::round(stepsPerPeriod);
  if (!(nRounded >= 3.0) || std::abs(omega * dt * nRounded - kTwoPi) > kPeriodTolerance * kTwoPi) {
    throw InputError(
        "complexPower: one period T = 2 pi/omega = " + formatNumber(kTwoPi / omega) +
        " s is T/dt = " + formatNumber(stepsPerPeriod) +
        " steps, which is not a whole number >= 3 (tolerance 1e-9 relative). Snap dt so that the "
        "period is a whole number of steps (dt = T / ceil(T / dt_max)) and record whole periods, "
        "or use SingleBinProjector for a window that is not whole periods");
  }
  const auto n = static_cast<std::size_t>(nRounded);
  const std::size_t total = force.size();
  if (total % n != 0) {
    throw InputError("complexPower: " + std::to_string(total) + " samples are " +
                     formatNumber(static_cast<double>(total) / static_cast<double>(n)) + " periods of " +
                     std::to_string(n) +
                     " steps, not a whole number; pass the last M whole periods (N = M * " +
                     std::to_string(n) + " samples)");
  }
  const std::size_t periods = total / n;
  // FFTW counts in int: the transforms, their length and the output stride (n / 2 + 1 complex values).
  if (periods > static_cast<std::size_t>(INT_MAX) || n > static_cast<std::size_t>(INT_MAX) - 2) {
    throw InputError("complexPower: " + std::to_string(periods) + " periods of " + std::to_string(n) +
                     " steps exceed FFTW's int counts; use a larger dt or SingleBinProjector");
  }
  checkFinite(force, "force");
  checkFinite(velocity, "velocity");

  // Every period of a signal is one transform of a single batched plan. Bin 1 of a period is its
  // fundamental, and the window's bin M is the sum of the periods' bins 1 (e^{-2 pi i M k / N} =
  // e^{-2 pi i (k mod n) / n} when N = M n), so one pass gives both, with one plan instead of one per
  // period and no copy of the samples: FFTW_ESTIMATE plans without touching the arrays, and with
  // FFTW_PRESERVE_INPUT (an out-of-place r2c transform's default) FFTW refuses to plan rather than write
  // to its input, so the plan reads the caller's samples in place.
  const std::size_t bins = n / 2 + 1;
  const std::unique_ptr<fftw_complex[], decltype(&fftw_free)> out(fftw_alloc_complex(periods * bins),
                                                                  &fftw_free);
  if (!out) throw NumericalError("complexPower: out of memory for " + std::to_string(total) + " samples");
  auto* forceIn = const_cast<double*>(force.data());
  auto* velocityIn = const_cast<double*>(velocity.data());
  const int length = static_cast<int>(n);
  auto makePlan = [&](double* in) {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());
    PlanPtr plan(fftw_plan_many_dft_r2c(1, &length, static_cast<int>(periods), in, nullptr, 1, length,
                                        out.get(), nullptr, 1, static_cast<int>(bins),
                                        FFTW_ESTIMATE | FFTW_PRESERVE_INPUT));
    if (!plan)
      throw NumericalError("complexPower: FFTW could not plan " + std::to_string(periods) +
                           " r2c transforms of length " + std::to_string(n));
    return plan;
  };
  std::vector<std::complex<double>> forceBins(periods), velocityBins(periods);
  auto binsOne = [&](std::vector<std::complex<double>>& to) {
    for (std::size_t p = 0; p < periods; ++p) to[p] = {out[p * bins + 1][0], out[p * bins + 1][1]};
  };
  const PlanPtr plan = makePlan(forceIn);
  fftw_execute(plan.get());
  binsOne(forceBins);
  // The plan may run on other arrays of the same SIMD alignment; else the velocity gets its own.
  if (fftw_alignment_of(velocityIn) == fftw_alignment_of(forceIn)) {
    fftw_execute_dft_r2c(plan.get(), velocityIn, out.get());
  } else {
    const PlanPtr own = makePlan(velocityIn);
    fftw_execute(own.get());
  }
  binsOne(velocityBins);

  // X^ = 2 X_1 / n for a period and 2 X_M / N for the window (docs/physics.md 5.2); e^{-i omega t0}
  // refers the phases to t = 0.
  PeriodResolvedPower r;
  r.periods.reserve(periods);
  std::complex<double> forceBin = 0.0, velocityBin = 0.0;
  for (std::size_t p = 0; p < periods; ++p) {
    forceBin += forceBins[p];
    velocityBin += velocityBins[p];
    const double t0 = startTime + static_cast<double>(p * n) * dt;
    const std::complex<double> scale = std::polar(2.0 / static_cast<double>(n), -omega * t0);
    r.periods.push_back(complexPowerFromAmplitudes(scale * forceBins[p], scale * velocityBins[p], 1, n));
  }
  const std::complex<double> scale = std::polar(2.0 / static_cast<double>(total), -omega * startTime);
  r.window =
      complexPowerFromAmplitudes(scale * forceBin, scale * velocityBin, static_cast<int>(periods), total);
  return r;
}

ComplexPowerResult complexPower(std::span<const double> force, std::span<const double> velocity, double dt,
                                double omega, double startTime) {
  return periodResolvedPower(force, velocity, dt, omega, startTime).window;
}

double meanPower(std::span<const double> force, std::span<const double> velocity) {
  if (force.size() != velocity.size()) {
    throw InputError("meanPower: force has " + std::to_string(force.size()) + " samples but velocity has " +
                     std::to_string(velocity.size()));
  }
  if (force.empty()) throw InputError("meanPower: no samples");
  double sum = 0.0;
  double compensation = 0.0;
  for (std::size_t k = 0; k < force.size(); ++k) addCompensated(sum, compensation, force[k] * velocity[k]);
  return (sum + compensation) / static_cast<double>(force.size());
}

SingleBinProjector::SingleBinProjector(double omega) : omega_(omega) {
  if (!(std::isfinite(omega) && omega > 0.0)) {
    throw InputError("SingleBinProjector: omega must be finite and > 0, got " + formatNumber(omega));
  }
}

void SingleBinProjector::add(double t, double f, double dt) {
  // e^{-i omega t} from the absolute time each step (no rotation recurrence, so no phase drift).
  const double phase = omega_ * t;
  const double w = f * dt;
  addCompensated(re_, reC_, w * std::cos(phase));
  addCompensated(im_, imC_, -w * std::sin(phase));
  addCompensated(time_, timeC_, dt);
  ++count_;
}

void SingleBinProjector::reset() {
  re_ = reC_ = im_ = imC_ = time_ = timeC_ = 0.0;
  count_ = 0;
}

std::complex<double> SingleBinProjector::amplitude(double windowLength) const {
  if (!(std::isfinite(windowLength) && windowLength > 0.0)) {
    throw InputError("SingleBinProjector: window length must be finite and > 0, got " +
                     formatNumber(windowLength));
  }
  return (2.0 / windowLength) * sum(); // docs/physics.md 5.2: F^ = (2/T_w) sum f e^{-i omega t} dt
}

} // namespace pdamp
