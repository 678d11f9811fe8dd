// No finished result is lost, through the real `pdamp run`: a run of a changed scenario refuses to touch an
// existing results file (it stays byte for byte as it was), and a run that fails late with --fresh leaves the
// previous complete file readable and complete (its own failure goes to the file beside it).
#include "results/ResultsReader.h"
#include "results/ResultsWriter.h"
#include "tests/apps/CliRun.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

// Two points of 8 spheres, 2 periods each: a study of a second or two.
std::vector<std::string> small(const std::string& out, std::vector<std::string> more = {}) {
  std::vector<std::string> a{"run",
                             kBaseline,
                             "--out",
                             out,
                             "--set",
                             "excitation={direction: [1, 0, 0], points: [{frequency_hz: 200, "
                             "gamma: 5}, {frequency_hz: 300, gamma: 5}]}",
                             "--set",
                             "simulation.periods=2",
                             "--set",
                             "simulation.discard_periods=1",
                             "--set",
                             "particles.0.count=8",
                             "--threads",
                             "1"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// One directory per test: ctest runs the tests of this file side by side.
fs::path dir() {
  const fs::path d = fs::path(PDAMP_BINARY_DIR) / "test-results-kept-cli" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(ResultsKept, ChangedScenarioLeavesTheFileByteIdentical) {
  const fs::path d = dir();
  const std::string out = (d / "study.h5").string();
  ASSERT_EQ(run(small(out), d / "first.err").exitCode, 0);
  ASSERT_TRUE(ResultsReader(out).complete());
  const std::string before = bytes(out);

  const Outcome changed = run(small(out, {"--set", "simulation.periods=3"}), d / "changed.err");
  EXPECT_EQ(changed.exitCode, 2) << changed.err;
  EXPECT_NE(changed.err.find("finished point(s) of a different scenario"), std::string::npos) << changed.err;
  EXPECT_NE(changed.err.find("--fresh"), std::string::npos) << changed.err;
  EXPECT_NE(changed.err.find("--out"), std::string::npos) << changed.err;
  EXPECT_EQ(bytes(out), before) << "a refused run changed the results file";
  EXPECT_FALSE(fs::exists(ResultsWriter::replacementPath(out)));
}

// The late failure: 200 spheres do not fit the 4 cm cube, found when the bed is prepared, after the results
// file has been opened.
TEST(ResultsKept, LateFailureLeavesThePreviousCompleteFile) {
  const fs::path d = dir();
  const std::string out = (d / "study.h5").string();
  ASSERT_EQ(run(small(out), d / "first.err").exitCode, 0);
  const std::string before = bytes(out);

  const Outcome failed = run(small(out, {"--set", "particles.0.count=200", "--fresh"}), d / "failed.err");
  EXPECT_EQ(failed.exitCode, 2) << failed.err;
  EXPECT_NE(failed.err.find("do not fit"), std::string::npos) << failed.err;
  EXPECT_EQ(bytes(out), before) << "the failed run touched the complete file";
  const ResultsReader kept(out);
  EXPECT_TRUE(kept.complete());
  EXPECT_EQ(kept.points().size(), 2u);
  // The failure is kept in a file of its own, which never reads as complete.
  const std::string partial = ResultsWriter::replacementPath(out);
  ASSERT_TRUE(fs::exists(partial));
  EXPECT_FALSE(ResultsReader(partial).complete());
}

// --fresh replaces a complete file once the new run is complete.
TEST(ResultsKept, FreshReplacesTheFileWhenTheNewRunIsComplete) {
  const fs::path d = dir();
  const std::string out = (d / "study.h5").string();
  ASSERT_EQ(run(small(out), d / "first.err").exitCode, 0);
  const Outcome fresh = run(small(out, {"--set", "simulation.periods=3", "--fresh"}), d / "fresh.err");
  ASSERT_EQ(fresh.exitCode, 0) << fresh.err;
  const ResultsReader r(out);
  EXPECT_TRUE(r.complete());
  EXPECT_NE(r.info().scenarioText.find("periods: 3"), std::string::npos);
  EXPECT_FALSE(fs::exists(ResultsWriter::replacementPath(out)));
}

// A second run on a file another run is writing (here: a writer held by this test) stops with a clear error
// and leaves the file to its writer.
TEST(ResultsKept, ASecondRunOnAFileBeingWrittenIsRefused) {
  const fs::path d = dir();
  const std::string out = (d / "study.h5").string();
  ResultsHeader header;
  header.scenarioName = "held";
  header.scenarioText = "name: held\n";
  ResultsWriter holder(out, header);
  const Outcome second = run(small(out), d / "second.err");
  EXPECT_EQ(second.exitCode, 2) << second.err;
  EXPECT_NE(second.err.find("another pdamp run (process "), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("is writing this results file"), std::string::npos) << second.err;
  holder.finish();
  EXPECT_EQ(ResultsReader(out).info().scenarioName, "held");
}

} // namespace
} // namespace pdamp
