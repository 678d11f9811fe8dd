#include "apps/pdamp/Progress.h"

#include <cmath>
#include <unistd.h>

namespace pdamp {

std::string formatDuration(double s) {
  char buf[32];
  if (!std::isfinite(s)) return "?";
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, (static_cast<int>(s) % 3600) / 60);
  return buf;
}

Progress::Progress(int total, int alreadyDone, std::FILE* out)
    : total_(total), done_(alreadyDone), skipped_(alreadyDone), out_(out),
      terminal_(isatty(fileno(out)) != 0), start_(std::chrono::steady_clock::now()) {
  if (alreadyDone > 0)
    std::fprintf(out_, "  resuming: %d of %d points already in the results file\n", alreadyDone, total);
}

void Progress::pointDone(const std::string& what) {
  ++done_;
  draw(what);
}

void Progress::draw(const std::string& what) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int ran = done_ - skipped_;
  const double rate = elapsed > 0 ? ran / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done_) / rate : INFINITY;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(out_, "\r  [%s] %d/%d points, %.2f points/s, ETA %s   ", bar.c_str(), done_, total_, rate,
                 formatDuration(eta).c_str());
  } else {
    std::fprintf(out_, "  point %d/%d done (%s); %.2f points/s, ETA %s\n", done_, total_, what.c_str(), rate,
                 formatDuration(eta).c_str());
  }
  std::fflush(out_);
}

void Progress::finish() {
  if (terminal_) std::fprintf(out_, "\n");
  std::fflush(out_);
}

} // namespace pdamp
