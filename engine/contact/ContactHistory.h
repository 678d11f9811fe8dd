#pragma once
// What a contact remembers while it lasts, and the laws' rules for it: when the approach speed is taken (and
// raised), what letting go forgets, and the lever arm from a centre to the contact point.
#include "engine/contact/FrictionLaws.h"
#include "engine/contact/NormalLaws.h"
#include "engine/particles/PairTable.h"

#include <algorithm>
#include <cmath>

namespace pdamp {

struct ContactHistory {
  double approachSpeed = 0; // d_dot_a: at first touch, raised when struck faster later (Gonthier only)
  double damping = 0;       // (dbar/e) / d_dot_a of the Gonthier law
  double zetaT = 0;         // tangential damping ratio (sticking), from e(d_dot_a)
  SpringState spring;
  bool touching = false;
};

// Only Gonthier's damping reads the approach speed after first touch (the other laws take one constant e per
// pair, and the sticking law's damping ratio is set at first touch), so only it re-reads a faster approach.
template <NormalLaw N> constexpr bool raisesApproach = N == NormalLaw::Gonthier;

// Does this evaluation (re)take the contact's approach speed (updateApproach)?
template <NormalLaw N> inline bool takesApproach(const ContactHistory& h, double overlapRate) {
  return !h.touching || (raisesApproach<N> && overlapRate > h.approachSpeed);
}

// A new contact takes its approach speed now. Paper Eq. (12) leaves open what happens when a contact that
// began slowly (a resting bed) is struck hard later: with the first-touch speed kept, its damping would stay
// enormous and unphysical. pdamp treats a faster approach during the contact as a new impact: d_dot_a rises
// to it. A single binary impact only slows down while compressing, so it is unaffected.
template <FrictionModel F>
inline void updateApproach(ContactHistory& h, double overlapRate, const PairProperties& pp) {
  const double va = std::max(overlapRate, kApproachSpeedFloor);
  const double factor = pp.restitution->isConstant() ? pp.constantFactor : pp.restitution->gonthierFactor(va);
  h.approachSpeed = va;
  h.damping = factor / va;
  if constexpr (F == FrictionModel::Sticking) {
    if (!h.touching) h.zetaT = dashpotZeta(pp.restitution->restitution(va));
  }
  h.touching = true;
}

// A spring that lets go loses what it held: it leaves the stored energy, and the ledger counts it as
// dissipated (EnergyLedger.h).
template <FrictionModel F> inline void release(ContactHistory& h) {
  h.touching = false;
  if constexpr (hasSpring(F)) h.spring = SpringState{};
}

// What a contact's spring holds, 1/2 k_t |xi|^2 with k_t = ktCoeff sqrt(d), as the laws have it
// (tangentialForce); zero once the overlap d is gone.
inline double springEnergy(const ContactHistory& h, double ktCoeff, double overlap) {
  if (!(overlap > 0.0)) return 0.0;
  return 0.5 * ktCoeff * std::sqrt(overlap) * h.spring.xi.squaredNorm();
}

// The lever arm of a contact for the contact point's velocity and the friction's torque: LIGGGHTS takes the
// distance from the centre to the middle of the overlap, r - delta/2 (surface_model_default.h), so its law
// does here too; pdamp's own laws take r. For one contact or a register's width of them.
template <NormalLaw N> constexpr bool shortLever = N == NormalLaw::LiggghtsHertz;
template <NormalLaw N, class T> inline T leverArm(const T& r, const T& overlap) {
  if constexpr (shortLever<N>)
    return r - 0.5 * overlap;
  else
    return r;
}

} // namespace pdamp
