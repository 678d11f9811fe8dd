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

  // The overlaps (> 0 in contact) of a sphere with the two walls across axis a: the one at -half[a] in
  // `lower`, the one at +half[a] in `upper`. p: the sphere centre's coordinate a in the container frame,
  // r its radius; for one sphere (double) or a register's width of them (lanes::Real), with one formula.
  template <class T> void axisOverlaps(int a, const T& p, const T& r, T& lower, T& upper) const {
    const T q = p - centre[a];
    lower = r - (q + half[a]);
    upper = r - (half[a] - q);
  }
  // Overlap of a sphere (centre p in the container frame, radius r) with wall w; > 0 in contact.
  double overlap(int w, const Vec3& p, double r) const {
    double lower, upper;
    axisOverlaps(w / 2, p[w / 2], r, lower, upper);
    return (w % 2 == 0) ? lower : upper;
  }
  // All six overlaps at once, branch-free.
  void overlaps(const Vec3& p, double r, double (&out)[kWallCount]) const {
    for (int a = 0; a < 3; ++a) axisOverlaps(a, p[a], r, out[2 * a], out[2 * a + 1]);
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
