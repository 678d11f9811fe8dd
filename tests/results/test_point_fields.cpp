// The table of point-record columns (results/PointFields.h) is the one place the columns are defined: it
// names every member of PointRecord, and the results file, the byte form between MPI ranks and the JSON line
// each carry every column it lists, bit for bit where they store numbers. The JSON line keeps the keys, order
// and number format it always had (written out by hand below, not derived from the table).
#include "core/Errors.h"
#include "results/PointBytes.h"
#include "results/PointFields.h"
#include "results/PointJson.h"
#include "results/ResultsReader.h"
#include "results/ResultsWriter.h"
#include "tests/results/ResultsTestData.h"
#include "tests/results/ScratchDir.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <unistd.h>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

template <class M> struct MemberType;
template <class T> struct MemberType<T PointRecord::*> { using Type = T; };

// Equal bits for numbers (NaN included), equal strings.
bool sameValue(double a, double b) {
  return same(a, b);
}
bool sameValue(std::int64_t a, std::int64_t b) {
  return a == b;
}
bool sameValue(std::uint64_t a, std::uint64_t b) {
  return a == b;
}
bool sameValue(const std::string& a, const std::string& b) {
  return a == b;
}
bool sameValue(const Vec3& a, const Vec3& b) {
  return sameValue(a.x(), b.x()) && sameValue(a.y(), b.y()) && sameValue(a.z(), b.z());
}

bool sameField(const PointRecord& a, const PointRecord& b, const PointField& f) {
  return std::visit([&](auto m) { return sameValue(a.*m, b.*m); }, f.member);
}

void expectSameRecord(const PointRecord& a, const PointRecord& b) {
  for (const PointField& f : kPointFields) EXPECT_TRUE(sameField(a, b, f)) << "column " << f.name;
}

// A value of column i in record k, different from every other column's, every other record's and the
// member's default. `bytesOnly` adds what only the byte form keeps (a NUL inside a string).
struct Distinct {
  int i, k;
  bool bytesOnly = false;
  void operator()(double& v) const { v = 1.0 + i / 64.0 + k / 7.0 + 1e-13; }
  void operator()(std::int64_t& v) const { v = 1000 * (k + 1) + i; }
  void operator()(std::uint64_t& v) const {
    v = std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(100 * k + i);
  }
  void operator()(std::string& v) const {
    v = "{\"column\": " + std::to_string(i) + ", \"record\": \"" + std::to_string(k) + " \\u0393 Γ\"}";
    if (bytesOnly) v += std::string("\0tail", 5);
  }
  void operator()(Vec3& v) const { v = Vec3(i + 0.25, -k - 0.5, 1.0 / 3.0 + i * k); }
};

PointRecord distinctRecord(int k, bool bytesOnly = false) {
  PointRecord p;
  for (std::size_t i = 0; i < kPointFields.size(); ++i)
    std::visit([&](auto m) { Distinct{static_cast<int>(i), k, bytesOnly}(p.*m); }, kPointFields[i].member);
  return p;
}

ResultsHeader header() {
  ResultsHeader h;
  h.programVersion = "0.1.0-test";
  h.scenarioName = "fields";
  h.scenarioText = "name: fields\n";
  return h;
}

// A finished results file of records distinctRecord(0 .. n-1).
void writeDistinctRecords(const std::string& path, int n) {
  ResultsWriter w(path, header());
  for (int k = 0; k < n; ++k) w.appendPoint(distinctRecord(k));
  w.finish();
}

// Every byte of PointRecord belongs to a member the table lists, or is padding before the next member's
// alignment: a member without a row leaves a hole and fails here.
TEST(PointFields, TheTableListsEveryMemberOfPointRecord) {
  struct Span {
    std::size_t begin, size, align;
    const char* name;
  };
  const PointRecord p;
  const auto* base = reinterpret_cast<const char*>(&p);
  std::vector<Span> spans;
  for (const PointField& f : kPointFields)
    std::visit(
        [&](auto m) {
          using T = typename MemberType<decltype(m)>::Type;
          spans.push_back({static_cast<std::size_t>(reinterpret_cast<const char*>(&(p.*m)) - base), sizeof(T),
                           alignof(T), f.name});
        },
        f.member);
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.begin < b.begin; });
  auto alignUp = [](std::size_t at, std::size_t align) { return (at + align - 1) / align * align; };
  std::size_t end = 0;
  for (const Span& s : spans) {
    EXPECT_EQ(s.begin, alignUp(end, s.align)) << "bytes before " << s.name << " belong to no column";
    end = s.begin + s.size;
  }
  EXPECT_EQ(alignUp(end, alignof(PointRecord)), sizeof(PointRecord)) << "bytes after the last column";
}

TEST(PointFields, EveryColumnRoundTripsThroughBytes) {
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE("record " + std::to_string(k));
    const PointRecord p = distinctRecord(k, true);
    expectSameRecord(decodePointRecord(encodePointRecord(p)), p);
  }
  // Not-finite numbers with their payloads, empty strings and the extremes of the integers.
  PointRecord p = distinctRecord(0);
  for (const PointField& f : kPointFields)
    std::visit(
        [&](auto m) {
          using T = typename MemberType<decltype(m)>::Type;
          if constexpr (std::is_same_v<T, double>)
            p.*m = std::bit_cast<double>(std::uint64_t{0x7ff8'0000'dead'beefu});
          else if constexpr (std::is_same_v<T, std::string>)
            p.*m = "";
          else if constexpr (std::is_same_v<T, std::int64_t>)
            p.*m = std::numeric_limits<std::int64_t>::min();
          else if constexpr (std::is_same_v<T, Vec3>)
            p.*m = Vec3(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                        -0.0);
        },
        f.member);
  expectSameRecord(decodePointRecord(encodePointRecord(p)), p);
}

TEST(PointFields, EveryColumnChangesTheBytes) {
  const PointRecord a = distinctRecord(0);
  const std::string bytes = encodePointRecord(a);
  for (const PointField& f : kPointFields) {
    PointRecord b = a;
    std::visit([&](auto m) { b.*m = distinctRecord(1).*m; }, f.member);
    EXPECT_NE(encodePointRecord(b), bytes) << "column " << f.name << " is not in the byte form";
  }
}

TEST(PointFields, MalformedBytesAreAnError) {
  const std::string bytes = encodePointRecord(distinctRecord(0));
  EXPECT_THROW(decodePointRecord(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(decodePointRecord(bytes + "x"), std::runtime_error);
  EXPECT_THROW(decodePointRecord(""), std::runtime_error);
}

// Each column is a dataset of /points with its name, kind, shape, chunking and units; the reader gives back
// every column bit for bit.
TEST(PointFields, EveryColumnRoundTripsThroughTheFile) {
  TempDir dir("pdamp-fields-");
  const std::string path = dir.file("fields.h5");
  constexpr int kRecords = 3;
  writeDistinctRecords(path, kRecords);
  const std::vector<PointRecord> read = ResultsReader(path).points();
  ASSERT_EQ(read.size(), static_cast<std::size_t>(kRecords));
  for (int k = 0; k < kRecords; ++k) {
    SCOPED_TRACE("record " + std::to_string(k));
    expectSameRecord(read[k], distinctRecord(k));
  }

  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t points = H5Gopen2(file, "points", H5P_DEFAULT);
  H5G_info_t info{};
  H5Gget_info(points, &info);
  EXPECT_EQ(info.nlinks, kPointFields.size()) << "/points holds datasets the table does not list";
  for (const PointField& f : kPointFields) {
    SCOPED_TRACE(f.name);
    const hid_t ds = H5Dopen2(points, f.name, H5P_DEFAULT);
    ASSERT_GE(ds, 0);
    const hid_t type = H5Dget_type(ds), space = H5Dget_space(ds), dcpl = H5Dget_create_plist(ds);
    const bool vec = std::holds_alternative<Vec3 PointRecord::*>(f.member);
    const bool text = std::holds_alternative<std::string PointRecord::*>(f.member);
    hsize_t dims[2] = {0, 0}, maxDims[2] = {0, 0}, chunk[2] = {0, 0};
    ASSERT_EQ(H5Sget_simple_extent_ndims(space), vec ? 2 : 1);
    H5Sget_simple_extent_dims(space, dims, maxDims);
    EXPECT_EQ(dims[0], static_cast<hsize_t>(kRecords));
    EXPECT_EQ(maxDims[0], H5S_UNLIMITED);
    if (vec) {
      EXPECT_EQ(dims[1], 3u);
    }
    ASSERT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED);
    H5Pget_chunk(dcpl, 2, chunk);
    EXPECT_EQ(chunk[0], 64u);
    if (text) {
      EXPECT_EQ(H5Tget_class(type), H5T_STRING);
      EXPECT_GT(H5Tis_variable_str(type), 0);
      EXPECT_EQ(H5Tget_cset(type), H5T_CSET_UTF8);
    } else if (std::holds_alternative<double PointRecord::*>(f.member) || vec) {
      EXPECT_EQ(H5Tget_class(type), H5T_FLOAT);
      EXPECT_EQ(H5Tget_size(type), 8u);
    } else {
      EXPECT_EQ(H5Tget_class(type), H5T_INTEGER);
      EXPECT_EQ(H5Tget_size(type), 8u);
      EXPECT_EQ(H5Tget_sign(type),
                std::holds_alternative<std::uint64_t PointRecord::*>(f.member) ? H5T_SGN_NONE : H5T_SGN_2);
    }
    EXPECT_EQ(H5Aexists(ds, "units") > 0, f.units != nullptr);
    if (f.units) {
      const hid_t a = H5Aopen(ds, "units", H5P_DEFAULT);
      const hid_t at = H5Aget_type(a);
      char* units = nullptr;
      H5Aread(a, at, &units);
      EXPECT_STREQ(units, f.units);
      H5free_memory(units);
      H5Tclose(at);
      H5Aclose(a);
    }
    H5Pclose(dcpl);
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(ds);
  }
  H5Gclose(points);
  H5Fclose(file);
}

// A file written before the later columns existed: the reader supplies each column's stand-in, and a file
// that lacks a column every file has is damaged.
TEST(PointFields, AnOlderFileWithoutTheLaterColumnsReadsWithTheirStandIns) {
  TempDir dir("pdamp-fields-");
  const std::string path = dir.file("older.h5");
  constexpr int kRecords = 2;
  writeDistinctRecords(path, kRecords);
  std::set<std::string> later;
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t points = H5Gopen2(file, "points", H5P_DEFAULT);
    for (const PointField& f : kPointFields) {
      if (f.ifAbsent == IfAbsent::Damaged) continue;
      ASSERT_GE(H5Ldelete(points, f.name, H5P_DEFAULT), 0);
      later.insert(f.name);
    }
    H5Gclose(points);
    H5Fclose(file);
  }
  // The columns that came after the first files (docs/results-file.md).
  EXPECT_EQ(later,
            (std::set<std::string>{"item_id", "case_index", "point_index", "realisation", "case_label",
                                   "eta_star_drift", "contact_evaluations", "normal_caps", "friction_caps",
                                   "cap_deficit_normal_J", "cap_deficit_friction_J", "cap_deficit_ratio"}));
  const std::vector<PointRecord> read = ResultsReader(path).points();
  ASSERT_EQ(read.size(), static_cast<std::size_t>(kRecords));
  const PointRecord defaults;
  for (int k = 0; k < kRecords; ++k) {
    const PointRecord& p = read[k];
    for (const PointField& f : kPointFields) {
      SCOPED_TRACE(f.name);
      if (f.ifAbsent == IfAbsent::Damaged) {
        EXPECT_TRUE(sameField(p, distinctRecord(k), f));
      } else if (f.ifAbsent == IfAbsent::Default) {
        EXPECT_TRUE(sameField(p, defaults, f));
      }
    }
    EXPECT_EQ(p.itemId, k);
    EXPECT_EQ(p.pointIndex, k);
  }

  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t points = H5Gopen2(file, "points", H5P_DEFAULT);
  ASSERT_GE(H5Ldelete(points, "seed", H5P_DEFAULT), 0);
  H5Gclose(points);
  H5Fclose(file);
  try {
    const ResultsReader damaged(path);
    ADD_FAILURE() << "a file without /points/seed was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/points/seed is missing"), std::string::npos) << e.what();
  }
}

TEST(PointFields, AnUnsetItemIdIsStoredAsTheRow) {
  TempDir dir("pdamp-fields-");
  const std::string path = dir.file("rows.h5");
  {
    ResultsWriter w(path, header());
    PointRecord p = distinctRecord(0);
    p.itemId = -1;
    w.appendPoint(distinctRecord(1));
    w.appendPoint(p);
    w.finish();
  }
  EXPECT_EQ(ResultsReader(path).points()[1].itemId, 1);
}

// The top-level keys of a JSON object, in order: strings followed by ':' at depth 1 (keys of nested objects
// are skipped).
std::vector<std::string> topLevelKeys(const std::string& json) {
  std::vector<std::string> keys;
  int depth = 0;
  bool inString = false;
  std::string current;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (inString) {
      if (c == '\\') {
        current += c;
        current += json[++i];
      } else if (c == '"') {
        inString = false;
        if (depth == 1 && i + 1 < json.size() && json[i + 1] == ':') keys.push_back(current);
      } else {
        current += c;
      }
    } else if (c == '"') {
      inString = true;
      current.clear();
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return keys;
}

TEST(PointFields, EveryColumnIsInThePartOfTheJsonLineItBelongsTo) {
  const PointRecord p = distinctRecord(0);
  const std::string point = pointJson(p).str();
  JsonLine study;
  studyPlaceJson(study, p);
  const std::vector<std::string> pointKeys = topLevelKeys(point), studyKeys = topLevelKeys(study.str());
  std::vector<std::string> wantPoint, wantStudy;
  for (const PointField& f : kPointFields) {
    if (f.json == JsonPart::Point) wantPoint.push_back(jsonKeyOf(f));
    if (f.json == JsonPart::Study) wantStudy.push_back(jsonKeyOf(f));
  }
  EXPECT_EQ(pointKeys, wantPoint) << point;
  EXPECT_EQ(studyKeys, wantStudy) << study.str();
  // A column's value reaches its key: changing one column changes the line it belongs to.
  for (const PointField& f : kPointFields) {
    if (f.json == JsonPart::None) continue;
    PointRecord q = p;
    std::visit([&](auto m) { q.*m = distinctRecord(1).*m; }, f.member);
    JsonLine a, b;
    const std::string before = f.json == JsonPart::Point ? point : studyPlaceJson(a, p).str();
    const std::string after = f.json == JsonPart::Point ? pointJson(q).str() : studyPlaceJson(b, q).str();
    EXPECT_NE(before, after) << "column " << f.name << " does not reach the JSON line";
  }
}

// The exact lines pdamp has always printed for a point and its place in a study.
TEST(PointFields, TheJsonLineKeepsItsKeysOrderAndNumberFormat) {
  PointRecord p;
  p.frequencyHz = 100;
  p.gamma = 10;
  p.amplitude = 2.484902029e-4;
  p.direction = Vec3(0, 0, 1);
  p.etaStar = 1.0 / 3.0;
  p.lossFactor = -4.5;
  p.mEffRatio = std::numeric_limits<double>::quiet_NaN();
  p.eDissPerCycle = 2.7e-3;
  p.eDissLedgerPerCycle = 2.75e-3;
  p.normalPerCycle = 1.75e-3;
  p.frictionPerCycle = 1e-3;
  p.containerWorkPerCycle = 2.7e-3;
  p.ledgerResidualRatio = 8.25e-6;
  p.dt = 1.5e-6;
  p.steps = 156975;
  p.wallSeconds = 12.5;
  p.contactEvaluations = 917509;
  p.normalCaps = 262189;
  p.frictionCaps = 558062;
  p.normalCapDeficitPerCycle = 1.5e-4;
  p.frictionCapDeficitPerCycle = 3.5e-4;
  p.capDeficitRatio = 0.18;
  p.motionMode = "bouncing \"bed\"";
  p.motionModeMetrics = " {\"layers\": 4} \n";
  p.itemId = 7;
  p.caseIndex = 1;
  p.pointIndex = 2;
  p.realisation = 3;
  p.seed = 42;
  p.caseLabel = "fill=0.5";
  p.caseParameters = "{\"fill\": 0.5}";
  p.etaStarDrift = -0.0125;
  EXPECT_EQ(pointJson(p).str(),
            "{\"frequency_hz\":100,\"gamma\":10,\"amplitude_m\":0.0002484902029,\"eta_star\":0.3333333333,"
            "\"loss_factor\":-4.5,\"m_eff_ratio\":null,\"e_diss_cycle_J\":0.0027,\"e_diss_ledger_J\":0.00275,"
            "\"dissipation_normal_J\":0.00175,\"dissipation_friction_J\":0.001,\"container_work_J\":0.0027,"
            "\"ledger_residual_ratio\":8.25e-06,\"dt_s\":1.5e-06,\"steps\":156975,\"wall_s\":12.5,"
            "\"contact_evaluations\":917509,\"normal_caps\":262189,\"friction_caps\":558062,"
            "\"cap_deficit_normal_J\":0.00015,\"cap_deficit_friction_J\":0.00035,\"cap_deficit_ratio\":0.18,"
            "\"motion_mode\":\"bouncing \\\"bed\\\"\",\"motion_mode_metrics\":{\"layers\": 4}}");
  JsonLine j;
  EXPECT_EQ(studyPlaceJson(j, p).str(),
            "{\"item_id\":7,\"case_index\":1,\"point_index\":2,\"realisation\":3,\"seed\":42,"
            "\"case_label\":\"fill=0.5\",\"case\":{\"fill\": 0.5},\"eta_star_drift\":-0.0125}");
  p.caseParameters = "";
  p.motionModeMetrics = "not an object";
  JsonLine k;
  EXPECT_NE(studyPlaceJson(k, p).str().find("\"case\":{}"), std::string::npos);
  EXPECT_NE(pointJson(p).str().find("\"motion_mode_metrics\":\"not an object\"}"), std::string::npos);
}

} // namespace
} // namespace pdamp
