#include "scenarios/Study.h"

#include "core/Errors.h"
#include "scenarios/ScenarioLoader.h"

#include <algorithm>
#include <functional>
#include <map>

namespace pdamp {

namespace {

// Keys whose values shape the settled bed: a case that sweeps only others (the excitation, the run length)
// starts from the same bed as the case before it.
bool shapesTheBed(const std::string& overrideText) {
  const std::string key = overrideText.substr(0, overrideText.find('='));
  for (const char* prefix : {"container", "particles", "materials", "gravity", "initial_state", "contact",
                             "simulation.seed", "simulation.dt", "simulation.integrator"}) {
    const std::string p = prefix;
    if (key == p || key.rfind(p + ".", 0) == 0) return true;
  }
  return false;
}

// Loads the scenario with the given overrides (from a file or from text).
using ScenarioSource = std::function<Scenario(const std::vector<std::string>&)>;

Study expandStudy(const ScenarioSource& load, const std::string& path,
                  const std::vector<std::string>& overrides) {
  Study study;
  const Scenario base = load(overrides);
  study.realisations = base.simulation.realisations;
  study.name = base.name;
  study.text = base.text;
  std::size_t combinations = 1;
  for (const SweepAxis& axis : base.sweep) combinations *= axis.values.size();
  std::map<std::string, int> firstWithBed;
  for (std::size_t k = 0; k < combinations; ++k) {
    // Mixed-radix digits of k: the last axis changes fastest.
    std::vector<std::size_t> index(base.sweep.size(), 0);
    for (std::size_t a = base.sweep.size(), rest = k; a-- > 0;) {
      index[a] = rest % base.sweep[a].values.size();
      rest /= base.sweep[a].values.size();
    }
    std::vector<std::string> caseOverrides = overrides;
    std::string label, parameters, bedKey;
    for (std::size_t a = 0; a < base.sweep.size(); ++a) {
      const SweepAxis& axis = base.sweep[a];
      const SweepValue& v = axis.values[index[a]];
      label += (label.empty() ? "" : ", ") + (axis.key == "variants" ? v.label : axis.key + "=" + v.label);
      const std::string json = v.json.substr(1, v.json.size() - 2);
      parameters += (parameters.empty() || json.empty() ? "" : ", ") + json;
      for (const std::string& o : v.overrides) {
        caseOverrides.push_back(o);
        if (shapesTheBed(o)) bedKey += o + ";";
      }
    }
    StudyCase c;
    try {
      c.scenario = base.sweep.empty() ? base : load(caseOverrides);
    } catch (const InputError& e) {
      throw InputError(path, base.sweep.front().line, "sweep",
                       "the case " + label + " is invalid: " + std::string(e.what()));
    }
    c.label = label;
    c.parameters = base.sweep.empty() ? "" : "{" + parameters + "}";
    c.bedKey = bedKey;
    const auto it = firstWithBed.find(bedKey);
    if (it == firstWithBed.end())
      firstWithBed[bedKey] = static_cast<int>(study.cases.size());
    else
      c.sharesBedWith = it->second;
    study.cases.push_back(std::move(c));
  }
  for (std::size_t c = 0; c < study.cases.size(); ++c) {
    const Scenario& s = study.cases[c].scenario;
    for (int r = 0; r < study.realisations; ++r) {
      for (std::size_t p = 0; p < s.points.size(); ++p) {
        StudyItem item;
        item.caseIndex = static_cast<int>(c);
        item.realisation = r;
        item.pointIndex = static_cast<int>(p);
        item.id = static_cast<int>(study.items.size());
        study.items.push_back(item);
      }
    }
  }
  return study;
}

} // namespace

Study loadStudy(const std::string& path, const std::vector<std::string>& overrides) {
  return expandStudy([&](const std::vector<std::string>& o) { return loadScenarioFile(path, o); }, path,
                     overrides);
}

Study loadStudyText(const std::string& text, const std::string& fileNameForMessages,
                    const std::string& baseDir, const std::vector<std::string>& overrides) {
  return expandStudy(
      [&](const std::vector<std::string>& o) {
        return loadScenarioText(text, fileNameForMessages, baseDir, o);
      },
      fileNameForMessages, overrides);
}

Scenario itemScenario(const Study& study, const StudyItem& item) {
  Scenario s = study.cases[static_cast<std::size_t>(item.caseIndex)].scenario;
  s.simulation.seed += static_cast<unsigned long>(item.realisation);
  s.excitation = s.points[static_cast<std::size_t>(item.pointIndex)];
  return s;
}

} // namespace pdamp
