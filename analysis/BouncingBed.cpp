#include "analysis/BouncingBed.h"

#include "core/Errors.h"
#include "core/Harmonic.h"

#include <cmath>
#include <numbers>
#include <string>

namespace pdamp {
namespace {

constexpr double kPi = std::numbers::pi;

void requirePositive(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(std::string("bouncing-bed design rule: ") + what + " must be finite and > 0, got " +
                     std::to_string(value));
  }
}

// phi - sin(phi) without the cancellation at small phi (series to phi^9, error < phi^11/4e7).
double flightFunction(double phi) {
  if (phi < 0.05) {
    const double p2 = phi * phi;
    return phi * p2 * (1.0 / 6.0 - p2 * (1.0 / 120.0 - p2 * (1.0 / 5040.0 - p2 / 362880.0)));
  }
  return phi - std::sin(phi);
}

// 1 - cos(phi) = 2 sin^2(phi/2), exact also at small phi.
double oneMinusCos(double phi) {
  const double s = std::sin(0.5 * phi);
  return 2.0 * s * s;
}

} // namespace

double relativeClearance(int n, int nMax) {
  if (nMax <= 0) {
    throw InputError("bouncing-bed design rule: N_max must be > 0, got " + std::to_string(nMax));
  }
  if (n <= 0) throw InputError("bouncing-bed design rule: N must be > 0, got " + std::to_string(n));
  if (n > nMax) {
    throw InputError("bouncing-bed design rule: N = " + std::to_string(n) + " particles exceed N_max = " +
                     std::to_string(nMax) + " (the container cannot hold them; check N_max)");
  }
  return 1.0 - static_cast<double>(n) / static_cast<double>(nMax); // paper Eq. (21)
}

double optimalStroke(double clearance) {
  if (!(std::isfinite(clearance) && clearance >= 0.0)) {
    throw InputError("bouncing-bed design rule: clearance must be finite and >= 0, got " +
                     std::to_string(clearance));
  }
  return clearance / kPi; // paper Eq. (18)
}

BouncingBedDesign designBouncingBed(const BouncingBedInput& in, double frequencyHz) {
  requirePositive(in.length, "container length L");
  requirePositive(in.bedMass, "bed mass");
  requirePositive(frequencyHz, "frequency");
  BouncingBedDesign d;
  d.kappa = relativeClearance(in.n, in.nMax);
  d.fillRatio = static_cast<double>(in.n) / static_cast<double>(in.nMax);
  d.clearance = d.kappa * in.length;
  d.xOpt = optimalStroke(d.clearance);
  d.frequencyHz = frequencyHz;
  d.omega = angularFrequency(frequencyHz);
  d.vOpt = speedAmplitude(d.xOpt, d.omega);
  d.gammaOpt = gammaFromStroke(d.xOpt, d.omega);
  d.eCycleMax = 4.0 * in.bedMass * d.vOpt * d.vOpt; // paper Eq. (19)
  d.pDissMax = d.eCycleMax * frequencyHz;
  d.etaStarMax = 4.0 / kPi; // (1 - cos pi)^2 / pi
  return d;
}

std::optional<double> impactPhase(double stroke, double clearance) {
  requirePositive(stroke, "stroke X");
  if (!(std::isfinite(clearance) && clearance >= 0.0)) {
    throw InputError("bouncing-bed design rule: clearance must be finite and >= 0, got " +
                     std::to_string(clearance));
  }
  const double c = clearance / stroke;
  // X = X_opt computed as h/pi may come back as h/X a few ulps above pi: accept it as the optimum.
  if (c > kPi * (1.0 + 1e-12)) return std::nullopt;
  if (c >= kPi) return kPi;
  if (c == 0.0) return 0.0;
  // phi - sin(phi) rises monotonically on [0, pi] (derivative 1 - cos >= 0): bisection to full precision.
  double lo = 0.0, hi = kPi;
  for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (flightFunction(mid) < c ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::optional<double> bouncingBedEtaStar(double stroke, double clearance) {
  const std::optional<double> phi = impactPhase(stroke, clearance);
  if (!phi) return std::nullopt;
  const double k = oneMinusCos(*phi);
  return k * k / kPi; // E_cycle / (2 pi 1/2 m_bed V^2), Eq. (20) over Eq. (9)
}

std::optional<double> bouncingBedEnergyPerCycle(double stroke, double frequencyHz, double clearance,
                                                double bedMass) {
  requirePositive(frequencyHz, "frequency");
  requirePositive(bedMass, "bed mass");
  const std::optional<double> phi = impactPhase(stroke, clearance);
  if (!phi) return std::nullopt;
  const double v = speedAmplitude(stroke, angularFrequency(frequencyHz));
  const double k = oneMinusCos(*phi);
  return bedMass * v * v * k * k; // Eq. (20) with E_max = 4 m_bed (X Omega)^2 at the actual speed
}

} // namespace pdamp
