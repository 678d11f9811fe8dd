#pragma once
// A PointRecord as bytes, for results that travel from an MPI worker to the one writer. The columns follow
// results/PointFields.h in table order; the form is private to one build of pdamp (both ends run the same
// binary), so it carries no version.
#include "results/PointRecord.h"

#include <string>

namespace pdamp {

// Exact round trip: numbers as their bits (NaN payloads included), strings with their lengths.
std::string encodePointRecord(const PointRecord& p);
PointRecord decodePointRecord(const std::string& bytes); // throws std::runtime_error if malformed

} // namespace pdamp
