#pragma once
// The settings of one DEM run: the laws, the integrator, the time step and the stopping limits.
#include "core/Vec3.h"
#include "engine/contact/FrictionLaws.h"
#include "engine/contact/NormalLaws.h"
#include "engine/integrator/Integrator.h"

namespace pdamp {

// Below this many particles a step is too short to share: waking the threads costs more than they save
// (bench/bench_scaling).
inline constexpr int kParallelMinParticles = 4000;
// Where the container is at each force evaluation. Exact: motion.position(t). VelocitySteps: as LIGGGHTS
// 3.8's `fix move/mesh ... wiggle` moves its mesh, by motion.velocity(t) dt per step from the start position
// (first order: x drifts from X sin(Omega t) by up to V dt, about half a steel contact's overlap at 40 Hz,
// Gamma 1). Only for running side by side with LIGGGHTS from the same start.
enum class ContainerPath { Exact, VelocitySteps };

struct DemSettings {
  NormalLaw normalLaw = NormalLaw::Gonthier;
  // Linear law: its contact time equals the Hertz one at this relative impact speed [m/s].
  double linearReferenceSpeed = 0.0;
  FrictionModel friction = FrictionModel::Sliding;
  double mu = 0.1;
  double tau = 1000.0; // tanh regularisation [s/m]
  IntegratorChoice integrator = IntegratorChoice::Gear5;
  ContainerPath containerPath = ContainerPath::Exact;
  double dt = 1e-6;
  Vec3 gravity = Vec3(0, 0, -9.81);
  double skin = 0.0;             // Verlet skin [m]; 0 picks 0.1 x the smallest radius
  double maxOverlapRatio = 0.05; // overlap / R* beyond which the run stops (time step too large)
  // Viscous drag on every particle, -c m v [1/s]: for bringing a bed to rest only (a sphere rolling in a
  // curved trough loses nothing to contact damping and would rock for ever). Not in the energy ledger; zero
  // in every measured run.
  double settlingDrag = 0.0;
  // Threads of the force and integration loops, the calling one included. Used only for beds of at least
  // parallelMinParticles particles; the results are bit-identical whatever the count.
  int threads = 1;
  int parallelMinParticles = kParallelMinParticles;
};

} // namespace pdamp
