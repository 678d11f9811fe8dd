#pragma once
// Small-strain J2 (von Mises) plasticity with isotropic hardening and Perzyna overstress, for the
// axisymmetric impact FEA (docs/physics.md 8.3, paper Eq. (16)).
//
// Stress and strain are 4-vectors (rr, zz, tt, rz) with engineering shear strain gamma_rz; the hoop
// component tt is a genuine state variable. Rate dependence: sigma_d = beta sigma_y(p),
// beta = 1 + (pdot/gamma)^m, pdot the equivalent plastic strain rate [1/s].
#include "engine/fea/HardeningCurve.h"

#include <cmath>
#include <optional>
#include <string>

namespace pdamp {

class J2PerzynaMaterial {
public:
  struct Perzyna {
    double gamma = 0.0;    // viscosity parameter [1/s] (the paper's Table 1 lists it without unit)
    double exponent = 1.0; // strain-rate hardening exponent m [-]
  };

  J2PerzynaMaterial() = default;
  // Elastic-viscoplastic material. Without `rate` the model is rate independent (gamma -> infinity).
  J2PerzynaMaterial(std::string name, double youngsModulus, double poissonRatio, double density,
                    HardeningCurve hardening, std::optional<Perzyna> rate = std::nullopt);
  // Purely elastic material (never yields).
  static J2PerzynaMaterial elastic(std::string name, double youngsModulus, double poissonRatio,
                                   double density);

  // The same material without plasticity / without rate dependence / with a flat curve at the initial
  // yield stress (for the verification ladder, docs/physics.md 8.7).
  J2PerzynaMaterial elasticOnly() const;
  J2PerzynaMaterial rateIndependent() const;
  J2PerzynaMaterial perfectlyPlastic() const;

  const std::string& name() const { return name_; }
  double youngsModulus() const { return youngsModulus_; }
  double poissonRatio() const { return poissonRatio_; }
  double density() const { return density_; }
  double shearModulus() const { return shear_; }
  double lameLambda() const { return lambda_; }
  double bulkModulus() const { return lambda_ + 2.0 / 3.0 * shear_; }
  // Plane-strain (P-wave) modulus lambda + 2 mu and the dilatational wave speed c_d (docs/physics.md 8.4).
  double pWaveModulus() const { return lambda_ + 2.0 * shear_; }
  double waveSpeed() const { return std::sqrt(pWaveModulus() / density_); }
  // E/(1 - nu^2): the modulus a rigid plane sees (docs/physics.md 8.1).
  double planeStrainModulus() const { return youngsModulus_ / (1.0 - poissonRatio_ * poissonRatio_); }

  bool isElastic() const { return hardening_.empty(); }
  bool isRateDependent() const { return rate_.has_value(); }
  const HardeningCurve& hardening() const { return hardening_; }
  const std::optional<Perzyna>& rate() const { return rate_; }
  double initialYieldStress() const;

  // Perzyna factor beta(pdot) = 1 + (pdot/gamma)^m (1 when rate independent).
  double rateFactor(double plasticStrainRate) const;
  // Dynamic flow stress beta(pdot) sigma_y(p).
  double dynamicYieldStress(double plasticStrain, double plasticStrainRate) const;

  // One stress update: elastic trial from the strain increment, then radial return if the trial von Mises
  // stress exceeds the quasi-static flow stress. Updates stress[4], plasticStrain and yieldStress (the
  // caller's cache of sigma_y(plasticStrain), which saves a curve look-up per elastic point); returns dp.
  // Hot path: the elastic branch is inline.
  double updateStress(double* stress, const double* strainIncrement, double& plasticStrain,
                      double& yieldStress, double dt) const {
    const double tr = strainIncrement[0] + strainIncrement[1] + strainIncrement[2];
    const double lt = lambda_ * tr;
    const double g2 = 2.0 * shear_;
    stress[0] += lt + g2 * strainIncrement[0];
    stress[1] += lt + g2 * strainIncrement[1];
    stress[2] += lt + g2 * strainIncrement[2];
    stress[3] += shear_ * strainIncrement[3];
    if (isElastic()) return 0.0;
    const double mean = (stress[0] + stress[1] + stress[2]) / 3.0;
    const double s0 = stress[0] - mean, s1 = stress[1] - mean, s2 = stress[2] - mean;
    const double q2 = 1.5 * (s0 * s0 + s1 * s1 + s2 * s2 + 2.0 * stress[3] * stress[3]);
    if (q2 <= yieldStress * yieldStress) return 0.0;
    const double dp = radialReturn(stress, mean, std::sqrt(q2), plasticStrain, dt);
    yieldStress = hardening_.yieldStress(plasticStrain);
    return dp;
  }

  // The plastic increment dp solving q_trial - 3 G dp = beta(dp/dt) sigma_y(p_n + dp) (docs/physics.md 8.3);
  // exposed for tests. Requires qTrial > sigma_y(p_n).
  double plasticIncrement(double qTrial, double plasticStrain, double dt) const;

private:
  double radialReturn(double* stress, double mean, double qTrial, double& plasticStrain, double dt) const;
  double rateIndependentIncrement(double qTrial, double plasticStrain) const;
  double perzynaIncrement(double qTrial, double plasticStrain, double dt) const;

  std::string name_;
  double youngsModulus_ = 0.0;
  double poissonRatio_ = 0.0;
  double density_ = 0.0;
  double shear_ = 0.0;
  double lambda_ = 0.0;
  HardeningCurve hardening_;
  std::optional<Perzyna> rate_;
};

} // namespace pdamp
