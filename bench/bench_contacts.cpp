// The contact loop on a frozen bed: the LIGGGHTS comparison's scene (bench/peers/liggghts/
// baseline_liggghts.yaml, seed 1) shaken for a few periods at one of its points, its state captured in the
// container frame, then stepped with dt = 1e-12 s, so that every step meets the same contacts: the cost
// per step and per contact evaluation of the force loop, without the bed's evolution, which makes two
// builds of a changed contact law or data layout comparable even when they part after a few periods.
// Median of `runs`.
//
//   build/bench/bench_contacts [runs] [F Gamma] [steps] [state.csv]
// With a state file (StateFile.h) the frozen state is read from it if it exists, else computed and written
// to it: builds whose contact loop is altered for a measurement (and would shake the bed differently) then
// time the same contacts.
#include "scenarios/BedPreparation.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/StateFile.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

using namespace pdamp;

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string f = argc > 3 ? argv[2] : "40", gamma = argc > 3 ? argv[3] : "1";
  const long steps = argc > 4 ? std::atol(argv[4]) : 200000;
  const std::string file = std::string(PDAMP_SOURCE_DIR) + "/bench/peers/liggghts/baseline_liggghts.yaml";
  const std::string stateFile = argc > 5 ? argv[5] : "";
  std::vector<std::string> overrides = {"excitation.frequency_hz=" + f, "excitation.gamma=" + gamma};
  const bool reuse = !stateFile.empty() && std::ifstream(stateFile).good();
  // A saved state is read as the scenario's initial state (StateFile.h), with the loader's checks.
  if (reuse) overrides.push_back("initial_state.file=" + stateFile);
  const Scenario s = loadScenarioFile(file, overrides);
  const ModelSetup m = makeModelSetup(s);
  const TimeStepChoice dt = chooseTimeStep(s, m, s.excitation);
  const PreparedBed bed = prepareBed(s, m);
  BedState frozen = bed.state;
  if (!reuse) {
    // The settled bed shaken for two periods of the point, then its state relative to the container.
    DemSystem shaken = pointSystem(m, bed.state, s.excitation, dt.dt, 1);
    shaken.run(std::lround(2.0 / (s.excitation.frequencyHz * dt.dt)));
    const Vec3& c = shaken.containerPosition(); // the scenario's container path, not always the sine's
    const Vec3 vc = shaken.motion().velocity(shaken.time());
    for (std::size_t i = 0; i < frozen.size(); ++i) {
      frozen.x[i] = shaken.particles().x[i] - c;
      frozen.v[i] = shaken.particles().v[i] - vc;
      frozen.w[i] = shaken.particles().w[i];
    }
    if (!stateFile.empty()) writeStateFile(stateFile, frozen); // 17 digits: read back exactly
  }

  std::vector<double> ns;
  long evaluations = 0;
  for (int k = 0; k < runs; ++k) {
    DemSystem sys = pointSystem(m, frozen, s.excitation, 1e-12, 1);
    const auto t0 = std::chrono::steady_clock::now();
    sys.run(steps);
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ns.push_back(1e9 * w / static_cast<double>(steps));
    evaluations = sys.contactEvaluations();
  }
  std::sort(ns.begin(), ns.end());
  const double perStep = ns[ns.size() / 2];
  const double perStepContacts = static_cast<double>(evaluations) / static_cast<double>(steps + 1);
  std::printf("frozen bed at %s Hz, Gamma %s (after 2 periods): %zu spheres, %.1f contact evaluations per "
              "step: %.1f ns/step, %.2f ns/contact (median of %d runs of %ld steps; min %.1f ns/step)\n",
              f.c_str(), gamma.c_str(), frozen.size(), perStepContacts, perStep, perStep / perStepContacts,
              runs, steps, ns.front());
}
