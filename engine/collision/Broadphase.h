#pragma once
// Particle-particle broadphase: Bullet's bt32BitAxisSweep3 used only as a pair finder, wrapped in a Verlet
// neighbour list with skin s (docs/architecture.md, "Broadphase"). Positions are sphere
// centres in the inertial frame. No Bullet type appears here.
//
// Guarantee (checked by tests/collision/test_broadphase.cpp): after every update(x), each pair (i, j) with
// |x_i - x_j| < r_i + r_j at the positions x just passed is in pairs(). A pair not listed was at least
// r_i + r_j + s apart at the last rebuild, and no sphere has moved more than s/2 since (a sphere that does
// triggers a rebuild), so it is still at least r_i + r_j apart. Broadphase.cpp argues why the Bullet boxes
// (fattened by the full skin, reset lazily) never miss a pair the filter keeps.
//
// The list is the set {i < j : |x_i - x_j| < r_i + r_j + s} at the positions of the last rebuild (the cutoff
// carries a rounding guard of 1e-9 of the world box), sorted lexicographically, so it depends neither on
// Bullet's hash order nor on the order of insertion. The container is not in the broadphase.
#include "core/Vec3.h"

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace pdamp {

class WorkerPool;

class Broadphase {
public:
  using IndexPair = std::pair<int, int>; // (i, j) with i < j

  // radii: one per sphere, copied (they are fixed for the life of the broadphase).
  // worldLower, worldUpper: the box the sphere centres must stay in (the container's inner box over its
  //   whole travel, in the inertial frame). Keep it tight: bt32BitAxisSweep3 quantises it into 2^32 steps.
  // skin: the Verlet skin s > 0.
  // Throws InputError for a non-positive or non-finite radius, a non-positive skin, or an empty box.
  Broadphase(std::span<const double> radii, const Vec3& worldLower, const Vec3& worldUpper, double skin);
  ~Broadphase();
  Broadphase(Broadphase&&) noexcept;
  Broadphase& operator=(Broadphase&&) noexcept;
  Broadphase(const Broadphase&) = delete;
  Broadphase& operator=(const Broadphase&) = delete;

  // Brings the pair list up to date for the current positions (one per sphere). The first call inserts the
  // spheres into Bullet (in bulk: 0.6 s at 10^5, where Bullet's one-by-one O(N^2) insertion takes ~100 s)
  // and builds the list. Later calls rebuild it only if some sphere moved more than s/2 since the last
  // rebuild; otherwise they touch nothing (no Bullet call, no allocation). Returns true if the list was
  // rebuilt. Throws NumericalError, before changing any state, if a centre is outside [worldLower,
  // worldUpper] or not finite (a particle escaped the container); InputError if positions.size() != size().
  bool update(std::span<const Vec3> positions);

  // Runs the per-step displacement check of update() in chunks on `pool` (nullptr: on the calling thread).
  // Whether any sphere moved does not depend on the chunks, so neither does anything else.
  void setPool(WorkerPool* pool);

  // The candidate pairs, valid until the next update().
  std::span<const IndexPair> pairs() const;

  int size() const;
  double skin() const;
  std::int64_t rebuilds() const;     // list rebuilds, including the first one
  std::int64_t proxyUpdates() const; // Bullet setAabb calls (the first insertion is not counted)

  // Reference: all pairs i < j with |x_i - x_j| < r_i + r_j + cutoffExtra, sorted, by brute force (O(N^2)).
  static std::vector<IndexPair> bruteForcePairs(std::span<const Vec3> positions,
                                                std::span<const double> radii, double cutoffExtra);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace pdamp
