#include "engine/fea/HardeningCurve.h"

#include "core/Errors.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pdamp {

HardeningCurve::HardeningCurve(std::vector<Point> points) : points_(std::move(points)) {
  if (points_.empty()) throw InputError("hardening curve: at least one point (p = 0, sigma_y) is required");
  if (points_.front().plasticStrain != 0.0)
    throw InputError("hardening curve: the first point must be at plastic strain 0");
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Point& pt = points_[k];
    if (!(pt.yieldStress > 0.0) || !std::isfinite(pt.yieldStress))
      throw InputError("hardening curve: point " + std::to_string(k) + " has a non-positive yield stress");
    if (k == 0) continue;
    if (!(pt.plasticStrain > points_[k - 1].plasticStrain))
      throw InputError("hardening curve: plastic strains must increase strictly (point " + std::to_string(k) +
                       ")");
    if (pt.yieldStress < points_[k - 1].yieldStress)
      throw InputError("hardening curve: softening is not supported (point " + std::to_string(k) +
                       "); the flow stress must not decrease");
  }
}

HardeningCurve HardeningCurve::perfectlyPlastic(double yieldStress) {
  return HardeningCurve({{0.0, yieldStress}});
}

std::size_t HardeningCurve::segment(double p) const {
  // Few points (< 20): a linear scan beats a binary search and keeps the code obvious.
  std::size_t k = 0;
  while (k + 1 < points_.size() && p >= points_[k + 1].plasticStrain) ++k;
  return k;
}

std::pair<double, double> HardeningCurve::evaluate(double p) const {
  const std::size_t k = segment(p);
  if (k + 1 >= points_.size()) return {points_.back().yieldStress, 0.0};
  const Point& a = points_[k];
  const Point& b = points_[k + 1];
  const double h = (b.yieldStress - a.yieldStress) / (b.plasticStrain - a.plasticStrain);
  return {a.yieldStress + h * (p - a.plasticStrain), h};
}

} // namespace pdamp
