// `pdamp show RESULTS.h5`: the header and one row per finished point of a results file
// (docs/results-file.md), or with --json one JSON object per point, keyed as `pdamp run --json`. A file whose
// run did not finish is shown with a loud INCOMPLETE line and exit code 4, so scripts never take it for a
// finished result.
#include "apps/pdamp/Commands.h"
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
  bool scenario = false;
};

ShowOptions parseShow(const std::vector<std::string>& args) {
  ShowOptions o;
  for (const std::string& a : args) {
    if (a == "--json")
      o.json = true;
    else if (a == "--scenario")
      o.scenario = true;
    else if (!a.empty() && a[0] == '-')
      throw InputError("pdamp show: unknown option '" + a + "'; allowed: --json, --scenario");
    else if (o.file.empty())
      o.file = a;
    else
      throw InputError("pdamp show: more than one results file given ('" + o.file + "', '" + a + "')");
  }
  if (o.file.empty()) throw InputError("pdamp show: no results file given (usage: pdamp show RESULTS.h5)");
  return o;
}

void printTable(const std::vector<PointRecord>& points) {
  int modeWidth = 4;
  for (const auto& p : points) modeWidth = std::max(modeWidth, static_cast<int>(p.motionMode.size()));
  std::printf("%4s %9s %7s %8s %7s %7s %11s %12s %11s %11s  %-*s %9s %10s %8s\n", "#", "f [Hz]", "Gamma",
              "X [mm]", "eta*", "eta", "m_eff/m_bed", "E_diss/cyc", "normal", "friction", modeWidth, "mode",
              "dt [s]", "steps", "wall [s]");
  std::printf("%4s %9s %7s %8s %7s %7s %11s %12s %11s %11s  %-*s %9s %10s %8s\n", "", "", "", "", "", "", "",
              "[J]", "[J]", "[J]", modeWidth, "", "", "", "");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PointRecord& p = points[i];
    std::printf("%4zu %9.4g %7.4g %8.4g %7.4f %7.4f %11.4f %12.5g %11.4g %11.4g  %-*s %9.3g %10lld %8.3g\n",
                i, p.frequencyHz, p.gamma, 1e3 * p.amplitude, p.etaStar, p.lossFactor, p.mEffRatio,
                p.eDissPerCycle, p.normalPerCycle, p.frictionPerCycle, modeWidth,
                p.motionMode.empty() ? "-" : p.motionMode.c_str(), p.dt, static_cast<long long>(p.steps),
                p.wallSeconds);
  }
}

} // namespace

int showCommand(const std::vector<std::string>& args) {
  const ShowOptions o = parseShow(args);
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
    for (const auto& p : points) std::printf("%s\n", pointJson(p).str().c_str());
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
