// Cost per particle-step and per contact from 58 to 10^5 spheres, one thread; and one against two threads
// from 550 on, interleaved run by run.
//
// Every bed is the baseline's: spheres of 5 mm (S235) in an AL6060 cube, shaken along x at 100 Hz with
// Gamma = 10, Gear5, sliding friction mu = 0.1, dt auto. The cube grows with N so that the fill ratio stays
// the baseline's (58 spheres in the 4 cm cube, 47.4 %): edge 0.04 m (N / 58)^(1/3). A 10^5 bed cannot be
// poured and settled to rest in reasonable time, so every bed is placed on the ordered layers
// (engine/system/LatticeFill, seed 1) and settles under gravity for a fixed, short time with the settling
// drag on (kSettleTime); it is shaken from there: a warm-up, then a fixed number of timed steps.
//
//   build/bench/bench_scaling [runs] [maxN] [threads] [minN]
//
// runs (default 5): timed runs per size, each a fresh DemSystem from the same settled bed; medians printed.
// maxN (default 100000), minN (default 58): the range of beds. threads (default 2): the parallel count
// compared with one thread at the sizes >= 550, each run interleaved with a single-thread one; 1 skips it.
#include "engine/system/LatticeFill.h"
#include "engine/system/Settler.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/ScenarioLoader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

using namespace pdamp;

namespace {

constexpr double kSettleTime = 1e-3; // s of settling after the lattice fill (629 steps)

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Peak resident set of this process since the last resetPeakRss() [MB] (Linux: VmHWM, reset through
// /proc/self/clear_refs).
void resetPeakRss() {
  std::ofstream("/proc/self/clear_refs") << "5";
}
double peakRssMb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(1 << 12, '\n');
  }
  return 0.0;
}

struct Bed {
  Scenario scenario;
  ModelSetup model;
  BedState state;
  double edge = 0, fill = 0, prepareSeconds = 0;
};

Bed prepare(int n) {
  const double edge = 0.04 * std::cbrt(n / 58.0);
  char size[96], particles[128];
  std::snprintf(size, sizeof size, "container.size=[%.9g, %.9g, %.9g]", edge, edge, edge);
  std::snprintf(particles, sizeof particles, "particles=[{count: %d, radius: 0.005, material: S235}]", n);
  const Scenario scenario = loadScenarioFile(std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml",
                                             {size, particles, "initial_state.fill=ordered"});
  Bed b{scenario, makeModelSetup(scenario), BedState{}, edge, 0.0, 0.0};
  const double r = 0.005;
  b.fill = n * (4.0 / 3.0) * M_PI * r * r * r / (b.edge * b.edge * b.edge);
  const auto t0 = std::chrono::steady_clock::now();
  const LatticeFillResult sites = latticeFill(Vec3::Constant(0.5 * b.edge), r, n, Vec3(0, 0, -1), 1);
  BedState placed;
  const double rho = b.scenario.materials.at("S235").density;
  for (const Vec3& x : sites.sites) placed.add(r, rho, 0, x);
  DemSettings settle = b.model.settings;
  settle.dt = chooseTimeStep(b.scenario, b.model, b.scenario.excitation).dt;
  settle.settlingDrag = 20.0;
  settle.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); // large beds only
  b.state = shakeBed(placed, b.model.table, b.model.walls, settle, SineMotion(), kSettleTime);
  for (auto& v : b.state.v) v.setZero();
  for (auto& w : b.state.w) w.setZero();
  b.prepareSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

// About 2·10^6 particle-steps per run, and at least 500 steps (the neighbour list is rebuilt a few times).
long timedSteps(int n) {
  return std::max(500L, 2000000L / n);
}

struct Timing {
  double seconds = 0;
  long steps = 0, contacts = 0, rebuilds = 0;
};

// A fresh DemSystem from the bed, as a point run builds it, `warmup` steps, then `steps` timed steps.
Timing timeSteps(const Bed& b, int threads, long warmup, long steps) {
  const Scenario& s = b.scenario;
  const double omega = 2.0 * M_PI * s.excitation.frequencyHz;
  const SineMotion motion(b.model.toContainer(s.excitation.direction), s.excitation.amplitude, omega);
  DemSettings settings = b.model.settings;
  settings.dt = chooseTimeStep(s, b.model, s.excitation).dt;
  settings.threads = threads;
  settings.parallelMinParticles = 0; // the comparison asks for the threads at every size it runs
  DemSystem sys(toParticleSet(b.state, motion.position(0.0), motion.velocity(0.0)), b.model.table,
                b.model.walls, motion, settings);
  sys.run(warmup);
  const long c0 = sys.contactEvaluations(), r0 = sys.broadphaseRebuilds();
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(steps);
  Timing t;
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.steps = steps;
  t.contacts = sys.contactEvaluations() - c0;
  t.rebuilds = sys.broadphaseRebuilds() - r0;
  return t;
}

double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  in >> l;
  return l;
}

} // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int maxN = argc > 2 ? std::atoi(argv[2]) : 100000;
  const int threads = argc > 3 ? std::max(1, std::atoi(argv[3])) : 2;
  const int minN = argc > 4 ? std::atoi(argv[4]) : 58;
  constexpr long kWarmup = 100;
  std::printf("bench_scaling: %d runs per size, load average %.2f at start\n", runs, loadAverage());
  std::printf("%8s %8s %6s %7s %8s %9s %8s %10s %11s %10s %8s\n", "N", "edge mm", "fill", "prep s", "steps",
              "rebuilds", "c/part", "ns/p-step", "ns/contact", "us/step", "RSS MB");
  std::vector<double> perParticleStep;
  std::vector<int> sizes;
  for (int n : {58, 550, 10000, 100000}) {
    if (n > maxN) break;
    if (n < minN) continue;
    resetPeakRss();
    const Bed b = prepare(n);
    const long steps = timedSteps(n);
    // From 550 on, each single-thread run is followed by one on `threads` (interleaved, so that other load on
    // the machine hits both alike).
    const bool compare = threads >= 2 && n >= 550;
    std::vector<double> ps, pc, us, many;
    Timing last;
    for (int k = 0; k < runs; ++k) {
      last = timeSteps(b, 1, kWarmup, steps);
      ps.push_back(1e9 * last.seconds / (static_cast<double>(last.steps) * n));
      pc.push_back(1e9 * last.seconds / static_cast<double>(last.contacts));
      us.push_back(1e6 * last.seconds / static_cast<double>(last.steps));
      if (compare)
        many.push_back(1e9 * timeSteps(b, threads, kWarmup, steps).seconds /
                       (static_cast<double>(steps) * n));
    }
    const double contactsPerParticle =
        static_cast<double>(last.contacts) / (static_cast<double>(last.steps) * n);
    std::printf("%8d %8.1f %6.3f %7.1f %8ld %9ld %8.2f %10.1f %11.1f %10.1f %8.0f\n", n, 1e3 * b.edge, b.fill,
                b.prepareSeconds, steps, last.rebuilds, contactsPerParticle, median(ps), median(pc),
                median(us), peakRssMb());
    std::fflush(stdout);
    if (compare)
      std::printf(
          "%8s %d threads: %.1f ns/particle-step, speed-up %.2f over 1 thread (medians of %d interleaved "
          "runs; load average %.2f)\n",
          "", threads, median(many), median(ps) / median(many), runs, loadAverage());
    perParticleStep.push_back(median(ps));
    sizes.push_back(n);
  }
  if (sizes.size() >= 2 && sizes[1] == 550) {
    const double at550 = perParticleStep[1];
    std::printf("ns per particle-step at %d / at %d: %.2f (target <= 1.5 from 550 to 10^5)\n", sizes.back(),
                sizes[1], perParticleStep.back() / at550);
  }

  return 0;
}
