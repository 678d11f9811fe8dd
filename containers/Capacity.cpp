#include "containers/Capacity.h"

#include "containers/SizePlausibility.h"
#include "geometry/LatticeFill.h"

namespace pdamp {

int capacity(const Container& container, double radius, const Vec3& down) {
  int n = 0;
  for (const FillRegion& r : container.fillRegions(down)) {
    const Aabb b = r.walls.bounds();
    checkLatticeSize(b, radius); // before the lattice allocates anything
    const ContainerWalls& walls = r.walls;
    // A box region is its bounds: every lattice site fits, no test needed.
    SiteFilter keep;
    if (walls.kind() != ContainerWalls::Kind::Box)
      keep = [&walls, radius](const Vec3& p) { return walls.fits(p, radius); };
    n += latticeCapacity(b.lower, b.upper, radius, r.downSign * Vec3::Unit(r.axis), keep);
  }
  return n;
}

ClearanceEstimate clearanceEstimate(const Container& container, int count, double radius, const Vec3& down,
                                    const Vec3& excitation) {
  return clearanceEstimate(container, count, capacity(container, radius, down), excitation);
}

ClearanceEstimate clearanceEstimate(const Container& container, int count, int nMax, const Vec3& excitation) {
  ClearanceEstimate c;
  c.nMax = nMax;
  c.fillRatio = c.nMax > 0 ? static_cast<double>(count) / c.nMax : 0.0;
  c.kappa = 1.0 - c.fillRatio;
  c.length = container.innerLength(excitation.normalized());
  c.clearance = c.kappa * c.length;
  return c;
}

} // namespace pdamp
