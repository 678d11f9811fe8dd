#pragma once
// A finished point of a study as the results file stores it. Its byte form (for results that travel from an
// MPI worker to the one writer) is results/PointBytes.h.
#include "results/PointBytes.h"
#include "results/PointRecord.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/Study.h"

#include <string>

namespace pdamp {

// The record of item `item` of `study`, run with the item's scenario `s`.
PointRecord makePointRecord(const Study& study, const StudyItem& item, const Scenario& s,
                            const PointResult& r);

} // namespace pdamp
