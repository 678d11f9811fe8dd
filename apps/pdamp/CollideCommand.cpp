// `pdamp collide`: one binary impact with the run's own contact code.
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "core/Errors.h"
#include "engine/particles/MaterialLibrary.h"
#include "engine/system/BinaryImpact.h"
#include "results/JsonLine.h"

#include <cstdio>
#include <cstdlib>

namespace pdamp {

namespace {

double parseNumber(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    throw InputError("pdamp collide: " + flag + " must be a number, got '" + text + "'");
  return v;
}

Material namedMaterial(const std::string& flag, const std::string& name) {
  if (auto m = builtinMaterial(name)) return *m;
  std::string allowed;
  for (const auto& n : builtinMaterialNames()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError("pdamp collide: " + flag + " '" + name +
                   "' is not a built-in material; allowed: " + allowed);
}

} // namespace

int collideCommand(const std::vector<std::string>& args) {
  BinaryImpactSetup s;
  bool json = false;
  std::string material = "S235", wallMaterial = "AL6060", pair = "sphere-sphere";
  double e = 0.8;
  std::string radius, restitution, speed, dt, integrator;
  CommandLine cli("pdamp collide", "One binary impact with the run's own contact code and integrator: the "
                                   "measured restitution and contact time.");
  cli.value("--pair", pair, "sphere-sphere|sphere-wall", "what collides (default sphere-sphere)");
  cli.value("--material", material, "NAME", "the spheres' built-in material (default S235)");
  cli.value("--wall-material", wallMaterial, "NAME", "the wall's built-in material (default AL6060)");
  cli.value("--radius", radius, "R", "sphere radius [m] (default 0.005)");
  cli.value("--restitution", restitution, "E", "target coefficient of restitution in (0, 1) (default 0.8)");
  cli.value("--speed", speed, "V", "impact speed [m/s] (default 1)");
  cli.value("--integrator", integrator, "gear5|verlet", "the integrator (default gear5)");
  cli.value("--dt", dt, "DT", "time step [s] (default: the run's rule)");
  cli.flag("--json", json, "one JSON object on stdout");
  if (!cli.parse(args)) return 0;
  cli.count(0, 0, "argument", "pdamp collide [OPTIONS]");
  const CLI::App& app = cli.app();
  if (app.count("--radius") > 0) s.radius = parseNumber("--radius", radius);
  if (app.count("--restitution") > 0) e = parseNumber("--restitution", restitution);
  if (app.count("--speed") > 0) s.speed = parseNumber("--speed", speed);
  if (app.count("--dt") > 0) s.dt = parseNumber("--dt", dt);
  if (app.count("--integrator") > 0) {
    if (integrator == "gear5")
      s.integrator = IntegratorChoice::Gear5;
    else if (integrator == "verlet")
      s.integrator = IntegratorChoice::VelocityVerlet;
    else
      throw InputError("pdamp collide: --integrator '" + integrator + "'; allowed: gear5, verlet");
  }
  if (pair == "sphere-sphere")
    s.pair = BinaryImpactPair::SphereSphere;
  else if (pair == "sphere-wall")
    s.pair = BinaryImpactPair::SphereWall;
  else
    throw InputError("pdamp collide: --pair '" + pair + "'; allowed: sphere-sphere, sphere-wall");
  if (!(e > 0.0 && e < 1.0)) throw InputError("pdamp collide: --restitution must lie in (0, 1)");
  s.sphere = namedMaterial("--material", material);
  s.wall = namedMaterial("--wall-material", wallMaterial);
  s.restitution = std::make_shared<ConstantRestitution>(e);

  const BinaryImpactResult r = simulateBinaryImpact(s);
  if (json) {
    JsonLine j;
    j.text("pair", pair)
        .number("restitution_target", e)
        .number("restitution_measured", r.restitution)
        .number("contact_time_s", r.contactTime)
        .number("hertz_contact_time_s", r.hertzContactTime)
        .number("max_overlap_m", r.maxOverlap)
        .number("speed_m_s", s.speed)
        .number("dt_s", r.dt)
        .integer("steps", r.steps);
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("%s impact, %s r = %.4g m%s at %.4g m/s, target e = %.4g\n", pair.c_str(), material.c_str(),
                s.radius, s.pair == BinaryImpactPair::SphereWall ? (" on " + wallMaterial).c_str() : "",
                s.speed, e);
    std::printf(
        "  measured restitution %.6f, contact time %.5g s (elastic Hertz %.5g s), max overlap %.4g m\n",
        r.restitution, r.contactTime, r.hertzContactTime, r.maxOverlap);
    std::printf("  dt %.4g s, %ld steps\n", r.dt, r.steps);
  }
  return 0;
}

} // namespace pdamp
