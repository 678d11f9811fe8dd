// Binary impacts through the full DemSystem (the run's own contact code): restitution and contact time.
#include "engine/particles/MaterialLibrary.h"
#include "engine/system/BinaryImpact.h"

#include <gtest/gtest.h>

namespace pdamp {
namespace {

BinaryImpactSetup setup(BinaryImpactPair pair, double e, double v) {
  BinaryImpactSetup s;
  s.pair = pair;
  s.sphere = *builtinMaterial("S235");
  s.wall = *builtinMaterial("AL6060");
  s.radius = 0.005;
  s.restitution = std::make_shared<ConstantRestitution>(e);
  s.speed = v;
  return s;
}

class RestitutionGrid : public ::testing::TestWithParam<std::tuple<BinaryImpactPair, double, double>> {};

TEST_P(RestitutionGrid, MeasuredWithinOnePerMille) {
  const auto [pair, e, v] = GetParam();
  const BinaryImpactResult r = simulateBinaryImpact(setup(pair, e, v));
  EXPECT_NEAR(r.restitution, e, 1e-3) << "dt = " << r.dt << ", steps = " << r.steps;
}

INSTANTIATE_TEST_SUITE_P(
    AllPairsSpeedsRestitutions, RestitutionGrid,
    ::testing::Combine(::testing::Values(BinaryImpactPair::SphereSphere, BinaryImpactPair::SphereWall),
                       ::testing::Values(0.1, 0.5, 0.8, 0.95, 0.99), ::testing::Values(0.01, 0.1, 1.0, 5.0)));

TEST(BinaryImpact, NearElasticContactTimeMatchesHertz) {
  // For e = 0.99 the damped contact lasts about 0.1 % longer than the elastic one (docs/physics.md 1.7).
  for (auto pair : {BinaryImpactPair::SphereSphere, BinaryImpactPair::SphereWall}) {
    for (double v : {0.01, 0.1, 1.0, 5.0}) {
      const BinaryImpactResult r = simulateBinaryImpact(setup(pair, 0.99, v));
      EXPECT_NEAR(r.contactTime / r.hertzContactTime, 1.0, 0.01) << "v = " << v;
    }
  }
}

TEST(BinaryImpact, HertzContactTimeMatchesReferenceTable) {
  // docs/physics.md 2: r 5 mm steel, pp at 1 m/s 30.1 us, on Al wall at 1 m/s 45.7 us.
  EXPECT_NEAR(simulateBinaryImpact(setup(BinaryImpactPair::SphereSphere, 0.9, 1.0)).hertzContactTime, 30.1e-6,
              0.1e-6);
  EXPECT_NEAR(simulateBinaryImpact(setup(BinaryImpactPair::SphereWall, 0.9, 1.0)).hertzContactTime, 45.7e-6,
              0.1e-6);
}

TEST(BinaryImpact, VerletAlsoReachesTarget) {
  BinaryImpactSetup s = setup(BinaryImpactPair::SphereSphere, 0.7, 1.0);
  s.integrator = IntegratorChoice::VelocityVerlet;
  EXPECT_NEAR(simulateBinaryImpact(s).restitution, 0.7, 1e-3);
}

} // namespace
} // namespace pdamp
