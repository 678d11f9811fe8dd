#pragma once
// The energy a system holds now (EnergyLedger.h): kinetic, gravitational, and what its contacts store, the
// normal laws' elastic energy and the tangential springs, recomputed from the positions and the histories.
#include "engine/particles/ParticleSet.h"
#include "engine/system/EnergyLedger.h"

namespace pdamp {

class PairForces;
class WallForces;
struct DemSettings;

// origin: where the last force evaluation had the container (the path's, not the sine's).
EnergyState measureEnergyState(const ParticleSet& particles, const PairForces& pairs, const WallForces& walls,
                               bool meshWalls, const DemSettings& settings, const Vec3& origin);

} // namespace pdamp
