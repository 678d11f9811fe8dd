// Motion-mode classifier (paper Sect. 2.1, Fig. 1) on constructed beds: the paper's 550 spheres of r = 2.5 mm
// in the 4 cm cube, placed by the engine's lattice fill, with velocities built for each mode from a seeded
// generator; plus a four-sphere bed whose metrics are computed by hand.
#include "analysis/MotionModes.h"
#include "core/Errors.h"
#include "core/SplitMix.h"
#include "geometry/LatticeFill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

namespace pdamp {
namespace {

constexpr double kRadius = 0.0025;
constexpr double kV = 0.25; // speed amplitude [m/s]; the criteria only see ratios to it
const Vec3 kHalf(0.02, 0.02, 0.02);
const Vec3 kX(1, 0, 0);
const Vec3 kDown(0, 0, -1);

// Standard normal from the platform-independent generator (Box-Muller).
double gauss(SplitMix& rng) {
  const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}
Vec3 gaussVec(SplitMix& rng, double sigma) {
  return sigma * Vec3(gauss(rng), gauss(rng), gauss(rng));
}

ModeBed makeBed(std::size_t n, const Vec3& gravityDir = kDown) {
  ModeBed bed;
  bed.halfExtents = kHalf;
  bed.radius.assign(n, kRadius);
  bed.excitationDirection = kX;
  bed.gravityDirection = gravityDir;
  return bed;
}

// The relative velocity of particle i at a crossing with sign s (+1 at +V, -1 at -V), given its centre.
using VelocityRule = std::function<Vec3(const Vec3& x, double s, SplitMix& rng)>;

// `count` snapshots alternating +V, -V; positions from `sites` (or `sitesMinus` at -V crossings if given).
std::vector<ModeSnapshot> makeSnapshots(const std::vector<Vec3>& sites, const VelocityRule& rule,
                                        int count = 20, const std::vector<Vec3>* sitesMinus = nullptr,
                                        std::uint64_t seed = 42) {
  SplitMix rng(seed);
  std::vector<ModeSnapshot> out;
  for (int k = 0; k < count; ++k) {
    ModeSnapshot s;
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    s.time = 0.5 * k * 0.01;
    s.crossing = sign > 0 ? Crossing::PlusV : Crossing::MinusV;
    s.containerVelocity = sign * kV * kX;
    s.position = (sign < 0 && sitesMinus) ? *sitesMinus : sites;
    for (const Vec3& x : s.position) {
      const Vec3 u = rule(x, sign, rng);
      s.relativeVelocity.push_back(u);
      s.absoluteVelocity.push_back(u + s.containerVelocity);
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The paper's bed: 550 spheres of 2.5 mm in the 4 cm cube, stacked against gravity (-z) in the engine's
// body-centred square layers (one every r sqrt 2; 10 layers, the top one partial).
const std::vector<Vec3>& paperBed() {
  static const std::vector<Vec3> sites = latticeFill(kHalf, kRadius, 550, kDown, 1).sites;
  return sites;
}
double heightAboveFloor(const Vec3& x) {
  return x.z() + kHalf.z() - kRadius;
} // 0 for the bottom layer

std::string describe(const MotionModeResult& r) {
  std::string s = toString(r.mode) + " | " + r.reason + " | layers:";
  for (const auto& L : r.layers)
    s += " [h " + std::to_string(L.height) + " R " + std::to_string(L.relSpeed) + " S " +
         std::to_string(L.spread) + "]";
  return s;
}

TEST(MotionModes, NamesAreTheDocumentedStrings) {
  EXPECT_EQ(toString(MotionMode::SolidLike), "solid-like");
  EXPECT_EQ(toString(MotionMode::LocalFluidization), "local-fluidization");
  EXPECT_EQ(toString(MotionMode::GlobalFluidization), "global-fluidization");
  EXPECT_EQ(toString(MotionMode::BouncingBed), "bouncing-bed");
  EXPECT_EQ(toString(MotionMode::Decoupled), "decoupled");
  EXPECT_EQ(toString(MotionMode::Transition), "transition");
}

TEST(MotionModes, BedFrozenToTheContainerIsSolidLike) {
  const auto& sites = paperBed();
  ASSERT_EQ(sites.size(), 550u);
  // Contact-vibration jitter of 0.5 % of V, nothing else.
  const auto snaps =
      makeSnapshots(sites, [](const Vec3&, double, SplitMix& rng) { return gaussVec(rng, 0.005 * kV); });
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::SolidLike) << describe(r);
  EXPECT_EQ(r.nearest, MotionMode::SolidLike);
  EXPECT_EQ(r.metric("distance.solid-like"), 0.0);
  EXPECT_NEAR(r.metric("absSpeed"), 1.0, 0.01);
  // RMS of a 3-d Gaussian with sigma 0.005 V per component: sqrt(3) * 0.005 = 0.00866.
  EXPECT_NEAR(r.metric("relSpeed"), std::sqrt(3.0) * 0.005, 3e-4);
  EXPECT_EQ(r.metric("movingLayers"), 0.0);
  // 10 lattice layers 0.707 D apart in slabs of one diameter: 7 slabs (heights 0, 0.71+1.41, 2.12, 2.83,
  // 3.54+4.24, 4.95, 5.66+6.36 diameters).
  EXPECT_EQ(r.metric("layers"), 7.0);
  EXPECT_EQ(r.metric("particles"), 550.0);
  EXPECT_EQ(r.metric("crossingsPlusV"), 10.0);
  EXPECT_EQ(r.metric("crossingsMinusV"), 10.0);
  EXPECT_NE(r.reason.find("solid-like"), std::string::npos);
}

TEST(MotionModes, OneRattlingTopLayerIsStillSolidLike) {
  // The paper counts a bed as solid-like "as long as only one particle layer is showing some relative
  // motion": the top slab (the two upper lattice layers) rattles at 0.3 V, the rest is frozen.
  const auto& sites = paperBed();
  const double topSlab = 5.5 * 2 * kRadius;
  const auto snaps = makeSnapshots(sites, [&](const Vec3& x, double, SplitMix& rng) {
    return gaussVec(rng, (heightAboveFloor(x) > topSlab ? 0.3 : 0.005) * kV);
  });
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::SolidLike) << describe(r);
  EXPECT_EQ(r.metric("movingLayers"), 1.0);
  EXPECT_GT(r.layers.back().spread, 0.4);
}

TEST(MotionModes, IrregularTopLayersOverAStillBottomIsLocalFluidization) {
  // The upper four lattice layers (three slabs) move irregularly at 0.25-0.4 V per component, the bottom
  // six stay with the container.
  const auto& sites = paperBed();
  const auto snaps = makeSnapshots(sites, [](const Vec3& x, double s, SplitMix& rng) {
    const double layer = heightAboveFloor(x) / (kRadius * std::numbers::sqrt2); // 0 .. 9
    if (layer < 5.5) return gaussVec(rng, 0.005 * kV);
    // A slight lag of the fluidized top behind the container, as seen in DEM runs.
    return Vec3(gaussVec(rng, (0.25 + 0.05 * (layer - 6.0)) * kV) - 0.1 * s * kV * kX);
  });
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::LocalFluidization) << describe(r);
  EXPECT_LT(r.metric("bottomRelSpeed"), 0.1);
  EXPECT_GE(r.metric("topSpread"), 0.2);
  EXPECT_EQ(r.metric("irregularLayers"), 3.0); // slabs {5, 6}, {7}, {8, 9} of the lattice layers
  // Only the top four layers lag, so the bed's counter-motion is 0.1 times their mass share.
  double top = 0;
  for (const Vec3& x : sites) top += heightAboveFloor(x) / (kRadius * std::numbers::sqrt2) > 5.5 ? 1 : 0;
  EXPECT_EQ(top, 211.0); // 64 + 49 + 64 + 34
  EXPECT_NEAR(r.metric("counterMotion"), 0.1 * top / 550.0, 0.005);
}

TEST(MotionModes, EveryLayerIrregularIsGlobalFluidization) {
  const auto& sites = paperBed();
  const auto snaps = makeSnapshots(sites, [](const Vec3& x, double s, SplitMix& rng) {
    const double layer = heightAboveFloor(x) / (kRadius * std::numbers::sqrt2);
    return Vec3(gaussVec(rng, (0.2 + 0.03 * layer) * kV) - 0.2 * s * kV * kX);
  });
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::GlobalFluidization) << describe(r);
  EXPECT_EQ(r.metric("irregularLayers"), r.metric("layers"));
  EXPECT_GE(r.metric("minLayerSpread"), 0.2);
  // The common lag of 0.2 V against the container's motion shows as a drift of -0.2 and counter-motion 0.2.
  EXPECT_NEAR(r.metric("drift"), -0.2, 0.02);
  EXPECT_NEAR(r.metric("counterMotion"), 0.2, 0.02);
}

// 500 spheres stacked along x against the -x wall (lattice fill with "gravity" along -x): nine layers
// perpendicular to the excitation, a free gap at +x.
const std::vector<Vec3>& bedOnMinusXWall() {
  static const std::vector<Vec3> sites = latticeFill(kHalf, kRadius, 500, Vec3(-1, 0, 0), 3).sites;
  return sites;
}
std::vector<Vec3> mirroredX(const std::vector<Vec3>& sites) {
  std::vector<Vec3> out = sites;
  for (Vec3& x : out) x.x() = -x.x();
  return out;
}
// Gap of the nine-layer bed: top layer centre at -20 + 2.5 + 8 r sqrt 2 mm, so 17.5 - 8 r sqrt 2 mm = 6.716
// mm.
const double kNineLayerGap = 0.02 - kRadius - (-0.02 + kRadius + 8.0 * kRadius * std::numbers::sqrt2);

TEST(MotionModes, PackedBedShuttlingBetweenTheWallsIsBouncingBed) {
  // Bannerman's optimum (paper Fig. 8): the packed bed meets the wall at x = 0. Just before the impact it
  // flies at -V past the wall that moves at +V: relative velocity -1.8 V along s d, small jitter; at +V
  // crossings it sits at the -x wall, at -V crossings at the +x wall.
  const auto& sites = bedOnMinusXWall();
  const auto minus = mirroredX(sites);
  const auto snaps = makeSnapshots(
      sites,
      [](const Vec3&, double s, SplitMix& rng) {
        return Vec3(-1.8 * s * kV * kX + gaussVec(rng, 0.03 * kV));
      },
      20, &minus);
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::BouncingBed) << describe(r);
  EXPECT_NEAR(r.metric("clearance"), kNineLayerGap, 1e-12);
  EXPECT_NEAR(r.metric("clearanceRatio"), kNineLayerGap / 0.04, 1e-12);
  EXPECT_NEAR(r.metric("shuttle"), -1.0, 1e-12);
  EXPECT_NEAR(r.metric("drift"), -1.8, 0.01);
  EXPECT_GT(r.metric("coherence"), 0.99);
  EXPECT_NEAR(r.metric("absSpeed"), 0.8, 0.01);
}

TEST(MotionModes, BedCaughtMidImpactIsBouncingBed) {
  // At the optimum the impact happens at x = 0, so the snapshot catches it: the three layers next to the wall
  // (177 of 500 spheres, phi = 0.354) have adopted the wall's velocity, the other six still fly at -1.8 V s
  // d. Every slab along the height then has a large spread (1.8 sqrt(phi (1 - phi)) = 0.86 V) and only the
  // share 1 - phi of the relative kinetic energy is common motion, yet the bed is one packed body shuttling
  // between the walls: the shuttle, not the velocity coherence, must carry the verdict.
  const auto& sites = bedOnMinusXWall();
  const auto minus = mirroredX(sites);
  const double pitch = kRadius * std::numbers::sqrt2;
  const auto snaps = makeSnapshots(
      sites,
      [&](const Vec3& x, double s, SplitMix& rng) {
        const double fromWall =
            (s > 0 ? x.x() + 0.0175 : 0.0175 - x.x()) / pitch; // layer index from the wall
        const double u = fromWall < 2.5 ? 0.0 : -1.8 * s;
        return Vec3(u * kV * kX + gaussVec(rng, 0.01 * kV));
      },
      20, &minus);
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::BouncingBed) << describe(r);
  EXPECT_NEAR(r.metric("coherence"), 323.0 / 500.0, 0.005);
  EXPECT_NEAR(r.metric("spread"), 1.8 * std::sqrt(0.354 * 0.646), 0.01);
  EXPECT_GT(r.metric("minLayerSpread"), 0.2); // every slab is "irregular": only the shuttle and the
  EXPECT_GT(r.metric("distance.global-fluidization"), 0.0); // coherence tell this from global fluidization
}

TEST(MotionModes, BedRidingOnAlternateWallsIsBouncingBedToo) {
  // Stroke above the optimum (paper Eq. 20, Omega t_i < pi): the bed has already hit the far wall and rides
  // with it when the container passes x = 0, so it shows no relative velocity - only the wall it sits at
  // alternates. The shuttle carries the verdict.
  const auto& sites = bedOnMinusXWall();
  const auto minus = mirroredX(sites);
  const auto snaps = makeSnapshots(
      sites, [](const Vec3&, double, SplitMix& rng) { return gaussVec(rng, 0.01 * kV); }, 20, &minus);
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::BouncingBed) << describe(r);
  EXPECT_NEAR(r.metric("shuttle"), -1.0, 1e-12);
  EXPECT_LT(r.metric("relSpeed"), 0.05);
  EXPECT_GT(r.metric("distance.solid-like"), 0.0); // the shuttle keeps the regions apart
  // The centre of mass lies at the mean site at +V crossings and at its mirror image at -V crossings.
  double meanX = 0.0;
  for (const Vec3& x : sites) meanX += x.x() / static_cast<double>(sites.size());
  EXPECT_NEAR(r.metric("swing"), -meanX, 1e-12);
  EXPECT_GT(r.metric("swing"), 0.4 * kNineLayerGap);
  // The same bed always at the -x wall does not shuttle: solid-like.
  const auto still =
      makeSnapshots(sites, [](const Vec3&, double, SplitMix& rng) { return gaussVec(rng, 0.01 * kV); });
  const auto s = classifyMotionMode(still, makeBed(sites.size()), kV);
  EXPECT_EQ(s.mode, MotionMode::SolidLike) << describe(s);
  EXPECT_NEAR(s.metric("shuttle"), 0.0, 1e-12);
  EXPECT_NEAR(s.metric("swing"), 0.0, 1e-12);
}

TEST(MotionModes, DeformedBedRidingOnAlternateWallsIsBouncingBedByItsSwing) {
  // A nearly full box (paper Fig. 7): the bed rides on the trailing wall at each crossing, but it deforms,
  // and one sphere of its far layer still touches the other wall, so the crossings show no clearance and
  // no shuttle. Its centre of mass still swings across the free travel h, which tells the bouncing bed.
  auto plus = bedOnMinusXWall();
  std::size_t far = 0;
  for (std::size_t i = 0; i < plus.size(); ++i)
    if (plus[i].x() > plus[far].x()) far = i;
  plus[far].x() = 0.02 - kRadius; // touching the +x wall
  const auto minus = mirroredX(plus);
  const auto snaps = makeSnapshots(
      plus, [](const Vec3&, double, SplitMix& rng) { return gaussVec(rng, 0.01 * kV); }, 20, &minus);
  double meanX = 0.0;
  for (const Vec3& x : plus) meanX += x.x() / static_cast<double>(plus.size());
  ModeBed bed = makeBed(plus.size());
  const auto unknown = classifyMotionMode(snaps, bed, kV); // without h only the clearance could tell
  EXPECT_NEAR(unknown.metric("clearance"), 0.0, 1e-12);
  EXPECT_NEAR(unknown.metric("shuttle"), 0.0, 1e-12);
  EXPECT_NE(unknown.mode, MotionMode::BouncingBed) << describe(unknown);
  bed.freeTravel = kNineLayerGap;
  const auto r = classifyMotionMode(snaps, bed, kV);
  EXPECT_EQ(r.mode, MotionMode::BouncingBed) << describe(r);
  EXPECT_NEAR(r.metric("swing"), -meanX, 1e-12);
  EXPECT_NEAR(r.metric("swingRatio"), std::min(1.0, -2.0 * meanX / kNineLayerGap), 1e-12);
  EXPECT_GT(r.metric("swingRatio"), 0.9);
  // A fluid sloshing as much, its layers' spread 0.5 V, is not a body: not a bouncing bed.
  const auto sloshing = makeSnapshots(
      plus, [](const Vec3&, double, SplitMix& rng) { return gaussVec(rng, 0.5 / std::sqrt(3.0) * kV); }, 20,
      &minus);
  const auto f = classifyMotionMode(sloshing, bed, kV);
  EXPECT_GT(f.metric("maxLayerSpread"), 0.4);
  EXPECT_NE(f.mode, MotionMode::BouncingBed) << describe(f);
}

TEST(MotionModes, BouncingBedInZeroGravity) {
  const auto& sites = bedOnMinusXWall();
  const auto minus = mirroredX(sites);
  const auto snaps = makeSnapshots(
      sites,
      [](const Vec3&, double s, SplitMix& rng) {
        return Vec3(-1.8 * s * kV * kX + gaussVec(rng, 0.03 * kV));
      },
      20, &minus);
  const auto r = classifyMotionMode(snaps, makeBed(sites.size(), Vec3::Zero()), kV);
  EXPECT_EQ(r.mode, MotionMode::BouncingBed) << describe(r);
  // Zero gravity: the height runs along s d, away from the wall the bed was pressed on, so the nine layers
  // perpendicular to x become the slabs (0.707 D apart: 7 slabs, as along z in the paper bed).
  EXPECT_EQ(r.metric("layers"), 7.0);
}

TEST(MotionModes, ZeroGravityLayersCountFromTheWallThatPushedTheBed) {
  // Zero gravity: at each crossing the bed lies on the wall that trails the container's motion (-x at +V,
  // +x at -V). The five layers next to that wall move with it, the four beyond move irregularly. Counted
  // from that wall, the bottom is still and the top fluidized at both crossings; counted along a fixed +x
  // the -V crossings would put the fluidized side at the bottom.
  const auto& sites = bedOnMinusXWall();
  const auto minus = mirroredX(sites);
  const double pitch = kRadius * std::numbers::sqrt2;
  const auto snaps = makeSnapshots(
      sites,
      [&](const Vec3& x, double s, SplitMix& rng) {
        const double fromWall = (s > 0 ? x.x() + 0.0175 : 0.0175 - x.x()) / pitch;
        return gaussVec(rng, (fromWall < 4.5 ? 0.005 : 0.3) * kV);
      },
      20, &minus);
  const auto r = classifyMotionMode(snaps, makeBed(sites.size(), Vec3::Zero()), kV);
  EXPECT_LT(r.metric("bottomRelSpeed"), 0.02) << describe(r);
  EXPECT_GT(r.metric("topSpread"), 0.4) << describe(r);
  EXPECT_EQ(r.metric("irregularLayers"), 3.0) << describe(r); // slabs {5, 6}, {7}, {8}
  // The bed swaps walls with a free travel of 1.34 D: by the shuttle it is a bouncing bed.
  EXPECT_EQ(r.mode, MotionMode::BouncingBed) << describe(r);
}

TEST(MotionModes, BedAtRestInTheLabIsDecoupled) {
  // The container shakes past a bed that hardly moves: |v_abs| ~ 0.05 V, so v_rel ~ -v_c.
  const auto& sites = paperBed();
  const auto snaps = makeSnapshots(sites, [](const Vec3&, double s, SplitMix& rng) {
    return Vec3(-s * kV * kX + gaussVec(rng, 0.05 * kV));
  });
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::Decoupled) << describe(r);
  EXPECT_NEAR(r.metric("absSpeed"), std::sqrt(3.0) * 0.05, 0.005);
  EXPECT_NEAR(r.metric("counterMotion"), 1.0, 0.01); // relative velocity points against the container
  EXPECT_NEAR(r.metric("drift"), -1.0, 0.01);
  EXPECT_NEAR(r.metric("relSpeed"), std::sqrt(1.0 + 3 * 0.05 * 0.05), 0.005);
}

TEST(MotionModes, BottomLayerNeitherStillNorIrregularIsATransitionBetweenLocalAndGlobal) {
  // Top layers fully fluidized, bottom layer neither still (RMS 0.12 V > 0.1) nor irregular (spread 0.12 V
  // < 0.2): in the band between the two regions, nearer local fluidization.
  const auto& sites = paperBed();
  const auto snaps = makeSnapshots(sites, [](const Vec3& x, double, SplitMix& rng) {
    const double layer = heightAboveFloor(x) / (kRadius * std::numbers::sqrt2);
    const double sigma = layer < 0.5 ? 0.12 / std::sqrt(3.0) : 0.3;
    return gaussVec(rng, sigma * kV);
  });
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::Transition) << describe(r);
  EXPECT_EQ(r.nearest, MotionMode::LocalFluidization) << describe(r);
  EXPECT_EQ(r.secondNearest, MotionMode::GlobalFluidization) << describe(r);
  // Distances are the threshold excesses in units of 0.1 V: local (0.12 - 0.10) / 0.1 = 0.2, global
  // (0.20 - 0.12) / 0.1 = 0.8.
  EXPECT_NEAR(r.metric("bottomRelSpeed"), 0.12, 0.005);
  EXPECT_NEAR(r.metric("distance.local-fluidization"), (r.metric("bottomRelSpeed") - 0.1) / 0.1, 1e-12);
  EXPECT_NEAR(r.metric("distance.global-fluidization"), (0.2 - r.metric("minLayerSpread")) / 0.1, 1e-12);
  EXPECT_NE(r.reason.find("transition between"), std::string::npos);
}

TEST(MotionModes, HalfCoupledBedIsATransitionTowardsDecoupled) {
  // The bed lags the container by 0.62 V and spreads irregularly (0.141 V per component, spread 0.245 V):
  // counterMotion 0.62 is too small for decoupled (>= 0.7) and too large for the coupled modes (<= 0.5), and
  // RMS |v_abs| / V = sqrt(0.38^2 + 0.06) = 0.45 is no escape either (coupled also allows >= 0.7).
  // Distances: decoupled (0.7 - 0.62) / 0.1 = 0.8, global fluidization (0.62 - 0.5) / 0.1 = 1.2 (its only
  // miss), bouncing bed sqrt(2^2 + 1) (no shuttle, no clearance).
  const auto& sites = paperBed();
  const auto snaps = makeSnapshots(sites, [](const Vec3&, double s, SplitMix& rng) {
    return Vec3(-0.62 * s * kV * kX + gaussVec(rng, std::sqrt(0.02) * kV));
  });
  const auto r = classifyMotionMode(snaps, makeBed(sites.size()), kV);
  EXPECT_EQ(r.mode, MotionMode::Transition) << describe(r);
  EXPECT_EQ(r.nearest, MotionMode::Decoupled) << describe(r);
  EXPECT_EQ(r.secondNearest, MotionMode::GlobalFluidization) << describe(r);
  EXPECT_NEAR(r.metric("counterMotion"), 0.62, 0.005);
  EXPECT_NEAR(r.metric("absSpeed"), std::sqrt(0.38 * 0.38 + 0.06), 0.005);
  EXPECT_NEAR(r.metric("distance.decoupled"), (0.7 - r.metric("counterMotion")) / 0.1, 1e-12);
  EXPECT_NEAR(r.metric("distance.global-fluidization"), (r.metric("counterMotion") - 0.5) / 0.1, 1e-12);
}

// Four spheres of r = 5 mm (weights equal), two on the floor and two one diameter above, every metric worked
// out by hand:
//   +V crossing: bed against the -x wall; bottom at rest relative to the container, top pair at +-(0.3, 0.4,
//   0) V. -V crossing: the bed shifted by 2 cm against the +x wall, all four at (0.2, 0, 0) V relative.
TEST(MotionModes, FourSphereMetricsMatchHandComputation) {
  const double r5 = 0.005;
  ModeBed bed;
  bed.halfExtents = kHalf;
  bed.radius.assign(4, r5);
  bed.excitationDirection = kX;
  bed.gravityDirection = kDown;
  const double V = 1.0;
  const std::vector<Vec3> pos{
      {-0.015, 0, -0.015}, {-0.005, 0, -0.015}, {-0.015, 0, -0.005}, {-0.005, 0, -0.005}};
  ModeSnapshot a;
  a.crossing = Crossing::PlusV;
  a.containerVelocity = V * kX;
  a.position = pos;
  a.relativeVelocity = {Vec3::Zero(), Vec3::Zero(), {0.3, 0.4, 0}, {-0.3, -0.4, 0}}; // absolute left empty
  ModeSnapshot b;
  b.crossing = Crossing::MinusV;
  b.containerVelocity = -V * kX;
  for (const Vec3& x : pos) b.position.push_back(x + Vec3(0.02, 0, 0));
  b.relativeVelocity.assign(4, Vec3(0.2, 0, 0));
  b.absoluteVelocity.assign(4, Vec3(-0.8, 0, 0));
  b.contacts = ModeContactStats{4, 6, 2.5};
  MotionModeCriteria c;
  c.minLayerPopulation = 2;
  const std::vector<ModeSnapshot> snaps{a, b};
  const auto r = classifyMotionMode(snaps, bed, V, c);

  // Sum |u|^2 = 0.25 + 0.25 (a) + 4 * 0.04 (b) = 0.66 over 8 samples.
  EXPECT_NEAR(r.metric("relSpeed"), std::sqrt(0.66 / 8), 1e-12);
  // |v_abs|^2: a: 1, 1, 1.3^2 + 0.4^2 = 1.85, 0.7^2 + 0.4^2 = 0.65; b: 4 * 0.64 = 2.56; total 7.06.
  EXPECT_NEAR(r.metric("absSpeed"), std::sqrt(7.06 / 8), 1e-12);
  // Spread about each snapshot's bed mean: a: mean 0, 0.5; b: uniform, 0.
  EXPECT_NEAR(r.metric("spread"), std::sqrt(0.5 / 8), 1e-12);
  EXPECT_NEAR(r.metric("coherence"), 1.0 - 0.5 / 0.66, 1e-12);
  // Against the container: a: 0; b: +0.2 each while the container moves -x -> 0.8 / 8.
  EXPECT_NEAR(r.metric("counterMotion"), 0.1, 1e-12);
  EXPECT_NEAR(r.metric("drift"), 0.5 * (0.0 - 0.2), 1e-12);
  // Free travel along x: 2 cm at +x in a, at -x in b; positions -1 then +1.
  EXPECT_NEAR(r.metric("clearance"), 0.02, 1e-12);
  EXPECT_NEAR(r.metric("clearanceDiameters"), 2.0, 1e-12);
  EXPECT_NEAR(r.metric("clearanceRatio"), 0.5, 1e-12);
  EXPECT_NEAR(r.metric("shuttle"), -1.0, 1e-12);
  // Layers: bottom R = sqrt(2 * 0.04 / 4), S = 0; top R = sqrt((0.5 + 0.08) / 4), S = sqrt(0.5 / 4).
  ASSERT_EQ(r.layers.size(), 2u);
  EXPECT_NEAR(r.layers[0].relSpeed, std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(r.layers[0].spread, 0.0, 1e-12);
  EXPECT_NEAR(r.layers[1].relSpeed, std::sqrt(0.145), 1e-12);
  EXPECT_NEAR(r.layers[1].spread, std::sqrt(0.125), 1e-12);
  EXPECT_NEAR(r.layers[1].height, 1.0, 1e-12);
  EXPECT_NEAR(r.layers[1].population, 2.0, 1e-12);
  EXPECT_NEAR(r.layers[1].coherence, 1.0 - 0.125 / 0.145, 1e-12);
  EXPECT_EQ(r.metric("movingLayers"), 2.0);
  EXPECT_EQ(r.metric("irregularLayers"), 1.0);
  // With the default minimum of 4 particles per slab the two pairs form one layer.
  const auto merged = classifyMotionMode(snaps, bed, V);
  ASSERT_EQ(merged.layers.size(), 1u);
  EXPECT_NEAR(merged.layers[0].population, 4.0, 1e-12);
  EXPECT_NEAR(merged.layers[0].spread, r.metric("spread"), 1e-12);
  // Contacts of the one snapshot that has them: coordination 2 * 4 / 4.
  EXPECT_EQ(r.metric("contactSnapshots"), 1.0);
  EXPECT_NEAR(r.metric("coordination"), 2.0, 1e-12);
  EXPECT_NEAR(r.metric("wallContactsPerParticle"), 1.5, 1e-12);
  EXPECT_NEAR(r.metric("meanWallForce"), 2.5, 1e-12);
  // The bed sits at the -x wall at +V and at the +x wall at -V with 2 diameters of free travel: it shuttles,
  // so it is a bouncing bed, however irregular its top pair. Distances to the other regions (violations in
  // units of 0.1 V for speeds and counterMotion, 0.25 for |shuttle|, 1 for the layer count), with
  // e = (sqrt 0.02 - 0.1) / 0.1 = 0.414 the bottom layer's excess over stillSpeed:
  //   solid-like: sqrt(e^2 + 3^2) = 3.03 (the shuttle of 1 is 3 units above 0.25);
  //   global: sqrt(2^2 + 3^2) = 3.61;  local: sqrt(1 + e^2 + 2^2 + 3^2) = 3.76;
  //   decoupled: sqrt(6^2 + 4.39^2 + 3^2) = 8.02.
  const double e = (std::sqrt(0.02) - 0.1) / 0.1;
  EXPECT_EQ(r.metric("distance.bouncing-bed"), 0.0);
  EXPECT_NEAR(r.metric("distance.solid-like"), std::sqrt(e * e + 9.0), 1e-9);
  EXPECT_NEAR(r.metric("distance.global-fluidization"), std::sqrt(13.0), 1e-9);
  EXPECT_NEAR(r.metric("distance.local-fluidization"), std::sqrt(1.0 + e * e + 4.0 + 9.0), 1e-9);
  const double absExcess = (std::sqrt(7.06 / 8) - 0.5) / 0.1;
  EXPECT_NEAR(r.metric("distance.decoupled"), std::sqrt(36.0 + absExcess * absExcess + 9.0), 1e-9);
  EXPECT_EQ(r.mode, MotionMode::BouncingBed);
  EXPECT_EQ(r.nearest, MotionMode::BouncingBed);
  EXPECT_EQ(r.secondNearest, MotionMode::SolidLike);
  EXPECT_EQ(
      r.reason,
      "bouncing-bed: alternation 1 >= 0.5, free travel/diameter 2 >= 0.1; 2 of 2 layers move, 1 irregular");
}

TEST(MotionModes, MassWeightingUsesRadiusCubed) {
  // Two spheres in one slab: r = 5 mm at rest, r = 2.5 mm at 0.9 V relative. Weights 8 : 1, so
  // RMS = sqrt(0.81 / 9) = 0.3, common velocity 0.1 V, spread sqrt(0.09 - 0.01) = 0.283.
  ModeBed bed;
  bed.halfExtents = kHalf;
  bed.radius = {0.005, 0.0025};
  ModeSnapshot s;
  s.crossing = Crossing::PlusV;
  s.containerVelocity = kX;
  s.position = {{-0.01, 0, -0.015}, {0.01, 0, -0.0175}};
  s.relativeVelocity = {Vec3::Zero(), Vec3(0, 0.9, 0)};
  MotionModeCriteria c;
  c.minLayerPopulation = 1;
  const auto r = classifyMotionMode(std::vector<ModeSnapshot>{s}, bed, 1.0, c);
  EXPECT_NEAR(r.metric("relSpeed"), 0.3, 1e-12);
  EXPECT_NEAR(r.metric("spread"), std::sqrt(0.08), 1e-12);
  // One crossing direction only: nothing can alternate.
  EXPECT_EQ(r.metric("shuttle"), 0.0);
  EXPECT_EQ(r.metric("drift"), 0.0);
  EXPECT_NE(r.reason.find("only one crossing direction"), std::string::npos) << r.reason;
}

TEST(MotionModes, BadInputIsAnInputError) {
  const ModeBed bed = makeBed(2);
  ModeSnapshot s;
  s.crossing = Crossing::PlusV;
  s.containerVelocity = kV * kX;
  s.position = {{0, 0, 0}, {0.01, 0, 0}};
  s.relativeVelocity = {Vec3::Zero(), Vec3::Zero()};
  const std::vector<ModeSnapshot> ok{s};
  EXPECT_NO_THROW(classifyMotionMode(ok, bed, kV));
  EXPECT_THROW(classifyMotionMode(std::vector<ModeSnapshot>{}, bed, kV), InputError);
  EXPECT_THROW(classifyMotionMode(ok, bed, 0.0), InputError);
  EXPECT_THROW(classifyMotionMode(ok, makeBed(3), kV), InputError); // 3 radii, 2 particles

  auto bad = ok;
  bad[0].relativeVelocity.pop_back();
  EXPECT_THROW(classifyMotionMode(bad, bed, kV), InputError);
  bad = ok;
  bad[0].absoluteVelocity = {Vec3::Zero()};
  EXPECT_THROW(classifyMotionMode(bad, bed, kV), InputError);
  bad = ok;
  bad[0].crossing = Crossing::MinusV; // container moves along +d
  EXPECT_THROW(classifyMotionMode(bad, bed, kV), InputError);
  bad = ok;
  bad[0].position[1].x() = std::nan("");
  EXPECT_THROW(classifyMotionMode(bad, bed, kV), InputError);

  ModeBed b2 = bed;
  b2.excitationDirection = Vec3(1, 1, 0);
  EXPECT_THROW(classifyMotionMode(ok, b2, kV), InputError);
  b2 = bed;
  b2.gravityDirection = Vec3(0, 0, -9.81);
  EXPECT_THROW(classifyMotionMode(ok, b2, kV), InputError);
  b2 = bed;
  b2.radius[0] = 0.0;
  EXPECT_THROW(classifyMotionMode(ok, b2, kV), InputError);

  MotionModeCriteria c;
  c.irregularSpread = 0.05; // below stillSpeed: the regions would overlap
  EXPECT_THROW(classifyMotionMode(ok, bed, kV, c), InputError);

  const auto r = classifyMotionMode(ok, bed, kV);
  EXPECT_THROW(r.metric("no-such-metric"), InputError);
}

} // namespace
} // namespace pdamp
