// `pdamp plot RESULTS.h5`: maps of a study over log frequency and log Gamma (the paper's Fig. 7: eta* with
// lines of constant stroke and the design rule's X_opt, the motion modes; Figs. 21/23: normal over friction
// dissipation), drawn by tools/pdamp_plots/maps.py with Debian's matplotlib. This file checks the arguments
// and the results file first, so that bad input gets pdamp's one-line errors, then runs the script.
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "apps/pdamp/PlotScript.h"
#include "core/Errors.h"
#include "results/ResultsReader.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdamp {

namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "pdamp plot RESULTS.h5 [--out-dir DIR] [--format png|pdf|both] [--what etastar|modes|split|all]";

struct PlotOptions {
  std::string file;
  std::string outDir; // "" : beside the results file
  std::string format = "png";
  std::string what = "all";
};

std::string oneOf(const std::string& flag, const std::string& v, const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) {
    if (v == a) return v;
    list += (list.empty() ? "" : ", ") + a;
  }
  throw InputError("pdamp plot: " + flag + " needs one of " + list + ", got '" + v + "'");
}

// Parses the arguments; false when --help was asked for (printed).
bool parsePlot(const std::vector<std::string>& args, PlotOptions& o) {
  CommandLine cli("pdamp plot",
                  "Maps of a study over log frequency and log Gamma: eta* with strokes and X_opt, "
                  "motion modes, normal/friction split (Python matplotlib).");
  cli.positional("results", "RESULTS.h5", "the results file of a pdamp run");
  cli.value("--out-dir", o.outDir, "DIR", "where the pictures go (default: beside the results file)");
  cli.value("--format", o.format, "png|pdf|both", "picture format (default png)");
  cli.value("--what", o.what, "etastar|modes|split|all", "which maps (default all)");
  if (!cli.parse(args)) return false;
  cli.count(1, 1, "results file", kUsage);
  o.file = cli.files()[0];
  if (cli.app().count("--out-dir") > 0 && o.outDir.empty())
    throw InputError("pdamp plot: --out-dir needs a folder, got ''");
  oneOf("--format", o.format, {"png", "pdf", "both"});
  oneOf("--what", o.what, {"etastar", "modes", "split", "all"});
  return true;
}

// Checks that the file is a results file with points to draw, with the errors pdamp gives everywhere else.
void checkResults(const PlotOptions& o) {
  const ResultsReader r(o.file);
  if (r.points().empty())
    throw InputError(
        o.file, 0, "",
        "the file has no finished points to draw" +
            (r.complete() ? std::string() : "; its run did not finish (" + r.info().status + ")"));
}

} // namespace

int plotCommand(const std::vector<std::string>& args) {
  PlotOptions o;
  if (!parsePlot(args, o)) return 0;
  checkResults(o);
  if (o.outDir.empty()) {
    const fs::path parent = fs::path(o.file).parent_path();
    o.outDir = parent.empty() ? "." : parent.string();
  }
  std::error_code ec;
  if (!fs::is_directory(o.outDir, ec)) {
    fs::create_directories(o.outDir, ec);
    if (ec || !fs::is_directory(o.outDir))
      throw InputError(o.outDir, 0, "", "cannot create the folder for the maps (" + ec.message() + ")");
  }

  return runPlotScript("pdamp plot", "maps.py",
                       {o.file, "--out-dir", o.outDir, "--format", o.format, "--what", o.what});
}

} // namespace pdamp
