// `pdamp plot RESULTS.h5`: maps of a study over log frequency and log Gamma (the paper's Fig. 7: eta* with
// lines of constant stroke and the design rule's X_opt, the motion modes; Figs. 21/23: normal over friction
// dissipation), drawn by tools/pdamp_plots/maps.py with Debian's matplotlib. This file checks the arguments
// and the results file first, so that bad input gets pdamp's one-line errors, then runs the script.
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

PlotOptions parsePlot(const std::vector<std::string>& args) {
  PlotOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError("pdamp plot: " + a + " needs a value");
      return args[++i];
    };
    if (a == "--out-dir") {
      o.outDir = value();
      if (o.outDir.empty()) throw InputError("pdamp plot: --out-dir needs a folder, got ''");
    } else if (a == "--format") {
      o.format = oneOf(a, value(), {"png", "pdf", "both"});
    } else if (a == "--what") {
      o.what = oneOf(a, value(), {"etastar", "modes", "split", "all"});
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("pdamp plot: unknown option '" + a +
                       "'; allowed: --out-dir DIR, --format png|pdf|both, --what etastar|modes|split|all");
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      throw InputError("pdamp plot: more than one results file given ('" + o.file + "', '" + a + "')");
    }
  }
  if (o.file.empty())
    throw InputError(std::string("pdamp plot: no results file given (usage: ") + kUsage + ")");
  return o;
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
  PlotOptions o = parsePlot(args);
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
