// `pdamp snapshot RESULTS.h5`: a velocity picture of one particle snapshot (like the paper's Fig. 1), drawn
// by tools/pdamp_plots/snapshot.py with Debian's matplotlib. This file checks the results file and the point
// first, so that bad input gets pdamp's one-line errors, then runs the script.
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

SnapshotOptions parseSnapshot(const std::vector<std::string>& args) {
  SnapshotOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError("pdamp snapshot: " + a + " needs a value");
      return args[++i];
    };
    if (a == "--point") {
      o.point = count(a, value());
    } else if (a == "--crossing") {
      o.crossing = value();
      if (o.crossing != "+" && o.crossing != "-")
        throw InputError("pdamp snapshot: --crossing needs + (x = 0 at +V) or - (x = 0 at -V), got '" +
                         o.crossing + "'");
    } else if (a == "--snapshot") {
      o.snapshot = static_cast<long>(count(a, value()));
    } else if (a == "--relative" || a == "--absolute" || a == "--both") {
      o.view = a.substr(2);
    } else if (a == "--out") {
      o.out = value();
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("pdamp snapshot: unknown option '" + a +
                       "'; allowed: --point K, --crossing +|-, --snapshot M, --relative, --absolute, --both, "
                       "--out FILE.png");
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      throw InputError("pdamp snapshot: more than one results file given ('" + o.file + "', '" + a + "')");
    }
  }
  if (o.file.empty())
    throw InputError(std::string("pdamp snapshot: no results file given (usage: ") + kUsage + ")");
  if (!o.crossing.empty() && o.snapshot >= 0)
    throw InputError("pdamp snapshot: give either --crossing or --snapshot, not both");
  return o;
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
  SnapshotOptions o = parseSnapshot(args);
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
