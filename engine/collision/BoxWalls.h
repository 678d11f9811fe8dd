#pragma once
// The six inner walls of a rectangular box as analytic planes in the container frame (axes along its edges).
// A primitive needs no mesh: each wall test is one subtraction. A plain cuboid is centred on the frame's
// origin; the compartments between horizontal inserts are boxes off the origin (`centre`).
#include "core/Vec3.h"

#include <cmath>

namespace pdamp {

struct BoxWalls {
  Vec3 half = Vec3::Zero();   // half inner edge lengths [m]
  Vec3 centre = Vec3::Zero(); // box centre in the container frame [m]

  static constexpr int kWallCount = 6; // index 2a: wall at -half[a]; 2a+1: wall at +half[a]

  // Overlap of a sphere (centre p in the container frame, radius r) with wall w; > 0 in contact.
  double overlap(int w, const Vec3& p, double r) const {
    const int axis = w / 2;
    const double q = p[axis] - centre[axis];
    return (w % 2 == 0) ? r - (q + half[axis]) : r - (half[axis] - q);
  }
  // All six overlaps at once, branch-free, with exactly the arithmetic of overlap().
  void overlaps(const Vec3& p, double r, double (&out)[kWallCount]) const {
    for (int a = 0; a < 3; ++a) {
      const double q = p[a] - centre[a];
      out[2 * a] = r - (q + half[a]);
      out[2 * a + 1] = r - (half[a] - q);
    }
  }
  // Unit normal pointing from wall w into the box (towards the sphere). Read from a table: writing one
  // component into a zeroed vector and reading the vector back stalls the load on the partial store, which
  // cost a fifth of the wall pass.
  static Vec3 inwardNormal(int w) {
    static constexpr double kNormals[kWallCount][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                                       {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    const double* n = kNormals[w];
    return Vec3(n[0], n[1], n[2]);
  }
  double volume() const { return 8.0 * half.x() * half.y() * half.z(); }
  // Does a sphere at p fit without touching a wall (within a relative slack of 1e-9 r)?
  bool fits(const Vec3& p, double r) const {
    for (int a = 0; a < 3; ++a)
      if (std::abs(p[a] - centre[a]) > half[a] - r + 1e-9 * r) return false;
    return true;
  }
};

} // namespace pdamp
