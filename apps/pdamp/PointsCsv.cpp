// The CSV form of a results file's points. The columns walk results/PointFields.h, so a new field of the
// table is a new column here too; the swept values become one column per key.
#include "apps/pdamp/PointsCsv.h"

#include "results/PointFields.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cinttypes>
#include <string_view>

namespace pdamp {

namespace {

// A field quoted when it holds a separator, a quote or a line break (RFC 4180).
std::string csvField(const std::string& v) {
  if (v.find_first_of(",\"\n\r") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct CsvValue {
  std::vector<std::string>& row;
  void operator()(double v) const { row.push_back(number(v)); }
  void operator()(std::int64_t v) const { row.push_back(std::to_string(v)); }
  void operator()(std::uint64_t v) const { row.push_back(std::to_string(v)); }
  void operator()(const Vec3& v) const {
    for (int k = 0; k < 3; ++k) row.push_back(number(v[k]));
  }
  void operator()(const std::string& v) const { row.push_back(v); }
};

bool isCaseParameters(const PointField& f) {
  return std::string_view(f.name) == "case_parameters";
}

// The motion classifier's numbers are a JSON object of some forty keys: --json shows them, the table not.
bool inTable(const PointField& f) {
  return !f.jsonObject || isCaseParameters(f);
}

} // namespace

std::vector<std::pair<std::string, std::string>> sweptValues(const std::string& caseParameters) {
  std::vector<std::pair<std::string, std::string>> values;
  if (caseParameters.find_first_not_of(" \t\n") == std::string::npos) return values;
  // The object is JSON, which YAML reads; each value is written back in flow form, as the study wrote it.
  const YAML::Node node = YAML::Load(caseParameters);
  if (!node.IsMap()) return {{"case", caseParameters}};
  for (const auto& kv : node) {
    YAML::Emitter e;
    e.SetMapFormat(YAML::Flow);
    e.SetSeqFormat(YAML::Flow);
    e << kv.second;
    values.emplace_back(kv.first.as<std::string>(), e.c_str());
  }
  return values;
}

void writePointsCsv(std::FILE* out, const std::vector<PointRecord>& points) {
  // The swept keys of every row, in the order they first appear.
  std::vector<std::string> keys;
  std::vector<std::vector<std::pair<std::string, std::string>>> swept;
  for (const PointRecord& p : points) {
    swept.push_back(sweptValues(p.caseParameters));
    for (const auto& kv : swept.back())
      if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  }
  std::vector<std::string> header;
  for (const PointField& f : kPointFields) {
    if (!inTable(f)) continue;
    if (isCaseParameters(f)) {
      header.insert(header.end(), keys.begin(), keys.end());
    } else if (std::holds_alternative<Vec3 PointRecord::*>(f.member)) {
      for (const char* axis : {"_x", "_y", "_z"}) header.push_back(std::string(f.name) + axis);
    } else {
      header.push_back(f.name);
    }
  }
  auto print = [&](const std::vector<std::string>& row) {
    for (std::size_t k = 0; k < row.size(); ++k)
      std::fprintf(out, "%s%s", k ? "," : "", csvField(row[k]).c_str());
    std::fputc('\n', out);
  };
  print(header);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::string> row;
    for (const PointField& f : kPointFields) {
      if (!inTable(f)) continue;
      if (isCaseParameters(f)) {
        for (const std::string& key : keys) {
          const auto it =
              std::find_if(swept[i].begin(), swept[i].end(), [&](const auto& kv) { return kv.first == key; });
          row.push_back(it == swept[i].end() ? "" : it->second);
        }
      } else {
        std::visit([&](auto member) { CsvValue{row}(points[i].*member); }, f.member);
      }
    }
    print(row);
  }
}

} // namespace pdamp
