#pragma once
// All spheres of a simulation as a structure of arrays: one flat array per field, indexed by particle.
// The step loop walks these arrays; nothing here allocates once the set is built.
#include "core/Vec3.h"

#include <cstddef>
#include <vector>

namespace pdamp {

class ParticleSet {
public:
  // Appends one sphere (SI units); returns its index, which is also its stable id.
  int add(double radius, double density, int materialId, const Vec3& position, const Vec3& velocity,
          const Vec3& angularVelocity = Vec3::Zero());

  std::size_t size() const { return radius.size(); }
  void clearForces();

  double totalMass() const;
  // Translational plus rotational kinetic energy in the lab frame [J].
  double kineticEnergy() const;

  // Kinematic state (lab frame).
  std::vector<Vec3> x, v, w;
  // Accumulated per step by the contact loop and gravity.
  std::vector<Vec3> force, torque;
  // Constant per particle.
  std::vector<double> radius, mass, invMass, inertia, invInertia, density;
  std::vector<int> material;
};

} // namespace pdamp
