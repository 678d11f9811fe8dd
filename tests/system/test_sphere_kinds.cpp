// A bed of one kind of sphere takes its pair and wall constants from one record (the lanes splat them); a
// bed of several kinds gathers them contact by contact. Two materials with identical properties make two
// kinds with bit-identical constants: a shaken bed whose odd spheres carry the second material must then
// run bit-identically to the same bed of one material, for every normal law and friction law, or one of
// the two paths reads the wrong kind's constants. And a lane group that holds contacts of different kinds
// must give each its own constants: simultaneous impacts of big and small spheres rebound with the linear
// law's exact restitution.
#include "geometry/LatticeFill.h"
#include "tests/system/SceneHelpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace pdamp {
namespace {

constexpr double kR = 0.005;
constexpr int kCount = 58; // the baseline bed: 58 spheres in the 4 cm cube
constexpr long kSteps = 3000;

bool sameBits(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

struct Outcome {
  std::vector<Vec3> x, v, w;
  EnergyTotals totals;
  long evaluations = 0;
};

Outcome run(NormalLaw law, FrictionModel friction, bool twoKinds) {
  const LatticeFillResult fill = latticeFill(Vec3::Constant(0.02), kR, kCount, Vec3(0, 0, -1), 1);
  ParticleSet p;
  for (std::size_t i = 0; i < fill.sites.size(); ++i) {
    const double a = 2.399963 * static_cast<double>(i); // golden-angle spiral of launch directions
    const double z = 1.0 - 2.0 * std::fmod(0.618034 * static_cast<double>(i), 1.0);
    const double s = std::sqrt(1.0 - z * z);
    const int material = twoKinds ? static_cast<int>(i % 2) : 0;
    p.add(kR, 7800.0, material, fill.sites[i], 0.5 * Vec3(s * std::cos(a), s * std::sin(a), z));
  }
  const Material steel = *builtinMaterial("S235");
  PairTable table({steel, steel}, *builtinMaterial("AL6060"), std::make_shared<ConstantRestitution>(0.8));
  DemSettings s;
  s.normalLaw = law;
  s.linearReferenceSpeed = 1.0;
  s.friction = friction;
  s.mu = 0.1;
  s.dt = 1.5e-6;
  s.integrator = law == NormalLaw::LiggghtsHertz ? IntegratorChoice::VelocityVerlet : IntegratorChoice::Gear5;
  const double omega = 2.0 * std::numbers::pi * 100.0;
  const SineMotion motion(Vec3(1, 0, 0), 10.0 * 9.81 / (omega * omega), omega);
  DemSystem sys(std::move(p), std::move(table), BoxWalls{Vec3::Constant(0.02)}, motion, s);
  sys.run(kSteps);
  Outcome o;
  o.x = sys.particles().x;
  o.v = sys.particles().v;
  o.w = sys.particles().w;
  o.totals = sys.energyTotals();
  o.evaluations = sys.contactEvaluations();
  return o;
}

void expectSameRun(NormalLaw law, FrictionModel friction) {
  const Outcome one = run(law, friction, false), two = run(law, friction, true);
  // The scene has contacts of both kinds: spheres among themselves and on the walls.
  EXPECT_GT(one.evaluations, 20 * kSteps);
  EXPECT_EQ(one.evaluations, two.evaluations);
  ASSERT_EQ(one.x.size(), two.x.size());
  int differing = 0;
  for (std::size_t i = 0; i < one.x.size(); ++i)
    differing +=
        !(sameBits(one.x[i], two.x[i]) && sameBits(one.v[i], two.v[i]) && sameBits(one.w[i], two.w[i]));
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(one.totals.containerWork, two.totals.containerWork);
  EXPECT_EQ(one.totals.normalDissipation, two.totals.normalDissipation);
  EXPECT_EQ(one.totals.frictionWork, two.totals.frictionWork);
}

TEST(SphereKinds, OneKindAndTwoIdenticalKindsRunTheSameGonthierSliding) {
  expectSameRun(NormalLaw::Gonthier, FrictionModel::Sliding);
}
TEST(SphereKinds, OneKindAndTwoIdenticalKindsRunTheSameGonthierSticking) {
  expectSameRun(NormalLaw::Gonthier, FrictionModel::Sticking);
}
TEST(SphereKinds, OneKindAndTwoIdenticalKindsRunTheSameLiggghtsHistory) {
  expectSameRun(NormalLaw::LiggghtsHertz, FrictionModel::History);
}
TEST(SphereKinds, OneKindAndTwoIdenticalKindsRunTheSameLinearFrictionless) {
  expectSameRun(NormalLaw::Linear, FrictionModel::None);
}

// Four impacts that start in the same step: two spheres of 5 mm and two of 3 mm meet head on (two pairs of
// different kinds, one lane group), one of each size falls onto the floor (two wall contacts of different
// kinds, one group). The linear spring-dashpot with its damping matched to e rebounds with e exactly for any
// stiffness and mass, so only each contact's own m*, k and damping give 0.8; a contact given the other
// kind's constants (rSum, k, damping for m* 4.6 times off) does not.
TEST(SphereKinds, ALaneGroupOfTwoKindsGivesEachContactItsOwnConstants) {
  constexpr double kBig = 0.005, kSmall = 0.003, kGap = 1e-4, kSpeed = 0.5;
  ParticleSet p;
  for (double r : {kBig, kSmall}) { // head on along x, closing at 2 kSpeed, touching after kGap / (2 kSpeed)
    const double y = r == kBig ? -0.05 : 0.05;
    p.add(r, 7800.0, 0, Vec3(-(r + 0.5 * kGap), y, 0), Vec3(kSpeed, 0, 0));
    p.add(r, 7800.0, 0, Vec3(r + 0.5 * kGap, y, 0), Vec3(-kSpeed, 0, 0));
  }
  for (double r : {kBig, kSmall}) // onto the floor z = -0.1 at 2 kSpeed, touching after the same time
    p.add(r, 7800.0, 0, Vec3(r == kBig ? -0.05 : 0.05, 0, -0.1 + r + kGap), Vec3(0, 0, -2.0 * kSpeed));
  DemSettings s;
  s.normalLaw = NormalLaw::Linear;
  s.linearReferenceSpeed = 1.0;
  s.friction = FrictionModel::None;
  s.gravity = Vec3::Zero();
  s.dt = 1e-9;
  DemSystem sys(std::move(p), test::steelOnAluminium(0.8), BoxWalls{Vec3::Constant(0.1)}, SineMotion(), s);
  sys.run(300000); // 3e-4 s: 1e-4 s to touch, then each contact (at most 3e-5 s) is over
  const ParticleSet& q = sys.particles();
  const double e = 0.8;
  // The dashpot's force jumps at first touch and at release, and Gear5 meets a jump with an error first order
  // in dt: the rebounds were 1e-5 to 9e-5 off e at dt = 1e-8, 3e-6 to 9e-6 at this dt = 1e-9. 1e-4 leaves a
  // margin of ten; a contact with the other kind's constants (zeta off by sqrt(4.6)) rebounds near 0.62,
  // 1800 times the tolerance away.
  EXPECT_NEAR((q.v[1].x() - q.v[0].x()) / (2.0 * kSpeed), e, 1e-4) << "5 mm pair";
  EXPECT_NEAR((q.v[3].x() - q.v[2].x()) / (2.0 * kSpeed), e, 1e-4) << "3 mm pair";
  EXPECT_NEAR(q.v[4].z() / (2.0 * kSpeed), e, 1e-4) << "5 mm on the floor";
  EXPECT_NEAR(q.v[5].z() / (2.0 * kSpeed), e, 1e-4) << "3 mm on the floor";
}

} // namespace
} // namespace pdamp
