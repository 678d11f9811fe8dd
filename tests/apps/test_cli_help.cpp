// The pdamp program's help and version: `pdamp --version` names the version of the project and a commit of
// its repository; `pdamp COMMAND --help` (and `pdamp help COMMAND`) prints a described line per option and
// exits 0; the general usage lists every command and every option the commands accept; bad arguments are
// input errors (exit 2) naming the command, the argument and what is allowed.
#include "results/ResultsReader.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace pdamp {
namespace {

const std::string kPdamp = std::string(PDAMP_BINARY_DIR) + "/pdamp";
const std::string kSource = PDAMP_SOURCE_DIR;

struct Outcome {
  int exitCode = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a shell command line, stdout and stderr apart.
Outcome shell(const std::string& line) {
  // One file per test process: ctest runs the tests of this file side by side.
  const std::string err =
      std::string(PDAMP_BINARY_DIR) + "/test-cli-help-" + std::to_string(::getpid()) + ".err";
  Outcome o;
  FILE* p = ::popen((line + " 2> " + err).c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) o.out += buf.data();
  const int status = ::pclose(p);
  o.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.err = slurp(err);
  std::remove(err.c_str());
  return o;
}

Outcome pdamp(const std::string& args) {
  return shell(kPdamp + " " + args);
}

// The options a command's help lists (the words starting with "--" at the start of a line).
std::vector<std::string> helpOptions(const std::string& help) {
  std::vector<std::string> names;
  const std::regex line(R"(^  (?:-h,)?(--[a-z][a-z-]*))");
  std::istringstream in(help);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, line) && m[1] != "--help") names.push_back(m[1]);
  }
  return names;
}

// Each command with the options it promises in the README's usage.
const std::vector<std::pair<std::string, std::vector<std::string>>> kCommands{
    {"run",
     {"--json", "--set", "--export-state", "--out", "--series", "--snapshots", "--threads", "--fresh"}},
    {"show", {"--json", "--csv", "--scenario"}},
    {"snapshot", {"--point", "--crossing", "--snapshot", "--relative", "--absolute", "--both", "--out"}},
    {"plot", {"--out-dir", "--format", "--what"}},
    {"design", {"--n-max", "--frequency-hz", "--set", "--results", "--json"}},
    {"mesh", {"--units", "--ascii", "--outward", "--lab", "--set"}},
    {"metrics", {"--set", "--json"}},
    {"liggghts", {"--state", "--set"}},
    {"collide",
     {"--pair", "--material", "--wall-material", "--radius", "--restitution", "--speed", "--integrator",
      "--dt", "--json"}},
    {"cor", {"--sphere", "--radius", "--against", "--velocities", "--refinement", "--out"}},
};

TEST(CliHelp, VersionNamesTheProjectVersionAndACommitOfThisRepository) {
  // The version pdamp must report is the one the top CMakeLists.txt declares.
  std::smatch m;
  const std::string cmake = slurp(kSource + "/CMakeLists.txt");
  ASSERT_TRUE(std::regex_search(cmake, m, std::regex(R"(project\(pdamp VERSION ([0-9.]+))")));
  const std::string version = m[1];
  for (const char* flag : {"--version", "-V", "version"}) {
    const Outcome o = pdamp(flag);
    SCOPED_TRACE(flag);
    EXPECT_EQ(o.exitCode, 0) << o.err;
    std::smatch v;
    ASSERT_TRUE(std::regex_match(o.out, v,
                                 std::regex(R"(pdamp ([0-9.]+) \(git commit ([0-9a-f]{7,40}|unknown)\)\n)")))
        << o.out;
    EXPECT_EQ(v[1], version);
    const std::string commit = v[2];
    // In a git checkout of its own the commit is one of this repository's (taken when CMake configured).
    const Outcome top = shell("git -C '" + kSource + "' rev-parse --show-toplevel");
    const bool checkout = top.exitCode == 0 && top.out == kSource + "\n";
    if (checkout) {
      EXPECT_NE(commit, "unknown");
      EXPECT_EQ(shell("git -C '" + kSource + "' cat-file -e " + commit + "^{commit}").exitCode, 0) << commit;
    }
  }
}

TEST(CliHelp, RunHelpDescribesEveryOptionAndExitsZero) {
  const Outcome o = pdamp("run --help");
  EXPECT_EQ(o.exitCode, 0) << o.err;
  EXPECT_NE(o.out.find("Usage: pdamp run"), std::string::npos) << o.out;
  for (const std::string& opt : kCommands[0].second) {
    // A line of its own: the option, its value's form, then a description of some words.
    const std::regex line("(^|\\n)  " + opt + "( [^ ]+)?( \\.\\.\\.)? +[a-z][^\\n]{10,}");
    EXPECT_TRUE(std::regex_search(o.out, line)) << opt << "\n" << o.out;
  }
  EXPECT_EQ(helpOptions(o.out).size(), kCommands[0].second.size()) << o.out;
}

TEST(CliHelp, EveryCommandHasHelpAndTheUsageListsAllItsOptions) {
  const Outcome usage = pdamp("--help");
  ASSERT_EQ(usage.exitCode, 0) << usage.err;
  EXPECT_EQ(pdamp("help").out, usage.out);
  for (const auto& [command, promised] : kCommands) {
    SCOPED_TRACE(command);
    const Outcome help = pdamp(command + " --help");
    EXPECT_EQ(help.exitCode, 0) << help.err;
    EXPECT_EQ(help.err, "");
    const Outcome viaHelp = pdamp("help " + command);
    EXPECT_EQ(viaHelp.exitCode, 0) << viaHelp.err;
    EXPECT_EQ(viaHelp.out, help.out);
    // What the command accepts is what it promises, and the general usage shows it under the command.
    const std::vector<std::string> options = helpOptions(help.out);
    EXPECT_EQ(options, promised) << help.out;
    const std::size_t at = usage.out.find("\n  " + command + " ");
    ASSERT_NE(at, std::string::npos) << usage.out;
    std::size_t next = usage.out.find("\n  ", at + 3);
    while (next != std::string::npos && usage.out.compare(next, 7, "\n      ") == 0)
      next = usage.out.find("\n  ", next + 3);
    const std::string entry = usage.out.substr(at, next - at);
    for (const std::string& opt : options)
      EXPECT_NE(entry.find(opt), std::string::npos) << opt << "\n" << entry;
  }
}

TEST(CliHelp, BadArgumentsAreInputErrorsNamingTheArgumentAndWhatIsAllowed) {
  const std::string scenario = kSource + "/scenarios/baseline.yaml";
  struct Case {
    std::string args, fragment;
  };
  const std::vector<Case> cases{
      {"", "usage: pdamp <command>"},
      {"frobnicate", "pdamp: unknown command 'frobnicate'"},
      {"help frobnicate", "pdamp: unknown command 'frobnicate'"},
      {"run", "pdamp run: no scenario file given"},
      {"run " + scenario + " extra.yaml",
       "pdamp run: more than one scenario file given ('" + scenario + "', 'extra.yaml')"},
      {"run " + scenario + " --colour red",
       "pdamp run: unknown option '--colour'; allowed: --json, --set KEY=VALUE"},
      {"run " + scenario + " --out", "pdamp run: --out needs a value"},
      {"run " + scenario + " --threads 0", "pdamp run: --threads needs a whole number >= 1, got '0'"},
      {"run " + scenario + " --snapshots some", "pdamp run: --snapshots needs none, crossings"},
      {"design " + scenario + " --n-max -3", "pdamp design: --n-max must be a whole number > 0, got '-3'"},
      {"show a.h5 b.h5", "pdamp show: more than one results file given ('a.h5', 'b.h5')"},
      {"metrics " + scenario, "pdamp metrics: too few arguments"},
      {"mesh import " + scenario, "pdamp mesh: usage: pdamp mesh export"},
      {"collide --integrator leapfrog", "pdamp collide: --integrator 'leapfrog'; allowed: gear5, verlet"},
      {"cor --radius 0.005", "pdamp cor: --out FILE.csv is required"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const Outcome o = pdamp(c.args);
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find(c.fragment), std::string::npos) << o.err;
  }
}

// --series and --snapshots are shorthands for output keys, applied in command-line order with --set: the
// later of two contradicting ones wins, as before the parser was CLI11's.
TEST(CliHelp, OutputShorthandsAndSetOverridesApplyInCommandLineOrder) {
  const std::string scenario = kSource + "/scenarios/baseline.yaml";
  const std::string out =
      std::string(PDAMP_BINARY_DIR) + "/test-cli-help-order-" + std::to_string(::getpid()) + ".h5";
  const std::string shortRun = " --set particles.0.count=8 --set simulation.periods=3 --set "
                               "simulation.discard_periods=1 --out " +
                               out;
  struct Case {
    std::string args;
    bool series;
    std::size_t snapshots;
  };
  const std::vector<Case> cases{
      {"--set output.series=false --series", true, 0},
      {"--series --set output.series=false", false, 0},
      {"--snapshots crossings --set output.snapshots=none", false, 0},
      {"--set output.snapshots=none --snapshots crossings", false, 4}, // 2 periods x 2 crossings
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    // Each case is another scenario, and a run never replaces another scenario's finished results.
    std::remove(out.c_str());
    const Outcome o = pdamp("run " + scenario + shortRun + " " + c.args);
    ASSERT_EQ(o.exitCode, 0) << o.err;
    const ResultsReader r(out);
    ASSERT_EQ(r.points().size(), 1u);
    EXPECT_EQ(r.hasSeries(0), c.series);
    EXPECT_EQ(r.snapshotCount(0), c.snapshots);
  }
  std::remove(out.c_str());
  std::remove((out.substr(0, out.size() - 3) + ".xdmf").c_str());
}

} // namespace
} // namespace pdamp
