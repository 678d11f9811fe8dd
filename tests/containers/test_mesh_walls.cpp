// Mesh walls in the step loop against the analytic walls they tessellate: the same trajectories, one contact
// per wall (a flat wall of many triangles acts as one plane), the resting force m g wherever the sphere sits.
#include "engine/collision/ContainerWalls.h"
#include "engine/collision/MeshWallQuery.h"
#include "engine/contact/RestitutionModel.h"
#include "engine/particles/MaterialLibrary.h"
#include "engine/system/DemSystem.h"
#include "geometry/ProceduralMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace pdamp {
namespace {

constexpr double kR = 0.005;
constexpr double kRho = 7800.0;
const Vec3 kSize(0.04, 0.04, 0.04);

PairTable steelOnAluminium() {
  return PairTable({*builtinMaterial("S235")}, *builtinMaterial("AL6060"),
                   std::make_shared<ConstantRestitution>(0.8));
}

double sphereMass() {
  return 4.0 / 3.0 * std::numbers::pi * kR * kR * kR * kRho;
}

ContainerWalls meshBox(int divisions = 1) {
  return ContainerWalls::mesh(std::make_shared<const TriangleMesh>(makeBox(kSize, divisions)));
}

DemSystem oneSphere(const ContainerWalls& walls, const Vec3& x, const Vec3& v, const Vec3& g,
                    FrictionModel friction = FrictionModel::Sliding) {
  ParticleSet p;
  p.add(kR, kRho, 0, x, v);
  DemSettings s;
  s.friction = friction;
  s.dt = 1e-6;
  s.gravity = g;
  return DemSystem(std::move(p), steelOnAluminium(), walls, SineMotion(), s);
}

// Largest distance between the two runs' positions over the flight, relative to the distance travelled.
double trajectoryGap(const Vec3& x0, const Vec3& v0, const Vec3& g, long steps) {
  DemSystem a = oneSphere(BoxWalls{0.5 * kSize}, x0, v0, g);
  DemSystem b = oneSphere(meshBox(), x0, v0, g);
  double gap = 0.0, travelled = 0.0;
  long contacts = 0;
  for (long k = 0; k < steps; ++k) {
    a.step();
    b.step();
    gap = std::max(gap, (a.particles().x[0] - b.particles().x[0]).norm());
    gap = std::max(gap, kR * (a.particles().w[0] - b.particles().w[0]).norm() / std::max(v0.norm(), 1e-12));
    travelled = std::max(travelled, (a.particles().x[0] - x0).norm());
    contacts = a.contactEvaluations();
  }
  EXPECT_GT(contacts, 0) << "the throw must reach a wall";
  EXPECT_EQ(a.contactEvaluations(), b.contactEvaluations());
  return gap / travelled;
}

TEST(MeshWalls, ThrowsAtAFaceAnEdgeAndACornerFollowTheAnalyticTrajectory) {
  const Vec3 g(0, 0, -9.81);
  // Aimed at the -x face (off-centre, so it also spins), at the edge x-/y-, and into the corner x-/y-/z-;
  // 25 ms covers the flight and the first impacts (several for the corner).
  EXPECT_LT(trajectoryGap(Vec3(0, 0.003, 0.002), Vec3(-1.0, 0.2, 0.1), g, 25000), 1e-9);
  EXPECT_LT(trajectoryGap(Vec3(0.002, 0.002, 0), Vec3(-1.0, -1.0, 0.3), g, 25000), 1e-9);
  EXPECT_LT(trajectoryGap(Vec3(0.003, 0.003, 0.003), Vec3(-1.0, -1.0, -1.0), g, 25000), 1e-9);
}

struct Rest {
  Vec3 x, force; // where the sphere rests, and the force of the walls on it
};

// Lets a sphere come to rest (frictionless, so it settles straight down): where it rests and the wall force.
Rest rest(const ContainerWalls& walls, const Vec3& x, const Vec3& g) {
  DemSystem sys = oneSphere(walls, x, Vec3::Zero(), g, FrictionModel::None);
  sys.run(60000);
  EXPECT_LT(sys.particles().v[0].norm(), 1e-5);
  return {sys.particles().x[0], sys.bedForce()};
}

TEST(MeshWalls, ASphereOverTheDiagonalOfAFaceFeelsOneContactOfWeightMg) {
  // makeBox splits each face square along a diagonal: put the centre exactly over it (x = y on the floor).
  const Vec3 g(0, 0, -9.81);
  const ContainerWalls walls = meshBox();
  const Rest sys = rest(walls, Vec3(0.007, 0.007, -0.02 + kR + 1e-7), g);
  const Vec3 x = sys.x;
  EXPECT_EQ(sphereMeshContacts(walls.triangles(), walls.topology(), x, kR,
                               MeshWallQuery::bruteForce(walls.triangles(), x, kR))
                .size(),
            1u);
  EXPECT_NEAR(sys.force.z() / (sphereMass() * 9.81), 1.0, 1e-6);
  EXPECT_NEAR(sys.force.x(), 0.0, 1e-12);
  EXPECT_NEAR(sys.force.y(), 0.0, 1e-12);
}

TEST(MeshWalls, ASphereInACornerFeelsThreeWallContactsThatBalanceGravity) {
  const Vec3 g = -9.81 / std::sqrt(3.0) * Vec3(1, 1, 1); // pulls into the x-/y-/z- corner
  const ContainerWalls walls = meshBox();
  const Rest sys = rest(walls, Vec3::Constant(-0.02 + kR + 1e-7), g);
  const Vec3 x = sys.x;
  const auto contacts = sphereMeshContacts(walls.triangles(), walls.topology(), x, kR,
                                           MeshWallQuery::bruteForce(walls.triangles(), x, kR));
  EXPECT_EQ(contacts.size(), 3u);
  EXPECT_NEAR((sys.force + sphereMass() * g).norm() / (sphereMass() * 9.81), 0.0, 1e-6);
}

TEST(MeshWalls, OnAFinelyTessellatedWallTheRestingForceDoesNotDependOnWhereTheSphereSits) {
  // 16 x 16 squares a face (3072 triangles): centres over a face interior, over an edge between triangles,
  // over a vertex where eight triangles meet, and anywhere else.
  const ContainerWalls walls = meshBox(16);
  const double cell = kSize.x() / 16;
  const double z = -0.02 + kR + 1e-7;
  const double mg = sphereMass() * 9.81;
  double overlap0 = -1.0;
  for (const Vec3& at : {Vec3(0.3 * cell, 0.1 * cell, z), Vec3(0.5 * cell, 0.5 * cell, z),
                         Vec3(cell, 0.4 * cell, z), Vec3(cell, cell, z), Vec3(0.0123, -0.0071, z)}) {
    const Rest sys = rest(walls, at, Vec3(0, 0, -9.81));
    EXPECT_NEAR(sys.force.z() / mg, 1.0, 1e-6) << at.transpose();
    const double overlap = -0.02 + kR - sys.x.z();
    if (overlap0 < 0) overlap0 = overlap;
    EXPECT_NEAR(overlap / overlap0, 1.0, 1e-6) << at.transpose();
  }
}

} // namespace
} // namespace pdamp
