// What the writer does to keep finished results: a complete file is replaced only when its replacement is
// complete, a failed replacement leaves it as it was, and two writers of one file cannot both run.
#include "core/Errors.h"
#include "results/ResultsReader.h"
#include "results/ResultsWriter.h"
#include "tests/results/ResultsTestData.h"
#include "tests/results/ScratchDir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace pdamp {
namespace {

std::string bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeComplete(const std::string& path, const ResultsHeader& h, int points) {
  ResultsWriter w(path, h);
  for (int k = 0; k < points; ++k) w.appendPoint(testPoint(k));
  w.finish();
}

TEST(ResultsSafety, AFailedReplacementLeavesTheCompleteFileAsItWas) {
  const TempDir dir("pdamp-results-safety-");
  const std::string path = dir.file("r.h5");
  writeComplete(path, testHeader(), 3);
  const std::string before = bytes(path);
  {
    ResultsWriter w(path, testHeader());
    w.appendPoint(testPoint(0));
    w.fail("the bed does not fit");
  }
  EXPECT_EQ(bytes(path), before);
  const ResultsReader kept(path);
  EXPECT_TRUE(kept.complete());
  EXPECT_EQ(kept.points().size(), 3u);
  const ResultsReader failed(ResultsWriter::replacementPath(path));
  EXPECT_FALSE(failed.complete());
  EXPECT_EQ(failed.info().status, "failed: the bed does not fit");
}

TEST(ResultsSafety, AWriterUnwoundByAnExceptionLeavesTheCompleteFile) {
  const TempDir dir("pdamp-results-safety-");
  const std::string path = dir.file("r.h5");
  writeComplete(path, testHeader(), 2);
  const std::string before = bytes(path);
  try {
    ResultsWriter w(path, testHeader());
    throw std::runtime_error("late failure");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(bytes(path), before);
}

TEST(ResultsSafety, AFinishedReplacementTakesThePlaceOfTheOldFile) {
  const TempDir dir("pdamp-results-safety-");
  const std::string path = dir.file("r.h5");
  writeComplete(path, testHeader(), 2);
  writeComplete(path, testHeader(), 1);
  EXPECT_EQ(ResultsReader(path).points().size(), 1u);
  EXPECT_FALSE(std::filesystem::exists(ResultsWriter::replacementPath(path)));
}

TEST(ResultsSafety, OtherScenarioIsRefusedOnlyWithFinishedPoints) {
  const TempDir dir("pdamp-results-safety-");
  const std::string path = dir.file("r.h5");
  ResultsHeader other = testHeader();
  other.scenarioText += "# changed\n";
  writeComplete(path, testHeader(), 0);
  EXPECT_NO_THROW(ResultsWriter::refuseOtherScenario(path, other)); // nothing finished to lose
  writeComplete(path, testHeader(), 2);
  EXPECT_NO_THROW(ResultsWriter::refuseOtherScenario(path, testHeader()));
  try {
    ResultsWriter::refuseOtherScenario(path, other);
    ADD_FAILURE() << "a file with 2 finished points of another scenario was not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 2 finished point(s) of a different scenario"),
              std::string::npos)
        << e.what();
  }
}

TEST(ResultsSafety, TwoWritersOfOneFileCannotBothRun) {
  const TempDir dir("pdamp-results-safety-");
  const std::string path = dir.file("r.h5");
  ResultsWriter first(path, testHeader());
  try {
    ResultsWriter second(path, testHeader());
    ADD_FAILURE() << "a second writer opened a file being written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another pdamp run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is writing this results file"), std::string::npos) << e.what();
  }
  first.appendPoint(testPoint(0)); // the first is untouched by the refusal
  first.finish();
  EXPECT_TRUE(ResultsReader(path).complete());
}

TEST(ResultsSafety, TheLockIsReleasedWithTheWriter) {
  const TempDir dir("pdamp-results-safety-");
  const std::string path = dir.file("r.h5");
  writeComplete(path, testHeader(), 1);
  EXPECT_FALSE(std::filesystem::exists(path + ".lock"));
  EXPECT_NO_THROW(writeComplete(path, testHeader(), 2));
}

} // namespace
} // namespace pdamp
