#pragma once
// One finished excitation point as pdamp stores and reports it. Its columns -- dataset names, units, the JSON
// keys -- are defined once, in results/PointFields.h; add a member here and a row there.
#include "core/Vec3.h"

#include <cstdint>
#include <string>

namespace pdamp {

// One finished excitation point, as stored (one row of /points). Per-cycle quantities are over the measured
// window; forces and motion are along `direction`.
struct PointRecord {
  // Inputs.
  double frequencyHz = 0;         // f [Hz]
  double gamma = 0;               // Gamma = X Omega^2 / g0
  double amplitude = 0;           // X [m]
  Vec3 direction = Vec3(1, 0, 0); // unit excitation direction, lab frame
  std::string caseParameters;     // the case's swept values, JSON-ish ("" when the study sweeps nothing)
  std::uint64_t seed = 0;
  // Results.
  double etaStar = 0;               // reduced loss factor eta*
  double lossFactor = 0;            // eta
  double mEffRatio = 0;             // Re(M_eff) / m_bed
  double eDissPerCycle = 0;         // complex power [J per cycle]
  double eDissLedgerPerCycle = 0;   // energy ledger [J per cycle]
  double normalPerCycle = 0;        // normal-damping share of the ledger [J per cycle]
  double frictionPerCycle = 0;      // friction share of the ledger [J per cycle]
  double containerWorkPerCycle = 0; // [J per cycle]
  double ledgerResidualRatio = 0;   // |residual| / dissipated
  std::string motionMode;           // motion-mode name ("" when not classified)
  std::string motionModeMetrics;    // the classifier's numbers as a JSON object ("" when none)
  double dt = 0;                    // time step [s]
  std::int64_t steps = 0;
  double wallSeconds = 0; // wall-clock time of the point [s]
  // Where the laws' stability caps acted (docs/engine.md, "Where the caps act"): evaluations of the whole
  // point, and the same-state estimate of the dissipation the uncapped laws would have added [J per cycle].
  std::int64_t contactEvaluations = 0;
  std::int64_t normalCaps = 0, frictionCaps = 0;
  double normalCapDeficitPerCycle = 0, frictionCapDeficitPerCycle = 0;
  double capDeficitRatio = 0; // (normal + friction deficit) / ledger dissipation
  // Place in the study (datasets added after the first files; a reader of an older file gets item_id = row,
  // one case, realisation 0, point_index = row).
  std::int64_t itemId = -1;    // fixed index of the item in the study (case, realisation, point order)
  std::int64_t caseIndex = 0;  // case of the study's sweep
  std::int64_t pointIndex = 0; // excitation point of the case
  std::int64_t realisation = 0;
  std::string caseLabel;   // the swept values in words ("" when nothing is swept)
  double etaStarDrift = 0; // trend of the per-period eta* over the window, relative (stationarity check)
};

} // namespace pdamp
