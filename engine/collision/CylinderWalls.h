#pragma once
// The inner walls of a closed cylinder as analytic surfaces in the container frame: the curved wall of
// radius R about a coordinate axis through the origin, and two flat caps across that axis (the lower at `lo`,
// the upper, adjustable one at `hi`). Three walls, each a handful of flops; no tessellation error.
//
// Contact stiffness: like every wall in pdamp the curved wall is treated as flat for the Hertz radius
// (R* = r, not r R / (R - r)), so the analytic and the meshed cylinder model the same contact.
#include "core/Vec3.h"

#include <cmath>

namespace pdamp {

struct CylinderWalls {
  int axis = 2;        // 0, 1, 2: the cylinder axis is the container's x, y or z axis
  double radius = 0.0; // inner radius [m]
  double lo = 0.0;     // lower cap, along the axis [m]
  double hi = 0.0;     // upper cap, along the axis [m]

  static constexpr int kWallCount = 3; // 0: curved wall, 1: cap at lo, 2: cap at hi

  // The three overlaps (> 0 in contact) of a sphere at p of radius r, and the curved wall's inward unit
  // normal (towards the axis; zero on the axis, where the sphere cannot touch the curved wall).
  void overlaps(const Vec3& p, double r, double (&out)[kWallCount], Vec3& curvedNormal) const {
    // Built component by component, not by zeroing radial[axis] in place: a vector read back after a
    // one-component store stalls (BoxWalls::inwardNormal).
    const Vec3 radial(axis == 0 ? 0.0 : p.x(), axis == 1 ? 0.0 : p.y(), axis == 2 ? 0.0 : p.z());
    const double rho = radial.norm();
    out[0] = r - (radius - rho);
    out[1] = r - (p[axis] - lo);
    out[2] = r - (hi - p[axis]);
    curvedNormal = rho > 0.0 ? Vec3(-radial / rho) : Vec3::Zero();
  }
  // Inward normal of cap 1 or 2.
  Vec3 capNormal(int w) const {
    const double s = w == 1 ? 1.0 : -1.0;
    return Vec3(axis == 0 ? s : 0.0, axis == 1 ? s : 0.0, axis == 2 ? s : 0.0);
  }
  double length() const { return hi - lo; }
  double volume() const { return 3.14159265358979323846 * radius * radius * length(); }
  bool fits(const Vec3& p, double r) const {
    // Built component by component, not by zeroing radial[axis] in place: a vector read back after a
    // one-component store stalls (BoxWalls::inwardNormal).
    const Vec3 radial(axis == 0 ? 0.0 : p.x(), axis == 1 ? 0.0 : p.y(), axis == 2 ? 0.0 : p.z());
    const double slack = 1e-9 * r;
    return radial.norm() <= radius - r + slack && p[axis] >= lo + r - slack && p[axis] <= hi - r + slack;
  }
};

} // namespace pdamp
