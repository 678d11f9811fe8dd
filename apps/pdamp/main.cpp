// pdamp: simulate and analyse particle dampers. One small file per subcommand; this one only dispatches
// and turns pdamp's errors into one clear line and a non-zero exit.
#include "apps/pdamp/Commands.h"
#include "core/Errors.h"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

void usage(std::FILE* out) {
  std::fputs(
      "usage: pdamp <command> [options]\n"
      "  run SCENARIO.yaml [--json] [--set KEY=VALUE]... [--export-state FILE] [--out FILE.h5]\n"
      "      simulate the scenario's excitation point; prints a summary (or JSON lines)\n"
      "      [--series] [--snapshots none|crossings|N]  also record time series, particle snapshots\n"
      "  snapshot RESULTS.h5 [--point K] [--crossing +|-] [--snapshot M] [--relative|--absolute|--both]\n"
      "           [--out FILE.png]  velocity picture of a particle snapshot (Python matplotlib)\n"
      "  plot RESULTS.h5 [--out-dir DIR] [--format png|pdf|both] [--what etastar|modes|split|all]\n"
      "      maps over f and Gamma: eta* with strokes and X_opt, motion modes, normal/friction split\n"
      "  collide --pair sphere-sphere|sphere-wall --material NAME [--wall-material NAME]\n"
      "          --radius R --restitution E --speed V [--integrator gear5|verlet] [--dt DT] [--json]\n"
      "      one binary impact with the run's contact code: measured restitution and contact time\n"
      "  cor --sphere S235 --radius R --against S235|AL6060|rigid --velocities LO:HI:N --out FILE.csv\n"
      "      [--refinement F]  restitution e(v) by the axisymmetric impact FEA\n"
      "  design SCENARIO.yaml [--n-max N] [--frequency-hz F] [--set KEY=VALUE]... [--json]\n"
      "      bouncing-bed design rule: clearance, optimal stroke, loss at the optimum, eta* against stroke\n"
      "  mesh export SCENARIO.yaml OUT.stl [--units m|mm|in] [--ascii] [--outward] [--lab] [--set "
      "KEY=VALUE]...\n"
      "      write the container the scenario builds (container frame; --lab: as it sits in the lab)\n"
      "  metrics SCENARIO.yaml SERIES.csv [--set KEY=VALUE]... [--json]\n"
      "      eta*, eta and m_eff of a container-force series from elsewhere, analysed as pdamp run does\n"
      "  liggghts SCENARIO.yaml OUT_DIR [--state STATE.csv] [--set KEY=VALUE]...\n"
      "      write a LIGGGHTS input deck of the scenario's point, started from the particle state\n",
      out);
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage(args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "run") return pdamp::runCommand(args);
    if (cmd == "snapshot") return pdamp::snapshotCommand(args);
    if (cmd == "plot") return pdamp::plotCommand(args);
    if (cmd == "collide") return pdamp::collideCommand(args);
    if (cmd == "cor") return pdamp::corCommand(args);
    if (cmd == "show") return pdamp::showCommand(args);
    if (cmd == "design") return pdamp::designCommand(args);
    if (cmd == "mesh") return pdamp::meshCommand(args);
    if (cmd == "metrics") return pdamp::metricsCommand(args);
    if (cmd == "liggghts") return pdamp::liggghtsCommand(args);
    std::fprintf(stderr, "pdamp: unknown command '%s'\n", cmd.c_str());
    usage(stderr);
    return 2;
  } catch (const pdamp::InputError& e) {
    std::fprintf(stderr, "pdamp: input error: %s\n", e.what());
    return 2;
  } catch (const pdamp::NumericalError& e) {
    std::fprintf(stderr, "pdamp: numerical failure: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdamp: error: %s\n", e.what());
    return 1;
  }
}
