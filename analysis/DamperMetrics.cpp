#include "analysis/DamperMetrics.h"

#include "core/Errors.h"

#include <cmath>
#include <numbers>
#include <string>

namespace pdamp {
namespace {

void requirePositive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(std::string("damperMetrics: ") + name + " must be finite and > 0, got " +
                     std::to_string(value));
  }
}

} // namespace

DamperMetrics damperMetrics(const ComplexPowerResult& cp, double omega, double speedAmplitude, double bedMass,
                            double containerMass) {
  requirePositive(omega, "omega");
  requirePositive(speedAmplitude, "speed amplitude V");
  requirePositive(bedMass, "bed mass");
  if (!(std::isfinite(containerMass) && containerMass >= 0.0)) {
    throw InputError("damperMetrics: container mass must be finite and >= 0, got " +
                     std::to_string(containerMass));
  }
  const double v2 = std::norm(cp.velocityAmplitude);
  if (!(v2 > 0.0) || !std::isfinite(v2)) {
    throw NumericalError(
        "damperMetrics: the container velocity amplitude V^ is zero or not finite; "
        "check that the recorded velocity is the container's, along the excitation direction");
  }

  DamperMetrics m;
  m.pDiss = cp.pDiss;
  // m_con a^ conj(V^)/2 = i Omega m_con |V^|^2 / 2: purely reactive (docs/physics.md 5.4).
  m.pMax = cp.pMax + 0.5 * omega * containerMass * v2;
  m.eDissPerRad = m.pDiss / omega;                          // paper Eq. (6)
  m.eDissPerCycle = 2.0 * std::numbers::pi * m.eDissPerRad; // Eq. (7)
  m.lossFactor = m.pDiss / m.pMax;                          // Eq. (8)
  const double kinetic = 0.5 * bedMass * speedAmplitude * speedAmplitude;
  m.etaStar = m.eDissPerRad / kinetic; // Eq. (9)
  // Eq. (10) writes F/(V Omega); the acceleration phasor is A^ = i Omega V^, so we divide by that.
  const std::complex<double> acceleration = std::complex<double>(0.0, omega) * cp.velocityAmplitude;
  m.effectiveMass = cp.forceAmplitude / acceleration;
  m.mEffRatio = m.effectiveMass.real() / bedMass;
  m.mEffAbsRatio = std::abs(m.effectiveMass) / bedMass;
  return m;
}

} // namespace pdamp
