#pragma once
// One excitation point as a JSON object, shared by `pdamp run --json` and `pdamp show --json`; the keys and
// their order come from results/PointFields.h.
#include "results/JsonLine.h"
#include "results/PointRecord.h"

#include <string>

namespace pdamp {

// motion_mode_metrics is stored as a JSON object; anything else is passed on as a string.
std::string metricsJson(const std::string& metrics);
// The point's fields (JsonPart::Point); callers may add more before str().
JsonLine pointJson(const PointRecord& p);
// Adds the point's place in its study (JsonPart::Study) to j.
JsonLine& studyPlaceJson(JsonLine& j, const PointRecord& p);

} // namespace pdamp
