#pragma once
// The parts of the `pdamp` Python module, one file each: scenarios (ScenarioBinding.cpp), results and their
// numpy arrays (ResultsBinding.cpp), running points and studies (RunBinding.cpp).
#include "results/PointRecord.h"
#include "results/ResultsFile.h"
#include "scenarios/Study.h"

#include <pybind11/pybind11.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pdamp::python {

// A scenario as Python holds it: its YAML text, where it came from and the overrides on top, expanded into a
// study whenever it is needed (so every use validates exactly as `pdamp run` does).
struct ScenarioSource {
  std::string text;
  std::string name;    // file name for messages
  std::string baseDir; // relative paths inside the scenario resolve against it
  std::vector<std::string> overrides;
  Study study() const { return loadStudyText(text, name, baseDir, overrides); }
};

// The points of a run or of a results file, in study order, with what else is known about them.
struct Results {
  std::vector<PointRecord> points;
  std::optional<ResultsInfo> info;           // from a file
  std::string path;                          // the file, "" for an in-process run
  std::map<std::size_t, PointSeries> series; // by row: a run's recorded series
};

void bindScenario(pybind11::module_& m);
void bindResults(pybind11::module_& m);
void bindRun(pybind11::module_& m);

} // namespace pdamp::python
