// `pdamp show RESULTS.h5`: the header and one row per finished point of a results file
// (docs/results-file.md) with its case and realisation, or with --json one JSON object per point, keyed as
// `pdamp run --json` for a study (its place in the study included), or with --csv a table. A file whose
// run did not finish is shown with a loud INCOMPLETE line and exit code 4, so scripts never take it for a
// finished result.
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "apps/pdamp/PointsCsv.h"
#include "core/Errors.h"
#include "results/PointJson.h"
#include "results/ResultsReader.h"

#include <algorithm>
#include <cstdio>

namespace pdamp {

namespace {

constexpr int kIncompleteExit = 4;

struct ShowOptions {
  std::string file;
  bool json = false;
  bool csv = false;
  bool scenario = false;
};

// Parses the arguments; false when --help was asked for (printed).
bool parseShow(const std::vector<std::string>& args, ShowOptions& o) {
  CommandLine cli("pdamp show", "Print a results file: header, status and one row per finished point; exit 4 "
                                "when its run did not finish.");
  cli.positional("results", "RESULTS.h5", "the results file of a pdamp run (docs/results-file.md)");
  cli.flag("--json", o.json, "one JSON object per point on stdout, keyed as pdamp run --json");
  cli.flag("--csv", o.csv, "a CSV table on stdout: every field of a point, a column per swept key");
  cli.flag("--scenario", o.scenario, "print the scenario text the run was made from");
  if (!cli.parse(args)) return false;
  cli.count(1, 1, "results file", "pdamp show RESULTS.h5");
  o.file = cli.files()[0];
  if (int(o.json) + int(o.csv) + int(o.scenario) > 1)
    throw InputError("pdamp show: give one of --json, --csv and --scenario");
  return true;
}

// One row per point; a study's rows also say which case (its swept values) and realisation they are.
void printTable(const std::vector<PointRecord>& points) {
  int modeWidth = 4;
  bool cases = false, realisations = false;
  for (const auto& p : points) {
    modeWidth = std::max(modeWidth, static_cast<int>(p.motionMode.size()));
    cases = cases || !p.caseLabel.empty();
    realisations = realisations || p.realisation != 0;
  }
  const char* head = "%4s %9s %7s %8s %7s %7s %11s %12s %11s %11s  %-*s %9s %10s %8s";
  std::printf(head, "#", "f [Hz]", "Gamma", "X [mm]", "eta*", "eta", "m_eff/m_bed", "E_diss/cyc", "normal",
              "friction", modeWidth, "mode", "dt [s]", "steps", "wall [s]");
  std::printf("%s%s\n", realisations ? " real." : "", cases ? "  case" : "");
  std::printf(head, "", "", "", "", "", "", "", "[J]", "[J]", "[J]", modeWidth, "", "", "", "");
  std::printf("\n");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PointRecord& p = points[i];
    std::printf("%4zu %9.4g %7.4g %8.4g %7.4f %7.4f %11.4f %12.5g %11.4g %11.4g  %-*s %9.3g %10lld %8.3g", i,
                p.frequencyHz, p.gamma, 1e3 * p.amplitude, p.etaStar, p.lossFactor, p.mEffRatio,
                p.eDissPerCycle, p.normalPerCycle, p.frictionPerCycle, modeWidth,
                p.motionMode.empty() ? "-" : p.motionMode.c_str(), p.dt, static_cast<long long>(p.steps),
                p.wallSeconds);
    if (realisations) std::printf(" %5lld", static_cast<long long>(p.realisation));
    if (cases) std::printf("  %s", p.caseLabel.empty() ? "-" : p.caseLabel.c_str());
    std::printf("\n");
  }
}

} // namespace

int showCommand(const std::vector<std::string>& args) {
  ShowOptions o;
  if (!parseShow(args, o)) return 0;
  const ResultsReader r(o.file);
  const ResultsInfo& info = r.info();
  // Rows are stored in the order points finished; show them in study order.
  std::vector<PointRecord> points = r.points();
  std::stable_sort(points.begin(), points.end(),
                   [](const PointRecord& a, const PointRecord& b) { return a.itemId < b.itemId; });
  const std::string incomplete = "INCOMPLETE: the run did not finish (status: " +
                                 (info.status.empty() ? std::string("unknown") : info.status) + "); " +
                                 std::to_string(points.size()) + " finished point" +
                                 (points.size() == 1 ? "" : "s") + " shown";

  if (o.scenario) {
    std::fputs(info.scenarioText.c_str(), stdout);
    if (!info.scenarioText.empty() && info.scenarioText.back() != '\n') std::fputc('\n', stdout);
    if (!info.complete) std::fprintf(stderr, "pdamp show: %s: %s\n", o.file.c_str(), incomplete.c_str());
    return info.complete ? 0 : kIncompleteExit;
  }
  if (o.json) {
    // stdout stays one JSON object per line; the warning goes to stderr.
    if (!info.complete) std::fprintf(stderr, "pdamp show: %s: %s\n", o.file.c_str(), incomplete.c_str());
    for (const auto& p : points) {
      JsonLine j = pointJson(p);
      std::printf("%s\n", studyPlaceJson(j, p).str().c_str());
    }
    return info.complete ? 0 : kIncompleteExit;
  }
  if (o.csv) {
    if (!info.complete) std::fprintf(stderr, "pdamp show: %s: %s\n", o.file.c_str(), incomplete.c_str());
    writePointsCsv(stdout, points);
    return info.complete ? 0 : kIncompleteExit;
  }

  std::printf("pdamp show: %s\n", o.file.c_str());
  if (!info.complete) std::printf("%s\n", incomplete.c_str());
  std::printf("  scenario: %s", info.scenarioName.c_str());
  if (!info.scenarioFile.empty()) std::printf(" (%s)", info.scenarioFile.c_str());
  std::printf("\n  written by pdamp %s, %s format version %d, created %s",
              info.programVersion.empty() ? "(unknown version)" : info.programVersion.c_str(),
              info.format.c_str(), info.formatVersion, info.createdUtc.c_str());
  if (!info.finishedUtc.empty()) std::printf(", closed %s", info.finishedUtc.c_str());
  std::printf("\n  status: %s, %zu point%s\n", info.status.c_str(), points.size(),
              points.size() == 1 ? "" : "s");
  if (!points.empty()) {
    std::printf("\n");
    printTable(points);
  }
  if (!info.complete) std::printf("\n%s\n", incomplete.c_str());
  return info.complete ? 0 : kIncompleteExit;
}

} // namespace pdamp
