#include "engine/system/Settler.h"

#include "core/Errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pdamp {

namespace {
constexpr double kSettlingDrag = 20.0; // [1/s]
} // namespace

ParticleSet toParticleSet(const BedState& bed, const Vec3& containerPosition, const Vec3& containerVelocity) {
  ParticleSet p;
  for (std::size_t i = 0; i < bed.size(); ++i)
    p.add(bed.radius[i], bed.density[i], bed.material[i], bed.x[i] + containerPosition,
          bed.v[i] + containerVelocity, bed.w[i]);
  return p;
}

BedState shakeBed(const BedState& placed, const PairTable& table, const ContainerWalls& walls,
                  DemSettings settings, const SineMotion& motion, double duration) {
  DemSystem sys(toParticleSet(placed, motion.position(0.0), motion.velocity(0.0)), table, walls, motion,
                settings);
  sys.run(std::lround(duration / settings.dt));
  BedState out = placed;
  const Vec3 c = motion.position(sys.time()), vc = motion.velocity(sys.time());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out.x[i] = sys.particles().x[i] - c;
    out.v[i] = sys.particles().v[i] - vc;
    out.w[i] = sys.particles().w[i];
  }
  return out;
}

SettleResult settleBed(const BedState& placed, const PairTable& table, const ContainerWalls& walls,
                       DemSettings settings, double speedTolerance, double maxTime, double checkInterval) {
  SettleResult res;
  res.state = placed;
  if (settings.gravity.norm() == 0.0) {
    for (auto& v : res.state.v) v.setZero();
    for (auto& w : res.state.w) w.setZero();
    res.description = "zero gravity: bed left as placed, at rest";
    return res;
  }
  // A light drag (time constant 50 ms) ends motions that contacts do not damp: spheres rolling in a curved
  // trough, or sliding frictionless in a single layer. It acts only while settling.
  settings.settlingDrag = std::max(settings.settlingDrag, kSettlingDrag);
  DemSystem sys(toParticleSet(placed, Vec3::Zero(), Vec3::Zero()), table, walls, SineMotion(), settings);
  const long chunk = std::max(1L, std::lround(checkInterval / settings.dt));
  double maxSpeed = 0.0;
  // At rest means slow at kQuietChecks checks in a row: a sphere rocking in a curved or tilted cavity is
  // momentarily still at every turning point.
  constexpr int kQuietChecks = 5;
  int quiet = 0;
  while (true) {
    sys.run(chunk);
    maxSpeed = 0.0;
    for (const Vec3& v : sys.particles().v) maxSpeed = std::max(maxSpeed, v.norm());
    quiet = maxSpeed < speedTolerance ? quiet + 1 : 0;
    if (quiet >= kQuietChecks) break;
    if (sys.time() >= maxTime) {
      char buf[256];
      std::snprintf(
          buf, sizeof buf,
          "the bed did not come to rest within %.3g s of settling (fastest particle %.3g m/s): check "
          "that the particles fit in the container and that gravity points into it",
          maxTime, maxSpeed);
      throw NumericalError(buf);
    }
  }
  const ParticleSet& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    res.state.x[i] = p.x[i];
    res.state.v[i] = p.v[i];
    res.state.w[i] = p.w[i];
  }
  res.simulatedTime = sys.time();
  res.steps = sys.stepCount();
  res.finalMaxSpeed = maxSpeed;
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "settled under gravity for %.3g s (%ld steps) until every particle was below %.2g m/s",
                res.simulatedTime, res.steps, speedTolerance);
  res.description = buf;
  return res;
}

} // namespace pdamp
