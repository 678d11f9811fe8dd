#include "engine/system/PairSegments.h"

#include "engine/system/PairForces.h"

#include <algorithm>

namespace pdamp {

namespace {
constexpr int kBalanceEvaluations = 8; // force evaluations between moves of the threads' segment edges
} // namespace

// The per-particle index of the pair list for the deferred sums: pairs are sorted by (i, j), so particle p
// meets, in pair order, first the pairs (q, p) with q < p, then its own run (p, r).
void PairSegments::rebuild(const PairForces& pairs, std::size_t particles, int threads, bool halfOverlaps) {
  const std::vector<PairForces::HotPair>& hot = pairs.hot();
  const std::size_t n = particles, m = hot.size();
  particles_ = n;
  pairs_ = m;
  slots_.resize(m);
  if (halfOverlaps) slotHalfOverlap_.resize(m);
  touching_.resize(m);
  firstBegin_.assign(n + 1, 0);
  secondBegin_.assign(n + 1, 0);
  for (const PairForces::HotPair& h : hot) {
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
    secondPairs_[static_cast<std::size_t>(fill[static_cast<std::size_t>(hot[k].j)]++)] = static_cast<int>(k);

  const std::size_t pairChunks = chunkCount(m, kPairChunk);
  const std::size_t segments = static_cast<std::size_t>(threads);
  // The last edge is the chunk count of the list the edges were set for.
  const std::size_t oldChunks = pairChunkBegin_.empty() ? 0 : pairChunkBegin_.back();
  const bool scale = pairChunkBegin_.size() == segments + 1 && oldChunks > 0;
  std::vector<std::size_t> edges(segments + 1);
  for (std::size_t s = 0; s < segments; ++s)
    edges[s] =
        scale ? (pairChunkBegin_[s] * pairChunks + oldChunks / 2) / oldChunks : s * pairChunks / segments;
  edges[segments] = pairChunks;
  pairChunkBegin_ = std::move(edges);
  seconds_.assign(segments, 0.0);
  sampled_ = 0;
  firstPartner_.resize(n);
  for (std::size_t q = 0; q < n; ++q)
    firstPartner_[q] =
        secondBegin_[q] < secondBegin_[q + 1]
            ? hot[static_cast<std::size_t>(secondPairs_[static_cast<std::size_t>(secondBegin_[q])])].i
            : static_cast<int>(q);
  assign();
}

// Particle p belongs to the segment in which its own run (p, r) starts. It is summed in its segment, by the
// pairs' direct adds in pair order, unless a pair of it lies in another segment: a pair (q, p) with q of an
// earlier segment, or a run that crosses the segment's end. Those particles are deferred: all their pairs
// go through the slots, added in pair order after every segment has run.
void PairSegments::assign() {
  const std::size_t n = particles_, m = pairs_;
  const std::size_t segments = pairChunkBegin_.size() - 1;
  particleBegin_.resize(segments + 1);
  for (std::size_t s = 0; s <= segments; ++s) {
    const int pairStart = static_cast<int>(std::min(m, pairChunkBegin_[s] * kPairChunk));
    particleBegin_[s] =
        s == 0 ? 0
        : s == segments
            ? n
            : static_cast<std::size_t>(std::lower_bound(firstBegin_.begin(),
                                                        firstBegin_.begin() + static_cast<std::ptrdiff_t>(n),
                                                        pairStart) -
                                       firstBegin_.begin());
  }
  deferred_.assign(n, 0);
  for (std::size_t s = 0; s < segments; ++s) {
    const int pairEnd = static_cast<int>(std::min(m, pairChunkBegin_[s + 1] * kPairChunk));
    for (std::size_t q = particleBegin_[s]; q < particleBegin_[s + 1]; ++q)
      deferred_[q] =
          static_cast<std::size_t>(firstPartner_[q]) < particleBegin_[s] || firstBegin_[q + 1] > pairEnd;
  }
  const std::size_t particleChunks = chunkCount(n, kParticleChunk);
  deferredBegin_.assign(particleChunks + 1, 0);
  deferredList_.clear();
  for (std::size_t q = 0; q < n; ++q) {
    if (deferred_[q]) deferredList_.push_back(static_cast<int>(q));
    deferredBegin_[q / kParticleChunk + 1] = static_cast<int>(deferredList_.size());
  }
}

// Moves each inner edge one pair chunk towards the segment that finished first: the pairs' cost varies
// through the bed (the bottom of a deep bed touches more), and so does the speed of a shared core. Where the
// edges lie changes no number.
void PairSegments::balance() {
  if (++sampled_ < kBalanceEvaluations) return;
  const std::size_t segments = pairChunkBegin_.size() - 1;
  bool moved = false;
  for (std::size_t s = 1; s < segments; ++s) {
    const double before = seconds_[s - 1], after = seconds_[s];
    std::size_t& edge = pairChunkBegin_[s];
    if (before > 1.05 * after && edge > pairChunkBegin_[s - 1] + 1) {
      --edge;
      moved = true;
    } else if (after > 1.05 * before && edge + 1 < pairChunkBegin_[s + 1]) {
      ++edge;
      moved = true;
    }
  }
  seconds_.assign(segments, 0.0);
  sampled_ = 0;
  if (moved) assign();
}

} // namespace pdamp
