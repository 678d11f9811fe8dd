#include "engine/system/DemSystem.h"

#include "engine/collision/Broadphase.h"
#include "engine/collision/MeshWallQuery.h"
#include "core/Lanes.h"
#include "engine/contact/GonthierLaw.h"
#include "engine/contact/HistoryFriction.h"
#include "core/ChunkedAny.h"
#include "core/Errors.h"
#include "core/WorkerPool.h"
#include "engine/integrator/Gear5.h"
#include "engine/integrator/VelocityVerlet.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>
#include <type_traits>

namespace pdamp {

namespace {

// The analytic wall kinds, as analyticWallForces sees them: all overlaps of one particle, and wall normals.
// A box without compartments also gives the overlaps of kLanes particles at once (`blockOverlaps`), with the
// arithmetic of BoxWalls::overlaps in lanes, and which walls each of them touches: the scalar tests and the
// bit assembly of one particle at a time cost more than a tenth of the step of a 58-sphere bed.
struct BoxEval {
  static constexpr int kWallCount = BoxWalls::kWallCount;
  const BoxWalls* boxes;
  const int* compartment;
  bool single = false; // one box: blockOverlaps applies
  void eval(std::size_t i, const Vec3& p, double r, double (&out)[kWallCount]) const {
    boxes[compartment[i]].overlaps(p, r, out);
  }
  static Vec3 normal(int w) { return BoxWalls::inwardNormal(w); }
  // Particles x[0 .. kLanes) of radii r[..], container at c0: their overlaps with wall w in out[w], and in
  // lane l of the result, bit w set where particle l touches wall w (overlap > 0 or NaN).
  lanes::Bits blockOverlaps(const Vec3* x, const double* r, const Vec3& c0,
                            lanes::Real (&out)[kWallCount]) const {
    using lanes::Real;
    const BoxWalls& b = boxes[0];
    const Real radius = lanes::gather([&](int l) { return r[l]; });
    lanes::Bits touching{};
    for (int a = 0; a < 3; ++a) {
      const Real p = lanes::gather([&](int l) { return x[l][a]; }) - c0[a]; // x[i] - c0
      const Real q = p - b.centre[a];
      out[2 * a] = radius - (q + b.half[a]);
      out[2 * a + 1] = radius - (b.half[a] - q);
      touching |= lanes::Bits(~(out[2 * a] <= 0.0)) & (std::uint64_t{1} << (2 * a));
      touching |= lanes::Bits(~(out[2 * a + 1] <= 0.0)) & (std::uint64_t{1} << (2 * a + 1));
    }
    return touching;
  }
};
struct CylinderEval {
  static constexpr int kWallCount = CylinderWalls::kWallCount;
  CylinderWalls c;
  Vec3 curvedNormal; // of the particle last evaluated
  void eval(std::size_t, const Vec3& p, double r, double (&out)[kWallCount]) {
    c.overlaps(p, r, out, curvedNormal);
  }
  Vec3 normal(int w) const { return w == 0 ? curvedNormal : c.capNormal(w); }
};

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
  if (s.normalLaw == NormalLaw::Gonthier) return;
  for (int a = 0; a <= table.wallIndex(); ++a)
    for (int b = 0; b <= table.wallIndex(); ++b)
      if (!table.get(a, b).restitution->isConstant())
        throw InputError(std::string("the ") + law +
                         " normal law takes a constant restitution per pair, got " +
                         table.get(a, b).restitution->describe());
}

} // namespace

DemSystem::DemSystem(ParticleSet particles, PairTable table, ContainerWalls walls, SineMotion motion,
                     DemSettings settings, double startTime)
    : particles_(std::move(particles)), table_(std::move(table)), walls_(std::move(walls)), motion_(motion),
      settings_(settings), rotation_(settings.friction != FrictionModel::None),
      integrator_(makeIntegrator(settings.integrator)), wallOrigin_(motion.position(startTime)),
      time_(startTime) {
  checkLawCombination(settings_, table_);
  const std::size_t n = particles_.size();
  double rMin = std::numeric_limits<double>::max(), rMax = 0.0;
  for (double r : particles_.radius) {
    rMin = std::min(rMin, r);
    rMax = std::max(rMax, r);
  }
  if (n == 0) throw InputError("a simulation needs at least one particle");
  if (settings_.skin <= 0.0) settings_.skin = 0.1 * rMin;
  weight_.resize(n);
  for (std::size_t i = 0; i < n; ++i) weight_[i] = particles_.mass[i] * settings_.gravity;

  // The broadphase works in the lab frame: the world box is the container's sweep plus a margin.
  const Vec3 sweep = motion_.amplitude() * motion_.direction().cwiseAbs();
  const Vec3 margin = Vec3::Constant(2.0 * rMax + 2.0 * settings_.skin);
  const Aabb bounds = walls_.bounds();
  broadphase_ = std::make_unique<Broadphase>(particles_.radius, Vec3(bounds.lower - sweep - margin),
                                             Vec3(bounds.upper + sweep + margin), settings_.skin);

  if (walls_.isMesh()) {
    meshQuery_ = std::make_unique<MeshWallQuery>(walls_.triangles(), particles_.radius, settings_.skin);
    meshHistory_.resize(n);
    escapeBounds_ = bounds;
    escapeBounds_.lower -= Vec3::Constant(rMax);
    escapeBounds_.upper += Vec3::Constant(rMax);
  } else {
    wallContacts_.assign(n * ContainerWalls::kMaxAnalyticWalls, ContactHistory{});
    wallMask_.assign(n, 0);
  }
  // Sphere kinds: equal material, radius and mass give bit-identical pair constants (pairKind).
  {
    std::map<std::tuple<int, double, double>, int> kinds;
    sphereKind_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      sphereKind_[i] = kinds
                           .try_emplace({particles_.material[i], particles_.radius[i], particles_.mass[i]},
                                        static_cast<int>(kinds.size()))
                           .first->second;
    uniformSpheres_ = kinds.size() <= 1;
  }
  compartment_.assign(n, 0);
  const Vec3 c0 = motion_.position(time_);
  for (std::size_t i = 0; i < n; ++i) compartment_[i] = walls_.compartmentOf(particles_.x[i] - c0);
  wallLaw_.resize(n);
  wallKt_.resize(n);
  wallMt_.resize(n);
  wallMaxDamping_.resize(n);
  wallFrictionCap_.resize(n);
  const int wall = table_.wallIndex();
  for (std::size_t i = 0; i < n; ++i) {
    const PairProperties& pp = table_.get(particles_.material[i], wall);
    const double sr = std::sqrt(particles_.radius[i]); // R* = r_i against a flat wall
    // R* = r and m* = m: a wall has infinite radius and mass (as LIGGGHTS' mesh walls).
    wallLaw_[i] = normalLawCoefficients(settings_.normalLaw, pp.eStar, pp.gStar, particles_.radius[i],
                                        particles_.mass[i], pp.restitution->restitution(1.0),
                                        settings_.linearReferenceSpeed);
    wallKt_[i] = 8.0 * pp.gStar * sr;
    wallMt_[i] = 2.0 / 7.0 * particles_.mass[i]; // the damping caps: scaleDampingCaps, at the first rebuild
  }

  prefetchPartners_ = n >= kPrefetchMinParticles;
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
  const std::size_t k = static_cast<std::size_t>(i);
  const Vec3 p = particles_.x[k] - wallOrigin_;
  return walls_.boxes()[static_cast<std::size_t>(compartment_[k])].overlap(w, p, particles_.radius[k]);
}

long DemSystem::meshQueries() const {
  return meshQuery_ ? static_cast<long>(meshQuery_->queries()) : 0L;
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
  checkFinite(); // after correctAndPredict the predicted positions: a NaN in the corrected ones reaches them
}

void DemSystem::computeForcesDispatch(double t) {
  switch (settings_.normalLaw) {
  case NormalLaw::Gonthier:
    dispatchFriction<NormalLaw::Gonthier>(t);
    break;
  case NormalLaw::Linear:
    dispatchFriction<NormalLaw::Linear>(t);
    break;
  case NormalLaw::LiggghtsHertz: // checkLawCombination allows only its own history model, or none
    if (settings_.friction == FrictionModel::None)
      computeForces<NormalLaw::LiggghtsHertz, FrictionModel::None>(t);
    else
      computeForces<NormalLaw::LiggghtsHertz, FrictionModel::History>(t);
    break;
  }
}

template <NormalLaw N> void DemSystem::dispatchFriction(double t) {
  switch (settings_.friction) {
  case FrictionModel::None:
    computeForces<N, FrictionModel::None>(t);
    break;
  case FrictionModel::Sliding:
    computeForces<N, FrictionModel::Sliding>(t);
    break;
  case FrictionModel::Sticking:
  case FrictionModel::History: // refused by checkLawCombination
    computeForces<N, FrictionModel::Sticking>(t);
    break;
  }
}

bool DemSystem::refreshPairs() {
  if (!broadphase_->update(particles_.x) && !pairs_.empty()) return false;
  // Merge the new sorted candidate list with the old one so that contact histories survive a rebuild.
  const auto candidates = broadphase_->pairs();
  std::vector<PairContact> next;
  next.reserve(candidates.size());
  std::size_t old = 0;
  for (const auto& [i, j] : candidates) {
    while (old < pairs_.size() && std::make_pair(pairs_[old].i, pairs_[old].j) < std::make_pair(i, j)) ++old;
    if (old < pairs_.size() && pairs_[old].i == i && pairs_[old].j == j) {
      next.push_back(pairs_[old]);
      continue;
    }
    PairContact c;
    c.i = i;
    c.j = j;
    c.kind = pairKind(i, j);
    next.push_back(c);
  }
  pairs_.swap(next);
  scaleDampingCaps();
  hot_.resize(pairs_.size());
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const PairContact& c = pairs_[k];
    const double rSum = pairKinds_[static_cast<std::size_t>(c.kind)].rSum;
    hot_[k] = {c.i, c.j, rSum * rSum, c.h.touching, c.kind};
  }
  return true;
}

namespace {
// Contacts per sphere up to which the per-contact damping caps hold as they are. A sphere with z capped
// contacts sees z dampers on its translation and, for friction, on its rotation (r^2 / I = 2.5 / m), and its
// neighbours' share through the contacts: the largest mass-normalised damping rate of the bed is about
// 2 z times one contact's share. With the caps at 0.1 per contact (kDampingStability, kFrictionStability,
// on m* = m/2 and m_t = m/7) that is 0.07 z per step for friction, and Gear's corrector is stable below
// 0.16 (physics-reference 4.5): z up to 2.
constexpr double kCapNeighbours = 2.0;
} // namespace

// The damping caps keep one contact's damping (the Gonthier dashpot, and friction in slow slip, where
// c = tau mu F_N) inside Gear's stable range; a sphere held by z contacts sees their sum (in a packed bed z
// is 6-12), so each contact's caps shrink by kCapNeighbours / z once z exceeds kCapNeighbours. Without it a
// resting 550-sphere bed shaken at 40 Hz, Gamma 1 gained 9 % of its dissipation at dt = t_c/20 and the run
// was stopped. z counts the candidate pairs of the list (touching or within the skin) and the walls touched
// at the rebuild: an upper bound of the contacts until the next rebuild, fixed between rebuilds and computed
// serially, so the caps are the same whatever the thread count. The caps only bind for hard, slow contacts
// and tend to the laws themselves as dt -> 0.
void DemSystem::scaleDampingCaps() {
  const std::size_t n = particles_.size();
  neighbours_.assign(n, 0);
  for (const PairContact& c : pairs_) {
    ++neighbours_[static_cast<std::size_t>(c.i)];
    ++neighbours_[static_cast<std::size_t>(c.j)];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (walls_.isMesh())
      neighbours_[i] += static_cast<int>(meshHistory_[i].size());
    else
      neighbours_[i] += std::popcount(static_cast<unsigned>(wallMask_[i]));
  }
  auto share = [](int z) { return z > kCapNeighbours ? kCapNeighbours / z : 1.0; };
  const double dt = settings_.dt;
  for (PairContact& c : pairs_) {
    const double s = share(
        std::max(neighbours_[static_cast<std::size_t>(c.i)], neighbours_[static_cast<std::size_t>(c.j)]));
    const PairConstants& k = pairKinds_[static_cast<std::size_t>(c.kind)];
    c.maxDamping = kDampingStability / dt * k.mStar * s;
    c.frictionCap = kFrictionStability / dt * k.tangentialMass * s;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double s = share(neighbours_[i]);
    wallMaxDamping_[i] = kDampingStability / dt * particles_.mass[i] * s;
    wallFrictionCap_[i] = kFrictionStability / dt * wallMt_[i] * s;
  }
}

int DemSystem::pairKind(int i, int j) {
  const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
  const std::uint64_t key =
      (static_cast<std::uint64_t>(sphereKind_[a]) << 32) | static_cast<std::uint32_t>(sphereKind_[b]);
  const auto [it, inserted] = pairKindOf_.try_emplace(key, static_cast<int>(pairKinds_.size()));
  if (!inserted) return it->second;
  const PairProperties& pp = table_.get(particles_.material[a], particles_.material[b]);
  const double ri = particles_.radius[a], rj = particles_.radius[b];
  PairConstants c;
  c.rStar = ri * rj / (ri + rj);
  const double mStar = particles_.mass[a] * particles_.mass[b] / (particles_.mass[a] + particles_.mass[b]);
  c.mStar = mStar;
  c.law = normalLawCoefficients(settings_.normalLaw, pp.eStar, pp.gStar, c.rStar, mStar,
                                pp.restitution->restitution(1.0), settings_.linearReferenceSpeed);
  c.ktCoeff = 8.0 * pp.gStar * std::sqrt(c.rStar);
  c.tangentialMass = 2.0 / 7.0 * mStar;
  c.rSum = ri + rj;
  pairKinds_.push_back(c);
  return it->second;
}

// Only Gonthier's damping reads the approach speed after first touch (the other laws take one constant e per
// pair, and the sticking law's damping ratio is set at first touch), so only it re-reads a faster approach.
template <NormalLaw N> constexpr bool raisesApproach = N == NormalLaw::Gonthier;

// The lever arm of a contact for the contact point's velocity and the friction's torque: LIGGGHTS takes the
// distance from the centre to the middle of the overlap, r - delta/2 (surface_model_default.h), so its law
// does here too; pdamp's own laws take r.
template <NormalLaw N> constexpr bool shortLever = N == NormalLaw::LiggghtsHertz;
template <NormalLaw N> inline double leverArm(double r, double overlap) {
  if constexpr (shortLever<N>)
    return r - 0.5 * overlap;
  else
    return r;
}

// A new contact takes its approach speed now. Paper Eq. (12) leaves open what happens when a contact that
// began slowly (a resting bed) is struck hard later: with the first-touch speed kept, its damping would stay
// enormous and unphysical. pdamp treats a faster approach during the contact as a new impact: d_dot_a rises
// to it. A single binary impact only slows down while compressing, so it is unaffected.
template <FrictionModel F>
void DemSystem::updateApproach(ContactHistory& h, double overlapRate, const PairProperties& pp) const {
  const double va = std::max(overlapRate, kApproachSpeedFloor);
  const double factor = pp.restitution->isConstant() ? pp.constantFactor : pp.restitution->gonthierFactor(va);
  h.approachSpeed = va;
  h.damping = factor / va;
  if constexpr (F == FrictionModel::Sticking) {
    if (!h.touching) h.zetaT = dashpotZeta(pp.restitution->restitution(va));
  }
  h.touching = true;
}

// A spring that lets go loses what it held: it leaves the stored energy, and the ledger counts it as
// dissipated (EnergyLedger.h).
template <FrictionModel F> void DemSystem::release(ContactHistory& h) const {
  h.touching = false;
  if constexpr (hasSpring(F)) h.spring = SpringState{};
}

// Friction of one contact (sliding or sticking law), the force on body i; adds the dissipated power.
template <FrictionModel F>
inline Vec3 DemSystem::tangentialForce(ContactHistory& h, const Vec3& nrm, const Vec3& vRel, double fn,
                                       double overlap, double ktCoeff, double tangentialMass,
                                       double frictionCap, double historyDamping,
                                       double& frictionPower) const {
  const Vec3 vt = vRel - vRel.dot(nrm) * nrm;
  if constexpr (F == FrictionModel::Sliding) {
    return slidingFriction(vt, fn, settings_.mu, settings_.tau, frictionCap, frictionPower);
  } else if constexpr (F == FrictionModel::History) {
    const double root = std::sqrt(overlap);
    return historyFriction(h.spring, nrm, vt, fn, settings_.mu, ktCoeff * root,
                           historyDamping * std::sqrt(root), settings_.dt, frictionPower);
  } else {
    const double kt = ktCoeff * std::sqrt(overlap);
    const double ct = 2.0 * h.zetaT * std::sqrt(tangentialMass * kt);
    return stickingFriction(h.spring, nrm, vt, fn, settings_.mu, kt, ct, settings_.dt, frictionPower);
  }
}

namespace {
// Fixed chunk sizes of the parallel loops (and of the ledger's partial sums in both loops): they depend on
// the bed alone, never on the thread count.
constexpr std::size_t kPairChunk = 4096;
constexpr std::size_t kParticleChunk = 1024;
constexpr int kBalanceEvaluations = 8; // force evaluations between moves of the threads' segment edges

std::size_t chunkCount(std::size_t n, std::size_t chunk) {
  return (n + chunk - 1) / chunk;
}

template <class Sums> void add(Sums& to, const Sums& part) {
  to.bed += part.bed;
  to.normalPower += part.normalPower;
  to.frictionPower += part.frictionPower;
  to.evaluations += part.evaluations;
  to.caps += part.caps;
}
} // namespace

int DemSystem::threads() const {
  return pool_ ? pool_->threads() : 1;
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

// Particle-particle contacts. n points from j to i; the contact point moves with
// v_rel = v_i - v_j - (r_i w_i + r_j w_j) x n (physics-reference 3.1).
struct DemSystem::LaneGroup {
  int count = 0;
  std::size_t k[lanes::kLanes];
  int i[lanes::kLanes], j[lanes::kLanes], kind[lanes::kLanes]; // from the HotPair, not pairs_[k]
  Vec3 d[lanes::kLanes];                                       // x_i - x_j
  double dist2[lanes::kLanes];
};

struct DemSystem::WallGroup {
  int count = 0;
  std::size_t i[lanes::kLanes];
  int wall[lanes::kLanes];
  ContactHistory* c[lanes::kLanes];
  Vec3 n[lanes::kLanes]; // inward wall normal
  double overlap[lanes::kLanes];
};

template <NormalLaw N, FrictionModel F, class Emit, class Skip>
void DemSystem::pairRange(std::size_t begin, std::size_t end, double t, WallSums& sums, Emit& emit,
                          Skip& skip) {
  const Vec3* __restrict x = particles_.x.data();
  const Vec3* v = particles_.v.data();
  const Vec3* w = particles_.w.data();
  const Vec3* force = particles_.force.data();
  const Vec3* torque = particles_.torque.data();
  HotPair* __restrict hot = hot_.data();
  PairContact* __restrict pairs = pairs_.data();
  LaneGroup g;
  for (std::size_t k = begin; k < end; ++k) {
    HotPair& hp = hot[k];
    const Vec3 d = x[hp.i] - x[hp.j];
    const double dist2 = d.squaredNorm();
    if (dist2 >= hp.rSum2) {
      if (hp.touching) {
        hp.touching = false;
        release<F>(pairs[k].h);
      }
      skip(k);
      continue;
    }
    hp.touching = true;
    if (prefetchPartners_) {
      // What the lanes will gather and scatter for this pair, asked for while the group fills: in a large
      // bed sphere j lies a layer of spheres away from i in the arrays, beyond the caches.
      const std::size_t j = static_cast<std::size_t>(hp.j);
      __builtin_prefetch(&v[j]);
      __builtin_prefetch(&w[j]);
      __builtin_prefetch(&force[j], 1);
      __builtin_prefetch(&torque[j], 1);
      __builtin_prefetch(&pairs[k]);
    }
    g.k[g.count] = k;
    g.i[g.count] = hp.i;
    g.j[g.count] = hp.j;
    g.kind[g.count] = hp.kind;
    g.d[g.count] = d;
    g.dist2[g.count] = dist2;
    if (++g.count == lanes::kLanes) {
      pairLanes<N, F>(g, t, sums, emit);
      g.count = 0;
    }
  }
  if (g.count > 0) pairLanes<N, F>(g, t, sums, emit);
}

// Normal law N in lanes (NormalLaws.h, GonthierLaw.h): the force, its dissipated power and, for Gonthier,
// which lanes had their damping capped.
template <NormalLaw N>
void DemSystem::normalLanes(const lanes::Real& lawK, const lanes::Real& lawDamping,
                            const lanes::Real& overlap, const lanes::Real& overlapRate,
                            const lanes::Real& damping, const lanes::Real& maxDamping, lanes::Real& fn,
                            lanes::Real& normalPower, lanes::Mask& capped) {
  using lanes::Real;
  if constexpr (N == NormalLaw::Gonthier) {
    const Real elastic = lawK * overlap * lanes::sqrt(overlap);
    Real c = elastic * damping;
    capped = c > maxDamping;
    c = lanes::select(capped, maxDamping, c);
    fn = elastic + c * overlapRate;
    fn = lanes::select(fn < 0.0, lanes::splat(0.0), fn);
    normalPower = (fn - elastic) * overlapRate;
  } else if constexpr (N == NormalLaw::LiggghtsHertz) {
    const Real root = lanes::sqrt(overlap);
    const Real elastic = lawK * overlap * root;
    const Real viscous = lawDamping * lanes::sqrt(root) * overlapRate;
    fn = elastic + viscous;
    normalPower = viscous * overlapRate;
  } else {
    const Real elastic = lawK * overlap;
    const Real viscous = lawDamping * overlapRate;
    fn = elastic + viscous;
    normalPower = viscous * overlapRate;
  }
}

// Sliding friction (FrictionLaws.h, slidingFriction) in lanes: adds F_t to f, sets n x F_t and the power.
inline void DemSystem::slidingLanes(const lanes::Vec& vRel, const lanes::Vec& nrm, const lanes::Real& fn,
                                    const lanes::Real& frictionCap, lanes::Vec& f, lanes::Vec& nxf,
                                    lanes::Real& frictionPower) const {
  using lanes::Real;
  const lanes::Vec vt = vRel - lanes::dot(vRel, nrm) * nrm;
  const Real speed2 = lanes::dot(vt, vt);
  const lanes::Mask none = (speed2 < 1e-28) | (fn <= 0.0);
  const Real speed = lanes::sqrt(speed2);
  const Real muFn = settings_.mu * fn;
  const Real tauEff =
      lanes::select(settings_.tau * muFn > frictionCap, frictionCap / muFn, lanes::splat(settings_.tau));
  const Real magnitude = muFn * lanes::tanh(tauEff * speed);
  frictionPower = lanes::select(none, lanes::splat(0.0), magnitude * speed);
  const Real scale = -magnitude / speed;
  const lanes::Vec ft = {lanes::select(none, lanes::splat(0.0), scale * vt.x),
                         lanes::select(none, lanes::splat(0.0), scale * vt.y),
                         lanes::select(none, lanes::splat(0.0), scale * vt.z)};
  f = f + ft;
  nxf = lanes::cross(nrm, ft); // the torque on a sphere is -r n x F_t (physics-reference 3.1)
}

// LIGGGHTS' tangential history model (HistoryFriction.h, historyFriction) in lanes: each lane's spring is
// read from and written back to springs[l] (lanes below `count` only); adds F_t to f, sets n x F_t and the
// power. Both branches of the Coulomb test are computed and one kept (at mu = 0.1 most contacts of a shaken
// bed slide).
inline void DemSystem::historyLanes(SpringState* const (&springs)[lanes::kLanes], int count,
                                    const lanes::Vec& vRel, const lanes::Vec& nrm, const lanes::Real& fn,
                                    const lanes::Real& overlap, const lanes::Real& ktCoeff,
                                    const lanes::Real& historyDamping, lanes::Vec& f, lanes::Vec& nxf,
                                    lanes::Real& frictionPower) const {
  using lanes::kLanes;
  using lanes::Real;
  const double dt = settings_.dt;
  const Real root = lanes::sqrt(overlap);
  const Real kt = ktCoeff * root;
  const Real gammat = historyDamping * lanes::sqrt(root);
  const lanes::Vec vt = vRel - lanes::dot(vRel, nrm) * nrm;
  lanes::Vec xi = lanes::gatherVec([&](int l) -> const Vec3& { return springs[l]->xi; });
  xi = xi + lanes::splat(dt) * vt;
  xi = xi - lanes::dot(xi, nrm) * nrm;
  const lanes::Vec spring = (-kt) * xi; // -kt xi, as the scalar law's -kt * xi
  const Real springForce = kt * lanes::sqrt(lanes::dot(xi, xi));
  const Real limit = settings_.mu * lanes::abs(fn);
  const lanes::Mask slides = springForce > limit;
  const Real shrink = limit / springForce;
  const lanes::Vec slid = shrink * spring;
  const lanes::Vec stuck = spring - gammat * vt;
  const lanes::Vec ft = {lanes::select(slides, slid.x, stuck.x), lanes::select(slides, slid.y, stuck.y),
                         lanes::select(slides, slid.z, stuck.z)};
  xi = {lanes::select(slides, shrink * xi.x, xi.x), lanes::select(slides, shrink * xi.y, xi.y),
        lanes::select(slides, shrink * xi.z, xi.z)};
  frictionPower = -lanes::dot(ft, vt); // the work against the relative motion (SpringState)
  for (int l = 0; l < count; ++l) springs[l]->xi = Vec3(xi.x[l], xi.y[l], xi.z[l]);
  f = f + ft;
  nxf = lanes::cross(nrm, ft);
}

// The laws of one group of contacts (pairs or walls) in lanes: the normal law, then the sliding or the
// history friction (the sticking spring runs lane by lane in the callers).
template <NormalLaw N, FrictionModel F>
inline DemSystem::LaneForces DemSystem::laneForces(const LaneLaw& law, int count, const lanes::Vec& vRel,
                                                   const lanes::Vec& nrm, const lanes::Real& overlap,
                                                   const lanes::Real& overlapRate) const {
  LaneForces r; // filled here field by field: zeroing it whole (640 bytes at 8 lanes) cost a memset call
  if constexpr (N != NormalLaw::Gonthier) r.capped = lanes::Mask{};
  if constexpr (F != FrictionModel::History) { // the sliding law sets them only when mu > 0
    r.frictionPower = lanes::Real{};
    r.nxf = {lanes::Real{}, lanes::Real{}, lanes::Real{}};
  }
  normalLanes<N>(law.k, law.damping, overlap, overlapRate, law.gonthierDamping, law.maxDamping, r.fn,
                 r.normalPower, r.capped);
  r.f = r.fn * nrm;
  if constexpr (F == FrictionModel::Sliding) {
    if (settings_.mu > 0.0) slidingLanes(vRel, nrm, r.fn, law.frictionCap, r.f, r.nxf, r.frictionPower);
  } else if constexpr (F == FrictionModel::History) {
    historyLanes(law.springs, count, vRel, nrm, r.fn, overlap, law.ktCoeff, law.historyDamping, r.f, r.nxf,
                 r.frictionPower);
  }
  return r;
}

// The contact forces of one group: geometry, normal law and sliding friction in lanes (core/Lanes.h), the
// rare history updates, the spring laws and the sums lane by lane in pair order. Unused lanes repeat lane 0
// and are discarded.
template <NormalLaw N, FrictionModel F, class Emit>
void DemSystem::pairLanes(LaneGroup& g, double t, WallSums& sums, Emit& emit) {
  using lanes::kLanes;
  using lanes::Real;
  const Vec3* __restrict v = particles_.v.data();
  const Vec3* __restrict w = particles_.w.data();
  const double* __restrict radius = particles_.radius.data();
  PairContact* __restrict pairs = pairs_.data();
  const PairConstants* __restrict kinds = pairKinds_.data();
  const int count = g.count;
  for (int l = count; l < kLanes; ++l) {
    g.k[l] = g.k[0];
    g.i[l] = g.i[0];
    g.j[l] = g.j[0];
    g.kind[l] = g.kind[0];
    g.d[l] = g.d[0];
    g.dist2[l] = g.dist2[0];
  }
  // The geometry and velocities in registers (lanes::gather): filled lane by lane in memory, the vectors
  // were read back whole before the lane stores had retired, and that stall was a tenth of this function.
  auto atI = [&](const Vec3* a) { return lanes::gatherVec([&](int l) -> const Vec3& { return a[g.i[l]]; }); };
  auto atJ = [&](const Vec3* a) { return lanes::gatherVec([&](int l) -> const Vec3& { return a[g.j[l]]; }); };
  const lanes::Vec d = lanes::gatherVec([&](int l) -> const Vec3& { return g.d[l]; });
  const Real dist2 = lanes::gather([&](int l) { return g.dist2[l]; });
  lanes::Vec vRel = atI(v) - atJ(v);
  lanes::Vec spin, spinSum;
  if constexpr (F != FrictionModel::None) {
    const lanes::Vec wi = atI(w), wj = atJ(w);
    const Real ri =
        uniformSpheres_ ? lanes::splat(radius[g.i[0]]) : lanes::gather([&](int l) { return radius[g.i[l]]; });
    const Real rj = uniformSpheres_ ? ri : lanes::gather([&](int l) { return radius[g.j[l]]; });
    spin = ri * wi + rj * wj;
    if constexpr (shortLever<N>) spinSum = wi + wj;
  }
  // A pair constant in lanes: one value for a bed of one kind of sphere (its only pair kind), else per lane.
  auto perKind = [&](auto get) {
    return uniformSpheres_ ? lanes::splat(get(kinds[g.kind[0]]))
                           : lanes::gather([&](int l) { return get(kinds[g.kind[l]]); });
  };
  const Real rSum = perKind([](const PairConstants& k) { return k.rSum; });
  const Real dist = lanes::sqrt(dist2);
  const lanes::Vec nrm = (1.0 / dist) * d;
  const Real overlap = rSum - dist;
  Real halfOverlap{}; // the lever arms are r - halfOverlap (shortLever), else r
  if constexpr (F != FrictionModel::None && shortLever<N>) {
    halfOverlap = 0.5 * overlap;
    spin = spin - halfOverlap * spinSum; // (r_i - delta/2) w_i + (r_j - delta/2) w_j
  }
  if constexpr (F != FrictionModel::None) vRel = vRel - lanes::cross(spin, nrm);
  const Real overlapRate = -lanes::dot(vRel, nrm);

  // Per contact, in pair order: the overlap guard and the approach speed (Gonthier's damping, e(v)).
  for (int l = 0; l < count; ++l) {
    PairContact& c = pairs[g.k[l]];
    const double rStar = kinds[g.kind[l]].rStar;
    if (overlap[l] > settings_.maxOverlapRatio * rStar) overlapFailure(overlap[l], rStar, c.i, c.j, t);
    if (!c.h.touching || (raisesApproach<N> && overlapRate[l] > c.h.approachSpeed))
      updateApproach<F>(c.h, overlapRate[l],
                        table_.get(particles_.material[static_cast<std::size_t>(c.i)],
                                   particles_.material[static_cast<std::size_t>(c.j)]));
  }
  // The laws' inputs, built in registers (lanes::gather).
  auto contact = [&](int l) -> const PairContact& { return pairs[g.k[l]]; };
  LaneLaw law; // not value-initialised: each law fills the fields it reads (zeroing them all cost a memset)
  law.k = perKind([](const PairConstants& k) { return k.law.k; });
  law.damping = perKind([](const PairConstants& k) { return k.law.damping; });
  if constexpr (N == NormalLaw::Gonthier) {
    law.gonthierDamping = lanes::gather([&](int l) { return contact(l).h.damping; });
    law.maxDamping = lanes::gather([&](int l) { return contact(l).maxDamping; });
  }
  if constexpr (F == FrictionModel::Sliding)
    law.frictionCap = lanes::gather([&](int l) { return contact(l).frictionCap; });
  if constexpr (F == FrictionModel::History) {
    law.ktCoeff = perKind([](const PairConstants& k) { return k.ktCoeff; });
    law.historyDamping = perKind([](const PairConstants& k) { return k.law.tangentialDamping; });
    for (int l = 0; l < kLanes; ++l) law.springs[l] = &pairs[g.k[l]].h.spring;
  }
  const LaneForces lf = laneForces<N, F>(law, count, vRel, nrm, overlap, overlapRate);
  const Real &fn = lf.fn, &normalPower = lf.normalPower, &frictionPower = lf.frictionPower;
  const lanes::Mask& capped = lf.capped;
  const lanes::Vec &f = lf.f, &nxf = lf.nxf;

  for (int l = 0; l < count; ++l) {
    ++sums.evaluations;
    if constexpr (N == NormalLaw::Gonthier) sums.caps += capped[l] != 0;
    sums.normalPower += normalPower[l];
    Vec3 fi(f.x[l], f.y[l], f.z[l]);
    Vec3 torque(nxf.x[l], nxf.y[l], nxf.z[l]);
    if constexpr (F == FrictionModel::Sliding || F == FrictionModel::History) {
      sums.frictionPower += frictionPower[l];
    } else if constexpr (F == FrictionModel::Sticking) { // the spring law, one contact at a time
      PairContact& c = pairs[g.k[l]];
      const PairConstants& pc = kinds[c.kind];
      const Vec3 n(nrm.x[l], nrm.y[l], nrm.z[l]);
      const Vec3 ft =
          tangentialForce<F>(c.h, n, Vec3(vRel.x[l], vRel.y[l], vRel.z[l]), fn[l], overlap[l], pc.ktCoeff,
                             pc.tangentialMass, c.frictionCap, pc.law.tangentialDamping, sums.frictionPower);
      fi += ft;
      torque = n.cross(ft);
    }
    emit(g.k[l], static_cast<std::size_t>(g.i[l]), static_cast<std::size_t>(g.j[l]), fi, torque,
         halfOverlap[l]);
  }
}

template <NormalLaw N, FrictionModel F> void DemSystem::serialPairForces(double t, WallSums& total) {
  ParticleSet& p = particles_;
  const double* __restrict radius = p.radius.data();
  Vec3* __restrict force = p.force.data();
  Vec3* __restrict torque = p.torque.data();
  auto emit = [&](std::size_t, std::size_t i, std::size_t j, const Vec3& fi, const Vec3& nxf,
                  double halfOverlap) {
    force[i] += fi;
    force[j] -= fi;
    if constexpr (F != FrictionModel::None && shortLever<N>) {
      torque[i] -= (radius[i] - halfOverlap) * nxf;
      torque[j] -= (radius[j] - halfOverlap) * nxf;
    } else if constexpr (F != FrictionModel::None) {
      torque[i] -= radius[i] * nxf;
      torque[j] -= radius[j] * nxf;
    }
  };
  auto skip = [](std::size_t) {};
  const std::size_t pairCount = hot_.size();
  for (std::size_t begin = 0; begin < pairCount; begin += kPairChunk) {
    WallSums sums;
    pairRange<N, F>(begin, std::min(pairCount, begin + kPairChunk), t, sums, emit, skip);
    add(total, sums);
  }
}

template <NormalLaw N, FrictionModel F>
void DemSystem::analyticWalls(double t, std::size_t begin, std::size_t end, WallSums& sums) {
  if (walls_.kind() == ContainerWalls::Kind::Box)
    analyticWallForces<N, F>(BoxEval{walls_.boxes().data(), compartment_.data(), walls_.boxes().size() == 1},
                             t, begin, end, sums);
  else
    analyticWallForces<N, F>(CylinderEval{walls_.cylinderWalls(), Vec3::Zero()}, t, begin, end, sums);
}

// The per-particle index of the pair list for the parallel sums: pairs are sorted by (i, j), so particle p
// meets, in pair order, first the pairs (q, p) with q < p, then its own run (p, r).
void DemSystem::buildPairIndex() {
  const std::size_t n = particles_.size(), m = hot_.size();
  slots_.resize(m);
  if (settings_.normalLaw == NormalLaw::LiggghtsHertz) slotHalfOverlap_.resize(m);
  touching_.resize(m);
  firstBegin_.assign(n + 1, 0);
  secondBegin_.assign(n + 1, 0);
  for (const HotPair& h : hot_) {
    ++firstBegin_[static_cast<std::size_t>(h.i) + 1];
    ++secondBegin_[static_cast<std::size_t>(h.j) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) {
    firstBegin_[i + 1] += firstBegin_[i];
    secondBegin_[i + 1] += secondBegin_[i];
  }
  secondPairs_.resize(m);
  std::vector<int> fill(secondBegin_.begin(), secondBegin_.end() - 1);
  for (std::size_t k = 0; k < m; ++k)
    secondPairs_[static_cast<std::size_t>(fill[static_cast<std::size_t>(hot_[k].j)]++)] = static_cast<int>(k);

  // The segments' edges keep their share of the pair list across rebuilds (the balance found so far); the
  // first plan cuts the list evenly.
  SegmentPlan& plan = plan_;
  const std::size_t pairChunks = chunkCount(m, kPairChunk);
  const std::size_t segments = static_cast<std::size_t>(pool_->threads());
  // The last edge is the chunk count of the list the edges were set for.
  const std::size_t oldChunks = plan.pairChunkBegin.empty() ? 0 : plan.pairChunkBegin.back();
  const bool scale = plan.pairChunkBegin.size() == segments + 1 && oldChunks > 0;
  std::vector<std::size_t> edges(segments + 1);
  for (std::size_t s = 0; s < segments; ++s)
    edges[s] =
        scale ? (plan.pairChunkBegin[s] * pairChunks + oldChunks / 2) / oldChunks : s * pairChunks / segments;
  edges[segments] = pairChunks;
  plan.pairChunkBegin = std::move(edges);
  plan.seconds.assign(segments, 0.0);
  plan.sampled = 0;
  plan.firstPartner.resize(n);
  for (std::size_t q = 0; q < n; ++q)
    plan.firstPartner[q] =
        secondBegin_[q] < secondBegin_[q + 1]
            ? hot_[static_cast<std::size_t>(secondPairs_[static_cast<std::size_t>(secondBegin_[q])])].i
            : static_cast<int>(q);
  assignSegments();
}

// Particle p belongs to the segment in which its own run (p, r) starts. It is summed in its segment, by the
// pairs' direct adds in pair order, unless a pair of it lies in another segment: a pair (q, p) with q of an
// earlier segment, or a run that crosses the segment's end. Those particles are deferred: all their pairs
// go through the slots, added in pair order after every segment has run.
void DemSystem::assignSegments() {
  SegmentPlan& plan = plan_;
  const std::size_t n = particles_.size(), m = hot_.size();
  const std::size_t segments = plan.pairChunkBegin.size() - 1;
  plan.particleBegin.resize(segments + 1);
  for (std::size_t s = 0; s <= segments; ++s) {
    const int pairStart = static_cast<int>(std::min(m, plan.pairChunkBegin[s] * kPairChunk));
    plan.particleBegin[s] =
        s == 0 ? 0
        : s == segments
            ? n
            : static_cast<std::size_t>(std::lower_bound(firstBegin_.begin(),
                                                        firstBegin_.begin() + static_cast<std::ptrdiff_t>(n),
                                                        pairStart) -
                                       firstBegin_.begin());
  }
  plan.deferred.assign(n, 0);
  for (std::size_t s = 0; s < segments; ++s) {
    const int pairEnd = static_cast<int>(std::min(m, plan.pairChunkBegin[s + 1] * kPairChunk));
    for (std::size_t q = plan.particleBegin[s]; q < plan.particleBegin[s + 1]; ++q)
      plan.deferred[q] = static_cast<std::size_t>(plan.firstPartner[q]) < plan.particleBegin[s] ||
                         firstBegin_[q + 1] > pairEnd;
  }
  const std::size_t particleChunks = chunkCount(n, kParticleChunk);
  plan.deferredBegin.assign(particleChunks + 1, 0);
  plan.deferredList.clear();
  for (std::size_t q = 0; q < n; ++q) {
    if (plan.deferred[q]) plan.deferredList.push_back(static_cast<int>(q));
    plan.deferredBegin[q / kParticleChunk + 1] = static_cast<int>(plan.deferredList.size());
  }
}

// Every kBalanceEvaluations evaluations, moves each inner edge one pair chunk towards the segment that
// finished first: the pairs' cost varies through the bed (the bottom of a deep bed touches more), and so
// does the speed of a shared core. Where the edges lie changes no number.
void DemSystem::balanceSegments() {
  SegmentPlan& plan = plan_;
  if (++plan.sampled < kBalanceEvaluations) return;
  const std::size_t segments = plan.pairChunkBegin.size() - 1;
  bool moved = false;
  for (std::size_t s = 1; s < segments; ++s) {
    const double before = plan.seconds[s - 1], after = plan.seconds[s];
    std::size_t& edge = plan.pairChunkBegin[s];
    if (before > 1.05 * after && edge > plan.pairChunkBegin[s - 1] + 1) {
      --edge;
      moved = true;
    } else if (after > 1.05 * before && edge + 1 < plan.pairChunkBegin[s + 1]) {
      ++edge;
      moved = true;
    }
  }
  plan.seconds.assign(segments, 0.0);
  plan.sampled = 0;
  if (moved) assignSegments();
}

template <NormalLaw N, FrictionModel F> void DemSystem::parallelForces(double t, WallSums& total) {
  ParticleSet& p = particles_;
  const std::size_t n = p.size(), pairCount = hot_.size();
  const std::size_t pairChunks = chunkCount(pairCount, kPairChunk);
  const std::size_t particleChunks = chunkCount(n, kParticleChunk);
  chunkSums_.assign(pairChunks + particleChunks, WallSums{});
  const double* __restrict radius = p.radius.data();
  Vec3* __restrict force = p.force.data();
  Vec3* __restrict torque = p.torque.data();
  PairForce* __restrict slots = slots_.data();
  double* __restrict slotHalf = slotHalfOverlap_.data(); // liggghts-hertz only
  unsigned char* __restrict touch = touching_.data();
  const SegmentPlan& plan = plan_;
  const unsigned char* __restrict deferred = plan.deferred.data();
  double* __restrict seconds = plan_.seconds.data();

  // Each segment: its particles start from their weight, then its pair chunks in order. A pair adds its
  // force straight to those of its two particles that the segment sums (the serial loop's adds, in its
  // order) and writes it to its slot if either is deferred.
  auto segmentTask = [&](int s) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t seg = static_cast<std::size_t>(s);
    initForces(plan.particleBegin[seg], plan.particleBegin[seg + 1]);
    auto emit = [&](std::size_t k, std::size_t i, std::size_t j, const Vec3& fi, const Vec3& nxf,
                    double halfOverlap) {
      const bool di = deferred[i], dj = deferred[j];
      if (!di) force[i] += fi;
      if (!dj) force[j] -= fi;
      if constexpr (F != FrictionModel::None && shortLever<N>) {
        if (!di) torque[i] -= (radius[i] - halfOverlap) * nxf;
        if (!dj) torque[j] -= (radius[j] - halfOverlap) * nxf;
      } else if constexpr (F != FrictionModel::None) {
        if (!di) torque[i] -= radius[i] * nxf;
        if (!dj) torque[j] -= radius[j] * nxf;
      }
      if (di || dj) {
        touch[k] = 1;
        slots[k].f = fi;
        if constexpr (F != FrictionModel::None) slots[k].nxf = nxf;
        if constexpr (F != FrictionModel::None && shortLever<N>) slotHalf[k] = halfOverlap;
      }
    };
    auto skip = [&](std::size_t k) { touch[k] = 0; };
    for (std::size_t c = plan.pairChunkBegin[seg]; c < plan.pairChunkBegin[seg + 1]; ++c) {
      const std::size_t begin = c * kPairChunk, end = std::min(pairCount, begin + kPairChunk);
      // Summed on the stack and stored once: neighbouring chunks' sums share cache lines (writing
      // chunkSums_ per contact made the threaded loop slower than the serial one).
      WallSums sums;
      pairRange<N, F>(begin, end, t, sums, emit, skip);
      chunkSums_[c] = sums;
    }
    seconds[seg] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  // A pair's failure ends its segment; the pool reports the lowest segment's, which is the first failing
  // pair in pair order, as in the serial loop.
  pool_->run(static_cast<int>(plan.pairChunkBegin.size() - 1), segmentTask);

  // Then, in fixed chunks of particles, the deferred particles' slots in pair order, and every particle's
  // analytic walls (the serial loop's order).
  const int* __restrict firstBegin = firstBegin_.data();
  const int* __restrict secondBegin = secondBegin_.data();
  const int* __restrict secondPairs = secondPairs_.data();
  const int* __restrict deferredList = plan.deferredList.data();
  const bool mesh = walls_.isMesh();
  // The serial emit's lever arm, for bit-identical torques.
  auto lever = [&](std::size_t i, std::size_t k) {
    if constexpr (shortLever<N>)
      return radius[i] - slotHalf[k];
    else
      return radius[i];
  };
  auto particleTask = [&](int c) {
    const std::size_t chunk = static_cast<std::size_t>(c);
    for (int d = plan.deferredBegin[chunk]; d < plan.deferredBegin[chunk + 1]; ++d) {
      const std::size_t i = static_cast<std::size_t>(deferredList[d]);
      Vec3 f = force[i], tq = torque[i];
      for (int s = secondBegin[i]; s < secondBegin[i + 1]; ++s) {
        const std::size_t k = static_cast<std::size_t>(secondPairs[s]);
        if (!touch[k]) continue;
        f -= slots[k].f;
        if constexpr (F != FrictionModel::None) tq -= lever(i, k) * slots[k].nxf;
      }
      for (int k = firstBegin[i]; k < firstBegin[i + 1]; ++k) {
        if (!touch[k]) continue;
        f += slots[k].f;
        if constexpr (F != FrictionModel::None) tq -= lever(i, static_cast<std::size_t>(k)) * slots[k].nxf;
      }
      force[i] = f;
      if constexpr (F != FrictionModel::None) torque[i] = tq;
    }
    if (!mesh) {
      const std::size_t begin = chunk * kParticleChunk;
      WallSums sums; // as in segmentTask
      analyticWalls<N, F>(t, begin, std::min(n, begin + kParticleChunk), sums);
      chunkSums_[pairChunks + chunk] = sums;
    }
  };
  pool_->run(static_cast<int>(particleChunks), particleTask);
  for (const WallSums& s : chunkSums_) add(total, s);
  balanceSegments();
}

template <NormalLaw N, FrictionModel F> void DemSystem::computeForces(double t) {
  const std::size_t n = particles_.size();
  // The container's pose for this evaluation, once: every wall loop (and chunk) reads it.
  wallSpeed_ = motion_.speed(t);
  wallVelocity_ = wallSpeed_ * motion_.direction(); // motion_.velocity(t)
  if (settings_.containerPath == ContainerPath::VelocitySteps) {
    // One advance per step (t = time() + dt); the initial evaluation (t = time()) keeps the start position.
    if (t != time_) wallOrigin_ += settings_.dt * wallVelocity_;
  } else {
    wallOrigin_ = motion_.position(t);
  }
  const bool rebuilt = refreshPairs();
  WallSums total;
  if (pool_) {
    if (rebuilt) buildPairIndex();
    parallelForces<N, F>(t, total);
  } else {
    initForces(0, n);
    serialPairForces<N, F>(t, total);
    if (!walls_.isMesh()) {
      for (std::size_t begin = 0; begin < n; begin += kParticleChunk) {
        WallSums sums;
        analyticWalls<N, F>(t, begin, std::min(n, begin + kParticleChunk), sums);
        add(total, sums);
      }
    }
  }
  if (walls_.isMesh()) {
    WallSums sums;
    meshWallForces<N, F>(t, sums);
    add(total, sums);
  }
  const double dt = settings_.dt;
  const double wallPower = total.bed.dot(wallVelocity_);
  bedForce_ = total.bed;
  totals_.containerWork += wallPower * dt;
  totals_.normalDissipation += total.normalPower * dt;
  totals_.frictionWork += total.frictionPower * dt;
  contactEvaluations_ += total.evaluations;
  dampingCaps_ += total.caps;
}

template <NormalLaw N, FrictionModel F>
inline void DemSystem::wallContact(std::size_t i, ContactHistory& c, const Vec3& nrm, double overlap,
                                   const Vec3& vWall, double t, int wall, WallSums& sums) {
  ParticleSet& p = particles_;
  const double r = p.radius[i];
  ++sums.evaluations;
  if (overlap > settings_.maxOverlapRatio * r) overlapFailure(overlap, r, static_cast<int>(i), -1 - wall, t);
  const double arm = leverArm<N>(r, overlap);
  Vec3 vRel = p.v[i] - vWall;
  if constexpr (F != FrictionModel::None) vRel -= arm * p.w[i].cross(nrm);
  const double overlapRate = -vRel.dot(nrm);
  if (!c.touching || (raisesApproach<N> && overlapRate > c.approachSpeed))
    updateApproach<F>(c, overlapRate, table_.get(p.material[i], table_.wallIndex()));
  const NormalForce fn =
      normalForce<N>(wallLaw_[i], overlap, overlapRate, c.damping, wallMaxDamping_[i], sums.caps);
  sums.normalPower += fn.dissipatedPower;
  Vec3 fi = fn.force * nrm;
  if constexpr (F != FrictionModel::None) {
    const Vec3 ft =
        tangentialForce<F>(c, nrm, vRel, fn.force, overlap, wallKt_[i], wallMt_[i], wallFrictionCap_[i],
                           wallLaw_[i].tangentialDamping, sums.frictionPower);
    fi += ft;
    p.torque[i] -= arm * nrm.cross(ft);
  }
  p.force[i] += fi;
  sums.bed += fi;
}

// Analytic walls (box compartments, cylinder): all overlaps of a particle without branches, then only the
// walls touched now or last step, in increasing wall order. Most particles of a bed touch one wall, none
// more than three, so a short bit loop replaces a data-dependent branch per wall. The touching contacts are
// collected in that order and evaluated kLanes at a time (wallLanes).
template <NormalLaw N, FrictionModel F, class Walls>
void DemSystem::analyticWallForces(Walls walls, double t, std::size_t begin, std::size_t end,
                                   WallSums& sums) {
  constexpr int kWalls = Walls::kWallCount;
  static_assert(kWalls <= ContainerWalls::kMaxAnalyticWalls);
  const Vec3 c0 = wallOrigin_;
  const Vec3* __restrict x = particles_.x.data();
  const double* __restrict radius = particles_.radius.data();
  unsigned char* __restrict wallMask = wallMask_.data();
  WallGroup g;
  // The contacts of particle i: the walls it touches now (bits of `touching`, overlaps overlap(w)) or
  // touched last step.
  auto contacts = [&](std::size_t i, unsigned touching, auto overlap) {
    unsigned todo = touching | wallMask[i];
    if (todo == 0) return;
    wallMask[i] = static_cast<unsigned char>(touching);
    do {
      const int wi = std::countr_zero(todo);
      todo &= todo - 1;
      ContactHistory& c = wallContacts_[i * ContainerWalls::kMaxAnalyticWalls + static_cast<std::size_t>(wi)];
      if (((touching >> wi) & 1u) == 0) { // touched last step, released now
        release<F>(c);
        continue;
      }
      g.i[g.count] = i;
      g.wall[g.count] = wi;
      g.c[g.count] = &c;
      g.n[g.count] = walls.normal(wi);
      g.overlap[g.count] = overlap(wi);
      if (++g.count == lanes::kLanes) {
        wallLanes<N, F>(g, t, sums);
        g.count = 0;
      }
    } while (todo != 0);
  };
  std::size_t i = begin;
  if constexpr (std::is_same_v<Walls, BoxEval>) {
    if (walls.single) {
      constexpr std::size_t kBlock = lanes::kLanes;
      for (; i + kBlock <= end; i += kBlock) {
        lanes::Real overlaps[kWalls];
        const lanes::Bits touching = walls.blockOverlaps(x + i, radius + i, c0, overlaps);
        for (std::size_t l = 0; l < kBlock; ++l)
          contacts(i + l, static_cast<unsigned>(touching[l]),
                   [&](int w) { return overlaps[w][static_cast<int>(l)]; });
      }
    }
  }
  for (; i < end; ++i) {
    double overlaps[kWalls];
    walls.eval(i, x[i] - c0, radius[i], overlaps);
    unsigned touching = 0;
    for (int wi = 0; wi < kWalls; ++wi)
      touching |= static_cast<unsigned>(!(overlaps[wi] <= 0.0)) << wi; // NaN counts as touching
    contacts(i, touching, [&](int w) { return overlaps[w]; });
  }
  if (g.count > 0) wallLanes<N, F>(g, t, sums);
}

// The analytic-wall contacts of one group, as wallContact does them one at a time: the velocities, the normal
// law and the sliding friction in lanes, the overlap guard, the approach speeds and the spring laws lane by
// lane, and the sums in the group's order (the contacts' order). Unused lanes repeat lane 0 and are
// discarded.
template <NormalLaw N, FrictionModel F> void DemSystem::wallLanes(WallGroup& g, double t, WallSums& sums) {
  using lanes::kLanes;
  using lanes::Real;
  ParticleSet& p = particles_;
  const int count = g.count;
  for (int l = count; l < kLanes; ++l) {
    g.i[l] = g.i[0];
    g.wall[l] = g.wall[0];
    g.c[l] = g.c[0];
    g.n[l] = g.n[0];
    g.overlap[l] = g.overlap[0];
  }
  // The contacts' geometry and velocities, built in registers (lanes::gather).
  const lanes::Vec nrm = lanes::gatherVec([&](int l) -> const Vec3& { return g.n[l]; });
  const Real overlap = lanes::gather([&](int l) { return g.overlap[l]; });
  // A sphere's constant in lanes: one value for a bed of one kind of sphere, else per lane.
  auto perSphere = [&](auto get) {
    return uniformSpheres_ ? lanes::splat(get(g.i[0])) : lanes::gather([&](int l) { return get(g.i[l]); });
  };
  const Real radius = perSphere([&](std::size_t i) { return p.radius[i]; });
  const lanes::Vec vWall = {lanes::splat(wallVelocity_.x()), lanes::splat(wallVelocity_.y()),
                            lanes::splat(wallVelocity_.z())};
  lanes::Vec vRel = lanes::gatherVec([&](int l) -> const Vec3& { return p.v[g.i[l]]; }) - vWall;
  const Real arm = shortLever<N> ? radius - 0.5 * overlap : radius; // leverArm<N>, lane by lane
  if constexpr (F != FrictionModel::None) {
    vRel =
        vRel - arm * lanes::cross(lanes::gatherVec([&](int l) -> const Vec3& { return p.w[g.i[l]]; }), nrm);
  }
  const Real overlapRate = -lanes::dot(vRel, nrm);

  for (int l = 0; l < count; ++l) {
    const std::size_t i = g.i[l];
    ContactHistory& c = *g.c[l];
    if (overlap[l] > settings_.maxOverlapRatio * radius[l])
      overlapFailure(overlap[l], radius[l], static_cast<int>(i), -1 - g.wall[l], t);
    if (!c.touching || (raisesApproach<N> && overlapRate[l] > c.approachSpeed))
      updateApproach<F>(c, overlapRate[l], table_.get(p.material[i], table_.wallIndex()));
  }
  // The laws' inputs, built in registers (lanes::gather).
  LaneLaw law; // not value-initialised: each law fills the fields it reads (zeroing them all cost a memset)
  law.k = perSphere([&](std::size_t i) { return wallLaw_[i].k; });
  law.damping = perSphere([&](std::size_t i) { return wallLaw_[i].damping; });
  if constexpr (N == NormalLaw::Gonthier) {
    law.gonthierDamping = lanes::gather([&](int l) { return g.c[l]->damping; });
    law.maxDamping = lanes::gather([&](int l) { return wallMaxDamping_[g.i[l]]; });
  }
  if constexpr (F == FrictionModel::Sliding)
    law.frictionCap = lanes::gather([&](int l) { return wallFrictionCap_[g.i[l]]; });
  if constexpr (F == FrictionModel::History) {
    law.ktCoeff = perSphere([&](std::size_t i) { return wallKt_[i]; });
    law.historyDamping = perSphere([&](std::size_t i) { return wallLaw_[i].tangentialDamping; });
    for (int l = 0; l < kLanes; ++l) law.springs[l] = &g.c[l]->spring;
  }
  const LaneForces lf = laneForces<N, F>(law, count, vRel, nrm, overlap, overlapRate);
  const Real &fn = lf.fn, &normalPower = lf.normalPower, &frictionPower = lf.frictionPower;
  const lanes::Mask& capped = lf.capped;
  const lanes::Vec &f = lf.f, &nxf = lf.nxf;

  for (int l = 0; l < count; ++l) {
    const std::size_t i = g.i[l];
    ++sums.evaluations;
    if constexpr (N == NormalLaw::Gonthier) sums.caps += capped[l] != 0;
    sums.normalPower += normalPower[l];
    Vec3 fi(f.x[l], f.y[l], f.z[l]);
    if constexpr (F == FrictionModel::Sliding || F == FrictionModel::History) {
      sums.frictionPower += frictionPower[l];
      p.torque[i] -= arm[l] * Vec3(nxf.x[l], nxf.y[l], nxf.z[l]);
    } else if constexpr (F == FrictionModel::Sticking) { // the spring law, one contact at a time
      const Vec3 ft = tangentialForce<F>(*g.c[l], g.n[l], Vec3(vRel.x[l], vRel.y[l], vRel.z[l]), fn[l],
                                         overlap[l], wallKt_[i], wallMt_[i], wallFrictionCap_[i],
                                         wallLaw_[i].tangentialDamping, sums.frictionPower);
      fi += ft;
      p.torque[i] -= radius[l] * g.n[l].cross(ft);
    }
    p.force[i] += fi;
    sums.bed += fi;
  }
}

// Mesh walls: each particle's candidate triangles (refreshed after it moved half the skin relative to the
// container), its contacts one per wall feature, and their histories matched by feature key.
template <NormalLaw N, FrictionModel F> void DemSystem::meshWallForces(double t, WallSums& sums) {
  const Vec3 c0 = wallOrigin_;
  const Vec3 vWall = wallVelocity_;
  const TriangleMesh& mesh = walls_.triangles();
  const MeshTopology& topology = walls_.topology();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Vec3 pos = particles_.x[i] - c0;
    if (!escapeBounds_.contains(pos)) escapeFailure(static_cast<int>(i), pos, t);
    const int id = static_cast<int>(i);
    meshQuery_->refresh(id, pos);
    const std::span<const int> candidates = meshQuery_->candidates(id);
    std::vector<MeshHistory>& history = meshHistory_[i];
    if (candidates.empty() && history.empty()) continue;
    sphereMeshContacts(mesh, topology, pos, particles_.radius[i], candidates, meshContacts_);
    meshNext_.clear();
    std::size_t old = 0;
    for (const MeshContact& mc : meshContacts_) {
      while (old < history.size() && history[old].key < mc.key) release<F>(history[old++].h);
      ContactHistory h;
      if (old < history.size() && history[old].key == mc.key) h = history[old++].h;
      wallContact<N, F>(i, h, mc.normal, mc.overlap, vWall, t, mc.triangle, sums);
      meshNext_.push_back({mc.key, h});
    }
    while (old < history.size()) release<F>(history[old++].h);
    history.assign(meshNext_.begin(), meshNext_.end());
  }
}

EnergyState DemSystem::energyState() const {
  EnergyState s;
  const ParticleSet& p = particles_;
  s.kinetic = p.kineticEnergy();
  for (std::size_t i = 0; i < p.size(); ++i) s.gravity -= p.mass[i] * settings_.gravity.dot(p.x[i]);
  // A spring's energy 1/2 k_t |xi|^2 with k_t = ktCoeff sqrt(d), as the laws have it (tangentialForce);
  // springs stay zero without a spring law.
  const bool springs = hasSpring(settings_.friction);
  auto spring = [&](const ContactHistory& h, double ktCoeff, double overlap) {
    if (!springs || !(overlap > 0.0)) return 0.0;
    return 0.5 * ktCoeff * std::sqrt(overlap) * h.spring.xi.squaredNorm();
  };
  for (const PairContact& c : pairs_) {
    const std::size_t i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    const double overlap = p.radius[i] + p.radius[j] - (p.x[i] - p.x[j]).norm();
    const PairConstants& pc = pairKinds_[static_cast<std::size_t>(c.kind)];
    s.stored += normalStoredEnergy(settings_.normalLaw, pc.law.k, overlap);
    s.spring += spring(c.h, pc.ktCoeff, overlap);
  }
  const Vec3 c0 = wallOrigin_; // where the last evaluation had the walls (the path's, not the sine's)
  auto elastic = [&](std::size_t i, double overlap) {
    return normalStoredEnergy(settings_.normalLaw, wallLaw_[i].k, overlap);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 pos = p.x[i] - c0;
    const double r = p.radius[i];
    double overlaps[ContainerWalls::kMaxAnalyticWalls];
    int count = 0;
    switch (walls_.kind()) {
    case ContainerWalls::Kind::Box:
      BoxEval{walls_.boxes().data(), compartment_.data()}.eval(i, pos, r, overlaps);
      count = BoxWalls::kWallCount;
      break;
    case ContainerWalls::Kind::Cylinder: {
      double o[CylinderWalls::kWallCount];
      CylinderEval{walls_.cylinderWalls(), Vec3::Zero()}.eval(i, pos, r, o);
      std::copy(o, o + CylinderWalls::kWallCount, overlaps);
      count = CylinderWalls::kWallCount;
      break;
    }
    case ContainerWalls::Kind::Mesh: {
      std::vector<int> near;
      meshQuery_->query(pos, r, near);
      // Contacts and histories are both in key order (meshWallForces).
      const std::vector<MeshHistory>& history = meshHistory_[i];
      std::size_t old = 0;
      for (const MeshContact& c : sphereMeshContacts(walls_.triangles(), walls_.topology(), pos, r, near)) {
        s.stored += elastic(i, c.overlap);
        while (old < history.size() && history[old].key < c.key) ++old;
        if (old < history.size() && history[old].key == c.key)
          s.spring += spring(history[old].h, wallKt_[i], c.overlap);
      }
      continue;
    }
    }
    for (int w = 0; w < count; ++w) {
      s.stored += elastic(i, overlaps[w]);
      s.spring += spring(wallContacts_[i * ContainerWalls::kMaxAnalyticWalls + static_cast<std::size_t>(w)],
                         wallKt_[i], overlaps[w]);
    }
  }
  s.stored += s.spring;
  return s;
}

namespace {
// The sum of the doubles x[0 .. m): NaN or infinite if any of them is. Two vector accumulators, so that the
// adds do not wait for each other.
double finiteProbe(const double* x, std::size_t m) {
  lanes::Real acc0{}, acc1{};
  std::size_t k = 0;
  for (; k + 2 * lanes::kLanes <= m; k += 2 * lanes::kLanes) {
    lanes::Real a, b;
    std::memcpy(&a, x + k, sizeof a);
    std::memcpy(&b, x + k + lanes::kLanes, sizeof b);
    acc0 += a;
    acc1 += b;
  }
  double sum = 0.0;
  for (; k < m; ++k) sum += x[k];
  for (int l = 0; l < lanes::kLanes; ++l) sum += acc0[l] + acc1[l];
  return sum;
}
constexpr std::size_t kFiniteChunk = 3 * 4096; // position components per chunk of the threaded check
} // namespace

void DemSystem::checkFinite() {
  // A NaN or an infinity anywhere propagates into these sums; one pass over the positions is cheap next to
  // the contacts, but at 10^5 spheres it streams 2.4 MB a step, so the threaded step splits it too (whether
  // a sum is finite does not depend on the chunks).
  const double* x = particles_.x.empty() ? nullptr : particles_.x[0].data();
  const std::size_t m = 3 * particles_.size();
  const bool bad =
      anyChunk(pool_.get(), m, kFiniteChunk, finiteChunks_, [&](std::size_t begin, std::size_t end) {
        return !std::isfinite(finiteProbe(x + begin, end - begin));
      });
  if (bad) {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "particle positions became non-finite at t = %.6g s (step %ld, dt = %.3g s): the integration "
        "diverged; try a smaller time step (simulation.dt: auto derives one from the contact time)",
        time_, steps_, settings_.dt);
    throw NumericalError(buf);
  }
}

void DemSystem::escapeFailure(int i, const Vec3& position, double t) const {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "particle %d left the container at t = %.6g s (step %ld; centre at [%.4g, %.4g, %.4g] mm in the "
      "container frame): the time step dt = %.3g s is too large, or the mesh has a gap. Fix: use "
      "simulation.dt: auto, or check the mesh (pdamp mesh export writes what the run uses)",
      i, t, steps_, 1e3 * position.x(), 1e3 * position.y(), 1e3 * position.z(), settings_.dt);
  throw NumericalError(buf);
}

void DemSystem::overlapFailure(double overlap, double rStar, int i, int j, double t) const {
  char what[64];
  if (j >= 0)
    std::snprintf(what, sizeof what, "particles %d and %d", i, j);
  else
    std::snprintf(what, sizeof what, "particle %d and wall %d", i, -1 - j);
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "overlap between %s reached %.2f %% of the effective radius at t = %.6g s (limit %.0f %%): the "
      "time step dt = %.3g s is too large for the contact stiffness (or a particle escaped). Fix: "
      "use simulation.dt: auto, which resolves the Hertz contact time, or a smaller dt",
      what, 100.0 * overlap / rStar, t, 100.0 * settings_.maxOverlapRatio, settings_.dt);
  throw NumericalError(buf);
}

} // namespace pdamp
