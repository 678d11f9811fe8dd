#include "geometry/LatticeFill.h"

#include "core/Errors.h"
#include "core/SplitMix.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace pdamp {

namespace {

constexpr double kTol = 1e-9; // relative slack so a sphere exactly fitting a wall is kept

// Grid coordinates along one axis: first at lo + shift, pitch 2r, last <= hi.
std::vector<double> gridLine(double lo, double hi, double r, double shift = 0.0) {
  std::vector<double> out;
  for (double u = lo + shift; u <= hi + kTol * r; u += 2.0 * r) out.push_back(u);
  return out;
}

// The shift that centres the A grid in [lo + r, hi - r] (half the room a wall-started grid leaves over): a
// curved cavity holds more of a grid centred on its axis. The B grid takes the same shift, so it stays in the
// hollows of A.
double centringShift(double lo, double hi, double r) {
  const std::vector<double> line = gridLine(lo + r, hi - r, r);
  return line.empty() ? 0.0 : 0.5 * std::max(0.0, (hi - r) - line.back());
}

struct Lattice {
  int axis = 2, b = 0, c = 1;
  double sign = -1.0;  // direction of "down" along axis
  bool hollow = false; // square and hollow layers in turn; otherwise square on square
  std::vector<std::vector<Vec3>> layers;
  int sites() const {
    int n = 0;
    for (const auto& layer : layers) n += static_cast<int>(layer.size());
    return n;
  }
};

// The lattice in the box [lo, hi]; `keep` (if set) drops sites where a sphere does not fit the real cavity.
// allowHollow false stacks square layers directly.
Lattice buildLattice(const Vec3& lo, const Vec3& hi, double r, const Vec3& down, const SiteFilter& keep,
                     bool allowHollow) {
  Lattice L;
  if (down.norm() > 0.0) {
    down.cwiseAbs().maxCoeff(&L.axis);
    L.sign = down[L.axis] < 0.0 ? -1.0 : 1.0;
  }
  L.b = (L.axis + 1) % 3;
  L.c = (L.axis + 2) % 3;
  // A box's lattice starts at its walls; a filtered (curved or meshed) cavity's is centred in its bounds.
  const bool centred = static_cast<bool>(keep);
  const double sB = centred ? centringShift(lo[L.b], hi[L.b], r) : 0.0;
  const double sC = centred ? centringShift(lo[L.c], hi[L.c], r) : 0.0;
  const std::vector<double> aB = gridLine(lo[L.b] + r, hi[L.b] - r, r, sB);
  const std::vector<double> aC = gridLine(lo[L.c] + r, hi[L.c] - r, r, sC);
  const std::vector<double> bB = gridLine(lo[L.b] + 2.0 * r, hi[L.b] - r, r, sB);
  const std::vector<double> bC = gridLine(lo[L.c] + 2.0 * r, hi[L.c] - r, r, sC);
  if (aB.empty() || aC.empty()) return L; // narrower than one sphere
  // Hollow layers only where they exist; otherwise square layers stack directly (pitch 2r).
  const bool hollow = allowHollow && !bB.empty() && !bC.empty();
  L.hollow = hollow;
  const double pitch = hollow ? r * std::sqrt(2.0) : 2.0 * r;
  const double height = hi[L.axis] - lo[L.axis];
  for (int k = 0;; ++k) {
    const double u = r + k * pitch; // centre height above the bottom wall
    if (u > height - r + kTol * r) break;
    const bool isA = !hollow || k % 2 == 0;
    const auto& gb = isA ? aB : bB;
    const auto& gc = isA ? aC : bC;
    std::vector<Vec3> layer;
    for (double vb : gb) {
      for (double vc : gc) {
        Vec3 s;
        s[L.axis] = L.sign < 0.0 ? lo[L.axis] + u : hi[L.axis] - u; // u above the bottom wall
        s[L.b] = vb;
        s[L.c] = vc;
        if (!keep || keep(s)) layer.push_back(s);
      }
    }
    L.layers.push_back(std::move(layer));
  }
  return L;
}

// The stacking that holds more here. Hollow stacking is the denser in bulk (layers r sqrt(2) apart), but
// where the height leaves room for one layer more at pitch 2r than at r sqrt(2) (a cuboid two spheres
// high: 2 square layers of 32 against 32 + 21) square on square holds more. A tie keeps the hollow one.
Lattice bestLattice(const Vec3& lo, const Vec3& hi, double r, const Vec3& down, const SiteFilter& keep) {
  Lattice hollow = buildLattice(lo, hi, r, down, keep, true);
  if (!hollow.hollow) return hollow;
  Lattice square = buildLattice(lo, hi, r, down, keep, false);
  return square.sites() > hollow.sites() ? square : hollow;
}

} // namespace

int latticeCapacity(const Vec3& half, double siteRadius, const Vec3& down) {
  return latticeCapacity(-half, half, siteRadius, down, {});
}

int latticeCapacity(const Vec3& lo, const Vec3& hi, double siteRadius, const Vec3& down,
                    const SiteFilter& keep) {
  return bestLattice(lo, hi, siteRadius, down, keep).sites();
}

LatticeFillResult latticeFill(const Vec3& half, double r, int count, const Vec3& down, unsigned long seed) {
  return latticeFill(-half, half, r, count, down, seed, {});
}

LatticeFillResult latticeFill(const Vec3& lo, const Vec3& hi, double r, int count, const Vec3& down,
                              unsigned long seed, const SiteFilter& keep) {
  const Vec3 half = 0.5 * (hi - lo);
  const Lattice L = bestLattice(lo, hi, r, down, keep);
  LatticeFillResult res;
  res.heightAxis = L.axis;
  res.capacity = L.sites();
  if (count > res.capacity) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%d spheres of radius %.4g m do not fit in the %.4g x %.4g x %.4g m %s: the ordered-layer "
                  "fill holds at most %d; use fewer or smaller particles or a larger container",
                  count, r, 2 * half.x(), 2 * half.y(), 2 * half.z(), keep ? "container (bounds)" : "box",
                  res.capacity);
    throw InputError(buf);
  }
  SplitMix rng(seed);
  for (const auto& layer : L.layers) {
    const int remaining = count - static_cast<int>(res.sites.size());
    if (remaining <= 0) break;
    ++res.layers;
    if (remaining >= static_cast<int>(layer.size())) {
      res.sites.insert(res.sites.end(), layer.begin(), layer.end());
      continue;
    }
    // Partial top layer: a seeded Fisher-Yates choice of sites.
    std::vector<Vec3> pool = layer;
    for (std::size_t i = pool.size() - 1; i > 0; --i) std::swap(pool[i], pool[rng.below(i + 1)]);
    res.sites.insert(res.sites.end(), pool.begin(), pool.begin() + remaining);
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "ordered layers along %c%c: %d spheres on %d of %d sites in %d layers%s",
                L.sign < 0 ? '-' : '+', "xyz"[L.axis], count, count, res.capacity, res.layers,
                L.hollow ? "" : " (square on square, which holds more here than square and hollow)");
  res.description = buf;
  return res;
}

} // namespace pdamp
