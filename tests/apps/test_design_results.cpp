// `pdamp design --results`: the simulated bouncing-bed optimum is the highest eta* among the points the
// classifier calls bouncing bed (or a transition nearest it), not the highest eta* of the map.
#include "results/ResultsWriter.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace pdamp {
namespace {

TEST(DesignResults, TheSimulatedOptimumIsTheBestBouncingBedPoint) {
  const std::string dir = std::string(PDAMP_BINARY_DIR) + "/test-design-results";
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/map.h5";
  {
    ResultsWriter w(file, {"test", "baseline", "", "", Vec3(0, 0, -9.81)});
    auto point = [&](double amplitude, double eta, const char* mode, const char* metrics) {
      PointRecord p;
      p.frequencyHz = 50;
      p.amplitude = amplitude;
      p.etaStar = eta;
      p.motionMode = mode;
      p.motionModeMetrics = metrics;
      w.appendPoint(p);
    };
    point(2e-3, 0.8, "bouncing-bed", "{}");
    point(1e-3, 0.9, "transition", "{\"nearest\": \"bouncing-bed\", \"second_nearest\": \"solid-like\"}");
    point(1e-4, 1.0, "global-fluidization", "{}"); // the map's maximum, but not a bouncing bed
    point(3e-3, 0.95, "transition", "{\"nearest\": \"solid-like\", \"second_nearest\": \"bouncing-bed\"}");
    w.finish();
  }
  const std::string cmd = std::string(PDAMP_BINARY_DIR) + "/pdamp design " + PDAMP_SOURCE_DIR +
                          "/scenarios/baseline.yaml --json --results " + file;
  FILE* out = popen(cmd.c_str(), "r");
  ASSERT_NE(out, nullptr);
  std::string json;
  char buf[4096];
  while (fgets(buf, sizeof buf, out)) json += buf;
  ASSERT_EQ(pclose(out), 0) << json;
  EXPECT_NE(json.find("\"x_opt_simulated_m\":0.001"), std::string::npos) << json;
  EXPECT_NE(json.find("\"eta_star_simulated_max\":0.9"), std::string::npos) << json;
  EXPECT_NE(json.find("\"simulated_selection\":\"bouncing-bed points\""), std::string::npos) << json;
}

} // namespace
} // namespace pdamp
