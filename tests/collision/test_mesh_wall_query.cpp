// MeshWallQuery: Bullet's BVH candidates must hold every triangle within r + skin (checked against brute
// force, an independent method), stay lazy (no requery while a sphere moved less than skin/2), and still
// hold every true contact at every step of a random walk.
#include "engine/collision/MeshWallQuery.h"
#include "core/Errors.h"
#include "geometry/MeshTopology.h"
#include "geometry/ProceduralMeshes.h"
#include "geometry/SphereTriangleContact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace pdamp {
namespace {

constexpr double kRadius = 0.02, kHeight = 0.04;

// 250 segments, 3 rings: 2 * 250 * 3 side + 2 * 250 cap triangles = 2000.
TriangleMesh cylinder2000() {
  return makeCylinder(kRadius, kHeight, 250, 3);
}

Vec3 randomInside(std::mt19937_64& rng, double margin) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double rho = (kRadius - margin) * std::sqrt(u(rng)), phi = 2 * std::numbers::pi * u(rng);
  return {rho * std::cos(phi), rho * std::sin(phi), (kHeight - 2 * margin) * (u(rng) - 0.5)};
}

bool containsAll(std::span<const int> sorted, const std::vector<int>& wanted) {
  return std::all_of(wanted.begin(), wanted.end(),
                     [&](int t) { return std::binary_search(sorted.begin(), sorted.end(), t); });
}

TEST(MeshWallQuery, CandidatesAreTheBruteForceSetWithinRPlusSkin) {
  const TriangleMesh mesh = cylinder2000();
  ASSERT_EQ(mesh.triangleCount(), 2000);
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 400;
  std::vector<double> radii(n);
  std::vector<Vec3> centres(n);
  for (int i = 0; i < n; ++i) {
    radii[i] = 0.001 + 0.004 * u(rng);
    centres[i] = randomInside(rng, 0.5 * radii[i]); // many spheres touch or overlap the walls
  }
  const double skin = 0.0005;
  MeshWallQuery query(mesh, radii, skin);
  EXPECT_EQ(query.update(centres), n);
  std::size_t total = 0, nonEmpty = 0;
  for (int i = 0; i < n; ++i) {
    const std::span<const int> got = query.candidates(i);
    ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
    ASSERT_EQ(std::adjacent_find(got.begin(), got.end()), got.end());
    const std::vector<int> within = MeshWallQuery::bruteForce(mesh, centres[i], radii[i] + skin);
    EXPECT_TRUE(containsAll(got, within)) << "sphere " << i;
    // ... and nothing beyond r + skin + the rounding guard.
    const std::vector<int> guarded =
        MeshWallQuery::bruteForce(mesh, centres[i], radii[i] + skin + query.roundingGuard());
    EXPECT_EQ(std::vector<int>(got.begin(), got.end()), guarded) << "sphere " << i;
    total += got.size();
    nonEmpty += got.empty() ? 0 : 1;
  }
  EXPECT_GT(nonEmpty, 100u); // the test exercises real candidates
  EXPECT_GT(total, 1000u);
}

TEST(MeshWallQuery, RequeriesOnlyAfterHalfTheSkinAndNeverMissesAContact) {
  const TriangleMesh mesh = cylinder2000();
  const MeshTopology topo(mesh);
  const int n = 40;
  const double skin = 0.0004;
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> radii(n, 0.003);
  std::vector<Vec3> x(n), ref(n);
  for (int i = 0; i < n; ++i) {
    // Start in touch with a wall: half against the side, half on the bottom cap, some in the rim's crease.
    x[i] = randomInside(rng, 0.9 * radii[i]);
    const double rho = std::hypot(x[i].x(), x[i].y());
    if (i % 2 == 0) x[i].head<2>() *= (kRadius - 0.7 * radii[i]) / rho;
    if (i % 3 == 0) x[i].z() = -0.5 * kHeight + 0.7 * radii[i];
  }
  MeshWallQuery query(mesh, radii, skin);
  query.update(x);
  ref = x;
  std::int64_t expected = n;
  std::vector<MeshContact> viaCandidates, viaAll;
  std::vector<int> all(2000);
  for (int t = 0; t < 2000; ++t) all[t] = t;
  long contacts = 0;
  for (int step = 0; step < 300; ++step) {
    for (int i = 0; i < n; ++i) {
      // Small steps, now and then a jump of up to one skin; stay inside.
      const double len = u(rng) < 0.02 ? skin * u(rng) : 0.05 * skin * u(rng);
      Vec3 d(g(rng), g(rng), g(rng));
      const Vec3 next = x[i] + len * d.normalized();
      if (std::hypot(next.x(), next.y()) < kRadius - 0.5 * radii[i] &&
          std::abs(next.z()) < 0.5 * kHeight - 0.5 * radii[i])
        x[i] = next;
      const bool moved = (x[i] - ref[i]).norm() > 0.5 * skin;
      const bool requeried = query.refresh(i, x[i]);
      EXPECT_EQ(requeried, moved) << "sphere " << i << " step " << step;
      if (requeried) {
        ref[i] = x[i];
        ++expected;
      }
      // Every triangle within r of the current centre is a candidate ...
      EXPECT_TRUE(containsAll(query.candidates(i), MeshWallQuery::bruteForce(mesh, x[i], radii[i])));
      // ... so the contacts from the candidates are those from the whole mesh.
      sphereMeshContacts(mesh, topo, x[i], radii[i], query.candidates(i), viaCandidates);
      sphereMeshContacts(mesh, topo, x[i], radii[i], all, viaAll);
      ASSERT_EQ(viaCandidates.size(), viaAll.size());
      for (std::size_t k = 0; k < viaAll.size(); ++k) {
        EXPECT_EQ(viaCandidates[k].key, viaAll[k].key);
        EXPECT_EQ(viaCandidates[k].overlap, viaAll[k].overlap);
      }
      contacts += static_cast<long>(viaAll.size());
    }
  }
  EXPECT_EQ(query.queries(), expected);
  EXPECT_LT(query.queries(), n + n * 300 / 4); // lazy: far fewer queries than sphere-steps
  EXPECT_GT(contacts, 1000);                   // the walk touches the walls
}

TEST(MeshWallQuery, SmallBoxAndBadInput) {
  const TriangleMesh box = makeBox(Vec3(0.04, 0.04, 0.04));
  const std::vector<double> radii{0.005};
  MeshWallQuery query(box, radii, 0.0005);
  // In a corner: the three walls' six triangles (and the diagonals' other halves if near them).
  const Vec3 corner(-0.0165, -0.0165, -0.0165);
  EXPECT_TRUE(query.refresh(0, corner));
  EXPECT_EQ(std::vector<int>(query.candidates(0).begin(), query.candidates(0).end()),
            MeshWallQuery::bruteForce(box, corner, 0.0055 + query.roundingGuard()));
  EXPECT_FALSE(query.refresh(0, corner + Vec3(0.0002, 0, 0)));
  EXPECT_THROW(query.refresh(0, Vec3(std::nan(""), 0, 0)), NumericalError);
  EXPECT_THROW(MeshWallQuery(TriangleMesh(), radii, 0.001), InputError);
  EXPECT_THROW(MeshWallQuery(box, radii, 0.0), InputError);
  EXPECT_THROW(query.update(std::vector<Vec3>(2, Vec3::Zero())), InputError);
}

} // namespace
} // namespace pdamp
