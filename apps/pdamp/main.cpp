// pdamp: simulate and analyse particle dampers. One small file per subcommand (each parses its own options
// with CLI11, apps/pdamp/CommandLine.h); this one dispatches, answers --version and help, and turns pdamp's
// errors into one clear line and a non-zero exit.
#include "apps/pdamp/Commands.h"
#include "core/Errors.h"

#include <array>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

using Command = int (*)(const std::vector<std::string>&);

struct NamedCommand {
  const char* name;
  Command run;
};

constexpr std::array kCommands{
    NamedCommand{"run", pdamp::runCommand},           NamedCommand{"show", pdamp::showCommand},
    NamedCommand{"snapshot", pdamp::snapshotCommand}, NamedCommand{"plot", pdamp::plotCommand},
    NamedCommand{"design", pdamp::designCommand},     NamedCommand{"mesh", pdamp::meshCommand},
    NamedCommand{"metrics", pdamp::metricsCommand},   NamedCommand{"liggghts", pdamp::liggghtsCommand},
    NamedCommand{"collide", pdamp::collideCommand},   NamedCommand{"cor", pdamp::corCommand},
};

// Every command with every option; `pdamp COMMAND --help` says what each option does.
void usage(std::FILE* out) {
  std::fputs(
      "usage: pdamp <command> [options]      (pdamp help COMMAND, pdamp COMMAND --help: one line per "
      "option)\n"
      "  run SCENARIO.yaml [--json] [--set KEY=VALUE]... [--export-state FILE] [--out FILE.h5]\n"
      "      [--series] [--snapshots none|crossings|N] [--threads N] [--fresh]\n"
      "      simulate the scenario's point or study; prints a summary (or JSON lines), saves a results file\n"
      "  show RESULTS.h5 [--json] [--csv] [--scenario]\n"
      "      header, status and one row per finished point of a results file (exit 4 if incomplete)\n"
      "  snapshot RESULTS.h5 [--point K] [--crossing +|-] [--snapshot M] [--relative|--absolute|--both]\n"
      "      [--out FILE.png]  velocity picture of a particle snapshot (Python matplotlib)\n"
      "  plot RESULTS.h5 [--out-dir DIR] [--format png|pdf|both] [--what etastar|modes|split|all]\n"
      "      maps over f and Gamma: eta* with strokes and X_opt, motion modes, normal/friction split\n"
      "  design SCENARIO.yaml [--n-max N] [--frequency-hz F] [--set KEY=VALUE]... [--results FILE.h5] "
      "[--json]\n"
      "      bouncing-bed design rule: clearance, optimal stroke, loss at the optimum, eta* against stroke;\n"
      "      --results: the optimum of a simulated map beside the predicted one\n"
      "  mesh export SCENARIO.yaml OUT.stl [--units m|mm|in] [--ascii] [--outward] [--lab] [--set "
      "KEY=VALUE]...\n"
      "      write the container the scenario builds (container frame; --lab: as it sits in the lab)\n"
      "  metrics SCENARIO.yaml SERIES.csv [--set KEY=VALUE]... [--json]\n"
      "      eta*, eta and m_eff of a container-force series from elsewhere, analysed as pdamp run does\n"
      "  liggghts SCENARIO.yaml OUT_DIR [--state STATE.csv] [--set KEY=VALUE]...\n"
      "      write a LIGGGHTS input deck of the scenario's point, started from the particle state\n"
      "  collide [--pair sphere-sphere|sphere-wall] [--material NAME] [--wall-material NAME] [--radius R]\n"
      "      [--restitution E] [--speed V] [--integrator gear5|verlet] [--dt DT] [--json]\n"
      "      one binary impact with the run's contact code: measured restitution and contact time\n"
      "  cor --out FILE.csv [--sphere NAME] [--radius R] [--against NAME|rigid] [--velocities "
      "LO:HI:N|V1,V2,...]\n"
      "      [--refinement F]  restitution e(v) by the axisymmetric impact FEA\n"
      "  help [COMMAND]   this text, or a command's options\n"
      "  --version        pdamp's version and the git commit it was built from\n"
      "exit codes: 0 success, 2 bad input, 3 numerical failure, 4 (show) incomplete results file, 1 other\n",
      out);
}

Command find(const std::string& name) {
  for (const NamedCommand& c : kCommands)
    if (name == c.name) return c.run;
  return nullptr;
}

int unknownCommand(const std::string& name) {
  std::fprintf(stderr, "pdamp: unknown command '%s'\n", name.c_str());
  usage(stderr);
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage(stderr);
    return 2;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  if (cmd == "--version" || cmd == "-V" || cmd == "version") {
    std::printf("pdamp %s (git commit %s)\n", PDAMP_VERSION, PDAMP_GIT_COMMIT);
    return 0;
  }
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      if (args.empty()) {
        usage(stdout);
        return 0;
      }
      if (const Command c = find(args[0])) return c({"--help"});
      return unknownCommand(args[0]);
    }
    if (const Command c = find(cmd)) return c(args);
    return unknownCommand(cmd);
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
