#pragma once
// Ctrl-C (SIGINT) and SIGTERM stop a study cleanly: no new point starts, running points finish and are
// saved, the results file stays marked incomplete, and running the same command again resumes. A second
// signal exits at once (finished points are on disk already).
#include <atomic>

namespace pdamp {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& installStopSignal();

} // namespace pdamp
