// Cost per particle-step and per contact from 58 to 10^5 spheres, one thread; and one against two threads
// from 550 on, interleaved run by run.
//
// Every bed is the baseline's: spheres of 5 mm (S235) in an AL6060 box, shaken along x at 100 Hz with
// Gamma = 10, Gear5, sliding friction mu = 0.1, dt auto. The box grows with N so that the fill ratio stays
// the baseline's (58 spheres in the 4 cm cube, 47.4 %), in two ways:
//   cube: edge 0.04 m (N / 58)^(1/3): the bed deepens with N, so its weight presses it together and each
//         sphere has more contacts (4.3 per particle at 10^5 against 2.5 at 550);
//   flat: 0.04 m high, 0.04 m (N / 58)^(1/2) wide and long: the box grows only normal to gravity, so the bed
//         keeps the baseline's depth, layers and contacts per particle.
// A 10^5 bed cannot be
// poured and settled to rest in reasonable time, so every bed is placed on the ordered layers
// (geometry/LatticeFill, seed 1) and settles under gravity for a fixed, short time with the settling
// drag on (kSettleTime); it is shaken from there: a warm-up, then a fixed number of timed steps.
//
//   build/bench/bench_scaling [runs] [maxN] [threads] [minN] [cube|flat|both]
//
// runs (default 5): timed runs per size, each a fresh DemSystem from the same settled bed; medians printed.
// maxN (default 100000), minN (default 58): the range of beds. threads (default 2): the parallel count
// compared with one thread at the sizes >= 550, each run interleaved with a single-thread one; 1 skips it.
// The last argument picks the box (default both: the cube table, then the flat one).
#include "geometry/LatticeFill.h"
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
#include <utility>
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

enum class Shape { Cube, Flat };

struct Bed {
  Scenario scenario;
  ModelSetup model;
  BedState state;
  Vec3 size = Vec3::Zero();
  double fill = 0, prepareSeconds = 0;
};

Bed prepare(int n, Shape shape) {
  const Vec3 box = shape == Shape::Cube ? Vec3::Constant(0.04 * std::cbrt(n / 58.0))
                                        : Vec3(0.04 * std::sqrt(n / 58.0), 0.04 * std::sqrt(n / 58.0), 0.04);
  char size[96], particles[128];
  std::snprintf(size, sizeof size, "container.size=[%.9g, %.9g, %.9g]", box.x(), box.y(), box.z());
  std::snprintf(particles, sizeof particles, "particles=[{count: %d, radius: 0.005, material: S235}]", n);
  const Scenario scenario = loadScenarioFile(std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml",
                                             {size, particles, "initial_state.fill=ordered"});
  Bed b{scenario, makeModelSetup(scenario), BedState{}, box, 0.0, 0.0};
  const double r = 0.005;
  b.fill = n * (4.0 / 3.0) * M_PI * r * r * r / box.prod();
  const auto t0 = std::chrono::steady_clock::now();
  const LatticeFillResult sites = latticeFill(0.5 * box, r, n, Vec3(0, 0, -1), 1);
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

// One table: every size from minN to maxN in one box shape. Returns ns per particle-step at 10^5 / at 550.
double table(Shape shape, int runs, int minN, int maxN, int threads) {
  constexpr long kWarmup = 100;
  std::printf("%s box, %d runs per size, load average %.2f at start\n",
              shape == Shape::Cube ? "cube" : "flat (0.04 m high)", runs, loadAverage());
  // Every bed first (with its first, untimed run, for the peak RSS), then the timed runs round-robin over the
  // sizes, so that load on the machine that comes and goes hits all sizes alike and their ratios hold.
  struct Size {
    Size(int count, Bed b) : n(count), bed(std::move(b)) {}
    int n;
    Bed bed;
    long steps = 0;
    bool compare = false;
    double rss = 0;
    std::vector<double> ps, pc, us, many;
    Timing last;
  };
  std::vector<Size> sizes;
  for (int n : {58, 550, 10000, 100000}) {
    if (n > maxN) break;
    if (n < minN) continue;
    resetPeakRss();
    Size z(n, prepare(n, shape));
    z.steps = timedSteps(n);
    // From 550 on, each single-thread run is followed by one on `threads`.
    z.compare = threads >= 2 && n >= 550;
    timeSteps(z.bed, 1, kWarmup, std::min(z.steps, 100L));
    z.rss = peakRssMb();
    sizes.push_back(std::move(z));
  }
  for (int k = 0; k < runs; ++k) {
    for (Size& z : sizes) {
      const double n = z.n;
      z.last = timeSteps(z.bed, 1, kWarmup, z.steps);
      z.ps.push_back(1e9 * z.last.seconds / (static_cast<double>(z.last.steps) * n));
      z.pc.push_back(1e9 * z.last.seconds / static_cast<double>(z.last.contacts));
      z.us.push_back(1e6 * z.last.seconds / static_cast<double>(z.last.steps));
      if (z.compare)
        z.many.push_back(1e9 * timeSteps(z.bed, threads, kWarmup, z.steps).seconds /
                         (static_cast<double>(z.steps) * n));
    }
  }
  std::printf("%8s %16s %6s %7s %8s %9s %8s %10s %11s %10s %8s\n", "N", "box mm", "fill", "prep s", "steps",
              "rebuilds", "c/part", "ns/p-step", "ns/contact", "us/step", "RSS MB");
  for (const Size& z : sizes) {
    const Bed& b = z.bed;
    const double contactsPerParticle =
        static_cast<double>(z.last.contacts) / (static_cast<double>(z.last.steps) * z.n);
    char box[32];
    std::snprintf(box, sizeof box, "%.0fx%.0fx%.0f", 1e3 * b.size.x(), 1e3 * b.size.y(), 1e3 * b.size.z());
    std::printf("%8d %16s %6.3f %7.1f %8ld %9ld %8.2f %10.1f %11.1f %10.1f %8.0f\n", z.n, box, b.fill,
                b.prepareSeconds, z.steps, z.last.rebuilds, contactsPerParticle, median(z.ps), median(z.pc),
                median(z.us), z.rss);
    if (z.compare)
      std::printf("%8s %d threads: %.1f ns/particle-step, speed-up %.2f over 1 thread (medians of %d "
                  "interleaved runs)\n",
                  "", threads, median(z.many), median(z.ps) / median(z.many), runs);
  }
  double ratio = 0.0;
  const auto at550 = std::find_if(sizes.begin(), sizes.end(), [](const Size& z) { return z.n == 550; });
  if (at550 != sizes.end() && sizes.back().n > 550) {
    ratio = median(sizes.back().ps) / median(at550->ps);
    std::printf(
        "ns per particle-step at %d / at 550: %.2f (target <= 1.5 from 550 to 10^5); per contact %.2f; "
        "load average %.2f at the end\n",
        sizes.back().n, ratio, median(sizes.back().pc) / median(at550->pc), loadAverage());
  }
  std::fflush(stdout);
  return ratio;
}

} // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int maxN = argc > 2 ? std::atoi(argv[2]) : 100000;
  const int threads = argc > 3 ? std::max(1, std::atoi(argv[3])) : 2;
  const int minN = argc > 4 ? std::atoi(argv[4]) : 58;
  const std::string which = argc > 5 ? argv[5] : "both";
  if (which != "cube" && which != "flat" && which != "both") {
    std::fprintf(stderr, "bench_scaling: the box is cube, flat or both, not %s\n", which.c_str());
    return 2;
  }
  std::printf("bench_scaling: load average %.2f at start\n", loadAverage());
  if (which != "flat") table(Shape::Cube, runs, minN, maxN, threads);
  if (which != "cube") table(Shape::Flat, runs, minN, maxN, threads);
  return 0;
}
