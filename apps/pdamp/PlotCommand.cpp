// `pdamp plot RESULTS.h5`: maps of a study over log frequency and log Gamma (the paper's Fig. 7: eta* with
// lines of constant stroke and the design rule's X_opt, the motion modes; Figs. 21/23: normal over friction
// dissipation), drawn by tools/pdamp_plots/maps.py with Debian's matplotlib. This file checks the arguments
// and the results file first, so that bad input gets pdamp's one-line errors, then runs the script.
#include "analysis/ResultsFile.h"
#include "apps/pdamp/Commands.h"
#include "engine/core/Errors.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace pdamp {

namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "pdamp plot RESULTS.h5 [--out-dir DIR] [--format png|pdf|both] [--what etastar|modes|split|all]";
constexpr const char* kAptPackages = "python3-matplotlib python3-h5py python3-numpy";
// The script's exit codes besides 0 (tools/pdamp_plots/maps.py).
constexpr int kScriptBadInput = 2;
constexpr int kScriptMissingPackage = 5;

struct PlotOptions {
  std::string file;
  std::string outDir; // "" : beside the results file
  std::string format = "png";
  std::string what = "all";
};

std::string oneOf(const std::string& flag, const std::string& v, const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) {
    if (v == a) return v;
    list += (list.empty() ? "" : ", ") + a;
  }
  throw InputError("pdamp plot: " + flag + " needs one of " + list + ", got '" + v + "'");
}

PlotOptions parsePlot(const std::vector<std::string>& args) {
  PlotOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError("pdamp plot: " + a + " needs a value");
      return args[++i];
    };
    if (a == "--out-dir") {
      o.outDir = value();
      if (o.outDir.empty()) throw InputError("pdamp plot: --out-dir needs a folder, got ''");
    } else if (a == "--format") {
      o.format = oneOf(a, value(), {"png", "pdf", "both"});
    } else if (a == "--what") {
      o.what = oneOf(a, value(), {"etastar", "modes", "split", "all"});
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("pdamp plot: unknown option '" + a +
                       "'; allowed: --out-dir DIR, --format png|pdf|both, --what etastar|modes|split|all");
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      throw InputError("pdamp plot: more than one results file given ('" + o.file + "', '" + a + "')");
    }
  }
  if (o.file.empty())
    throw InputError(std::string("pdamp plot: no results file given (usage: ") + kUsage + ")");
  return o;
}

// Checks that the file is a results file with points to draw, with the errors pdamp gives everywhere else.
void checkResults(const PlotOptions& o) {
  const ResultsReader r(o.file);
  if (r.points().empty())
    throw InputError(
        o.file, 0, "",
        "the file has no finished points to draw" +
            (r.complete() ? std::string() : "; its run did not finish (" + r.info().status + ")"));
}

// Next to the binary first (a copied installation), then the source tree this binary was built from.
std::string findScript() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("PDAMP_TOOLS_DIR")) candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / "tools");
  candidates.emplace_back(PDAMP_SOURCE_TOOLS_DIR);
  std::string tried;
  for (const fs::path& dir : candidates) {
    const fs::path script = dir / "pdamp_plots" / "maps.py";
    if (fs::is_regular_file(script, ec)) return script.string();
    tried += (tried.empty() ? "" : ", ") + script.string();
  }
  throw std::runtime_error("pdamp plot: the plotting script is missing (looked for " + tried +
                           "; PDAMP_TOOLS_DIR may name the folder holding pdamp_plots/)");
}

// Runs the interpreter without a shell (no quoting of file names) and returns its exit code.
int runScript(const std::string& python, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(python.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (err != 0)
    throw std::runtime_error(
        "pdamp plot: cannot run " + python + " (" + std::to_string(err) +
        "); the maps need Python 3 with matplotlib, h5py and numpy (Debian: apt-get install " + kAptPackages +
        ")");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("pdamp plot: lost the plotting process");
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  throw std::runtime_error("pdamp plot: the plotting script was killed by signal " +
                           std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0));
}

} // namespace

int plotCommand(const std::vector<std::string>& args) {
  PlotOptions o = parsePlot(args);
  checkResults(o);
  if (o.outDir.empty()) {
    const fs::path parent = fs::path(o.file).parent_path();
    o.outDir = parent.empty() ? "." : parent.string();
  }
  std::error_code ec;
  if (!fs::is_directory(o.outDir, ec)) {
    fs::create_directories(o.outDir, ec);
    if (ec || !fs::is_directory(o.outDir))
      throw InputError(o.outDir, 0, "", "cannot create the folder for the maps (" + ec.message() + ")");
  }

  // Debian's interpreter, where apt installs matplotlib (another python3 on PATH may lack it).
  const char* env = std::getenv("PDAMP_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (::access(python.c_str(), X_OK) != 0)
    throw std::runtime_error("pdamp plot: " + python +
                             " not found; the maps need Python 3 with matplotlib, h5py and numpy (Debian: "
                             "apt-get install " +
                             kAptPackages + ")");
  std::fflush(stdout);
  const int rc = runScript(
      python, {findScript(), o.file, "--out-dir", o.outDir, "--format", o.format, "--what", o.what});
  if (rc == 0) return 0;
  if (rc == kScriptBadInput) return 2; // the script named the problem on stderr
  if (rc == kScriptMissingPackage) return 1;
  throw std::runtime_error("pdamp plot: the plotting script failed (exit code " + std::to_string(rc) + ")");
}

} // namespace pdamp
