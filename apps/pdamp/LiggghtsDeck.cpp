#include "apps/pdamp/LiggghtsDeck.h"

#include "core/Errors.h"
#include "core/Harmonic.h"
#include "scenarios/PointSimulation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pdamp {

namespace {

// The shortest decimal that reads back as the same double (0.3, not 0.29999999999999999).
std::string g17(double v) {
  char buf[64];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string vec(const Vec3& v) {
  return g17(v.x()) + " " + g17(v.y()) + " " + g17(v.z());
}

double pairRestitution(const Scenario& s, const std::string& a, const std::string& b) {
  const auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  const auto it = s.contact.pairRestitution.find(key);
  const RestitutionSpec& r = it != s.contact.pairRestitution.end() ? it->second : s.contact.restitution;
  if (r.kind != RestitutionSpec::Kind::Constant)
    throw InputError(
        s.sourceFile, 0, "contact.restitution",
        "LIGGGHTS's hertz model takes a constant coefficient of restitution per pair of materials; "
        "the pair " +
            key.first + "-" + key.second +
            " has a speed-dependent one (table or thornton); give a number, e.g. "
            "--set contact.restitution=0.8");
  return r.value;
}

} // namespace

void checkLiggghtsScene(const Scenario& s, const ModelSetup& m) {
  if (s.points.size() > 1)
    throw InputError(s.sourceFile, 0, "excitation",
                     "a LIGGGHTS deck is one excitation point, but the scenario has " +
                         std::to_string(s.points.size()) +
                         "; pick one with --set excitation.frequency_hz=F --set excitation.gamma=G");
  const bool flatBox = s.container.shape == "box" && s.container.layers.count == 0;
  if (!flatBox && !m.walls.isMesh())
    throw InputError(
        s.sourceFile, 0, "container.walls",
        "LIGGGHTS sees the container as a triangle mesh; pdamp's analytic walls of this " +
            s.container.shape +
            " are not that mesh; set container.walls: mesh so both codes use the same triangles");
  // Every pair that can touch must have a constant restitution.
  for (const auto& [a, ia] : m.materialIndex) {
    pairRestitution(s, a, s.container.material);
    for (const auto& [b, ib] : m.materialIndex) pairRestitution(s, a, b);
  }
}

LiggghtsDeck liggghtsDeck(const Scenario& s, const ModelSetup& m, const BedState& bed) {
  checkLiggghtsScene(s, m);
  LiggghtsDeck d;
  d.meshFile = "container.stl";
  d.dataFile = "particles.data";
  d.forceFile = "force.txt";
  const ExcitationSpec& e = s.excitation;
  d.timeStep = chooseTimeStep(s, m, e);
  const long n = d.timeStep.stepsPerPeriod;
  d.totalSteps = n * s.simulation.periods;
  d.recordFromStep = n * s.simulation.discardPeriods;
  const double omega = angularFrequency(e.frequencyHz);
  const Vec3 dir = m.toContainer(e.direction).normalized(); // pdamp simulates in the container's axes
  // LIGGGHTS sets the mesh's velocity in each step's move, not at a run's set-up, so the first force
  // evaluation of a run sees the walls at rest under a bed moving at V: at 40 Hz, Gamma 1 that is -23 N
  // on the baseline bed, which the first half kick turns into -8e-5 m/s of the bed's speed (0.2 % of V),
  // undone by friction over about 60 steps. The deck therefore moves the mesh one step with the particles
  // frozen (no integrator), and the mesh's velocity stays set for the set-up of the main run. The mesh's
  // clock goes on from that step: step j of the main run is pdamp's time (j + 1) dt, and its force is
  // labelled so (bench/peers/liggghts/side_by_side.py). The particles therefore start from pdamp's state
  // after its first step, at t = dt: started from the state at t = 0, their own motion ran one step behind
  // the drive (two spheres pressed together by 2e-7 m against a wall parted from pdamp's forces by 4e-2 of
  // the rms force over the first eighth of a period).
  DemSystem first = pointSystem(m, bed, e, d.timeStep.dt, 1);
  first.step();
  const ParticleSet& start = first.particles(); // inertial frame
  // The container after that step: X sin(Omega dt) on the exact path, V cos(Omega dt) dt on LIGGGHTS's
  // (the mesh's `run 1` step below moves it there too).
  const Vec3 preStep = first.containerPosition();
  // wiggle advances the mesh by its velocity times dt each step (measured: a sphere pressed against a wall
  // normal to the drive follows LIGGGHTS to 2.5e-5 of the rms force with pdamp's container moved so, against
  // 9e-2 with it at X sin(Omega t)); X sin(Omega t) is the exact path.
  if (!s.simulation.liggghtsWiggle) {
    char note[320];
    std::snprintf(note, sizeof note,
                  "container path: LIGGGHTS's wiggle advances the mesh by V cos(Omega t) dt per step, which "
                  "drifts from pdamp's X sin(Omega t) by up to V dt = %.3g m; set "
                  "simulation.container_path: liggghts-wiggle for the same path",
                  speedAmplitude(e.amplitude, omega) * d.timeStep.dt);
    d.notes.push_back(note);
  }

  // Atom types: one per particle material (pdamp's index + 1), then the container's material, as its own
  // type even when a particle group shares the material.
  const int particleTypes = static_cast<int>(m.particleMaterials.size());
  const int wallType = particleTypes + 1;
  std::vector<std::string> names(static_cast<std::size_t>(wallType));
  for (const auto& [name, index] : m.materialIndex) names[static_cast<std::size_t>(index)] = name;
  names[static_cast<std::size_t>(particleTypes)] = s.container.material;
  for (const auto& nm : names)
    if (nm.empty()) throw InputError(s.sourceFile, 0, "materials", "a particle material has no name");

  const double mu = s.contact.friction.model == FrictionModel::None ? 0.0 : s.contact.friction.mu;
  if (s.contact.normal == NormalLaw::LiggghtsHertz)
    d.notes.push_back("contact law: both codes run LIGGGHTS's hertz with tangential history");
  else
    d.notes.push_back(std::string("pdamp's normal law is ") +
                      (s.contact.normal == NormalLaw::Gonthier ? "gonthier" : "linear") +
                      ", LIGGGHTS runs hertz with tangential history: not the same contact law (set "
                      "contact.normal: liggghts-hertz for the same law)");
  if (s.contact.friction.model == FrictionModel::None)
    d.notes.push_back("friction none: coefficientFriction 0 (the tangential spring is capped at zero)");

  // The box of the simulation: the container's reach over its stroke plus a margin (boundary f f f).
  const Aabb b = m.walls.bounds();
  const Vec3 reach = e.amplitude * dir.cwiseAbs() + Vec3::Constant(0.05 * b.size().maxCoeff());
  const Vec3 lo = b.lower - reach, hi = b.upper + reach;

  std::string& data = d.data;
  data += "LIGGGHTS data file written by pdamp from scenario " + s.name + " (container frame, SI units)\n\n";
  data += std::to_string(bed.size()) + " atoms\n" + std::to_string(wallType) + " atom types\n\n";
  data += g17(lo.x()) + " " + g17(hi.x()) + " xlo xhi\n";
  data += g17(lo.y()) + " " + g17(hi.y()) + " ylo yhi\n";
  data += g17(lo.z()) + " " + g17(hi.z()) + " zlo zhi\n\n";
  data += "Atoms\n\n"; // granular: id type diameter density x y z
  for (std::size_t i = 0; i < bed.size(); ++i)
    data += std::to_string(i + 1) + " " + std::to_string(bed.material[i] + 1) + " " +
            g17(2.0 * bed.radius[i]) + " " + g17(bed.density[i]) + " " + vec(start.x[i]) + "\n";
  data += "\nVelocities\n\n"; // id vx vy vz wx wy wz: pdamp's at t = dt (the bed co-moving from t = 0)
  for (std::size_t i = 0; i < bed.size(); ++i)
    data += std::to_string(i + 1) + " " + vec(start.v[i]) + " " + vec(start.w[i]) + "\n";

  std::string& in = d.input;
  auto line = [&in](const std::string& l) { in += l + "\n"; };
  auto perType = [&](auto value) {
    std::string out;
    for (const auto& nm : names) out += " " + g17(value(nm));
    return out;
  };
  auto perPair = [&](auto value) {
    std::string out = " " + std::to_string(wallType);
    for (std::size_t a = 0; a < names.size(); ++a)
      for (std::size_t b2 = 0; b2 < names.size(); ++b2) out += " " + g17(value(a, b2));
    return out;
  };
  line("# LIGGGHTS input deck written by `pdamp liggghts` from scenario '" + s.name + "'.");
  line("# Run: liggghts -in in.liggghts [-var record 0]   (record 0: no per-step force file, for timing)");
  line("# Same scene as `pdamp run` of the scenario: container surface " + d.meshFile + ", bed " +
       d.dataFile + " (co-moving with the container at t = 0), dt " + g17(d.timeStep.dt) + " s, " +
       std::to_string(s.simulation.periods) + " periods of " + std::to_string(n) + " steps in ONE run");
  line("# (fix move/mesh restarts its clock at every run command), after one step of the mesh alone.");
  line("variable record index 1");
  line("atom_style granular");
  line("atom_modify map array");
  line("boundary f f f");
  line("newton off");
  line("communicate single vel yes");
  line("units si");
  line("read_data " + d.dataFile);
  // pdamp's skin is r/10 as well; the neighbour list is checked every step.
  line("neighbor " + g17(0.1 * m.maxRadius) + " bin");
  line("neigh_modify delay 0");
  line("# LIGGGHTS refuses E > 1e9 Pa in SI units unless told the particles are hard.");
  line("hard_particles yes");
  line("# Atom types:" + [&] {
    std::string t;
    for (std::size_t k = 0; k < names.size(); ++k) t += " " + std::to_string(k + 1) + " = " + names[k];
    return t + " (" + std::to_string(wallType) + ": the container)";
  }());
  line("fix m1 all property/global youngsModulus peratomtype" +
       perType([&](const std::string& nm) { return s.materials.at(nm).youngsModulus; }));
  line("fix m2 all property/global poissonsRatio peratomtype" +
       perType([&](const std::string& nm) { return s.materials.at(nm).poissonRatio; }));
  line("fix m3 all property/global coefficientRestitution peratomtypepair" +
       perPair([&](std::size_t a, std::size_t b2) {
         // The container never touches itself: any valid value (its own material may be speed dependent).
         return a == b2 && a + 1 == names.size() ? 0.5 : pairRestitution(s, names[a], names[b2]);
       }));
  line("fix m4 all property/global coefficientFriction peratomtypepair" +
       perPair([&](std::size_t, std::size_t) { return mu; }));
  line("# Hertz with its damping from e, tangential spring with its damping (on by default), Coulomb cap.");
  line("pair_style gran model hertz tangential history");
  line("pair_coeff * *");
  line("timestep " + g17(d.timeStep.dt));
  const Vec3 g = m.settings.gravity; // container frame
  if (g.norm() > 0.0) line("fix gravity all gravity " + g17(g.norm()) + " vector " + vec(g.normalized()));
  line("fix cad all mesh/surface/stress file " + d.meshFile + " type " + std::to_string(wallType));
  line("fix walls all wall/gran model hertz tangential history mesh n_meshes 1 meshes cad");
  line("# x = X sin(2 pi t / T) along the excitation from t = 0 of the run.");
  line("fix shake all move/mesh mesh cad wiggle amplitude " + vec(e.amplitude * dir) + " period " +
       g17(1.0 / e.frequencyHz));
  line("# One step of the mesh alone (no integrator yet): a run's set-up sees the mesh's velocity of the");
  line("# last step, which is 0 before any step. The particles start from pdamp's state after its");
  line("# first step (t = dt, the mesh then at " + vec(preStep) + " m).");
  line("# The mesh's clock goes on from that step: step j of the main run is pdamp's t = (j + 1) dt.");
  line("run 1");
  line("reset_timestep 0");
  line("fix integrate all nve/sphere");
  line("# The container's force on the bed along the excitation: minus the particles' force on the mesh.");
  line("variable bedforce equal -(f_cad[1]*" + g17(dir.x()) + "+f_cad[2]*" + g17(dir.y()) + "+f_cad[3]*" +
       g17(dir.z()) + ")");
  line("if \"${record} == 1\" then \"fix force all ave/time 1 1 1 v_bedforce start " +
       std::to_string(d.recordFromStep) + " file " + d.forceFile + "\"");
  line("thermo " + std::to_string(n));
  line("thermo_style custom step atoms ke v_bedforce");
  line("thermo_modify norm no");
  line("run " + std::to_string(d.totalSteps));
  return d;
}

} // namespace pdamp
