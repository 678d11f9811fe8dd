#pragma once
// The state of a particle bed in the container frame (origin at the box centre, axes along its edges,
// container at rest): what a fill produces, settling refines, state files store, and every excitation point
// of a scenario starts from.
#include "core/Vec3.h"

#include <vector>

namespace pdamp {

struct BedState {
  std::vector<double> radius, density;
  std::vector<int> material; // index into the run's particle materials
  std::vector<Vec3> x, v, w;

  std::size_t size() const { return radius.size(); }
  void add(double r, double rho, int mat, const Vec3& pos, const Vec3& vel = Vec3::Zero(),
           const Vec3& omega = Vec3::Zero()) {
    radius.push_back(r);
    density.push_back(rho);
    material.push_back(mat);
    x.push_back(pos);
    v.push_back(vel);
    w.push_back(omega);
  }
};

} // namespace pdamp
