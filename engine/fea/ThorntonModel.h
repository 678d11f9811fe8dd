#pragma once
// Thornton (1997) coefficient of restitution of elastic-perfectly plastic spheres, optionally with a
// Perzyna rate-scaled limiting pressure (docs/physics.md 7.1, 7.3). Cheap enough to call from the DEM when
// a contact starts.
#include "engine/fea/J2PerzynaMaterial.h"

#include <vector>

namespace pdamp {

// Yield velocity v_y = sqrt(pi^5 R*^3 p_y^5 / (30 E*^4 m*)) (docs/physics.md 7.1).
double thorntonYieldVelocity(double effectiveRadius, double effectiveMass, double effectiveModulus,
                             double limitingPressure);
// e(v; R*, m*, E*, p_y): 1 for v <= v_y, else with x = v_y/v
//   e = sqrt(6 sqrt(3)/5) sqrt(1 - x^2/6) [x / (x + 2 sqrt(6/5 - x^2/5))]^(1/4)   (Thornton 1997).
double thorntonRestitution(double impactSpeed, double effectiveRadius, double effectiveMass,
                           double effectiveModulus, double limitingPressure);

class ThorntonModel {
public:
  // A body's contribution to the limiting pressure: p_y = pressureFactor sigma_y beta(epsdot), with the
  // Perzyna factor beta = 1 + (epsdot/gamma)^m when gamma > 0 (else 1).
  struct YieldSource {
    double quasiStaticPressure; // p_y at zero rate [Pa]
    double gamma = 0.0;         // [1/s]; 0: rate independent
    double exponent = 1.0;
  };

  // Rate-independent model with a fixed limiting pressure.
  ThorntonModel(double effectiveRadius, double effectiveMass, double effectiveModulus,
                double limitingPressure);
  // General: the pair's limiting pressure is the smallest of the bodies' (the contact pressure is common to
  // both, docs/physics.md 7.1), each rate-scaled at the contact strain-rate scale v/a (7.3).
  ThorntonModel(double effectiveRadius, double effectiveMass, double effectiveModulus,
                std::vector<YieldSource> sources);

  // Sphere of radius r1 against a sphere of radius r2 (r2 <= 0: a wall of infinite radius and mass).
  // p_y = pressureFactor * initial yield stress of each material (1.6: first yield under Hertz pressure,
  // docs/physics.md 7.1); rateScaled adds each material's Perzyna factor.
  static ThorntonModel forPair(const J2PerzynaMaterial& m1, double r1, const J2PerzynaMaterial& m2, double r2,
                               bool rateScaled, double pressureFactor = 1.6);

  double effectiveRadius() const { return radius_; }
  double effectiveMass() const { return mass_; }
  double effectiveModulus() const { return modulus_; }

  // Limiting pressure at impact speed v (iterated with the contact radius it implies) and the rest.
  double limitingPressure(double impactSpeed) const;
  double yieldVelocity(double impactSpeed) const;
  double restitution(double impactSpeed) const;
  // Contact radius at maximum compression for a given p_y (Hertz below v_y, Thornton's plastic loading
  // F = F_y + pi p_y R* (delta - delta_y) above, a^2 = R* delta).
  double maxContactRadius(double impactSpeed, double limitingPressure) const;

private:
  double pressureAtRate(double strainRate) const;

  double radius_, mass_, modulus_;
  std::vector<YieldSource> sources_;
};

} // namespace pdamp
