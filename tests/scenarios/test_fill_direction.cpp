// initial_state.fill_direction: a box filled lying on its -x wall and then stood upright. With the ordered
// layers the lattice's free space ends up towards the +x wall.
#include "core/Errors.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

TEST(FillDirection, OrderedLayersAlongMinusXKeepTheLayersAtTheWallWhenStoodUpright) {
  const Scenario s =
      loadScenarioFile(kBaseline, {"initial_state={fill: ordered, fill_direction: [-1, 0, 0]}"});
  const PreparedBed bed = prepareBed(s, makeModelSetup(s));
  ASSERT_EQ(bed.state.size(), 58u);
  // 58 spheres of 5 mm: layers of 16 (square, touching the side walls), 9 (in the hollows), 16, 9 and 8 of
  // the fifth's 16 sites, stacked along x from the -x wall every r sqrt(2). Stood upright, the layer at the
  // -x wall stays (its columns lean on the wall, held there by the hollow layer in front), and so does that
  // hollow layer (held between two square ones). Further out the lattice has nothing in front of it: the
  // fourth layer hangs 5 mm above the floor and the square columns of the third can topple, so they tumble
  // forward into the free space.
  const double r = 0.005, pitch = r * std::sqrt(2.0);
  int atLayer[2] = {0, 0};
  double zMin = 1.0, xMean = 0.0;
  for (std::size_t i = 0; i < bed.state.size(); ++i) {
    const double x = bed.state.x[i].x();
    for (int k = 0; k < 2; ++k)
      if (std::abs(x - (-0.02 + r + k * pitch)) < 1e-3 * r) ++atLayer[k];
    zMin = std::min(zMin, bed.state.x[i].z());
    xMean += x / 58.0;
  }
  EXPECT_EQ(atLayer[0], 16);
  EXPECT_EQ(atLayer[1], 9);
  EXPECT_NEAR(zMin, -0.02 + r, 1e-3 * r); // the bed stands on the floor
  // Filled along gravity instead, no sphere would sit at x = -20 + r + r sqrt(2) mm: the hollow layers'
  // centres lie on the grid -10, 0, 10 mm. The centre of mass is reported, not asserted (where the tumbling
  // spheres land is chaotic): -1.95 mm when this was written.
  std::printf("centre of mass x = %.4g mm\n", 1e3 * xMean);
}

TEST(FillDirection, MustBeANonZeroVectorAndNotWithAFile) {
  EXPECT_THROW(loadScenarioFile(kBaseline, {"initial_state={fill: ordered, fill_direction: [0, 0, 0]}"}),
               InputError);
  EXPECT_THROW(loadScenarioFile(kBaseline, {"initial_state={fill: ordered, fill_direction: [1, 0]}"}),
               InputError);
}

} // namespace
} // namespace pdamp
