#include "engine/contact/NormalLaws.h"

#include "core/Errors.h"

namespace pdamp {

const char* normalLawSummary(NormalLaw law) {
  switch (law) {
  case NormalLaw::LiggghtsHertz:
    return "liggghts-hertz (LIGGGHTS 3.8 model hertz: Hertz + gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*) "
           "d_dot, "
           "no clamp of tensile force), chosen in contact.normal";
  case NormalLaw::Linear:
    return "linear spring-dashpot";
  case NormalLaw::Gonthier:
    break;
  }
  return "Gonthier (Hertz + dbar/e damping, dbar solved exactly)";
}

const char* normalLawName(NormalLaw law) {
  switch (law) {
  case NormalLaw::LiggghtsHertz:
    return "liggghts-hertz";
  case NormalLaw::Linear:
    return "linear";
  case NormalLaw::Gonthier:
    break;
  }
  return "gonthier";
}

double hertzContactTime(double mStar, double rStar, double eStar, double speed) {
  return 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * speed), 0.2);
}

NormalLawCoefficients normalLawCoefficients(NormalLaw law, double eStar, double gStar, double rStar,
                                            double mStar, double e, double linearSpeed) {
  NormalLawCoefficients c;
  if (law == NormalLaw::Linear) {
    if (!(linearSpeed > 0.0)) throw InputError("the linear normal law needs a reference speed > 0");
    // omega_d = pi / t_Hertz(v_ref); omega_0 = omega_d / sqrt(1 - zeta^2); k = m* omega_0^2, c = 2 zeta m*
    // omega_0.
    const double zeta = dashpotZeta(e);
    const double omegaD = std::numbers::pi / hertzContactTime(mStar, rStar, eStar, linearSpeed);
    const double omega0 = omegaD / std::sqrt(1.0 - zeta * zeta);
    c.k = mStar * omega0 * omega0;
    c.damping = 2.0 * zeta * mStar * omega0;
    return c;
  }
  c.k = 4.0 / 3.0 * eStar * std::sqrt(rStar); // paper Eq. (13); LIGGGHTS k_n d = 4/3 Y* sqrt(R* d) d
  if (law == NormalLaw::LiggghtsHertz) {
    // gamma_n = 2 sqrt(5/6) (-beta) sqrt(2 E* sqrt(R* d) m*) = damping d^(1/4), and likewise gamma_t with
    // S_t = 8 G* sqrt(R* d). -beta = zeta of the linear oscillator with the same e.
    const double minusBeta = dashpotZeta(e);
    const double a = 2.0 * std::sqrt(5.0 / 6.0) * minusBeta;
    c.damping = a * std::sqrt(2.0 * eStar * std::sqrt(rStar) * mStar);
    c.tangentialDamping = a * std::sqrt(8.0 * gStar * std::sqrt(rStar) * mStar);
  }
  return c;
}

double linearContactTime(const NormalLawCoefficients& c, double mStar) {
  const double half = c.damping / (2.0 * mStar);
  return std::numbers::pi / std::sqrt(c.k / mStar - half * half);
}

} // namespace pdamp
