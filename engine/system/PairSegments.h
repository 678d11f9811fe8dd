#pragma once
// The threaded step's plan for the pair list: pairs in fixed chunks, one contiguous segment of chunks per
// thread. A pair adds its force directly to the particles its segment owns, as the serial loop does, so that
// only the pairs of particles on a segment's edge go through slots (2 % of the particles in the 10^5 cube,
// 28 % in the flat box, whose layers hold 27 500 spheres): writing every touching pair's slot and reading
// the slots back per particle cost the threaded step more CPU time than the serial loop's direct adds. The
// deferred particles then add up their slots in pair order (the serial loop's order), so every number is
// independent of the threads.
#include "core/Vec3.h"
#include "engine/system/ForceSums.h"

#include <cstddef>
#include <vector>

namespace pdamp {

class PairForces;

// One output slot of the threaded pair loop: the force on i and n x F_t of a touching pair.
struct PairForce {
  Vec3 f, nxf;
};

// Where a segment's pairs write what the deferred particles add up later.
struct PairSlots {
  const unsigned char* __restrict deferred; // per particle
  PairForce* __restrict slots;              // per pair
  double* __restrict halfOverlap;           // per pair, the lever arms r - delta/2 (liggghts-hertz)
  unsigned char* __restrict touching;       // per pair, this evaluation
};

class PairSegments {
public:
  // After a list rebuild: the per-particle index of the pairs and the segments' edges (they keep their
  // share of the list, the balance found so far; the first plan cuts it evenly). halfOverlaps: the law's
  // lever arms read delta/2 (shortLever).
  void rebuild(const PairForces& pairs, std::size_t particles, int threads, bool halfOverlaps);
  // After each evaluation: every kBalanceEvaluations, moves the inner edges towards the faster segments.
  void balance();

  std::size_t segments() const { return pairChunkBegin_.size() - 1; }
  std::size_t pairChunkBegin(std::size_t s) const { return pairChunkBegin_[s]; }
  std::size_t particleBegin(std::size_t s) const { return particleBegin_[s]; }
  void addSeconds(std::size_t s, double seconds) { seconds_[s] += seconds; }
  PairSlots slots() { return {deferred_.data(), slots_.data(), slotHalfOverlap_.data(), touching_.data()}; }

  // The deferred particles of particle chunk `chunk`: their pairs' slots added to force and torque in pair
  // order, with the serial loop's lever arms (r, or r - delta/2 if kShortLever).
  template <bool kSpin, bool kShortLever>
  void sumDeferred(std::size_t chunk, Vec3* __restrict force, Vec3* __restrict torque,
                   const double* __restrict radius) const;

private:
  void assign();

  std::vector<PairForce> slots_;
  std::vector<double> slotHalfOverlap_; // beside the slots, so that the other laws' slots stay 48 bytes
  std::vector<unsigned char> touching_; // per pair, this step: the deferred sums read these
  std::vector<int> firstBegin_;         // pairs (i, *) are [firstBegin_[i], firstBegin_[i + 1])
  std::vector<int> secondBegin_; // pairs (*, j) are secondPairs_[secondBegin_[j] ... secondBegin_[j + 1])
  std::vector<int> secondPairs_; // pair indices by second particle, in pair order
  std::vector<std::size_t> pairChunkBegin_; // segments + 1 entries, the last one the pair chunk count
  std::vector<std::size_t> particleBegin_;  // segments + 1 entries: the particles each segment owns
  std::vector<int> firstPartner_;           // per particle p: the smallest q of its pairs (q, p), else p
  std::vector<unsigned char> deferred_;     // per particle: summed from the slots after the segments
  std::vector<int> deferredList_;           // the deferred particles in order, and per particle chunk
  std::vector<int> deferredBegin_;          // where its deferred ones start in deferredList_
  std::vector<double> seconds_;             // per segment: its time over the evaluations since sampled_ = 0
  std::size_t pairs_ = 0, particles_ = 0;
  int sampled_ = 0;
};

template <bool kSpin, bool kShortLever>
void PairSegments::sumDeferred(std::size_t chunk, Vec3* __restrict force, Vec3* __restrict torque,
                               const double* __restrict radius) const {
  const int* __restrict firstBegin = firstBegin_.data();
  const int* __restrict secondBegin = secondBegin_.data();
  const int* __restrict secondPairs = secondPairs_.data();
  const int* __restrict deferredList = deferredList_.data();
  const PairForce* __restrict slots = slots_.data();
  const double* __restrict slotHalf = slotHalfOverlap_.data();
  const unsigned char* __restrict touch = touching_.data();
  // The serial loop's lever arm, for bit-identical torques.
  auto lever = [&](std::size_t i, std::size_t k) {
    if constexpr (kShortLever)
      return radius[i] - slotHalf[k];
    else
      return radius[i];
  };
  for (int d = deferredBegin_[chunk]; d < deferredBegin_[chunk + 1]; ++d) {
    const std::size_t i = static_cast<std::size_t>(deferredList[d]);
    Vec3 f = force[i], tq = torque[i];
    for (int s = secondBegin[i]; s < secondBegin[i + 1]; ++s) {
      const std::size_t k = static_cast<std::size_t>(secondPairs[s]);
      if (!touch[k]) continue;
      f -= slots[k].f;
      if constexpr (kSpin) tq -= lever(i, k) * slots[k].nxf;
    }
    for (int k = firstBegin[i]; k < firstBegin[i + 1]; ++k) {
      if (!touch[k]) continue;
      f += slots[k].f;
      if constexpr (kSpin) tq -= lever(i, static_cast<std::size_t>(k)) * slots[k].nxf;
    }
    force[i] = f;
    if constexpr (kSpin) torque[i] = tq;
  }
}

} // namespace pdamp
