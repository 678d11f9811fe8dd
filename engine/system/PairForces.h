#pragma once
// The particle pairs of a run: the candidate list and each pair's contact history, the constants of each
// kind of pair, the pairs' damping caps, and their contact forces, evaluated lanes::kLanes pairs at a time
// (engine/contact/ContactForces.h) in the serial loop and in the threaded segments (PairSegments).
#include "engine/contact/ContactHistory.h"
#include "engine/particles/PairTable.h"
#include "engine/particles/ParticleSet.h"
#include "engine/system/DemSettings.h"
#include "engine/system/ForceSums.h"
#include "engine/system/PairSegments.h"
#include "engine/system/StepGuards.h"

#include <cstdint>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pdamp {

class PairForces {
public:
  // The constants of a pair, fixed for the run: they depend only on the two spheres' material, radius and
  // mass, so all pairs of the same two kinds of sphere share one record (a monodisperse bed has one) and the
  // per-pair record below stays small: at 10^5 spheres the pair list is streamed from memory every step.
  struct Constants {
    NormalLawCoefficients law; // law.k: the normal stiffness of the run's law
    double ktCoeff = 0, tangentialMass = 0, rStar = 0, mStar = 0;
    double rSum = 0; // r_i + r_j
  };
  struct Contact {
    int i = 0, j = 0;
    int kind = 0; // its Constants in kinds()
    // The Gonthier damping cap kDampingStability m*/dt and the friction cap kFrictionStability m_t/dt, both
    // scaled down for spheres with many contacts at each list rebuild (scaleCaps).
    double maxDamping = 0, frictionCap = 0;
    ContactHistory h;
  };
  // The part of each candidate pair the distance test reads, kept compact: most candidates are not touching.
  struct HotPair {
    int i, j;
    double rSum2;  // (r_i + r_j)^2
    bool touching; // mirrors contacts()[k].h.touching
    int kind; // as contacts()[k].kind, in the padding: the lanes then need no load of the contact to start
  };

  PairForces(ParticleSet& particles, const PairTable& table, const DemSettings& settings,
             const StepGuards& guards);

  // One kind of sphere (the usual bed): every pair shares one Constants and every sphere the same wall
  // constants, which the lanes then splat instead of gathering them per contact.
  bool uniformSpheres() const { return uniformSpheres_; }

  // The broadphase's new sorted candidate list, merged with the old one so that histories survive.
  void merge(std::span<const std::pair<int, int>> candidates);
  // Adds each particle's candidate pairs to z; then sets the pairs' caps from the counts z (DampingCaps.h).
  void countNeighbours(std::vector<int>& z) const;
  void scaleCaps(const std::vector<int>& z, double dt);

  // All pairs' forces added to the particles' forces and torques, in pair order; sums in kPairChunk chunks.
  template <NormalLaw N, FrictionModel F> void serial(double t, ContactSums& total);
  // The pairs of pair chunk `chunk` in a threaded segment: their forces go straight to the particles the
  // segment sums and to the slots of the deferred ones.
  template <NormalLaw N, FrictionModel F>
  void segmentChunk(std::size_t chunk, double t, ContactSums& sums, const PairSlots& slots);

  const std::vector<HotPair>& hot() const { return hot_; }
  const std::vector<Contact>& contacts() const { return pairs_; }
  const Constants& kind(int k) const { return pairKinds_[static_cast<std::size_t>(k)]; }

private:
  int pairKind(int i, int j); // at list rebuilds only
  struct LaneGroup;           // up to lanes::kLanes touching pairs (PairForces.cpp)
  // Candidate pairs [begin, end) in order: a pair that stopped touching is released and passed to skip(k);
  // the touching ones are evaluated lanes::kLanes at a time (group) and passed in pair order to
  // emit(k, i, j, force on i, n x F_t, delta/2). The serial and the threaded loop call it on the same fixed
  // chunks, so the groups, and with them every number, are the same whatever the thread count.
  template <NormalLaw N, FrictionModel F, class Emit, class Skip>
  void range(std::size_t begin, std::size_t end, double t, ContactSums& sums, Emit& emit, Skip& skip);
  template <NormalLaw N, FrictionModel F, class Emit>
  void group(LaneGroup& g, double t, ContactSums& sums, Emit& emit);

  ParticleSet& particles_;
  const PairTable& table_;
  const DemSettings& settings_;
  const StepGuards& guards_;
  FrictionConstants friction_;
  std::vector<int> sphereKind_; // per particle: its (material, radius, mass), numbered from 0
  bool uniformSpheres_ = false;
  std::vector<Contact> pairs_;
  std::vector<Constants> pairKinds_;                  // one per ordered pair of sphere kinds met so far
  std::unordered_map<std::uint64_t, int> pairKindOf_; // (kind of i) * 2^32 + (kind of j) -> pairKinds_ index
  std::vector<HotPair> hot_;
  // The candidate loop prefetches a touching pair's second sphere and record (range). In smaller beds
  // they are in the cache already, and the prefetches cost about 1 % at 550 spheres; at 10^5 a one-thread
  // step took 24 % (cube) and 13 % (flat box) less time with them (bench_scaling).
  static constexpr std::size_t kPrefetchMinParticles = 4000;
  bool prefetchPartners_ = false;
};

} // namespace pdamp
