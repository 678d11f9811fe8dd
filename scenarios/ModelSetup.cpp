#include "scenarios/ModelSetup.h"

#include "core/Errors.h"
#include "core/Harmonic.h"
#include "engine/contact/SpeedDependentRestitution.h"
#include "engine/fea/FeaMaterialLibrary.h"
#include "scenarios/CorTableFile.h"

#include <algorithm>
#include <cstdio>
#include <numbers>

namespace pdamp {

namespace {

double radiusOf(const Scenario& s, const std::string& material) {
  for (const auto& g : s.particles)
    if (g.material == material) return g.radius;
  return 0.0;
}

// The restitution model of one pair of materials (b is the wall when `wall`).
std::shared_ptr<const RestitutionModel> makeRestitution(const Scenario& s, const RestitutionSpec& spec,
                                                        const std::string& a, const std::string& b,
                                                        bool wall) {
  switch (spec.kind) {
  case RestitutionSpec::Kind::Constant:
    return std::make_shared<ConstantRestitution>(spec.value);
  case RestitutionSpec::Kind::Table: {
    const CorTable t = readCorTable(spec.table);
    return std::make_shared<TableRestitution>(t.speeds, t.restitutions, spec.table);
  }
  case RestitutionSpec::Kind::Thornton:
    break;
  }
  // Thornton needs yield data: the built-in materials of the paper's Table 1 carry it.
  auto plastic = [&](const std::string& name) {
    try {
      return FeaMaterialLibrary::get(name);
    } catch (const std::exception&) {
      std::string names;
      for (const auto& n : FeaMaterialLibrary::names()) names += (names.empty() ? "" : ", ") + n;
      throw InputError(s.sourceFile, 0, "contact.restitution",
                       "model thornton needs yield data for material '" + name +
                           "'; materials with it: " + names);
    }
  };
  // Thornton's e(v) depends on R* and m*: take the radius of the first particle group of each material.
  const ThorntonModel model =
      ThorntonModel::forPair(plastic(a), radiusOf(s, a), plastic(b), wall ? 0.0 : radiusOf(s, b), true);
  return std::make_shared<ThorntonRestitution>(model,
                                               a + (wall ? " on wall " : "-") + b + ", rate-scaled yield");
}

const RestitutionSpec& specFor(const Scenario& s, const std::string& a, const std::string& b) {
  const auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  const auto it = s.contact.pairRestitution.find(key);
  return it == s.contact.pairRestitution.end() ? s.contact.restitution : it->second;
}

// Gonthier's d-bar means nothing to the other laws, which read only the constant e.
std::string describeFor(NormalLaw law, const RestitutionModel& model) {
  if (law == NormalLaw::Gonthier || !model.isConstant()) return model.describe();
  char buf[64];
  std::snprintf(buf, sizeof buf, "constant e = %g", model.restitution(1.0));
  return buf;
}

PairTable buildTable(const Scenario& s, std::vector<Material>& mats, std::map<std::string, int>& index,
                     std::vector<std::string>& described,
                     std::vector<std::shared_ptr<const RestitutionModel>>& models) {
  for (const auto& g : s.particles) {
    if (index.count(g.material)) continue;
    index[g.material] = static_cast<int>(mats.size());
    mats.push_back(s.materials.at(g.material));
    mats.back().name = g.material;
  }
  Material wall = s.materials.at(s.container.material);
  wall.name = s.container.material;
  PairTable table(mats, wall, std::make_shared<ConstantRestitution>(0.5));
  auto set = [&](int ia, int ib, const std::string& a, const std::string& b, bool isWall) {
    const auto model = makeRestitution(s, specFor(s, a, b), a, b, isWall);
    table.setRestitution(ia, ib, model);
    described.push_back("restitution " + a + (isWall ? " on wall (" + b + ")" : "-" + b) + ": " +
                        describeFor(s.contact.normal, *model));
    models.push_back(model);
  };
  for (std::size_t ia = 0; ia < mats.size(); ++ia) {
    for (std::size_t ib = ia; ib < mats.size(); ++ib)
      set(static_cast<int>(ia), static_cast<int>(ib), mats[ia].name, mats[ib].name, false);
    set(static_cast<int>(ia), table.wallIndex(), mats[ia].name, wall.name, true);
  }
  return table;
}

double sphereMass(double r, double rho) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r * rho;
}

// The largest reference impact speed over the scenario's excitation points: the linear law is fixed once
// per scenario, so the settled bed and every point of a map see the same stiffness.
double largestReferenceSpeed(const Scenario& s, double maxRadius) {
  double v = 0.0;
  std::vector<ExcitationSpec> points = s.points;
  if (points.empty()) points.push_back(s.excitation);
  for (const auto& e : points)
    v = std::max(v, referenceImpactSpeed(speedAmplitude(e.amplitude, angularFrequency(e.frequencyHz)),
                                         s.gravity.norm(), 2.0 * maxRadius));
  return v;
}

} // namespace

ModelSetup makeModelSetup(const Scenario& s) {
  std::vector<Material> mats;
  std::map<std::string, int> index;
  std::vector<std::string> restitutionLines;
  std::vector<std::shared_ptr<const RestitutionModel>> models;
  PairTable table = buildTable(s, mats, index, restitutionLines, models);
  std::shared_ptr<const Container> container = makeContainer(s.container, s.sourceFile);
  ContainerWalls walls = container->walls(s.container.walls);
  ModelSetup m{
      mats, index, std::move(table),  container, std::move(walls), s.container.orientation, DemSettings{},
      0.0,  0.0,   std::move(models), {}};
  m.settings.friction = s.contact.friction.model;
  m.settings.mu = s.contact.friction.mu;
  m.settings.tau = s.contact.friction.tau;
  // mu = 0 leaves every friction law without a force (their caps are mu |F_N|), so the torques vanish and
  // the spins stay zero: the run needs neither the friction nor the rotation.
  const bool frictionless = m.settings.mu == 0.0 && m.settings.friction != FrictionModel::None;
  if (frictionless) m.settings.friction = FrictionModel::None;
  m.settings.integrator = s.simulation.integrator;
  m.settings.containerPath =
      s.simulation.liggghtsWiggle ? ContainerPath::VelocitySteps : ContainerPath::Exact;
  m.settings.gravity = m.toContainer(s.gravity);
  // Bed preparation runs on the threads asked for explicitly; a point resolves `auto` when it starts.
  m.settings.threads = std::max(1, s.simulation.threads);
  double rMin = 1e300;
  for (const auto& g : s.particles) {
    m.bedMass += g.count * sphereMass(g.radius, s.materials.at(g.material).density);
    m.maxRadius = std::max(m.maxRadius, g.radius);
    rMin = std::min(rMin, g.radius);
  }
  m.settings.skin = 0.1 * rMin;
  m.settings.normalLaw = s.contact.normal;

  char buf[320];
  if (hasReferenceSpeed(m.settings.normalLaw)) {
    const bool given = s.contact.referenceSpeed.has_value();
    m.settings.linearReferenceSpeed =
        given ? *s.contact.referenceSpeed : largestReferenceSpeed(s, m.maxRadius);
    std::snprintf(
        buf, sizeof buf,
        "normal law: %s, stiffness matched to the Hertz contact time at %.3g m/s (%s), dashpot from e",
        normalLawSummary(m.settings.normalLaw), m.settings.linearReferenceSpeed,
        given ? "contact.reference_speed_m_s"
              : "largest 2V + fall over one diameter of the excitation points");
    m.choices.emplace_back(buf);
  } else {
    m.choices.emplace_back(std::string("normal law: ") + normalLawSummary(m.settings.normalLaw));
  }
  for (const auto& line : restitutionLines) m.choices.push_back(line);
  switch (m.settings.friction) {
  case FrictionModel::None:
    m.choices.emplace_back(frictionless
                               ? "friction: mu = 0, so no friction force and rotation is not integrated"
                               : "friction: none, so rotation is not integrated");
    break;
  case FrictionModel::Sliding:
    std::snprintf(buf, sizeof buf,
                  "friction: regularised sliding (Eq. 15), mu = %.3g, tau = %.3g s/m; rotation integrated",
                  m.settings.mu, m.settings.tau);
    m.choices.emplace_back(buf);
    break;
  case FrictionModel::Sticking:
    std::snprintf(buf, sizeof buf,
                  "friction: sticking (tangential spring, Coulomb cap), mu = %.3g; rotation integrated",
                  m.settings.mu);
    m.choices.emplace_back(buf);
    break;
  case FrictionModel::History:
    std::snprintf(buf, sizeof buf,
                  "friction: LIGGGHTS tangential history model, which comes with liggghts-hertz (spring 8 G* "
                  "sqrt(R* d), damping gamma_t, Coulomb cap mu |F_N|), mu = %.3g from contact.friction.mu; "
                  "rotation integrated",
                  m.settings.mu);
    m.choices.emplace_back(buf);
    break;
  }
  for (const auto& line : m.container->describe()) m.choices.push_back(line);
  if (s.container.orientationLabel != "none") {
    const Vec3 g = m.settings.gravity;
    std::snprintf(
        buf, sizeof buf,
        "orientation %s: simulated in the container's axes, gravity [%.4g, %.4g, %.4g] m/s^2 and the "
        "drive rotated into them",
        s.container.orientationLabel.c_str(), g.x(), g.y(), g.z());
    m.choices.emplace_back(buf);
  }
  m.choices.emplace_back("walls: " + m.walls.describe() +
                         (s.container.walls == WallMode::Mesh && s.container.shape != "mesh"
                              ? " (walls: mesh forces the mesh path)"
                              : ""));
  std::snprintf(buf, sizeof buf, "broadphase: Bullet sweep-and-prune, Verlet skin %.3g m", m.settings.skin);
  m.choices.emplace_back(buf);
  m.choices.emplace_back(std::string("integrator: ") + (m.settings.integrator == IntegratorChoice::Gear5
                                                            ? "Gear fifth-order predictor-corrector"
                                                            : "velocity Verlet"));
  if (s.simulation.liggghtsWiggle)
    m.choices.emplace_back(
        "container path: as LIGGGHTS's fix move/mesh wiggle, advanced by V cos(Omega t) dt "
        "per step (drifts from X sin(Omega t) by up to V dt; simulation.container_path)");
  return m;
}

std::vector<ContactCandidate> contactCandidates(const Scenario& s, const ModelSetup& m) {
  std::vector<ContactCandidate> out;
  const int wall = m.table.wallIndex();
  char label[96];
  for (std::size_t a = 0; a < s.particles.size(); ++a) {
    const auto& ga = s.particles[a];
    const int ma = m.materialIndex.at(ga.material);
    const double massA = sphereMass(ga.radius, s.materials.at(ga.material).density);
    for (std::size_t b = a; b < s.particles.size(); ++b) {
      const auto& gb = s.particles[b];
      if (a == b && ga.count < 2) continue;
      const double massB = sphereMass(gb.radius, s.materials.at(gb.material).density);
      std::snprintf(label, sizeof label, "particle-particle r = %.3g / %.3g mm", 1e3 * ga.radius,
                    1e3 * gb.radius);
      out.push_back({massA * massB / (massA + massB), ga.radius * gb.radius / (ga.radius + gb.radius),
                     m.table.get(ma, m.materialIndex.at(gb.material)).eStar, label});
    }
    std::snprintf(label, sizeof label, "particle-wall r = %.3g mm", 1e3 * ga.radius);
    out.push_back({massA, ga.radius, m.table.get(ma, wall).eStar, label});
  }
  return out;
}

double maxDampingFactor(const ModelSetup& m, double vMax) {
  double factor = 0.0;
  for (const auto& model : m.restitutionModels)
    for (double v = 1e-3; v <= vMax; v *= 1.1) factor = std::max(factor, model->gonthierFactor(v));
  return factor;
}

TimeStepChoice chooseTimeStep(const Scenario& s, const ModelSetup& m, const ExcitationSpec& e) {
  const double period = 1.0 / e.frequencyHz;
  if (s.simulation.dt) return snapTimeStep(*s.simulation.dt, period);
  const double vRef = referenceImpactSpeed(speedAmplitude(e.amplitude, angularFrequency(e.frequencyHz)),
                                           s.gravity.norm(), 2.0 * m.maxRadius);
  return autoTimeStep(contactCandidates(s, m), vRef, maxDampingFactor(m, 2.0 * vRef), period,
                      s.simulation.stepsPerContact, m.settings.normalLaw, m.settings.linearReferenceSpeed);
}

} // namespace pdamp
