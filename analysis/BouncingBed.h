#pragma once
// Design rule for the bouncing-bed mode (Bannerman et al. 2011, Sack et al. 2013, as used in the paper,
// Eqs. 18-21; docs/physics.md 6).
//
// Model: zero gravity, 1-D motion along the shaking axis, the bed moves as one lump of mass m_bed, every
// bed-wall collision is perfectly inelastic, the container motion x = X sin(Omega t) is prescribed, two
// collisions per cycle. The bed leaves the trailing wall at x = 0 with v = +V (V = X Omega), flies across
// the clearance h and hits the leading wall at the impact phase Omega t_i given by
//     Omega t_i - sin(Omega t_i) = h / X,
// losing 1/2 m_bed V^2 (1 - cos(Omega t_i))^2. Valid only for X >= X_opt (Omega t_i <= pi): below the
// optimum the lump cannot cross in half a cycle, spreads and dissipates little; the functions then return
// no value rather than extrapolate.
#include <optional>

namespace pdamp {

struct BouncingBedInput {
  int n = 0;            // N_P, particles in the bed
  int nMax = 0;         // N_P,max, particles that fit into the container
  double length = 0.0;  // L, inner length of the container along the shaking axis [m]
  double bedMass = 0.0; // m_bed [kg]
};

struct BouncingBedDesign {
  double fillRatio = 0.0;   // N_P / N_P,max
  double kappa = 0.0;       // relative clearance h/L ~ 1 - N_P/N_P,max          (paper Eq. 21)
  double clearance = 0.0;   // h = kappa L [m]
  double xOpt = 0.0;        // optimal stroke X_opt = h / pi [m]                  (Eq. 18)
  double frequencyHz = 0.0; // frequency the remaining fields are evaluated at
  double omega = 0.0;       // 2 pi f [rad/s]
  double vOpt = 0.0;        // speed amplitude at the optimum X_opt Omega [m/s]
  double gammaOpt = 0.0;    // X_opt Omega^2 / g0, g0 = 9.81 m/s^2 (the scenarios' standard gravity)
  double eCycleMax = 0.0;   // maximum dissipated energy per cycle 4 m_bed (X_opt Omega)^2 [J] (Eq. 19)
  double pDissMax = 0.0;    // eCycleMax f [W]
  double etaStarMax = 0.0;  // eta* at the optimum: 4/pi, independent of f, h and m_bed
};

// Relative clearance kappa = 1 - N_P/N_P,max (paper Eq. 21). Throws InputError unless 0 < n <= nMax.
double relativeClearance(int n, int nMax);

// Optimal stroke X_opt = h / pi (paper Eq. 18): the bed meets the leading wall at Omega t_i = pi, at the
// wall's maximum speed against it.
double optimalStroke(double clearance);

// Everything the rule gives for one bed and one frequency. Throws InputError for n <= 0, nMax <= 0,
// n > nMax, non-positive length, bed mass or frequency.
BouncingBedDesign designBouncingBed(const BouncingBedInput& in, double frequencyHz);

// Impact phase Omega t_i in (0, pi] solving Omega t_i - sin(Omega t_i) = h / X; empty for X < X_opt.
// h = 0 gives 0 (no flight, no impact loss). Throws InputError for X <= 0 or h < 0.
std::optional<double> impactPhase(double stroke, double clearance);

// Predicted reduced loss factor eta*(X) = E_cycle / (2 pi 1/2 m_bed V^2) = (1 - cos(Omega t_i))^2 / pi
// (paper Eq. 20 over Eq. 9). Depends only on X/h, not on f: 4/pi at X = X_opt, falling for larger strokes;
// empty for X < X_opt.
std::optional<double> bouncingBedEtaStar(double stroke, double clearance);

// Dissipated energy per cycle at stroke X >= X_opt: E_cycle = m_bed (X Omega)^2 (1 - cos(Omega t_i))^2.
// This is paper Eq. 20, E = 1/4 E_max (1 - cos(Omega t_i))^2, with E_max = 4 m_bed (X Omega)^2 taken at the
// actual speed X Omega; Eq. 19 taken literally (at X_opt Omega) would make it low by (X/X_opt)^2.
// Empty for X < X_opt.
std::optional<double> bouncingBedEnergyPerCycle(double stroke, double frequencyHz, double clearance,
                                                double bedMass);

} // namespace pdamp
