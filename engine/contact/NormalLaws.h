#pragma once
// The normal contact laws a run can choose (`contact.normal`), their per-pair constants and their forces.
// The law is a template parameter of the contact loops (engine/system), so none of this is decided per
// contact.
//
//   gonthier        Hertz + Gonthier hysteresis damping, paper Eq. (12)-(14) (GonthierLaw.h).
//   liggghts-hertz  LIGGGHTS 3.8 `model hertz`: F = k d^(3/2) + gamma_n d_dot,
//                   gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 E* sqrt(R* d),
//                   beta = ln e / sqrt(ln^2 e + pi^2); no clamp of a tensile force (LIGGGHTS' limitForce is
//                   off by default). Its tangential model is HistoryFriction.h.
//   linear          F = k d + c d_dot, k and c chosen so that the contact time pi/omega_d equals the Hertz
//                   contact time at a reference speed and the restitution of the damped oscillator,
//                   exp(-zeta pi / sqrt(1 - zeta^2)), equals e. No clamp either: that analytic e holds only
//                   when the contact ends at zero overlap.
#include "engine/contact/GonthierLaw.h"

#include <cmath>
#include <numbers>

namespace pdamp {

enum class NormalLaw { Gonthier, LiggghtsHertz, Linear };
// Every law a scenario can name, in the order the scenario reference lists them.
inline constexpr NormalLaw kNormalLaws[] = {NormalLaw::Gonthier, NormalLaw::LiggghtsHertz, NormalLaw::Linear};

const char* normalLawName(NormalLaw law); // the scenario key's value: "gonthier", "liggghts-hertz", "linear"
// What the law is, in one line for the run summary ("normal law: ..."). The linear law's summary is completed
// by the speed its stiffness is matched at, which the scenario chooses.
const char* normalLawSummary(NormalLaw law);
// The laws whose spring is matched to the Hertz contact time at a reference impact speed (linear): a run
// chooses that speed (contact.reference_speed_m_s, or the excitation's largest impact speed), and the law's
// own contact time replaces Hertz's in the time-step rule.
constexpr bool hasReferenceSpeed(NormalLaw law) {
  return law == NormalLaw::Linear;
}

// Elastic Hertz contact duration t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5) (docs/physics.md 2).
double hertzContactTime(double mStar, double rStar, double eStar, double speed);

// Damping ratio of a linear oscillator whose restitution is e: zeta = -ln e / sqrt(pi^2 + ln^2 e).
inline double dashpotZeta(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

// What one pair (or particle-wall contact) needs of its law, fixed while the pair exists.
struct NormalLawCoefficients {
  double k = 0.0;                 // gonthier, liggghts-hertz: 4/3 E* sqrt(R*) [N/m^1.5]; linear: spring [N/m]
  double damping = 0.0;           // liggghts-hertz: gamma_n = damping d^(1/4); linear: dashpot [N s/m]
  double tangentialDamping = 0.0; // liggghts-hertz: gamma_t = tangentialDamping d^(1/4) (history model)
};

// e: the pair's constant restitution (unused by gonthier, which reads its RestitutionModel per contact);
// linearSpeed: the speed at which the linear law's contact time equals Hertz's.
NormalLawCoefficients normalLawCoefficients(NormalLaw law, double eStar, double gStar, double rStar,
                                            double mStar, double e, double linearSpeed);

// Contact time of the linear law, pi / omega_d with omega_d = sqrt(k/m* - (c/2m*)^2).
double linearContactTime(const NormalLawCoefficients& c, double mStar);

// Law N, one set of formulas for one contact (T = double) and a register's width of contacts
// (T = lanes::Real): k and damping as in NormalLawCoefficients; gonthierDamping and maxDamping are Gonthier's
// per-contact coefficient (dbar/e)/d_dot_a and its cap, unread by the other laws.
template <NormalLaw N, class T>
[[gnu::always_inline]] inline BasicNormalForce<T> normalLaw(const T& k, const T& damping, const T& overlap,
                                                            const T& overlapRate, const T& gonthierDamping,
                                                            const T& maxDamping) {
  if constexpr (N == NormalLaw::Gonthier) {
    return gonthierLaw(k, overlap, overlapRate, gonthierDamping, maxDamping);
  } else if constexpr (N == NormalLaw::LiggghtsHertz) {
    const T root = law::sqrt(overlap);
    const T elastic = k * overlap * root;
    const T viscous = damping * law::sqrt(root) * overlapRate;
    return {elastic + viscous, viscous * overlapRate, elastic, law::MaskOf<T>{}, T{}};
  } else {
    const T elastic = k * overlap;
    const T viscous = damping * overlapRate;
    return {elastic + viscous, viscous * overlapRate, elastic, law::MaskOf<T>{}, T{}};
  }
}

// One contact of law N; tallies a capped Gonthier damping in `caps`.
template <NormalLaw N>
[[gnu::always_inline]] inline NormalForce normalForce(const NormalLawCoefficients& c, double overlap,
                                                      double overlapRate, double gonthierDamping,
                                                      double maxDamping, CapTally& caps) {
  const NormalForce f = normalLaw<N>(c.k, c.damping, overlap, overlapRate, gonthierDamping, maxDamping);
  if constexpr (N == NormalLaw::Gonthier) tallyNormalCap(caps, f.capped, f.capDeficit);
  return f;
}

// Elastic energy stored at this overlap: 2/5 k d^(5/2) for the Hertz laws, 1/2 k d^2 for the linear one.
inline double normalStoredEnergy(NormalLaw law, double k, double overlap) {
  if (overlap <= 0.0) return 0.0;
  if (law == NormalLaw::Linear) return 0.5 * k * overlap * overlap;
  return 0.4 * k * overlap * overlap * std::sqrt(overlap);
}

} // namespace pdamp
