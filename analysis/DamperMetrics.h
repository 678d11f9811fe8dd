#pragma once
// Damper figures of merit from the complex power (paper Eqs. 6-10; docs/physics.md 5.1).
#include "analysis/ComplexPower.h"

#include <complex>

namespace pdamp {

struct DamperMetrics {
  double pDiss = 0.0;         // Re P [W]; the container's m_con a term is purely reactive and adds nothing
  double pMax = 0.0;          // Im P + 1/2 Omega m_con |V^|^2 [W]: includes the container mass
  double eDissPerRad = 0.0;   // P_diss / Omega [J/rad]           (paper Eq. 6)
  double eDissPerCycle = 0.0; // 2 pi E_diss [J per cycle]        (Eq. 7)
  double lossFactor = 0.0;    // eta = P_diss / P_max, P_max with the container mass (Eq. 8)
  double etaStar = 0.0;       // eta* = E_diss / (1/2 m_bed V^2)  (Eq. 9), V the prescribed speed amplitude
  std::complex<double> effectiveMass; // bed only: M_eff = F^/A^, A^ = i Omega V^ (Eq. 10 with the i restored)
  double mEffRatio = 0.0;             // Re(M_eff) / m_bed: the in-phase (coupled) share of the bed mass
  double mEffAbsRatio = 0.0; // |M_eff| / m_bed = |F^| / (Omega |V^| m_bed): Eq. 10 read as magnitudes
};

// cp: complex power of the bed force (container on bed, see ComplexPower.h); omega [rad/s]; speedAmplitude V
// = X Omega [m/s]; bedMass m_bed [kg]; containerMass m_con [kg] enters P_max and eta only.
// With |V^| = V, eta* = -Im(M_eff) / m_bed. Throws InputError for non-positive omega, V, m_bed or negative
// m_con, NumericalError if V^ is zero.
DamperMetrics damperMetrics(const ComplexPowerResult& cp, double omega, double speedAmplitude, double bedMass,
                            double containerMass);

} // namespace pdamp
