// The same point run with analytic walls and with the mesh the primitive tessellates, from the same settled
// bed. At a periodic point (40 Hz, Gamma 1: the bed follows the container in a stable cycle) round-off does
// not grow, so eta* and m_eff must agree closely; the issue asks for 0.5 %. (At chaotic points single runs
// differ by tens of percent from round-off alone; there only distributions can be compared.)
#include "scenarios/BedPreparation.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

struct Pair {
  PointResult analytic, mesh;
};

Pair runBothWays(std::vector<std::string> overrides) {
  overrides.push_back("excitation.frequency_hz=40");
  overrides.push_back("excitation.gamma=1");
  const Scenario s = loadScenarioFile(kBaseline, overrides);
  const ModelSetup analytic = makeModelSetup(s);
  const PreparedBed bed = prepareBed(s, analytic);
  ModelSetup meshed = analytic;
  meshed.walls = analytic.container->walls(WallMode::Mesh);
  EXPECT_TRUE(meshed.walls.isMesh());
  return {simulatePoint(s, analytic, bed.state, s.excitation),
          simulatePoint(s, meshed, bed.state, s.excitation)};
}

void expectAgree(const Pair& p, double tolerance) {
  EXPECT_NEAR(p.mesh.metrics.etaStar / p.analytic.metrics.etaStar, 1.0, tolerance);
  EXPECT_NEAR(p.mesh.metrics.mEffRatio / p.analytic.metrics.mEffRatio, 1.0, tolerance);
  EXPECT_NEAR(p.mesh.eDissLedgerPerCycle / p.analytic.eDissLedgerPerCycle, 1.0, tolerance);
  EXPECT_GT(p.analytic.metrics.etaStar, 0.0);
}

TEST(MeshVsAnalytic, TheBaselineBoxAgreesAtAPeriodicPoint) {
  const Pair p = runBothWays({});
  expectAgree(p, 0.005);
  std::printf("box 40 Hz Gamma 1: eta* %.6f (analytic) %.6f (mesh); m_eff/m_bed %.6f %.6f\n",
              p.analytic.metrics.etaStar, p.mesh.metrics.etaStar, p.analytic.metrics.mEffRatio,
              p.mesh.metrics.mEffRatio);
}

TEST(MeshVsAnalytic, TheCylinderAgreesAtAPeriodicPoint) {
  // Two spheres of 5 mm in a horizontal tube of 6 mm radius, shaken along its axis: the curved wall carries
  // all the weight and every sliding contact, and the response is periodic (a 1e-12 m nudge of the bed
  // changes nothing). The meshed tube's facets lie up to the chord error (1e-4 R) inside the circle.
  // Larger beds in the paper's 20 mm cylinder are multi-stable at this point: there analytic and mesh runs
  // (and runs from slightly different beds) settle into different cycles, 1-9 % apart in eta*.
  const Pair p = runBothWays({"container={shape: cylinder, cylinder: {radius: 0.006, height: 0.04, axis: x}, "
                              "material: AL6060}",
                              "particles.0.count=2"});
  expectAgree(p, 0.005);
  std::printf("cylinder 40 Hz Gamma 1: eta* %.6f (analytic) %.6f (mesh); m_eff/m_bed %.6f %.6f\n",
              p.analytic.metrics.etaStar, p.mesh.metrics.etaStar, p.analytic.metrics.mEffRatio,
              p.mesh.metrics.mEffRatio);
}

} // namespace
} // namespace pdamp
