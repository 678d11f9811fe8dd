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

#include <cmath>

namespace pdamp {

// The model for one contact (T = double) or a register's width of them (lanes::Real). xi: the spring, updated
// in place; n: the normal (j to i); vt: tangential velocity of the contact point of i relative to j. Both
// branches of the Coulomb test are computed and one kept (at mu = 0.1 most contacts of a shaken bed slide).
// The power is the work against the relative motion, -F_t . v_t (what the spring stores is taken out by the
// ledger, as for the sticking law: SpringState).
template <class T>
[[gnu::always_inline]] inline TangentialForce<T> historyLaw(law::VecOf<T>& xi, const law::VecOf<T>& n,
                                                            const law::VecOf<T>& vt, const T& fn, double mu,
                                                            const T& kt, const T& gammat, double dt) {
  using V = law::VecOf<T>;
  xi = xi + law::splat<T>(dt) * vt;
  xi = xi - law::dot(xi, n) * n;
  const V spring = (-kt) * xi;
  const T springForce = kt * law::norm(xi);
  const T limit = mu * law::abs(fn);
  const law::MaskOf<T> slides = springForce > limit;
  const T shrink = limit / springForce; // kept only where springForce > limit >= 0
  const V slid = shrink * spring;
  const V stuck = spring - gammat * vt;
  const V ft = law::select(slides, slid, stuck);
  xi = law::select(slides, V(shrink * xi),
                   xi); // LIGGGHTS: xi = -F_t / k_t, the same vector; one division fewer
  return {ft, -law::dot(ft, vt)};
}

// One contact: s is the contact's spring. Returns the force on i; adds the power.
inline Vec3 historyFriction(SpringState& s, const Vec3& n, const Vec3& vt, double fn, double mu, double kt,
                            double gammat, double dt, double& power) {
  const TangentialForce<double> f = historyLaw(s.xi, n, vt, fn, mu, kt, gammat, dt);
  power += f.power;
  return f.force;
}

} // namespace pdamp
