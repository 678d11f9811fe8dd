#pragma once
// The analysis of one measured window, shared by `pdamp run` (the series it records in memory) and
// `pdamp metrics` (a force series read from a file, e.g. another DEM code's): the complex power and damper
// metrics of the whole window, eta* of each period alone, and the stationarity check of those.
#include "analysis/DamperMetrics.h"
#include "analysis/RealisationStats.h"

#include <span>
#include <vector>

namespace pdamp {

struct WindowMetrics {
  ComplexPowerResult power;             // of the whole window
  DamperMetrics metrics;                // of the whole window
  std::vector<double> etaStarPerPeriod; // eta* of each period alone
  TrendCheck trend;                     // of etaStarPerPeriod
};

// force: the container's force on the bed along the excitation (ComplexPower.h), velocity: the container's
// velocity along it, both sampled at tStart + k dt over whole periods of `stepsPerPeriod` steps.
// speedAmplitude V, bedMass and containerMass as for damperMetrics. Throws what complexPower and
// damperMetrics throw, and InputError when omega dt makes a period another number of steps than
// stepsPerPeriod.
WindowMetrics windowMetrics(std::span<const double> force, std::span<const double> velocity, double dt,
                            double omega, double tStart, long stepsPerPeriod, double speedAmplitude,
                            double bedMass, double containerMass);

} // namespace pdamp
