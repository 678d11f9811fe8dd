#pragma once
// Quasi-static flow curve sigma_y(p) of an isotropically hardening metal: piecewise linear in the equivalent
// plastic strain p, constant beyond the last point (docs/physics.md 8.3).
#include <span>
#include <utility>
#include <vector>

namespace pdamp {

class HardeningCurve {
public:
  struct Point {
    double plasticStrain; // equivalent plastic strain p [-]
    double yieldStress;   // quasi-static flow stress [Pa]
  };

  HardeningCurve() = default;
  // Points must start at p = 0, have strictly increasing p and non-decreasing stress (the return map relies
  // on sigma_y being non-decreasing for a unique root). Throws InputError otherwise.
  explicit HardeningCurve(std::vector<Point> points);
  // A flat curve: elastic-perfectly plastic.
  static HardeningCurve perfectlyPlastic(double yieldStress);

  bool empty() const { return points_.empty(); }
  std::span<const Point> points() const { return points_; }
  double initialYieldStress() const { return points_.front().yieldStress; }

  // sigma_y(p) and its slope dsigma_y/dp (right derivative at a kink).
  double yieldStress(double p) const { return evaluate(p).first; }
  double slope(double p) const { return evaluate(p).second; }
  std::pair<double, double> evaluate(double p) const;

  // Index of the linear segment containing p (segment k spans points k..k+1; the last index means the
  // constant extension beyond the final point).
  std::size_t segment(double p) const;

private:
  std::vector<Point> points_;
};

} // namespace pdamp
