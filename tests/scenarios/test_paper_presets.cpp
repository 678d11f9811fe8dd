// Every shipped scenario file loads and expands into the study it is meant to be: scenarios/baseline.yaml,
// each preset in scenarios/paper/ and each example in scenarios/examples/ (if that directory exists) goes
// through loadStudy, and its case count, points per case and realisations are checked against the table
// below, as is whether each case's bed fits its container (pdamp's N_max, checked before any bed is
// prepared). A file in those directories that the table does not list fails too, so a new preset needs its
// entry (and its line in scenarios/README.md).
#include "containers/Capacity.h"
#include "core/Errors.h"
#include "core/Gravity.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/Study.h"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Expected {
  const char* file; // relative to scenarios/
  int cases;
  int pointsPerCase;
  int realisations;
  // Cases whose bed is larger than pdamp's N_max for the container, so that the run stops at the bed with
  // an input error: a limit of pdamp the preset's header explains (0 for every runnable file).
  int overCapacity = 0;
};

// The paper's grid is 9 frequencies x 12 Gammas = 108 points.
constexpr int kPaperGrid = 9 * 12;

const std::vector<Expected>& expectedStudies() {
  static const std::vector<Expected> table = {
      {"baseline.yaml", 1, 1, 1},
      {"paper/baseline-cor-tables.yaml", 1, 1, 1},
      {"paper/fig07-550-spheres.yaml", 1, kPaperGrid, 1},
      {"paper/fig09-particle-number.yaml", 3, kPaperGrid, 1},
      {"paper/fig10-particle-radius.yaml", 3, kPaperGrid, 1},
      {"paper/fig12-particle-material.yaml", 3, kPaperGrid, 1},
      {"paper/fig14-cuboids.yaml", 6, kPaperGrid, 1},
      {"paper/fig15-horizontal-layers.yaml", 2, kPaperGrid, 1},
      {"paper/fig16-orientation.yaml", 3, kPaperGrid, 1},
      {"paper/fig18-cylinder.yaml", 1, kPaperGrid, 1},
      {"paper/fig19-density.yaml", 3, kPaperGrid, 1},
      {"paper/fig20-youngs-modulus.yaml", 3, kPaperGrid, 1},
      {"paper/fig22-contact-parameters.yaml", 4, kPaperGrid, 1},
      {"paper/fig24-gravity.yaml", 3, kPaperGrid, 1},
      {"paper/fig25-monodisperse-464-spheres.yaml", 1, kPaperGrid, 1},
      {"examples/box-as-mesh.yaml", 1, 1, 1},
      {"examples/cube-layers.yaml", 1, 1, 1},
      {"examples/cube-rotated-corner.yaml", 1, 1, 1},
      {"examples/cuboid-long-edge.yaml", 1, 1, 1},
      {"examples/cylinder-cap.yaml", 1, 1, 1},
      {"examples/hex-prism-mesh.yaml", 1, 1, 1},
      {"examples/ribbed-pocket-mesh.yaml", 1, 1, 1},
  };
  return table;
}

const fs::path kScenarios = fs::path(PDAMP_SOURCE_DIR) / "scenarios";

// The scenario files on disk, relative to scenarios/: baseline.yaml and every *.yaml in paper/ and examples/.
std::set<std::string> scenarioFilesOnDisk() {
  std::set<std::string> out;
  if (fs::exists(kScenarios / "baseline.yaml")) out.insert("baseline.yaml");
  for (const char* dir : {"paper", "examples"}) {
    if (!fs::is_directory(kScenarios / dir)) continue;
    for (const auto& entry : fs::directory_iterator(kScenarios / dir)) {
      if (entry.is_regular_file() && entry.path().extension() == ".yaml")
        out.insert(std::string(dir) + "/" + entry.path().filename().string());
    }
  }
  return out;
}

class PaperPresets : public ::testing::TestWithParam<Expected> {};

TEST_P(PaperPresets, LoadsAndExpandsAsExpected) {
  const Expected& e = GetParam();
  const fs::path path = kScenarios / e.file;
  if (!fs::exists(path)) {
    // examples/ is optional; the paper presets and the baseline are not.
    if (std::string(e.file).rfind("examples/", 0) == 0 && !fs::is_directory(kScenarios / "examples"))
      GTEST_SKIP() << "no scenarios/examples directory";
    FAIL() << path << " is listed in the table but does not exist";
  }
  pdamp::Study study;
  try {
    study = pdamp::loadStudy(path.string());
  } catch (const pdamp::InputError& err) {
    FAIL() << "loadStudy refused " << e.file << ": " << err.what();
  }
  ASSERT_EQ(static_cast<int>(study.cases.size()), e.cases) << e.file;
  EXPECT_EQ(study.realisations, e.realisations) << e.file;
  std::set<std::string> labels;
  for (const pdamp::StudyCase& c : study.cases) {
    const auto& points = c.scenario.points;
    EXPECT_EQ(static_cast<int>(points.size()), e.pointsPerCase) << e.file << ", case " << c.label;
    EXPECT_TRUE(labels.insert(c.label).second) << e.file << ": two cases labelled '" << c.label << "'";
    if (e.pointsPerCase == kPaperGrid && points.size() == static_cast<std::size_t>(kPaperGrid)) {
      // The paper's grid: 40-1000 Hz x Gamma 1-40, log spacing, the frequency changing fastest.
      EXPECT_DOUBLE_EQ(points.front().frequencyHz, 40.0) << e.file;
      EXPECT_DOUBLE_EQ(points.front().gamma, 1.0) << e.file;
      EXPECT_NEAR(points[4].frequencyHz, 200.0, 1e-9) << e.file; // sqrt(40 * 1000)
      EXPECT_DOUBLE_EQ(points[8].frequencyHz, 1000.0) << e.file;
      EXPECT_DOUBLE_EQ(points[8].gamma, 1.0) << e.file;
      EXPECT_DOUBLE_EQ(points.back().frequencyHz, 1000.0) << e.file;
      EXPECT_DOUBLE_EQ(points.back().gamma, 40.0) << e.file;
    }
  }
  EXPECT_EQ(static_cast<int>(study.items.size()), e.cases * e.pointsPerCase * e.realisations) << e.file;

  // The bed must fit: the run refuses a bed above N_max before preparing it (scenarios/BedPreparation).
  int overCapacity = 0;
  std::string refused;
  for (const pdamp::StudyCase& c : study.cases) {
    if (!c.scenario.initialState.file.empty()) continue; // a bed from a file is not filled
    const pdamp::ModelSetup m = pdamp::makeModelSetup(c.scenario);
    const int nMax = pdamp::capacity(*m.container, m.maxRadius, pdamp::downDirection(m.settings.gravity));
    int n = 0;
    for (const auto& group : c.scenario.particles) n += group.count;
    if (n > nMax) {
      ++overCapacity;
      refused += "\n  " + (c.label.empty() ? std::string("the scenario") : c.label) + ": " +
                 std::to_string(n) + " spheres, N_max " + std::to_string(nMax);
    }
  }
  EXPECT_EQ(overCapacity, e.overCapacity) << e.file << ": cases whose bed does not fit:" << refused;
}

std::string testName(const ::testing::TestParamInfo<Expected>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.size() - 5); // ".yaml"
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(ShippedScenarios, PaperPresets, ::testing::ValuesIn(expectedStudies()), testName);

TEST(PaperPresetTable, ListsEveryScenarioFile) {
  std::set<std::string> listed;
  for (const Expected& e : expectedStudies()) listed.insert(e.file);
  for (const std::string& f : scenarioFilesOnDisk())
    EXPECT_TRUE(listed.count(f)) << "scenarios/" << f
                                 << " has no entry in the table of test_paper_presets.cpp (cases, points "
                                    "per case, realisations) and no check that it loads";
}

} // namespace
