#include "engine/fea/J2PerzynaMaterial.h"

#include "core/Errors.h"

#include <cmath>
#include <limits>
#include <string>

namespace pdamp {

J2PerzynaMaterial::J2PerzynaMaterial(std::string name, double youngsModulus, double poissonRatio,
                                     double density, HardeningCurve hardening, std::optional<Perzyna> rate)
    : name_(std::move(name)), youngsModulus_(youngsModulus), poissonRatio_(poissonRatio), density_(density),
      hardening_(std::move(hardening)), rate_(rate) {
  if (!(youngsModulus_ > 0.0)) throw InputError("material '" + name_ + "': Young's modulus must be > 0");
  if (!(poissonRatio_ > -1.0 && poissonRatio_ < 0.5))
    throw InputError("material '" + name_ + "': Poisson ratio must lie in (-1, 0.5)");
  if (!(density_ > 0.0)) throw InputError("material '" + name_ + "': density must be > 0");
  if (rate_ && !(rate_->gamma > 0.0 && rate_->exponent > 0.0))
    throw InputError("material '" + name_ + "': Perzyna gamma [1/s] and exponent m must be > 0");
  if (rate_ && hardening_.empty())
    throw InputError("material '" + name_ + "': rate dependence needs a hardening curve");
  shear_ = youngsModulus_ / (2.0 * (1.0 + poissonRatio_));
  lambda_ = youngsModulus_ * poissonRatio_ / ((1.0 + poissonRatio_) * (1.0 - 2.0 * poissonRatio_));
}

J2PerzynaMaterial J2PerzynaMaterial::elastic(std::string name, double youngsModulus, double poissonRatio,
                                             double density) {
  return J2PerzynaMaterial(std::move(name), youngsModulus, poissonRatio, density, HardeningCurve());
}

J2PerzynaMaterial J2PerzynaMaterial::elasticOnly() const {
  return elastic(name_ + "-elastic", youngsModulus_, poissonRatio_, density_);
}

J2PerzynaMaterial J2PerzynaMaterial::rateIndependent() const {
  return J2PerzynaMaterial(name_ + "-rate-independent", youngsModulus_, poissonRatio_, density_, hardening_);
}

J2PerzynaMaterial J2PerzynaMaterial::perfectlyPlastic() const {
  if (isElastic()) throw InputError("material '" + name_ + "' is elastic: it has no yield stress");
  return J2PerzynaMaterial(name_ + "-perfectly-plastic", youngsModulus_, poissonRatio_, density_,
                           HardeningCurve::perfectlyPlastic(initialYieldStress()));
}

double J2PerzynaMaterial::initialYieldStress() const {
  return isElastic() ? std::numeric_limits<double>::infinity() : hardening_.initialYieldStress();
}

double J2PerzynaMaterial::rateFactor(double plasticStrainRate) const {
  if (!rate_ || plasticStrainRate <= 0.0) return 1.0;
  return 1.0 + std::pow(plasticStrainRate / rate_->gamma, rate_->exponent); // paper Eq. (16)
}

double J2PerzynaMaterial::dynamicYieldStress(double plasticStrain, double plasticStrainRate) const {
  if (isElastic()) return std::numeric_limits<double>::infinity();
  return rateFactor(plasticStrainRate) * hardening_.yieldStress(plasticStrain);
}

double J2PerzynaMaterial::plasticIncrement(double qTrial, double plasticStrain, double dt) const {
  if (isElastic()) return 0.0;
  return rate_ ? perzynaIncrement(qTrial, plasticStrain, dt)
               : rateIndependentIncrement(qTrial, plasticStrain);
}

double J2PerzynaMaterial::radialReturn(double* stress, double mean, double qTrial, double& plasticStrain,
                                       double dt) const {
  const double dp = plasticIncrement(qTrial, plasticStrain, dt);
  // Radial return: s = s_trial (1 - 3 G dp / q_trial) (docs/physics.md 8.3).
  const double scale = 1.0 - 3.0 * shear_ * dp / qTrial;
  for (int k = 0; k < 3; ++k) stress[k] = mean + scale * (stress[k] - mean);
  stress[3] *= scale;
  plasticStrain += dp;
  return dp;
}

double J2PerzynaMaterial::rateIndependentIncrement(double qTrial, double plasticStrain) const {
  // q_trial - 3 G dp = sigma_y(p_n + dp) is piecewise linear in dp: solve segment by segment (exact).
  const auto pts = hardening_.points();
  const double g3 = 3.0 * shear_;
  double p = plasticStrain;
  double dp = 0.0;
  std::size_t k = hardening_.segment(p);
  for (;;) {
    const auto [sy, h] = hardening_.evaluate(p);
    const double d = (qTrial - g3 * dp - sy) / (g3 + h);
    if (k + 1 >= pts.size() || p + d <= pts[k + 1].plasticStrain) return dp + d;
    dp += pts[k + 1].plasticStrain - p;
    p = pts[k + 1].plasticStrain;
    ++k;
  }
}

double J2PerzynaMaterial::perzynaIncrement(double qTrial, double plasticStrain, double dt) const {
  // Unknown x = beta - 1 = (dp/(gamma dt))^m, so dp = gamma dt x^(1/m). In x the residual
  //   F(x) = q_trial - 3 G dp(x) - sigma_y(p_n + dp(x)) (1 + x)
  // is smooth at x = 0 for m <= 1 (in dp it has infinite slope there, docs/physics.md 8.3), decreasing,
  // with F(0) > 0 and F(q_trial/sigma_y(p_n) - 1) <= 0 since sigma_y never decreases. Newton inside that
  // bracket, bisection whenever Newton leaves it.
  const double c = rate_->gamma * dt;
  const double k = 1.0 / rate_->exponent;
  const double g3 = 3.0 * shear_;
  double lo = 0.0;
  double hi = qTrial / hardening_.yieldStress(plasticStrain) - 1.0;
  double x = hi;
  for (int it = 0; it < 100; ++it) {
    const double xk = std::pow(x, k);
    const double dp = c * xk;
    const auto [sy, h] = hardening_.evaluate(plasticStrain + dp);
    const double f = qTrial - g3 * dp - sy * (1.0 + x);
    if (std::abs(f) <= 1e-13 * qTrial) break;
    if (f > 0.0)
      lo = x;
    else
      hi = x;
    const double dxkdx =
        x > 0.0 ? k * xk / x : (k > 1.0 ? 0.0 : (k == 1.0 ? 1.0 : std::numeric_limits<double>::infinity()));
    const double df = -(g3 + h * (1.0 + x)) * c * dxkdx - sy;
    double xn = x - f / df;
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (std::abs(xn - x) <= 1e-15 * (1.0 + x)) {
      x = xn;
      break;
    }
    x = xn;
  }
  return c * std::pow(x, k);
}

} // namespace pdamp
