#pragma once
// `dt: auto`: the step is derived from the Hertz contact time of the stiffest contact at the fastest impact
// the excitation implies, then snapped so that one excitation period is a whole number of steps.
#include "engine/contact/NormalLaws.h"
#include "core/Vec3.h"

#include <string>
#include <vector>

namespace pdamp {

struct TimeStepChoice {
  double dt = 0.0;          // snapped step [s]
  double contactTime = 0.0; // t_c of the binding contact at referenceSpeed [s]
  double referenceSpeed = 0.0;
  double stepsPerContact = 0.0; // t_c / dt actually used
  int stepsPerPeriod = 0;
  std::string binding; // which contact binds, e.g. "particle-particle r = 5 mm"
  std::string reason;  // one line for the run summary
};

struct ContactCandidate {
  double mStar, rStar, eStar;
  std::string label;
};

// referenceSpeed: the largest relative impact speed expected; dampingFactor: the largest dbar/e in use
// (heavier Gonthier damping needs more steps per contact for the same accuracy of Gear's restitution).
// stepsPerContact > 0 replaces the rule's max(20, 23 dbar/e) by a fixed t_c / dt (`dt: {steps_per_contact:
// N}`), so that accuracy studies can step through t_c / N whatever the excitation makes t_c.
// The contact time is the law's: Hertz at referenceSpeed for gonthier and liggghts-hertz; for linear the
// analytic pi/omega_d, which the law's stiffness makes equal to Hertz at linearSpeed whatever the impact.
TimeStepChoice autoTimeStep(const std::vector<ContactCandidate>& contacts, double referenceSpeed,
                            double dampingFactor, double period, double stepsPerContact = 0.0,
                            NormalLaw law = NormalLaw::Gonthier, double linearSpeed = 0.0);

// A user-given dt, snapped to a whole number of steps per period (never larger than asked).
TimeStepChoice snapTimeStep(double dt, double period);

// Largest relative impact speed implied by an excitation: two walls closing at 2V on a particle, plus the
// speed of a fall through one particle diameter under gravity g (zero-g runs keep only 2V).
double referenceImpactSpeed(double speedAmplitude, double gravity, double diameter);

} // namespace pdamp
