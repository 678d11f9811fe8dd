#pragma once
// Normal impact of an elastic-viscoplastic sphere, simulated by axisymmetric explicit FEA, giving the
// velocity-dependent coefficient of restitution e(v) for DEM tables (paper Sect. 3.2.3, docs/physics.md 8).
// Runs offline; never inside a DEM step.
#include "engine/fea/ExplicitSolver.h"
#include "engine/fea/FeaMaterialLibrary.h"
#include "engine/fea/J2PerzynaMaterial.h"
#include "engine/fea/MeshGrading.h"

#include <functional>
#include <span>
#include <vector>

namespace pdamp {

enum class ImpactPartner {
  RigidPlane,      // rigid frictionless plane (a code test: far too stiff for a real wall, 8.1)
  SameSphere,      // an identical sphere: by symmetry one sphere at v/2 on a rigid frictionless plane (8.1)
  ClampedCylinder, // the paper's wall: cylinder, diameter = length = sphere diameter, contour clamped (8.5)
};

struct ImpactSetup {
  J2PerzynaMaterial sphereMaterial = FeaMaterialLibrary::s235();
  double radius = 5e-3; // sphere radius [m]
  ImpactPartner partner = ImpactPartner::SameSphere;
  J2PerzynaMaterial partnerMaterial = FeaMaterialLibrary::al6060(); // ClampedCylinder only
  double impactSpeed = 1.0; // relative normal speed of the two bodies before impact [m/s]
  MeshGrading mesh;
  SolverOptions solver;
  // Give up (NumericalError) if the bodies have not separated after this many elastic Hertz contact times.
  double maxTimeOverHertz = 20.0;
};

struct ImpactResult {
  double impactSpeed = 0.0;           // relative approach speed [m/s]
  double restitution = 0.0;           // e from the mass-weighted mean axial velocity (8.6; paper Eq. 17)
  double restitutionCentreNode = 0.0; // the paper's measure: centre-node velocity, mean of the last 200 steps
  double contactTime = 0.0;           // first to last step with a contact force [s]
  double hertzContactTime = 0.0;      // Hertz estimate for the same pair and speed [s] (docs/physics.md 2)
  double maxContactForce = 0.0;       // [N]
  double maxPlasticStrain = 0.0;      // largest equivalent plastic strain in either body
  double sphereMaxPlasticStrain = 0.0;
  double partnerMaxPlasticStrain = 0.0; // cylinder only
  double energyBalanceError = 0.0;      // max over the run of |balance| / initial kinetic energy
  double hourglassFraction = 0.0;       // max hourglass energy / max internal energy
  double plasticDissipation = 0.0;      // plastic work at the end / initial kinetic energy
  double vibrationEnergy = 0.0;         // sphere's E_kin - M V^2 / 2 after rebound / initial kinetic energy
  double maxPenetration = 0.0;          // penalty penetration [m] (cylinder only)
  double timeStep = 0.0;                // [s]
  long steps = 0;
  int elements = 0; // of one sphere plus the partner's
  double wallSeconds = 0.0;
};

// Called after each impact of a table: (index done, total, its result).
using ImpactProgress = std::function<void(std::size_t, std::size_t, const ImpactResult&)>;

// Builds the meshes once and runs impacts at any speed.
class ImpactSimulation {
public:
  explicit ImpactSimulation(ImpactSetup setup); // InputError on invalid set-up
  ImpactResult run(double impactSpeed) const;
  const ImpactSetup& setup() const { return setup_; }
  const AxisymmetricMesh& sphereMesh() const { return sphereMesh_; }
  const AxisymmetricMesh& partnerMesh() const { return partnerMesh_; } // empty unless ClampedCylinder
  // Elastic Hertz contact time 2.868 (m*^2 / (R* E*^2 v))^(1/5) for this pair (docs/physics.md 2).
  double hertzContactTime(double impactSpeed) const;

private:
  ImpactSetup setup_;
  AxisymmetricMesh sphereMesh_;
  AxisymmetricMesh partnerMesh_;
};

ImpactResult simulateImpact(const ImpactSetup& setup);
std::vector<ImpactResult> restitutionTable(const ImpactSetup& setup, std::span<const double> speeds,
                                           const ImpactProgress& progress = {});
// n speeds from lo to hi, equally spaced in log v.
std::vector<double> logSpacedSpeeds(double lo, double hi, int n);

} // namespace pdamp
