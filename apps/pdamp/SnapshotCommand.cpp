// `pdamp snapshot RESULTS.h5`: a velocity picture of one particle snapshot (like the paper's Fig. 1), drawn
// by tools/pdamp_plots/snapshot.py with Debian's matplotlib. This file checks the results file and the point
// first, so that bad input gets pdamp's one-line errors, then runs the script.
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "apps/pdamp/PlotScript.h"
#include "core/Errors.h"
#include "results/ResultsReader.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdamp {

namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage = "pdamp snapshot RESULTS.h5 [--point K] [--crossing +|-] [--snapshot M] "
                               "[--relative|--absolute|--both] [--out FILE.png]";

struct SnapshotOptions {
  std::string file;
  std::size_t point = 0;
  std::string crossing; // "+", "-" or "" (default +)
  long snapshot = -1;   // -1: chosen by crossing
  std::string view = "both";
  std::string out;
};

std::size_t count(const std::string& flag, const std::string& v) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (v.empty() || ec != std::errc() || end != v.data() + v.size())
    throw InputError("pdamp snapshot: " + flag + " needs an integer >= 0, got '" + v + "'");
  return n;
}

// Parses the arguments; false when --help was asked for (printed).
bool parseSnapshot(const std::vector<std::string>& args, SnapshotOptions& o) {
  CommandLine cli("pdamp snapshot", "A velocity picture of one particle snapshot like the paper's Fig. 1 "
                                    "(Python matplotlib).");
  cli.positional("results", "RESULTS.h5", "the results file of a run with --snapshots");
  std::string point, snapshot;
  bool relative = false, absolute = false, both = false;
  cli.value("--point", point, "K", "the point of the file (default 0)");
  cli.value("--crossing", o.crossing, "+|-",
            "the last snapshot at an x = 0 crossing at +V or -V (default +)");
  cli.value("--snapshot", snapshot, "M", "the snapshot by its index instead of a crossing");
  cli.flag("--relative", relative, "only the velocity relative to the container");
  cli.flag("--absolute", absolute, "only the absolute velocity");
  cli.flag("--both", both, "both side by side (the default)");
  cli.value("--out", o.out, "FILE.png", "the picture (default RESULTS_pointK_plusV.png beside the file)");
  if (!cli.parse(args)) return false;
  cli.count(1, 1, "results file", kUsage);
  o.file = cli.files()[0];
  const CLI::App& app = cli.app();
  if (app.count("--point") > 0) o.point = count("--point", point);
  if (app.count("--crossing") > 0 && o.crossing != "+" && o.crossing != "-")
    throw InputError("pdamp snapshot: --crossing needs + (x = 0 at +V) or - (x = 0 at -V), got '" +
                     o.crossing + "'");
  if (app.count("--snapshot") > 0) o.snapshot = static_cast<long>(count("--snapshot", snapshot));
  // The last of --relative, --absolute, --both counts, as written.
  for (const CLI::Option* opt : app.parse_order()) {
    const std::string name = opt->get_name();
    if (name == "--relative" || name == "--absolute" || name == "--both") o.view = name.substr(2);
  }
  if (!o.crossing.empty() && o.snapshot >= 0)
    throw InputError("pdamp snapshot: give either --crossing or --snapshot, not both");
  return true;
}

// Checks what the picture needs, with the errors pdamp gives everywhere else (file, what is allowed).
void checkResults(const SnapshotOptions& o) {
  const ResultsReader r(o.file);
  const std::size_t points = r.points().size();
  if (o.point >= points)
    throw InputError(o.file, 0, "",
                     "no point " + std::to_string(o.point) + "; the file has " + std::to_string(points) +
                         " point(s)" +
                         (points > 0 ? " (--point 0 to " + std::to_string(points - 1) + ")" : "") +
                         (r.complete() ? "" : "; its run did not finish (" + r.info().status + ")"));
  const std::size_t snapshots = r.snapshotCount(o.point);
  if (snapshots == 0)
    throw InputError(o.file, 0, "",
                     "point " + std::to_string(o.point) +
                         " has no particle snapshots; record them with `pdamp run SCENARIO --snapshots "
                         "crossings` (or output.snapshots in the scenario)");
  if (o.snapshot >= 0 && static_cast<std::size_t>(o.snapshot) >= snapshots)
    throw InputError(o.file, 0, "",
                     "point " + std::to_string(o.point) + " has no snapshot " + std::to_string(o.snapshot) +
                         " (--snapshot 0 to " + std::to_string(snapshots - 1) + ")");
  if (!r.complete())
    std::fprintf(stderr, "pdamp snapshot: note: %s is incomplete (%s); drawing what it holds\n",
                 o.file.c_str(), r.info().status.c_str());
}

std::string defaultOut(const SnapshotOptions& o) {
  fs::path p(o.file);
  std::string stem = p.stem().string() + "_point" + std::to_string(o.point);
  stem +=
      o.snapshot >= 0 ? "_snapshot" + std::to_string(o.snapshot) : (o.crossing == "-" ? "_minusV" : "_plusV");
  return (p.parent_path() / (stem + ".png")).string();
}

} // namespace

int snapshotCommand(const std::vector<std::string>& args) {
  SnapshotOptions o;
  if (!parseSnapshot(args, o)) return 0;
  checkResults(o);
  if (o.out.empty()) o.out = defaultOut(o);
  std::error_code ec;
  const fs::path outDir = fs::path(o.out).parent_path();
  if (!outDir.empty() && !fs::is_directory(outDir, ec))
    throw InputError(o.out, 0, "",
                     "cannot write the picture: the folder '" + outDir.string() + "' does not exist");

  std::vector<std::string> scriptArgs{o.file,  "--point", std::to_string(o.point), "--view", o.view,
                                      "--out", o.out};
  if (o.snapshot >= 0) {
    scriptArgs.insert(scriptArgs.end(), {"--snapshot", std::to_string(o.snapshot)});
  } else {
    scriptArgs.insert(scriptArgs.end(), {"--crossing", o.crossing.empty() ? "+" : o.crossing});
  }
  return runPlotScript("pdamp snapshot", "snapshot.py", scriptArgs);
}

} // namespace pdamp
