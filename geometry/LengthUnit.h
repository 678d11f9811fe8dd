#pragma once
// Length units a mesh file may be written in. pdamp is SI inside: a coordinate c in the file is c * metres()
// metres. Units are a required key for imported meshes (docs/architecture.md, "Mesh walls").
#include "core/Errors.h"

#include <string>
#include <string_view>

namespace pdamp {

enum class LengthUnit { Metre, Millimetre, Inch };

// Metres per unit: 1, 1e-3, 0.0254 (the inch is exactly 25.4 mm).
constexpr double metresPerUnit(LengthUnit u) {
  switch (u) {
  case LengthUnit::Metre:
    return 1.0;
  case LengthUnit::Millimetre:
    return 1e-3;
  case LengthUnit::Inch:
    return 0.0254;
  }
  return 1.0;
}

// The spelling used in scenario files and messages: "m", "mm", "in".
constexpr const char* unitName(LengthUnit u) {
  switch (u) {
  case LengthUnit::Metre:
    return "m";
  case LengthUnit::Millimetre:
    return "mm";
  case LengthUnit::Inch:
    return "in";
  }
  return "m";
}

// Parses "m", "mm" or "in"; anything else is an InputError naming `file` and `key`.
inline LengthUnit parseLengthUnit(std::string_view text, const std::string& file = "",
                                  const std::string& key = "units") {
  if (text == "m") return LengthUnit::Metre;
  if (text == "mm") return LengthUnit::Millimetre;
  if (text == "in") return LengthUnit::Inch;
  throw InputError(file, 0, key, "unknown length unit '" + std::string(text) + "'; allowed: m, mm, in");
}

} // namespace pdamp
