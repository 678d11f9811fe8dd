// Broadphase: the Verlet list must hold every true contact at every step, be the exact skin set at each
// rebuild (checked against brute force, an independent method), stay lazy, and be deterministic.
#include "engine/collision/Broadphase.h"
#include "core/Errors.h"
#include "core/WorkerPool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace pdamp {
namespace {

using Pairs = std::vector<Broadphase::IndexPair>;

bool contains(std::span<const Broadphase::IndexPair> sorted, const Broadphase::IndexPair& p) {
  return std::binary_search(sorted.begin(), sorted.end(), p);
}

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 v(g(rng), g(rng), g(rng));
  return v / v.norm();
}

// Random walk: mostly steps up to s/10, occasionally a burst of up to 2 s; spheres reflect at the walls.
struct Walker {
  std::mt19937_64 rng;
  double skin;
  double lo, hi;
  void step(std::vector<Vec3>& x) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (Vec3& p : x) {
      const double len = u(rng) < 2e-4 ? 2.0 * skin * u(rng) : 0.1 * skin * u(rng);
      p += len * randomUnit(rng);
      for (int k = 0; k < 3; ++k) {
        if (p[k] < lo) p[k] = 2 * lo - p[k];
        if (p[k] > hi) p[k] = 2 * hi - p[k];
      }
    }
  }
};

// Checks the guarantees after one update(); returns the number of true contacts.
int checkStep(const Broadphase& bp, const std::vector<Vec3>& x, const std::vector<double>& r,
              const std::vector<Vec3>& xAtRebuild, bool rebuilt, int step) {
  const double s = bp.skin();
  const std::span<const Broadphase::IndexPair> list = bp.pairs();
  // Sorted, no duplicates, i < j, indices valid.
  for (std::size_t k = 0; k < list.size(); ++k) {
    EXPECT_LT(list[k].first, list[k].second) << "step " << step;
    EXPECT_GE(list[k].first, 0);
    EXPECT_LT(list[k].second, bp.size());
    if (k > 0) {
      EXPECT_LT(list[k - 1], list[k]) << "unsorted or duplicate at step " << step;
    }
  }
  // Every true contact is a candidate.
  const Pairs contacts = Broadphase::bruteForcePairs(x, r, 0.0);
  for (const auto& p : contacts)
    EXPECT_TRUE(contains(list, p)) << "contact (" << p.first << ", " << p.second << ") missing at step "
                                   << step;
  // No gross junk: a listed pair was within r_i + r_j + s at the rebuild.
  for (const auto& [i, j] : list) {
    const double bound =
        r[i] + r[j] + s * (1 + 1e-6) + (x[i] - xAtRebuild[i]).norm() + (x[j] - xAtRebuild[j]).norm();
    EXPECT_LT((x[i] - x[j]).norm(), bound) << "junk pair (" << i << ", " << j << ") at step " << step;
  }
  // At a rebuild the list is exactly the skin set (up to a relative 1e-6 of the skin at the cutoff).
  if (rebuilt) {
    const Pairs inner = Broadphase::bruteForcePairs(x, r, s * (1 - 1e-6));
    const Pairs outer = Broadphase::bruteForcePairs(x, r, s * (1 + 1e-6));
    for (const auto& p : inner)
      EXPECT_TRUE(contains(list, p)) << "skin pair missing at rebuild, step " << step;
    for (const auto& p : list)
      EXPECT_TRUE(contains(outer, p)) << "pair beyond the skin at rebuild, step " << step;
  }
  return static_cast<int>(contacts.size());
}

TEST(BruteForcePairs, HandCase) {
  const std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(1.9, 0, 0), Vec3(0, 2.05, 0), Vec3(5, 5, 5)};
  const std::vector<double> r = {1, 1, 1, 1};
  EXPECT_EQ(Broadphase::bruteForcePairs(x, r, 0.0), (Pairs{{0, 1}}));
  EXPECT_EQ(Broadphase::bruteForcePairs(x, r, 0.1), (Pairs{{0, 1}, {0, 2}}));
}

TEST(Broadphase, RandomWalkKeepsEveryContact) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> radius(0.5e-3, 1.5e-3);
  const int n = 200;
  const double box = 0.04, skin = 0.2e-3;
  std::vector<double> r(n);
  for (double& ri : r) ri = radius(rng);
  // Start the spheres in a 1 cm corner cluster, so contacts are frequent at first and the walk spreads them.
  std::uniform_real_distribution<double> pos(0.0, 0.012);
  std::vector<Vec3> x(n);
  for (Vec3& p : x) p = Vec3(pos(rng), pos(rng), pos(rng));

  Broadphase bp(r, Vec3::Zero(), Vec3::Constant(box), skin);
  Walker walk{std::mt19937_64(7), skin, 0.0, box};
  std::vector<Vec3> xAtRebuild = x;
  long contactSteps = 0;
  for (int step = 0; step < 2000; ++step) {
    if (step > 0) walk.step(x);
    const bool rebuilt = bp.update(x);
    if (step == 0) {
      EXPECT_TRUE(rebuilt);
    }
    if (rebuilt) xAtRebuild = x;
    contactSteps += checkStep(bp, x, r, xAtRebuild, rebuilt, step);
    if (::testing::Test::HasFailure()) break;
  }
  // The test has teeth only if there were contacts to miss and the list was refreshed many times.
  EXPECT_GT(contactSteps, 5000);
  EXPECT_GT(bp.rebuilds(), 100);
  EXPECT_LT(bp.rebuilds(), 2000);
}

TEST(Broadphase, DenseLatticeKeepsEveryContact) {
  for (const double jitterFraction : {0.01, 0.0}) { // 0: exact lattice, every coordinate tied with others
    // Simple cubic lattice of equal spheres at spacing 2r (every neighbour touching), jittered by 1 % of r or
    // not at all, then each sphere drifts ballistically in its own direction at up to s/20 per step.
    const double rad = 1e-3, skin = 0.1e-3;
    const int side = 8, n = side * side * side;
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), speed(0.0, skin / 20);
    std::vector<double> r(n, rad);
    std::vector<Vec3> x(n), v(n);
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < side; ++b)
        for (int c = 0; c < side; ++c) {
          const int i = (a * side + b) * side + c;
          x[i] = Vec3(2 * rad * (a + 1), 2 * rad * (b + 1), 2 * rad * (c + 1)) +
                 jitterFraction * rad * Vec3(unit(rng), unit(rng), unit(rng));
          v[i] = speed(rng) * randomUnit(rng);
        }
    Broadphase bp(r, Vec3::Zero(), Vec3::Constant(2 * rad * (side + 1)), skin);
    std::vector<Vec3> xAtRebuild = x;
    long contactSteps = 0;
    for (int step = 0; step < 300; ++step) {
      if (step > 0)
        for (int i = 0; i < n; ++i) x[i] += v[i];
      const bool rebuilt = bp.update(x);
      if (rebuilt) xAtRebuild = x;
      contactSteps += checkStep(bp, x, r, xAtRebuild, rebuilt, step);
      if (::testing::Test::HasFailure()) break;
    }
    if (jitterFraction > 0) {
      EXPECT_GT(contactSteps, 300L * 3 * side * side * (side - 1) / 4); // about half the bonds touch
    }
    EXPECT_GT(bp.rebuilds(), 5);
  }
}

// Hand-made worst cases: two spheres A and B sit up to s/2 off their box centres at a rebuild that a third
// sphere C triggers, then close in without either moving s/2 since. Scenario 1 defeats filtering at the
// current positions when the rebuild trigger is measured from the box centres; scenario 2 defeats boxes
// fattened by only s/2 when the boxes are reset lazily.
TEST(Broadphase, AdversarialApproachIsCaught) {
  const double rad = 1e-3, s = 0.1e-3, R = 2 * rad;
  const std::vector<double> r = {rad, rad, rad};
  const Vec3 ex = Vec3::UnitX();
  struct Move {
    double a, b, c; // x displacements of A, B, C in units of s
  };
  const auto run = [&](double gap0, const std::vector<Move>& moves) {
    Broadphase bp(r, Vec3::Zero(), Vec3::Constant(0.02), s);
    std::vector<Vec3> x = {Vec3::Constant(0.005), Vec3::Constant(0.005) + (R + gap0 * s) * ex,
                           Vec3::Constant(0.015)};
    bp.update(x);
    for (std::size_t k = 0; k < moves.size(); ++k) {
      x[0] += moves[k].a * s * ex;
      x[1] += moves[k].b * s * ex;
      x[2] += moves[k].c * s * ex;
      bp.update(x);
      for (const auto& p : Broadphase::bruteForcePairs(x, r, 0.0))
        EXPECT_TRUE(contains(bp.pairs(), p)) << "gap0 " << gap0 << ", move " << k;
    }
    return (x[0] - x[1]).norm() - R;
  };
  // 1: apart by 0.49 s each, rebuild by C, back by 0.98 s each: overlap 0.48 s.
  EXPECT_LT(run(0.5, {{-0.49, 0.49, 0}, {0, 0, 0.6}, {0.98, -0.98, 0}}), 0.0);
  // 2: boxes R + 1.9 s apart; closer by 0.49 s each, rebuild by C, closer by 0.49 s each: overlap 0.06 s.
  EXPECT_LT(run(1.9, {{0.49, -0.49, 0}, {0, 0, 0.6}, {0.49, -0.49, 0}}), 0.0);
}

TEST(Broadphase, LazyWhenNothingMovesHalfASkin) {
  const double skin = 0.2e-3;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(0.002, 0.018);
  const int n = 50;
  std::vector<double> r(n, 1e-3);
  std::vector<Vec3> x0(n);
  for (Vec3& p : x0) p = Vec3(pos(rng), pos(rng), pos(rng));
  Broadphase bp(r, Vec3::Zero(), Vec3::Constant(0.02), skin);
  ASSERT_TRUE(bp.update(x0));
  const Pairs first(bp.pairs().begin(), bp.pairs().end());
  const auto rebuilds = bp.rebuilds();
  const auto proxies = bp.proxyUpdates();
  EXPECT_EQ(rebuilds, 1);
  EXPECT_EQ(proxies, 0);

  // Everyone moves 0.49 s (in random directions, several times): no rebuild, no proxy touched.
  for (int rep = 0; rep < 5; ++rep) {
    std::vector<Vec3> x = x0;
    for (Vec3& p : x) p += 0.49 * skin * randomUnit(rng);
    EXPECT_FALSE(bp.update(x));
    EXPECT_EQ(bp.rebuilds(), rebuilds);
    EXPECT_EQ(bp.proxyUpdates(), proxies);
    EXPECT_EQ(Pairs(bp.pairs().begin(), bp.pairs().end()), first);
  }
  // One sphere moves 0.51 s: one rebuild, and only that sphere's box is reset.
  std::vector<Vec3> x = x0;
  x[17] += 0.51 * skin * Vec3(1, 0, 0);
  for (int i = 0; i < n; ++i)
    if (i != 17) x[i] += 0.3 * skin * randomUnit(rng);
  EXPECT_TRUE(bp.update(x));
  EXPECT_EQ(bp.rebuilds(), rebuilds + 1);
  EXPECT_EQ(bp.proxyUpdates(), proxies + 1);
  // And the list is measured from the new positions: the same x again is no motion at all.
  EXPECT_FALSE(bp.update(x));
}

// With a pool the per-step displacement check runs in chunks of spheres: a sphere past s/2 in any chunk,
// the last one included, must still trigger the rebuild, and nothing below s/2 may.
TEST(Broadphase, ThreadedDisplacementCheckSeesEveryChunk) {
  const double skin = 0.2e-3, r = 1e-3;
  const int side = 22, n = side * side * side; // 10 648 spheres on a cubic lattice, 3 chunks of 4096
  std::vector<double> radii(n, r);
  std::vector<Vec3> x0;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < side; ++c) x0.emplace_back(3e-3 * (a + 1), 3e-3 * (b + 1), 3e-3 * (c + 1));
  WorkerPool pool(2);
  for (const int moved : {0, 5000, n - 1}) {
    Broadphase bp(radii, Vec3::Zero(), Vec3::Constant(3e-3 * (side + 1)), skin);
    bp.setPool(&pool);
    ASSERT_TRUE(bp.update(x0));
    std::vector<Vec3> x = x0;
    for (Vec3& p : x) p += 0.49 * skin * Vec3(1, 0, 0);
    EXPECT_FALSE(bp.update(x)) << "sphere " << moved;
    x[static_cast<std::size_t>(moved)] = x0[static_cast<std::size_t>(moved)] + 0.51 * skin * Vec3(0, 1, 0);
    EXPECT_TRUE(bp.update(x)) << "sphere " << moved;
    EXPECT_EQ(bp.rebuilds(), 2);
  }
}

TEST(Broadphase, DeterministicAndIndependentOfInsertionOrder) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> radius(0.5e-3, 1.5e-3), pos(0.0, 0.015);
  const int n = 150;
  const double box = 0.02, skin = 0.2e-3;
  std::vector<double> r(n);
  for (double& ri : r) ri = radius(rng);
  std::vector<Vec3> x(n);
  for (Vec3& p : x) p = Vec3(pos(rng), pos(rng), pos(rng));
  // The same spheres under a permutation of their indices.
  std::vector<int> perm(n); // perm[k] = original index of permuted sphere k
  for (int i = 0; i < n; ++i) perm[i] = n - 1 - ((i * 37) % n);
  std::vector<double> rp(n);
  for (int k = 0; k < n; ++k) rp[k] = r[perm[k]];

  Broadphase a(r, Vec3::Zero(), Vec3::Constant(box), skin);
  Broadphase b(r, Vec3::Zero(), Vec3::Constant(box), skin);
  Broadphase c(rp, Vec3::Zero(), Vec3::Constant(box), skin);
  Walker walk{std::mt19937_64(11), skin, 0.0, box};
  std::vector<Vec3> xp(n);
  int differing = 0;
  for (int step = 0; step < 500; ++step) {
    if (step > 0) walk.step(x);
    for (int k = 0; k < n; ++k) xp[k] = x[perm[k]];
    const bool ra = a.update(x), rb = b.update(x), rc = c.update(xp);
    EXPECT_EQ(ra, rb);
    EXPECT_EQ(ra, rc);
    const Pairs pa(a.pairs().begin(), a.pairs().end());
    EXPECT_EQ(pa, Pairs(b.pairs().begin(), b.pairs().end())) << "step " << step;
    Pairs mapped;
    for (const auto& [i, j] : c.pairs())
      mapped.emplace_back(std::min(perm[i], perm[j]), std::max(perm[i], perm[j]));
    std::sort(mapped.begin(), mapped.end());
    if (mapped != pa) ++differing;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(a.rebuilds(), b.rebuilds());
  EXPECT_EQ(a.proxyUpdates(), b.proxyUpdates());
  EXPECT_EQ(a.rebuilds(), c.rebuilds());
}

TEST(Broadphase, EscapedParticleThrows) {
  const std::vector<double> r = {1e-3, 1e-3, 1e-3};
  Broadphase bp(r, Vec3::Zero(), Vec3::Constant(0.01), 0.1e-3);
  std::vector<Vec3> x = {Vec3(0.002, 0.002, 0.002), Vec3(0.005, 0.005, 0.005), Vec3(0.008, 0.008, 0.008)};
  ASSERT_TRUE(bp.update(x));
  const Pairs before(bp.pairs().begin(), bp.pairs().end());

  x[1].y() = 0.0101; // just outside
  try {
    bp.update(x);
    FAIL() << "no NumericalError for an escaped sphere";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sphere 1"), std::string::npos) << what;
    EXPECT_NE(what.find("escaped"), std::string::npos) << what;
    EXPECT_NE(what.find("smaller time step"), std::string::npos) << what;
  }
  x[1] = Vec3(0.005, std::nan(""), 0.005);
  EXPECT_THROW(bp.update(x), NumericalError);
  x[1] = Vec3(0.005, 0.005, -1e-9);
  EXPECT_THROW(bp.update(x), NumericalError);
  // A failed update leaves the broadphase as it was.
  EXPECT_EQ(Pairs(bp.pairs().begin(), bp.pairs().end()), before);
  x[1] = Vec3(0.005, 0.005, 0.005);
  EXPECT_FALSE(bp.update(x));
  // A sphere close to a face escapes by less than s/2, so no rebuild is due: still caught.
  x[2] = Vec3(0.008, 0.008, 0.01 - 0.01e-3);
  EXPECT_TRUE(bp.update(x));
  x[2].z() += 0.02e-3;
  EXPECT_THROW(bp.update(x), NumericalError);
  x[2].z() -= 0.02e-3;
  EXPECT_FALSE(bp.update(x));
  // Even the very first update checks.
  Broadphase fresh(r, Vec3::Zero(), Vec3::Constant(0.01), 0.1e-3);
  x[2].x() = 0.02;
  EXPECT_THROW(fresh.update(x), NumericalError);
}

TEST(Broadphase, NoneOrOneSphere) {
  Broadphase none(std::vector<double>{}, Vec3::Zero(), Vec3::Constant(0.01), 0.1e-3);
  EXPECT_FALSE(none.update(std::vector<Vec3>{}));
  EXPECT_TRUE(none.pairs().empty());
  Broadphase one(std::vector<double>{1e-3}, Vec3::Zero(), Vec3::Constant(0.01), 0.1e-3);
  EXPECT_TRUE(one.update(std::vector<Vec3>{Vec3::Constant(0.005)}));
  EXPECT_TRUE(one.update(std::vector<Vec3>{Vec3::Constant(0.006)}));
  EXPECT_TRUE(one.pairs().empty());
}

TEST(Broadphase, RejectsBadSetUp) {
  const std::vector<double> r = {1e-3, 0.0};
  EXPECT_THROW(Broadphase(r, Vec3::Zero(), Vec3::Constant(0.01), 0.1e-3), InputError);
  const std::vector<double> ok = {1e-3};
  EXPECT_THROW(Broadphase(ok, Vec3::Zero(), Vec3::Constant(0.01), 0.0), InputError);
  EXPECT_THROW(Broadphase(ok, Vec3::Constant(0.01), Vec3::Zero(), 0.1e-3), InputError);
  Broadphase bp(ok, Vec3::Zero(), Vec3::Constant(0.01), 0.1e-3);
  const std::vector<Vec3> two = {Vec3::Constant(0.005), Vec3::Constant(0.006)};
  EXPECT_THROW(bp.update(two), InputError);
}

} // namespace
} // namespace pdamp
