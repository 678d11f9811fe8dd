#include "engine/system/TimeStepRule.h"

#include "core/Errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace pdamp {

double referenceImpactSpeed(double speedAmplitude, double gravity, double diameter) {
  return std::max(2.0 * speedAmplitude + std::sqrt(2.0 * std::abs(gravity) * diameter), 1e-3);
}

namespace {
int wholeSteps(double dt, double period) {
  const double n = std::ceil(period / dt * (1.0 - 1e-12));
  if (n > 2e9)
    throw InputError("time step " + std::to_string(dt) + " s gives more than 2e9 steps per period");
  return std::max(1, static_cast<int>(n));
}
} // namespace

TimeStepChoice autoTimeStep(const std::vector<ContactCandidate>& contacts, double referenceSpeed,
                            double dampingFactor, double period, double stepsPerContact, NormalLaw law,
                            double linearSpeed) {
  TimeStepChoice c;
  c.referenceSpeed = referenceSpeed;
  c.contactTime = 1e300;
  const bool linear = hasReferenceSpeed(law);
  if (linear && !(linearSpeed > 0.0))
    throw InputError(std::string("the ") + normalLawName(law) + " normal law needs a reference speed > 0");
  // The 23 a rule below is Gear's accuracy for the Gonthier coefficient a = dbar/e; the other laws' dashpots
  // stay below c dt / m* = 0.13 at 20 steps per contact for e >= 0.3 (performance.md, stability limits).
  if (law != NormalLaw::Gonthier) dampingFactor = 0.0;
  for (const auto& k : contacts) {
    const double tc = hertzContactTime(k.mStar, k.rStar, k.eStar, linear ? linearSpeed : referenceSpeed);
    if (tc < c.contactTime) {
      c.contactTime = tc;
      c.binding = k.label;
    }
  }
  // 20 steps per contact keep Gear's restitution error near 4e-4 (docs/physics.md 4.5) at peak omega dt of
  // 0.2, inside its stable range for e >= 0.75. Heavier damping (dbar/e = a) needs more for the same
  // accuracy: a binary impact rebounds within 0.01 of e from N = 10, 32 and 48 steps per contact at e = 0.8,
  // 0.5 and 0.36 (a = 0.37, 1.43, 2.45; bench_stability impact), about 20 a; 23 a keeps the error below
  // 2e-3 (test TableRestitution.BinaryImpactReboundsWithTheTablesValue). Stability is not what binds: the
  // damping caps hold it down to N = 3 (scaled for spheres with many contacts, DemSystem).
  const bool asked = stepsPerContact > 0.0;
  const double perContact = asked ? stepsPerContact : std::max(20.0, 23.0 * dampingFactor);
  const int n = wholeSteps(c.contactTime / perContact, period);
  c.stepsPerPeriod = n;
  c.dt = period / n;
  c.stepsPerContact = c.contactTime / c.dt;
  char how[160];
  if (linear)
    std::snprintf(how, sizeof how, "linear law: pi/omega_d, equal to Hertz's at its reference speed %.3g m/s",
                  linearSpeed);
  else
    std::snprintf(how, sizeof how, "%s law: Hertz at %.3g m/s = 2V + fall over one diameter",
                  normalLawName(law), referenceSpeed);
  char buf[384];
  std::snprintf(buf, sizeof buf,
                "dt %s = %.4g s: t_c = %.4g s (%s; %s) / %.1f, snapped to %d steps per period",
                asked ? "steps_per_contact" : "auto", c.dt, c.contactTime, c.binding.c_str(), how,
                c.stepsPerContact, n);
  c.reason = buf;
  return c;
}

TimeStepChoice snapTimeStep(double dt, double period) {
  TimeStepChoice c;
  const int n = wholeSteps(dt, period);
  c.stepsPerPeriod = n;
  c.dt = period / n;
  char buf[160];
  std::snprintf(buf, sizeof buf, "dt = %.4g s as given, snapped to %.6g s (%d steps per period)", dt, c.dt,
                n);
  c.reason = buf;
  return c;
}

} // namespace pdamp
