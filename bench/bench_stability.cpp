// Where the methods fail: for every integrator and normal law, the time step is stepped up as a fraction of
// the contact time t_c (t_c / N, N = 128 ... 1) until the run fails, for
//  - a binary impact (5 mm steel spheres at 1 m/s, e = 0.8, 0.5 and 0.36, the lowest e of the shipped e(v)
//    tables). Two limits: accuracy, the last N with the restitution within 0.01 of e (all three laws give
//    exactly e as dt -> 0; the automatic rule's 23 dbar/e is sized on this limit); stability, the last N
//    before e > 1 (energy gain), e < 0 or pdamp stopping the run (overlap beyond 5 % of R*, non-finite
//    state, an impact that does not end);
//  - the baseline point (scenarios/baseline.yaml: 58 spheres of 5 mm, 100 Hz, Gamma 10; 10 periods, 2
//    discarded, the settled bed prepared once per law). Accuracy: the last N whose energy ledger closes to
//    1 % (eta* of one short realisation scatters by about 10 % between time steps, as the trajectories
//    differ, so it is listed, not tested). Stability: the last N before pdamp stops the
//    run (overlap beyond 5 %, particle escaping, non-finite state); a run that completes with a ledger off by
//    more than 10 % (energy blow-up) is a bad result pdamp did not catch, and is reported as such.
// Each line says what happened; the last N that passed is the stability limit (docs/performance.md).
//
//   build/bench/bench_stability [impact|baseline|all]
#include "core/Errors.h"
#include "engine/particles/MaterialLibrary.h"
#include "engine/system/BinaryImpact.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace pdamp;

namespace {

const double kStepsPerContact[] = {128, 96, 64, 48, 32, 24, 20, 16, 12, 10, 8, 6, 5, 4, 3, 2.5, 2, 1.5, 1};

const char* integratorName(IntegratorChoice c) {
  return c == IntegratorChoice::Gear5 ? "gear5" : "verlet";
}

// What stopped a run, from pdamp's own message.
std::string detector(const std::string& what) {
  if (what.find("overlap") != std::string::npos) return "stopped: overlap > 5 %";
  if (what.find("non-finite") != std::string::npos) return "stopped: non-finite";
  if (what.find("left the") != std::string::npos || what.find("world") != std::string::npos)
    return "stopped: particle escaped";
  if (what.find("stuck") != std::string::npos) return "stopped: impact did not end";
  if (what.find("ledger") != std::string::npos) return "stopped: energy ledger";
  return "stopped: " + what.substr(0, 60);
}

void impacts() {
  std::printf("## binary impact, sphere-sphere r = 5 mm steel, 1 m/s\n");
  std::printf(
      "| integrator | law | e | accuracy limit N = t_c/dt (abs(e error) <= 0.01) | stability limit N | first "
      "unstable |\n|---|---|---|---|---|---|\n");
  for (auto integrator : {IntegratorChoice::Gear5, IntegratorChoice::VelocityVerlet}) {
    for (auto law : {NormalLaw::Gonthier, NormalLaw::LiggghtsHertz, NormalLaw::Linear}) {
      for (double e : {0.8, 0.5, 0.36}) {
        BinaryImpactSetup s;
        s.sphere = *builtinMaterial("S235");
        s.restitution = std::make_shared<ConstantRestitution>(e);
        s.speed = 1.0;
        s.law = law;
        s.integrator = integrator;
        const double tc = simulateBinaryImpact(s).lawContactTime;
        double accurate = 0.0, stable = 0.0;
        bool accuracyLost = false;
        std::string failure = "none down to N = 1";
        for (double n : kStepsPerContact) {
          s.dt = tc / n;
          std::string why;
          try {
            const BinaryImpactResult r = simulateBinaryImpact(s);
            char buf[96];
            if (r.restitution > 1.0 || r.restitution < 0.0) {
              std::snprintf(buf, sizeof buf, "e = %.3f", r.restitution);
              why = buf;
            } else if (std::abs(r.restitution - e) > 0.01) {
              accuracyLost = true;
            }
          } catch (const std::exception& x) {
            why = detector(x.what());
          }
          if (!why.empty()) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "N = %g: %s", n, why.c_str());
            failure = buf;
            break;
          }
          stable = n;
          if (!accuracyLost) accurate = n;
        }
        std::printf("| %s | %s | %.2g | %g | %g | %s |\n", integratorName(integrator), normalLawName(law), e,
                    accurate, stable, failure.c_str());
        std::fflush(stdout);
      }
    }
  }
}

void baseline() {
  std::printf("\n## baseline point (58 spheres of 5 mm, 100 Hz, Gamma 10), 10 periods\n");
  std::printf("| integrator | law | accuracy limit N = t_c/dt | first inaccurate | stability limit N | first "
              "unstable | eta* at N = 128 (range while accurate) |\n|---|---|---|---|---|---|---|\n");
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";
  const std::vector<std::vector<std::string>> laws = {
      {"contact.normal=gonthier"},
      {"contact.normal=liggghts-hertz", "contact.friction.model=history"},
      {"contact.normal=linear"}};
  for (const auto& law : laws) {
    std::vector<std::string> base = law;
    base.push_back("simulation.periods=10");
    base.push_back("simulation.discard_periods=2");
    const Scenario s0 = loadScenarioFile(file, base);
    const ModelSetup m0 = makeModelSetup(s0);
    const PreparedBed bed = prepareBed(s0, m0);
    const double tc = chooseTimeStep(s0, m0, s0.excitation).contactTime;
    std::printf("<!-- %s: t_c = %.4g s -->\n", normalLawName(m0.settings.normalLaw), tc);
    for (const char* integrator : {"gear5", "verlet"}) {
      double accurate = 0.0, stable = 0.0, etaRef = 0.0, etaMin = 1e300, etaMax = 0.0;
      std::string inaccurate = "-", failure = "none down to N = 1";
      for (double n : kStepsPerContact) {
        std::vector<std::string> o = base;
        o.push_back(std::string("simulation.integrator=") + integrator);
        char dt[64];
        std::snprintf(dt, sizeof dt, "simulation.dt=%.9g", tc / n);
        o.push_back(dt);
        const Scenario s = loadScenarioFile(file, o);
        const ModelSetup m = makeModelSetup(s);
        std::string bad, why;
        try {
          const PointResult r = simulatePoint(s, m, bed.state, s.excitation);
          if (n == kStepsPerContact[0]) etaRef = r.metrics.etaStar;
          if (r.ledgerResidualRatio < 0.01) {
            etaMin = std::min(etaMin, r.metrics.etaStar);
            etaMax = std::max(etaMax, r.metrics.etaStar);
          }
          char buf[128];
          if (!(r.ledgerResidualRatio < 0.1)) {
            std::snprintf(buf, sizeof buf, "completed with ledger residual %.0f %% (not caught)",
                          100.0 * r.ledgerResidualRatio);
            why = buf;
          } else if (!(r.ledgerResidualRatio < 0.01)) {
            std::snprintf(buf, sizeof buf, "ledger residual %.1f %%", 100.0 * r.ledgerResidualRatio);
            bad = buf;
          }
        } catch (const std::exception& x) {
          why = detector(x.what());
        }
        char buf[192];
        if (!why.empty()) {
          std::snprintf(buf, sizeof buf, "N = %g: %s", n, why.c_str());
          failure = buf;
          break;
        }
        if (!bad.empty() && inaccurate == "-") {
          std::snprintf(buf, sizeof buf, "N = %g: %s", n, bad.c_str());
          inaccurate = buf;
        }
        stable = n;
        if (inaccurate == "-") accurate = n;
      }
      std::printf("| %s | %s | %g | %s | %g | %s | %.3f (%.3f-%.3f) |\n", integrator,
                  normalLawName(m0.settings.normalLaw), accurate, inaccurate.c_str(), stable, failure.c_str(),
                  etaRef, etaMin, etaMax);
      std::fflush(stdout);
    }
  }
}

} // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "all";
  if (what == "impact" || what == "all") impacts();
  if (what == "baseline" || what == "all") baseline();
  return 0;
}
