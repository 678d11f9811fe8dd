// Each contact law has two forms from one source, one contact (double) and a register's width of contacts
// (lanes::Real). Every lane must give the numbers of the one-contact form bit for bit, whatever the other
// lanes hold: the threaded and the serial step, and the pair and the wall loops, depend on it.
//
// That holds without multiply-add contraction, which may fuse an a b + c in one form and not in the other;
// the step's files are compiled with -ffp-contract=off (engine/CMakeLists.txt), and so is this test, here
// (before the law headers, whose inline functions it compiles).
#pragma GCC optimize("fp-contract=off")
#include "engine/contact/ContactForces.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

namespace pdamp {
namespace {

using lanes::kLanes;
using lanes::Real;

// Same bits (NaN never arises from these inputs).
void expectSame(double a, double b) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << a << " vs " << b;
}

struct Inputs {
  double k[kLanes], damping[kLanes], overlap[kLanes], rate[kLanes], perSpeed[kLanes], cap[kLanes];
  Vec3 vt[kLanes], n[kLanes], xi[kLanes];
};

// Contacts of a 5 mm steel bed: overlaps up to 5 um, rates of either sign up to 1 m/s, dampings that are
// capped in some lanes and not in others, slip speeds from 1e-16 m/s (no slip) to 1 m/s.
Inputs randomInputs(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Inputs in;
  for (int l = 0; l < kLanes; ++l) {
    in.k[l] = 1e9 * (0.5 + u(rng));
    in.damping[l] = 0.3 * u(rng);
    in.overlap[l] = 5e-6 * u(rng);
    in.rate[l] = 2.0 * u(rng) - 1.0;
    in.perSpeed[l] = 0.4 / (1e-3 + u(rng));
    in.cap[l] = 30.0 * u(rng);
    const double slip = std::pow(10.0, -16.0 + 16.0 * u(rng));
    in.n[l] = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
    in.vt[l] = law::tangential(Vec3(slip * (u(rng) - 0.5), slip * (u(rng) - 0.5), slip * u(rng)), in.n[l]);
    in.xi[l] = 1e-7 * law::tangential(Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5), in.n[l]);
  }
  return in;
}

Real lanesOf(const double (&a)[kLanes]) {
  return lanes::gather([&](int l) { return a[l]; });
}
lanes::Vec lanesOf(const Vec3 (&a)[kLanes]) {
  return lanes::gatherVec([&](int l) -> const Vec3& { return a[l]; });
}

template <NormalLaw N> void checkNormalLaw() {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const Inputs in = randomInputs(rng);
    const BasicNormalForce<Real> group =
        normalLaw<N>(lanesOf(in.k), lanesOf(in.damping), lanesOf(in.overlap), lanesOf(in.rate),
                     lanesOf(in.perSpeed), lanesOf(in.cap));
    for (int l = 0; l < kLanes; ++l) {
      const NormalForce one =
          normalLaw<N>(in.k[l], in.damping[l], in.overlap[l], in.rate[l], in.perSpeed[l], in.cap[l]);
      expectSame(group.force[l], one.force);
      expectSame(group.dissipatedPower[l], one.dissipatedPower);
      expectSame(group.elasticForce[l], one.elasticForce);
      EXPECT_EQ(group.capped[l] != 0, one.capped);
      expectSame(group.capDeficit[l], one.capDeficit);
    }
  }
}

TEST(LawForms, GonthierLanesAreTheOneContactLaw) {
  checkNormalLaw<NormalLaw::Gonthier>();
}
TEST(LawForms, LiggghtsHertzLanesAreTheOneContactLaw) {
  checkNormalLaw<NormalLaw::LiggghtsHertz>();
}
TEST(LawForms, LinearLanesAreTheOneContactLaw) {
  checkNormalLaw<NormalLaw::Linear>();
}

TEST(LawForms, SlidingLanesAreTheOneContactLaw) {
  std::mt19937_64 rng(11);
  constexpr double kMu = 0.1, kTau = 1000.0;
  int capped = 0, uncapped = 0, still = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Inputs in = randomInputs(rng);
    double fn[kLanes];
    for (int l = 0; l < kLanes; ++l)
      fn[l] = 0.3 * (in.rate[l] + 0.2); // some lanes unloaded; tau mu F_N about the cap
    const TangentialForce<Real> group = slidingLaw(lanesOf(in.vt), lanesOf(fn), kMu, kTau, lanesOf(in.cap));
    for (int l = 0; l < kLanes; ++l) {
      double power = 0.0;
      CapTally caps;
      const Vec3 one = slidingFriction(in.vt[l], fn[l], kMu, kTau, in.cap[l], power, caps);
      expectSame(group.force.x[l], one.x());
      expectSame(group.force.y[l], one.y());
      expectSame(group.force.z[l], one.z());
      expectSame(group.power[l], power);
      EXPECT_EQ(group.capped[l] != 0, caps.friction == 1);
      expectSame(group.capDeficit[l], caps.frictionDeficit);
      capped += fn[l] > 0.0 && kTau * kMu * fn[l] > in.cap[l];
      uncapped += fn[l] > 0.0 && kTau * kMu * fn[l] <= in.cap[l];
      still += in.vt[l].squaredNorm() < 1e-28;
    }
  }
  EXPECT_GT(capped, 100); // both sides of the friction cap and of the no-slip test were met
  EXPECT_GT(uncapped, 100);
  EXPECT_GT(still, 100);
}

TEST(LawForms, HistoryLanesAreTheOneContactLaw) {
  std::mt19937_64 rng(13);
  constexpr double kMu = 0.1, kDt = 1e-6;
  int slid = 0, stuck = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Inputs in = randomInputs(rng);
    double fn[kLanes], kt[kLanes], gammat[kLanes];
    for (int l = 0; l < kLanes; ++l) {
      fn[l] = 10.0 * in.rate[l]; // tensile in some lanes: |F_N| still carries friction
      kt[l] = 1e6 * in.k[l] * 1e-9;
      gammat[l] = in.damping[l];
    }
    lanes::Vec xi = lanesOf(in.xi);
    const TangentialForce<Real> group =
        historyLaw(xi, lanesOf(in.n), lanesOf(in.vt), lanesOf(fn), kMu, lanesOf(kt), lanesOf(gammat), kDt);
    for (int l = 0; l < kLanes; ++l) {
      SpringState s{in.xi[l]};
      double power = 0.0;
      const Vec3 one = historyFriction(s, in.n[l], in.vt[l], fn[l], kMu, kt[l], gammat[l], kDt, power);
      expectSame(group.force.x[l], one.x());
      expectSame(group.force.y[l], one.y());
      expectSame(group.force.z[l], one.z());
      expectSame(group.power[l], power);
      expectSame(xi.x[l], s.xi.x());
      expectSame(xi.y[l], s.xi.y());
      expectSame(xi.z[l], s.xi.z());
      const bool slides = kt[l] * s.xi.norm() >= kMu * std::abs(fn[l]) * (1 - 1e-12);
      slid += slides;
      stuck += !slides;
    }
  }
  EXPECT_GT(slid, 100); // both branches of the Coulomb test were met
  EXPECT_GT(stuck, 100);
}

} // namespace
} // namespace pdamp
