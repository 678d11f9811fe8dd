#pragma once
// Lets a placed bed come to rest under gravity in the resting container, so that shaking starts from a
// mechanically consistent packing rather than from the ideal lattice.
#include "engine/system/BedState.h"
#include "engine/system/DemSystem.h"

#include <string>

namespace pdamp {

struct SettleResult {
  BedState state;
  double simulatedTime = 0.0; // s
  long steps = 0;
  double finalMaxSpeed = 0.0; // m/s
  std::string description;
};

// Runs until every particle is slower than speedTolerance at five checks in a row (one every checkInterval
// seconds) or maxTime has passed; throws NumericalError if the bed is still moving at maxTime. Zero gravity:
// nothing to settle, the state is returned at rest.
SettleResult settleBed(const BedState& placed, const PairTable& table, const ContainerWalls& walls,
                       DemSettings settings, double speedTolerance = 2e-3, double maxTime = 1.0,
                       double checkInterval = 2e-3);

// Shakes the bed for `duration` seconds with the container moving by `motion` (compaction by tapping), and
// returns the state in the container frame (velocities relative to the container).
BedState shakeBed(const BedState& placed, const PairTable& table, const ContainerWalls& walls,
                  DemSettings settings, const SineMotion& motion, double duration);

// A ParticleSet in the lab frame from a container-frame bed, with the container at `containerPosition`
// moving at `containerVelocity` (the bed is given that velocity on top of its own).
ParticleSet toParticleSet(const BedState& bed, const Vec3& containerPosition, const Vec3& containerVelocity);

} // namespace pdamp
