// `materials:` and `particles:`, and the material names the other sections refer to.
#include "scenarios/loader/Sections.h"

#include "scenarios/loader/Plausible.h"

namespace pdamp::loader {

std::string readMaterialName(const YamlReader& in, const Entry& e, const MaterialMap& materials) {
  std::string name = in.text(e);
  if (materials.count(name) == 0) {
    std::string defined;
    for (const auto& kv : materials) defined += (defined.empty() ? "" : ", ") + kv.first;
    in.failValue(e, "unknown material '" + name + "'; defined in materials: " + defined);
  }
  return name;
}

MaterialMap readMaterials(const YamlReader& in, const Entry& e) {
  if (!e.node.IsMap() || e.node.size() == 0)
    in.failValue(
        e, "must be a non-empty map of material name -> {density, youngs_modulus, poisson_ratio}, got " +
               (e.node.IsMap() ? std::string("an empty map") : describe(e.node)));
  std::map<std::string, Material> out;
  for (const auto& kv : e.node) {
    if (!kv.first.IsScalar() || kv.first.Scalar().empty())
      in.fail(lineOf(kv.first), e.key, "material names must be non-empty strings, got " + describe(kv.first));
    const std::string& name = kv.first.Scalar();
    const Entry m{kv.second, join(e.key, name), lineOf(kv.first)};
    if (out.count(name) != 0) in.fail(m.line, m.key, "duplicate material '" + name + "'");
    in.requireMap(m, {"density", "youngs_modulus", "poisson_ratio"});
    Material mat;
    mat.name = name;
    mat.density = in.magnitude(
        in.require(m, "density"), "a number > 0 [kg/m^3]", [](double x) { return x > 0; }, "a density",
        kDensity);
    mat.youngsModulus = in.magnitude(
        in.require(m, "youngs_modulus"), "a number > 0 [Pa]", [](double x) { return x > 0; },
        "a Young's modulus", kYoungsModulus);
    // Isotropic elasticity needs -1 < nu < 0.5; at 0.5 the contact modulus E/(1 - nu^2) stays finite but
    // the material is incompressible, which no DEM grain is.
    mat.poissonRatio = in.number(in.require(m, "poisson_ratio"), "a number in (-1, 0.5)",
                                 [](double x) { return x > -1 && x < 0.5; });
    out.emplace(name, mat);
  }
  return out;
}

std::vector<ParticleGroupSpec> readParticles(const YamlReader& in, const Entry& e,
                                             const MaterialMap& materials) {
  if (!e.node.IsSequence() || e.node.size() == 0)
    in.failValue(e, "must be a non-empty list of particle groups {count, radius, material}, got " +
                        (e.node.IsSequence() ? std::string("an empty list") : describe(e.node)));
  std::vector<ParticleGroupSpec> out;
  for (std::size_t i = 0; i < e.node.size(); ++i) {
    const YAML::Node item = e.node[i];
    const Entry g{item, join(e.key, std::to_string(i)), item.Mark().line < 0 ? e.line : lineOf(item)};
    in.requireMap(g, {"count", "radius", "material"});
    ParticleGroupSpec p;
    p.count = in.integer(in.require(g, "count"), "an integer >= 1", [](long long x) { return x >= 1; });
    p.radius = in.magnitude(
        in.require(g, "radius"), "a number > 0 [m]", [](double x) { return x > 0; }, "a particle radius",
        kParticleRadius);
    p.material = readMaterialName(in, in.require(g, "material"), materials);
    out.push_back(p);
  }
  return out;
}

} // namespace pdamp::loader
