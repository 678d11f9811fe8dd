#pragma once
// Time integration in the order predict -> (caller evaluates forces at the predicted state) -> correct.
// One force evaluation per step for both schemes. ParticleSet::x, v, w always hold the state the force
// loop must see (predicted after predict(), final after correct()).
#include "engine/particles/ParticleSet.h"

#include <string>

namespace pdamp {

class WorkerPool;

// The schemes a run can choose (`simulation.integrator`): gear5, verlet.
enum class IntegratorChoice { Gear5, VelocityVerlet };

class Integrator {
public:
  virtual ~Integrator() = default;
  // Called once the forces of the initial state are in p.force / p.torque. `rotation` false skips every
  // angular update (no friction, no torque: model no more than the scene needs).
  virtual void initialize(ParticleSet& p, double dt, bool rotation) = 0;
  virtual void predict(ParticleSet& p) = 0;
  virtual void correct(ParticleSet& p) = 0;
  // correct(p) and then the next step's predict(p), with exactly their arithmetic. Gear5 does both in one
  // pass over its arrays, which halves the integrator's memory traffic of a step (at 10^5 spheres its
  // arrays are streamed from memory). The corrected state is not left in p: only for steps that nobody
  // looks at in between (DemSystem::run).
  virtual void correctAndPredict(ParticleSet& p) {
    correct(p);
    predict(p);
  }
  // Changes the step, keeping the integrator's history consistent.
  virtual void setTimeStep(double dt) = 0;
  virtual double timeStep() const = 0;
  virtual std::string name() const = 0;
  // Threads for the per-particle updates (null: the calling thread alone). Each component is updated by
  // the same expression whatever the split, so the results do not depend on it.
  void setPool(WorkerPool* pool) { pool_ = pool; }

protected:
  WorkerPool* pool_ = nullptr;
};

} // namespace pdamp
