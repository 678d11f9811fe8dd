// The threaded step loop against the serial one: a shaken bed of 3000 spheres, hit hard enough that the
// neighbour list is rebuilt during the run, must give bit-identical states, forces, energy ledger and
// container force on 1 (the serial loop), 2 and 3 threads, for every normal law, friction law and wall kind.
// The same scene checks DemSystem::run, whose steps fuse the corrector with the next predictor, against
// single steps.
#include "core/Errors.h"
#include "geometry/LatticeFill.h"
#include "geometry/ProceduralMeshes.h"
#include "tests/system/SceneHelpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

namespace pdamp {
namespace {

constexpr double kR = 0.005;
constexpr int kCount = 3000;
constexpr long kSteps = 400;

// Exact comparison, bit by bit (-0 and +0 differ; NaN equals itself): what "identical" means here.
bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameBits(const Vec3& a, const Vec3& b) {
  return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y()) && sameBits(a.z(), b.z());
}

enum class WallKind { Box, Cylinder, Mesh };

struct Outcome {
  std::vector<Vec3> x, v, w, force, torque;
  Vec3 bed;
  EnergyTotals totals;
  long evaluations = 0, rebuilds = 0;
  int threads = 0;
};

// The baseline's fill ratio in a cube of edge 0.04 m (3000 / 58)^(1/3) = 0.149 m, ordered layers, every
// sphere launched at up to 0.5 m/s in a seeded direction so that contacts form and break and the skin is
// crossed; the container shakes at 100 Hz, Gamma 10.
// `stepwise`: step() kSteps times instead of run(kSteps), whose steps fuse the corrector with the next
// predictor (Integrator::correctAndPredict); the container force of every step is kept in `bedForces`.
Outcome run(NormalLaw law, FrictionModel friction, WallKind kind, int threads, bool stepwise = false,
            IntegratorChoice integrator = IntegratorChoice::Gear5, std::vector<Vec3>* bedForces = nullptr) {
  const double edge = 0.04 * std::cbrt(kCount / 58.0);
  const LatticeFillResult fill = latticeFill(Vec3::Constant(0.5 * edge), kR, kCount, Vec3(0, 0, -1), 1);
  ParticleSet p;
  for (std::size_t i = 0; i < fill.sites.size(); ++i) {
    const double a = 2.399963 * static_cast<double>(i); // golden-angle spiral of directions
    const double z = 1.0 - 2.0 * std::fmod(0.618034 * static_cast<double>(i), 1.0);
    const double s = std::sqrt(1.0 - z * z);
    p.add(kR, 7800.0, 0, fill.sites[i], 0.5 * Vec3(s * std::cos(a), s * std::sin(a), z));
  }
  ContainerWalls walls = BoxWalls{Vec3::Constant(0.5 * edge)};
  if (kind == WallKind::Cylinder) {
    CylinderWalls c;
    c.radius = 0.5 * edge * std::sqrt(2.0); // the cube's sites all fit in its circumscribed cylinder
    c.lo = -0.5 * edge;
    c.hi = 0.5 * edge;
    walls = ContainerWalls::cylinder(c);
  } else if (kind == WallKind::Mesh) {
    walls = ContainerWalls::mesh(std::make_shared<const TriangleMesh>(makeBox(Vec3::Constant(edge))));
  }
  DemSettings s;
  s.normalLaw = law;
  s.linearReferenceSpeed = 1.0; // the linear law's contact time is Hertz's at 1 m/s
  s.friction = friction;
  s.mu = 0.1;
  s.dt = 1.5e-6;
  s.threads = threads;
  s.parallelMinParticles = 1000;
  s.integrator = integrator;
  const double omega = 2.0 * std::numbers::pi * 100.0;
  const SineMotion motion(Vec3(1, 0, 0), 10.0 * 9.81 / (omega * omega), omega);
  DemSystem sys(std::move(p), test::steelOnAluminium(0.8), walls, motion, s);
  auto keep = [&](const DemSystem& d) {
    if (bedForces) bedForces->push_back(d.bedForce());
  };
  if (stepwise) {
    for (long k = 0; k < kSteps; ++k) {
      sys.step();
      keep(sys);
    }
  } else {
    sys.run(kSteps, keep);
  }
  Outcome o;
  const ParticleSet& q = sys.particles();
  o.x = q.x;
  o.v = q.v;
  o.w = q.w;
  o.force = q.force;
  o.torque = q.torque;
  o.bed = sys.bedForce();
  o.totals = sys.energyTotals();
  o.evaluations = sys.contactEvaluations();
  o.rebuilds = sys.broadphaseRebuilds();
  o.threads = sys.threads();
  return o;
}

void expectIdentical(const Outcome& a, const Outcome& b) {
  ASSERT_EQ(a.x.size(), b.x.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i)
    differing += !(sameBits(a.x[i], b.x[i]) && sameBits(a.v[i], b.v[i]) && sameBits(a.w[i], b.w[i]) &&
                   sameBits(a.force[i], b.force[i]) && sameBits(a.torque[i], b.torque[i]));
  EXPECT_EQ(differing, 0u) << "particles whose state differs in some bit";
  EXPECT_TRUE(sameBits(a.bed, b.bed));
  EXPECT_TRUE(sameBits(a.totals.containerWork, b.totals.containerWork));
  EXPECT_TRUE(sameBits(a.totals.normalDissipation, b.totals.normalDissipation));
  EXPECT_TRUE(sameBits(a.totals.frictionWork, b.totals.frictionWork));
  EXPECT_EQ(a.evaluations, b.evaluations);
}

void checkLaw(FrictionModel friction, WallKind kind, NormalLaw law = NormalLaw::Gonthier) {
  const Outcome serial = run(law, friction, kind, 1);
  EXPECT_EQ(serial.threads, 1);
  // The scene must exercise what the threads share: many contacts, released and re-formed, and rebuilds of
  // the pair list (with its per-particle index) during the run.
  EXPECT_GT(serial.evaluations, kCount * kSteps / 2); // more than half a contact per particle and step
  EXPECT_GE(serial.rebuilds, 2);                      // the first, and at least one during the run
  EXPECT_GT(serial.totals.normalDissipation, 0.0);
  for (int threads : {2, 3}) {
    const Outcome parallel = run(law, friction, kind, threads);
    EXPECT_EQ(parallel.threads, threads);
    expectIdentical(serial, parallel);
  }
}

TEST(ThreadedStep, SlidingFrictionBoxIsBitIdentical) {
  checkLaw(FrictionModel::Sliding, WallKind::Box);
}

TEST(ThreadedStep, StickingFrictionBoxIsBitIdentical) {
  checkLaw(FrictionModel::Sticking, WallKind::Box);
}

TEST(ThreadedStep, FrictionlessBoxIsBitIdentical) {
  checkLaw(FrictionModel::None, WallKind::Box);
}

TEST(ThreadedStep, LiggghtsHertzHistoryBoxIsBitIdentical) {
  checkLaw(FrictionModel::History, WallKind::Box, NormalLaw::LiggghtsHertz);
}

TEST(ThreadedStep, LiggghtsHertzHistoryMeshIsBitIdentical) {
  checkLaw(FrictionModel::History, WallKind::Mesh, NormalLaw::LiggghtsHertz);
}

TEST(ThreadedStep, LinearStickingCylinderIsBitIdentical) {
  checkLaw(FrictionModel::Sticking, WallKind::Cylinder, NormalLaw::Linear);
}

TEST(ThreadedStep, CylinderIsBitIdentical) {
  checkLaw(FrictionModel::Sliding, WallKind::Cylinder);
}

TEST(ThreadedStep, MeshWallsAreBitIdentical) {
  checkLaw(FrictionModel::Sliding, WallKind::Mesh);
}

// run() predicts the next step in the pass that corrects this one; it must move the bed exactly as
// step() after step() does, on one thread and on two, for Gear5 and for velocity Verlet (which fuses by
// calling its two passes), and show the same container force after every step.
void checkFusedRun(FrictionModel friction, NormalLaw law, IntegratorChoice integrator) {
  for (int threads : {1, 2}) {
    std::vector<Vec3> fused, stepped;
    const Outcome a = run(law, friction, WallKind::Box, threads, false, integrator, &fused);
    const Outcome b = run(law, friction, WallKind::Box, threads, true, integrator, &stepped);
    EXPECT_GT(a.evaluations, kCount * kSteps / 2);
    expectIdentical(a, b);
    ASSERT_EQ(fused.size(), static_cast<std::size_t>(kSteps));
    ASSERT_EQ(stepped.size(), fused.size());
    std::size_t differing = 0;
    for (std::size_t k = 0; k < fused.size(); ++k) differing += !sameBits(fused[k], stepped[k]);
    EXPECT_EQ(differing, 0u) << "steps whose container force differs, " << threads << " threads";
  }
}

TEST(FusedRun, Gear5SlidingMatchesSteps) {
  checkFusedRun(FrictionModel::Sliding, NormalLaw::Gonthier, IntegratorChoice::Gear5);
}

TEST(FusedRun, Gear5LiggghtsHistoryMatchesSteps) {
  checkFusedRun(FrictionModel::History, NormalLaw::LiggghtsHertz, IntegratorChoice::Gear5);
}

TEST(FusedRun, VelocityVerletMatchesSteps) {
  checkFusedRun(FrictionModel::Sliding, NormalLaw::Gonthier, IntegratorChoice::VelocityVerlet);
}

// A run that fails must fail the same way on every thread count: the same error at the same step. The bed
// is 9000 spheres, so every threaded pass (pairs, particles, displacement and finiteness checks) runs in
// several chunks; only the spheres from 8000 on move, towards each other at 4 m/s, and with dt = 6e-5 s
// (40 times the contact time's twentieth) their pairs overlap past the limit within a few steps: the
// failure comes from a late chunk, where the threads' order of finishing differs from the serial order.
std::string failure(int threads, long& steps) {
  constexpr int kBig = 9000;
  const double edge = 0.04 * std::cbrt(kBig / 58.0);
  const LatticeFillResult fill = latticeFill(Vec3::Constant(0.5 * edge), kR, kBig, Vec3(0, 0, -1), 1);
  ParticleSet p;
  for (std::size_t i = 0; i < fill.sites.size(); ++i)
    p.add(kR, 7800.0, 0, fill.sites[i], Vec3(0, 0, i < 8000 ? 0.0 : (i % 2 == 0 ? -2.0 : 2.0)));
  DemSettings s;
  s.friction = FrictionModel::Sliding;
  s.mu = 0.1;
  s.dt = 6e-5;
  s.threads = threads;
  s.parallelMinParticles = 1000;
  DemSystem sys(std::move(p), test::steelOnAluminium(0.8), BoxWalls{Vec3::Constant(0.5 * edge)}, SineMotion(),
                s);
  steps = 0;
  try {
    for (; steps < 200; ++steps) sys.step();
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

TEST(ThreadedStep, FailuresAreTheSerialOnes) {
  long serialSteps = 0, threadedSteps = 0;
  const std::string serial = failure(1, serialSteps);
  ASSERT_FALSE(serial.empty()) << "dt = 6e-5 s must make this bed fail";
  EXPECT_NE(serial.find("time step"), std::string::npos) << serial;
  EXPECT_NE(serial.find("particles 8"), std::string::npos) << serial; // a pair of the moving spheres
  const std::string threaded = failure(2, threadedSteps);
  EXPECT_EQ(threaded, serial);
  EXPECT_EQ(threadedSteps, serialSteps);
}

// Below the size threshold the threads would cost more than they save: the serial loop runs.
TEST(ThreadedStep, SmallBedsStaySerial) {
  ParticleSet p;
  p.add(kR, 7800.0, 0, Vec3::Zero(), Vec3::Zero());
  DemSettings s;
  s.threads = 2; // parallelMinParticles keeps its default
  DemSystem sys(std::move(p), test::steelOnAluminium(0.8), BoxWalls{Vec3::Constant(0.02)}, SineMotion(), s);
  EXPECT_EQ(sys.threads(), 1);
}

} // namespace
} // namespace pdamp
