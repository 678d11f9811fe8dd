#pragma once
// One DEM simulation of spheres in a translating container: owns the particles, walls, motion, broadphase,
// contact histories and integrator, and advances them one step at a time in a fixed order:
//   predict -> container pose at t+dt -> broadphase (lazy, skin) -> contact forces (normal + friction)
//   -> correct -> stability checks.
// The law combination is chosen once (a template per normal law, friction model and wall kind), never per
// contact.
#include "core/Lanes.h"
#include "engine/collision/ContainerWalls.h"
#include "engine/contact/FrictionLaws.h"
#include "engine/contact/NormalLaws.h"
#include "engine/integrator/Integrator.h"
#include "engine/motion/SineMotion.h"
#include "engine/particles/PairTable.h"
#include "engine/particles/ParticleSet.h"
#include "engine/system/EnergyLedger.h"
#include "geometry/SphereTriangleContact.h"

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pdamp {

class Broadphase;
class MeshWallQuery;
class WorkerPool;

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
  const Vec3& containerPosition() const { return wallOrigin_; }
  const EnergyTotals& energyTotals() const { return totals_; }
  EnergyState energyState() const;

  // Statistics for the run summary and benchmarks.
  long contactEvaluations() const { return contactEvaluations_; }
  // Evaluations where the Gonthier damping was capped for stability (contacts born slow, loaded hard).
  long dampingCaps() const { return dampingCaps_; }
  long broadphaseRebuilds() const;

  // For the binary-impact tool: overlap of particle i with analytic wall w of its box compartment.
  double wallOverlap(int i, int w) const;
  // Mesh walls: BVH queries made so far (0 for analytic walls).
  long meshQueries() const;

private:
  // Forces at time() + dt, then the corrector (and the next step's predictor if predictNext), the clock and
  // the finiteness check. The prediction of this step has been made.
  void advance(bool predictNext);

  // What a contact remembers while it lasts.
  struct ContactHistory {
    double approachSpeed = 0; // d_dot_a: at first touch, raised when struck faster later (Gonthier only)
    double damping = 0;       // (dbar/e) / d_dot_a of the Gonthier law
    double zetaT = 0;         // tangential damping ratio (sticking), from e(d_dot_a)
    SpringState spring;
    bool touching = false;
  };
  // The constants of a pair, fixed for the run: they depend only on the two spheres' material, radius and
  // mass, so all pairs of the same two kinds of sphere share one record (a monodisperse bed has one) and the
  // per-pair record below stays small: at 10^5 spheres the pair list is streamed from memory every step.
  struct PairConstants {
    NormalLawCoefficients law; // law.k: the normal stiffness of the run's law
    double ktCoeff = 0, tangentialMass = 0, rStar = 0, mStar = 0;
    double rSum = 0; // r_i + r_j
  };
  struct PairContact {
    int i = 0, j = 0;
    int kind = 0; // its PairConstants in pairKinds_
    // The Gonthier damping cap kDampingStability m*/dt and the friction cap kFrictionStability m_t/dt, both
    // scaled down for spheres with many contacts at each list rebuild (scaleDampingCaps).
    double maxDamping = 0, frictionCap = 0;
    ContactHistory h;
  };

  // What the wall loops add up over one force evaluation.
  struct WallSums {
    Vec3 bed = Vec3::Zero();
    double normalPower = 0, frictionPower = 0;
    long evaluations = 0, caps = 0;
  };
  // One output slot of the parallel pair loop: the force on i and n x F_t of a touching pair.
  struct PairForce {
    Vec3 f, nxf;
  };
  template <NormalLaw N> void dispatchFriction(double t);
  template <NormalLaw N, FrictionModel F> void computeForces(double t);
  template <NormalLaw N, FrictionModel F> void serialPairForces(double t, WallSums& total);
  template <NormalLaw N, FrictionModel F> void parallelForces(double t, WallSums& total);
  void initForces(std::size_t begin, std::size_t end);
  void buildPairIndex();
  void assignSegments();
  void balanceSegments();
  template <NormalLaw N, FrictionModel F, class Walls>
  void analyticWallForces(Walls walls, double t, std::size_t begin, std::size_t end, WallSums& sums);
  template <NormalLaw N, FrictionModel F>
  void analyticWalls(double t, std::size_t begin, std::size_t end, WallSums& sums);
  template <NormalLaw N, FrictionModel F> void meshWallForces(double t, WallSums& sums);
  // One particle-wall contact: normal force and friction on particle i (lab frame), history updated. Used by
  // the mesh walls, whose contacts are matched to their feature histories one particle at a time (one or two
  // contacts, no group of lanes to fill); analytic walls go through wallLanes, the same arithmetic in lanes.
  template <NormalLaw N, FrictionModel F>
  [[gnu::always_inline]] void wallContact(std::size_t i, ContactHistory& c, const Vec3& nrm, double overlap,
                                          const Vec3& vWall, double t, int wall, WallSums& sums);
  template <FrictionModel F>
  void updateApproach(ContactHistory& h, double overlapRate, const PairProperties& pp) const;
  template <FrictionModel F> void release(ContactHistory& h) const;
  // Forced inline: called from both contact loops, GCC otherwise keeps it out of line and passes n, v_rel and
  // the result through memory for every contact.
  template <FrictionModel F>
  [[gnu::always_inline]] Vec3 tangentialForce(ContactHistory& h, const Vec3& nrm, const Vec3& vRel, double fn,
                                              double overlap, double ktCoeff, double tangentialMass,
                                              double frictionCap, double historyDamping,
                                              double& frictionPower) const;
  void computeForcesDispatch(double t);
  bool refreshPairs();
  void scaleDampingCaps();
  void checkFinite();
  [[noreturn]] void overlapFailure(double overlap, double rStar, int i, int j, double t) const;
  [[noreturn]] void escapeFailure(int i, const Vec3& position, double t) const;

  ParticleSet particles_;
  PairTable table_;
  ContainerWalls walls_;
  SineMotion motion_;
  DemSettings settings_;
  bool rotation_;
  std::unique_ptr<Integrator> integrator_;
  std::unique_ptr<Broadphase> broadphase_;
  std::vector<PairContact> pairs_;
  std::vector<int> sphereKind_; // per particle: its (material, radius, mass), numbered from 0
  // One kind of sphere (the usual bed): every pair shares one PairConstants and every sphere the same wall
  // constants, which the lanes then splat instead of gathering them per contact.
  bool uniformSpheres_ = false;
  std::vector<PairConstants> pairKinds_;              // one per ordered pair of sphere kinds met so far
  std::unordered_map<std::uint64_t, int> pairKindOf_; // (kind of i) * 2^32 + (kind of j) -> pairKinds_ index
  int pairKind(int i, int j);                         // at list rebuilds only
  // The part of each candidate pair the distance test reads, kept compact: most candidates are not touching.
  struct HotPair {
    int i, j;
    double rSum2;  // (r_i + r_j)^2
    bool touching; // mirrors pairs_[k].h.touching
    int kind;      // as pairs_[k].kind, in the padding: the lanes then need no load of pairs_[k] to start
  };
  std::vector<HotPair> hot_;
  // The candidate loop prefetches a touching pair's second sphere and record (pairRange). In smaller beds
  // they are in the cache already, and the prefetches cost about 1 % at 550 spheres; at 10^5 a one-thread
  // step took 24 % (cube) and 13 % (flat box) less time with them (bench_scaling).
  static constexpr std::size_t kPrefetchMinParticles = 4000;
  bool prefetchPartners_ = false;
  // Candidate pairs [begin, end) in order: a pair that stopped touching is released and passed to skip(k);
  // the touching ones are evaluated lanes::kLanes at a time (pairLanes) and passed in pair order to
  // emit(k, i, j, force on i, n x F_t, delta/2). The serial and the threaded loop call it on the same fixed
  // chunks, so the groups, and with them every number, are the same whatever the thread count.
  template <NormalLaw N, FrictionModel F, class Emit, class Skip>
  void pairRange(std::size_t begin, std::size_t end, double t, WallSums& sums, Emit& emit, Skip& skip);
  struct LaneGroup; // up to lanes::kLanes touching pairs (DemSystem.cpp)
  template <NormalLaw N, FrictionModel F, class Emit>
  void pairLanes(LaneGroup& g, double t, WallSums& sums, Emit& emit);
  // What the laws of one group of lanes read (a contact's constants and history, lane by lane), and what
  // they give (the force on i, n x F_t, the powers, which lanes had Gonthier's damping capped).
  struct LaneLaw { // the friction fields are filled only for the model that reads them
    lanes::Real k, damping, gonthierDamping, maxDamping, frictionCap, ktCoeff, historyDamping;
    SpringState* springs[lanes::kLanes];
  };
  struct LaneForces { // not value-initialised: laneForces sets every field
    lanes::Real fn, normalPower, frictionPower;
    lanes::Mask capped;
    lanes::Vec f, nxf;
  };
  template <NormalLaw N, FrictionModel F>
  [[gnu::always_inline]] LaneForces laneForces(const LaneLaw& law, int count, const lanes::Vec& vRel,
                                               const lanes::Vec& nrm, const lanes::Real& overlap,
                                               const lanes::Real& overlapRate) const;
  struct WallGroup; // up to lanes::kLanes analytic-wall contacts (DemSystem.cpp)
  template <NormalLaw N, FrictionModel F> void wallLanes(WallGroup& g, double t, WallSums& sums);
  template <NormalLaw N>
  static void normalLanes(const lanes::Real& lawK, const lanes::Real& lawDamping, const lanes::Real& overlap,
                          const lanes::Real& overlapRate, const lanes::Real& damping,
                          const lanes::Real& maxDamping, lanes::Real& fn, lanes::Real& normalPower,
                          lanes::Mask& capped);
  [[gnu::always_inline]] void historyLanes(SpringState* const (&springs)[lanes::kLanes], int count,
                                           const lanes::Vec& vRel, const lanes::Vec& nrm,
                                           const lanes::Real& fn, const lanes::Real& overlap,
                                           const lanes::Real& ktCoeff, const lanes::Real& historyDamping,
                                           lanes::Vec& f, lanes::Vec& nxf, lanes::Real& frictionPower) const;
  [[gnu::always_inline]] void slidingLanes(const lanes::Vec& vRel, const lanes::Vec& nrm,
                                           const lanes::Real& fn, const lanes::Real& frictionCap,
                                           lanes::Vec& f, lanes::Vec& nxf, lanes::Real& frictionPower) const;
  std::vector<Vec3> weight_;            // m g per particle: the force every evaluation starts from
  std::vector<int> neighbours_;         // per particle at the last rebuild: candidate pairs + touched walls
  std::vector<unsigned char> wallMask_; // analytic walls, per particle: bit w set while touching wall w
  std::vector<ContactHistory> wallContacts_; // analytic walls: kMaxAnalyticWalls per particle
  std::vector<int> compartment_;             // compartmented box: each particle's box
  // Mesh walls: candidate triangles per particle, and the history of each touching feature (sorted by key).
  struct MeshHistory {
    int key;
    ContactHistory h;
  };
  std::unique_ptr<MeshWallQuery> meshQuery_;
  std::vector<std::vector<MeshHistory>> meshHistory_;
  std::vector<MeshHistory> meshNext_;
  std::vector<MeshContact> meshContacts_;
  Aabb escapeBounds_; // mesh walls: a centre outside these has left the container
  // Container position and velocity at the time of the current force evaluation (set by computeForces; the
  // position starts at motion.position(startTime), from which ContainerPath::VelocitySteps advances it).
  Vec3 wallOrigin_ = Vec3::Zero(), wallVelocity_ = Vec3::Zero();
  double wallSpeed_ = 0.0;
  std::vector<NormalLawCoefficients> wallLaw_;
  std::vector<double> wallKt_, wallMt_;
  std::vector<double> wallMaxDamping_,
      wallFrictionCap_; // per particle, as PairContact::maxDamping/frictionCap
  double time_;
  long steps_ = 0;
  Vec3 bedForce_ = Vec3::Zero();
  EnergyTotals totals_;
  long contactEvaluations_ = 0;
  long dampingCaps_ = 0;

  // The parallel step (pool_ set): pairs in fixed chunks, one segment of chunks per thread, add their forces
  // to the particles of their segment and write those of the others' into slots_; the deferred particles
  // then add up their slots in pair order (the serial loop's order), and particles in fixed chunks meet
  // their walls. Chunk sums of the ledger are combined in chunk order by both loops, so every number is
  // independent of the threads.
  std::unique_ptr<WorkerPool> pool_;
  std::vector<PairForce> slots_;
  // liggghts-hertz, whose lever arms are r - delta/2: half of each slot's overlap, beside the slots so that
  // the other laws' slots stay 48 bytes.
  std::vector<double> slotHalfOverlap_;
  std::vector<unsigned char> touching_; // per pair, this step: the deferred sums read these, not hot_
  std::vector<int> firstBegin_;         // pairs (i, *) are [firstBegin_[i], firstBegin_[i + 1])
  std::vector<int> secondBegin_;    // pairs (*, j) are secondPairs_[secondBegin_[j] ... secondBegin_[j + 1])
  std::vector<int> secondPairs_;    // pair indices by second particle, in pair order
  std::vector<WallSums> chunkSums_; // one per pair chunk, then one per particle chunk
  // The threaded pairs run in one contiguous segment of pair chunks per thread (assignSegments). A pair adds
  // its force directly to the particles its segment owns, as the serial loop does, so that only the pairs
  // of particles on a segment's edge go through slots_ (2 % of the particles in the 10^5 cube, 28 % in the
  // flat box, whose layers hold 27 500 spheres): writing every touching pair's slot and reading the slots
  // back per particle cost the threaded step more CPU time than the serial loop's direct adds.
  struct SegmentPlan {
    std::vector<std::size_t> pairChunkBegin; // segments + 1 entries, the last one the pair chunk count
    std::vector<std::size_t> particleBegin;  // segments + 1 entries: the particles each segment owns
    std::vector<int> firstPartner;           // per particle p: the smallest q of its pairs (q, p), else p
    std::vector<unsigned char> deferred;     // per particle: summed from the slots after the segments
    std::vector<int> deferredList;           // the deferred particles in order, and per particle chunk
    std::vector<int> deferredBegin;          // where its deferred ones start in deferredList
    std::vector<double> seconds;             // per segment: its time over the evaluations since sampled = 0
    int sampled = 0;
  };
  SegmentPlan plan_;
  std::vector<unsigned char> finiteChunks_; // checkFinite's threaded pass: 1 where a chunk is not finite
};

} // namespace pdamp
