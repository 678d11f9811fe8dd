// `container:`: the shape with its own geometry key, inserts, orientation, walls, material and mass.
#include "scenarios/loader/Sections.h"

#include "containers/Container.h"
#include "containers/Orientation.h"
#include "containers/SizePlausibility.h"
#include "scenarios/loader/Plausible.h"

#include <algorithm>
#include <cstdio>

namespace pdamp::loader {
namespace {

CylinderSpec cylinder(const YamlReader& in, const Entry& e) {
  in.requireMap(e, {"radius", "height", "cap_offset", "axis"});
  CylinderSpec c;
  c.radius = in.magnitude(
      in.require(e, "radius"), "a number > 0 [m]", [](double x) { return x > 0; }, "a container length",
      kContainerLength);
  c.height = in.magnitude(
      in.require(e, "height"), "a number > 0 [m]", [](double x) { return x > 0; }, "a container length",
      kContainerLength);
  if (auto o = in.find(e, "cap_offset")) {
    c.capOffset = in.number(*o, "a number [m] (+ screws the cap out, - in)", [](double) { return true; });
    if (c.height + c.capOffset <= 0.0)
      in.failValue(*o, "screws the cap in past the bottom; allowed: cap_offset > -height");
  }
  if (auto a = in.find(e, "axis")) {
    const std::string axis = in.choice(*a, {"x", "y", "z"});
    c.axis = axis[0] - 'x';
  }
  return c;
}

MeshSpec meshSpec(const YamlReader& in, const Entry& e) {
  in.requireMap(e, {"file", "units", "scale", "rotation", "translation", "flat_angle_deg"});
  MeshSpec m;
  m.file = in.dataFile(in.require(e, "file"));
  m.units = in.choice(in.require(e, "units"), {"m", "mm", "in"});
  if (auto s = in.find(e, "scale")) m.scale = in.number(*s, "a number > 0", [](double x) { return x > 0; });
  if (auto r = in.find(e, "rotation")) {
    in.requireMap(*r, {"axis", "angle_deg"});
    const Entry axis = in.require(*r, "axis");
    m.rotationAxis = in.vec3(axis, "a number", [](double) { return true; });
    if (m.rotationAxis.norm() == 0.0) in.failValue(axis, "must not be the zero vector");
    m.rotationDeg = in.number(in.require(*r, "angle_deg"), "a number [deg]", [](double) { return true; });
  }
  if (auto t = in.find(e, "translation"))
    m.translation = in.vec3(*t, "a number [m]", [](double) { return true; });
  if (auto f = in.find(e, "flat_angle_deg"))
    m.flatAngleDeg = in.number(*f, "a number in [0, 30) [deg]", [](double x) { return x >= 0 && x < 30; });
  return m;
}

std::string fmtNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// orientation: {preset: x45 | y45 | corner}, {axis: [x, y, z], angle_deg: a} or {euler_deg: [a, b, c]};
// a bare preset name is accepted too.
void orientation(const YamlReader& in, const Entry& e, ContainerSpec& c) {
  if (e.node.IsScalar()) {
    const std::string name = in.choice(e, {"x45", "y45", "corner"});
    c.orientation = orientationPreset(name);
    c.orientationLabel = name;
    return;
  }
  in.requireMap(e, {"preset", "axis", "angle_deg", "euler_deg"});
  const auto preset = in.find(e, "preset"), axis = in.find(e, "axis"), angle = in.find(e, "angle_deg"),
             euler = in.find(e, "euler_deg");
  const int given = (preset ? 1 : 0) + (axis || angle ? 1 : 0) + (euler ? 1 : 0);
  if (given != 1) in.fail(e.line, e.key, "give exactly one of preset, {axis, angle_deg} or euler_deg");
  if (preset) {
    const std::string name = in.choice(*preset, {"x45", "y45", "corner"});
    c.orientation = orientationPreset(name);
    c.orientationLabel = name;
  } else if (euler) {
    const Vec3 a = in.vec3(*euler, "a number [deg]", [](double) { return true; });
    c.orientation = eulerRotation(a);
    c.orientationLabel =
        "euler_deg [" + fmtNumber(a.x()) + ", " + fmtNumber(a.y()) + ", " + fmtNumber(a.z()) + "]";
  } else {
    if (!axis || !angle) in.fail(e.line, e.key, "an axis-angle orientation needs both axis and angle_deg");
    const Vec3 ax = in.vec3(*axis, "a number", [](double) { return true; });
    if (ax.norm() == 0.0) in.failValue(*axis, "must not be the zero vector");
    const double deg = in.number(*angle, "a number [deg]", [](double) { return true; });
    c.orientation = axisAngleRotation(ax, deg);
    c.orientationLabel = "axis [" + fmtNumber(ax.x()) + ", " + fmtNumber(ax.y()) + ", " + fmtNumber(ax.z()) +
                         "] by " + fmtNumber(deg) + " deg";
  }
}

} // namespace

ContainerSpec readContainer(const YamlReader& in, const Entry& e, const MaterialMap& materials) {
  in.requireMap(e,
                {"shape", "size", "cylinder", "mesh", "orientation", "layers", "walls", "material", "mass"});
  ContainerSpec c;
  if (auto s = in.find(e, "shape")) c.shape = in.choice(*s, {"box", "cylinder", "mesh"});
  const auto size = in.find(e, "size");
  const auto cyl = in.find(e, "cylinder");
  const auto mesh = in.find(e, "mesh");
  // Each shape takes its own geometry key and no other's: a stray one is a mistake, not a default.
  auto refuse = [&](const std::optional<Entry>& k, const char* name) {
    if (k) in.fail(k->line, k->key, std::string("does not apply to shape ") + c.shape + "; " + name);
  };
  if (c.shape == "box") {
    refuse(cyl, "a box takes size: [x, y, z]");
    refuse(mesh, "a box takes size: [x, y, z]");
    if (size) {
      c.size = in.vec3(*size, "a number > 0 [m]", [](double x) { return x > 0; });
      for (int i = 0; i < 3; ++i) {
        const YAML::Node item = size->node[static_cast<std::size_t>(i)];
        in.checkRange(Entry{item, join(size->key, std::to_string(i)), lineOf(item)}, c.size[i],
                      "a container length", kContainerLength);
      }
    } else
      in.fail(e.line, join(e.key, "size"),
              "required key 'size' is missing (shape box: inner edge lengths [x, y, z] in m)");
  } else if (c.shape == "cylinder") {
    refuse(size, "a cylinder takes cylinder: {radius, height, cap_offset, axis}");
    refuse(mesh, "a cylinder takes cylinder: {radius, height, cap_offset, axis}");
    if (!cyl) in.fail(e.line, join(e.key, "cylinder"), "required key 'cylinder' is missing (shape cylinder)");
    c.cylinder = cylinder(in, *cyl);
  } else {
    refuse(size, "a mesh container takes mesh: {file, units, ...}");
    refuse(cyl, "a mesh container takes mesh: {file, units, ...}");
    if (!mesh) in.fail(e.line, join(e.key, "mesh"), "required key 'mesh' is missing (shape mesh)");
    c.mesh = meshSpec(in, *mesh);
  }
  if (auto o = in.find(e, "orientation")) orientation(in, *o, c);
  if (auto l = in.find(e, "layers")) {
    if (c.shape != "box") in.fail(l->line, l->key, "horizontal inserts are available for shape box only");
    in.requireMap(*l, {"count", "thickness"});
    c.layers.count =
        in.integer(in.require(*l, "count"), "an integer >= 0 (plates)", [](long long x) { return x >= 0; });
    if (auto t = in.find(*l, "thickness"))
      c.layers.thickness = in.number(*t, "a number >= 0 [m]", [](double x) { return x >= 0; });
    if (c.layers.count * c.layers.thickness >= c.size.z())
      in.fail(l->line, l->key,
              "the plates are thicker together than the box is high; allowed: count * thickness < size z");
  }
  if (auto w = in.find(e, "walls")) {
    const std::string mode = in.choice(*w, {"auto", "analytic", "mesh"});
    c.walls = mode == "mesh" ? WallMode::Mesh : mode == "analytic" ? WallMode::Analytic : WallMode::Auto;
    if (const std::string why = wallModeRefusal(c.shape, c.walls); !why.empty()) in.failValue(*w, why);
  }
  c.material = readMaterialName(in, in.require(e, "material"), materials);
  if (auto m = in.find(e, "mass"))
    c.mass = in.number(*m, "a number >= 0 [kg]", [](double x) { return x >= 0; });
  return c;
}

void checkContainerScale(const YamlReader& in, const Entry& e, const ContainerSpec& c,
                         const std::vector<ParticleGroupSpec>& particles) {
  if (c.shape != "box" && c.shape != "cylinder") return; // a mesh's size is checked at import
  double maxRadius = 0.0;
  for (const ParticleGroupSpec& p : particles) maxRadius = std::max(maxRadius, p.radius);
  Vec3 extent = c.size;
  if (c.shape == "cylinder") {
    extent = Vec3::Constant(2.0 * c.cylinder.radius);
    extent[c.cylinder.axis] = c.cylinder.height + c.cylinder.capOffset;
  }
  const std::string why = containerScaleProblem(c.shape, extent, maxRadius);
  if (why.empty()) return;
  const std::optional<Entry> at = in.find(e, c.shape == "box" ? "size" : "cylinder");
  if (at) in.failValue(*at, why);
  in.fail(e.line, e.key, why);
}

} // namespace pdamp::loader
