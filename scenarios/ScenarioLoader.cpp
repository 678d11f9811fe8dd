// The loader's top level: the text parsed, the --set overrides applied to the tree, the scenario's top-level
// keys walked (each section is read in scenarios/loader/), and the tree written back as the record.
#include "scenarios/ScenarioLoader.h"

#include "core/Errors.h"
#include "scenarios/loader/Sections.h"
#include "scenarios/loader/YamlDocument.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

namespace pdamp {
namespace {

namespace fs = std::filesystem;
using loader::describe;
using loader::emitNode;
using loader::Entry;
using loader::join;
using loader::kSetSource;
using loader::lineOf;
using loader::Override;
using loader::YamlReader;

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

// Turns the YAML tree into a Scenario, checking every key against the schema in docs/scenario-reference.md:
// the top level here, each section in its own file (scenarios/loader/Sections.h).
Scenario readScenario(const YamlReader& in, const YAML::Node& rootNode) {
  const Entry root{rootNode, "", lineOf(rootNode)};
  in.requireMap(root, {"name", "container", "particles", "materials", "contact", "excitation", "gravity",
                       "simulation", "initial_state", "output", "sweep"});
  Scenario s;
  s.name = in.text(in.require(root, "name"));
  s.materials = loader::readMaterials(in, in.require(root, "materials"));
  s.container = loader::readContainer(in, in.require(root, "container"), s.materials);
  s.particles = loader::readParticles(in, in.require(root, "particles"), s.materials);
  loader::checkContainerScale(in, in.require(root, "container"), s.container, s.particles);
  if (auto e = in.find(root, "contact")) s.contact = loader::readContact(in, *e, s.materials);
  s.points = loader::readExcitationPoints(in, in.require(root, "excitation"));
  s.excitation = s.points.front();
  if (auto e = in.find(root, "sweep")) s.sweep = loader::readSweep(in, *e);
  if (auto e = in.find(root, "gravity")) s.gravity = in.vec3(*e, "a number", [](double) { return true; });
  if (auto e = in.find(root, "simulation")) s.simulation = loader::readSimulation(in, *e);
  if (auto e = in.find(root, "initial_state")) s.initialState = loader::readInitialState(in, *e);
  if (auto e = in.find(root, "output")) s.output = loader::readOutput(in, *e);
  return s;
}

} // namespace

Scenario loadScenarioText(const std::string& text, const std::string& fileNameForMessages,
                          const std::string& baseDir, const std::vector<std::string>& overrides) {
  const std::string& file = fileNameForMessages;
  YAML::Node root = loader::loadSingleDocument(text, file);

  try {
    std::vector<Override> applied;
    if (!overrides.empty() && !root.IsMap())
      throw InputError(file, lineOf(root), "",
                       "the scenario must be a map of keys before --set can change it");
    for (const std::string& o : overrides) applied.push_back(applyOverride(root, o));

    Scenario s = readScenario(YamlReader(file, baseDir, std::move(applied)), root);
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
