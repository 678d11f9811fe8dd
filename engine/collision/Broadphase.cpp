#include "engine/collision/Broadphase.h"

#include "core/ChunkedAny.h"
#include "core/Errors.h"

#include <BulletCollision/BroadphaseCollision/btAxisSweep3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

// Why the scheme below is correct, and why it is the cheapest correct one we found.
//
// Notation: x_i the current centre, R = r_i + r_j, s the skin. Per sphere we keep
//   ref_i:    its centre at the last rebuild (all are recorded at every rebuild: a copy, no Bullet call);
//   centre_i: the centre of its Bullet box [centre_i - (r_i + h), centre_i + (r_i + h)].
// Rules:
//   (1) a rebuild happens when some sphere has moved more than s/2 from ref_i; otherwise nothing is touched;
//   (2) at a rebuild, only the spheres with |x_i - centre_i| > d (d = kDriftFraction * s) get a new box
//       (lazy proxy update), so |x_i - centre_i| <= d for all i afterwards;
//   (3) the list is every cached Bullet pair with |x_i - x_j| < R + s at the rebuild positions.
// Claim: at any step t between a rebuild T and the next, |x_i(t) - x_j(t)| < R implies (i, j) is listed.
//   By (1), |x_i(t) - x_i(T)| <= s/2 for both spheres, so |x_i(T) - x_j(T)| < R + s: the filter (3) keeps
//   it, provided Bullet reports it. By (2), on every axis
//     |centre_i - centre_j| <= |x_i(T) - x_j(T)| + 2d < R + s + 2d,
//   so the boxes overlap as soon as h >= s/2 + d. We use d = s/2, h = s: boxes fattened by a full skin.
// The naive scheme (h = s/2; box reset and rebuild when a sphere is s/2 from its *box* centre; filter at the
// current positions) loses contacts: a sphere can sit s/2 off its box centre at one rebuild and s/2 off on
// the other side later, having moved s since the list was filtered (test AdversarialApproachIsCaught).
// Filtering at the box centres instead would be correct with h = s/2, but every sphere crossing its own s/2
// would force a full rebuild, a rate that grows with N (estimated: about every step at 10^4 spheres), while
// under rule (1) the fastest sphere alone sets it. Among d = 0 (h = s/2, every box reset at each rebuild),
// d = s/4 and d = s/2 (h = s, only the boxes that drifted, about a third to a half), bench_broadphase
// measured d = s/2 cheapest: fatter boxes cost a few more cached pairs, fewer setAabb calls save more.
//
// Rounding: bt32BitAxisSweep3 stores a box max as floor(q)|1 (up to one quantum of 2^-32 of the world box
// too small), and the displacement tests are rounded in double. The boxes and the filter carry an extra
// eps = 1e-9 of the world box (about 4 quanta), far below any physical length, so no contact is lost.

namespace pdamp {

namespace {

constexpr double kDriftFraction = 0.5;    // d / s
constexpr std::size_t kMovedChunk = 4096; // spheres per chunk of the threaded displacement check
constexpr double kEpsRelative = 1e-9;     // rounding guard, relative to the Bullet world box

btVector3 toBt(const Vec3& v) {
  return btVector3(v.x(), v.y(), v.z());
}

// bt32BitAxisSweep3 with a bulk insertion. Bullet inserts one box at a time by moving its six edges down the
// sorted edge arrays: O(N) swaps per box, O(N^2) in all (measured here, z-sorted insertion: 1.0 s at 10^4,
// 15.6 s at 4·10^4, about 100 s at 10^5). bulkInsert writes the same state directly: sorted edge arrays,
// handle edge indices, and the overlapping pairs found by one sweep along x, O(N log N + N * active).
// It uses only the protected members that addHandle itself writes, and every later setAabb runs Bullet's
// own incremental code on it (the tests compare the result with brute force).
class BulkSweep final : public bt32BitAxisSweep3 {
public:
  using bt32BitAxisSweep3::bt32BitAxisSweep3;

  // Into an empty broadphase only. out[k] is the proxy of box k.
  void bulkInsert(std::span<const btVector3> lo, std::span<const btVector3> hi,
                  std::vector<btBroadphaseProxy*>& out) {
    const auto n = static_cast<unsigned int>(lo.size());
    if (m_numHandles != 0 || n + 1 > m_maxHandles)
      throw std::logic_error("BulkSweep::bulkInsert: broadphase not empty or too small");
    std::vector<unsigned int> qmin(3 * std::size_t{n}), qmax(3 * std::size_t{n}), handle(n);
    out.resize(n);
    for (unsigned int k = 0; k < n; ++k) {
      handle[k] = allocHandle();
      Handle* p = getHandle(handle[k]);
      p->m_uniqueId = static_cast<int>(handle[k]);
      p->m_clientObject = nullptr;
      p->m_collisionFilterGroup = btBroadphaseProxy::DefaultFilter;
      p->m_collisionFilterMask = btBroadphaseProxy::AllFilter;
      p->m_aabbMin = lo[k];
      p->m_aabbMax = hi[k];
      p->m_dbvtProxy = nullptr;
      quantize(&qmin[3 * k], lo[k], 0);
      quantize(&qmax[3 * k], hi[k], 1);
      out[k] = p;
    }
    std::vector<Edge> sorted(2 * std::size_t{n});
    for (unsigned int axis = 0; axis < 3; ++axis) {
      for (unsigned int k = 0; k < n; ++k) {
        sorted[2 * k] = Edge{qmin[3 * k + axis], handle[k]};
        sorted[2 * k + 1] = Edge{qmax[3 * k + axis], handle[k]};
      }
      // Min edges are even and max edges odd, so a min never ties a max; other ties by handle, for
      // determinism.
      std::sort(sorted.begin(), sorted.end(), [](const Edge& a, const Edge& b) {
        return a.m_pos < b.m_pos || (a.m_pos == b.m_pos && a.m_handle < b.m_handle);
      });
      Edge* edges = m_pEdges[axis];
      for (unsigned int e = 0; e < 2 * n; ++e) {
        edges[e + 1] = sorted[e];
        Handle* p = getHandle(sorted[e].m_handle);
        (sorted[e].IsMax() ? p->m_maxEdges : p->m_minEdges)[axis] = e + 1;
      }
      edges[2 * n + 1].m_pos = m_handleSentinel; // the max sentinel, after the last edge
      edges[2 * n + 1].m_handle = 0;
      m_pHandles[0].m_maxEdges[axis] = 2 * n + 1;
    }
    // Overlaps, by the same edge-order test Bullet uses: sweep x, test y and z against the open boxes.
    std::vector<unsigned int> open, slot(m_maxHandles);
    for (unsigned int e = 1; e <= 2 * n; ++e) {
      const Edge& edge = m_pEdges[0][e];
      if (!edge.IsMax()) {
        Handle* a = getHandle(edge.m_handle);
        for (unsigned int h : open) {
          Handle* b = getHandle(h);
          if (testOverlap2D(a, b, 1, 2)) m_pairCache->addOverlappingPair(a, b);
        }
        slot[edge.m_handle] = static_cast<unsigned int>(open.size());
        open.push_back(edge.m_handle);
      } else {
        const unsigned int at = slot[edge.m_handle];
        open[at] = open.back();
        slot[open[at]] = at;
        open.pop_back();
      }
    }
  }
};

} // namespace

struct Broadphase::Impl {
  std::vector<double> radii;
  Vec3 lower;
  Vec3 upper;
  double skin = 0;
  double eps = 0;           // rounding guard (length)
  double halfExtentAdd = 0; // h: box half-extent = r_i + h
  double triggerSq = 0;     // (s/2)^2
  double driftSq = 0;       // d^2

  std::unique_ptr<BulkSweep> sap;
  std::vector<btBroadphaseProxy*> proxies;
  std::vector<int> sphereOfHandle; // Bullet handle id -> sphere index
  std::vector<Vec3> ref;           // positions at the last rebuild
  std::vector<Vec3> centre;        // centres of the Bullet boxes

  std::vector<IndexPair> pairs;   // the list, sorted
  std::vector<IndexPair> scratch; // filtered pairs in Bullet's order
  std::vector<int> bucket;        // counting-sort offsets, size N + 1
  std::vector<int> nearWall;      // spheres within s/2 of a face of [lower, upper] at the last rebuild

  std::int64_t rebuilds = 0;
  std::int64_t proxyUpdates = 0;
  WorkerPool* pool = nullptr;
  std::vector<unsigned char> movedChunk; // the threaded displacement check: one flag per chunk

  int n() const { return static_cast<int>(radii.size()); }

  bool inside(const Vec3& p) const { // false for NaN
    return p.x() >= lower.x() && p.x() <= upper.x() && p.y() >= lower.y() && p.y() <= upper.y() &&
           p.z() >= lower.z() && p.z() <= upper.z();
  }

  // Throws for the first centre outside [lower, upper] or not finite.
  void throwIfOutside(std::span<const Vec3> x) const {
    for (int i = 0; i < n(); ++i) {
      const Vec3& p = x[i];
      if (!inside(p)) {
        std::ostringstream msg;
        msg.precision(9);
        msg << "broadphase: sphere " << i << " at (" << p.x() << ", " << p.y() << ", " << p.z()
            << ") m is outside the container's range [(" << lower.x() << ", " << lower.y() << ", "
            << lower.z() << "), (" << upper.x() << ", " << upper.y() << ", " << upper.z()
            << ")] m: a particle escaped the container (try a smaller time step)";
        throw NumericalError(msg.str());
      }
    }
  }

  void boxOf(int i, const Vec3& c, btVector3& lo, btVector3& hi) const {
    const double e = radii[i] + halfExtentAdd;
    lo = btVector3(c.x() - e, c.y() - e, c.z() - e);
    hi = btVector3(c.x() + e, c.y() + e, c.z() + e);
  }

  void insertAll(std::span<const Vec3> x) {
    std::vector<btVector3> lo(radii.size()), hi(radii.size());
    for (int i = 0; i < n(); ++i) boxOf(i, x[i], lo[i], hi[i]);
    sap->bulkInsert(lo, hi, proxies);
    sphereOfHandle.assign(radii.size() + 1, -1);
    for (int i = 0; i < n(); ++i) sphereOfHandle[static_cast<std::size_t>(proxies[i]->m_uniqueId)] = i;
    centre.assign(x.begin(), x.end());
    ref.assign(x.begin(), x.end());
  }

  void rebuild(std::span<const Vec3> x) {
    for (int i = 0; i < n(); ++i) {
      if ((x[i] - centre[i]).squaredNorm() > driftSq) {
        centre[i] = x[i];
        btVector3 lo, hi;
        boxOf(i, x[i], lo, hi);
        sap->setAabb(proxies[i], lo, hi, nullptr);
        ++proxyUpdates;
      }
    }
    std::copy(x.begin(), x.end(), ref.begin());
    nearWall.clear(); // capacity N reserved: no allocation
    const double reach = 0.5 * skin + eps;
    for (int i = 0; i < n(); ++i) {
      const Vec3 toLower = x[i] - lower, toUpper = upper - x[i];
      if (std::min(toLower.minCoeff(), toUpper.minCoeff()) <= reach) nearWall.push_back(i);
    }
    sap->calculateOverlappingPairs(nullptr);

    // Filter by true distance at the current positions.
    const btBroadphasePairArray& cache = sap->getOverlappingPairCache()->getOverlappingPairArray();
    scratch.clear();
    const double extra = skin + eps;
    for (int k = 0; k < cache.size(); ++k) {
      int i = sphereOfHandle[static_cast<std::size_t>(cache[k].m_pProxy0->m_uniqueId)];
      int j = sphereOfHandle[static_cast<std::size_t>(cache[k].m_pProxy1->m_uniqueId)];
      if (i > j) std::swap(i, j);
      const double cut = radii[i] + radii[j] + extra;
      if ((x[i] - x[j]).squaredNorm() < cut * cut) scratch.emplace_back(i, j);
    }

    // Counting sort by i, then insertion sort of each (short) run by j: O(pairs), deterministic.
    std::fill(bucket.begin(), bucket.end(), 0);
    for (const IndexPair& p : scratch) ++bucket[p.first + 1];
    for (int i = 0; i < n(); ++i) bucket[i + 1] += bucket[i];
    pairs.resize(scratch.size());
    for (const IndexPair& p : scratch) pairs[bucket[p.first]++] = p;
    // bucket[i] is now the end of run i; run i starts at the end of run i - 1.
    int begin = 0;
    for (int i = 0; i < n(); ++i) {
      const int end = bucket[i];
      for (int a = begin + 1; a < end; ++a) {
        const IndexPair p = pairs[a];
        int b = a;
        for (; b > begin && pairs[b - 1].second > p.second; --b) pairs[b] = pairs[b - 1];
        pairs[b] = p;
      }
      begin = end;
    }
    ++rebuilds;
  }
};

Broadphase::Broadphase(std::span<const double> radii, const Vec3& worldLower, const Vec3& worldUpper,
                       double skin)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (!(skin > 0) || !std::isfinite(skin))
    throw InputError("broadphase: the skin must be positive and finite, got " + std::to_string(skin));
  if (!worldLower.allFinite() || !worldUpper.allFinite() || !(worldLower.array() < worldUpper.array()).all())
    throw InputError("broadphase: the world box needs finite corners with lower < upper on every axis");
  double rMax = 0;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!(radii[i] > 0) || !std::isfinite(radii[i]))
      throw InputError("broadphase: sphere " + std::to_string(i) + " has radius " + std::to_string(radii[i]) +
                       "; radii must be positive and finite");
    rMax = std::max(rMax, radii[i]);
  }
  m.radii.assign(radii.begin(), radii.end());
  m.lower = worldLower;
  m.upper = worldUpper;
  m.skin = skin;

  const double drift = kDriftFraction * skin;
  // Bullet's box: the centre range grown by the largest fattened sphere box, plus a little room (far more
  // than eps) so no edge is ever clamped. Tight, so the 2^32 quantisation steps stay fine.
  const double margin = rMax + 0.5 * skin + drift + 1e-6 * (worldUpper - worldLower).maxCoeff();
  const Vec3 bulletLower = worldLower - Vec3::Constant(margin);
  const Vec3 bulletUpper = worldUpper + Vec3::Constant(margin);
  m.eps = kEpsRelative * (bulletUpper - bulletLower).maxCoeff();
  m.halfExtentAdd = 0.5 * skin + drift + m.eps;
  m.triggerSq = 0.25 * skin * skin;
  m.driftSq = drift * drift;

  const unsigned int maxHandles = static_cast<unsigned int>(std::max<std::size_t>(radii.size(), 1));
  m.sap = std::make_unique<BulkSweep>(toBt(bulletLower), toBt(bulletUpper), maxHandles, nullptr,
                                      /*disableRaycastAccelerator=*/true);
  m.bucket.assign(radii.size() + 1, 0);
  m.nearWall.reserve(radii.size());
}

Broadphase::~Broadphase() = default;
Broadphase::Broadphase(Broadphase&&) noexcept = default;
Broadphase& Broadphase::operator=(Broadphase&&) noexcept = default;

bool Broadphase::update(std::span<const Vec3> positions) {
  Impl& m = *impl_;
  if (positions.size() != m.radii.size())
    throw InputError("broadphase: update() got " + std::to_string(positions.size()) + " positions for " +
                     std::to_string(m.radii.size()) + " spheres");
  if (m.proxies.empty() && !m.radii.empty()) {
    m.throwIfOutside(positions);
    m.insertAll(positions);
    m.rebuild(positions);
    return true;
  }
  // The per-step pass: one sweep, no branch per sphere (NaN counts as moved, so it reaches the full check).
  auto movedIn = [&](std::size_t begin, std::size_t end) {
    bool moved = false;
    for (std::size_t i = begin; i < end; ++i)
      moved |= !((positions[i] - m.ref[i]).squaredNorm() <= m.triggerSq);
    return moved;
  };
  const bool moved = anyChunk(m.pool, positions.size(), kMovedChunk, m.movedChunk, movedIn);
  // A sphere can leave [lower, upper] without moving s/2 only if it was within s/2 of a face at the last
  // rebuild; those few (usually none: centres keep a radius from the container walls) are checked every step.
  for (int i : m.nearWall) {
    if (!m.inside(positions[i])) m.throwIfOutside(positions);
  }
  if (!moved) return false;
  m.throwIfOutside(positions); // before any state changes
  m.rebuild(positions);
  return true;
}

void Broadphase::setPool(WorkerPool* pool) {
  impl_->pool = pool;
}

std::span<const Broadphase::IndexPair> Broadphase::pairs() const {
  return impl_->pairs;
}
int Broadphase::size() const {
  return impl_->n();
}
double Broadphase::skin() const {
  return impl_->skin;
}
std::int64_t Broadphase::rebuilds() const {
  return impl_->rebuilds;
}
std::int64_t Broadphase::proxyUpdates() const {
  return impl_->proxyUpdates;
}

std::vector<Broadphase::IndexPair> Broadphase::bruteForcePairs(std::span<const Vec3> positions,
                                                               std::span<const double> radii,
                                                               double cutoffExtra) {
  std::vector<IndexPair> out;
  const int n = static_cast<int>(std::min(positions.size(), radii.size()));
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double cut = radii[i] + radii[j] + cutoffExtra;
      if ((positions[i] - positions[j]).squaredNorm() < cut * cut) out.emplace_back(i, j);
    }
  }
  return out;
}

} // namespace pdamp
