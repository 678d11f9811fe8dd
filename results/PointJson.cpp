// One excitation point as a JSON line: the same keys for `pdamp run --json` and `pdamp show --json`.
#include "results/PointJson.h"

#include "results/PointFields.h"

#include <cstdint>

namespace pdamp {

namespace {

// Integers go through long, as the JSON line has always written them (a seed above 2^63 shows negative).
struct JsonValue {
  JsonLine& j;
  const char* key;
  bool object;
  void operator()(double v) const { j.number(key, v); }
  void operator()(std::int64_t v) const { j.integer(key, static_cast<long>(v)); }
  void operator()(std::uint64_t v) const { j.integer(key, static_cast<long>(v)); }
  void operator()(const Vec3& v) const { j.numbers(key, {v.x(), v.y(), v.z()}); }
  void operator()(const std::string& v) const {
    if (object)
      j.raw(key, metricsJson(v));
    else
      j.text(key, v);
  }
};

JsonLine& addPart(JsonLine& j, const PointRecord& p, JsonPart part) {
  for (const PointField& f : kPointFields) {
    if (f.json != part) continue;
    const JsonValue add{j, jsonKeyOf(f), f.jsonObject};
    std::visit([&](auto member) { add(p.*member); }, f.member);
  }
  return j;
}

} // namespace

// A string that holds a JSON object is passed on as that object ("{}" when empty); anything else as a string.
std::string metricsJson(const std::string& m) {
  const auto first = m.find_first_not_of(" \t\n");
  const auto last = m.find_last_not_of(" \t\n");
  if (first == std::string::npos) return "{}";
  if (m[first] == '{' && m[last] == '}') return m.substr(first, last - first + 1);
  const std::string quoted = JsonLine().text("x", m).str(); // {"x":"..."}
  return quoted.substr(5, quoted.size() - 6);
}

JsonLine pointJson(const PointRecord& p) {
  JsonLine j;
  addPart(j, p, JsonPart::Point);
  return j;
}

JsonLine& studyPlaceJson(JsonLine& j, const PointRecord& p) {
  return addPart(j, p, JsonPart::Study);
}

} // namespace pdamp
