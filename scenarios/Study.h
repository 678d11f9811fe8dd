#pragma once
// A study: the cases a scenario's `sweep:` spans (the Cartesian product of its axes, each value applied like
// `--set KEY=VALUE` and validated like the file) times its excitation points times its realisations. Items
// are numbered in a fixed order (case, realisation, point), so results are keyed the same whatever runs them.
#include "scenarios/Scenario.h"

#include <string>
#include <vector>

namespace pdamp {

struct StudyCase {
  Scenario scenario;      // the case's own scenario (its sweep values applied)
  std::string label;      // "gravity=[0, 0, 0], container.orientation={preset: x45}" ("" without sweep)
  std::string parameters; // the swept values as one JSON object ("" without sweep)
  std::string bedKey;     // cases with the same key can share their settled beds
  int sharesBedWith = -1; // the first case with the same bed key, or -1 if it settles its own
};

struct StudyItem {
  int caseIndex = 0;
  int realisation = 0; // 0 .. K-1: seed = simulation.seed + realisation
  int pointIndex = 0;  // into the case's scenario.points
  int id = 0;          // position in Study::items
};

struct Study {
  std::string name;
  std::string text; // the scenario YAML after the command line's overrides (sweep included)
  std::vector<StudyCase> cases;
  std::vector<StudyItem> items;
  int realisations = 1;
};

// Loads the scenario (with the command line's overrides) and expands its sweep. Errors in a swept value are
// reported against the sweep key and its line.
Study loadStudy(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from scenario text (see loadScenarioText: the name for messages, relative paths against baseDir).
Study loadStudyText(const std::string& text, const std::string& fileNameForMessages,
                    const std::string& baseDir, const std::vector<std::string>& overrides = {});

// The scenario of one item: its case's, with the realisation's seed.
Scenario itemScenario(const Study& study, const StudyItem& item);

} // namespace pdamp
