#include "engine/system/DemSystem.h"

#include "core/Errors.h"
#include "core/WorkerPool.h"
#include "engine/collision/Broadphase.h"
#include "engine/contact/LawCombinations.h"
#include "engine/integrator/Gear5.h"
#include "engine/integrator/VelocityVerlet.h"
#include "engine/system/EnergyState.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>

namespace pdamp {

namespace {

std::unique_ptr<Integrator> makeIntegrator(IntegratorChoice c) {
  if (c == IntegratorChoice::VelocityVerlet) return std::make_unique<VelocityVerlet>();
  return std::make_unique<Gear5>();
}

// The laws other than Gonthier's take one constant e per pair, and the history friction belongs to
// liggghts-hertz alone (it needs that law's beta); anything else is a set-up error.
void checkLawCombination(const DemSettings& s, const PairTable& table) {
  const char* law = normalLawName(s.normalLaw);
  if (s.normalLaw == NormalLaw::LiggghtsHertz && s.friction != FrictionModel::History &&
      s.friction != FrictionModel::None)
    throw InputError("the liggghts-hertz normal law comes with its own tangential model (history); "
                     "sliding or sticking friction cannot be combined with it");
  if (s.friction == FrictionModel::History && s.normalLaw != NormalLaw::LiggghtsHertz)
    throw InputError(
        std::string("the history friction model belongs to the liggghts-hertz normal law, not ") + law);
  if (!lawsCombine(s.normalLaw, s.friction))
    throw InputError(std::string("the ") + law + " normal law cannot be combined with this friction model");
  if (s.normalLaw == NormalLaw::Gonthier) return;
  for (int a = 0; a <= table.wallIndex(); ++a)
    for (int b = 0; b <= table.wallIndex(); ++b)
      if (!table.get(a, b).restitution->isConstant())
        throw InputError(std::string("the ") + law +
                         " normal law takes a constant restitution per pair, got " +
                         table.get(a, b).restitution->describe());
}

// The settings as the run uses them: checked, and the skin resolved (0 picks 0.1 x the smallest radius).
DemSettings resolved(DemSettings s, const ParticleSet& particles, const PairTable& table) {
  checkLawCombination(s, table);
  if (particles.size() == 0) throw InputError("a simulation needs at least one particle");
  double rMin = std::numeric_limits<double>::max();
  for (double r : particles.radius) rMin = std::min(rMin, r);
  if (s.skin <= 0.0) s.skin = 0.1 * rMin;
  return s;
}

} // namespace

DemSystem::DemSystem(ParticleSet particles, PairTable table, ContainerWalls walls, SineMotion motion,
                     DemSettings settings, double startTime)
    : particles_(std::move(particles)), table_(std::move(table)), walls_(std::move(walls)), motion_(motion),
      settings_(resolved(settings, particles_, table_)), rotation_(settings.friction != FrictionModel::None),
      integrator_(makeIntegrator(settings.integrator)), guards_(settings_.maxOverlapRatio, settings_.dt),
      pairs_(particles_, table_, settings_, guards_),
      wallForces_(particles_, table_, walls_, settings_, guards_, pairs_.uniformSpheres(),
                  motion.position(startTime)),
      pose_{motion.position(startTime), Vec3::Zero()}, time_(startTime) {
  const std::size_t n = particles_.size();
  double rMax = 0.0;
  for (double r : particles_.radius) rMax = std::max(rMax, r);
  weight_.resize(n);
  for (std::size_t i = 0; i < n; ++i) weight_[i] = particles_.mass[i] * settings_.gravity;

  // The broadphase works in the lab frame: the world box is the container's sweep plus a margin.
  const Vec3 sweep = motion_.amplitude() * motion_.direction().cwiseAbs();
  const Vec3 margin = Vec3::Constant(2.0 * rMax + 2.0 * settings_.skin);
  const Aabb bounds = walls_.bounds();
  broadphase_ = std::make_unique<Broadphase>(particles_.radius, Vec3(bounds.lower - sweep - margin),
                                             Vec3(bounds.upper + sweep + margin), settings_.skin);
  if (settings_.threads > 1 && static_cast<long>(n) >= settings_.parallelMinParticles) {
    pool_ = std::make_unique<WorkerPool>(settings_.threads);
    integrator_->setPool(pool_.get());
    broadphase_->setPool(pool_.get());
  }

  // Forces of the initial state seed the integrator's history; they are not part of any energy window.
  const EnergyTotals saved = totals_;
  computeForcesDispatch(time_);
  totals_ = saved;
  integrator_->initialize(particles_, settings_.dt, rotation_);
}

DemSystem::~DemSystem() = default;

long DemSystem::broadphaseRebuilds() const {
  return broadphase_->rebuilds();
}

double DemSystem::wallOverlap(int i, int w) const {
  return wallForces_.boxOverlap(i, w, pose_.origin);
}

long DemSystem::meshQueries() const {
  return wallForces_.meshQueries();
}

int DemSystem::threads() const {
  return pool_ ? pool_->threads() : 1;
}

EnergyState DemSystem::energyState() const {
  return measureEnergyState(particles_, pairs_, wallForces_, walls_.isMesh(), settings_, pose_.origin);
}

void DemSystem::step() {
  integrator_->predict(particles_);
  advance(false);
}

void DemSystem::advance(bool predictNext) {
  const double tNext = time_ + settings_.dt;
  computeForcesDispatch(tNext);
  if (predictNext)
    integrator_->correctAndPredict(particles_);
  else
    integrator_->correct(particles_);
  time_ = tNext;
  ++steps_;
  // After correctAndPredict the predicted positions: a NaN in the corrected ones reaches them.
  guards_.checkFinite(pool_.get(), particles_.x, time_, steps_);
}

void DemSystem::computeForcesDispatch(double t) {
  withLaws(settings_.normalLaw, settings_.friction,
           [&]<NormalLaw N, FrictionModel F>() { computeForces<N, F>(t); });
}

bool DemSystem::refreshPairs() {
  if (!broadphase_->update(particles_.x) && !pairs_.contacts().empty()) return false;
  pairs_.merge(broadphase_->pairs());
  scaleDampingCaps();
  return true;
}

// The contacts each sphere may meet until the next rebuild set its caps (DampingCaps.h).
void DemSystem::scaleDampingCaps() {
  neighbours_.assign(particles_.size(), 0);
  pairs_.countNeighbours(neighbours_);
  wallForces_.countContacts(neighbours_);
  pairs_.scaleCaps(neighbours_, settings_.dt);
  wallForces_.scaleCaps(neighbours_, settings_.dt);
}

void DemSystem::initForces(std::size_t begin, std::size_t end) {
  ParticleSet& p = particles_;
  const bool spin = rotation_;
  std::copy(weight_.begin() + static_cast<std::ptrdiff_t>(begin),
            weight_.begin() + static_cast<std::ptrdiff_t>(end),
            p.force.begin() + static_cast<std::ptrdiff_t>(begin));
  if (spin)
    std::fill(p.torque.begin() + static_cast<std::ptrdiff_t>(begin),
              p.torque.begin() + static_cast<std::ptrdiff_t>(end), Vec3::Zero());
  if (settings_.settlingDrag > 0.0) {
    const double c = settings_.settlingDrag;
    for (std::size_t i = begin; i < end; ++i) {
      p.force[i] -= c * p.mass[i] * p.v[i];
      if (spin) p.torque[i] -= c * p.inertia[i] * p.w[i];
    }
  }
}

template <NormalLaw N, FrictionModel F> void DemSystem::parallelForces(double t, ContactSums& total) {
  ParticleSet& p = particles_;
  const std::size_t n = p.size();
  const std::size_t pairChunks = chunkCount(pairs_.hot().size(), kPairChunk);
  const std::size_t particleChunks = chunkCount(n, kParticleChunk);
  chunkSums_.assign(pairChunks + particleChunks, ContactSums{});
  const PairSlots slots = segments_.slots();

  // Each segment: its particles start from their weight, then its pair chunks in order.
  auto segmentTask = [&](int s) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t seg = static_cast<std::size_t>(s);
    initForces(segments_.particleBegin(seg), segments_.particleBegin(seg + 1));
    for (std::size_t c = segments_.pairChunkBegin(seg); c < segments_.pairChunkBegin(seg + 1); ++c) {
      // Summed on the stack and stored once: neighbouring chunks' sums share cache lines (writing
      // chunkSums_ per contact made the threaded loop slower than the serial one).
      ContactSums sums;
      pairs_.segmentChunk<N, F>(c, t, sums, slots);
      chunkSums_[c] = sums;
    }
    segments_.addSeconds(seg,
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  // A pair's failure ends its segment; the pool reports the lowest segment's, which is the first failing
  // pair in pair order, as in the serial loop.
  pool_->run(static_cast<int>(segments_.segments()), segmentTask);

  // Then, in fixed chunks of particles, the deferred particles' slots in pair order, and every particle's
  // analytic walls (the serial loop's order).
  const bool mesh = walls_.isMesh();
  auto particleTask = [&](int c) {
    const std::size_t chunk = static_cast<std::size_t>(c);
    segments_.sumDeferred<F != FrictionModel::None, shortLever<N>>(chunk, p.force.data(), p.torque.data(),
                                                                   p.radius.data());
    if (!mesh) {
      const std::size_t begin = chunk * kParticleChunk;
      ContactSums sums; // as in segmentTask
      wallForces_.analytic<N, F>(t, begin, std::min(n, begin + kParticleChunk), pose_, sums);
      chunkSums_[pairChunks + chunk] = sums;
    }
  };
  pool_->run(static_cast<int>(particleChunks), particleTask);
  for (const ContactSums& s : chunkSums_) add(total, s);
  segments_.balance();
}

template <NormalLaw N, FrictionModel F> void DemSystem::computeForces(double t) {
  const std::size_t n = particles_.size();
  // The container's pose for this evaluation, once: every wall loop (and chunk) reads it.
  wallSpeed_ = motion_.speed(t);
  pose_.velocity = wallSpeed_ * motion_.direction(); // motion_.velocity(t)
  if (settings_.containerPath == ContainerPath::VelocitySteps) {
    // One advance per step (t = time() + dt); the initial evaluation (t = time()) keeps the start position.
    if (t != time_) pose_.origin += settings_.dt * pose_.velocity;
  } else {
    pose_.origin = motion_.position(t);
  }
  const bool rebuilt = refreshPairs();
  ContactSums total;
  if (pool_) {
    if (rebuilt)
      segments_.rebuild(pairs_, n, pool_->threads(), settings_.normalLaw == NormalLaw::LiggghtsHertz);
    parallelForces<N, F>(t, total);
  } else {
    initForces(0, n);
    pairs_.serial<N, F>(t, total);
    if (!walls_.isMesh()) {
      for (std::size_t begin = 0; begin < n; begin += kParticleChunk) {
        ContactSums sums;
        wallForces_.analytic<N, F>(t, begin, std::min(n, begin + kParticleChunk), pose_, sums);
        add(total, sums);
      }
    }
  }
  if (walls_.isMesh()) {
    ContactSums sums;
    wallForces_.mesh<N, F>(t, steps_, pose_, sums);
    add(total, sums);
  }
  const double dt = settings_.dt;
  const double wallPower = total.bed.dot(pose_.velocity);
  bedForce_ = total.bed;
  totals_.containerWork += wallPower * dt;
  totals_.normalDissipation += total.normalPower * dt;
  totals_.frictionWork += total.frictionPower * dt;
  totals_.normalCapDeficit += total.caps.normalDeficit * dt;
  totals_.frictionCapDeficit += total.caps.frictionDeficit * dt;
  contactEvaluations_ += total.evaluations;
  dampingCaps_ += total.caps.normal;
  frictionCaps_ += total.caps.friction;
}

} // namespace pdamp
