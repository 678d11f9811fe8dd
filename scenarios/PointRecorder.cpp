#include "scenarios/PointRecorder.h"

#include "core/Errors.h"
#include "engine/system/DemSystem.h"

#include <string>
#include <utility>

namespace pdamp {

PointRecorder::PointRecorder(const OutputSpec& spec, SnapshotSink sink, const Mat3& toLab)
    : spec_(spec), sink_(std::move(sink)), toLab_(toLab) {}

void PointRecorder::begin(const DemSystem& sys, long stepsPerPeriod, long steps) {
  stepsPerPeriod_ = stepsPerPeriod;
  perPeriod_ = spec_.snapshots == SnapshotTiming::Crossings   ? 2
               : spec_.snapshots == SnapshotTiming::PerPeriod ? spec_.snapshotsPerPeriod
                                                              : 0;
  if (perPeriod_ > stepsPerPeriod)
    throw InputError("", 0, "output.snapshots",
                     std::to_string(perPeriod_) + " snapshots per period asked for, but a period has only " +
                         std::to_string(stepsPerPeriod) + " time steps; ask for at most that many");
  nextSnapshot_ = 1;
  taken_ = 0;
  kept_.clear();
  keptBytes_ = 0;
  series_ = PointSeries{};
  const EnergyTotals& t = sys.energyTotals();
  work0_ = t.containerWork;
  normal0_ = t.normalDissipation;
  friction0_ = t.frictionWork;
  springs_ = hasSpring(sys.settings().friction);
  spring0_ = springs_ ? sys.energyState().spring : 0.0;
  if (spec_.series) {
    const std::size_t n = static_cast<std::size_t>(steps / spec_.seriesStride) + 1;
    for (auto* v : {&series_.t, &series_.containerForce, &series_.containerVelocity,
                    &series_.containerAcceleration, &series_.containerWork, &series_.normalDissipation,
                    &series_.frictionDissipation, &series_.kineticEnergy})
      v->reserve(n);
    sample(sys); // the window's start: cumulative quantities are zero there
  }
}

void PointRecorder::afterStep(const DemSystem& sys, long done) {
  if (spec_.series && done % spec_.seriesStride == 0) sample(sys);
  // Same rule as the motion-mode classifier's crossings: the step nearest each snapshot time, never earlier.
  if (perPeriod_ > 0 && perPeriod_ * done >= nextSnapshot_ * stepsPerPeriod_) {
    snapshot(sys);
    ++nextSnapshot_;
  }
}

void PointRecorder::sample(const DemSystem& sys) {
  const double t = sys.time();
  const SineMotion& m = sys.motion();
  const EnergyTotals& e = sys.energyTotals();
  series_.t.push_back(t);
  series_.containerForce.push_back(sys.bedForce().dot(m.direction()));
  series_.containerVelocity.push_back(m.speed(t));
  series_.containerAcceleration.push_back(m.acceleration(t));
  series_.containerWork.push_back(e.containerWork - work0_);
  series_.normalDissipation.push_back(e.normalDissipation - normal0_);
  // As the ledger (balanceBetween): the friction work less what the springs took up since the start.
  const double spring = springs_ ? sys.energyState().spring : 0.0;
  series_.frictionDissipation.push_back((e.frictionWork - friction0_) - (spring - spring0_));
  series_.kineticEnergy.push_back(sys.particles().kineticEnergy());
}

void PointRecorder::snapshot(const DemSystem& sys) {
  const ParticleSet& p = sys.particles();
  const Vec3 vc = sys.motion().velocity(sys.time());
  const double perV = 1.0 / sys.motion().speedAmplitude();
  ParticleSnapshot s;
  s.time = sys.time();
  s.radius = p.radius;
  for (auto* a : {&s.position, &s.velocity, &s.relativeVelocity}) a->reserve(p.size());
  s.speedRatio.reserve(p.size());
  s.relativeSpeedRatio.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 rel = p.v[i] - vc;
    s.position.push_back(toLab_ * p.x[i]);
    s.velocity.push_back(toLab_ * p.v[i]);
    s.relativeVelocity.push_back(toLab_ * rel);
    s.speedRatio.push_back(p.v[i].norm() * perV);
    s.relativeSpeedRatio.push_back(rel.norm() * perV);
  }
  ++taken_;
  keptBytes_ += sizeof(double) * 12 * p.size(); // three vectors and three scalars a particle
  kept_.push_back(std::move(s));
  if (sink_ && keptBytes_ >= kBatchBytes) end();
}

void PointRecorder::end() {
  if (!sink_ || kept_.empty()) return;
  sink_(kept_);
  kept_.clear();
  keptBytes_ = 0;
}

} // namespace pdamp
