#pragma once
// Velocity Verlet (docs/physics.md 4.4), kept beside Gear5 for comparison, and the integrator of LIGGGHTS
// (fix nve/sphere), which the side by side runs. Velocity-dependent forces are evaluated with the half-step
// velocity v* = v_n + a_n dt/2, the usual DEM compromise.
#include "engine/integrator/Integrator.h"

#include <vector>

namespace pdamp {

class VelocityVerlet final : public Integrator {
public:
  void initialize(ParticleSet& p, double dt, bool rotation) override;
  void predict(ParticleSet& p) override;
  void correct(ParticleSet& p) override;
  // The second half kick and the next step's first half kick and drift in one pass.
  void correctAndPredict(ParticleSet& p) override;
  void setTimeStep(double dt) override { dt_ = dt; }
  double timeStep() const override { return dt_; }
  std::string name() const override { return "verlet"; }

private:
  // One pass over the flat components (ComponentPasses.h): the half kick with the new forces, then the
  // next half kick and drift, either or both, each component by the same expressions.
  template <bool Correct, bool Predict> void pass(ParticleSet& p);

  double dt_ = 0.0;
  bool rotation_ = false;
  std::vector<double> a_, alpha_;              // 3N: accelerations of the last force evaluation
  std::vector<double> invMass3_, invInertia3_; // 3N: 1/m and 1/I repeated per component
};

} // namespace pdamp
