#include "scenarios/ScenarioLoader.h"

#include "containers/Orientation.h"
#include "core/Errors.h"
#include "core/Harmonic.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

// What errors in values set from the command line are attributed to (instead of a file and line).
constexpr const char* kSetSource = "--set";

// One applied override: the dotted path it set (spelled like the validator's keys) and its text as given.
struct Override {
  std::string path;
  std::string text;
};

// A node and where it sits: `key` is its full dotted path, `line` the 1-based line its key is written on
// (for list items and the root, the node's own line; 0 when unknown, e.g. for nodes an override created).
struct Entry {
  YAML::Node node;
  std::string key;
  int line = 0;
};

// yaml-cpp's marks are 0-based; Mark::null_mark() (nodes built in code) has line -1, which maps to 0 =
// unknown.
int lineOf(const YAML::Node& node) {
  return node.Mark().line + 1;
}

std::string join(const std::string& parent, std::string_view name) {
  return parent.empty() ? std::string(name) : parent + "." + std::string(name);
}

// "a.b.c" -> "a.b"; a top-level key has the parent "".
std::string parentOf(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

std::string listNames(std::initializer_list<std::string_view> names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// Quoted scalars (and explicit !!str) are strings in YAML: accepting "100" as a number would be a silent
// coercion.
bool isString(const YAML::Node& node) {
  return node.IsScalar() && (node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str");
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
  case YAML::NodeType::Scalar:
    return (isString(node) ? "the string '" : "'") + node.Scalar() + "'";
  case YAML::NodeType::Sequence:
    return "a list";
  case YAML::NodeType::Map:
    return "a map";
  default:
    return "nothing (null)";
  }
}

// Strict number parsing: the whole scalar must be a finite number. yaml-cpp's as<double>() would also accept
// ".inf" and ".nan", which no scenario value can mean.
std::optional<double> parseDouble(const YAML::Node& node) {
  if (!node.IsScalar() || isString(node)) return std::nullopt;
  std::string_view s = node.Scalar();
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1); // from_chars rejects a leading '+'
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

template <typename Int> std::optional<Int> parseInteger(const YAML::Node& node) {
  if (!node.IsScalar() || isString(node)) return std::nullopt;
  std::string_view s = node.Scalar();
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);
  Int value{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

// The record keeps the tree's flow/block layout and re-quotes quoted scalars, so that Scenario::text loads
// back to the same scenario (YAML::Emitter << node would write "100" unquoted, turning a string into a
// number).
void emitNode(YAML::Emitter& out, const YAML::Node& node) {
  switch (node.Type()) {
  case YAML::NodeType::Map:
    if (node.Style() == YAML::EmitterStyle::Flow) out << YAML::Flow;
    out << YAML::BeginMap;
    for (const auto& kv : node) {
      out << YAML::Key;
      emitNode(out, kv.first);
      out << YAML::Value;
      emitNode(out, kv.second);
    }
    out << YAML::EndMap;
    break;
  case YAML::NodeType::Sequence:
    if (node.Style() == YAML::EmitterStyle::Flow) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const auto& item : node) emitNode(out, item);
    out << YAML::EndSeq;
    break;
  case YAML::NodeType::Scalar:
    if (isString(node)) out << YAML::DoubleQuoted;
    out << node.Scalar();
    break;
  default:
    out << YAML::Null;
    break;
  }
}

// Splits "a.b.0" into its components; an empty component is a malformed key.
std::vector<std::string> splitKey(const std::string& key, const std::string& overrideText) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (parts.back().empty())
      throw InputError(kSetSource, 0, key, "empty component in KEY of --set " + overrideText);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// Applies one "KEY=VALUE" to the tree. Creates missing map keys (validation rejects the ones the schema does
// not allow) but never appends to a list or descends into a scalar: those are typos, not new settings.
Override applyOverride(YAML::Node& root, const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(kSetSource, 0, "",
                     "malformed override '" + text +
                         "'; expected KEY=VALUE, e.g. --set excitation.frequency_hz=60");
  const std::string key = text.substr(0, eq);
  const std::string valueText = text.substr(eq + 1);
  const std::vector<std::string> parts = splitKey(key, text);

  YAML::Node value;
  try {
    value = YAML::Load(valueText);
  } catch (const YAML::ParserException& e) {
    throw InputError(kSetSource, 0, key,
                     "VALUE '" + valueText + "' is not valid YAML (" + e.msg + ") in --set " + text);
  }

  // Node::reset rebinds `cur`; `cur = child` would overwrite the node it refers to (yaml-cpp semantics).
  YAML::Node cur;
  cur.reset(root);
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    const std::string where = walked.empty() ? "the scenario" : "'" + walked + "'";
    if (cur.IsSequence()) {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
      if (ec != std::errc() || end != part.data() + part.size())
        throw InputError(kSetSource, 0, key,
                         where + " is a list, so '" + part + "' must be an index 0.." +
                             std::to_string(cur.size() - 1) + ", in --set " + text);
      if (index >= cur.size())
        throw InputError(kSetSource, 0, key,
                         where + " has " + std::to_string(cur.size()) + " element(s), so there is no index " +
                             part + " (--set cannot append to a list), in --set " + text);
      if (last) {
        cur[index] = value;
      } else {
        YAML::Node next = cur[index];
        cur.reset(next);
      }
    } else if (cur.IsMap()) {
      std::optional<YAML::Node> found;
      for (const auto& kv : cur) {
        if (kv.first.IsScalar() && kv.first.Scalar() == part) {
          found = kv.second;
          break;
        }
      }
      if (last) {
        cur[part] = value;
      } else if (found) {
        cur.reset(*found);
      } else {
        cur[part] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = cur[part];
        cur.reset(next);
      }
    } else {
      throw InputError(kSetSource, 0, key,
                       where + " is " + describe(cur) + ", not a map or list, so it has no '" + part +
                           "', in --set " + text);
    }
    walked = join(walked, part);
  }
  return Override{key, text};
}

// Turns the YAML tree into a Scenario, checking every key against the schema in docs/scenario-reference.md.
class Validator {
public:
  Validator(std::string file, std::string baseDir, std::vector<Override> overrides)
      : file_(std::move(file)), baseDir_(std::move(baseDir)), overrides_(std::move(overrides)) {}

  Scenario build(const YAML::Node& rootNode) {
    const Entry root{rootNode, "", lineOf(rootNode)};
    requireMap(root, {"name", "container", "particles", "materials", "contact", "excitation", "gravity",
                      "simulation", "initial_state", "output", "sweep"});
    Scenario s;
    s.name = text(require(root, "name"));
    s.materials = materials(require(root, "materials"));
    s.container = container(require(root, "container"), s.materials);
    s.particles = particles(require(root, "particles"), s.materials);
    if (auto e = find(root, "contact")) s.contact = contact(*e, s.materials);
    s.points = excitationPoints(require(root, "excitation"));
    s.excitation = s.points.front();
    if (auto e = find(root, "sweep")) s.sweep = sweep(*e);
    if (auto e = find(root, "gravity")) s.gravity = vec3(*e, "a number", [](double) { return true; });
    if (auto e = find(root, "simulation")) s.simulation = simulation(*e);
    if (auto e = find(root, "initial_state")) s.initialState = initialState(*e);
    if (auto e = find(root, "output")) s.output = output(*e);
    return s;
  }

private:
  // Values an override set are reported against the override (the file's line would point at the old value).
  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      if (key == it->path || key.starts_with(it->path + "."))
        throw InputError(kSetSource, 0, key, message + " (from --set " + it->text + ")");
    }
    // A file value can also clash with an override inside or beside it (gamma in the file, amplitude_m from
    // --set): the file's line is right, but the user needs to see which override took part.
    std::string related;
    const std::string parent = parentOf(key);
    for (const Override& o : overrides_) {
      if (o.path.starts_with(key + ".") || (!parent.empty() && parentOf(o.path) == parent))
        related += (related.empty() ? " (after --set " : ", --set ") + o.text;
    }
    throw InputError(file_, line, key, message + (related.empty() ? "" : related + ")"));
  }

  // A null value has the mark of whatever follows it, so report it on its key's line.
  static int valueLine(const Entry& e) {
    return e.node.IsNull() || e.node.Mark().line < 0 ? e.line : lineOf(e.node);
  }
  [[noreturn]] void failValue(const Entry& e, const std::string& message) const {
    fail(valueLine(e), e.key, message);
  }

  // Checks that e is a map whose keys are all allowed and unique (yaml-cpp keeps duplicates and would
  // silently use the first).
  void requireMap(const Entry& e, std::initializer_list<std::string_view> allowed) const {
    if (!e.node.IsMap())
      failValue(e, std::string(e.key.empty() ? "the scenario" : "value") + " must be a map with keys " +
                       listNames(allowed) + ", got " + describe(e.node));
    std::set<std::string> seen;
    for (const auto& kv : e.node) {
      if (!kv.first.IsScalar())
        fail(lineOf(kv.first), e.key, "keys must be names, got " + describe(kv.first));
      const std::string& name = kv.first.Scalar();
      bool known = false;
      for (std::string_view a : allowed) known = known || a == name;
      if (!known)
        fail(lineOf(kv.first), join(e.key, name),
             "unknown key '" + name + "'; allowed: " + listNames(allowed));
      if (!seen.insert(name).second)
        fail(lineOf(kv.first), join(e.key, name), "duplicate key '" + name + "'");
    }
  }

  static std::optional<Entry> find(const Entry& map, std::string_view name) {
    for (const auto& kv : map.node) {
      if (kv.first.IsScalar() && kv.first.Scalar() == name)
        return Entry{kv.second, join(map.key, name), lineOf(kv.first)};
    }
    return std::nullopt;
  }

  Entry require(const Entry& map, std::string_view name) const {
    if (auto e = find(map, name)) return *e;
    fail(map.line, join(map.key, name), "required key '" + std::string(name) + "' is missing");
  }

  double number(const Entry& e, std::string_view what, bool (*ok)(double)) const {
    const std::optional<double> v = parseDouble(e.node);
    if (!v || !ok(*v)) failValue(e, "must be " + std::string(what) + ", got " + describe(e.node));
    return *v;
  }

  int integer(const Entry& e, std::string_view what, bool (*ok)(long long)) const {
    const std::optional<long long> v = parseInteger<long long>(e.node);
    if (!v || !ok(*v) || *v > std::numeric_limits<int>::max())
      failValue(e, "must be " + std::string(what) + ", got " + describe(e.node));
    return static_cast<int>(*v);
  }

  std::string text(const Entry& e) const {
    if (!e.node.IsScalar() || e.node.Scalar().empty())
      failValue(e, "must be a non-empty string, got " + describe(e.node));
    return e.node.Scalar();
  }

  std::string choice(const Entry& e, std::initializer_list<std::string_view> allowed) const {
    if (!e.node.IsScalar())
      failValue(e, "must be a name, got " + describe(e.node) + "; allowed: " + listNames(allowed));
    for (std::string_view a : allowed) {
      if (a == e.node.Scalar()) return e.node.Scalar();
    }
    failValue(e, "unknown value '" + e.node.Scalar() + "'; allowed: " + listNames(allowed));
  }

  Vec3 vec3(const Entry& e, std::string_view elementWhat, bool (*ok)(double)) const {
    if (!e.node.IsSequence() || e.node.size() != 3)
      failValue(e,
                "must be a list of 3 numbers [x, y, z], got " +
                    (e.node.IsSequence() ? "a list of " + std::to_string(e.node.size()) : describe(e.node)));
    Vec3 v;
    for (std::size_t i = 0; i < 3; ++i) {
      const YAML::Node item = e.node[i];
      v[static_cast<Eigen::Index>(i)] =
          number(Entry{item, join(e.key, std::to_string(i)), lineOf(item)}, elementWhat, ok);
    }
    return v;
  }

  std::string materialName(const Entry& e, const std::map<std::string, Material>& materials) const {
    std::string name = text(e);
    if (materials.count(name) == 0) {
      std::string defined;
      for (const auto& kv : materials) defined += (defined.empty() ? "" : ", ") + kv.first;
      failValue(e, "unknown material '" + name + "'; defined in materials: " + defined);
    }
    return name;
  }

  std::map<std::string, Material> materials(const Entry& e) const {
    if (!e.node.IsMap() || e.node.size() == 0)
      failValue(e,
                "must be a non-empty map of material name -> {density, youngs_modulus, poisson_ratio}, got " +
                    (e.node.IsMap() ? std::string("an empty map") : describe(e.node)));
    std::map<std::string, Material> out;
    for (const auto& kv : e.node) {
      if (!kv.first.IsScalar() || kv.first.Scalar().empty())
        fail(lineOf(kv.first), e.key, "material names must be non-empty strings, got " + describe(kv.first));
      const std::string& name = kv.first.Scalar();
      const Entry m{kv.second, join(e.key, name), lineOf(kv.first)};
      if (out.count(name) != 0) fail(m.line, m.key, "duplicate material '" + name + "'");
      requireMap(m, {"density", "youngs_modulus", "poisson_ratio"});
      Material mat;
      mat.name = name;
      mat.density = number(require(m, "density"), "a number > 0 [kg/m^3]", [](double x) { return x > 0; });
      mat.youngsModulus =
          number(require(m, "youngs_modulus"), "a number > 0 [Pa]", [](double x) { return x > 0; });
      // Isotropic elasticity needs -1 < nu < 0.5; at 0.5 the contact modulus E/(1 - nu^2) stays finite but
      // the material is incompressible, which no DEM grain is.
      mat.poissonRatio = number(require(m, "poisson_ratio"), "a number in (-1, 0.5)",
                                [](double x) { return x > -1 && x < 0.5; });
      out.emplace(name, mat);
    }
    return out;
  }

  ContainerSpec container(const Entry& e, const std::map<std::string, Material>& materials) const {
    requireMap(e,
               {"shape", "size", "cylinder", "mesh", "orientation", "layers", "walls", "material", "mass"});
    ContainerSpec c;
    if (auto s = find(e, "shape")) c.shape = choice(*s, {"box", "cylinder", "mesh"});
    const auto size = find(e, "size");
    const auto cyl = find(e, "cylinder");
    const auto mesh = find(e, "mesh");
    // Each shape takes its own geometry key and no other's: a stray one is a mistake, not a default.
    auto refuse = [&](const std::optional<Entry>& k, const char* name) {
      if (k) fail(k->line, k->key, std::string("does not apply to shape ") + c.shape + "; " + name);
    };
    if (c.shape == "box") {
      refuse(cyl, "a box takes size: [x, y, z]");
      refuse(mesh, "a box takes size: [x, y, z]");
      if (size)
        c.size = vec3(*size, "a number > 0 [m]", [](double x) { return x > 0; });
      else
        fail(e.line, join(e.key, "size"),
             "required key 'size' is missing (shape box: inner edge lengths [x, y, z] in m)");
    } else if (c.shape == "cylinder") {
      refuse(size, "a cylinder takes cylinder: {radius, height, cap_offset, axis}");
      refuse(mesh, "a cylinder takes cylinder: {radius, height, cap_offset, axis}");
      if (!cyl) fail(e.line, join(e.key, "cylinder"), "required key 'cylinder' is missing (shape cylinder)");
      c.cylinder = cylinder(*cyl);
    } else {
      refuse(size, "a mesh container takes mesh: {file, units, ...}");
      refuse(cyl, "a mesh container takes mesh: {file, units, ...}");
      if (!mesh) fail(e.line, join(e.key, "mesh"), "required key 'mesh' is missing (shape mesh)");
      c.mesh = meshSpec(*mesh);
    }
    if (auto o = find(e, "orientation")) orientation(*o, c);
    if (auto l = find(e, "layers")) {
      if (c.shape != "box") fail(l->line, l->key, "horizontal inserts are available for shape box only");
      requireMap(*l, {"count", "thickness"});
      c.layers.count =
          integer(require(*l, "count"), "an integer >= 0 (plates)", [](long long x) { return x >= 0; });
      if (auto t = find(*l, "thickness"))
        c.layers.thickness = number(*t, "a number >= 0 [m]", [](double x) { return x >= 0; });
      if (c.layers.count * c.layers.thickness >= c.size.z())
        fail(l->line, l->key,
             "the plates are thicker together than the box is high; allowed: count * thickness < size z");
    }
    if (auto w = find(e, "walls")) {
      const std::string mode = choice(*w, {"auto", "analytic", "mesh"});
      c.walls = mode == "mesh" ? WallMode::Mesh : mode == "analytic" ? WallMode::Analytic : WallMode::Auto;
      if (c.walls == WallMode::Analytic && c.shape == "mesh")
        failValue(*w, "a mesh container has no analytic walls; allowed here: auto, mesh");
    }
    c.material = materialName(require(e, "material"), materials);
    if (auto m = find(e, "mass")) c.mass = number(*m, "a number >= 0 [kg]", [](double x) { return x >= 0; });
    return c;
  }

  CylinderSpec cylinder(const Entry& e) const {
    requireMap(e, {"radius", "height", "cap_offset", "axis"});
    CylinderSpec c;
    c.radius = number(require(e, "radius"), "a number > 0 [m]", [](double x) { return x > 0; });
    c.height = number(require(e, "height"), "a number > 0 [m]", [](double x) { return x > 0; });
    if (auto o = find(e, "cap_offset")) {
      c.capOffset = number(*o, "a number [m] (+ screws the cap out, - in)", [](double) { return true; });
      if (c.height + c.capOffset <= 0.0)
        failValue(*o, "screws the cap in past the bottom; allowed: cap_offset > -height");
    }
    if (auto a = find(e, "axis")) {
      const std::string axis = choice(*a, {"x", "y", "z"});
      c.axis = axis[0] - 'x';
    }
    return c;
  }

  MeshSpec meshSpec(const Entry& e) const {
    requireMap(e, {"file", "units", "scale", "rotation", "translation", "flat_angle_deg"});
    MeshSpec m;
    m.file = dataFile(require(e, "file"));
    m.units = choice(require(e, "units"), {"m", "mm", "in"});
    if (auto s = find(e, "scale")) m.scale = number(*s, "a number > 0", [](double x) { return x > 0; });
    if (auto r = find(e, "rotation")) {
      requireMap(*r, {"axis", "angle_deg"});
      const Entry axis = require(*r, "axis");
      m.rotationAxis = vec3(axis, "a number", [](double) { return true; });
      if (m.rotationAxis.norm() == 0.0) failValue(axis, "must not be the zero vector");
      m.rotationDeg = number(require(*r, "angle_deg"), "a number [deg]", [](double) { return true; });
    }
    if (auto t = find(e, "translation"))
      m.translation = vec3(*t, "a number [m]", [](double) { return true; });
    if (auto f = find(e, "flat_angle_deg"))
      m.flatAngleDeg = number(*f, "a number in [0, 30) [deg]", [](double x) { return x >= 0 && x < 30; });
    return m;
  }

  // orientation: {preset: x45 | y45 | corner}, {axis: [x, y, z], angle_deg: a} or {euler_deg: [a, b, c]};
  // a bare preset name is accepted too.
  void orientation(const Entry& e, ContainerSpec& c) const {
    if (e.node.IsScalar()) {
      const std::string name = choice(e, {"x45", "y45", "corner"});
      c.orientation = orientationPreset(name);
      c.orientationLabel = name;
      return;
    }
    requireMap(e, {"preset", "axis", "angle_deg", "euler_deg"});
    const auto preset = find(e, "preset"), axis = find(e, "axis"), angle = find(e, "angle_deg"),
               euler = find(e, "euler_deg");
    const int given = (preset ? 1 : 0) + (axis || angle ? 1 : 0) + (euler ? 1 : 0);
    if (given != 1) fail(e.line, e.key, "give exactly one of preset, {axis, angle_deg} or euler_deg");
    if (preset) {
      const std::string name = choice(*preset, {"x45", "y45", "corner"});
      c.orientation = orientationPreset(name);
      c.orientationLabel = name;
    } else if (euler) {
      const Vec3 a = vec3(*euler, "a number [deg]", [](double) { return true; });
      c.orientation = eulerRotation(a);
      c.orientationLabel =
          "euler_deg [" + fmtNumber(a.x()) + ", " + fmtNumber(a.y()) + ", " + fmtNumber(a.z()) + "]";
    } else {
      if (!axis || !angle) fail(e.line, e.key, "an axis-angle orientation needs both axis and angle_deg");
      const Vec3 ax = vec3(*axis, "a number", [](double) { return true; });
      if (ax.norm() == 0.0) failValue(*axis, "must not be the zero vector");
      const double deg = number(*angle, "a number [deg]", [](double) { return true; });
      c.orientation = axisAngleRotation(ax, deg);
      c.orientationLabel = "axis [" + fmtNumber(ax.x()) + ", " + fmtNumber(ax.y()) + ", " +
                           fmtNumber(ax.z()) + "] by " + fmtNumber(deg) + " deg";
    }
  }

  static std::string fmtNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }

  std::vector<ParticleGroupSpec> particles(const Entry& e,
                                           const std::map<std::string, Material>& materials) const {
    if (!e.node.IsSequence() || e.node.size() == 0)
      failValue(e, "must be a non-empty list of particle groups {count, radius, material}, got " +
                       (e.node.IsSequence() ? std::string("an empty list") : describe(e.node)));
    std::vector<ParticleGroupSpec> out;
    for (std::size_t i = 0; i < e.node.size(); ++i) {
      const YAML::Node item = e.node[i];
      const Entry g{item, join(e.key, std::to_string(i)), item.Mark().line < 0 ? e.line : lineOf(item)};
      requireMap(g, {"count", "radius", "material"});
      ParticleGroupSpec p;
      p.count = integer(require(g, "count"), "an integer >= 1", [](long long x) { return x >= 1; });
      p.radius = number(require(g, "radius"), "a number > 0 [m]", [](double x) { return x > 0; });
      p.material = materialName(require(g, "material"), materials);
      out.push_back(p);
    }
    return out;
  }

  // One pair's restitution: a number in (0, 1), {table: FILE} or {model: thornton}.
  RestitutionSpec restitutionSpec(const Entry& e) const {
    RestitutionSpec r;
    if (e.node.IsScalar()) {
      r.value = number(e, "a number in (0, 1), {table: FILE} or {model: thornton}",
                       [](double x) { return x > 0 && x < 1; });
      return r;
    }
    if (!e.node.IsMap())
      failValue(e, "must be a number in (0, 1), {table: FILE} or {model: thornton}, got " + describe(e.node));
    requireMap(e, {"table", "model"});
    const auto table = find(e, "table");
    const auto model = find(e, "model");
    if (table && model) fail(e.line, e.key, "give either table or model, not both");
    if (table) {
      r.kind = RestitutionSpec::Kind::Table;
      r.table = dataFile(*table);
    } else if (model) {
      choice(*model, {"thornton"});
      r.kind = RestitutionSpec::Kind::Thornton;
    } else {
      fail(e.line, e.key, "needs table: FILE or model: thornton");
    }
    return r;
  }

  // contact.restitution: one spec for every pair, or a map of material pairs "A-B" (plus an optional
  // "default") to specs.
  void restitution(const Entry& e, const std::map<std::string, Material>& mats, ContactSpec& c) const {
    const bool perPair = e.node.IsMap() && !find(e, "table") && !find(e, "model");
    if (!perPair) {
      c.restitution = restitutionSpec(e);
      return;
    }
    for (const auto& kv : e.node) {
      const std::string name = kv.first.Scalar();
      const Entry item{kv.second, join(e.key, name), lineOf(kv.first)};
      if (name == "default") {
        c.restitution = restitutionSpec(item);
        continue;
      }
      const auto dash = name.find('-');
      std::string a = dash == std::string::npos ? name : name.substr(0, dash);
      std::string b = dash == std::string::npos ? "" : name.substr(dash + 1);
      if (dash == std::string::npos || !mats.count(a) || !mats.count(b)) {
        std::string names;
        for (const auto& [n, m] : mats) names += (names.empty() ? "" : ", ") + n;
        fail(item.line, item.key,
             "a per-pair restitution key must be MATERIAL-MATERIAL (materials: " + names +
                 ") or 'default', got '" + name + "'");
      }
      if (b < a) std::swap(a, b);
      if (!c.pairRestitution.emplace(std::make_pair(a, b), restitutionSpec(item)).second)
        fail(item.line, item.key, "the pair " + a + "-" + b + " is given twice");
    }
  }

  // A data file named in the scenario: relative paths are looked up beside the scenario file, then in the
  // working directory.
  std::string dataFile(const Entry& f) const {
    const std::string name = text(f);
    fs::path path(name);
    std::error_code ec;
    if (path.is_relative() && !baseDir_.empty()) {
      const fs::path beside = (fs::path(baseDir_) / path).lexically_normal();
      if (fs::is_regular_file(beside, ec)) return beside.string();
    }
    if (fs::is_regular_file(path, ec)) return path.lexically_normal().string();
    failValue(f, "file '" + name +
                     "' not found (relative paths are looked up beside the scenario file, then in "
                     "the working directory)");
  }

  ContactSpec contact(const Entry& e, const std::map<std::string, Material>& mats) const {
    requireMap(e, {"normal", "restitution", "friction", "reference_speed_m_s"});
    ContactSpec c;
    std::string law = "gonthier";
    if (auto n = find(e, "normal")) {
      law = choice(*n, {"gonthier", "liggghts-hertz", "linear"});
      c.normal = law == "liggghts-hertz" ? NormalLaw::LiggghtsHertz
                 : law == "linear"       ? NormalLaw::Linear
                                         : NormalLaw::Gonthier;
    }
    const bool liggghts = c.normal == NormalLaw::LiggghtsHertz;
    if (auto v = find(e, "reference_speed_m_s")) {
      if (c.normal != NormalLaw::Linear)
        failValue(*v, "only the linear normal law has a reference speed (contact.normal is " + law + ")");
      c.referenceSpeed = number(*v, "a speed > 0 [m/s]", [](double x) { return x > 0; });
    }
    if (auto r = find(e, "restitution")) {
      restitution(*r, mats, c);
      // Only Gonthier's law reads e per contact; the others fix their dashpot from one e per pair.
      bool constant = c.restitution.kind == RestitutionSpec::Kind::Constant;
      for (const auto& [pair, spec] : c.pairRestitution)
        constant = constant && spec.kind == RestitutionSpec::Kind::Constant;
      if (!constant && c.normal != NormalLaw::Gonthier)
        failValue(*r,
                  "the " + law +
                      " normal law takes a constant restitution (a number 0 < e < 1, per pair if needed); "
                      "an e(v) table or model needs contact.normal: gonthier");
    }
    if (liggghts) c.friction.model = FrictionModel::History;
    if (auto f = find(e, "friction")) {
      requireMap(*f, {"model", "mu", "tau"});
      if (auto m = find(*f, "model")) {
        const std::string model = choice(*m, {"none", "sliding", "sticking", "history"});
        if (liggghts && model != "history")
          failValue(*m, "contact.normal liggghts-hertz comes with LIGGGHTS' tangential history model; give "
                        "model: history or leave it out (got " +
                            model + ")");
        if (!liggghts && model == "history")
          failValue(*m,
                    "the history model is the tangential model of contact.normal liggghts-hertz (normal is " +
                        law + ")");
        c.friction.model = model == "none"      ? FrictionModel::None
                           : model == "sliding" ? FrictionModel::Sliding
                           : model == "history" ? FrictionModel::History
                                                : FrictionModel::Sticking;
      }
      if (auto mu = find(*f, "mu"))
        c.friction.mu = number(*mu, "a number >= 0", [](double x) { return x >= 0; });
      if (auto tau = find(*f, "tau")) {
        if (liggghts)
          failValue(*tau, "tau regularises the sliding law; the liggghts-hertz history model has none");
        c.friction.tau = number(*tau, "a number > 0 [s/m]", [](double x) { return x > 0; });
      }
    }
    return c;
  }

  // excitation: one point {frequency_hz, gamma | amplitude_m}, a grid {frequency_hz: AXIS, gamma |
  // amplitude_m: AXIS} or a list of points; the direction is shared.
  std::vector<ExcitationSpec> excitationPoints(const Entry& e) const {
    requireMap(e, {"direction", "frequency_hz", "gamma", "amplitude_m", "grid", "points"});
    Vec3 direction(1, 0, 0);
    if (auto d = find(e, "direction")) {
      const Vec3 dir = vec3(*d, "a number", [](double) { return true; });
      if (!(dir.norm() > 0)) failValue(*d, "must not be the zero vector");
      direction = dir.normalized();
    }
    const auto grid = find(e, "grid");
    const auto points = find(e, "points");
    const bool single = find(e, "frequency_hz") || find(e, "gamma") || find(e, "amplitude_m");
    if ((grid ? 1 : 0) + (points ? 1 : 0) + (single ? 1 : 0) != 1)
      fail(e.line, e.key,
           "give exactly one of: frequency_hz with gamma or amplitude_m (one point), grid: {frequency_hz, "
           "gamma "
           "| amplitude_m}, or points: [...]");
    std::vector<ExcitationSpec> out;
    if (single) {
      out.push_back(excitation(e, direction));
    } else if (grid) {
      requireMap(*grid, {"frequency_hz", "gamma", "amplitude_m"});
      const std::vector<double> f = gridAxis(require(*grid, "frequency_hz"), "a frequency > 0 [Hz]");
      const auto g = find(*grid, "gamma");
      const auto a = find(*grid, "amplitude_m");
      if ((g ? 1 : 0) + (a ? 1 : 0) != 1)
        fail(grid->line, grid->key, "needs exactly one of gamma or amplitude_m beside frequency_hz");
      const std::vector<double> second = gridAxis(g ? *g : *a, g ? "a Gamma > 0" : "an amplitude > 0 [m]");
      for (double v : second)
        for (double hz : f) out.push_back(excitationPoint(direction, hz, g ? v : 0.0, g ? 0.0 : v));
    } else {
      if (!points->node.IsSequence() || points->node.size() == 0)
        failValue(*points,
                  "must be a non-empty list of {frequency_hz, gamma | amplitude_m}, got " +
                      (points->node.IsSequence() ? std::string("an empty list") : describe(points->node)));
      for (std::size_t i = 0; i < points->node.size(); ++i) {
        const YAML::Node item = points->node[i];
        const Entry p{item, join(points->key, std::to_string(i)), lineOf(item)};
        requireMap(p, {"frequency_hz", "gamma", "amplitude_m"});
        out.push_back(excitation(p, direction));
      }
    }
    return out;
  }

  static ExcitationSpec excitationPoint(const Vec3& direction, double hz, double gamma, double amplitude) {
    ExcitationSpec x;
    x.direction = direction;
    x.frequencyHz = hz;
    const double omega = angularFrequency(hz);
    x.gamma = gamma > 0 ? gamma : gammaFromStroke(amplitude, omega);
    x.amplitude = gamma > 0 ? strokeFromGamma(gamma, omega) : amplitude;
    return x;
  }

  // A grid axis: {from, to, count, spacing: log | linear} or an explicit list of values.
  std::vector<double> gridAxis(const Entry& e, const std::string& what) const {
    auto positive = [](double v) { return v > 0; };
    std::vector<double> out;
    if (e.node.IsSequence()) {
      if (e.node.size() == 0) failValue(e, "is an empty list: a grid axis needs at least one value");
      for (std::size_t i = 0; i < e.node.size(); ++i) {
        const YAML::Node item = e.node[i];
        out.push_back(number(Entry{item, join(e.key, std::to_string(i)), lineOf(item)}, what, positive));
      }
      return out;
    }
    if (!e.node.IsMap())
      failValue(e, "must be {from, to, count, spacing: log | linear} or a list of values, got " +
                       describe(e.node));
    requireMap(e, {"from", "to", "count", "spacing"});
    const double from = number(require(e, "from"), what, positive);
    const Entry toEntry = require(e, "to");
    const double to = number(toEntry, what, positive);
    if (to < from) failValue(toEntry, "must not be below from (" + describe(require(e, "from").node) + ")");
    const Entry countEntry = require(e, "count");
    const int count = integer(countEntry, "an integer >= 1 (an empty grid has no points)",
                              [](long long x) { return x >= 1; });
    if (count == 1 && to != from) failValue(countEntry, "is 1, so from and to must be equal");
    bool log = true;
    if (auto sp = find(e, "spacing")) log = choice(*sp, {"log", "linear"}) == "log";
    for (int k = 0; k < count; ++k) {
      const double t = count == 1 ? 0.0 : static_cast<double>(k) / (count - 1);
      out.push_back(log ? from * std::pow(to / from, t) : from + (to - from) * t);
    }
    out.back() = to; // exact end point
    return out;
  }

  // sweep: {KEY: [values...], ..., variants: {NAME: {KEY: VALUE, ...}, ...}}
  std::vector<SweepAxis> sweep(const Entry& e) const {
    if (!e.node.IsMap() || e.node.size() == 0)
      failValue(
          e, "must be a map of scenario keys to lists of values (or variants: {NAME: {KEY: VALUE}}), got " +
                 (e.node.IsMap() ? std::string("an empty map") : describe(e.node)));
    std::vector<SweepAxis> axes;
    std::set<std::string> seen;
    for (const auto& kv : e.node) {
      if (!kv.first.IsScalar()) fail(lineOf(kv.first), e.key, "keys must be dotted scenario keys");
      const std::string key = kv.first.Scalar();
      const Entry values{kv.second, join(e.key, key), lineOf(kv.first)};
      if (!seen.insert(key).second) fail(values.line, values.key, "duplicate sweep key '" + key + "'");
      SweepAxis axis;
      axis.key = key;
      axis.line = values.line;
      if (key == "variants") {
        if (!values.node.IsMap() || values.node.size() == 0)
          failValue(values, "must be a non-empty map of variant names to maps of KEY: VALUE");
        for (const auto& v : values.node) {
          const Entry variant{v.second, join(values.key, v.first.Scalar()), lineOf(v.first)};
          if (!variant.node.IsMap() || variant.node.size() == 0)
            failValue(variant, "a variant must be a non-empty map of scenario keys to values");
          SweepValue value;
          value.label = v.first.Scalar();
          JsonText json;
          for (const auto& setting : variant.node) {
            checkSweepKey(
                Entry{setting.second, join(variant.key, setting.first.Scalar()), lineOf(setting.first)},
                setting.first.Scalar());
            value.overrides.push_back(setting.first.Scalar() + "=" + flowText(setting.second));
            json.add(setting.first.Scalar(), flowText(setting.second));
          }
          value.json = json.str();
          axis.values.push_back(value);
        }
      } else {
        checkSweepKey(values, key);
        if (!values.node.IsSequence() || values.node.size() == 0)
          failValue(values,
                    "must be a non-empty list of the values '" + key + "' takes, got " +
                        (values.node.IsSequence() ? std::string("an empty list") : describe(values.node)));
        for (std::size_t i = 0; i < values.node.size(); ++i) {
          const std::string text = flowText(values.node[i]);
          JsonText json;
          json.add(key, text);
          axis.values.push_back({text, {key + "=" + text}, json.str()});
        }
      }
      axes.push_back(axis);
    }
    return axes;
  }

  // Keys a sweep may not touch: the scenario's identity and the sweep itself.
  void checkSweepKey(const Entry& e, const std::string& key) const {
    if (key.empty() || key == "name" || key == "sweep" || key.rfind("sweep.", 0) == 0)
      fail(e.line, e.key,
           "a sweep cannot set '" + key + "'; sweep scenario keys such as gravity or container.size");
  }

  // A YAML value as one line of flow text (for the override and the case label).
  static std::string flowText(const YAML::Node& node) {
    YAML::Emitter out;
    out << YAML::Flow;
    emitNode(out, node);
    return out.c_str();
  }

  // A JSON object of swept keys to their values (YAML flow text is JSON for numbers and lists; names are
  // quoted, and so are maps, whose flow YAML is not JSON).
  struct JsonText {
    std::string body;
    void add(const std::string& key, const std::string& yaml) {
      const bool plain = !yaml.empty() && (yaml[0] == '[' || yaml[0] == '-' ||
                                           std::isdigit(static_cast<unsigned char>(yaml[0])));
      std::string value = plain ? yaml : quote(yaml);
      body += (body.empty() ? "" : ", ") + quote(key) + ": " + value;
    }
    static std::string quote(const std::string& t) {
      std::string q = "\"";
      for (char c : t) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
      }
      return q + "\"";
    }
    std::string str() const { return "{" + body + "}"; }
  };

  ExcitationSpec excitation(const Entry& e, const Vec3& direction) const {
    ExcitationSpec x;
    x.direction = direction;
    x.frequencyHz = number(require(e, "frequency_hz"), "a number > 0 [Hz]", [](double v) { return v > 0; });
    const std::optional<Entry> gamma = find(e, "gamma");
    const std::optional<Entry> amplitude = find(e, "amplitude_m");
    if (gamma && amplitude) fail(e.line, e.key, "gamma and amplitude_m are both given; give exactly one");
    if (!gamma && !amplitude)
      fail(e.line, e.key, "needs exactly one of gamma (> 0) or amplitude_m (> 0) [m]; neither is given");
    const double omega = angularFrequency(x.frequencyHz);
    // Gamma = X Omega^2 / g0 with standard gravity, whatever the scenario's gravity vector (see Scenario.h).
    if (gamma) {
      x.gamma = number(*gamma, "a number > 0", [](double v) { return v > 0; });
      x.amplitude = strokeFromGamma(x.gamma, omega);
    } else {
      x.amplitude = number(*amplitude, "a number > 0 [m]", [](double v) { return v > 0; });
      x.gamma = gammaFromStroke(x.amplitude, omega);
    }
    return x;
  }

  SimulationSpec simulation(const Entry& e) const {
    requireMap(e, {"periods", "discard_periods", "integrator", "container_path", "dt", "seed", "realisations",
                   "threads"});
    SimulationSpec s;
    if (auto r = find(e, "realisations"))
      s.realisations = integer(*r, "an integer >= 1 (independently filled beds per point)",
                               [](long long x) { return x >= 1; });
    if (auto p = find(e, "periods"))
      s.periods = integer(*p, "an integer >= 1", [](long long x) { return x >= 1; });
    if (auto d = find(e, "discard_periods")) {
      s.discardPeriods = integer(*d, "an integer >= 0", [](long long x) { return x >= 0; });
      if (s.discardPeriods >= s.periods)
        failValue(*d, "must be less than periods (" + std::to_string(s.periods) +
                          ") so that some periods are "
                          "evaluated, got " +
                          describe(d->node));
    } else if (s.discardPeriods >= s.periods) {
      fail(e.line, join(e.key, "discard_periods"),
           "the default discard_periods (" + std::to_string(s.discardPeriods) +
               ") is not less than periods (" + std::to_string(s.periods) +
               "); set discard_periods explicitly");
    }
    if (auto i = find(e, "integrator")) {
      s.integrator = choice(*i, {"gear5", "verlet"}) == "gear5" ? IntegratorChoice::Gear5
                                                                : IntegratorChoice::VelocityVerlet;
    }
    if (auto c = find(e, "container_path"))
      s.liggghtsWiggle = choice(*c, {"exact", "liggghts-wiggle"}) == "liggghts-wiggle";
    if (auto dt = find(e, "dt")) {
      if (dt->node.IsScalar() && dt->node.Scalar() == "auto") {
        s.dt.reset();
      } else if (dt->node.IsMap()) {
        requireMap(*dt, {"steps_per_contact"});
        s.stepsPerContact =
            number(require(*dt, "steps_per_contact"), "a number >= 1 (steps per Hertz contact time t_c)",
                   [](double x) { return x >= 1; });
      } else {
        s.dt =
            number(*dt, "'auto', {steps_per_contact: N} or a number > 0 [s]", [](double x) { return x > 0; });
      }
    }
    if (auto t = find(e, "threads")) {
      if (t->node.IsScalar() && t->node.Scalar() == "auto")
        s.threads = 0;
      else
        s.threads = integer(*t, "'auto' or an integer >= 1 (threads of one point's step loop)",
                            [](long long x) { return x >= 1 && x <= 1024; });
    }
    if (auto seed = find(e, "seed")) {
      const std::optional<unsigned long> v = parseInteger<unsigned long>(seed->node);
      if (!v) failValue(*seed, "must be a non-negative integer, got " + describe(seed->node));
      s.seed = *v;
    }
    return s;
  }

  InitialStateSpec initialState(const Entry& e) const {
    requireMap(e, {"file", "fill", "fill_direction"});
    InitialStateSpec spec;
    const auto fill = find(e, "fill");
    const auto file = find(e, "file");
    const auto direction = find(e, "fill_direction");
    if (fill && file) fail(e.line, e.key, "give either file or fill, not both");
    if (direction) {
      if (file)
        fail(direction->line, direction->key, "a state read from a file is not filled: drop fill_direction");
      const Vec3 d = vec3(*direction, "a number", [](double x) { return std::isfinite(x); });
      if (!(d.norm() > 0.0)) failValue(*direction, "must be a non-zero vector [x, y, z]");
      spec.fillDirection = d.normalized();
      if (!fill) return spec;
    }
    if (fill) {
      spec.fill =
          choice(*fill, {"random", "ordered"}) == "ordered" ? FillMethod::Ordered : FillMethod::Random;
      return spec;
    }
    if (!file) fail(e.line, e.key, "needs file: STATE.csv or fill: random|ordered");
    const Entry f = *file;
    const std::string name = text(f);
    fs::path path(name);
    if (path.is_relative() && !baseDir_.empty()) path = fs::path(baseDir_) / path;
    path = path.lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      failValue(f, "file '" + name + "' not found (looked for '" + path.string() +
                       "'; relative paths are taken from the scenario file's directory)");
    spec.file = path.string();
    return spec;
  }

  // YAML's plain true/false only: yes/no/on/off are booleans in YAML 1.1 but strings in 1.2, so accepting
  // them would make the meaning depend on the reader.
  bool boolean(const Entry& e) const {
    if (e.node.IsScalar() && !isString(e.node)) {
      const std::string& v = e.node.Scalar();
      if (v == "true" || v == "True" || v == "TRUE") return true;
      if (v == "false" || v == "False" || v == "FALSE") return false;
    }
    failValue(e, "must be true or false, got " + describe(e.node));
  }

  OutputSpec output(const Entry& e) const {
    requireMap(e, {"series", "series_stride", "snapshots"});
    OutputSpec o;
    if (auto v = find(e, "series")) o.series = boolean(*v);
    if (auto v = find(e, "series_stride"))
      o.seriesStride =
          integer(*v, "an integer >= 1 (steps between samples)", [](long long x) { return x >= 1; });
    if (auto v = find(e, "snapshots")) {
      const std::string what = "must be none, crossings or an integer N >= 1 (snapshots per period), got ";
      if (!v->node.IsScalar()) failValue(*v, what + describe(v->node));
      const std::string& name = v->node.Scalar();
      if (name == "none") {
        o.snapshots = SnapshotTiming::None;
      } else if (name == "crossings") {
        o.snapshots = SnapshotTiming::Crossings;
      } else {
        const std::optional<long long> n = parseInteger<long long>(v->node);
        if (!n || *n < 1 || *n > std::numeric_limits<int>::max()) failValue(*v, what + describe(v->node));
        o.snapshots = SnapshotTiming::PerPeriod;
        o.snapshotsPerPeriod = static_cast<int>(*n);
      }
    }
    return o;
  }

  std::string file_;
  std::string baseDir_;
  std::vector<Override> overrides_;
};

} // namespace

Scenario loadScenarioText(const std::string& text, const std::string& fileNameForMessages,
                          const std::string& baseDir, const std::vector<std::string>& overrides) {
  const std::string& file = fileNameForMessages;
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (docs.empty() || (docs.size() == 1 && docs[0].IsNull()))
    throw InputError(
        file, 0, "",
        "the scenario is empty; required keys: name, container, particles, materials, excitation");
  if (docs.size() > 1)
    throw InputError(file, lineOf(docs[1]), "",
                     "a scenario file holds one YAML document, found " + std::to_string(docs.size()) +
                         " (remove the extra '---')");
  YAML::Node root = docs[0];

  try {
    std::vector<Override> applied;
    if (!overrides.empty() && !root.IsMap())
      throw InputError(file, lineOf(root), "",
                       "the scenario must be a map of keys before --set can change it");
    for (const std::string& o : overrides) applied.push_back(applyOverride(root, o));

    Scenario s = Validator(file, baseDir, std::move(applied)).build(root);
    s.sourceFile = file;
    YAML::Emitter out;
    emitNode(out, root);
    s.text = std::string(out.c_str()) + "\n";
    return s;
  } catch (const YAML::Exception& e) {
    // Only reachable through a yaml-cpp bug or limit; still report it as bad input with a place.
    throw InputError(file, e.mark.line + 1, "", e.msg);
  }
}

Scenario loadScenarioFile(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, 0, "", "cannot open scenario file: no such file");
  if (fs::is_directory(path, ec))
    throw InputError(path, 0, "", "cannot open scenario file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "cannot read scenario file");
  return loadScenarioText(text.str(), path, fs::path(path).parent_path().string(), overrides);
}

} // namespace pdamp
