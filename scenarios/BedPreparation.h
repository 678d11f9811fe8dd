#pragma once
// The initial bed of a scenario, computed once and reused for every excitation point: read from a
// particle-state file, or placed in ordered layers (geometry/LatticeFill) and settled under gravity.
#include "engine/system/BedState.h"
#include "scenarios/ModelSetup.h"

#include <string>
#include <vector>

namespace pdamp {

struct PreparedBed {
  BedState state;
  int capacity = 0; // lattice sites in the container (N_max of the fill), 0 for a state file
  std::vector<std::string> description;
};

PreparedBed prepareBed(const Scenario& s, const ModelSetup& m);

} // namespace pdamp
