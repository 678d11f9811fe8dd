// `pdamp show` on a small synthetic study (2 x 2 swept cases with labels, 2 realisations, 2 points; rows
// appended out of study order): the table names each row's case and realisation in study order, the JSON
// rows carry the place in the study and the swept values, and --csv gives every field with a column per swept
// key whose numbers read back bit for bit. An unfinished file still exits 4 in every form.
#include "results/ResultsWriter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const std::string kPdamp = std::string(PDAMP_BINARY_DIR) + "/pdamp";

struct Outcome {
  int exitCode = -1;
  std::string out; // stdout only
};

Outcome show(const std::string& args) {
  Outcome o;
  FILE* p = ::popen((kPdamp + " show " + args + " 2>/dev/null").c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) o.out += buf.data();
  const int status = ::pclose(p);
  o.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// A CSV line split into its fields (RFC 4180 quoting).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

const double kMu[2] = {0.1, 0.3};
const char* kGravity[2] = {"[0, 0, -9.81]", "[0, 0, 0]"};

// Item k of the study: case c = (mu, gravity), realisation r, point j; eta* with 17 digits of its own.
PointRecord record(long item) {
  const long c = item / 4, r = (item / 2) % 2, j = item % 2;
  PointRecord p;
  p.itemId = item;
  p.caseIndex = c;
  p.realisation = r;
  p.pointIndex = j;
  p.seed = static_cast<std::uint64_t>(1 + r);
  p.frequencyHz = j == 0 ? 100.0 : 250.0;
  p.gamma = 10.0;
  p.amplitude = 10.0 * 9.81 / std::pow(2 * 3.141592653589793 * p.frequencyHz, 2);
  p.etaStar = 1.0 / (3.0 + static_cast<double>(item)); // not short in decimal
  p.mEffRatio = -std::sqrt(2.0) / static_cast<double>(item + 1);
  p.motionMode = "bouncing-bed";
  p.motionModeMetrics = "{\"layers\": 2}";
  const double mu = kMu[c / 2];
  const char* g = kGravity[c % 2];
  char label[96], parameters[128];
  std::snprintf(label, sizeof label, "contact.friction.mu=%g, gravity=%s", mu, g);
  std::snprintf(parameters, sizeof parameters, "{\"contact.friction.mu\": %g, \"gravity\": %s}", mu, g);
  p.caseLabel = label;
  p.caseParameters = parameters;
  return p;
}

std::string writeStudy(const std::string& path, bool finish) {
  ResultsWriter w(path, ResultsHeader{"test", "synthetic", "", "", Vec3(0, 0, -9.81)});
  for (long k = 15; k >= 0; --k) w.appendPoint(record(k)); // as threads might finish them
  if (finish) w.finish();
  return path;
}

// A results file in the temporary folder, removed when the test ends.
class TempFile {
public:
  explicit TempFile(const std::string& name)
      : path_((fs::temp_directory_path() / ("pdamp-show-" + std::to_string(::getpid()) + "-" + name))
                  .string()) {}
  ~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

TEST(ShowCommand, TheTableNamesEachRowsCaseAndRealisationInStudyOrder) {
  const TempFile temp("table.h5");
  const std::string file = writeStudy(temp.path(), true);
  const Outcome o = show(file);
  ASSERT_EQ(o.exitCode, 0) << o.out;
  std::vector<std::string> rows;
  for (const std::string& l : lines(o.out))
    if (l.find("bouncing-bed") != std::string::npos) rows.push_back(l);
  ASSERT_EQ(rows.size(), 16u) << o.out;
  for (long k = 0; k < 16; ++k) {
    const PointRecord p = record(k);
    SCOPED_TRACE(k);
    // The row ends with the realisation and the case's swept values.
    const std::string tail = " " + std::to_string(p.realisation) + "  " + p.caseLabel;
    EXPECT_EQ(rows[k].substr(rows[k].size() - tail.size()), tail) << rows[k];
    EXPECT_EQ(std::stol(rows[k]), k) << rows[k]; // the row number
  }
  EXPECT_NE(o.out.find(" real.  case"), std::string::npos) << o.out;
}

TEST(ShowCommand, JsonRowsCarryThePlaceInTheStudyAndTheSweptValues) {
  const TempFile temp("json.h5");
  const std::string file = writeStudy(temp.path(), true);
  const Outcome o = show(file + " --json");
  ASSERT_EQ(o.exitCode, 0) << o.out;
  const std::vector<std::string> rows = lines(o.out);
  ASSERT_EQ(rows.size(), 16u) << o.out;
  for (long k = 0; k < 16; ++k) {
    const PointRecord p = record(k);
    SCOPED_TRACE(rows[k]);
    const std::string place = "\"item_id\":" + std::to_string(k) +
                              ",\"case_index\":" + std::to_string(p.caseIndex) +
                              ",\"point_index\":" + std::to_string(p.pointIndex) +
                              ",\"realisation\":" + std::to_string(p.realisation);
    EXPECT_NE(rows[k].find(place), std::string::npos);
    EXPECT_NE(rows[k].find("\"case_label\":\"" + p.caseLabel + "\",\"case\":" + p.caseParameters),
              std::string::npos);
  }
}

TEST(ShowCommand, CsvHasEveryFieldAColumnPerSweptKeyAndExactNumbers) {
  const TempFile temp("csv.h5");
  const std::string file = writeStudy(temp.path(), true);
  const Outcome o = show(file + " --csv");
  ASSERT_EQ(o.exitCode, 0) << o.out;
  const std::vector<std::string> rows = lines(o.out);
  ASSERT_EQ(rows.size(), 17u) << o.out;
  const std::vector<std::string> header = csvFields(rows[0]);
  auto column = [&](const std::string& name) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    ADD_FAILURE() << "no column " << name << " in " << rows[0];
    return header.size();
  };
  for (const char* name : {"frequency_hz", "eta_star", "m_eff_ratio", "direction_x", "motion_mode", "item_id",
                           "realisation", "seed", "case_label", "contact.friction.mu", "gravity"})
    column(name);
  EXPECT_EQ(rows[0].find("motion_mode_metrics"), std::string::npos);
  for (long k = 0; k < 16; ++k) {
    const PointRecord p = record(k);
    const std::vector<std::string> f = csvFields(rows[static_cast<std::size_t>(k) + 1]);
    SCOPED_TRACE(rows[static_cast<std::size_t>(k) + 1]);
    ASSERT_EQ(f.size(), header.size());
    // 17 significant digits: the same double back, bit for bit.
    EXPECT_EQ(std::strtod(f[column("eta_star")].c_str(), nullptr), p.etaStar);
    EXPECT_EQ(std::strtod(f[column("m_eff_ratio")].c_str(), nullptr), p.mEffRatio);
    EXPECT_EQ(std::strtod(f[column("amplitude_m")].c_str(), nullptr), p.amplitude);
    EXPECT_EQ(f[column("item_id")], std::to_string(k));
    EXPECT_EQ(f[column("case_label")], p.caseLabel);
    EXPECT_EQ(std::strtod(f[column("contact.friction.mu")].c_str(), nullptr), kMu[p.caseIndex / 2]);
    EXPECT_EQ(f[column("gravity")], kGravity[p.caseIndex % 2]);
  }
}

TEST(ShowCommand, AnUnfinishedFileExitsFourInEveryFormAndOneFormAtATime) {
  const TempFile temp("part.h5");
  const std::string file = writeStudy(temp.path(), false);
  for (const char* form : {"", " --json", " --csv", " --scenario"}) {
    SCOPED_TRACE(form);
    EXPECT_EQ(show(file + form).exitCode, 4);
  }
  EXPECT_EQ(show(file + " --json --csv").exitCode, 2);
}

} // namespace
} // namespace pdamp
