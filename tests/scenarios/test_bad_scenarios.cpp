// The corpus of broken scenario files in tests/scenarios/bad/, run through the real `pdamp run`. Each file's
// first line says what is wrong with it and what pdamp must say:
//
//   # WHAT IS WRONG | expect: MESSAGE FRAGMENT | line: N | key: DOTTED.KEY | stage: load|bed|study
//
// `line` and `key` are given where the error has them; `stage` says where the mistake is found: `load`
// (default) while the file is read and validated, `bed` when the bed is prepared (the file itself is valid),
// `study` only when the sweep is expanded into its cases (scenarios/Study.h).
//
// For every file `pdamp run FILE --out TMP.h5` must exit with 2 and print exactly one line on stderr that
// starts with "pdamp: input error:", names the file (with ":N:" where a line is expected), the key and the
// fragment, and leave no results file that reads as complete. Files found at load or study time are also
// given to loadStudy in-process, which must throw the same error.
#include "core/Errors.h"
#include "scenarios/Study.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(PDAMP_SOURCE_DIR) / "tests/scenarios/bad";
const fs::path kPdamp = fs::path(PDAMP_BINARY_DIR) / "pdamp";

struct Header {
  std::string what;
  std::string expect;
  int line = 0; // 0: the error names no line
  std::string key;
  std::string stage = "load";
  std::string error; // why the header could not be read ("" when it could)
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Parses "# WHAT | expect: ... | line: N | key: ... | stage: ...".
Header parseHeader(const fs::path& file) {
  Header h;
  std::ifstream in(file);
  std::string first;
  if (!std::getline(in, first) || first.rfind("# ", 0) != 0) {
    h.error = "the first line must be a comment '# WHAT | expect: FRAGMENT ...'";
    return h;
  }
  std::vector<std::string> fields;
  const std::string body = first.substr(2);
  for (std::size_t start = 0;;) {
    const std::size_t bar = body.find(" | ", start);
    fields.push_back(trim(body.substr(start, bar == std::string::npos ? std::string::npos : bar - start)));
    if (bar == std::string::npos) break;
    start = bar + 3;
  }
  h.what = fields.front();
  for (std::size_t i = 1; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    const std::size_t colon = f.find(": ");
    const std::string name = colon == std::string::npos ? f : f.substr(0, colon);
    const std::string value = colon == std::string::npos ? "" : trim(f.substr(colon + 2));
    if (name == "expect")
      h.expect = value;
    else if (name == "line")
      h.line = std::atoi(value.c_str());
    else if (name == "key")
      h.key = value;
    else if (name == "stage")
      h.stage = value;
    else
      h.error = "unknown header field '" + name + "'";
  }
  if (h.what.empty() || h.expect.empty()) h.error = "the header needs what is wrong and 'expect: FRAGMENT'";
  if (h.stage != "load" && h.stage != "bed" && h.stage != "study")
    h.error = "unknown stage '" + h.stage + "'";
  return h;
}

std::vector<std::string> corpusFiles() {
  std::vector<std::string> out;
  if (!fs::is_directory(kCorpus)) return out;
  for (const auto& entry : fs::directory_iterator(kCorpus))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      out.push_back(entry.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string readFile(const fs::path& path) {
  std::ifstream is(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>()};
}

std::vector<std::string> nonEmptyLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

struct CliResult {
  int exitCode = -1;
  std::string out, err;
};

// Runs pdamp with `args`; stdout and stderr go to files beside `capture`.
CliResult pdamp(const std::string& args, const fs::path& capture) {
  const fs::path out = capture.string() + ".out", err = capture.string() + ".err";
  const std::string cmd =
      "'" + kPdamp.string() + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

class BadScenarios : public ::testing::TestWithParam<std::string> {
protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("pdamp-bad-scenarios-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kPdamp)) << "the test runs the pdamp binary: build the pdamp target";
  }

  // Exit 2, one line "pdamp: input error: ..." naming the file, line, key and fragment; no complete results.
  static void expectRefusedByRun(const fs::path& file, const Header& h, const std::string& name) {
    const fs::path results = dir_ / (name + ".h5");
    const CliResult r = pdamp("run '" + file.string() + "' --out '" + results.string() + "'", dir_ / name);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    const std::vector<std::string> lines = nonEmptyLines(r.err);
    ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
    const std::string& line = lines[0];
    EXPECT_EQ(line.rfind("pdamp: input error: ", 0), 0u) << line;
    const std::string where = file.string() + (h.line > 0 ? ":" + std::to_string(h.line) + ":" : "");
    EXPECT_NE(line.find(where), std::string::npos) << "'" << where << "' not in: " << line;
    if (!h.key.empty()) {
      EXPECT_NE(line.find("key '" + h.key + "'"), std::string::npos)
          << "key '" << h.key << "' not in: " << line;
    }
    EXPECT_NE(line.find(h.expect), std::string::npos) << "'" << h.expect << "' not in: " << line;
    if (fs::exists(results)) {
      const CliResult show = pdamp("show '" + results.string() + "'", dir_ / (name + "-show"));
      EXPECT_NE(show.exitCode, 0) << "a refused run left a results file that reads as complete:\n"
                                  << show.out;
    }
  }

  static fs::path dir_;
};

fs::path BadScenarios::dir_;

TEST_P(BadScenarios, RunRefusesIt) {
  const std::string& fileName = GetParam();
  const fs::path file = kCorpus / fileName;
  const Header h = parseHeader(file);
  ASSERT_TRUE(h.error.empty()) << fileName << ": " << h.error;
  SCOPED_TRACE(fileName + ": " + h.what);

  // In-process: the loader (and the sweep's expansion) must refuse load- and study-stage files with the
  // same place and message; a bed-stage file is valid as a file.
  try {
    const pdamp::Study study = pdamp::loadStudy(file.string());
    EXPECT_EQ(h.stage, "bed") << "loadStudy accepted the file (" << study.cases.size() << " case(s))";
  } catch (const pdamp::InputError& e) {
    EXPECT_NE(h.stage, "bed") << "loadStudy already refuses it: " << e.what();
    EXPECT_EQ(e.file(), file.string()) << e.what();
    EXPECT_EQ(e.line(), h.line) << e.what();
    if (!h.key.empty()) {
      EXPECT_EQ(e.key(), h.key) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(h.expect), std::string::npos)
        << "'" << h.expect << "' not in: " << e.what();
  }

  expectRefusedByRun(file, h, file.stem().string());
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(0, info.param.size() - 5); // ".yaml"
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScenarios, ::testing::ValuesIn(corpusFiles()), testName);

TEST(BadScenarioCorpus, HasAtLeastThirtyDocumentedFiles) {
  const std::vector<std::string> files = corpusFiles();
  EXPECT_GE(files.size(), 30u) << "tests/scenarios/bad/ holds " << files.size() << " files";
  for (const std::string& f : files) {
    const Header h = parseHeader(kCorpus / f);
    EXPECT_TRUE(h.error.empty()) << f << ": " << h.error;
  }
}

// A file of zero bytes (the corpus's empty-file.yaml holds its header comment) is refused the same way.
TEST(BadScenarioCorpus, ZeroByteFileIsRefused) {
  ASSERT_TRUE(fs::exists(kPdamp)) << "the test runs the pdamp binary: build the pdamp target";
  const fs::path dir = fs::temp_directory_path() / ("pdamp-zero-byte-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "zero.yaml";
  std::ofstream(file).close();
  const CliResult r =
      pdamp("run '" + file.string() + "' --out '" + (dir / "zero.h5").string() + "'", dir / "zero");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  const std::vector<std::string> lines = nonEmptyLines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0], "pdamp: input error: " + file.string() +
                          ": the scenario is empty; required keys: name, container, particles, materials, "
                          "excitation");
  EXPECT_FALSE(fs::exists(dir / "zero.h5"));
  std::error_code ec;
  fs::remove_all(dir, ec);
}

} // namespace
