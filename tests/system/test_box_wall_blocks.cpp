// The analytic walls of a one-box container pass over a block of spheres (lanes::kLanes, 4 or 8) at a time
// when none of them touches a wall. Spheres set against each of the six walls with overlaps from 1e-6 r down
// to exactly zero and just apart, mixed with spheres in the middle, must give exactly the wall contacts that
// BoxWalls::overlaps counts one sphere at a time: a wrong skip loses a contact, a wrong test adds one.
#include "tests/system/SceneHelpers.h"

#include <gtest/gtest.h>

#include <array>

namespace pdamp {
namespace {

constexpr double kR = 0.005;
constexpr double kHalf = 0.05;

ParticleSet mixedBed(std::vector<Vec3>& positions) {
  const std::array<double, 5> overlaps = {1e-6 * kR, 1e-15, 0.0, -1e-15, -1e-6 * kR};
  const std::array<std::array<double, 2>, 5> along = {
      {{-0.02, -0.02}, {0.02, -0.02}, {-0.02, 0.02}, {0.02, 0.02}, {0.0, 0.0}}};
  std::vector<Vec3> sites;
  for (int w = 0; w < BoxWalls::kWallCount; ++w) {
    const int axis = w / 2;
    const double sign = w % 2 == 0 ? -1.0 : 1.0;
    for (std::size_t k = 0; k < overlaps.size(); ++k) {
      Vec3 p;
      p[axis] = sign * (kHalf - kR + overlaps[k]);
      p[(axis + 1) % 3] = along[k][0];
      p[(axis + 2) % 3] = along[k][1];
      sites.push_back(p);
    }
  }
  for (double x : {-0.02, 0.0, 0.02})
    for (double y : {-0.02, 0.0, 0.02})
      for (double z : {-0.02, 0.0, 0.02}) sites.emplace_back(x, y, z);
  // 57 sites in a fixed scrambled order (17 is prime to 57), so that wall spheres share blocks
  // with middle ones and the last block is partial.
  ParticleSet p;
  for (std::size_t k = 0; k < sites.size(); ++k) {
    const Vec3& x = sites[(17 * k) % sites.size()];
    positions.push_back(x);
    p.add(kR, 7800.0, 0, x, Vec3::Zero());
  }
  return p;
}

long wallContactsCountedOneByOne(const std::vector<Vec3>& positions) {
  const BoxWalls box{Vec3::Constant(kHalf)};
  long touching = 0;
  for (const Vec3& x : positions) {
    double o[BoxWalls::kWallCount];
    box.overlaps(x, kR, o);
    for (double v : o) touching += v > 0.0;
  }
  return touching;
}

void checkFirstStep(FrictionModel friction) {
  std::vector<Vec3> positions;
  ParticleSet p = mixedBed(positions);
  ASSERT_EQ(positions.size(), 57u);
  const long expected = wallContactsCountedOneByOne(positions);
  // The designed overlaps: 2 touching per wall (1e-6 r and 1e-15); the exact zero is counted as rounded.
  EXPECT_GE(expected, 12);
  EXPECT_LE(expected, 18);
  DemSettings s;
  s.friction = friction;
  s.gravity = Vec3::Zero(); // at rest and unloaded, the predicted positions are the placed ones
  s.dt = 1e-6;
  DemSystem sys(std::move(p), test::steelOnAluminium(0.8), BoxWalls{Vec3::Constant(kHalf)}, SineMotion(), s);
  // The constructor evaluates the start forces once (the integrator's start values), the step once more.
  // No two spheres are within 2 r of each other, so every evaluation is a wall contact.
  EXPECT_EQ(sys.contactEvaluations(), expected);
  sys.step();
  EXPECT_EQ(sys.contactEvaluations(), 2 * expected);
}

TEST(BoxWallBlocks, SkippingFourAtATimeKeepsEveryWallContact) {
  checkFirstStep(FrictionModel::None);
}

TEST(BoxWallBlocks, SkippingFourAtATimeKeepsEveryWallContactWithFriction) {
  checkFirstStep(FrictionModel::Sliding);
}

} // namespace
} // namespace pdamp
