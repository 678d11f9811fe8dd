#include "engine/system/PairForces.h"

#include "core/Lanes.h"
#include "engine/contact/ContactForces.h"
#include "engine/contact/LawCombinations.h"
#include "engine/system/DampingCaps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace pdamp {

PairForces::PairForces(ParticleSet& particles, const PairTable& table, const DemSettings& settings,
                       const StepGuards& guards)
    : particles_(particles), table_(table), settings_(settings),
      guards_(guards), friction_{settings.mu, settings.tau, settings.dt} {
  // Sphere kinds: equal material, radius and mass give bit-identical pair constants (pairKind).
  const std::size_t n = particles_.size();
  std::map<std::tuple<int, double, double>, int> kinds;
  sphereKind_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    sphereKind_[i] = kinds
                         .try_emplace({particles_.material[i], particles_.radius[i], particles_.mass[i]},
                                      static_cast<int>(kinds.size()))
                         .first->second;
  uniformSpheres_ = kinds.size() <= 1;
  prefetchPartners_ = n >= kPrefetchMinParticles;
}

void PairForces::merge(std::span<const std::pair<int, int>> candidates) {
  std::vector<Contact> next;
  next.reserve(candidates.size());
  std::size_t old = 0;
  for (const auto& [i, j] : candidates) {
    while (old < pairs_.size() && std::make_pair(pairs_[old].i, pairs_[old].j) < std::make_pair(i, j)) ++old;
    if (old < pairs_.size() && pairs_[old].i == i && pairs_[old].j == j) {
      next.push_back(pairs_[old]);
      continue;
    }
    Contact c;
    c.i = i;
    c.j = j;
    c.kind = pairKind(i, j);
    next.push_back(c);
  }
  pairs_.swap(next);
  hot_.resize(pairs_.size());
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const Contact& c = pairs_[k];
    const double rSum = pairKinds_[static_cast<std::size_t>(c.kind)].rSum;
    hot_[k] = {c.i, c.j, rSum * rSum, c.h.touching, c.kind};
  }
}

void PairForces::countNeighbours(std::vector<int>& z) const {
  for (const Contact& c : pairs_) {
    ++z[static_cast<std::size_t>(c.i)];
    ++z[static_cast<std::size_t>(c.j)];
  }
}

void PairForces::scaleCaps(const std::vector<int>& z, double dt) {
  for (Contact& c : pairs_) {
    const double s = capShare(std::max(z[static_cast<std::size_t>(c.i)], z[static_cast<std::size_t>(c.j)]));
    const Constants& k = pairKinds_[static_cast<std::size_t>(c.kind)];
    c.maxDamping = kDampingStability / dt * k.mStar * s;
    c.frictionCap = kFrictionStability / dt * k.tangentialMass * s;
  }
}

int PairForces::pairKind(int i, int j) {
  const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
  const std::uint64_t key =
      (static_cast<std::uint64_t>(sphereKind_[a]) << 32) | static_cast<std::uint32_t>(sphereKind_[b]);
  const auto [it, inserted] = pairKindOf_.try_emplace(key, static_cast<int>(pairKinds_.size()));
  if (!inserted) return it->second;
  const PairProperties& pp = table_.get(particles_.material[a], particles_.material[b]);
  const double ri = particles_.radius[a], rj = particles_.radius[b];
  Constants c;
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

// Particle-particle contacts. n points from j to i; the contact point moves with
// v_rel = v_i - v_j - (r_i w_i + r_j w_j) x n (docs/physics.md 3.1).
struct PairForces::LaneGroup {
  int count = 0;
  std::size_t k[lanes::kLanes];
  int i[lanes::kLanes], j[lanes::kLanes], kind[lanes::kLanes]; // from the HotPair, not pairs_[k]
  Vec3 d[lanes::kLanes];                                       // x_i - x_j
  double dist2[lanes::kLanes];
};

template <NormalLaw N, FrictionModel F, class Emit, class Skip>
void PairForces::range(std::size_t begin, std::size_t end, double t, ContactSums& sums, Emit& emit,
                       Skip& skip) {
  const Vec3* __restrict x = particles_.x.data();
  const Vec3* v = particles_.v.data();
  const Vec3* w = particles_.w.data();
  const Vec3* force = particles_.force.data();
  const Vec3* torque = particles_.torque.data();
  HotPair* __restrict hot = hot_.data();
  Contact* __restrict pairs = pairs_.data();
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
      group<N, F>(g, t, sums, emit);
      g.count = 0;
    }
  }
  if (g.count > 0) group<N, F>(g, t, sums, emit);
}

// The contact forces of one group: geometry and velocities in lanes (core/Lanes.h), the rare history
// updates lane by lane in pair order, the laws (groupForces), then the spring laws and the sums lane by lane
// in pair order. Unused lanes repeat lane 0 and are discarded.
template <NormalLaw N, FrictionModel F, class Emit>
void PairForces::group(LaneGroup& g, double t, ContactSums& sums, Emit& emit) {
  using lanes::kLanes;
  using lanes::Real;
  const Vec3* __restrict v = particles_.v.data();
  const Vec3* __restrict w = particles_.w.data();
  const double* __restrict radius = particles_.radius.data();
  Contact* __restrict pairs = pairs_.data();
  const Constants* __restrict kinds = pairKinds_.data();
  const int count = g.count;
  repeatFirstLane(count, g.k, g.i, g.j, g.kind, g.d, g.dist2);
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
  const Real rSum = perKind([](const Constants& k) { return k.rSum; });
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
    Contact& c = pairs[g.k[l]];
    const double rStar = kinds[g.kind[l]].rStar;
    if (guards_.overlapTooLarge(overlap[l], rStar)) guards_.overlapFailure(overlap[l], rStar, c.i, c.j, t);
    if (takesApproach<N>(c.h, overlapRate[l]))
      updateApproach<F>(c.h, overlapRate[l],
                        table_.get(particles_.material[static_cast<std::size_t>(c.i)],
                                   particles_.material[static_cast<std::size_t>(c.j)]));
  }
  // The laws' inputs, built in registers (lanes::gather).
  auto contact = [&](int l) -> const Contact& { return pairs[g.k[l]]; };
  GroupLaw law; // not value-initialised: each law fills the fields it reads (zeroing them all cost a memset)
  law.k = perKind([](const Constants& k) { return k.law.k; });
  law.damping = perKind([](const Constants& k) { return k.law.damping; });
  if constexpr (N == NormalLaw::Gonthier) {
    law.gonthierDamping = lanes::gather([&](int l) { return contact(l).h.damping; });
    law.maxDamping = lanes::gather([&](int l) { return contact(l).maxDamping; });
  }
  if constexpr (F == FrictionModel::Sliding)
    law.frictionCap = lanes::gather([&](int l) { return contact(l).frictionCap; });
  if constexpr (F == FrictionModel::History) {
    law.ktCoeff = perKind([](const Constants& k) { return k.ktCoeff; });
    law.historyDamping = perKind([](const Constants& k) { return k.law.tangentialDamping; });
    for (int l = 0; l < kLanes; ++l) law.springs[l] = &pairs[g.k[l]].h.spring;
  }
  const GroupForces lf = groupForces<N, F>(law, count, vRel, nrm, overlap, overlapRate, friction_);

  for (int l = 0; l < count; ++l) {
    ++sums.evaluations;
    tallyCaps(sums.caps, lf, l);
    sums.normalPower += lf.normalPower[l];
    Vec3 fi(lf.f.x[l], lf.f.y[l], lf.f.z[l]);
    Vec3 torque(lf.nxf.x[l], lf.nxf.y[l], lf.nxf.z[l]);
    if constexpr (F == FrictionModel::Sliding || F == FrictionModel::History) {
      sums.frictionPower += lf.frictionPower[l];
    } else if constexpr (F == FrictionModel::Sticking) { // the spring law, one contact at a time
      Contact& c = pairs[g.k[l]];
      const Constants& pc = kinds[c.kind];
      const Vec3 n(nrm.x[l], nrm.y[l], nrm.z[l]);
      const Vec3 ft = tangentialForce<F>(c.h, n, Vec3(vRel.x[l], vRel.y[l], vRel.z[l]), lf.fn[l], overlap[l],
                                         pc.ktCoeff, pc.tangentialMass, c.frictionCap,
                                         pc.law.tangentialDamping, friction_, sums.frictionPower, sums.caps);
      fi += ft;
      torque = n.cross(ft);
    }
    emit(g.k[l], static_cast<std::size_t>(g.i[l]), static_cast<std::size_t>(g.j[l]), fi, torque,
         halfOverlap[l]);
  }
}

template <NormalLaw N, FrictionModel F> void PairForces::serial(double t, ContactSums& total) {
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
    ContactSums sums;
    range<N, F>(begin, std::min(pairCount, begin + kPairChunk), t, sums, emit, skip);
    add(total, sums);
  }
}

// A pair adds its force straight to those of its two particles that the segment sums (the serial loop's
// adds, in its order) and writes it to its slot if either is deferred.
template <NormalLaw N, FrictionModel F>
void PairForces::segmentChunk(std::size_t chunk, double t, ContactSums& sums, const PairSlots& out) {
  ParticleSet& p = particles_;
  const double* __restrict radius = p.radius.data();
  Vec3* __restrict force = p.force.data();
  Vec3* __restrict torque = p.torque.data();
  const unsigned char* __restrict deferred = out.deferred;
  PairForce* __restrict slots = out.slots;
  double* __restrict slotHalf = out.halfOverlap; // liggghts-hertz only
  unsigned char* __restrict touch = out.touching;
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
  const std::size_t begin = chunk * kPairChunk, end = std::min(hot_.size(), begin + kPairChunk);
  range<N, F>(begin, end, t, sums, emit, skip);
}

#define PDAMP_PAIR_FORCES(N, F)                                                                              \
  template void PairForces::serial<NormalLaw::N, FrictionModel::F>(double, ContactSums&);                    \
  template void PairForces::segmentChunk<NormalLaw::N, FrictionModel::F>(std::size_t, double, ContactSums&,  \
                                                                         const PairSlots&);
PDAMP_LAW_COMBINATIONS(PDAMP_PAIR_FORCES)
#undef PDAMP_PAIR_FORCES

} // namespace pdamp
