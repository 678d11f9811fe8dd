#pragma once
// Tangential model of LIGGGHTS 3.8 `tangential history`, the friction that comes with the liggghts-hertz
// normal law. Differences from pdamp's own sticking law (FrictionLaws.h), all as in LIGGGHTS:
//  - the spring displacement xi grows by v_t dt and is then projected onto the current tangent plane (its
//    length is not restored after the projection);
//  - the Coulomb test compares the spring force k_t |xi| alone with mu |F_N| (|F_N|: a tensile normal force
//    also carries friction); when it slides, the force is the capped spring force without damping and xi is
//    shortened to match; when it sticks, the damping -gamma_t v_t is added without a cap;
//  - k_t = 8 G* sqrt(R* d), gamma_t = -2 sqrt(5/6) beta sqrt(k_t m*) (m*, not the tangential mass 2/7 m*).
#include "engine/contact/FrictionLaws.h"
#include "core/Vec3.h"

#include <cmath>

namespace pdamp {

// s: the contact's spring; n: the normal (j to i); vt: tangential velocity of the contact point of i
// relative to j. Returns the force on i; adds the work against the relative motion, -F_t . v_t (what the
// spring stores is taken out by the ledger, as for the sticking law: SpringState).
inline Vec3 historyFriction(SpringState& s, const Vec3& n, const Vec3& vt, double fn, double mu, double kt,
                            double gammat, double dt, double& power) {
  s.xi += dt * vt;
  s.xi -= s.xi.dot(n) * n;
  Vec3 ft = -kt * s.xi;
  const double spring = kt * s.xi.norm();
  const double limit = mu * std::abs(fn);
  if (spring > limit) {
    const double shrink = limit / spring; // spring > limit >= 0, so spring > 0
    ft *= shrink;
    s.xi *= shrink; // LIGGGHTS: xi = -F_t / k_t, the same vector; one division fewer
  } else {
    ft -= gammat * vt;
  }
  power += -ft.dot(vt);
  return ft;
}

} // namespace pdamp
