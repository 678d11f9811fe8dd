#pragma once
// Gravity as the scenarios quote it: the standard value behind Gamma, and the direction a bed falls.
#include "core/Vec3.h"

namespace pdamp {

// Standard gravity used to convert between stroke and Gamma (Gamma = X Omega^2 / g0), whatever a scenario's
// gravity vector is (zero-g runs still quote Gamma).
inline constexpr double kStandardGravity = 9.81;

// The direction a bed falls and is filled along: gravity's, or -z when there is none (zero-g runs still
// fill, measure capacity and clearance along the container's usual floor).
inline Vec3 downDirection(const Vec3& gravity) {
  return gravity.norm() > 0.0 ? Vec3(gravity.normalized()) : Vec3(0, 0, -1);
}

} // namespace pdamp
