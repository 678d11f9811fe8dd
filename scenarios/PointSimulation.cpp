#include "scenarios/PointSimulation.h"

#include "analysis/WindowMetrics.h"
#include "containers/Capacity.h"
#include "core/Errors.h"
#include "core/Harmonic.h"
#include "engine/system/DemSystem.h"
#include "engine/system/Settler.h"
#include "scenarios/PointRecorder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace pdamp {

namespace {

// Unaccounted energy, relative to the dissipation, beyond which a point is refused (the baseline closes to
// 0.02 % at the auto step and to about 1 % at 6 steps per contact).
constexpr double kLedgerFailure = 0.05;

// The bed in the container frame at an x = 0 crossing (odd half periods: the container moves at -V).
ModeSnapshot modeSnapshot(const DemSystem& sys, long long halfPeriod) {
  ModeSnapshot snap;
  snap.time = sys.time();
  snap.crossing = halfPeriod % 2 == 0 ? Crossing::PlusV : Crossing::MinusV;
  const Vec3 c = sys.containerPosition(); // motion().position(time()) on the exact path
  // The recorded step is the one nearest the crossing; label the velocity by the crossing, not by the
  // step's rounding.
  snap.containerVelocity =
      (halfPeriod % 2 == 0 ? 1.0 : -1.0) * sys.motion().speedAmplitude() * sys.motion().direction();
  const Vec3 vc = sys.motion().velocity(sys.time());
  const ParticleSet& p = sys.particles();
  snap.position.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    snap.position.push_back(p.x[i] - c);
    snap.relativeVelocity.push_back(p.v[i] - vc);
    snap.absoluteVelocity.push_back(p.v[i]);
  }
  return snap;
}

// simulation.exact_laws refused the point: what the caps changed and the step to try. A cap's limit grows
// as 1/dt, and where measured the deficit fell faster than dt (docs/engine.md, "Where the caps act"), so the
// step that would bring it to kCapDeficitFlag in proportion to dt is an upper estimate of the one needed.
std::string capsMessage(const PointResult& r) {
  const double n = r.timeStep.stepsPerContact;
  const double suggested = std::ceil(n * r.capDeficitRatio / kCapDeficitFlag);
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "simulation.exact_laws: the stability caps changed the contact laws at this point: "
                "Gonthier's damping was capped in %ld evaluations and the sliding friction in %ld of %ld; "
                "the uncapped laws would have dissipated %.4g J (normal %.4g J, friction %.4g J) per cycle "
                "more at the same states, %.2f %% of E_diss = %.4g J (limit %.0f %%). Fix: a smaller time "
                "step, e.g. simulation.dt: {steps_per_contact: %.0f} (this run: %.3g; an upper estimate, the "
                "deviation scaled in proportion to dt), or drop exact_laws to accept the capped laws",
                r.dampingCaps, r.frictionCaps, r.contactEvaluations,
                r.normalCapDeficitPerCycle + r.frictionCapDeficitPerCycle, r.normalCapDeficitPerCycle,
                r.frictionCapDeficitPerCycle, 100.0 * r.capDeficitRatio, r.eDissLedgerPerCycle,
                100.0 * kCapDeficitFlag, suggested, n);
  return buf;
}

} // namespace

int pointThreads(const Scenario& s, int cores, int concurrentPoints) {
  if (s.simulation.threads > 0) return s.simulation.threads;
  return std::max(1, cores / std::max(1, concurrentPoints));
}

DemSystem pointSystem(const ModelSetup& m, const BedState& bed, const ExcitationSpec& e, double dt,
                      int threads) {
  DemSettings settings = m.settings;
  settings.dt = dt;
  settings.threads = threads;
  // Simulated in the container's axes: a rotated container sees the drive (and gravity) rotated.
  const SineMotion motion(m.toContainer(e.direction), e.amplitude, angularFrequency(e.frequencyHz));
  // The bed starts co-moving with the container (which passes x = 0 at its top speed at t = 0), so the
  // discarded periods only have to wash out the packing, not a velocity jump.
  return DemSystem(toParticleSet(bed, motion.position(0.0), motion.velocity(0.0)), m.table, m.walls, motion,
                   settings);
}

PointResult simulatePoint(const Scenario& s, const ModelSetup& m, const BedState& bed,
                          const ExcitationSpec& e, PointRecorder* recorder) {
  const auto start = std::chrono::steady_clock::now();
  PointResult r;
  r.frequencyHz = e.frequencyHz;
  r.gamma = e.gamma;
  r.amplitude = e.amplitude;
  const double omega = angularFrequency(e.frequencyHz);
  r.speedAmplitude = speedAmplitude(e.amplitude, omega);
  r.timeStep = chooseTimeStep(s, m, e);

  // `auto` threads left unresolved by the caller: one.
  DemSystem sys = pointSystem(m, bed, e, r.timeStep.dt, std::max(1, s.simulation.threads));
  const DemSettings& settings = sys.settings();

  r.threads = sys.threads();
  const long perPeriod = r.timeStep.stepsPerPeriod;
  const auto loopStart = std::chrono::steady_clock::now();
  sys.run(perPeriod * s.simulation.discardPeriods);

  r.measuredPeriods = s.simulation.periods - s.simulation.discardPeriods;
  const std::size_t samples =
      static_cast<std::size_t>(perPeriod) * static_cast<std::size_t>(r.measuredPeriods);
  std::vector<double> force(samples), velocity(samples);
  const EnergyTotals t0 = sys.energyTotals();
  const EnergyState s0 = sys.energyState();
  const Vec3 dir = sys.motion().direction();
  const double tStart = sys.time() + settings.dt; // time of the first recorded sample
  // The motion-mode classifier looks at the bed where the paper's phase pictures do: at the container's
  // x = 0 crossings (every half period), taken at the step nearest to each.
  std::vector<ModeSnapshot> snapshots;
  const long long stepsBefore = sys.stepCount();
  long long nextCrossing = 1; // half periods after the start of the window
  if (recorder) recorder->begin(sys, perPeriod, static_cast<long>(samples));
  std::size_t k = 0;
  auto record = [&](const DemSystem& d) {
    // Force of the container on the bed along the excitation: positive along `direction`.
    force[k] = d.bedForce().dot(dir);
    velocity[k] = d.containerSpeed();
    ++k;
  };
  while (k < samples) {
    // The steps up to the next snapshot run as one DemSystem::run (its fused corrector and predictor); a
    // recorder reads the particles after every step.
    const long long snapshotStep = (nextCrossing * perPeriod + 1) / 2; // the first with 2 done >= c P
    const long long left = static_cast<long long>(samples - k);
    const long long chunk = recorder ? 1 : std::clamp(snapshotStep - static_cast<long long>(k), 1LL, left);
    sys.run(static_cast<long>(chunk), record);
    const long long done = sys.stepCount() - stepsBefore;
    if (2 * done >= nextCrossing * perPeriod) {
      snapshots.push_back(modeSnapshot(sys, nextCrossing));
      ++nextCrossing;
    }
    if (recorder) recorder->afterStep(sys, static_cast<long>(done));
  }
  if (recorder) recorder->end();
  r.stepSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
  const EnergyTotals t1 = sys.energyTotals();
  const EnergyState s1 = sys.energyState();

  WindowMetrics w = windowMetrics(force, velocity, settings.dt, omega, tStart, perPeriod, r.speedAmplitude,
                                  m.bedMass, s.container.mass);
  r.metrics = w.metrics;
  r.etaStarPerPeriod = std::move(w.etaStarPerPeriod);
  r.trend = w.trend;
  r.balance = balanceBetween(t0, s0, t1, s1);
  const double periods = r.measuredPeriods;
  r.eDissLedgerPerCycle = r.balance.dissipated() / periods;
  r.normalPerCycle = r.balance.normalDissipation / periods;
  r.frictionPerCycle = r.balance.frictionDissipation / periods;
  r.containerWorkPerCycle = r.balance.containerWork / periods;
  r.ledgerResidualRatio = std::abs(r.balance.residual()) / std::max(r.balance.dissipated(), 1e-300);
  // A ledger that does not close means the integration made energy: a time step too large for the contacts
  // can run to the end without any overlap reaching the 5 % stop, and its eta* would be wrong
  // (docs/performance.md, "Stability limits"). Quiet beds dissipate almost nothing, so the residual must
  // also be large against the bed's kinetic energy scale 1/2 m_bed V^2 per period.
  const double scale = 0.5 * m.bedMass * r.speedAmplitude * r.speedAmplitude * periods;
  if (r.ledgerResidualRatio > kLedgerFailure && std::abs(r.balance.residual()) > kLedgerFailure * scale) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "the energy ledger did not close: container work %.4g J = change of bed energy %.4g J + "
                  "dissipated %.4g J leaves %.1f %% of the dissipation unaccounted (limit %.0f %%): the "
                  "integration gained energy, the time step dt = %.3g s is too large for the contacts. Fix: "
                  "use simulation.dt: auto, or a smaller dt",
                  r.balance.containerWork, r.balance.deltaEnergy, r.balance.dissipated(),
                  100.0 * r.ledgerResidualRatio, 100.0 * kLedgerFailure, settings.dt);
    throw NumericalError(buf);
  }
  r.normalCapDeficitPerCycle = (t1.normalCapDeficit - t0.normalCapDeficit) / periods;
  r.frictionCapDeficitPerCycle = (t1.frictionCapDeficit - t0.frictionCapDeficit) / periods;
  r.capDeficitRatio =
      (r.normalCapDeficitPerCycle + r.frictionCapDeficitPerCycle) / std::max(r.eDissLedgerPerCycle, 1e-300);
  r.steps = sys.stepCount();
  r.contactEvaluations = sys.contactEvaluations();
  r.dampingCaps = sys.dampingCaps();
  r.frictionCaps = sys.frictionCaps();
  if (s.simulation.exactLaws && r.capDeficitRatio > kCapDeficitFlag) throw NumericalError(capsMessage(r));
  r.broadphaseRebuilds = sys.broadphaseRebuilds();
  ModeBed bed0;
  const Aabb bounds = m.walls.bounds();
  bed0.halfExtents = 0.5 * bounds.size();
  bed0.centre = bounds.centre();
  bed0.radius = sys.particles().radius;
  bed0.excitationDirection = dir;
  bed0.gravityDirection = settings.gravity.norm() > 0.0 ? Vec3(settings.gravity.normalized()) : Vec3::Zero();
  // The free travel h = kappa L of the design rule (Eq. 21), against which the classifier measures how far
  // the bed's centre of mass swings between the walls.
  const Vec3 down = downDirection(settings.gravity);
  bed0.freeTravel = std::max(
      0.0, clearanceEstimate(*m.container, static_cast<int>(bed0.radius.size()), m.maxRadius, down, dir)
               .clearance);
  r.motionMode = classifyMotionMode(snapshots, bed0, r.speedAmplitude);
  r.modeSnapshots = static_cast<int>(snapshots.size());
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace pdamp
