#include "apps/pdamp/PlotScript.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace pdamp {

namespace {

namespace fs = std::filesystem;

constexpr const char* kAptPackages = "python3-matplotlib python3-h5py python3-numpy";
// Exit codes the scripts use (tools/pdamp_plots/results.py).
constexpr int kScriptBadInput = 2;
constexpr int kScriptMissingPackage = 5;

std::string needs() {
  return std::string("the pictures need Python 3 with matplotlib, h5py and numpy (Debian: apt-get install ") +
         kAptPackages + ")";
}

// Next to the binary first (a copied installation), then the source tree this binary was built from.
std::string findScript(const std::string& command, const std::string& name) {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("PDAMP_TOOLS_DIR")) candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / "tools");
  candidates.emplace_back(PDAMP_SOURCE_TOOLS_DIR);
  std::string tried;
  for (const fs::path& dir : candidates) {
    const fs::path script = dir / "pdamp_plots" / name;
    if (fs::is_regular_file(script, ec)) return script.string();
    tried += (tried.empty() ? "" : ", ") + script.string();
  }
  throw std::runtime_error(command + ": the plotting script is missing (looked for " + tried +
                           "; PDAMP_TOOLS_DIR may name the folder holding pdamp_plots/)");
}

} // namespace

int runPlotScript(const std::string& command, const std::string& script,
                  const std::vector<std::string>& args) {
  const char* env = std::getenv("PDAMP_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (::access(python.c_str(), X_OK) != 0)
    throw std::runtime_error(command + ": " + python + " not found; " + needs());
  const std::string path = findScript(command, script);
  // Without a shell: no quoting of file names.
  std::vector<char*> argv{const_cast<char*>(python.c_str()), const_cast<char*>(path.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (err != 0)
    throw std::runtime_error(command + ": cannot run " + python + " (" + std::to_string(err) + "); " +
                             needs());
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(command + ": lost the plotting process");
  }
  if (!WIFEXITED(status))
    throw std::runtime_error(command + ": the plotting script was killed by signal " +
                             std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0));
  const int rc = WEXITSTATUS(status);
  if (rc == 0) return 0;
  if (rc == kScriptBadInput) return 2;
  if (rc == kScriptMissingPackage) return 1;
  throw std::runtime_error(command + ": the plotting script failed (exit code " + std::to_string(rc) + ")");
}

} // namespace pdamp
