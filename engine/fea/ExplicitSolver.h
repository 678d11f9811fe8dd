#pragma once
// Explicit axisymmetric dynamics for the sphere-impact FEA (docs/physics.md 8.2-8.5).
//
// Small-strain kinematics (B from the reference configuration; contact in current coordinates), 4-node
// quads with one-point quadrature and Flanagan-Belytschko stiffness hourglass control, row-sum lumped mass
// (2x2 Gauss, so axis nodes carry mass), central differences at a fixed step from an element-eigenvalue
// bound. Everything is per radian: the 2 pi appears in neither mass nor force (docs/physics.md 8.4) and
// only in the reported forces, masses and energies. Contact: a rigid frictionless plane by kinematic
// constraint, or two deformable bodies by a two-pass node-to-segment penalty.
#include "engine/fea/AxisymmetricMesh.h"
#include "engine/fea/J2PerzynaMaterial.h"

#include <vector>

namespace pdamp {

// How two deformable bodies are kept apart (docs/physics.md 8.5).
enum class SurfaceContactMethod {
  // Forward-increment constraint (Carpenter, Taylor & Katona 1991): contact forces chosen so no slave node
  // ends the step inside a master segment, by projected Gauss-Seidel over the active node-segment pairs.
  // No penetration and no effect on the stable step.
  Kinematic,
  // Penalty k = penaltyScale m*/dt^2: at the stability limit its spring is only as stiff as about one
  // element, so penetration / delta_max ~ h/a (several % with 10 elements across the contact radius).
  Penalty,
};

struct SolverOptions {
  // dt = timeStepFactor * 2 / omega_max with omega_max the largest element eigenfrequency, an upper bound
  // of the mesh's (Irons' element eigenvalue theorem). Leave room for the penalty springs.
  double timeStepFactor = 0.8;
  double hourglassCoefficient = 0.05; // eps_hg of docs/physics.md 8.2
  // Penalty stiffness k = s m*/dt^2 per contact (m* the reduced slave-master mass): omega dt = sqrt(s).
  double penaltyScale = 0.5;
  SurfaceContactMethod surfaceContact = SurfaceContactMethod::Kinematic;
};

// Energies of all bodies [J] (2 pi included). internal = stress work (elastic + plastic); plastic = the part
// dissipated by plastic flow; contactWork = work the contact forces did on the bodies (negative: taken out).
struct EnergyState {
  double initial = 0.0;
  double kinetic = 0.0;
  double internal = 0.0;
  double plastic = 0.0;
  double hourglass = 0.0;
  double contactWork = 0.0;
  // (E_kin + W_int + E_hg - W_contact - E_0) / E_0: the discrete energy balance (docs/physics.md 8.6).
  double balanceError() const { return (kinetic + internal + hourglass - contactWork - initial) / initial; }
};

class ExplicitSolver {
public:
  explicit ExplicitSolver(SolverOptions options = {});

  // Adds a body moving rigidly at velocityZ; returns its id. Axis nodes get u_r = 0, clamped nodes are fixed.
  int addBody(const AxisymmetricMesh& mesh, const J2PerzynaMaterial& material, double velocityZ);
  // Rigid frictionless plane z = zPlane below the body's contact surface (kinematic constraint, 8.5 (b)).
  void addRigidPlane(int body, double zPlane);
  // Frictionless contact between the two bodies' contact surfaces: node-to-segment, each surface slave once
  // (two passes), reactions spread to the master segment by its linear shape functions (8.5); kinematic or
  // penalty as SolverOptions::surfaceContact says.
  void addSurfaceContact(int bodyA, int bodyB);

  // Masses, element operators, time step. Call once after the bodies and contacts are added.
  void initialize();
  // One central-difference step.
  void step();

  double time() const { return time_; }
  double timeStep() const { return dt_; }
  long steps() const { return steps_; }
  int nodeCount() const { return static_cast<int>(r0_.size()); }
  int elementCount() const { return static_cast<int>(hoop_.size()); }

  // Energies at the last completed step (all bodies).
  const EnergyState& energy() const { return energy_; }
  // Axial contact force on a body [N] at the last step (upwards positive).
  double contactForce(int body) const;
  double bodyMass(int body) const;
  // Momentum / mass, the exact rigid-body axial velocity (docs/physics.md 8.6), at the last step.
  double meanVelocityZ(int body) const;
  // Kinetic energy of a body [J] at the last step.
  double kineticEnergy(int body) const;
  // Axial velocity of a body's node (local index) at the last step.
  double nodeVelocityZ(int body, int localNode) const;
  int centreNode(int body) const;
  double maxPlasticStrain(int body) const;
  // Largest penetration of a slave node into a master segment seen so far [m] (penalty: the spring
  // compression; kinematic: the residual after the constraint solve; 0 for the rigid plane).
  double maxPenetration() const { return maxPenetration_; }

private:
  struct Body {
    int nodeBegin = 0, nodeEnd = 0, elemBegin = 0, elemEnd = 0;
    J2PerzynaMaterial material;
    std::vector<int> surface; // global node ids, ordered from the axis
    bool surfaceLeft = true;  // body lies left of the surface walked in chain order
    int centre = -1;          // global id or -1
  };
  struct Plane {
    int body;
    double z;
  };
  struct SurfacePass {
    int slave, master;
  };
  struct Hit {   // one active contact of this step, for the contact work: force (fr, fz) per radian on
    int s, a, b; // slave s, -(1 - xi) and -xi of it on master nodes a, b (a = -1: rigid plane)
    double fr, fz, xi;
  };

  void computeElementForces(const Body& body);
  // Master segment under slave node (xs, ys) at the current configuration: nodes a, b, parameter xi,
  // outward normal (nr, nz) and signed gap. False when the node lies beyond the master surface.
  struct Projection {
    int a, b;
    double xi, nr, nz, gap;
  };
  bool project(const Body& master, double xs, double ys, Projection& p) const;
  void computePenaltyForces();
  void applySurfaceConstraints();
  void applyPlanes();
  static bool surfaceIsLeft(const AxisymmetricMesh& mesh);
  double elementTimeStep(int e, const J2PerzynaMaterial& mat, const double* elemMass) const;

  SolverOptions options_;
  std::vector<Body> bodies_;
  std::vector<Plane> planes_;
  std::vector<SurfacePass> passes_;
  bool initialized_ = false;

  // Nodes (structure of arrays).
  std::vector<double> r0_, z0_, ur_, uz_, vr_, vz_, vrPrev_, vzPrev_, fr_, fz_, mass_, freeR_, freeZ_;
  // Elements: 4 entries per element for connectivity, gradients, hourglass vector and stress (rr, zz, tt,
  // rz).
  std::vector<int> conn_;
  std::vector<double> br_, bz_, gam_, sig_;
  std::vector<double> hoop_, weight_, khg_, eqps_, yield_; // yield_: cached sigma_y(eqps)

  struct Constraint { // kinematic node-to-segment pair of this step
    int s, a, b, slaveBody, masterBody;
    double xi, nr, nz, w, force;
  };
  std::vector<Hit> hits_;
  std::vector<Constraint> constraints_;
  std::vector<double> chainR_;       // scratch: current r along a master chain
  std::vector<double> contactForce_; // per body, per radian, this step
  double dt_ = 0.0;
  double time_ = 0.0;
  long steps_ = 0;
  double maxPenetration_ = 0.0;
  double gapTolerance_ = 0.0; // constraint solve: converged gap change [m]
  // Per radian accumulators.
  double wInternal_ = 0.0, wPlastic_ = 0.0, eHourglass_ = 0.0, wContact_ = 0.0, eKinetic_ = 0.0,
         eInitial_ = 0.0;
  EnergyState energy_;
};

} // namespace pdamp
