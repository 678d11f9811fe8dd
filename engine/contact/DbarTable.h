#pragma once
// dbar(e)/e of the Gonthier law on a fine grid of e, for restitution models whose e varies with the impact
// speed: a contact created or re-struck then costs an interpolation, not a 60-step bisection. Built once
// from the exact solver (DbarSolver); the grid is fine enough that the restitution the interpolated factor
// delivers is within 1e-6 of the requested e (test DbarTable.DeliversRequestedRestitution).
#include <vector>

namespace pdamp {

class DbarTable {
public:
  static const DbarTable& instance(); // built on first use, thread-safe

  // e is clamped to [kMinE, kMaxE] (docs/physics.md 7.4).
  double factor(double e) const;
  static constexpr double kMinE = 0.05, kMaxE = 0.999;

private:
  DbarTable();
  std::vector<double> dbar_; // dbar(e) at e_k = kMinE + k h
  double h_;
};

} // namespace pdamp
