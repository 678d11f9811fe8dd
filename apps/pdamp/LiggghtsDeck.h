#pragma once
// A LIGGGHTS (3.8, Debian's package) input deck for one excitation point of a scenario: the same container
// surface moved by `fix move/mesh wiggle`, the same materials, constant restitution and friction under
// `pair_style gran model hertz tangential history`, the same dt, and the same start state (the bed
// co-moving with the container at t = 0, as simulatePoint starts it), all periods in one `run` (move/mesh
// restarts its clock at every run) after one step of the mesh alone, so that the run's set-up sees the
// mesh's velocity. The mesh's clock goes on from that step: the main run's step j is pdamp's time
// (j + 1) dt, and the particles start from pdamp's state after its first step. The container's force on
// the bed along the excitation is the variable `bedforce` = minus the force `fix mesh/surface/stress`
// reports (that of the particles on the mesh).
#include "engine/system/BedState.h"
#include "engine/system/TimeStepRule.h"
#include "scenarios/ModelSetup.h"

#include <string>
#include <vector>

namespace pdamp {

struct LiggghtsDeck {
  std::string input;              // the input script
  std::string data;               // the read_data file: box, atom types, atoms, velocities
  std::string meshFile;           // file name the script reads the container from (written by the caller)
  std::string dataFile;           // file name the script reads the particles from
  std::string forceFile;          // file name the script writes the per-step bed force to (when record = 1)
  TimeStepChoice timeStep;        //
  long totalSteps = 0;            // periods x steps per period, in the one run
  long recordFromStep = 0;        // first step written to the force file (the last discarded one)
  std::vector<std::string> notes; // what differs from the pdamp run, or what to watch
};

// Throws InputError for what the deck cannot express (checkLiggghtsScene, which it calls first): a
// restitution that is not constant, a container whose pdamp walls are analytic but curved (its mesh would be
// a tessellation), more than one excitation point.
void checkLiggghtsScene(const Scenario& s, const ModelSetup& m);
LiggghtsDeck liggghtsDeck(const Scenario& s, const ModelSetup& m, const BedState& bed);

} // namespace pdamp
