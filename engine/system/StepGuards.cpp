#include "engine/system/StepGuards.h"

#include "core/ChunkedAny.h"
#include "core/Errors.h"
#include "core/Lanes.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace pdamp {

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

void StepGuards::checkFinite(WorkerPool* pool, const std::vector<Vec3>& positions, double t, long step) {
  // A NaN or an infinity anywhere propagates into these sums; one pass over the positions is cheap next to
  // the contacts, but at 10^5 spheres it streams 2.4 MB a step, so the threaded step splits it too (whether
  // a sum is finite does not depend on the chunks).
  const double* x = positions.empty() ? nullptr : positions[0].data();
  const std::size_t m = 3 * positions.size();
  const bool bad = anyChunk(pool, m, kFiniteChunk, finiteChunks_, [&](std::size_t begin, std::size_t end) {
    return !std::isfinite(finiteProbe(x + begin, end - begin));
  });
  if (bad) {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "particle positions became non-finite at t = %.6g s (step %ld, dt = %.3g s): the integration "
        "diverged; try a smaller time step (simulation.dt: auto derives one from the contact time)",
        t, step, dt_);
    throw NumericalError(buf);
  }
}

void StepGuards::escapeFailure(int i, const Vec3& position, double t, long step) const {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "particle %d left the container at t = %.6g s (step %ld; centre at [%.4g, %.4g, %.4g] mm in the "
      "container frame): the time step dt = %.3g s is too large, or the mesh has a gap. Fix: use "
      "simulation.dt: auto, or check the mesh (pdamp mesh export writes what the run uses)",
      i, t, step, 1e3 * position.x(), 1e3 * position.y(), 1e3 * position.z(), dt_);
  throw NumericalError(buf);
}

void StepGuards::overlapFailure(double overlap, double rStar, int i, int j, double t) const {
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
      what, 100.0 * overlap / rStar, t, 100.0 * maxOverlapRatio_, dt_);
  throw NumericalError(buf);
}

} // namespace pdamp
