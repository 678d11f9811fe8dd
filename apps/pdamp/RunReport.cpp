#include "apps/pdamp/RunReport.h"

#include <cstdio>

namespace pdamp {

namespace {

std::string threadSetting(const Scenario& s) {
  return s.simulation.threads > 0 ? "simulation.threads: " + std::to_string(s.simulation.threads)
                                  : std::string("simulation.threads: auto");
}

} // namespace

JsonLine& containerJson(JsonLine& j, const ClearanceEstimate& fill, bool meshWalls) {
  return j.integer("n_max", fill.nMax)
      .number("fill_ratio", fill.fillRatio)
      .number("kappa", fill.kappa)
      .number("clearance_m", fill.clearance)
      .text("walls", meshWalls ? "mesh" : "analytic");
}

int bedSize(const Scenario& s) {
  int n = 0;
  for (const auto& g : s.particles) n += g.count;
  return n;
}

std::string describeThreads(const Scenario& s, int asked, int used) {
  char buf[256];
  if (used > 1)
    std::snprintf(buf, sizeof buf,
                  "%d threads (%s); contact forces summed per particle in a fixed order, so the numbers are "
                  "those of one thread",
                  used, threadSetting(s).c_str());
  else if (asked > 1)
    std::snprintf(buf, sizeof buf, "1 thread (%s): %d particles are below the %d from which threads pay off",
                  threadSetting(s).c_str(), bedSize(s), kParallelMinParticles);
  else
    std::snprintf(buf, sizeof buf, "1 thread (%s)", threadSetting(s).c_str());
  return buf;
}

} // namespace pdamp
