// `pdamp collide`: one binary impact with the run's own contact code.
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
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError("pdamp collide: " + a + " needs a value");
      return args[++i];
    };
    if (a == "--json")
      json = true;
    else if (a == "--pair")
      pair = value();
    else if (a == "--material")
      material = value();
    else if (a == "--wall-material")
      wallMaterial = value();
    else if (a == "--radius")
      s.radius = parseNumber(a, value());
    else if (a == "--restitution")
      e = parseNumber(a, value());
    else if (a == "--speed")
      s.speed = parseNumber(a, value());
    else if (a == "--dt")
      s.dt = parseNumber(a, value());
    else if (a == "--integrator") {
      const std::string v = value();
      if (v == "gear5")
        s.integrator = IntegratorChoice::Gear5;
      else if (v == "verlet")
        s.integrator = IntegratorChoice::VelocityVerlet;
      else
        throw InputError("pdamp collide: --integrator '" + v + "'; allowed: gear5, verlet");
    } else
      throw InputError("pdamp collide: unknown option '" + a +
                       "'; allowed: --pair, --material, --wall-material, --radius, --restitution, --speed, "
                       "--integrator, --dt, --json");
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
