#include "analysis/WindowMetrics.h"

#include "analysis/ComplexPower.h"
#include "engine/core/Errors.h"

namespace pdamp {

WindowMetrics windowMetrics(std::span<const double> force, std::span<const double> velocity, double dt,
                            double omega, double tStart, long stepsPerPeriod, double speedAmplitude,
                            double bedMass, double containerMass) {
  if (stepsPerPeriod < 1)
    throw InputError("windowMetrics: a period must have at least one step, got " +
                     std::to_string(stepsPerPeriod));
  WindowMetrics w;
  w.power = complexPower(force, velocity, dt, omega, tStart);
  w.metrics = damperMetrics(w.power, omega, speedAmplitude, bedMass, containerMass);
  // eta* of each period alone, for the stationarity check (a drifting window needs more periods).
  const std::size_t n = static_cast<std::size_t>(stepsPerPeriod);
  for (std::size_t from = 0; from + n <= force.size(); from += n) {
    const ComplexPowerResult one = complexPower(force.subspan(from, n), velocity.subspan(from, n), dt, omega,
                                                tStart + static_cast<double>(from) * dt);
    w.etaStarPerPeriod.push_back(damperMetrics(one, omega, speedAmplitude, bedMass, containerMass).etaStar);
  }
  w.trend = trendCheck(w.etaStarPerPeriod);
  return w;
}

} // namespace pdamp
