// Particle-state CSV files from other codes: LIGGGHTS numbers atoms from 1 and writes them in any order;
// pdamp takes both, in id order, and refuses a missing value, a NaN, a duplicate or missing id, a particle
// outside the container and two particles overlapping beyond the run's limit, each with its line.
#include "core/Errors.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/StateFile.h"
#include "tests/results/ScratchDir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const std::string kHeader = "id,radius,density,x,y,z,vx,vy,vz,wx,wy,wz\n";
const std::map<double, int> kSteel{{7800.0, 0}};

// Each test's files in a directory of its own, removed with the test.
class StateFile : public ::testing::Test {
protected:
  fs::path writeCsv(const std::string& name, const std::string& body) const {
    const fs::path p = dir_.path() / name;
    std::ofstream(p) << kHeader << body;
    return p;
  }
  TempDir dir_{"pdamp-state-file-"};
};

// A sphere of 5 mm at x (others zero).
std::string row(int id, double x, double vx = 0.0) {
  return std::to_string(id) + ",0.005,7800," + std::to_string(x) + ",0,0," + std::to_string(vx) +
         ",0,0,0,0,0\n";
}

InputError refusal(const fs::path& p) {
  try {
    std::vector<int> lines;
    const BedState s = readStateFile(p.string(), kSteel, &lines);
    checkStateOverlaps(p.string(), s, lines, 0.05);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << p << " was accepted";
  return InputError("accepted");
}

TEST_F(StateFile, IdsFromOneInAnyOrderAreTakenInIdOrder) {
  // LIGGGHTS-style: ids 1..3, written 3, 1, 2; the velocity tags each row.
  const fs::path p = writeCsv("liggghts.csv", row(3, 0.02, 3.0) + row(1, 0.0, 1.0) + row(2, 0.01, 2.0));
  std::vector<int> lines;
  const BedState s = readStateFile(p.string(), kSteel, &lines);
  ASSERT_EQ(s.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(s.v[i].x(), static_cast<double>(i + 1));
  EXPECT_EQ(lines, (std::vector<int>{3, 4, 2})); // header on line 1
}

TEST_F(StateFile, IdsFromZeroInAnyOrderAreTakenInIdOrder) {
  const fs::path p = writeCsv("shuffled.csv", row(1, 0.01, 1.0) + row(0, 0.0, 0.0));
  const BedState s = readStateFile(p.string(), kSteel);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.v[1].x(), 1.0);
}

TEST_F(StateFile, DuplicateIdNamesBothLines) {
  const InputError e = refusal(writeCsv("dup.csv", row(0, 0.0) + row(1, 0.01) + row(1, 0.02)));
  EXPECT_EQ(e.key(), "id");
  EXPECT_NE(std::string(e.what()).find("id 1 is also on line"), std::string::npos) << e.what();
}

TEST_F(StateFile, MissingIdSaysHowToRenumber) {
  const InputError e = refusal(writeCsv("gap.csv", row(1, 0.0) + row(2, 0.01) + row(4, 0.02)));
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("id 3 is missing (ids must be 1..3"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("renumber"), std::string::npos) << e.what();
}

TEST_F(StateFile, MissingColumnNamesIt) {
  const InputError e = refusal(writeCsv("short.csv", row(0, 0.0) + "1,0.005,7800,0.01,0,0,0,0,0,0,0\n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "wz");
  EXPECT_NE(std::string(e.what()).find("got 11: column 'wz' and after are missing"), std::string::npos)
      << e.what();
}

TEST_F(StateFile, NanNamesItsColumn) {
  const InputError e = refusal(writeCsv("nan.csv", row(0, 0.0) + "1,0.005,7800,0.01,0,0,nan,0,0,0,0,0\n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "vx");
  EXPECT_NE(std::string(e.what()).find("'nan' is not a finite number"), std::string::npos) << e.what();
}

// Two 5 mm spheres, R* = 2.5 mm: the run stops beyond 0.05 R* = 0.125 mm of overlap.
TEST_F(StateFile, OverlapBeyondTheLimitNamesBothLines) {
  const InputError e = refusal(writeCsv("overlap.csv", row(0, 0.0) + row(1, 0.0098)));
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("particles on lines 2 and 3 overlap by 0.0002 m = 0.08 R*"),
            std::string::npos)
      << e.what();
}

TEST_F(StateFile, OverlapWithinTheLimitIsAccepted) {
  const fs::path p = writeCsv("touching.csv", row(0, 0.0) + row(1, 0.0099));
  std::vector<int> lines;
  const BedState s = readStateFile(p.string(), kSteel, &lines);
  EXPECT_NO_THROW(checkStateOverlaps(p.string(), s, lines, 0.05)); // 0.1 mm = 0.04 R*
}

// Through the scenario: a sphere outside the 4 cm cube is refused on its own line, whatever the row order.
TEST_F(StateFile, ParticleOutsideTheContainerNamesItsLine) {
  const fs::path csv = writeCsv("outside.csv", row(2, 0.1) + row(1, 0.0));
  const std::string yaml = "name: state-outside\n"
                           "container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}\n"
                           "particles: [{count: 2, radius: 0.005, material: S235}]\n"
                           "materials:\n"
                           "  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}\n"
                           "  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}\n"
                           "excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}\n"
                           "initial_state: {file: '" +
                           csv.string() + "'}\n";
  const Scenario s = loadScenarioText(yaml, "outside.yaml", "", {});
  const ModelSetup m = makeModelSetup(s);
  try {
    (void)prepareBed(s, m);
    ADD_FAILURE() << "a particle 10 cm from the centre of a 4 cm box was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("lies outside the container"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace pdamp
