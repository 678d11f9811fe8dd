// Impact FEA against the verification ladder of docs/physics.md 8.7, on coarse meshes (fast).
#include "core/Errors.h"
#include "engine/fea/FeaMaterialLibrary.h"
#include "engine/fea/ImpactSimulation.h"
#include "engine/fea/ThorntonModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pdamp {
namespace {

ImpactSetup coarse(const J2PerzynaMaterial& sphere, ImpactPartner partner, double refinement = 0.5) {
  ImpactSetup s;
  s.sphereMaterial = sphere;
  s.radius = 5e-3;
  s.partner = partner;
  s.mesh.refinement = refinement;
  return s;
}

void expectHealthy(const ImpactResult& r) {
  EXPECT_LT(r.energyBalanceError, 0.01) << "v = " << r.impactSpeed;
  EXPECT_LT(r.hourglassFraction, 0.05) << "v = " << r.impactSpeed;
}

TEST(ImpactFea, HertzContactTimeFormula) {
  // docs/physics.md 2: 30.1 us (pp, 1 m/s), 45.7 us (sphere on AL6060 wall, 1 m/s), r = 5 mm.
  const ImpactSimulation pp(coarse(FeaMaterialLibrary::s235(), ImpactPartner::SameSphere, 0.25));
  EXPECT_NEAR(pp.hertzContactTime(1.0), 30.1e-6, 0.05e-6);
  EXPECT_NEAR(pp.hertzContactTime(0.1), 47.7e-6, 0.05e-6);
  ImpactSetup w = coarse(FeaMaterialLibrary::s235(), ImpactPartner::ClampedCylinder, 0.25);
  w.partnerMaterial = FeaMaterialLibrary::al6060();
  EXPECT_NEAR(ImpactSimulation(w).hertzContactTime(1.0), 45.7e-6, 0.05e-6);
  // Sphere at 0.5 m/s on a rigid plane = the pp case at 1 m/s (docs/physics.md 8.1).
  EXPECT_NEAR(ImpactSimulation(coarse(FeaMaterialLibrary::s235(), ImpactPartner::RigidPlane, 0.25))
                  .hertzContactTime(0.5),
              pp.hertzContactTime(1.0), 1e-12);
}

TEST(ImpactFea, ElasticSphereOnRigidPlaneIsHertzian) {
  // docs/physics.md 8.7 step 1: r 5 mm at 0.5 m/s on the symmetry plane = pp at 1 m/s:
  // t_c = 30.1 us, F_max = 249 N, e within about 1 % of 1.
  ImpactSetup s = coarse(FeaMaterialLibrary::s235().elasticOnly(), ImpactPartner::RigidPlane);
  s.impactSpeed = 0.5;
  const ImpactResult r = simulateImpact(s);
  EXPECT_GE(r.restitution, 0.99);
  EXPECT_LE(r.restitution, 1.001);
  EXPECT_NEAR(r.contactTime / 30.1e-6, 1.0, 0.03);
  EXPECT_NEAR(r.maxContactForce / 249.0, 1.0, 0.05);
  EXPECT_NEAR(r.restitutionCentreNode, r.restitution, 0.01);
  EXPECT_EQ(r.maxPlasticStrain, 0.0);
  EXPECT_LT(r.vibrationEnergy, 0.01);
  expectHealthy(r);
}

TEST(ImpactFea, ElasticSphereOnElasticClampedCylinderIsHertzian) {
  // Two deformable bodies through the node-to-segment constraint: t_c = 45.7 us, F_max = 329 N at 1 m/s
  // (half-space Hertz with E* = 57.0 GPa), no penetration.
  ImpactSetup s = coarse(FeaMaterialLibrary::s235().elasticOnly(), ImpactPartner::ClampedCylinder);
  s.partnerMaterial = FeaMaterialLibrary::al6060().elasticOnly();
  s.impactSpeed = 1.0;
  const ImpactResult r = simulateImpact(s);
  EXPECT_GE(r.restitution, 0.99);
  EXPECT_LE(r.restitution, 1.001);
  EXPECT_NEAR(r.contactTime / 45.7e-6, 1.0, 0.03);
  EXPECT_NEAR(r.maxContactForce / 329.0, 1.0, 0.05);
  EXPECT_LT(r.maxPenetration, 1e-3 * 15.5e-6); // delta_max = 15.5 um
  expectHealthy(r);
}

TEST(ImpactFea, PenaltyContactIsSofterThanTheConstraint) {
  // The penalty spring at the stability limit is about as stiff as one element: it penetrates by a few %
  // of delta_max (~ h/a) but keeps t_c and e; the kinematic constraint does not penetrate at all.
  ImpactSetup s = coarse(FeaMaterialLibrary::s235().elasticOnly(), ImpactPartner::ClampedCylinder);
  s.partnerMaterial = FeaMaterialLibrary::al6060().elasticOnly();
  s.impactSpeed = 1.0;
  s.solver.surfaceContact = SurfaceContactMethod::Penalty;
  const ImpactResult r = simulateImpact(s);
  EXPECT_GE(r.restitution, 0.99);
  EXPECT_NEAR(r.contactTime / 45.7e-6, 1.0, 0.03);
  EXPECT_GT(r.maxPenetration, 0.005 * 15.5e-6);
  EXPECT_LT(r.maxPenetration, 0.1 * 15.5e-6);
  expectHealthy(r);
}

// Elastic-perfectly plastic, rate independent, sigma_y chosen so that v_y is resolved by a coarse mesh.
J2PerzynaMaterial hardSteel() {
  return J2PerzynaMaterial("hard", 208e9, 0.3, 7800, HardeningCurve::perfectlyPlastic(2000e6));
}

TEST(ImpactFea, NoPlasticityBelowYieldVelocity) {
  // First yield when the Hertz peak pressure reaches about 1.6 sigma_y, i.e. at Thornton's v_y.
  const J2PerzynaMaterial m = hardSteel();
  const double vy = ThorntonModel::forPair(m, 5e-3, m, 5e-3, false).yieldVelocity(1.0);
  EXPECT_NEAR(vy, 0.39, 0.01);
  const ImpactSimulation sim(coarse(m, ImpactPartner::SameSphere));
  const ImpactResult below = sim.run(0.5 * vy);
  EXPECT_EQ(below.maxPlasticStrain, 0.0);
  EXPECT_GT(below.restitution, 0.995);
  const ImpactResult above = sim.run(3.0 * vy);
  EXPECT_GT(above.maxPlasticStrain, 1e-3);
  EXPECT_LT(above.restitution, 0.98);
  EXPECT_GT(above.restitution, thorntonRestitution(3.0 * vy, 2.5e-3, 0.5 * 4.084e-3, 114.3e9, 3200e6) - 0.02);
  expectHealthy(below);
  expectHealthy(above);
}

TEST(ImpactFea, HighSpeedSlopeApproachesMinusOneQuarter) {
  // S235 flat at 230 MPa, rate independent: v_y = 1.76 mm/s, so 0.3-3 m/s is v/v_y = 170-1700, the fully
  // plastic regime where e ~ v^(-1/4) (docs/physics.md 7.2; Thornton's asymptote).
  const ImpactSimulation sim(
      coarse(FeaMaterialLibrary::s235().perfectlyPlastic(), ImpactPartner::SameSphere));
  const double v[] = {0.3, 1.0, 3.0};
  std::vector<double> e;
  for (double vk : v) {
    const ImpactResult r = sim.run(vk);
    expectHealthy(r);
    e.push_back(r.restitution);
  }
  const double slopeLow = std::log(e[1] / e[0]) / std::log(v[1] / v[0]);
  const double slopeHigh = std::log(e[2] / e[1]) / std::log(v[2] / v[1]);
  EXPECT_LT(slopeHigh, slopeLow); // steepening towards the asymptote
  EXPECT_NEAR(slopeHigh, -0.25, 0.05);
  EXPECT_LT(e[2], e[1]);
}

TEST(ImpactFea, PaperMaterialsRestitutionFallsWithSpeed) {
  // Full model (hardening + Perzyna): close to 1 at low speed, below 0.5 at high speed (paper Fig. 5);
  // rate hardening makes S235 bounce more than without it.
  const ImpactSimulation sim(coarse(FeaMaterialLibrary::s235(), ImpactPartner::SameSphere));
  const double v[] = {0.01, 0.1, 1.0, 5.0};
  std::vector<double> e;
  for (double vk : v) {
    const ImpactResult r = sim.run(vk);
    expectHealthy(r);
    e.push_back(r.restitution);
  }
  EXPECT_GT(e[0], 0.9);
  for (std::size_t k = 1; k < e.size(); ++k) EXPECT_LT(e[k], e[k - 1]);
  EXPECT_LT(e[3], 0.5);
  const ImpactResult ri =
      ImpactSimulation(coarse(FeaMaterialLibrary::s235().rateIndependent(), ImpactPartner::SameSphere))
          .run(1.0);
  EXPECT_GT(e[2], ri.restitution + 0.03);
}

TEST(ImpactFea, SphereOnAluminiumWallYieldsTheAluminium) {
  ImpactSetup s = coarse(FeaMaterialLibrary::s235(), ImpactPartner::ClampedCylinder);
  s.partnerMaterial = FeaMaterialLibrary::al6060();
  s.impactSpeed = 1.0;
  const ImpactResult r = simulateImpact(s);
  EXPECT_GT(r.partnerMaxPlasticStrain, r.sphereMaxPlasticStrain); // the softer wall yields first (7.1)
  EXPECT_GT(r.restitution, 0.4);
  EXPECT_LT(r.restitution, 0.8);
  EXPECT_LT(r.maxPenetration, 1e-3 * 15.5e-6);
  expectHealthy(r);
}

TEST(ImpactFea, CoarseMeshConvergence) {
  // Fast variant of the convergence check (the 2 % criterion at paper resolution is in the long tests):
  // going from refinement 0.5 to 0.7 changes e at 1 m/s by a few % on these coarse meshes.
  const double e1 = ImpactSimulation(coarse(FeaMaterialLibrary::s235(), ImpactPartner::SameSphere, 0.5))
                        .run(1.0)
                        .restitution;
  const double e2 = ImpactSimulation(coarse(FeaMaterialLibrary::s235(), ImpactPartner::SameSphere, 0.7))
                        .run(1.0)
                        .restitution;
  EXPECT_NEAR(e2 / e1, 1.0, 0.04);
}

TEST(ImpactFea, TableApiReportsProgress) {
  const ImpactSetup s = coarse(FeaMaterialLibrary::s235().elasticOnly(), ImpactPartner::SameSphere, 0.25);
  const std::vector<double> speeds = logSpacedSpeeds(0.1, 1.0, 2);
  EXPECT_DOUBLE_EQ(speeds[0], 0.1);
  EXPECT_DOUBLE_EQ(speeds[1], 1.0);
  std::size_t calls = 0;
  const auto table =
      restitutionTable(s, speeds, [&](std::size_t done, std::size_t total, const ImpactResult& r) {
        ++calls;
        EXPECT_EQ(total, 2u);
        EXPECT_EQ(done, calls);
        EXPECT_DOUBLE_EQ(r.impactSpeed, speeds[done - 1]);
      });
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(calls, 2u);
  // Elastic: t_c ~ v^(-1/5).
  EXPECT_NEAR(table[0].contactTime / table[1].contactTime, std::pow(10.0, 0.2), 0.05);
  EXPECT_THROW(ImpactSimulation(s).run(-1.0), InputError);
  EXPECT_THROW(logSpacedSpeeds(0.0, 1.0, 3), InputError);
}

} // namespace
} // namespace pdamp
