// `pdamp metrics SCENARIO.yaml SERIES.csv`: eta*, the loss factor and the effective mass of a container-force
// series recorded outside pdamp (another DEM code run on the same scene, an experiment), computed by the
// code `pdamp run` uses on its own series, over the scenario's measured window and at its time step.
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "core/Errors.h"
#include "results/JsonLine.h"
#include "scenarios/ForceSeries.h"
#include "scenarios/ScenarioLoader.h"

#include <cstdio>

namespace pdamp {

namespace {
constexpr const char* kUsage = "pdamp metrics SCENARIO.yaml SERIES.csv [--set KEY=VALUE]... [--json]";
} // namespace

int metricsCommand(const std::vector<std::string>& args) {
  CommandLine cli("pdamp metrics", "eta*, eta and m_eff of a container-force series recorded elsewhere, "
                                   "analysed over the scenario's measured window as pdamp run does.");
  cli.positional("scenario", "SCENARIO.yaml", "the scenario file");
  cli.positional("series", "SERIES.csv",
                 "the series: CSV time_s,bed_force_N[,velocity_m_s] at the scenario's dt from t = 0");
  std::vector<std::string> overrides;
  bool json = false;
  cli.repeated("--set", overrides, "KEY=VALUE", "override a scenario key by its dotted path (repeatable)");
  cli.flag("--json", json, "one JSON object on stdout");
  if (!cli.parse(args)) return 0;
  cli.count(2, 2, "scenario file and series file", kUsage);
  const std::string& scenario = cli.files()[0];
  const std::string& seriesFile = cli.files()[1];
  const Scenario s = loadScenarioFile(scenario, overrides);
  const ModelSetup model = makeModelSetup(s);
  const ForceSeries series = readForceSeries(seriesFile);
  const SeriesPointMetrics r = seriesMetrics(s, model, series);
  const DamperMetrics& d = r.window.metrics;
  if (json) {
    JsonLine j;
    j.number("frequency_hz", s.excitation.frequencyHz)
        .number("gamma", s.excitation.gamma)
        .number("amplitude_m", s.excitation.amplitude)
        .number("eta_star", d.etaStar)
        .number("loss_factor", d.lossFactor)
        .number("m_eff_ratio", d.mEffRatio)
        .number("m_eff_abs_ratio", d.mEffAbsRatio)
        .number("e_diss_cycle_J", d.eDissPerCycle)
        .number("p_diss_W", d.pDiss)
        .number("dt_s", r.timeStep.dt)
        .integer("measured_periods", r.measuredPeriods)
        .integer("first_step", r.firstStep)
        .integer("last_step", r.lastStep)
        .number("eta_star_drift", r.window.trend.relativeDrift)
        .integer("stationary", r.window.trend.stationary ? 1 : 0)
        .text("velocity", r.prescribedVelocity ? "prescribed" : "file");
    std::printf("%s\n", j.str().c_str());
    return 0;
  }
  std::printf("pdamp metrics: %s against %s (%s)\n", seriesFile.c_str(), s.name.c_str(), scenario.c_str());
  std::printf("  excitation: f = %.4g Hz, Gamma = %.4g, X = %.4g mm, V = %.4g m/s; window: steps %ld to %ld "
              "(%d periods), dt = %.6g s\n",
              s.excitation.frequencyHz, s.excitation.gamma, 1e3 * s.excitation.amplitude, r.speedAmplitude,
              r.firstStep, r.lastStep, r.measuredPeriods, r.timeStep.dt);
  std::printf("  velocity: %s\n", r.prescribedVelocity ? "the scenario's prescribed V cos(Omega t)"
                                                       : "the series' velocity_m_s column");
  std::printf("  reduced loss factor eta* = %.4f   loss factor eta = %.4f   m_eff/m_bed = %.4f "
              "(|M_eff|/m_bed = %.4f)\n",
              d.etaStar, d.lossFactor, d.mEffRatio, d.mEffAbsRatio);
  std::printf("  E_diss per cycle: %.5g J; eta* drift over the window %.3g %%%s\n", d.eDissPerCycle,
              100.0 * r.window.trend.relativeDrift,
              r.window.trend.stationary ? "" : " (not stationary: run more periods)");
  return 0;
}

} // namespace pdamp
