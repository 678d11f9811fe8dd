#pragma once
// A container-force time series recorded outside `pdamp run` (another DEM code, an experiment), analysed
// against a scenario's excitation point by the same code `pdamp run` uses (analysis/WindowMetrics).
//
// File: CSV with the header `time_s,bed_force_N` or `time_s,bed_force_N,velocity_m_s` (lines starting with
// '#' are comments), one sample per line. bed_force_N is the force of the container on the bed along the
// excitation direction, pdamp's convention (docs/complex-power.md): for a code that reports the force of the
// particles on the walls it is minus that. The times are those of the scenario's motion x = X sin(Omega t).
#include "analysis/WindowMetrics.h"
#include "scenarios/ModelSetup.h"

#include <string>
#include <vector>

namespace pdamp {

struct ForceSeries {
  std::string source; // file name, for messages
  std::vector<double> t, force, velocity;
  bool hasVelocity = false;
};

// Throws InputError naming the file and line for a wrong header, a cell that is not a finite number, a wrong
// number of cells, or times that do not increase.
ForceSeries readForceSeries(const std::string& path);

struct SeriesPointMetrics {
  TimeStepChoice timeStep;     // the scenario's, which the series' samples must fall on
  long firstStep = 0;          // steps of the window: first (discard_periods * n + 1) and last (periods * n)
  long lastStep = 0;           //
  int measuredPeriods = 0;     //
  double speedAmplitude = 0.0; // V = X Omega [m/s]
  bool prescribedVelocity = false; // the series had no velocity column: V cos(Omega t) was used
  WindowMetrics window;
};

// The scenario's measured window (its last periods - discard_periods periods) cut out of the series, sample
// for sample the steps `pdamp run` analyses, and analysed like the run does. The series must hold a sample at
// every step of that window, at the scenario's time step (samples outside the window are ignored). Throws
// InputError if the scenario has more than one excitation point or the samples do not fit its time step.
SeriesPointMetrics seriesMetrics(const Scenario& s, const ModelSetup& m, const ForceSeries& series);

} // namespace pdamp
