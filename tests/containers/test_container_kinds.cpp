// The container kinds through the scenario pipeline: capacity against the paper, rotated cubes, the
// cylinder's curved wall and its tessellation, and containment at the harshest point of the paper's grid.
#include "containers/Capacity.h"
#include "containers/Container.h"
#include "engine/system/DemSystem.h"
#include "engine/system/Settler.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

Scenario scenario(const std::vector<std::string>& overrides) {
  return loadScenarioFile(kBaseline, overrides);
}

TEST(ContainerCapacity, TheFourCentimetreCubeHoldsWhatThePaperSays) {
  // Paper Sect. 3: at most 65 spheres of 5 mm and 573 of 2.5 mm. pdamp's ordered layers (square layers in
  // the hollows of the one below) reach 66 and 565: within 2 %, the issue asks for 10 %.
  const auto cube = makeContainer(scenario({}).container);
  const int n5 = capacity(*cube, 0.005, Vec3(0, 0, -1));
  const int n25 = capacity(*cube, 0.0025, Vec3(0, 0, -1));
  EXPECT_EQ(n5, 66);
  EXPECT_EQ(n25, 565);
  EXPECT_NEAR(n5 / 65.0, 1.0, 0.10);
  EXPECT_NEAR(n25 / 573.0, 1.0, 0.10);
  // kappa = 1 - N/N_max (Eq. 21) for the baseline's 58 spheres, h = kappa L along x.
  const ClearanceEstimate c = clearanceEstimate(*cube, 58, 0.005, Vec3(0, 0, -1), Vec3(1, 0, 0));
  EXPECT_NEAR(c.kappa, 1.0 - 58.0 / 66.0, 1e-12);
  EXPECT_NEAR(c.clearance, c.kappa * 0.04, 1e-15);
}

TEST(ContainerCapacity, InsertsAndCylindersCountWhatFitsInside) {
  // Three zero-thickness plates leave four 10 mm compartments: one square layer of 4 x 4 each.
  const auto layered = makeContainer(scenario({"container.layers={count: 3, thickness: 0}"}).container);
  EXPECT_EQ(capacity(*layered, 0.005, Vec3(0, 0, -1)), 64);
  // Plates of 1 mm leave 9.25 mm: no 10 mm sphere fits.
  const auto thick = makeContainer(scenario({"container.layers={count: 3, thickness: 0.001}"}).container);
  EXPECT_EQ(capacity(*thick, 0.005, Vec3(0, 0, -1)), 0);
  // Every lattice site of the cylinder lies inside it, and the count is below the volume bound.
  const auto cyl = makeContainer(
      scenario(
          {"container={shape: cylinder, cylinder: {radius: 0.02, height: 0.05, axis: x}, material: AL6060}"})
          .container);
  const int n = capacity(*cyl, 0.0025, Vec3(0, 0, -1));
  const double sphere = 4.0 / 3.0 * std::numbers::pi * std::pow(0.0025, 3);
  EXPECT_GT(n, 0.4 * cyl->innerVolume() / sphere);    // a square lattice in a circle: about 0.46
  EXPECT_LT(n, 0.7405 * cyl->innerVolume() / sphere); // never denser than Kepler's bound
}

// One sphere in a rotated cube comes to rest where the lowest point of the cavity is: at the container-frame
// vertex (h - r) sign(g_c) along every axis that gravity (in the container's axes) has a component on.
void expectRestsInTheLowestCorner(const std::string& preset) {
  const Scenario s = scenario({"particles.0.count=1", "container.orientation={preset: " + preset + "}"});
  const ModelSetup m = makeModelSetup(s);
  const PreparedBed bed = prepareBed(s, m);
  const Vec3 g = m.settings.gravity;
  ASSERT_NEAR(g.norm(), 9.81, 1e-9);
  EXPECT_NEAR((s.container.orientation * g - s.gravity).norm(), 0.0, 1e-12);
  const Vec3 x = bed.state.x[0];
  int constrained = 0;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(g[a]) < 1e-6) continue; // free along this axis
    ++constrained;
    EXPECT_NEAR(x[a], (g[a] > 0 ? 1.0 : -1.0) * (0.02 - 0.005), 2e-6) << preset << " axis " << a;
  }
  EXPECT_EQ(constrained, preset == "corner" ? 3 : 2) << preset;
}

TEST(RotatedContainers, ASphereRestsWhereGravityAndTheRotationPutIt) {
  for (const char* preset : {"x45", "y45", "corner"}) expectRestsInTheLowestCorner(preset);
}

TEST(RotatedContainers, TheCornerPresetPutsABodyDiagonalAlongTheExcitation) {
  const Scenario s = scenario({"container.orientation=corner"});
  const Vec3 diagonal = s.container.orientation * Vec3(1, 1, 1).normalized();
  EXPECT_NEAR((diagonal - Vec3::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.container.orientation.transpose() * s.container.orientation - Mat3::Identity()).norm(), 0.0,
              1e-12);
}

TEST(Cylinder, ASphereRestingOnTheCurvedWallHasTheHertzOverlap) {
  // Axis along x, gravity -z: a sphere let down onto the bottom line of the curved wall. Overlap from
  // m g = k delta^1.5 with the flat-wall stiffness k = 4/3 E* sqrt(r) (docs/containers.md). The meshed
  // cylinder carries the same weight; its facets lie up to the chord error (1e-4 R) inside the circle.
  const Scenario s = scenario({"particles.0.count=1", "contact.friction.model=none",
                               "container={shape: cylinder, cylinder: {radius: 0.02, height: 0.05, axis: x}, "
                               "material: AL6060}"});
  const ModelSetup m = makeModelSetup(s);
  const double r = 0.005, R = 0.02, mass = 4.0 / 3.0 * std::numbers::pi * r * r * r * 7800.0;
  const double k = 4.0 / 3.0 * m.table.get(0, m.table.wallIndex()).eStar * std::sqrt(r);
  const double delta = std::pow(mass * 9.81 / k, 2.0 / 3.0);
  for (WallMode mode : {WallMode::Analytic, WallMode::Mesh}) {
    ParticleSet p;
    p.add(r, 7800.0, 0, Vec3(0.003, 0, -(R - r) + 1e-7), Vec3::Zero());
    DemSettings settings = m.settings;
    settings.dt = 1e-6;
    DemSystem sys(std::move(p), m.table, m.container->walls(mode), SineMotion(), settings);
    sys.run(100000);
    // The contact still rings faintly: average the wall force over 20 ms (many ring periods).
    double force = 0.0;
    for (int step = 0; step < 20000; ++step) {
      sys.step();
      force += sys.bedForce().z() / 20000;
    }
    const Vec3 x = sys.particles().x[0];
    EXPECT_NEAR(force / (mass * 9.81), 1.0, 1e-4) << (mode == WallMode::Mesh ? "mesh" : "analytic");
    EXPECT_NEAR(x.y(), 0.0, 1e-9);
    if (mode == WallMode::Analytic) {
      EXPECT_NEAR((-x.z() - (R - r)) / delta, 1.0, 1e-3);
    } else {
      EXPECT_LT(std::abs(-x.z() - (R - r) - delta), 1e-4 * R + 1e-3 * delta);
    }
  }
}

TEST(Cylinder, TheTessellationKeepsItsChordErrorBound) {
  // Vertices on the true circle; every side facet's mid-chord no deeper than 1e-4 R inside it.
  const Scenario s = scenario(
      {"container={shape: cylinder, cylinder: {radius: 0.02, height: 0.05, axis: x}, material: AL6060}"});
  const TriangleMesh mesh = makeContainer(s.container)->surface();
  const double R = 0.02;
  double worst = 0.0;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = mesh.corner(t, k), b = mesh.corner(t, (k + 1) % 3);
      const double ra = std::hypot(a.y(), a.z()), rb = std::hypot(b.y(), b.z());
      if (std::abs(ra - R) > 1e-12 || std::abs(rb - R) > 1e-12) continue; // not a chord of the rim
      if (std::abs(a.x() - b.x()) > 1e-12) continue;                      // along the side, not a chord
      const Vec3 mid = 0.5 * (a + b);
      worst = std::max(worst, (R - std::hypot(mid.y(), mid.z())) / R);
    }
  }
  EXPECT_GT(worst, 0.5e-4); // the bound is used, not wasted
  EXPECT_LE(worst, 1e-4);
}

// Shakes the scenario's bed at f, Gamma for `periods` and checks at every step that every centre is inside
// the container (by the primitive's exact walls) and no overlap exceeds 5 % of the radius.
void expectContained(std::vector<std::string> overrides, double f, double gamma, int periods) {
  overrides.push_back(
      "initial_state={fill: ordered}"); // the fill is not under test; ordered layers are quick
  overrides.push_back("excitation.frequency_hz=" + std::to_string(f));
  overrides.push_back("excitation.gamma=" + std::to_string(gamma));
  const Scenario s = scenario(overrides);
  const ModelSetup m = makeModelSetup(s);
  const ContainerWalls exact =
      m.container->walls(s.container.shape == "mesh" ? WallMode::Auto : WallMode::Analytic);
  const PreparedBed bed = prepareBed(s, m);
  const TimeStepChoice dt = chooseTimeStep(s, m, s.excitation);
  DemSettings settings = m.settings;
  settings.dt = dt.dt;
  const double omega = 2.0 * std::numbers::pi * f;
  const SineMotion motion(m.toContainer(s.excitation.direction), s.excitation.amplitude, omega);
  DemSystem sys(toParticleSet(bed.state, motion.position(0.0), motion.velocity(0.0)), m.table, m.walls,
                motion, settings);
  double worst = -1.0;
  for (long k = 0; k < dt.stepsPerPeriod * periods; ++k) {
    sys.step();
    const Vec3 c = motion.position(sys.time());
    const ParticleSet& p = sys.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 x = p.x[i] - c;
      ASSERT_TRUE(exact.containsCentre(x)) << "particle " << i << " left at step " << k;
      worst = std::max(worst, exact.maxOverlap(x, p.radius[i]) / p.radius[i]);
    }
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(worst, 0.0); // the walls were hit
}

TEST(Containment, NoParticleLeavesAnyContainerAt1000HzGamma40) {
  const int periods = 25;
  expectContained({}, 1000, 40, periods);
  expectContained({"container.walls=mesh"}, 1000, 40, periods);
  expectContained({"container.size=[0.08, 0.02, 0.04]"}, 1000, 40, periods);
  expectContained({"container.layers={count: 3, thickness: 0}", "particles.0.count=56"}, 1000, 40, periods);
  expectContained({"container.orientation=corner"}, 1000, 40, periods);
  const std::string cylinder =
      "container={shape: cylinder, cylinder: {radius: 0.02, height: 0.05, cap_offset: -0.005, axis: x}, "
      "material: AL6060";
  expectContained({cylinder + "}", "particles.0.count=25"}, 1000, 40, periods);
  expectContained({cylinder + ", walls: mesh}", "particles.0.count=25"}, 1000, 40, periods);
  expectContained({"container={shape: mesh, mesh: {file: " + std::string(PDAMP_SOURCE_DIR) +
                   "/assets/meshes/cube_40mm.stl, units: mm}, material: AL6060}"},
                  1000, 40, periods);
}

} // namespace
} // namespace pdamp
