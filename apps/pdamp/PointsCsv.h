#pragma once
// The points of a results file as a CSV table for spreadsheets and pandas: one row per point, one column per
// field of results/PointFields.h (the motion classifier's numbers left to --json), the case's swept values as
// a column per swept key.
#include "results/PointRecord.h"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace pdamp {

// The swept values of a case ("" or the JSON object PointRecord::caseParameters holds) as (key, value) pairs
// in their order, each value as its JSON text (a list or an object in flow form).
std::vector<std::pair<std::string, std::string>> sweptValues(const std::string& caseParameters);

// Writes the header and one row per point; numbers with 17 significant digits (they read back exactly).
void writePointsCsv(std::FILE* out, const std::vector<PointRecord>& points);

} // namespace pdamp
