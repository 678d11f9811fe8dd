#pragma once
// Fifth-order Gear predictor-corrector in Nordsieck form (Gear 1971; Allen & Tildesley 1987).
// Translation: 6 scaled values y_k = dt^k/k! x^(k), corrector set for velocity-dependent forces
// (3/16, 251/360, 1, 11/18, 1/6, 1/60), docs/physics.md 4.2. Rotation (I w' = M is first order):
// 5 scaled values of w with (251/720, 1, 11/12, 1/3, 1/24), which is the same scheme the translational set
// applies to the velocity chain, so both share order and stability (docs/physics.md 4.3).
#include "engine/integrator/Integrator.h"

#include <array>
#include <vector>

namespace pdamp {

class Gear5 final : public Integrator {
public:
  void initialize(ParticleSet& p, double dt, bool rotation) override;
  void predict(ParticleSet& p) override;
  void correct(ParticleSet& p) override;
  void correctAndPredict(ParticleSet& p) override;
  void setTimeStep(double dt) override;
  double timeStep() const override { return dt_; }
  std::string name() const override { return "gear5"; }

  // Exact start values of the third to fifth derivatives (tests of the convergence order need them;
  // a DEM start leaves them zero and the corrector builds them up).
  void setHigherDerivatives(std::size_t i, const Vec3& d3, const Vec3& d4, const Vec3& d5);

private:
  void updateScales(const ParticleSet& p);
  // One pass over the arrays: the corrector, the predictor, or both per component (correctAndPredict).
  template <bool Correct, bool Predict> void pass(ParticleSet& p);

  double dt_ = 0.0;
  bool rotation_ = false;
  // Translational Nordsieck values y1..y5 (y0 is ParticleSet::x).
  std::array<std::vector<Vec3>, 6> y_;
  // Rotational Nordsieck values z1..z4 (z0 is ParticleSet::w).
  std::array<std::vector<Vec3>, 5> z_;
  // Per Cartesian component: dt^2 / (2 m) and dt / I, so the correctors are flat loops.
  std::vector<double> accelScale_, spinScale_;
};

} // namespace pdamp
