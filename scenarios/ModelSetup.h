#pragma once
// Turns a validated Scenario into the engine's objects: materials and pair table, walls, settings, and the
// time-step choice. Every choice that "models no more than the scene needs" is described for the summary.
#include "containers/Container.h"
#include "engine/system/DemSystem.h"
#include "engine/system/TimeStepRule.h"
#include "scenarios/Scenario.h"

#include <map>
#include <string>
#include <vector>

namespace pdamp {

struct ModelSetup {
  std::vector<Material> particleMaterials; // index = ParticleSet::material
  std::map<std::string, int> materialIndex;
  PairTable table;
  std::shared_ptr<const Container> container;
  ContainerWalls walls; // what the run uses (analytic or mesh), container frame
  Mat3 orientation;     // container axes -> lab
  DemSettings settings; // dt not yet set; gravity in the container frame
  // A lab-frame direction (gravity, the drive) in the container's axes, where pdamp simulates.
  Vec3 toContainer(const Vec3& lab) const { return orientation.transpose() * lab; }
  double bedMass = 0.0;
  double maxRadius = 0.0;
  std::vector<std::shared_ptr<const RestitutionModel>> restitutionModels; // one per pair of materials
  std::vector<std::string> choices;                                       // human-readable model choices
};

ModelSetup makeModelSetup(const Scenario& s);

// Contacts that can occur in the scene (every pair of particle groups, and each group against the wall).
std::vector<ContactCandidate> contactCandidates(const Scenario& s, const ModelSetup& m);

// The heaviest Gonthier damping (dbar/e) any contact of the scene can ask for at impact speeds up to vMax;
// it sizes the auto time step (with e(v) tables the low restitution of much faster impacts would otherwise
// shrink it needlessly).
double maxDampingFactor(const ModelSetup& m, double vMax);

// The step for one excitation point: `dt: auto` or the given dt, snapped to whole steps per period.
TimeStepChoice chooseTimeStep(const Scenario& s, const ModelSetup& m, const ExcitationSpec& e);

} // namespace pdamp
