// Studies: excitation grids and point lists, sweep axes and named variants, which cases share a bed, and a
// runner whose results do not depend on the thread count.
#include "core/Errors.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/Study.h"
#include "scenarios/StudyRunner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace pdamp {
namespace {

const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

TEST(StudyGrid, ThePapersLogGridHas108PointsFrom40HzGamma1To1000HzGamma40) {
  const Scenario s = loadScenarioFile(
      kBaseline,
      {"excitation={direction: [1, 0, 0], grid: {frequency_hz: {from: 40, to: 1000, count: 9, spacing: "
       "log}, gamma: {from: 1, to: 40, count: 12, spacing: log}}}"});
  ASSERT_EQ(s.points.size(), 108u);
  EXPECT_DOUBLE_EQ(s.points.front().frequencyHz, 40.0);
  EXPECT_DOUBLE_EQ(s.points.front().gamma, 1.0);
  EXPECT_DOUBLE_EQ(s.points.back().frequencyHz, 1000.0);
  EXPECT_DOUBLE_EQ(s.points.back().gamma, 40.0);
  // Frequency changes fastest; log spacing: a constant ratio (1000/40)^(1/8) between neighbours.
  const double ratio = std::pow(25.0, 1.0 / 8.0);
  for (int k = 0; k < 8; ++k)
    EXPECT_NEAR(s.points[k + 1].frequencyHz / s.points[k].frequencyHz, ratio, 1e-12);
  EXPECT_NEAR(s.points[9].gamma / s.points[0].gamma, std::pow(40.0, 1.0 / 11.0), 1e-12);
  // Gamma = X Omega^2 / g0 holds at every point.
  for (const auto& p : s.points) {
    const double omega = 2 * M_PI * p.frequencyHz;
    EXPECT_NEAR(p.amplitude * omega * omega / 9.81 / p.gamma, 1.0, 1e-12);
  }
}

TEST(StudyGrid, PointsMayGiveGammaOrAmplitude) {
  const Scenario s = loadScenarioFile(
      kBaseline,
      {"excitation={points: [{frequency_hz: 40, gamma: 1}, {frequency_hz: 60, amplitude_m: 0.001}]}"});
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_DOUBLE_EQ(s.points[1].amplitude, 0.001);
  EXPECT_NEAR(s.points[1].gamma, 0.001 * std::pow(2 * M_PI * 60, 2) / 9.81, 1e-12);
}

TEST(StudyGrid, EmptyOrContradictoryGridsAreRefused) {
  EXPECT_THROW(
      loadScenarioFile(kBaseline, {"excitation={grid: {frequency_hz: {from: 40, to: 1000, count: 0}, "
                                   "gamma: [1]}}"}),
      InputError);
  EXPECT_THROW(loadScenarioFile(kBaseline, {"excitation={grid: {frequency_hz: [], gamma: [1]}}"}),
               InputError);
  EXPECT_THROW(loadScenarioFile(kBaseline, {"excitation.grid={frequency_hz: [40], gamma: [1]}"}), InputError);
  EXPECT_THROW(loadScenarioFile(kBaseline,
                                {"excitation={grid: {frequency_hz: [40], gamma: [1], amplitude_m: [1e-3]}}"}),
               InputError);
}

std::string writeStudy(const std::string& name, const std::string& extra) {
  const auto dir = std::filesystem::path(PDAMP_BINARY_DIR) / "test-study";
  std::filesystem::create_directories(dir);
  std::ifstream in(kBaseline);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto path = dir / name;
  std::ofstream(path) << text << extra;
  return path.string();
}

TEST(StudySweep, AxesMultiplyAndTheBedIsSharedOnlyWhereItCanBe) {
  const std::string path = writeStudy("sweep.yaml", R"(
sweep:
  container.orientation: [{preset: x45}, {preset: y45}, {preset: corner}]
  gravity: [[0, 0, -9.81], [-9.81, 0, 0], [0, 0, 0]]
)");
  const Study study = loadStudy(path);
  ASSERT_EQ(study.cases.size(), 9u);
  EXPECT_EQ(study.cases[0].label, "container.orientation={preset: x45}, gravity=[0, 0, -9.81]");
  EXPECT_EQ(study.cases[0].scenario.container.orientationLabel, "x45");
  EXPECT_EQ(study.cases[8].scenario.gravity, Vec3::Zero());
  for (const auto& c : study.cases) EXPECT_EQ(c.sharesBedWith, -1) << c.label; // both axes shape the bed
  EXPECT_EQ(study.items.size(), 9u);

  // Sweeping the run length leaves the bed alone: the second case reuses the first one's.
  const Study periods = loadStudy(writeStudy("periods.yaml", "sweep: {simulation.periods: [10, 12]}\n"));
  ASSERT_EQ(periods.cases.size(), 2u);
  EXPECT_EQ(periods.cases[1].sharesBedWith, 0);
  EXPECT_EQ(periods.cases[1].scenario.simulation.periods, 12);
}

TEST(StudySweep, NamedVariantsSetSeveralKeysAndBadValuesNameTheSweep) {
  const Study v = loadStudy(writeStudy("variants.yaml", R"(
sweep:
  variants:
    light: {materials.S235.density: 2700, contact.friction.mu: 0.3}
    heavy: {materials.S235.density: 19300}
)"));
  ASSERT_EQ(v.cases.size(), 2u);
  EXPECT_EQ(v.cases[0].label, "light");
  EXPECT_DOUBLE_EQ(v.cases[0].scenario.materials.at("S235").density, 2700);
  EXPECT_DOUBLE_EQ(v.cases[0].scenario.contact.friction.mu, 0.3);
  EXPECT_DOUBLE_EQ(v.cases[1].scenario.materials.at("S235").density, 19300);
  try {
    loadStudy(writeStudy("bad.yaml", "sweep: {container.orientation: [{preset: x99}]}\n"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("sweep"), std::string::npos) << m;
    EXPECT_NE(m.find("x99"), std::string::npos) << m;
  }
}

// eta* of every item of a 2 x 2 grid with 2 realisations, keyed by item id.
std::map<int, std::pair<double, double>> runGrid(int threads) {
  const std::string path = writeStudy("grid.yaml", "");
  const Study study = loadStudy(path, {"excitation={grid: {frequency_hz: [100, 300], gamma: [5, 20]}}",
                                       "simulation.periods=4", "simulation.discard_periods=1",
                                       "simulation.realisations=2", "particles.0.count=20"});
  RunnerOptions o;
  o.threads = threads;
  StudyRunner runner(study, o);
  std::map<int, std::pair<double, double>> out;
  runner.run({}, [&](const FinishedItem& f) {
    out[f.item.id] = {f.result.metrics.etaStar, f.result.metrics.mEffRatio};
  });
  return out;
}

TEST(StudyRunner, ResultsAreBitIdenticalOnOneAndTwoThreads) {
  const auto one = runGrid(1);
  const auto two = runGrid(2);
  ASSERT_EQ(one.size(), 8u);
  ASSERT_EQ(two.size(), 8u);
  for (const auto& [id, v] : one) {
    EXPECT_EQ(v.first, two.at(id).first) << "item " << id;
    EXPECT_EQ(v.second, two.at(id).second) << "item " << id;
  }
  // The two realisations are different beds, so their results differ.
  EXPECT_NE(one.at(0).first, one.at(4).first);
}

} // namespace
} // namespace pdamp
