#pragma once
// A finished point as the results file stores it, and the same as bytes (for results that travel from an MPI
// worker to the one writer).
#include "analysis/ResultsFile.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/Study.h"

#include <string>

namespace pdamp {

// The record of item `item` of `study`, run with the item's scenario `s`.
PointRecord makePointRecord(const Study& study, const StudyItem& item, const Scenario& s,
                            const PointResult& r);

// Exact round trip: doubles as their bits, strings with their lengths.
std::string encodePointRecord(const PointRecord& p);
PointRecord decodePointRecord(const std::string& bytes); // throws std::runtime_error if malformed

} // namespace pdamp
