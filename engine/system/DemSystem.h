#pragma once
// One DEM simulation of spheres in a translating container: owns the particles, walls, motion, broadphase
// and integrator, and advances them one step at a time in a fixed order:
//   predict -> container pose at t+dt -> broadphase (lazy, skin) -> contact forces (normal + friction)
//   -> correct -> stability checks.
// The contact forces are the pairs' (PairForces, threaded by PairSegments) and the walls' (WallForces); the
// checks are StepGuards', the energy the contacts hold is EnergyState's. The law combination is chosen once
// (a template per normal law, friction model and wall kind, engine/contact/LawCombinations.h), never per
// contact.
#include "engine/collision/ContainerWalls.h"
#include "engine/integrator/Integrator.h"
#include "engine/motion/SineMotion.h"
#include "engine/particles/PairTable.h"
#include "engine/particles/ParticleSet.h"
#include "engine/system/DemSettings.h"
#include "engine/system/EnergyLedger.h"
#include "engine/system/ForceSums.h"
#include "engine/system/PairForces.h"
#include "engine/system/PairSegments.h"
#include "engine/system/StepGuards.h"
#include "engine/system/WallForces.h"

#include <memory>
#include <utility>
#include <vector>

namespace pdamp {

class Broadphase;
class WorkerPool;

class DemSystem {
public:
  // `walls` are in the container frame (a box's origin is its centre); the container translates by
  // `motion` and is at motion.position(startTime) when the run starts. Particles of a compartmented box
  // belong to the compartment they start in.
  DemSystem(ParticleSet particles, PairTable table, ContainerWalls walls, SineMotion motion,
            DemSettings settings, double startTime = 0.0);
  ~DemSystem();
  DemSystem(const DemSystem&) = delete;
  DemSystem& operator=(const DemSystem&) = delete;

  void step();
  // `steps` steps. onStep(const DemSystem&) runs after each and may read time(), bedForce(),
  // containerSpeed() and energyTotals(), not the particles: within a run the integrator predicts the next
  // step in the pass that corrects this one (Integrator::correctAndPredict). After the last step the
  // particles hold its corrected state, as after step().
  template <class OnStep> void run(long steps, OnStep&& onStep) {
    if (steps <= 0) return;
    integrator_->predict(particles_);
    for (long s = 1; s <= steps; ++s) {
      advance(s < steps);
      onStep(std::as_const(*this));
    }
  }
  void run(long steps) {
    run(steps, [](const DemSystem&) {});
  }

  double time() const { return time_; }
  long stepCount() const { return steps_; }
  double timeStep() const { return settings_.dt; }
  const DemSettings& settings() const { return settings_; }
  const ParticleSet& particles() const { return particles_; }
  const SineMotion& motion() const { return motion_; }
  const ContainerWalls& walls() const { return walls_; }
  bool rotationIntegrated() const { return rotation_; }
  // Threads the step loop actually uses (1 below DemSettings::parallelMinParticles).
  int threads() const;

  // Force the walls exerted on the particles at the last force evaluation (lab frame) [N].
  const Vec3& bedForce() const { return bedForce_; }
  // The container's speed along its direction at the last force evaluation, motion().speed(time()) [m/s].
  double containerSpeed() const { return wallSpeed_; }
  // Where the container was at the last force evaluation (motion().position(time()) on the exact path).
  const Vec3& containerPosition() const { return pose_.origin; }
  const EnergyTotals& energyTotals() const { return totals_; }
  EnergyState energyState() const;

  // Statistics for the run summary and benchmarks.
  long contactEvaluations() const { return contactEvaluations_; }
  // Evaluations where the Gonthier damping was capped for stability (contacts born slow, loaded hard).
  long dampingCaps() const { return dampingCaps_; }
  // Evaluations where the sliding friction's tau was capped for stability (hard contacts, any slip).
  long frictionCaps() const { return frictionCaps_; }
  long broadphaseRebuilds() const;

  // For the binary-impact tool: overlap of particle i with analytic wall w of its box compartment.
  double wallOverlap(int i, int w) const;
  // Mesh walls: BVH queries made so far (0 for analytic walls).
  long meshQueries() const;

private:
  // Forces at time() + dt, then the corrector (and the next step's predictor if predictNext), the clock and
  // the finiteness check. The prediction of this step has been made.
  void advance(bool predictNext);

  void computeForcesDispatch(double t);
  template <NormalLaw N, FrictionModel F> void computeForces(double t);
  template <NormalLaw N, FrictionModel F> void parallelForces(double t, ContactSums& total);
  void initForces(std::size_t begin, std::size_t end);
  bool refreshPairs();
  void scaleDampingCaps();

  ParticleSet particles_;
  PairTable table_;
  ContainerWalls walls_;
  SineMotion motion_;
  DemSettings settings_; // with the skin resolved
  bool rotation_;
  std::unique_ptr<Integrator> integrator_;
  std::unique_ptr<Broadphase> broadphase_;
  StepGuards guards_;
  PairForces pairs_;
  WallForces wallForces_;
  std::vector<Vec3> weight_;    // m g per particle: the force every evaluation starts from
  std::vector<int> neighbours_; // per particle at the last rebuild: candidate pairs + touched walls
  // Container position and velocity at the time of the current force evaluation (set by computeForces; the
  // position starts at motion.position(startTime), from which ContainerPath::VelocitySteps advances it).
  WallPose pose_;
  double wallSpeed_ = 0.0;
  double time_;
  long steps_ = 0;
  Vec3 bedForce_ = Vec3::Zero();
  EnergyTotals totals_;
  long contactEvaluations_ = 0;
  long dampingCaps_ = 0;
  long frictionCaps_ = 0;

  // The threaded step (pool_ set): the pairs in segments of fixed chunks (PairSegments), then the deferred
  // particles' slots and every particle's analytic walls in fixed chunks of particles. Chunk sums of the
  // ledger are combined in chunk order by both loops, so every number is independent of the threads.
  std::unique_ptr<WorkerPool> pool_;
  PairSegments segments_;
  std::vector<ContactSums> chunkSums_; // one per pair chunk, then one per particle chunk
};

} // namespace pdamp
