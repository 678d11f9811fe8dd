#include "engine/fea/ThorntonModel.h"

#include "core/Errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace pdamp {

namespace {

constexpr double kPi = std::numbers::pi;

void checkPositive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(std::string("Thornton model: ") + what + " must be > 0");
}

} // namespace

double thorntonYieldVelocity(double effectiveRadius, double effectiveMass, double effectiveModulus,
                             double limitingPressure) {
  const double r = effectiveRadius, e = effectiveModulus, p = limitingPressure;
  return std::sqrt(std::pow(kPi, 5) * r * r * r * std::pow(p, 5) / (30.0 * std::pow(e, 4) * effectiveMass));
}

double thorntonRestitution(double impactSpeed, double effectiveRadius, double effectiveMass,
                           double effectiveModulus, double limitingPressure) {
  const double vy = thorntonYieldVelocity(effectiveRadius, effectiveMass, effectiveModulus, limitingPressure);
  if (impactSpeed <= vy) return 1.0;
  const double x = vy / impactSpeed;
  return std::sqrt(6.0 * std::sqrt(3.0) / 5.0) * std::sqrt(1.0 - x * x / 6.0) *
         std::pow(x / (x + 2.0 * std::sqrt(6.0 / 5.0 - x * x / 5.0)), 0.25);
}

ThorntonModel::ThorntonModel(double effectiveRadius, double effectiveMass, double effectiveModulus,
                             double limitingPressure)
    : ThorntonModel(effectiveRadius, effectiveMass, effectiveModulus,
                    std::vector<YieldSource>{{limitingPressure, 0.0, 1.0}}) {}

ThorntonModel::ThorntonModel(double effectiveRadius, double effectiveMass, double effectiveModulus,
                             std::vector<YieldSource> sources)
    : radius_(effectiveRadius), mass_(effectiveMass), modulus_(effectiveModulus),
      sources_(std::move(sources)) {
  checkPositive(radius_, "effective radius");
  checkPositive(mass_, "effective mass");
  checkPositive(modulus_, "effective modulus");
  if (sources_.empty()) throw InputError("Thornton model: no limiting pressure given");
  for (const YieldSource& s : sources_) {
    checkPositive(s.quasiStaticPressure, "limiting pressure");
    if (s.gamma < 0.0 || !(s.exponent > 0.0)) throw InputError("Thornton model: invalid Perzyna parameters");
  }
}

ThorntonModel ThorntonModel::forPair(const J2PerzynaMaterial& m1, double r1, const J2PerzynaMaterial& m2,
                                     double r2, bool rateScaled, double pressureFactor) {
  checkPositive(r1, "sphere radius");
  checkPositive(pressureFactor, "pressure factor");
  const bool wall = !(r2 > 0.0);
  const double mass1 = 4.0 / 3.0 * kPi * r1 * r1 * r1 * m1.density();
  const double rStar = wall ? r1 : r1 * r2 / (r1 + r2);
  double mStar = mass1;
  if (!wall) {
    const double mass2 = 4.0 / 3.0 * kPi * r2 * r2 * r2 * m2.density();
    mStar = mass1 * mass2 / (mass1 + mass2);
  }
  const double eStar = 1.0 / ((1.0 - m1.poissonRatio() * m1.poissonRatio()) / m1.youngsModulus() +
                              (1.0 - m2.poissonRatio() * m2.poissonRatio()) / m2.youngsModulus());
  std::vector<YieldSource> sources;
  for (const J2PerzynaMaterial* m : {&m1, &m2}) {
    if (m->isElastic()) continue;
    YieldSource s{pressureFactor * m->initialYieldStress(), 0.0, 1.0};
    if (rateScaled && m->rate()) {
      s.gamma = m->rate()->gamma;
      s.exponent = m->rate()->exponent;
    }
    sources.push_back(s);
  }
  if (sources.empty()) throw InputError("Thornton model: both materials are elastic; e = 1 at every speed");
  return ThorntonModel(rStar, mStar, eStar, std::move(sources));
}

double ThorntonModel::pressureAtRate(double strainRate) const {
  double p = std::numeric_limits<double>::infinity();
  for (const YieldSource& s : sources_) {
    const double beta =
        s.gamma > 0.0 ? 1.0 + std::pow(strainRate / s.gamma, s.exponent) : 1.0; // paper Eq. 16
    p = std::min(p, s.quasiStaticPressure * beta);
  }
  return p;
}

double ThorntonModel::maxContactRadius(double impactSpeed, double limitingPressure) const {
  const double r = radius_, e = modulus_, p = limitingPressure, v = impactSpeed;
  const double energy = 0.5 * mass_ * v * v;
  const double vy = thorntonYieldVelocity(r, mass_, e, p);
  double delta;
  if (v <= vy) {
    const double k = 4.0 / 3.0 * e * std::sqrt(r); // Hertz, docs/physics.md 2
    delta = std::pow(5.0 * mass_ * v * v / (4.0 * k), 0.4);
  } else {
    // Thornton 1997: yield at delta_y, F_y; then F = F_y + pi p_y R* (delta - delta_y) until the energy is
    // used.
    const double dy = kPi * kPi * r * p * p / (4.0 * e * e);
    const double fy = std::pow(kPi, 3) * r * r * p * p * p / (6.0 * e * e);
    const double rest = energy - 0.4 * fy * dy; // the Hertz work up to yield is 2/5 F_y delta_y
    const double a = 0.5 * kPi * p * r;
    delta = dy + (-fy + std::sqrt(fy * fy + 4.0 * a * rest)) / (2.0 * a);
  }
  return std::sqrt(r * delta);
}

double ThorntonModel::limitingPressure(double impactSpeed) const {
  checkPositive(impactSpeed, "impact speed");
  // Fixed point p = p_y(v / a(p)): a grows slowly (a ~ p^(-1/2) at most), so a few sweeps suffice.
  double p = pressureAtRate(0.0);
  bool rateDependent = false;
  for (const YieldSource& s : sources_) rateDependent = rateDependent || s.gamma > 0.0;
  if (!rateDependent) return p;
  for (int it = 0; it < 100; ++it) {
    const double pn = pressureAtRate(impactSpeed / maxContactRadius(impactSpeed, p));
    const bool done = std::abs(pn - p) <= 1e-12 * p;
    p = pn;
    if (done) break;
  }
  return p;
}

double ThorntonModel::yieldVelocity(double impactSpeed) const {
  return thorntonYieldVelocity(radius_, mass_, modulus_, limitingPressure(impactSpeed));
}

double ThorntonModel::restitution(double impactSpeed) const {
  return thorntonRestitution(impactSpeed, radius_, mass_, modulus_, limitingPressure(impactSpeed));
}

} // namespace pdamp
