#pragma once
// The checks that stop a run whose time step is too large for its contacts, and the messages that say so:
// an overlap beyond the limit, a sphere that left a meshed container, positions that became non-finite.
#include "core/Vec3.h"

#include <vector>

namespace pdamp {

class WorkerPool;

class StepGuards {
public:
  StepGuards(double maxOverlapRatio, double dt) : maxOverlapRatio_(maxOverlapRatio), dt_(dt) {}

  bool overlapTooLarge(double overlap, double rStar) const { return overlap > maxOverlapRatio_ * rStar; }
  // j >= 0: the pair (i, j); j < 0: particle i and wall -1 - j.
  [[noreturn, gnu::cold]] void overlapFailure(double overlap, double rStar, int i, int j, double t) const;
  [[noreturn, gnu::cold]] void escapeFailure(int i, const Vec3& position, double t, long step) const;
  // Throws if a position is NaN or infinite (split over the pool's threads at large beds).
  void checkFinite(WorkerPool* pool, const std::vector<Vec3>& x, double t, long step);

private:
  double maxOverlapRatio_, dt_;
  std::vector<unsigned char> finiteChunks_; // the threaded pass: 1 where a chunk is not finite
};

} // namespace pdamp
