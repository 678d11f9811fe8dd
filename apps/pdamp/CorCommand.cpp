// `pdamp cor`: coefficient of restitution e(v) of a sphere impact by the axisymmetric impact FEA.
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "core/Errors.h"
#include "engine/fea/FeaMaterialLibrary.h"
#include "engine/fea/ImpactSimulation.h"
#include "scenarios/CorTableFile.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace pdamp {

namespace {

double parsePositive(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0.0))
    throw InputError("pdamp cor: " + flag + " must be a number > 0, got '" + text + "'");
  return v;
}

// "LO:HI:N" (N speeds log-spaced from LO to HI) or "V1,V2,..." [m/s].
std::vector<double> parseSpeeds(const std::string& text) {
  if (text.find(':') != std::string::npos) {
    std::stringstream ss(text);
    std::string lo, hi, n;
    std::getline(ss, lo, ':');
    std::getline(ss, hi, ':');
    std::getline(ss, n, ':');
    const double a = parsePositive("--velocities LO", lo), b = parsePositive("--velocities HI", hi);
    const double count = parsePositive("--velocities N", n);
    if (!(b > a) || count != static_cast<int>(count) || count < 2)
      throw InputError("pdamp cor: --velocities LO:HI:N needs LO < HI and a whole N >= 2, got '" + text +
                       "'");
    return logSpacedSpeeds(a, b, static_cast<int>(count));
  }
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(parsePositive("--velocities", item));
  if (v.empty()) throw InputError("pdamp cor: --velocities is empty");
  return v;
}

J2PerzynaMaterial material(const std::string& flag, const std::string& name) {
  try {
    return FeaMaterialLibrary::get(name);
  } catch (const std::exception&) {
    std::string names;
    for (const auto& n : FeaMaterialLibrary::names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("pdamp cor: " + flag + " '" + name + "' is not a built-in material; allowed: " + names);
  }
}

} // namespace

int corCommand(const std::vector<std::string>& args) {
  std::string sphere = "S235", against = "S235", out, velocities = "0.01:5:12";
  double radius = 0.005, refinement = 1.0;
  std::string radiusText, refinementText;
  CommandLine cli("pdamp cor",
                  "Restitution e(v) of a sphere impact by pdamp's axisymmetric "
                  "elastic-viscoplastic impact FEA, written as a table for contact.restitution.");
  cli.value("--sphere", sphere, "NAME", "the sphere's FEA material (default S235)");
  cli.value("--radius", radiusText, "R", "sphere radius [m] (default 0.005)");
  cli.value("--against", against, "NAME|rigid",
            "the partner: the same material (two identical spheres), another (the paper's clamped cylinder "
            "wall) or rigid (default S235)");
  cli.value("--velocities", velocities, "LO:HI:N|V1,V2,...",
            "impact speeds [m/s]: N log-spaced from LO to HI, or a list (default 0.01:5:12)");
  cli.value("--refinement", refinementText, "F", "mesh refinement factor (default 1)");
  cli.value("--out", out, "FILE.csv", "the table to write (required)");
  if (!cli.parse(args)) return 0;
  cli.count(0, 0, "argument", "pdamp cor --out FILE.csv [OPTIONS]");
  if (cli.app().count("--radius") > 0) radius = parsePositive("--radius", radiusText);
  if (cli.app().count("--refinement") > 0) refinement = parsePositive("--refinement", refinementText);
  if (out.empty()) throw InputError("pdamp cor: --out FILE.csv is required");
  ImpactSetup setup;
  setup.sphereMaterial = material("--sphere", sphere);
  setup.radius = radius;
  setup.mesh.refinement = refinement;
  if (against == "rigid") {
    setup.partner = ImpactPartner::RigidPlane;
  } else if (against == sphere) {
    setup.partner = ImpactPartner::SameSphere; // two identical spheres, by symmetry
  } else {
    setup.partner = ImpactPartner::ClampedCylinder; // the paper's wall model
    setup.partnerMaterial = material("--against", against);
  }
  const std::vector<double> speeds = parseSpeeds(velocities);
  std::fprintf(
      stderr, "pdamp cor: %s r = %.4g m against %s, %zu speeds %.3g-%.3g m/s, mesh refinement %.3g\n",
      sphere.c_str(), radius, against.c_str(), speeds.size(), speeds.front(), speeds.back(), refinement);
  const auto results =
      restitutionTable(setup, speeds, [](std::size_t done, std::size_t total, const ImpactResult& r) {
        std::fprintf(
            stderr, "  [%zu/%zu] v = %.4g m/s: e = %.4f, contact %.4g s, max plastic strain %.3g (%.1f s)\n",
            done, total, r.impactSpeed, r.restitution, r.contactTime, r.maxPlasticStrain, r.wallSeconds);
      });
  CorTable t;
  for (const auto& r : results) {
    t.speeds.push_back(r.impactSpeed);
    t.restitutions.push_back(r.restitution);
    t.contactTimes.push_back(r.contactTime);
    t.maxPlasticStrains.push_back(r.maxPlasticStrain);
  }
  char comment[200];
  std::snprintf(comment, sizeof comment, "pdamp cor --sphere %s --radius %g --against %s --refinement %g",
                sphere.c_str(), radius, against.c_str(), refinement);
  writeCorTable(out, t, comment);
  std::fprintf(stderr, "written %s\n", out.c_str());
  return 0;
}

} // namespace pdamp
