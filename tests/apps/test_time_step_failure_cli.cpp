// A time step far too large, through the real `pdamp run`, for every normal law: pdamp's own detection must
// stop the run (exit 3, a numerical-error line that names the fix) before anything that reads as a complete
// result is written. dt = 40 us is about 1.3 contact times of the baseline's binding contact (t_c = 31.9 us
// at 0.755 m/s); docs/performance.md ("Stability limits") has where each law and integrator stops.
#include "results/ResultsReader.h"
#include "tests/apps/CliRun.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

TEST(TimeStepFailureCli, FarTooLargeStepIsStoppedForEveryLawWithTheFix) {
  const fs::path dir = fs::path(PDAMP_BINARY_DIR) / "test-time-step-failure";
  fs::create_directories(dir);
  const std::vector<std::vector<std::string>> laws = {
      {"--set", "contact.normal=gonthier"},
      {"--set", "contact.normal=liggghts-hertz", "--set", "contact.friction.model=history"},
      {"--set", "contact.normal=linear"}};
  for (const auto& law : laws) {
    for (const char* integrator : {"gear5", "verlet"}) {
      const std::string label = law[1] + " " + integrator;
      const fs::path out = dir / (law[1].substr(15) + "-" + integrator + ".h5");
      fs::remove(out);
      std::vector<std::string> args = {"run",   kBaseline,
                                       "--out", out.string(),
                                       "--set", "simulation.dt=4e-5",
                                       "--set", "simulation.periods=3",
                                       "--set", "simulation.discard_periods=1",
                                       "--set", std::string("simulation.integrator=") + integrator};
      args.insert(args.end(), law.begin(), law.end());
      const Outcome o = run(args, dir / "stderr.txt");
      EXPECT_EQ(o.exitCode, 3) << label << ": " << o.err;
      EXPECT_NE(o.err.find("pdamp: numerical failure:"), std::string::npos) << label << ": " << o.err;
      EXPECT_NE(o.err.find("dt: auto"), std::string::npos) << label << ": " << o.err;
      if (fs::exists(out)) {
        const ResultsReader r(out.string());
        EXPECT_FALSE(r.complete()) << label;
        EXPECT_TRUE(r.points().empty()) << label;
        EXPECT_EQ(r.info().status.rfind("failed: ", 0), 0u) << label << ": " << r.info().status;
      }
    }
  }
}

} // namespace
} // namespace pdamp
