#pragma once
// A validated scenario: everything one `pdamp run` needs, in SI units, with nothing left to parse.
// scenarios/ScenarioLoader fills it from YAML; docs/scenario-reference.md lists the keys.
#include "containers/ContainerSpec.h"
#include "core/Gravity.h"
#include "core/Vec3.h"
#include "engine/contact/FrictionLaws.h"
#include "engine/contact/NormalLaws.h"
#include "engine/integrator/Integrator.h"
#include "engine/particles/Material.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pdamp {

struct ParticleGroupSpec {
  int count = 0;
  double radius = 0.0; // m
  std::string material;
};

struct FrictionSpec {
  FrictionModel model = FrictionModel::Sliding;
  double mu = 0.1;
  double tau = 1000.0; // tanh regularisation of paper Eq. (15) [s/m]
};

// How one material pair's coefficient of restitution is given.
struct RestitutionSpec {
  enum class Kind { Constant, Table, Thornton };
  Kind kind = Kind::Constant;
  double value = 0.8; // Constant: 0 < e < 1
  std::string table;  // Table: CSV path (resolved by the loader), columns speed_m_s,restitution,...
};

struct ContactSpec {
  NormalLaw normal = NormalLaw::Gonthier;
  // Linear law: the impact speed at which its contact time equals Hertz's [m/s]; empty: the largest
  // reference impact speed of the scenario's excitation points (2V + fall over one diameter).
  std::optional<double> referenceSpeed;
  RestitutionSpec restitution; // every pair not listed in pairRestitution
  // Per material pair, keyed by the two material names in alphabetical order ("AL6060", "S235").
  std::map<std::pair<std::string, std::string>, RestitutionSpec> pairRestitution;
  FrictionSpec friction;
};

struct ExcitationSpec {
  Vec3 direction = Vec3(1, 0, 0); // unit vector (normalised by the loader), lab frame
  double frequencyHz = 100.0;
  // Exactly one of the two is given in the file; the loader fills the other (Gamma = X Omega^2 / g0).
  double gamma = 10.0;
  double amplitude = 0.0; // X [m]
};

// One axis of a study (`sweep:`): a scenario key and the values it takes, or named variants that each set
// several keys. Every value is applied like `--set KEY=VALUE`, so it is validated like the file.
struct SweepValue {
  std::string label;                  // "x45", "[0, 0, -9.81]", or the variant's name
  std::vector<std::string> overrides; // KEY=VALUE (YAML flow text), one per key the value sets
  std::string json;                   // the value(s) as JSON, for the results' case parameters
};
struct SweepAxis {
  std::string key; // the dotted key, or "variants"
  int line = 0;    // where it is written
  std::vector<SweepValue> values;
};

struct SimulationSpec {
  int periods = 25;
  int discardPeriods = 5;
  int realisations = 1; // independently filled beds (seeds seed, seed + 1, ...) per excitation point
  IntegratorChoice integrator = IntegratorChoice::Gear5;
  // container_path: liggghts-wiggle moves the container as LIGGGHTS's `fix move/mesh wiggle` does, by its
  // velocity times dt per step, instead of exactly (ContainerPath::VelocitySteps): for side-by-side runs.
  bool liggghtsWiggle = false;
  std::optional<double> dt;     // empty: `dt: auto` or `dt: {steps_per_contact: N}`
  double stepsPerContact = 0.0; // > 0: dt = t_c / N from the auto rule's contact time (`dt` is then empty)
  // exact_laws: stop a point where the laws' stability caps withheld more than 1 % of its dissipation
  // (kCapDeficitFlag), instead of only flagging it.
  bool exactLaws = false;
  unsigned long seed = 1;
  // Threads of one point's step loop (beds of kParallelMinParticles and more only); 0: `auto`, the cores
  // left over by the points running at the same time (resolved by the study runner; 1 elsewhere).
  int threads = 0;
};

enum class FillMethod {
  Random,  // loose grid in a raised box, frictionless fall, tapping, the lid pressing down (default)
  Ordered, // ordered layers (square + hollow), densest; rows can wedge across the box
};

struct InitialStateSpec {
  std::string file; // empty: fill and settle; otherwise a particle-state CSV (path resolved by the loader)
  FillMethod fill = FillMethod::Random;
  // The direction, in the container's axes, the container is filled along (as if it stood on the wall this
  // points to while being filled); absent: gravity. The bed then settles under the scenario's gravity.
  std::optional<Vec3> fillDirection;
};

// What a run records besides the per-point results (key `output`): time series over the measured window and
// particle snapshots, both written to the results file.
enum class SnapshotTiming {
  None,
  Crossings, // the container's x = 0 crossings (every half period), the states the motion-mode classifier
             // sees
  PerPeriod, // snapshotsPerPeriod evenly spaced per period, the first T/N after the window starts
};

struct OutputSpec {
  bool series = false;   // container force, motion and the energy ledger, sampled over the measured window
  int seriesStride = 10; // every seriesStride-th step (1: every step)
  SnapshotTiming snapshots = SnapshotTiming::None;
  int snapshotsPerPeriod = 0; // PerPeriod only
};

struct Scenario {
  std::string name;
  std::string sourceFile; // where it was read from ("" for built programmatically)
  std::string text;       // the YAML text after --set overrides, for the record
  ContainerSpec container;
  std::vector<ParticleGroupSpec> particles;
  std::map<std::string, Material> materials;
  ContactSpec contact;
  ExcitationSpec excitation;          // the first point (the only one without grid or points)
  std::vector<ExcitationSpec> points; // every excitation point, in grid order (frequency fastest)
  std::vector<SweepAxis> sweep;       // study axes; empty: one case
  Vec3 gravity = Vec3(0, 0, -9.81);
  SimulationSpec simulation;
  InitialStateSpec initialState;
  OutputSpec output;
};

} // namespace pdamp
