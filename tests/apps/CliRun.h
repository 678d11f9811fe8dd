#pragma once
// Runs the real pdamp program for the command-line tests: arguments quoted for the shell, stdout dropped,
// stderr kept.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace pdamp {

inline const std::string kPdamp = std::string(PDAMP_BINARY_DIR) + "/pdamp";
inline const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

inline std::string quote(const std::string& a) {
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Outcome {
  int exitCode;
  std::string err;
};

// Runs `pdamp ARGS...`; its stderr goes to errFile and is returned with the exit code (-1: killed).
inline Outcome run(const std::vector<std::string>& args, const std::filesystem::path& errFile) {
  std::string cmd = quote(kPdamp);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " > /dev/null 2> " + quote(errFile.string());
  const int status = std::system(cmd.c_str());
  std::ifstream in(errFile);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())};
}

} // namespace pdamp
