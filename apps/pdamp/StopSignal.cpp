#include "apps/pdamp/StopSignal.h"

#include <csignal>
#include <unistd.h>

namespace pdamp {

namespace {

std::atomic<bool> stopRequested{false};

extern "C" void onStopSignal(int) {
  if (stopRequested.exchange(true)) _exit(130); // the second signal: leave now
  const char msg[] = "\npdamp: stopping after the running points (press Ctrl-C again to quit at once)\n";
  [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, msg, sizeof msg - 1);
}

} // namespace

const std::atomic<bool>& installStopSignal() {
  static const bool installed = [] {
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    return true;
  }();
  (void)installed;
  return stopRequested;
}

} // namespace pdamp
