#pragma once
// One normal impact, sphere on sphere or sphere on a wall, simulated with the same DemSystem, contact laws
// and integrators as a damper run; measures the restitution and the contact duration.
#include "engine/contact/RestitutionModel.h"
#include "engine/particles/Material.h"
#include "engine/system/DemSystem.h"

#include <memory>
#include <optional>

namespace pdamp {

enum class BinaryImpactPair { SphereSphere, SphereWall };

struct BinaryImpactSetup {
  BinaryImpactPair pair = BinaryImpactPair::SphereSphere;
  Material sphere;
  Material wall; // used for SphereWall
  double radius = 0.005;
  std::shared_ptr<const RestitutionModel> restitution;
  double speed = 1.0; // relative normal approach speed [m/s]
  IntegratorChoice integrator = IntegratorChoice::Gear5;
  std::optional<double> dt; // default: the auto rule at this impact speed
  NormalLaw law = NormalLaw::Gonthier;
  std::optional<double> linearReferenceSpeed; // linear law: default, the impact speed
  double maxOverlapRatio = 0.05;              // overlap / R* at which the run stops (DemSettings)
};

struct BinaryImpactResult {
  double restitution = 0.0;      // -(relative normal speed after) / (before)
  double contactTime = 0.0;      // from first touch to separation, overlap zero crossings interpolated [s]
  double hertzContactTime = 0.0; // elastic Hertz t_c at this speed [s]
  double lawContactTime = 0.0;   // the law's own: Hertz's, or the linear law's pi/omega_d [s]
  double maxOverlap = 0.0;       // [m]
  double dt = 0.0;
  long steps = 0;
};

BinaryImpactResult simulateBinaryImpact(const BinaryImpactSetup& setup);

} // namespace pdamp
