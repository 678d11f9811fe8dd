#pragma once
// The generic part of reading a scenario's YAML tree: a node with its dotted key and line, strict scalars,
// and a reader whose every complaint is an InputError naming the file (or the --set that set the value),
// the line and the key. The sections of the scenario (Sections.h) are read with it.
#include "core/Errors.h"
#include "core/Vec3.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace pdamp::loader {

// What errors in values set from the command line are attributed to (instead of a file and line).
inline constexpr const char* kSetSource = "--set";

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
int lineOf(const YAML::Node& node);
// "a.b" + "c" -> "a.b.c"; under the root (parent "") the name alone.
std::string join(const std::string& parent, std::string_view name);
// "a.b.c" -> "a.b"; a top-level key has the parent "".
std::string parentOf(const std::string& key);
// "a, b, c": the allowed names in a message.
std::string listNames(std::span<const std::string_view> names);
inline std::string listNames(std::initializer_list<std::string_view> names) {
  return listNames(std::span(names.begin(), names.size()));
}

// Quoted scalars (and explicit !!str) are strings in YAML: accepting "100" as a number would be a silent
// coercion.
bool isString(const YAML::Node& node);
// What a node is, for "got ..." in a message: "'100'", "the string '100'", "a list", "a map", "nothing
// (null)".
std::string describe(const YAML::Node& node);

// Strict number parsing: the whole scalar must be a finite number. yaml-cpp's as<double>() would also accept
// ".inf" and ".nan", which no scenario value can mean.
std::optional<double> parseDouble(const YAML::Node& node);

// The same for integers (no sign for unsigned types, no fraction, no exponent).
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
void emitNode(YAML::Emitter& out, const YAML::Node& node);

// A YAML value as one line of flow text (for an override and a case label).
std::string flowText(const YAML::Node& node);

// The plausible range of a physical magnitude, [lo, hi] in `unit`. Values outside it are typing or unit
// mistakes (a radius of 1e-300 m, 1e300 Hz), not designs, and would otherwise hang a run or exhaust memory
// long before any check downstream sees them. The ranges are in scenarios/loader/Plausible.h.
struct Range {
  double lo;
  double hi;
  const char* unit; // "" for a pure number
};

// Reads values out of the tree; every method either returns a valid value or throws.
class YamlReader {
public:
  YamlReader(std::string file, std::string baseDir, std::vector<Override> overrides)
      : file_(std::move(file)), baseDir_(std::move(baseDir)), overrides_(std::move(overrides)) {}

  // Values an override set are reported against the override (the file's line would point at the old value).
  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const;
  [[noreturn]] void failValue(const Entry& e, const std::string& message) const;
  // Checks that e is a map whose keys are all allowed and unique (yaml-cpp keeps duplicates and would
  // silently use the first).
  void requireMap(const Entry& e, std::initializer_list<std::string_view> allowed) const;
  // The entry `name` of a map, if present; require: the same, missing is an error.
  static std::optional<Entry> find(const Entry& map, std::string_view name);
  Entry require(const Entry& map, std::string_view name) const;
  // Scalars checked by `ok`; `what` names the allowed values in the message ("a number > 0 [m]").
  double number(const Entry& e, std::string_view what, bool (*ok)(double)) const;
  int integer(const Entry& e, std::string_view what, bool (*ok)(long long)) const;
  // A number (checked by `ok`, as number()) that must also lie inside `range`; `quantity` names it in the
  // message ("a particle radius").
  double magnitude(const Entry& e, std::string_view what, bool (*ok)(double), std::string_view quantity,
                   const Range& range) const;
  // Refuses a value read from `e` that lies outside `range`, with the range in the message.
  void checkRange(const Entry& e, double value, std::string_view quantity, const Range& range) const;
  std::string text(const Entry& e) const; // a non-empty string
  // One of the allowed names.
  std::string choice(const Entry& e, std::initializer_list<std::string_view> allowed) const;
  std::string choice(const Entry& e, std::span<const std::string_view> allowed) const;
  // [x, y, z], each element checked like number().
  Vec3 vec3(const Entry& e, std::string_view elementWhat, bool (*ok)(double)) const;
  // A data file named in the scenario: relative paths are looked up beside the scenario file, then in the
  // working directory.
  std::string dataFile(const Entry& f) const;
  // YAML's plain true/false only: yes/no/on/off are booleans in YAML 1.1 but strings in 1.2, so accepting
  // them would make the meaning depend on the reader.
  bool boolean(const Entry& e) const;

  // The scenario file's directory ("" = the working directory), against which relative paths resolve.
  const std::string& baseDir() const { return baseDir_; }

private:
  // A null value has the mark of whatever follows it, so report it on its key's line.
  static int valueLine(const Entry& e);

  std::string file_;
  std::string baseDir_;
  std::vector<Override> overrides_;
};

} // namespace pdamp::loader
