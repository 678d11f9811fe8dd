// `pdamp design`: the bouncing-bed design rule (paper Eqs. 18-21) for a scenario's container and bed:
// relative clearance, optimal stroke, the loss at the optimum and eta* against the stroke.
#include "analysis/BouncingBed.h"
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "containers/Capacity.h"
#include "core/Errors.h"
#include "core/Harmonic.h"
#include "results/JsonLine.h"
#include "results/ResultsReader.h"
#include "scenarios/ScenarioLoader.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace pdamp {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr const char* kUsage = "pdamp design SCENARIO.yaml [--n-max N] [--frequency-hz F] [--set "
                               "KEY=VALUE]... [--results FILE.h5] [--json]";

struct DesignOptions {
  std::string scenario;
  std::optional<int> nMax;
  std::optional<double> frequencyHz;
  std::vector<std::string> overrides;
  std::string results; // a simulated map of this scenario: its optimal stroke beside the predicted one
  bool json = false;
};

// The simulated bouncing-bed optimum of a map: the point of highest eta* among those classified bouncing bed
// (or a transition nearest it); if the classifier found none, among the points whose stroke is at least
// X_opt / 2, where the lump model applies at all.
struct SimulatedOptimum {
  bool found = false;
  PointRecord point;
  std::string selection;
};

SimulatedOptimum simulatedOptimum(const std::string& path, double xOpt) {
  const ResultsReader r(path);
  SimulatedOptimum best;
  for (int pass = 0; pass < 2 && !best.found; ++pass) {
    for (const PointRecord& p : r.points()) {
      const bool bouncing = p.motionMode == "bouncing-bed" ||
                            (p.motionMode == "transition" &&
                             p.motionModeMetrics.find("\"nearest\": \"bouncing-bed\"") != std::string::npos);
      const bool eligible = pass == 0 ? bouncing : p.amplitude >= 0.5 * xOpt;
      if (eligible && (!best.found || p.etaStar > best.point.etaStar)) {
        best.found = true;
        best.point = p;
      }
    }
    best.selection =
        pass == 0 ? "bouncing-bed points" : "points with X >= X_opt/2 (no bouncing bed classified)";
  }
  return best;
}

int parseCount(const std::string& flag, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v <= 0 || v > INT_MAX)
    throw InputError("pdamp design: " + flag + " must be a whole number > 0, got '" + text + "'");
  return static_cast<int>(v);
}

double parsePositive(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v <= 0.0)
    throw InputError("pdamp design: " + flag + " must be a number > 0, got '" + text + "'");
  return v;
}

// Parses the arguments; false when --help was asked for (printed).
bool parseDesign(const std::vector<std::string>& args, DesignOptions& o) {
  CommandLine cli("pdamp design",
                  "The bouncing-bed design rule (paper Eqs. 18-21) for a scenario's container "
                  "and bed: clearance, optimal stroke, the loss at the optimum and eta* "
                  "against the stroke.");
  cli.positional("scenario", "SCENARIO.yaml", "the scenario file");
  std::string nMax, frequency;
  cli.value("--n-max", nMax, "N", "the container's capacity N_max (default: its ordered-layer fill)");
  cli.value("--frequency-hz", frequency, "F", "the frequency for V_opt, Gamma_opt and the energies");
  cli.repeated("--set", o.overrides, "KEY=VALUE", "override a scenario key by its dotted path (repeatable)");
  cli.value("--results", o.results, "FILE.h5",
            "a simulated map of this scenario: its optimal stroke beside the predicted one");
  cli.flag("--json", o.json, "one JSON object on stdout");
  if (!cli.parse(args)) return false;
  cli.count(1, 1, "scenario file", kUsage);
  o.scenario = cli.files()[0];
  if (cli.app().count("--n-max") > 0) o.nMax = parseCount("--n-max", nMax);
  if (cli.app().count("--frequency-hz") > 0) o.frequencyHz = parsePositive("--frequency-hz", frequency);
  return true;
}

double maxRadius(const Scenario& s) {
  double r = 0.0;
  for (const auto& g : s.particles) r = std::max(r, g.radius);
  return r;
}

// N_max when --n-max is not given: the container's capacity for the largest radius from the densest fill
// pdamp reaches there (containers/Capacity.h, the ordered layers), an upper bound for a random bed.
constexpr const char* kCapacitySource = "ordered-layer fill capacity of the container";

struct StrokeRow {
  double stroke, ratio, gamma;
  std::optional<double> etaStar, eCycle;
};

StrokeRow strokeRow(double stroke, const BouncingBedDesign& d, double bedMass) {
  StrokeRow r{stroke, stroke / d.xOpt, gammaFromStroke(stroke, d.omega), {}, {}};
  r.etaStar = bouncingBedEtaStar(stroke, d.clearance);
  r.eCycle = bouncingBedEnergyPerCycle(stroke, d.frequencyHz, d.clearance, bedMass);
  return r;
}

std::string rowJson(const StrokeRow& r) {
  const double nan = std::nan("");
  JsonLine j;
  j.number("x_m", r.stroke).number("x_over_x_opt", r.ratio).number("gamma", r.gamma);
  j.number("eta_star", r.etaStar.value_or(nan)).number("e_cycle_J", r.eCycle.value_or(nan));
  return j.str();
}

} // namespace

int designCommand(const std::vector<std::string>& args) {
  DesignOptions o;
  if (!parseDesign(args, o)) return 0;
  const Scenario s = loadScenarioFile(o.scenario, o.overrides);

  const auto container = makeContainer(s.container, s.sourceFile);
  // Directions in the container's axes (a rotated container sees gravity and the drive rotated).
  const Vec3 gravity = s.container.orientation.transpose() * s.gravity;
  const Vec3 down = downDirection(gravity);
  const Vec3 drive = s.container.orientation.transpose() * s.excitation.direction;
  int axis = 0;
  drive.cwiseAbs().maxCoeff(&axis);
  const double length = container->innerLength(drive);
  BouncingBedInput in;
  for (const auto& g : s.particles) {
    in.n += g.count;
    in.bedMass +=
        g.count * 4.0 / 3.0 * kPi * g.radius * g.radius * g.radius * s.materials.at(g.material).density;
  }
  in.length = length;
  in.nMax = o.nMax ? *o.nMax : capacity(*container, maxRadius(s), down);
  const std::string nMaxSource = o.nMax ? "--n-max" : kCapacitySource;
  if (in.nMax <= 0)
    throw InputError(s.sourceFile, 0, "particles",
                     "the container holds no sphere of the largest radius (N_max = 0); give --n-max N");
  if (in.n > in.nMax)
    throw InputError(s.sourceFile, 0, "particles",
                     "the bed has N = " + std::to_string(in.n) +
                         " particles but N_max = " + std::to_string(in.nMax) + " (" + nMaxSource +
                         "): kappa = 1 - N/N_max would be negative; reduce the count or check --n-max");
  const double frequencyHz = o.frequencyHz ? *o.frequencyHz : s.excitation.frequencyHz;
  const BouncingBedDesign d = designBouncingBed(in, frequencyHz);

  std::vector<StrokeRow> rows;
  std::optional<StrokeRow> scenarioRow;
  if (d.clearance > 0.0) {
    for (double ratio : {1.0, 1.25, 1.5, 2.0, 3.0, 5.0})
      rows.push_back(strokeRow(ratio * d.xOpt, d, in.bedMass));
    // The scenario's own stroke; meaningful only at the scenario's frequency (eta* is not, it needs X/h).
    scenarioRow = strokeRow(s.excitation.amplitude, d, in.bedMass);
  }
  const char axisName = "xyz"[axis];
  const SimulatedOptimum sim = o.results.empty() ? SimulatedOptimum{} : simulatedOptimum(o.results, d.xOpt);
  if (!o.results.empty() && !sim.found)
    throw InputError(o.results, 0, "", "the results file has no point to compare with (empty map?)");

  if (o.json) {
    JsonLine j;
    j.text("scenario", s.name).integer("n", in.n).integer("n_max", in.nMax).text("n_max_source", nMaxSource);
    j.text("axis", std::string(1, axisName)).number("length_m", in.length).number("bed_mass_kg", in.bedMass);
    j.number("fill_ratio", d.fillRatio).number("kappa", d.kappa).number("clearance_m", d.clearance);
    j.number("x_opt_m", d.xOpt).number("frequency_hz", d.frequencyHz).number("v_opt_m_s", d.vOpt);
    j.number("gamma_opt", d.gammaOpt).number("e_cycle_max_J", d.eCycleMax).number("p_diss_max_W", d.pDissMax);
    j.number("eta_star_max", d.etaStarMax);
    j.raw("scenario_stroke", scenarioRow ? rowJson(*scenarioRow) : "null");
    std::string arr;
    for (const auto& r : rows) arr += (arr.empty() ? "" : ",") + rowJson(r);
    j.raw("strokes", "[" + arr + "]");
    if (sim.found)
      j.number("x_opt_simulated_m", sim.point.amplitude)
          .number("x_opt_simulated_ratio", sim.point.amplitude / d.xOpt)
          .number("eta_star_simulated_max", sim.point.etaStar)
          .number("frequency_hz_simulated_max", sim.point.frequencyHz)
          .number("gamma_simulated_max", sim.point.gamma)
          .text("simulated_selection", sim.selection);
    std::printf("%s\n", j.str().c_str());
    return 0;
  }

  std::printf("pdamp design: %s (%s), bouncing-bed rule (paper Eqs. 18-21)\n", s.name.c_str(),
              o.scenario.c_str());
  std::printf("  bed: N = %d particles, m_bed = %.4g kg\n", in.n, in.bedMass);
  std::printf("  container: L = %.4g mm along %c; N_max = %d (%s)\n", 1e3 * in.length, axisName, in.nMax,
              nMaxSource.c_str());
  std::printf("  fill ratio N/N_max = %.4f   relative clearance kappa = 1 - N/N_max = %.4f   (Eq. 21)\n",
              d.fillRatio, d.kappa);
  std::printf("  clearance h = kappa L = %.4g mm   optimal stroke X_opt = h/pi = %.4g mm   (Eq. 18)\n",
              1e3 * d.clearance, 1e3 * d.xOpt);
  if (d.clearance <= 0.0) {
    std::printf("  no clearance: the bed fills the container, so there is no bouncing-bed optimum\n");
    return 0;
  }
  std::printf("  at f = %.4g Hz: V_opt = %.4g m/s, Gamma_opt = %.4g, E_cycle,max = 4 m_bed V_opt^2 = %.4g J "
              "(Eq. 19), P_diss = %.4g W, eta* = 4/pi = %.4f\n",
              d.frequencyHz, d.vOpt, d.gammaOpt, d.eCycleMax, d.pDissMax, d.etaStarMax);
  std::printf(
      "  predicted eta* against the stroke (Eq. 20; eta* depends on X/h only, E_cycle and Gamma are at "
      "f = %.4g Hz):\n",
      d.frequencyHz);
  std::printf("    %10s %8s %8s %8s %12s\n", "X [mm]", "X/X_opt", "Gamma", "eta*", "E_cycle [J]");
  auto print = [](const StrokeRow& r, const char* note) {
    if (r.etaStar)
      std::printf("    %10.4g %8.3f %8.3g %8.3f %12.4g%s\n", 1e3 * r.stroke, r.ratio, r.gamma, *r.etaStar,
                  *r.eCycle, note);
    else
      std::printf("    %10.4g %8.3f %8.3g %8s %12s%s\n", 1e3 * r.stroke, r.ratio, r.gamma, "-", "-", note);
  };
  for (const auto& r : rows) print(r, "");
  if (scenarioRow) {
    const bool sameFrequency = std::abs(d.frequencyHz - s.excitation.frequencyHz) <= 1e-12 * d.frequencyHz;
    print(*scenarioRow,
          sameFrequency ? "  <- the scenario's stroke" : "  <- the scenario's stroke (at f above)");
    if (!scenarioRow->etaStar)
      std::printf(
          "  the scenario's stroke is below X_opt: the lump model does not apply there (the bed spreads "
          "and dissipates little)\n");
  }
  if (sim.found)
    std::printf(
        "  simulated (%s): eta* peaks at %.4f at f = %.4g Hz, Gamma = %.4g, stroke X = %.4g mm = %.2f "
        "X_opt (%s)\n",
        o.results.c_str(), sim.point.etaStar, sim.point.frequencyHz, sim.point.gamma,
        1e3 * sim.point.amplitude, sim.point.amplitude / d.xOpt, sim.selection.c_str());
  if (s.gravity.norm() > 0.0 && std::abs(s.excitation.direction.dot(s.gravity.normalized())) > 0.5)
    std::printf(
        "  note: the shaking axis is along gravity; the rule assumes zero gravity and is rougher here\n");
  std::printf(
      "  assumptions: zero gravity, the bed as one lump, perfectly inelastic wall impacts, h from the fill "
      "ratio; see docs/design-rule.md\n");
  return 0;
}

} // namespace pdamp
