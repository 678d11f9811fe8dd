#pragma once
// Progress of a study on stderr: on a terminal one self-updating line with a bar, points done, rate and ETA;
// otherwise (a log file, CI) a plain line per finished point.
#include <chrono>
#include <cstdio>
#include <string>

namespace pdamp {

class Progress {
public:
  Progress(int total, int alreadyDone, std::FILE* out);
  // One more point finished; `what` describes it (e.g. "f = 100 Hz, Gamma = 10: eta* = 0.24").
  void pointDone(const std::string& what);
  void finish();

private:
  void draw(const std::string& what);
  int total_, done_, skipped_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

std::string formatDuration(double seconds);

} // namespace pdamp
