#pragma once
// One excitation point of a scenario: shake the prepared bed for `periods` periods, discard the first
// `discard_periods`, and analyse the rest by the complex power method and the energy ledger.
#include "analysis/DamperMetrics.h"
#include "analysis/MotionModes.h"
#include "analysis/RealisationStats.h"
#include "engine/system/BedState.h"
#include "engine/system/DemSystem.h"
#include "engine/system/EnergyLedger.h"
#include "scenarios/ModelSetup.h"

namespace pdamp {

class PointRecorder;

struct PointResult {
  double frequencyHz = 0, gamma = 0, amplitude = 0, speedAmplitude = 0;
  DamperMetrics metrics;
  int measuredPeriods = 0;
  // Over the measured window, per cycle [J].
  double eDissLedgerPerCycle = 0, normalPerCycle = 0, frictionPerCycle = 0, containerWorkPerCycle = 0;
  EnergyBalance balance;          // over the whole measured window [J]
  double ledgerResidualRatio = 0; // |residual| / dissipated
  TimeStepChoice timeStep;
  long steps = 0;
  double wallSeconds = 0; // the whole point: set-up, steps, analysis
  double stepSeconds = 0; // of that, the step loop (discarded and measured periods, with any recording)
  long contactEvaluations = 0, broadphaseRebuilds = 0;
  // Evaluations of the whole point where Gonthier's damping cap / the sliding friction's cap acted, and over
  // the measured window what the uncapped laws would have dissipated more at the same states, per cycle [J]
  // and against the ledger's dissipation (engine/contact/CapTally.h).
  long dampingCaps = 0, frictionCaps = 0;
  double normalCapDeficitPerCycle = 0, frictionCapDeficitPerCycle = 0, capDeficitRatio = 0;
  int threads = 1;             // of the step loop
  MotionModeResult motionMode; // from the bed at the container's x = 0 crossings of the measured window
  int modeSnapshots = 0;
  std::vector<double> etaStarPerPeriod; // eta* of each measured period alone
  TrendCheck trend;                     // of etaStarPerPeriod: stationary, or run more periods
};

// Threads for one point of `s` when `concurrentPoints` points share `cores` cores: simulation.threads if
// given, else (`auto`) the cores left to each point, at least one. Beds below kParallelMinParticles run on
// one thread whatever this says (DemSystem).
// The share of the ledger's dissipation beyond which the caps' deficit flags a point (and stops it under
// simulation.exact_laws).
inline constexpr double kCapDeficitFlag = 0.01;

int pointThreads(const Scenario& s, int cores, int concurrentPoints);

// The point's simulation at t = 0, as simulatePoint starts it: the bed co-moving with the container, the
// drive x = X sin(Omega t) along the excitation (in the container's axes), step dt, `threads` >= 1. For
// tools that need the point's own steps (the LIGGGHTS deck starts from its first one).
DemSystem pointSystem(const ModelSetup& m, const BedState& bed, const ExcitationSpec& e, double dt,
                      int threads);

// simulation.threads must be resolved (>= 1; `auto`, 0, runs one thread). `recorder`, when given, records the
// measured window's time series and snapshots (scenario key `output`).
PointResult simulatePoint(const Scenario& s, const ModelSetup& m, const BedState& bed,
                          const ExcitationSpec& e, PointRecorder* recorder = nullptr);

} // namespace pdamp
