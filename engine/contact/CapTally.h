#pragma once
// What the stability caps of the contact laws changed, summed over the evaluations of one force evaluation
// (or chunk of it): how many evaluations each cap acted in, and the power the uncapped law (paper Eq. 12,
// Eq. 15) would have dissipated at the same state minus what the capped law dissipated. The laws return both
// per contact (GonthierLaw.h, FrictionLaws.h); every contact loop adds them through the same helpers.
//
// The deficit is a same-state estimate: with the exact law the trajectory, and so the states, would differ
// too (docs/engine.md, "Where the caps act").

namespace pdamp {

struct CapTally {
  long normal = 0, friction = 0; // evaluations with the Gonthier / sliding-friction cap acting
  double normalDeficit = 0, frictionDeficit = 0; // [W] exact-law minus capped-law dissipated power, >= 0
};

inline void add(CapTally& to, const CapTally& part) {
  to.normal += part.normal;
  to.friction += part.friction;
  to.normalDeficit += part.normalDeficit;
  to.frictionDeficit += part.frictionDeficit;
}

} // namespace pdamp
