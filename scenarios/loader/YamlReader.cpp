#include "scenarios/loader/YamlReader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

namespace pdamp::loader {

namespace fs = std::filesystem;

int lineOf(const YAML::Node& node) {
  return node.Mark().line + 1;
}

std::string join(const std::string& parent, std::string_view name) {
  return parent.empty() ? std::string(name) : parent + "." + std::string(name);
}

std::string parentOf(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

std::string listNames(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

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

std::string flowText(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow;
  emitNode(out, node);
  return out.c_str();
}

void YamlReader::fail(int line, const std::string& key, const std::string& message) const {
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

int YamlReader::valueLine(const Entry& e) {
  return e.node.IsNull() || e.node.Mark().line < 0 ? e.line : lineOf(e.node);
}

void YamlReader::failValue(const Entry& e, const std::string& message) const {
  fail(valueLine(e), e.key, message);
}

void YamlReader::requireMap(const Entry& e, std::initializer_list<std::string_view> allowed) const {
  if (!e.node.IsMap())
    failValue(e, std::string(e.key.empty() ? "the scenario" : "value") + " must be a map with keys " +
                     listNames(allowed) + ", got " + describe(e.node));
  std::set<std::string> seen;
  for (const auto& kv : e.node) {
    if (!kv.first.IsScalar()) fail(lineOf(kv.first), e.key, "keys must be names, got " + describe(kv.first));
    const std::string& name = kv.first.Scalar();
    bool known = false;
    for (std::string_view a : allowed) known = known || a == name;
    if (!known)
      fail(lineOf(kv.first), join(e.key, name), "unknown key '" + name + "'; allowed: " + listNames(allowed));
    if (!seen.insert(name).second) fail(lineOf(kv.first), join(e.key, name), "duplicate key '" + name + "'");
  }
}

std::optional<Entry> YamlReader::find(const Entry& map, std::string_view name) {
  for (const auto& kv : map.node) {
    if (kv.first.IsScalar() && kv.first.Scalar() == name)
      return Entry{kv.second, join(map.key, name), lineOf(kv.first)};
  }
  return std::nullopt;
}

Entry YamlReader::require(const Entry& map, std::string_view name) const {
  if (auto e = find(map, name)) return *e;
  fail(map.line, join(map.key, name), "required key '" + std::string(name) + "' is missing");
}

double YamlReader::number(const Entry& e, std::string_view what, bool (*ok)(double)) const {
  const std::optional<double> v = parseDouble(e.node);
  if (!v || !ok(*v)) failValue(e, "must be " + std::string(what) + ", got " + describe(e.node));
  return *v;
}

namespace {

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

} // namespace

double YamlReader::magnitude(const Entry& e, std::string_view what, bool (*ok)(double),
                             std::string_view quantity, const Range& range) const {
  const double v = number(e, what, ok);
  checkRange(e, v, quantity, range);
  return v;
}

void YamlReader::checkRange(const Entry& e, double value, std::string_view quantity,
                            const Range& range) const {
  if (value >= range.lo && value <= range.hi) return;
  const std::string unit = *range.unit ? std::string(" ") + range.unit : std::string();
  failValue(e, "is outside the plausible range of " + std::string(quantity) + "; allowed: [" +
                   formatNumber(range.lo) + ", " + formatNumber(range.hi) + "]" + unit + ", got " +
                   describe(e.node));
}

int YamlReader::integer(const Entry& e, std::string_view what, bool (*ok)(long long)) const {
  const std::optional<long long> v = parseInteger<long long>(e.node);
  if (!v || !ok(*v) || *v > std::numeric_limits<int>::max())
    failValue(e, "must be " + std::string(what) + ", got " + describe(e.node));
  return static_cast<int>(*v);
}

std::string YamlReader::text(const Entry& e) const {
  if (!e.node.IsScalar() || e.node.Scalar().empty())
    failValue(e, "must be a non-empty string, got " + describe(e.node));
  return e.node.Scalar();
}

std::string YamlReader::choice(const Entry& e, std::initializer_list<std::string_view> allowed) const {
  return choice(e, std::span(allowed.begin(), allowed.size()));
}

std::string YamlReader::choice(const Entry& e, std::span<const std::string_view> allowed) const {
  if (!e.node.IsScalar())
    failValue(e, "must be a name, got " + describe(e.node) + "; allowed: " + listNames(allowed));
  for (std::string_view a : allowed) {
    if (a == e.node.Scalar()) return e.node.Scalar();
  }
  failValue(e, "unknown value '" + e.node.Scalar() + "'; allowed: " + listNames(allowed));
}

Vec3 YamlReader::vec3(const Entry& e, std::string_view elementWhat, bool (*ok)(double)) const {
  if (!e.node.IsSequence() || e.node.size() != 3)
    failValue(e, "must be a list of 3 numbers [x, y, z], got " +
                     (e.node.IsSequence() ? "a list of " + std::to_string(e.node.size()) : describe(e.node)));
  Vec3 v;
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node item = e.node[i];
    v[static_cast<Eigen::Index>(i)] =
        number(Entry{item, join(e.key, std::to_string(i)), lineOf(item)}, elementWhat, ok);
  }
  return v;
}

std::string YamlReader::dataFile(const Entry& f) const {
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

bool YamlReader::boolean(const Entry& e) const {
  if (e.node.IsScalar() && !isString(e.node)) {
    const std::string& v = e.node.Scalar();
    if (v == "true" || v == "True" || v == "TRUE") return true;
    if (v == "false" || v == "False" || v == "FALSE") return false;
  }
  failValue(e, "must be true or false, got " + describe(e.node));
}

} // namespace pdamp::loader
