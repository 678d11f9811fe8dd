// The random compaction fill: below the lid, inside the walls, deterministic, and a clear fallback when the
// compacted bed would stand above the lid.
#include "scenarios/BedPreparation.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

PreparedBed prepare(int count) {
  const Scenario s = loadScenarioFile(
      kBaseline, {"particles.0.count=" + std::to_string(count), "initial_state={fill: random}"});
  return prepareBed(s, makeModelSetup(s));
}

TEST(RandomFill, FortySpheresRestBelowTheLidWithoutDeepOverlaps) {
  const PreparedBed bed = prepare(40);
  ASSERT_EQ(bed.state.size(), 40u);
  EXPECT_NE(bed.description.front().find("fill: random"), std::string::npos) << bed.description.front();
  for (std::size_t i = 0; i < bed.state.size(); ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(bed.state.x[i][a]) + 0.005, 0.02 + 1e-6); // inside the box
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GT((bed.state.x[i] - bed.state.x[j]).norm(), 0.01 * (1.0 - 1e-3)); // resting contacts only
  }
}

TEST(RandomFill, ThePapersBedOfFiftyEightFitsOnceTheLidPresses) {
  // Poured and tapped, 58 spheres of 5 mm stand about 41 mm high; the lid presses them below 40 mm.
  const PreparedBed bed = prepare(58);
  EXPECT_NE(bed.description.front().find("fill: random"), std::string::npos) << bed.description.front();
  double top = 0.0;
  for (std::size_t i = 0; i < bed.state.size(); ++i) top = std::max(top, bed.state.x[i].z() + 0.005);
  EXPECT_LE(top, 0.02 + 1e-6);
}

TEST(RandomFill, SameSeedSameBed) {
  const PreparedBed a = prepare(30), b = prepare(30);
  for (std::size_t i = 0; i < a.state.size(); ++i) EXPECT_EQ(a.state.x[i], b.state.x[i]);
}

TEST(RandomFill, FallsBackToOrderedLayersAboveTheLid) {
  // 66 spheres of 5 mm (as many as the ordered layers hold) cannot end below the lid of the 4 cm cube from a
  // random packing: the ordered layers take over, and say so.
  const PreparedBed bed = prepare(66);
  bool fellBack = false;
  for (const auto& line : bed.description)
    fellBack = fellBack || line.find("ordered layers instead") != std::string::npos;
  EXPECT_TRUE(fellBack) << bed.description.front();
  EXPECT_EQ(bed.state.size(), 66u);
}

} // namespace
} // namespace pdamp
