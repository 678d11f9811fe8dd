#pragma once
// The columns of a PointRecord, defined once. Each row names the member, its dataset under /points of the
// results file, its units, what a reader of an older file without the dataset gets, and where the member
// appears in the JSON line. The HDF5 writer and reader (results/PointsTable.cpp), the byte form a point
// travels in between MPI ranks (results/PointBytes.cpp) and the JSON line (results/PointJson.cpp) all walk
// this table, so a new column is a new member of PointRecord plus one row here.
#include "core/Vec3.h"
#include "results/PointRecord.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace pdamp {

// The member a column holds; its type is the column's kind: a double, a signed or unsigned 64-bit integer, a
// string, or a vector of three doubles.
using PointMember =
    std::variant<double PointRecord::*, std::int64_t PointRecord::*, std::uint64_t PointRecord::*,
                 std::string PointRecord::*, Vec3 PointRecord::*>;

// What a reader does when a file lacks the column's dataset.
enum class IfAbsent {
  Damaged,  // the file is damaged: every file has had it
  Default,  // added after the first files: the member keeps its default
  RowIndex, // added after the first files: the row number stands in (a negative value is also written as it)
};

// Which part of the JSON line shows the column.
enum class JsonPart {
  None,
  Point, // every point's line (pointJson)
  Study, // the point's place in its study (studyPlaceJson)
};

struct PointField {
  const char* name;  // dataset /points/<name>, and the JSON key unless jsonKey is set
  const char* units; // the dataset's "units" attribute; nullptr: none
  PointMember member;
  IfAbsent ifAbsent = IfAbsent::Damaged;
  JsonPart json = JsonPart::None;
  const char* jsonKey = nullptr; // the key in the JSON line when it differs from name
  bool jsonObject = false;       // a string that holds a JSON object, shown as that object
};

// In the order of the JSON line (each part's keys appear in table order); the datasets are created in it too.
inline constexpr std::array kPointFields{
    // Inputs.
    PointField{"frequency_hz", "Hz", &PointRecord::frequencyHz, IfAbsent::Damaged, JsonPart::Point},
    PointField{"gamma", "1", &PointRecord::gamma, IfAbsent::Damaged, JsonPart::Point},
    PointField{"amplitude_m", "m", &PointRecord::amplitude, IfAbsent::Damaged, JsonPart::Point},
    PointField{"direction", "1", &PointRecord::direction},
    // Results.
    PointField{"eta_star", "1", &PointRecord::etaStar, IfAbsent::Damaged, JsonPart::Point},
    PointField{"loss_factor", "1", &PointRecord::lossFactor, IfAbsent::Damaged, JsonPart::Point},
    PointField{"m_eff_ratio", "1", &PointRecord::mEffRatio, IfAbsent::Damaged, JsonPart::Point},
    PointField{"e_diss_cycle_J", "J", &PointRecord::eDissPerCycle, IfAbsent::Damaged, JsonPart::Point},
    PointField{"e_diss_ledger_J", "J", &PointRecord::eDissLedgerPerCycle, IfAbsent::Damaged, JsonPart::Point},
    PointField{"dissipation_normal_J", "J", &PointRecord::normalPerCycle, IfAbsent::Damaged, JsonPart::Point},
    PointField{"dissipation_friction_J", "J", &PointRecord::frictionPerCycle, IfAbsent::Damaged,
               JsonPart::Point},
    PointField{"container_work_J", "J", &PointRecord::containerWorkPerCycle, IfAbsent::Damaged,
               JsonPart::Point},
    PointField{"ledger_residual_ratio", "1", &PointRecord::ledgerResidualRatio, IfAbsent::Damaged,
               JsonPart::Point},
    PointField{"dt_s", "s", &PointRecord::dt, IfAbsent::Damaged, JsonPart::Point},
    PointField{"steps", nullptr, &PointRecord::steps, IfAbsent::Damaged, JsonPart::Point},
    PointField{"wall_s", "s", &PointRecord::wallSeconds, IfAbsent::Damaged, JsonPart::Point},
    // Where the laws' stability caps acted (docs/engine.md, "Where the caps act").
    PointField{"contact_evaluations", nullptr, &PointRecord::contactEvaluations, IfAbsent::Default,
               JsonPart::Point},
    PointField{"normal_caps", nullptr, &PointRecord::normalCaps, IfAbsent::Default, JsonPart::Point},
    PointField{"friction_caps", nullptr, &PointRecord::frictionCaps, IfAbsent::Default, JsonPart::Point},
    PointField{"cap_deficit_normal_J", "J", &PointRecord::normalCapDeficitPerCycle, IfAbsent::Default,
               JsonPart::Point},
    PointField{"cap_deficit_friction_J", "J", &PointRecord::frictionCapDeficitPerCycle, IfAbsent::Default,
               JsonPart::Point},
    PointField{"cap_deficit_ratio", "1", &PointRecord::capDeficitRatio, IfAbsent::Default, JsonPart::Point},
    PointField{"motion_mode", nullptr, &PointRecord::motionMode, IfAbsent::Damaged, JsonPart::Point},
    PointField{"motion_mode_metrics", nullptr, &PointRecord::motionModeMetrics, IfAbsent::Damaged,
               JsonPart::Point, nullptr, true}, // shown as the object it holds
    // Place in the study.
    PointField{"item_id", nullptr, &PointRecord::itemId, IfAbsent::RowIndex, JsonPart::Study},
    PointField{"case_index", nullptr, &PointRecord::caseIndex, IfAbsent::Default, JsonPart::Study},
    PointField{"point_index", nullptr, &PointRecord::pointIndex, IfAbsent::RowIndex, JsonPart::Study},
    PointField{"realisation", nullptr, &PointRecord::realisation, IfAbsent::Default, JsonPart::Study},
    PointField{"seed", nullptr, &PointRecord::seed, IfAbsent::Damaged, JsonPart::Study},
    PointField{"case_label", nullptr, &PointRecord::caseLabel, IfAbsent::Default, JsonPart::Study},
    PointField{"case_parameters", nullptr, &PointRecord::caseParameters, IfAbsent::Damaged, JsonPart::Study,
               "case", true}, // key "case", shown as the object it holds
    PointField{"eta_star_drift", "1", &PointRecord::etaStarDrift, IfAbsent::Default, JsonPart::Study},
};

namespace detail {
// The rules the readers and writers rely on: names unique, the row stand-in only for signed integers, JSON
// objects only for strings.
constexpr bool pointFieldsConsistent() {
  for (std::size_t i = 0; i < kPointFields.size(); ++i) {
    const PointField& f = kPointFields[i];
    if (f.ifAbsent == IfAbsent::RowIndex && !std::holds_alternative<std::int64_t PointRecord::*>(f.member))
      return false;
    if (f.jsonObject && !std::holds_alternative<std::string PointRecord::*>(f.member)) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (std::string_view(f.name) == kPointFields[j].name) return false;
  }
  return true;
}
} // namespace detail
static_assert(detail::pointFieldsConsistent(), "kPointFields breaks a rule of the table");

// The key a column has in the JSON line.
constexpr const char* jsonKeyOf(const PointField& f) {
  return f.jsonKey ? f.jsonKey : f.name;
}

} // namespace pdamp
