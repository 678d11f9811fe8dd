#include "analysis/WindowMetrics.h"

#include "analysis/ComplexPower.h"
#include "core/Errors.h"

namespace pdamp {

WindowMetrics windowMetrics(std::span<const double> force, std::span<const double> velocity, double dt,
                            double omega, double tStart, long stepsPerPeriod, double speedAmplitude,
                            double bedMass, double containerMass) {
  if (stepsPerPeriod < 1)
    throw InputError("windowMetrics: a period must have at least one step, got " +
                     std::to_string(stepsPerPeriod));
  WindowMetrics w;
  const PeriodResolvedPower power = periodResolvedPower(force, velocity, dt, omega, tStart);
  if (power.periods.front().samples != static_cast<std::size_t>(stepsPerPeriod))
    throw InputError("windowMetrics: " + std::to_string(stepsPerPeriod) + " steps per period given, but " +
                     "omega dt makes a period " + std::to_string(power.periods.front().samples) + " steps");
  w.power = power.window;
  w.metrics = damperMetrics(w.power, omega, speedAmplitude, bedMass, containerMass);
  // eta* of each period alone, for the stationarity check (a drifting window needs more periods).
  w.etaStarPerPeriod.reserve(power.periods.size());
  for (const ComplexPowerResult& one : power.periods)
    w.etaStarPerPeriod.push_back(damperMetrics(one, omega, speedAmplitude, bedMass, containerMass).etaStar);
  w.trend = trendCheck(w.etaStarPerPeriod);
  return w;
}

} // namespace pdamp
