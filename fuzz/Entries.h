#pragma once
// What each fuzz target does with one input, shared by the libFuzzer targets (fuzz_*.cpp) and the default
// test suite, which replays the regression inputs of fuzz/regressions/TARGET/ through the same functions
// (tests/hostile). Each returns normally when the input is accepted or refused with pdamp's InputError;
// anything else (another exception, a sanitizer report, a hang) is a finding.
#include "core/Errors.h"
#include "fuzz/FuzzInput.h"
#include "geometry/MeshImport.h"
#include "results/ResultsReader.h"
#include "scenarios/CorTableFile.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/StateFile.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace pdamp::fuzz {

// Scenario text -> validated scenario or InputError, the whole schema.
inline void scenarioText(const std::uint8_t* data, std::size_t size) {
  try {
    (void)loadScenarioText(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml", "", {});
  } catch (const InputError&) {
  }
}

inline constexpr const char* kBaselineText = R"(name: baseline
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 58, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 25, discard_periods: 5, integrator: gear5, dt: auto, seed: 1}
)";

// --set overrides: each input line is one KEY=VALUE (at most 8) applied to the baseline scenario.
inline void setOverrides(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> overrides;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line) && overrides.size() < 8;) overrides.push_back(line);
  try {
    (void)loadScenarioText(kBaselineText, "baseline.yaml", "", overrides);
  } catch (const InputError&) {
  }
}

// Mesh bytes through assimp and the topology checks; the first byte picks the format (STL, OBJ, PLY).
inline void meshFile(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  static const char* const kExtensions[] = {".stl", ".obj", ".ply"};
  const ScratchFile file(data + 1, size - 1, kExtensions[data[0] % 3]);
  const std::string& path = file.path();
  try {
    MeshImportOptions options;
    options.units = LengthUnit::Millimetre;
    (void)importMesh(path, options);
  } catch (const InputError&) {
  }
}

// Particle-state CSV with the overlap check (steel and aluminium densities known).
inline void stateFile(const std::uint8_t* data, std::size_t size) {
  const ScratchFile file(data, size, ".csv");
  const std::string& path = file.path();
  try {
    std::vector<int> lines;
    const BedState s = readStateFile(path, {{7800.0, 0}, {2702.0, 1}}, &lines);
    checkStateOverlaps(path, s, lines, 0.05);
  } catch (const InputError&) {
  }
}

// e(v) table CSV.
inline void corTable(const std::uint8_t* data, std::size_t size) {
  const ScratchFile file(data, size, ".csv");
  const std::string& path = file.path();
  try {
    (void)readCorTable(path);
  } catch (const InputError&) {
  }
}

// Results-file bytes: header, points, series, snapshots and surface, as `pdamp show` and a resumed run read
// them.
inline void resultsFile(const std::uint8_t* data, std::size_t size) {
  const ScratchFile file(data, size, ".h5");
  const std::string& path = file.path();
  try {
    const ResultsReader r(path);
    for (std::size_t i = 0; i < r.points().size() && i < 4; ++i) {
      if (r.hasSeries(i)) (void)r.series(i);
      for (std::size_t k = 0; k < r.snapshotCount(i) && k < 4; ++k) (void)r.snapshot(i, k);
    }
    if (r.hasContainerSurface()) (void)r.containerSurface();
  } catch (const InputError&) {
  }
}

} // namespace pdamp::fuzz
