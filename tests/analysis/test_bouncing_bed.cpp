// Bouncing-bed design rule (paper Eqs. 18-21) against the paper's Tables 2 and 3, the worked numbers and
// the eta*(X) table of docs/physics.md 6, and a brute-force flight of the lump model.
#include "analysis/BouncingBed.h"
#include "core/Errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pdamp {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSteelDensity = 7800.0; // paper Table 1 (S235) and Table 4 (V2A) agree
constexpr double kCubeEdge = 0.04;       // the paper's cube, L = 40 mm
constexpr double kMm = 1e-3;
// The paper prints strokes with two decimals, so a correct computation lies within half a unit of the last
// digit; the 1e-9 only absorbs the binary rounding of a value sitting exactly on that boundary.
constexpr double kHalfDigitMm = 0.005 + 1e-9;

double sphereMass(double r) {
  return 4.0 / 3.0 * kPi * r * r * r * kSteelDensity;
}

double xOptMm(int n, int nMax) {
  const BouncingBedInput in{n, nMax, kCubeEdge, n * sphereMass(0.005)};
  return designBouncingBed(in, 50.0).xOpt / kMm;
}

// Table 2, analytic row: 40, 58, 62 spheres of r = 5 mm, N_max = 65, L = 40 mm.
TEST(BouncingBed, PaperTable2AnalyticRow) {
  EXPECT_NEAR(xOptMm(40, 65), 4.90, kHalfDigitMm);
  EXPECT_NEAR(xOptMm(58, 65), 1.37, kHalfDigitMm);
  EXPECT_NEAR(xOptMm(62, 65), 0.59, kHalfDigitMm);
}

// Section 3.3 of the paper (Fig. 7): 550 spheres of r = 2.5 mm, N_max = 573: X_opt = 0.51 mm.
TEST(BouncingBed, PaperFigure7OptimalStroke) {
  const BouncingBedDesign d = designBouncingBed({550, 573, kCubeEdge, 550 * sphereMass(0.0025)}, 50.0);
  EXPECT_NEAR(d.kappa, 0.0401, 0.00005); // docs/physics.md 6 quotes 4 digits
  EXPECT_NEAR(d.clearance / kMm, 1.61, kHalfDigitMm);
  EXPECT_NEAR(d.xOpt / kMm, 0.51, kHalfDigitMm);
}

// Table 3, analytic row: the same bed mass ("240 g" of steel) as spheres of r = 0.3, 2.5 and 5 mm.
//
// What reproduces the table (steel density 7800 kg/m^3 from Table 4, V2A, equal to Table 1's S235):
// - Bed mass: 58 spheres of 5 mm, m_bed = 58 * 4.0841 g = 236.88 g, which the paper rounds to 240 g. The
//   literal 240 g does not reproduce the 2.5 mm column (next test): the dependence is 0.022 mm per sphere,
//   and only N = 464 = 8 * 58 (the same mass in spheres of half the radius) lands within 2.42 +- 0.005 mm.
//   Counts are N = round(m_bed / m_sphere): 58, 464 and 268 519 (58 * (5/0.3)^3 = 268 518.5).
// - N_max: 65 (5 mm) and 573 (2.5 mm), the paper's values. For the powder (r = 200-400 um, taken as the
//   mean 0.3 mm) the paper gives none. Its value follows from the packing fraction phi_max of the full
//   cube, N_max = phi_max L^3 / (4/3 pi r^3): the table's 2.83 mm needs phi_max = 0.6098-0.6104, and we take
//   phi_max = 0.61 (N_max = 345 189, a maximum powder mass of 304.5 g), which gives 2.828 mm. This is
//   the paper's implied value, not a textbook one: random close packing 0.64 would give 3.29 mm (the
//   wall layer of a 40 mm box costs little at d/L = 0.015), and the paper's own remark that 310 g of
//   powder is "approximately the maximum filling" would give 3.00 mm. It is consistent with the heaviest
//   powder fill the paper tested (305 g), and with N_max of the coarser beds (phi = 0.53 at 5 mm, 0.59 at
//   2.5 mm) rising towards small radii.
TEST(BouncingBed, PaperTable3AnalyticRow) {
  const double bedMass = 58 * sphereMass(0.005);
  struct Column {
    double radius;
    int nMax;
    double paperMm;
    long expectedCount;
  };
  const double powderNMax =
      0.61 * kCubeEdge * kCubeEdge * kCubeEdge / (4.0 / 3.0 * kPi * std::pow(0.0003, 3));
  const Column columns[] = {
      {0.0003, static_cast<int>(std::lround(powderNMax)), 2.83, 268519},
      {0.0025, 573, 2.42, 464},
      {0.005, 65, 1.37, 58},
  };
  EXPECT_EQ(std::lround(powderNMax), 345189);
  for (const Column& c : columns) {
    const long n = std::lround(bedMass / sphereMass(c.radius));
    EXPECT_EQ(n, c.expectedCount) << "r = " << c.radius;
    const BouncingBedDesign d = designBouncingBed({static_cast<int>(n), c.nMax, kCubeEdge, bedMass}, 50.0);
    EXPECT_NEAR(d.xOpt / kMm, c.paperMm, kHalfDigitMm) << "r = " << c.radius;
  }
}

// The literal 240 g: 58.76 spheres of 5 mm (58 fit below 240 g and give 1.37 mm; rounding to 59 would give
// 1.18 mm) and 470.1 of 2.5 mm, whose 470 give 2.29 mm instead of the table's 2.42 mm. Kept as a test so
// the discrepancy stays documented where the numbers are.
TEST(BouncingBed, PaperTable3LiteralMassMissesThe25mmColumn) {
  EXPECT_EQ(static_cast<int>(std::floor(0.240 / sphereMass(0.005))), 58);
  const int n25 = static_cast<int>(std::floor(0.240 / sphereMass(0.0025)));
  EXPECT_EQ(n25, 470);
  const double x = designBouncingBed({n25, 573, kCubeEdge, 0.240}, 50.0).xOpt / kMm;
  EXPECT_NEAR(x, 2.29, kHalfDigitMm);
  EXPECT_GT(std::abs(x - 2.42), 0.1);
}

// docs/physics.md 6, worked example: 58 spheres of 5 mm at 50 Hz. Quoted to 3 digits (Gamma and P to
// their printed digits), so the tolerances are half a unit of the last quoted digit.
TEST(BouncingBed, WorkedExample58SpheresAt50Hz) {
  const double bedMass = 58 * sphereMass(0.005);
  EXPECT_NEAR(bedMass, 0.2369, 0.00005); // docs/physics.md 5.4
  const BouncingBedDesign d = designBouncingBed({58, 65, kCubeEdge, bedMass}, 50.0);
  EXPECT_NEAR(d.fillRatio, 58.0 / 65.0, 1e-15);
  EXPECT_NEAR(d.kappa, 7.0 / 65.0, 1e-15);
  EXPECT_NEAR(d.clearance, 7.0 / 65.0 * kCubeEdge, 1e-15);
  EXPECT_NEAR(d.omega, 100.0 * kPi, 1e-12);
  EXPECT_NEAR(d.vOpt, 0.431, 0.0005);
  EXPECT_NEAR(d.gammaOpt, 13.8, 0.05);
  EXPECT_NEAR(d.eCycleMax, 0.176, 0.0005);
  EXPECT_NEAR(d.pDissMax, 8.8, 0.05);
  EXPECT_DOUBLE_EQ(d.etaStarMax, 4.0 / kPi);
  // eta* at X_opt from the eta*(X) function agrees with Eq. 19 over the input kinetic energy.
  const double etaAtOpt = *bouncingBedEtaStar(d.xOpt, d.clearance);
  EXPECT_NEAR(etaAtOpt, d.eCycleMax / (2.0 * kPi * 0.5 * bedMass * d.vOpt * d.vOpt), 1e-12);
  EXPECT_NEAR(*bouncingBedEnergyPerCycle(d.xOpt, 50.0, d.clearance, bedMass), d.eCycleMax, 1e-12);
}

// docs/physics.md 6, table of the impact phase and eta* against X/X_opt, printed with 3 decimals: half a
// unit of the last digit, +- 0.0005.
TEST(BouncingBed, EtaStarAgainstStrokeTable) {
  struct Row {
    double ratio, phase, etaStar;
  };
  const Row rows[] = {{1, 3.142, 1.273}, {1.25, 2.825, 1.211}, {1.5, 2.605, 1.101}, {2, 2.310, 0.892},
                      {3, 1.969, 0.613}, {5, 1.627, 0.355},    {10, 1.269, 0.157}};
  const double h = 4.3e-3;
  for (const Row& r : rows) {
    const double x = r.ratio * h / kPi;
    ASSERT_TRUE(impactPhase(x, h).has_value()) << r.ratio;
    EXPECT_NEAR(*impactPhase(x, h), r.phase, 0.0005) << r.ratio;
    EXPECT_NEAR(*bouncingBedEtaStar(x, h), r.etaStar, 0.0005) << r.ratio;
    // f-independence: eta* is a function of X/h alone.
    EXPECT_NEAR(*bouncingBedEtaStar(3.0 * x, 3.0 * h), *bouncingBedEtaStar(x, h), 1e-14);
  }
}

// Independent check of the impact phase and the energy: fly the lump at +V from x = 0 and march in fine
// time steps until it reaches the leading wall at h + X sin(Omega t); the loss is the perfectly inelastic
// 1/2 m (V - v_wall)^2, twice per cycle. Step 1e-6 of a period: the phase is found to ~6e-6 rad, and E to
// a relative ~2e-5 (d ln E / d phase = 2 sin / (1 - cos) is 0 at pi and below 4 for these strokes).
TEST(BouncingBed, AgreesWithBruteForceFlight) {
  const double h = 2.0e-3, f = 30.0, m = 0.25;
  const double omega = 2.0 * kPi * f;
  for (double ratio : {1.0, 1.1, 1.7, 4.0, 20.0}) {
    const double x = ratio * h / kPi, v = x * omega;
    const double dt = 1e-6 / f;
    double t = 0.0;
    while (v * t < h + x * std::sin(omega * t)) t += dt;
    const double phase = omega * t;
    const double dv = v - v * std::cos(phase);
    const double eCycle = 2.0 * 0.5 * m * dv * dv;
    EXPECT_NEAR(*impactPhase(x, h), phase, 2.0 * kPi * 1e-6 * 1.01) << ratio;
    EXPECT_NEAR(*bouncingBedEnergyPerCycle(x, f, h, m) / eCycle, 1.0, 1e-4) << ratio;
  }
}

// Below the optimum the lump model does not apply (paper: the bed "spreads irregularly"): no value.
TEST(BouncingBed, NoPredictionBelowOptimalStroke) {
  const double h = 4e-3;
  EXPECT_FALSE(impactPhase(0.99 * h / kPi, h).has_value());
  EXPECT_FALSE(bouncingBedEtaStar(0.5 * h / kPi, h).has_value());
  EXPECT_FALSE(bouncingBedEnergyPerCycle(0.5 * h / kPi, 50.0, h, 0.2).has_value());
  // Exactly at X_opt (h/pi computed in floating point) is the optimum, not outside it.
  EXPECT_DOUBLE_EQ(*impactPhase(optimalStroke(h), h), kPi);
  // No clearance: no flight and no impact loss.
  EXPECT_DOUBLE_EQ(*bouncingBedEtaStar(1e-3, 0.0), 0.0);
}

// At a fixed frequency the absolute loss per cycle keeps growing beyond X_opt (more kinetic energy comes
// in); X_opt maximises eta*, i.e. the loss for a given speed amplitude V. Eq. 19 is the maximum in that
// sense.
TEST(BouncingBed, OptimumMaximisesLossAtGivenSpeed) {
  const double h = 4e-3, m = 0.2, xOpt = h / kPi, v = 0.5;
  const double eOpt = *bouncingBedEnergyPerCycle(xOpt, v / (2.0 * kPi * xOpt), h, m);
  EXPECT_NEAR(eOpt, 4.0 * m * v * v, 1e-12);
  for (double ratio : {1.01, 1.2, 2.0, 5.0}) {
    const double x = ratio * xOpt;
    EXPECT_LT(*bouncingBedEnergyPerCycle(x, v / (2.0 * kPi * x), h, m), eOpt) << ratio;
    EXPECT_GT(*bouncingBedEnergyPerCycle(x, 50.0, h, m), *bouncingBedEnergyPerCycle(xOpt, 50.0, h, m))
        << ratio;
  }
}

TEST(BouncingBed, RejectsBadInput) {
  EXPECT_THROW(relativeClearance(66, 65), InputError);
  EXPECT_THROW(relativeClearance(10, 0), InputError);
  EXPECT_THROW(relativeClearance(0, 65), InputError);
  EXPECT_THROW(designBouncingBed({58, 65, 0.0, 0.2}, 50.0), InputError);
  EXPECT_THROW(designBouncingBed({58, 65, 0.04, 0.0}, 50.0), InputError);
  EXPECT_THROW(designBouncingBed({58, 65, 0.04, 0.2}, 0.0), InputError);
  EXPECT_THROW(impactPhase(0.0, 1e-3), InputError);
  EXPECT_THROW(impactPhase(1e-3, -1e-3), InputError);
  EXPECT_DOUBLE_EQ(relativeClearance(65, 65), 0.0); // full: no clearance, X_opt = 0
}

} // namespace
} // namespace pdamp
