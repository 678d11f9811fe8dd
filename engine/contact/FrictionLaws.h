#pragma once
// Tangential contact laws. Both return the force on body i (the one whose contact-point velocity relative to
// j is v_t) and add the power they dissipate.
#include "engine/contact/CapTally.h"
#include "engine/contact/LawArithmetic.h"

#include <algorithm>
#include <cmath>

namespace pdamp {

// The tangential laws a run can choose (`contact.friction.model`). History: LIGGGHTS' tangential history
// model (HistoryFriction.h), only with NormalLaw::LiggghtsHertz.
enum class FrictionModel { None, Sliding, Sticking, History };
// The laws with a tangential spring (SpringState), whose energy is stored, not dissipated (EnergyLedger.h).
constexpr bool hasSpring(FrictionModel f) {
  return f == FrictionModel::Sticking || f == FrictionModel::History;
}

// The run's friction constants, as the laws read them.
struct FrictionConstants {
  double mu = 0.1;
  double tau = 1000.0; // tanh regularisation [s/m]
  double dt = 1e-6;    // the springs grow by v_t dt
};

// Regularised sliding friction, paper Eq. (15): F_R = -mu |F_N| t tanh(tau |v_t|).
// Near v_t = 0 it acts as a viscous damper c = mu F_N tau on the tangential mass m_t = 2/7 m*; an explicit
// scheme is stable only for c dt / m_t below about 0.16 (Gear, docs/physics.md 3.2), so tau is capped at
// kFrictionStability m_t / (mu F_N dt). It tends to the paper's law as dt -> 0, but at the auto time step it
// acts in ordinary impacts, not only in slow slip (60.8 % of all evaluations at the baseline point), so the
// law reports each capped evaluation and the dissipation it withheld (CapTally.h).
inline constexpr double kFrictionStability = 0.1;

// A tangential law's force on body i and the power it adds, for one contact or a register's width of them.
template <class T> struct TangentialForce {
  law::VecOf<T> force;
  T power;
  law::MaskOf<T> capped{}; // sliding law: tau was capped (kFrictionStability); the spring laws: false
  T capDeficit{};          // capped: the uncapped law's dissipated power at this state minus `power`
};

// Counts a capped evaluation and its deficit (CapTally.h).
inline void tallyFrictionCap(CapTally& caps, bool capped, double deficit) {
  caps.friction += capped;
  caps.frictionDeficit += deficit;
}

// The sliding law for one contact (T = double) or a register's width of them (lanes::Real). capLimit =
// kFrictionStability m_t / dt, per contact. No slip (|v_t|^2 < 1e-28) or no load (F_N <= 0): no force, no
// power. mu > 0: the callers skip the law for mu = 0.
template <class T>
[[gnu::always_inline]] inline TangentialForce<T> slidingLaw(const law::VecOf<T>& vt, const T& fn, double mu,
                                                            double tau, const T& capLimit) {
  const T speed2 = law::squaredNorm(vt);
  const law::MaskOf<T> none = law::either(speed2 < 1e-28, fn <= 0.0);
  const T speed = law::sqrt(speed2);
  const T muFn = mu * fn;
  // tau mu F_N may not exceed capLimit
  const law::MaskOf<T> capped = law::andNot(tau * muFn > capLimit, none);
  const T tauEff = law::select(capped, capLimit / muFn, law::splat<T>(tau));
  const T magnitude = muFn * law::tanh(tauEff * speed);
  const T scale = -magnitude / speed;
  TangentialForce<T> r{law::select(none, law::zeroVec(vt), scale * vt),
                       law::select(none, T{}, magnitude * speed), capped, T{}};
  // mu |F_N| (tanh(tau |v_t|) - tanh(tau_eff |v_t|)) |v_t|, only where the cap acted: one more tanh.
  if (law::any(capped))
    r.capDeficit = law::select(capped, (muFn * law::tanh(tau * speed) - magnitude) * speed, T{});
  return r;
}

// One contact; adds the dissipated power and tallies a capped tau in `caps`.
inline Vec3 slidingFriction(const Vec3& vt, double fn, double mu, double tau, double capLimit, double& power,
                            CapTally& caps) {
  if (mu <= 0.0) return Vec3::Zero();
  const TangentialForce<double> f = slidingLaw(vt, fn, mu, tau, capLimit);
  power += f.power;
  tallyFrictionCap(caps, f.capped, f.capDeficit);
  return f.force;
}

// Sticking friction: tangential spring with Coulomb cap (Cundall & Strack 1979; docs/physics.md 3.3).
// xi is the contact's spring elongation (history), rotated into the current tangent plane each step.
// k_t = 8 G* sqrt(R* d) (Mindlin), damping c_t = 2 zeta sqrt(m_t k_t).
// The power a spring law adds is the work against the relative motion, -F_t . v_t; what the spring holds,
// 1/2 k_t |xi|^2, is stored energy (engine/system/EnergyState.cpp), and the ledger takes its change over a
// window from the friction work (EnergyLedger.h). Tracking it step by step instead cost 5 % of a step.
struct SpringState {
  Vec3 xi = Vec3::Zero();
};

inline Vec3 stickingFriction(SpringState& s, const Vec3& n, const Vec3& vt, double fn, double mu, double kt,
                             double ct, double dt, double& power) {
  // Keep the spring in the tangent plane as the contact rolls, at its old length.
  const double oldLength = s.xi.norm();
  s.xi -= s.xi.dot(n) * n;
  const double newLength = s.xi.norm();
  if (newLength > 0.0) s.xi *= oldLength / newLength;
  s.xi += dt * vt;
  Vec3 ft = -kt * s.xi - ct * vt;
  const double cap = mu * fn;
  const double ftNorm = ft.norm();
  if (ftNorm > cap) {
    ft *= (ftNorm > 0.0 ? cap / ftNorm : 0.0);
    s.xi = -(ft + ct * vt) / kt; // spring consistent with the cap (LIGGGHTS does the same)
  }
  power += -ft.dot(vt); // work against the relative motion (SpringState)
  return ft;
}

} // namespace pdamp
