// Ordered-layer fill: capacities in the paper's cube, no overlaps, inside the box, seeded and deterministic.
#include "core/Errors.h"
#include "geometry/LatticeFill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace pdamp {
namespace {

const Vec3 kCubeHalf(0.02, 0.02, 0.02);
const Vec3 kDown(0, 0, -1);

TEST(LatticeFill, CapacityInThePapersCube) {
  // 4 cm cube: r 5 mm, layers 16 + 9 + 16 + 9 + 16 = 66 (paper: 65 fit); r 2.5 mm: 5 x 64 + 5 x 49 = 565
  // (paper: 573). Both hold the paper's beds of 58 and 550.
  EXPECT_EQ(latticeCapacity(kCubeHalf, 0.005, kDown), 66);
  EXPECT_EQ(latticeCapacity(kCubeHalf, 0.0025, kDown), 565);
}

TEST(LatticeFill, SquareOnSquareWhereItHoldsMore) {
  // The paper's cuboids of Fig. 13 (r = 5 mm). 8 x 4 x 2 cm, 2 cm high: square and hollow layers hold
  // 32 + 21 = 53 (the hollow layer's top at 17 mm), two square layers 64. 2 x 4 x 8 cm: 5 x 8 + 5 x 3 = 55
  // against 8 layers of 8 = 64. 2 x 8 x 4 cm: 16 + 7 + 16 + 7 + 16 = 62 against 4 x 16 = 64.
  EXPECT_EQ(latticeCapacity(Vec3(0.02, 0.04, 0.01), 0.005, kDown), 64);
  EXPECT_EQ(latticeCapacity(Vec3(0.01, 0.02, 0.04), 0.005, kDown), 64);
  EXPECT_EQ(latticeCapacity(Vec3(0.01, 0.04, 0.02), 0.005, kDown), 64);
  const auto fill = latticeFill(Vec3(0.02, 0.04, 0.01), 0.005, 58, kDown, 1);
  EXPECT_NE(fill.description.find("square on square"), std::string::npos) << fill.description;
  for (const auto& s : fill.sites) EXPECT_NEAR(std::abs(s.z()), 0.005, 1e-12); // two layers, 2r apart
}

TEST(LatticeFill, SitesDoNotOverlapAndStayInside) {
  for (double r : {0.005, 0.0025}) {
    const auto fill = latticeFill(kCubeHalf, r, r > 0.004 ? 58 : 550, kDown, 7);
    for (std::size_t i = 0; i < fill.sites.size(); ++i) {
      for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(fill.sites[i][a]) + r, kCubeHalf[a] * (1 + 1e-12));
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GE((fill.sites[i] - fill.sites[j]).norm(), 2 * r * (1 - 1e-12));
    }
  }
}

TEST(LatticeFill, FillsFromTheBottomAlongGravity) {
  const auto fill = latticeFill(kCubeHalf, 0.005, 16, Vec3(-1, 0, 0), 1);
  EXPECT_EQ(fill.heightAxis, 0);
  for (const auto& s : fill.sites) EXPECT_NEAR(s.x(), -0.015, 1e-12); // one full layer on the -x wall
}

TEST(LatticeFill, SeedChoosesTheTopLayerDeterministically) {
  const auto a = latticeFill(kCubeHalf, 0.005, 58, kDown, 1);
  const auto b = latticeFill(kCubeHalf, 0.005, 58, kDown, 1);
  const auto c = latticeFill(kCubeHalf, 0.005, 58, kDown, 2);
  ASSERT_EQ(a.sites.size(), 58u);
  EXPECT_EQ(a.sites, b.sites);
  EXPECT_NE(a.sites, c.sites);
}

TEST(LatticeFill, TooManyParticlesIsAClearError) {
  try {
    latticeFill(kCubeHalf, 0.005, 67, kDown, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 66"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace pdamp
