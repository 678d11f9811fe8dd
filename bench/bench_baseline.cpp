// Whole-point benchmark of the paper's validation case (scenarios/baseline.yaml): wall time, steps, us per
// step, ns per particle-step and per contact evaluation; median of 5 runs, for `dt: auto` and for a fixed
// dt = 1e-6 s; then analytic against mesh walls; then the scene of the LIGGGHTS comparison
// (bench/peers/liggghts/baseline_liggghts.yaml: liggghts-hertz with its history friction, velocity Verlet) at
// its three points, interleaved. The settled bed is prepared once and excluded from the timings (a sweep
// reuses it too).
//
//   build/bench/bench_baseline [runs] [peer [F]]
// `peer` runs the LIGGGHTS scene alone, `peer F` its point at F Hz alone (for profiling one point).
#include "scenarios/BedPreparation.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace pdamp;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void benchmark(const char* label, const std::vector<std::string>& overrides, int runs) {
  const Scenario s = loadScenarioFile(std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml", overrides);
  const ModelSetup m = makeModelSetup(s);
  const PreparedBed bed = prepareBed(s, m);
  std::vector<double> wall, perStep, perParticleStep, perContact;
  PointResult last;
  for (int k = 0; k < runs; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    last = simulatePoint(s, m, bed.state, s.excitation);
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    wall.push_back(w);
    perStep.push_back(1e6 * w / static_cast<double>(last.steps));
    perParticleStep.push_back(1e9 * w /
                              (static_cast<double>(last.steps) * static_cast<double>(bed.state.size())));
    perContact.push_back(1e9 * w / static_cast<double>(last.contactEvaluations));
  }
  std::printf("%-10s dt %.4g s, %ld steps, %.1f contact evaluations per step: wall %.3f s, %.3f us/step, "
              "%.1f ns/particle-step, %.1f ns/contact (median of %d; min wall %.3f s)\n",
              label, last.timeStep.dt, last.steps,
              static_cast<double>(last.contactEvaluations) / static_cast<double>(last.steps), median(wall),
              median(perStep), median(perParticleStep), median(perContact), runs,
              *std::min_element(wall.begin(), wall.end()));
}

// The same point with analytic walls and with the box as a 12-triangle mesh (walls: mesh), from the same bed,
// the two interleaved run by run so that machine load hits both alike; the ratio of the medians.
void wallsRatio(int runs) {
  const Scenario s = loadScenarioFile(std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml", {});
  const ModelSetup analytic = makeModelSetup(s);
  ModelSetup meshed = analytic;
  meshed.walls = analytic.container->walls(WallMode::Mesh);
  const PreparedBed bed = prepareBed(s, analytic);
  std::vector<double> a, b;
  double etaA = 0, etaB = 0;
  for (int k = 0; k < runs; ++k) {
    for (int which = 0; which < 2; ++which) {
      const auto t0 = std::chrono::steady_clock::now();
      const PointResult r = simulatePoint(s, which == 0 ? analytic : meshed, bed.state, s.excitation);
      const double us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                        static_cast<double>(r.steps);
      (which == 0 ? a : b).push_back(us);
      (which == 0 ? etaA : etaB) = r.metrics.etaStar;
    }
  }
  std::printf("walls      analytic %.3f us/step, mesh %.3f us/step: mesh / analytic = %.2f (median of %d "
              "interleaved runs; eta* %.4f and %.4f)\n",
              median(a), median(b), median(b) / median(a), runs, etaA, etaB);
}

// The LIGGGHTS comparison's scene (liggghts-hertz, history friction) at the three points of
// bench/peers/liggghts/run.sh, from one settled bed (seed 1), the points interleaved run by run. pdamp's side
// of the comparison is this whole point (the CLI adds start-up and the results file).
void peerScene(int runs, const std::string& only) {
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/bench/peers/liggghts/baseline_liggghts.yaml";
  struct Point {
    const char* f;
    const char* gamma;
    std::vector<double> us;
    PointResult last;
  };
  std::vector<Point> points = {{"40", "1", {}, {}}, {"60", "15", {}, {}}, {"100", "10", {}, {}}};
  if (!only.empty()) std::erase_if(points, [&](const Point& p) { return only != p.f; });
  const Scenario first = loadScenarioFile(file, {});
  const ModelSetup m = makeModelSetup(first);
  const PreparedBed bed = prepareBed(first, m);
  for (int k = 0; k < runs; ++k) {
    for (Point& p : points) {
      const Scenario s = loadScenarioFile(
          file, {std::string("excitation.frequency_hz=") + p.f, std::string("excitation.gamma=") + p.gamma});
      const auto t0 = std::chrono::steady_clock::now();
      p.last = simulatePoint(s, m, bed.state, s.excitation);
      const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      p.us.push_back(1e6 * w / static_cast<double>(p.last.steps));
    }
  }
  for (const Point& p : points)
    std::printf("peer       %3s Hz, Gamma %2s: liggghts-hertz + history, verlet, %ld steps, %.1f contact "
                "evaluations per step: %.3f us/step, %.1f ns/contact (median of %d interleaved runs)\n",
                p.f, p.gamma, p.last.steps,
                static_cast<double>(p.last.contactEvaluations) / static_cast<double>(p.last.steps),
                median(p.us),
                1e3 * median(p.us) * static_cast<double>(p.last.steps) /
                    static_cast<double>(p.last.contactEvaluations),
                runs);
}

} // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  // "peer [F]" runs the LIGGGHTS scene alone, or its point at F Hz alone (for profiling it).
  const bool peerOnly = argc > 2 && std::string(argv[2]) == "peer";
  const std::string peerPoint = peerOnly && argc > 3 ? argv[3] : "";
  if (!peerOnly) {
    benchmark("dt auto", {}, runs);
    benchmark("dt 1e-6", {"simulation.dt=1e-6"}, runs);
    wallsRatio(runs);
  }
  peerScene(runs, peerPoint);
  return 0;
}
