#include "engine/fea/ImpactSimulation.h"

#include "core/Errors.h"
#include "engine/fea/CylinderMesher.h"
#include "engine/fea/SphereMesher.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>

namespace pdamp {

namespace {

constexpr int kCentreAverageSteps = 200; // the paper's "last 200 time steps"

} // namespace

ImpactSimulation::ImpactSimulation(ImpactSetup setup) : setup_(std::move(setup)) {
  if (!(setup_.radius > 0.0)) throw InputError("impact FEA: sphere radius must be > 0");
  if (!(setup_.maxTimeOverHertz > 1.0)) throw InputError("impact FEA: maxTimeOverHertz must be > 1");
  setup_.mesh.validate();
  sphereMesh_ = SphereMesher::build(setup_.radius, setup_.mesh);
  if (setup_.partner == ImpactPartner::ClampedCylinder)
    partnerMesh_ = CylinderMesher::build(setup_.radius, 2.0 * setup_.radius, setup_.radius, setup_.mesh);
}

double ImpactSimulation::hertzContactTime(double impactSpeed) const {
  const J2PerzynaMaterial& s = setup_.sphereMaterial;
  const double mass = 4.0 / 3.0 * std::numbers::pi * std::pow(setup_.radius, 3) * s.density();
  const double cs = (1.0 - s.poissonRatio() * s.poissonRatio()) / s.youngsModulus();
  double mStar = mass, rStar = setup_.radius, compliance = cs;
  switch (setup_.partner) {
  case ImpactPartner::RigidPlane:
    break;
  case ImpactPartner::SameSphere:
    mStar = 0.5 * mass;
    rStar = 0.5 * setup_.radius;
    compliance = 2.0 * cs;
    break;
  case ImpactPartner::ClampedCylinder: {
    const J2PerzynaMaterial& p = setup_.partnerMaterial;
    compliance = cs + (1.0 - p.poissonRatio() * p.poissonRatio()) / p.youngsModulus();
    break;
  }
  }
  const double eStar = 1.0 / compliance;
  return 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * impactSpeed), 0.2);
}

ImpactResult ImpactSimulation::run(double impactSpeed) const {
  if (!(impactSpeed > 0.0) || !std::isfinite(impactSpeed))
    throw InputError("impact FEA: impact speed must be > 0 (got " + std::to_string(impactSpeed) + " m/s)");
  const auto wall0 = std::chrono::steady_clock::now();
  const bool symmetric = setup_.partner == ImpactPartner::SameSphere;
  // Two identical spheres at +-v/2 = one sphere at v/2 on the symmetry plane (8.1).
  const double sphereSpeed = symmetric ? 0.5 * impactSpeed : impactSpeed;

  ExplicitSolver solver(setup_.solver);
  const int sphere = solver.addBody(sphereMesh_, setup_.sphereMaterial, -sphereSpeed);
  int partner = -1;
  if (setup_.partner == ImpactPartner::ClampedCylinder) {
    partner = solver.addBody(partnerMesh_, setup_.partnerMaterial, 0.0);
    solver.addSurfaceContact(sphere, partner);
  } else {
    solver.addRigidPlane(sphere, 0.0);
  }
  solver.initialize();

  ImpactResult res;
  res.impactSpeed = impactSpeed;
  res.hertzContactTime = hertzContactTime(impactSpeed);
  res.timeStep = solver.timeStep();
  res.elements = solver.elementCount();
  const double dt = solver.timeStep();
  // After the last contact force, keep going for one P-wave transit of the diameter (a late re-contact by
  // surface vibration would show up) and at least the centre-node averaging window.
  const double hold =
      2.0 * setup_.radius / setup_.sphereMaterial.waveSpeed() + (kCentreAverageSteps + 1) * dt;
  const double tMax = setup_.maxTimeOverHertz * res.hertzContactTime;
  const int centre = solver.centreNode(sphere);
  std::array<double, kCentreAverageSteps> centreV{};
  long centreCount = 0;
  bool started = false;
  double tFirst = 0.0, tLast = 0.0;
  double maxInternal = 0.0, maxHourglass = 0.0, maxBalance = 0.0;
  for (;;) {
    const double tn = solver.time();
    solver.step();
    const double f = solver.contactForce(sphere);
    if (f > 0.0) {
      if (!started) tFirst = tn;
      started = true;
      tLast = tn;
      res.maxContactForce = std::max(res.maxContactForce, f);
    }
    const EnergyState& en = solver.energy();
    maxInternal = std::max(maxInternal, en.internal);
    maxHourglass = std::max(maxHourglass, en.hourglass);
    maxBalance = std::max(maxBalance, std::abs(en.balanceError()));
    if (centre >= 0)
      centreV[static_cast<std::size_t>(centreCount++ % kCentreAverageSteps)] =
          solver.nodeVelocityZ(sphere, centre);
    if (started && tn - tLast > hold && solver.meanVelocityZ(sphere) > 0.0) break;
    if (solver.time() > tMax)
      throw NumericalError("impact FEA at " + std::to_string(impactSpeed) + " m/s: no separation after " +
                           std::to_string(solver.time()) + " s (" + std::to_string(setup_.maxTimeOverHertz) +
                           " Hertz contact times); raise maxTimeOverHertz or check the materials");
  }
  const EnergyState& en = solver.energy();
  const double vOut = solver.meanVelocityZ(sphere);
  res.restitution = vOut / sphereSpeed;
  if (centre >= 0) {
    double sum = 0.0;
    for (double v : centreV) sum += v;
    res.restitutionCentreNode = sum / kCentreAverageSteps / sphereSpeed;
  }
  res.contactTime = tLast - tFirst + dt;
  res.sphereMaxPlasticStrain = solver.maxPlasticStrain(sphere);
  res.partnerMaxPlasticStrain = partner >= 0 ? solver.maxPlasticStrain(partner) : 0.0;
  res.maxPlasticStrain = std::max(res.sphereMaxPlasticStrain, res.partnerMaxPlasticStrain);
  res.energyBalanceError = maxBalance;
  res.hourglassFraction = maxInternal > 0.0 ? maxHourglass / maxInternal : 0.0;
  res.plasticDissipation = en.plastic / en.initial;
  const double mSphere = solver.bodyMass(sphere);
  res.vibrationEnergy = (solver.kineticEnergy(sphere) - 0.5 * mSphere * vOut * vOut) / en.initial;
  res.maxPenetration = solver.maxPenetration();
  res.steps = solver.steps();
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

ImpactResult simulateImpact(const ImpactSetup& setup) {
  return ImpactSimulation(setup).run(setup.impactSpeed);
}

std::vector<ImpactResult> restitutionTable(const ImpactSetup& setup, std::span<const double> speeds,
                                           const ImpactProgress& progress) {
  const ImpactSimulation sim(setup);
  std::vector<ImpactResult> out;
  out.reserve(speeds.size());
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    out.push_back(sim.run(speeds[k]));
    if (progress) progress(k + 1, speeds.size(), out.back());
  }
  return out;
}

std::vector<double> logSpacedSpeeds(double lo, double hi, int n) {
  if (!(lo > 0.0 && hi >= lo && n >= 1)) throw InputError("log-spaced speeds need 0 < lo <= hi and n >= 1");
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    v[static_cast<std::size_t>(k)] = n == 1 ? lo : lo * std::pow(hi / lo, static_cast<double>(k) / (n - 1));
  return v;
}

} // namespace pdamp
