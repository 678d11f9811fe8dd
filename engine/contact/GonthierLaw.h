#pragma once
// Normal contact force of paper Eq. (12)-(14): Hertz stiffness with Gonthier's hysteresis damping,
//   F_N = k d^(3/2) [1 + (dbar/e) d_dot / d_dot_a],   k = 4/3 E* sqrt(R*),
// where d_dot_a is the approach speed at first touch (the paper prints d_a, but calls it the initial
// penetration velocity; docs/physics.md 1.2). The contact stores c = (dbar/e)/d_dot_a once, at creation.
#include "engine/contact/CapTally.h"
#include "engine/contact/LawArithmetic.h"

namespace pdamp {

// One evaluation of a normal law, for one contact (T = double) or a register's width of them (lanes::Real).
template <class T> struct BasicNormalForce {
  T force;               // along the normal that pushes the bodies apart (Gonthier: >= 0)
  T dissipatedPower;     // (F_N - F_el) d_dot >= 0
  T elasticForce;        // k d^(3/2), for the stored energy 2/5 F_el d
  law::MaskOf<T> capped; // Gonthier: the damping was capped (kDampingStability); the other laws: false
  T capDeficit;          // capped: the uncapped law's dissipated power at this state minus dissipatedPower
};
using NormalForce = BasicNormalForce<double>;

// Approach speeds below this floor are raised to it when a contact is created: a contact born at nearly
// zero speed (a resting bed) would otherwise get an unbounded damping coefficient (docs/physics.md 1.6).
inline constexpr double kApproachSpeedFloor = 1e-3; // m/s

// The law's viscous coefficient c = F_el (dbar/e)/d_dot_a grows without bound for a contact born slowly and
// loaded hard later (a resting bed that is then struck); an explicit step is stable only for c dt / m* below
// about 0.16 (docs/physics.md 4.5). maxDamping = kDampingStability m*/dt caps c there (scaled by 2/z in
// packed beds, engine/system/DampingCaps.h). Where it acts the law is not Eq. 12, and that is common at the
// auto time step: 28.6 % of all evaluations at the baseline point. So the law reports each capped evaluation
// and the dissipation it withheld (capDeficit, CapTally.h; docs/engine.md "Where the caps act").
inline constexpr double kDampingStability = 0.1;

template <class T>
[[gnu::always_inline]] inline BasicNormalForce<T> gonthierLaw(const T& k, const T& overlap,
                                                              const T& overlapRate, const T& dampingPerSpeed,
                                                              const T& maxDamping) {
  const T elastic = k * overlap * law::sqrt(overlap);
  const T requested = elastic * dampingPerSpeed;
  const law::MaskOf<T> capped = requested > maxDamping;
  const T c = law::select(capped, maxDamping, requested);
  // In a dense bed a contact can be pulled apart faster than d_dot_a e/dbar; the law would then turn
  // tensile. Clamp to zero (docs/physics.md 1.6); the dissipated power stays >= 0.
  T f = elastic + c * overlapRate;
  f = law::select(f < 0.0, T{}, f);
  // What the uncapped law gives at this state, clamped alike: (F_exact - F) d_dot >= 0 in both directions
  // of d_dot, since F_exact >= F while the contact is compressed and F_exact <= F while it opens.
  T exact = elastic + requested * overlapRate;
  exact = law::select(exact < 0.0, T{}, exact);
  return {f, (f - elastic) * overlapRate, elastic, capped,
          law::select(capped, (exact - f) * overlapRate, T{})};
}

// Counts a capped evaluation and its deficit (CapTally.h).
inline void tallyNormalCap(CapTally& caps, bool capped, double deficit) {
  caps.normal += capped;
  caps.normalDeficit += deficit;
}

// One contact; tallies a capped damping in `caps`.
inline NormalForce gonthierForce(double k, double overlap, double overlapRate, double dampingPerSpeed,
                                 double maxDamping, CapTally& caps) {
  const NormalForce f = gonthierLaw(k, overlap, overlapRate, dampingPerSpeed, maxDamping);
  tallyNormalCap(caps, f.capped, f.capDeficit);
  return f;
}

} // namespace pdamp
