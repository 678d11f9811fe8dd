#pragma once
// Prescribed container translation x(t) = X sin(Omega t) along a unit direction (paper Eq. 1), with its
// analytic derivatives so wall velocities are exact at every contact.
#include "core/Vec3.h"

#include <cmath>

namespace pdamp {

class SineMotion {
public:
  SineMotion() = default;
  SineMotion(const Vec3& direction, double amplitude, double omega)
      : direction_(direction.normalized()), amplitude_(amplitude), omega_(omega) {}

  double displacement(double t) const { return amplitude_ * std::sin(omega_ * t); }
  double speed(double t) const { return amplitude_ * omega_ * std::cos(omega_ * t); }
  double acceleration(double t) const { return -amplitude_ * omega_ * omega_ * std::sin(omega_ * t); }

  Vec3 position(double t) const { return displacement(t) * direction_; }
  Vec3 velocity(double t) const { return speed(t) * direction_; }

  const Vec3& direction() const { return direction_; }
  double amplitude() const { return amplitude_; }
  double omega() const { return omega_; }
  double speedAmplitude() const { return amplitude_ * omega_; }

private:
  Vec3 direction_ = Vec3(1, 0, 0);
  double amplitude_ = 0.0;
  double omega_ = 0.0;
};

} // namespace pdamp
