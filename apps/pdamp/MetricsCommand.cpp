// `pdamp metrics SCENARIO.yaml SERIES.csv`: eta*, the loss factor and the effective mass of a container-force
// series recorded outside pdamp (another DEM code run on the same scene, an experiment), computed by the
// code `pdamp run` uses on its own series, over the scenario's measured window and at its time step.
#include "apps/pdamp/Commands.h"
#include "core/Errors.h"
#include "results/JsonLine.h"
#include "scenarios/ForceSeries.h"
#include "scenarios/ScenarioLoader.h"

#include <cstdio>

namespace pdamp {

namespace {
constexpr const char* kUsage = "usage: pdamp metrics SCENARIO.yaml SERIES.csv [--set KEY=VALUE]... [--json]";
} // namespace

int metricsCommand(const std::vector<std::string>& args) {
  std::string scenario, seriesFile;
  std::vector<std::string> overrides;
  bool json = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json")
      json = true;
    else if (a == "--set") {
      if (i + 1 >= args.size()) throw InputError("pdamp metrics: --set needs KEY=VALUE");
      overrides.push_back(args[++i]);
    } else if (!a.empty() && a[0] == '-')
      throw InputError("pdamp metrics: unknown option '" + a + "'; " + kUsage);
    else if (scenario.empty())
      scenario = a;
    else if (seriesFile.empty())
      seriesFile = a;
    else
      throw InputError(std::string("pdamp metrics: too many arguments; ") + kUsage);
  }
  if (seriesFile.empty()) throw InputError(std::string("pdamp metrics: ") + kUsage);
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
