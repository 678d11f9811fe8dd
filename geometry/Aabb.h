#pragma once
// Axis-aligned bounding box in double precision.
#include "core/Vec3.h"

#include <limits>

namespace pdamp {

struct Aabb {
  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 upper = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool isEmpty() const { return !(lower.array() <= upper.array()).all(); }
  void extend(const Vec3& p) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  Vec3 size() const { return isEmpty() ? Vec3::Zero() : Vec3(upper - lower); }
  Vec3 centre() const { return 0.5 * (lower + upper); }
  double diagonal() const { return size().norm(); }
  bool contains(const Vec3& p) const {
    return (lower.array() <= p.array()).all() && (p.array() <= upper.array()).all();
  }
  // True if the boxes overlap or touch.
  bool overlaps(const Aabb& o) const {
    return (lower.array() <= o.upper.array()).all() && (o.lower.array() <= upper.array()).all();
  }
};

} // namespace pdamp
