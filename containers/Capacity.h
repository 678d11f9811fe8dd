#pragma once
// N_max: how many spheres of one radius the container holds, from the densest fill pdamp's fill method
// reaches there (the ordered layers of geometry/LatticeFill, kept where a sphere fits the cavity, summed
// over compartments). Deterministic; a random pour is far looser. With it the relative clearance of paper
// Eq. (21), kappa = 1 - N / N_max, and the clearance h = kappa L along the excitation.
#include "containers/Container.h"

namespace pdamp {

int capacity(const Container& container, double radius, const Vec3& down);

struct ClearanceEstimate {
  int nMax = 0;
  double fillRatio = 0; // N / N_max
  double kappa = 0;     // 1 - N / N_max (paper Eq. 21)
  double length = 0;    // inner length along the excitation [m]
  double clearance = 0; // kappa * length [m]
};
ClearanceEstimate clearanceEstimate(const Container& container, int count, double radius, const Vec3& down,
                                    const Vec3& excitation);
// The same with N_max known (e.g. from the bed preparation).
ClearanceEstimate clearanceEstimate(const Container& container, int count, int nMax, const Vec3& excitation);

} // namespace pdamp
