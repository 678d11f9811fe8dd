#include "engine/system/BinaryImpact.h"

#include "core/Errors.h"
#include "engine/system/TimeStepRule.h"

#include <cmath>
#include <numbers>

namespace pdamp {

BinaryImpactResult simulateBinaryImpact(const BinaryImpactSetup& s) {
  if (!(s.speed > 0.0)) throw InputError("impact speed must be > 0");
  if (!(s.radius > 0.0)) throw InputError("radius must be > 0");
  const bool wallImpact = s.pair == BinaryImpactPair::SphereWall;
  const double r = s.radius;
  const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * s.sphere.density;
  const PairTable table({s.sphere}, wallImpact ? s.wall : s.sphere, s.restitution);
  const double eStar = table.get(0, wallImpact ? 1 : 0).eStar;
  const double mStar = wallImpact ? m : 0.5 * m;
  const double rStar = wallImpact ? r : 0.5 * r;

  BinaryImpactResult res;
  res.hertzContactTime = hertzContactTime(mStar, rStar, eStar, s.speed);
  const double linearSpeed = s.linearReferenceSpeed.value_or(s.speed);
  res.lawContactTime = res.hertzContactTime;
  if (hasReferenceSpeed(s.law)) {
    const PairProperties& pp = table.get(0, wallImpact ? 1 : 0);
    res.lawContactTime =
        linearContactTime(normalLawCoefficients(s.law, eStar, pp.gStar, rStar, mStar,
                                                s.restitution->restitution(s.speed), linearSpeed),
                          mStar);
  }
  res.dt = s.dt ? *s.dt
                : autoTimeStep({{mStar, rStar, eStar, ""}}, s.speed, s.restitution->gonthierFactor(s.speed),
                               res.lawContactTime, 0.0, s.law, linearSpeed)
                      .dt;

  // A box much larger than the spheres; only its -x wall matters for a wall impact.
  BoxWalls walls{Vec3::Constant(20.0 * r)};
  // Touch within a few steps, half way through one: a law whose force jumps at touch (a dashpot) then
  // does not depend on which side of a step boundary rounding puts the first overlap.
  const double gap = 2.5 * s.speed * res.dt;
  ParticleSet p;
  if (wallImpact) {
    p.add(r, s.sphere.density, 0, Vec3(-walls.half.x() + r + gap, 0, 0), Vec3(-s.speed, 0, 0));
  } else {
    p.add(r, s.sphere.density, 0, Vec3(-r - 0.5 * gap, 0, 0), Vec3(0.5 * s.speed, 0, 0));
    p.add(r, s.sphere.density, 0, Vec3(r + 0.5 * gap, 0, 0), Vec3(-0.5 * s.speed, 0, 0));
  }
  DemSettings settings;
  settings.friction = FrictionModel::None;
  settings.integrator = s.integrator;
  settings.dt = res.dt;
  settings.gravity = Vec3::Zero();
  settings.skin = 0.1 * r;
  settings.normalLaw = s.law;
  settings.linearReferenceSpeed = linearSpeed;
  settings.maxOverlapRatio = s.maxOverlapRatio;
  DemSystem sys(std::move(p), table, walls, SineMotion(), settings);

  auto overlap = [&]() {
    const auto& x = sys.particles().x;
    return wallImpact ? sys.wallOverlap(0, 0) : 2.0 * r - (x[0] - x[1]).norm();
  };
  auto relativeNormalSpeed = [&]() { // > 0 while approaching
    const auto& v = sys.particles().v;
    return wallImpact ? -v[0].x() : v[0].x() - v[1].x();
  };

  const long maxSteps = static_cast<long>(50.0 * res.lawContactTime / res.dt) + 1000;
  double prev = overlap();
  double tIn = -1.0, tOut = -1.0;
  while (sys.stepCount() < maxSteps) {
    const double t0 = sys.time();
    sys.step();
    const double cur = overlap();
    res.maxOverlap = std::max(res.maxOverlap, cur);
    if (tIn < 0.0 && prev <= 0.0 && cur > 0.0) tIn = t0 + res.dt * (-prev) / (cur - prev);
    if (tIn >= 0.0 && prev > 0.0 && cur <= 0.0) {
      tOut = t0 + res.dt * prev / (prev - cur);
      break;
    }
    prev = cur;
  }
  if (tOut < 0.0)
    throw NumericalError("the impact did not end within 50 contact times: the spheres stuck together; use a "
                         "smaller time step or a higher restitution");
  // Let the integrator's history relax to free flight before reading the rebound speed.
  sys.run(20);
  res.restitution = -relativeNormalSpeed() / s.speed;
  res.contactTime = tOut - tIn;
  res.steps = sys.stepCount();
  return res;
}

} // namespace pdamp
