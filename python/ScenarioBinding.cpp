// pdamp.Scenario: a scenario file or a dict, with overrides given as {key: value} (each as `--set key=value`
// with the value written as JSON, which YAML reads) or as "KEY=VALUE" strings. Nothing is simulated here.
#include "python/Bindings.h"

#include "core/Errors.h"

#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace py = pybind11;

namespace pdamp::python {

namespace {

// Overrides from a dict {dotted.key: value} or a list of "KEY=VALUE" strings, in their order.
std::vector<std::string> overridesFrom(const py::object& set) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  const py::object dumps = py::module_::import("json").attr("dumps");
  if (py::isinstance<py::dict>(set)) {
    for (const auto& [key, value] : set.cast<py::dict>())
      out.push_back(
          py::str(key).cast<std::string>() + "=" +
          (py::isinstance<py::str>(value) ? value.cast<std::string>() : dumps(value).cast<std::string>()));
    return out;
  }
  if (py::isinstance<py::str>(set)) return {set.cast<std::string>()}; // one "KEY=VALUE"
  for (const py::handle item : set.cast<py::iterable>()) out.push_back(py::str(item).cast<std::string>());
  return out;
}

ScenarioSource fromFile(const std::string& path, const py::object& set) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, 0, "", "cannot open scenario file: no such file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  ScenarioSource s{text.str(), path, std::filesystem::path(path).parent_path().string(), overridesFrom(set)};
  s.study(); // validate now, so a bad file or key fails where it is given
  return s;
}

ScenarioSource fromDict(const py::dict& d, const std::string& baseDir, const std::string& name,
                        const py::object& set) {
  // JSON is YAML: the dict is written as indented JSON, so a message's line number points into that text.
  const std::string text =
      py::module_::import("json").attr("dumps")(d, py::arg("indent") = 2).cast<std::string>();
  ScenarioSource s{text, name, baseDir, overridesFrom(set)};
  s.study();
  return s;
}

py::list points(const ScenarioSource& src) {
  const Study study = src.study();
  py::list out;
  for (const StudyItem& item : study.items) {
    const Scenario s = itemScenario(study, item);
    py::dict p;
    p["item_id"] = item.id;
    p["case_index"] = item.caseIndex;
    p["realisation"] = item.realisation;
    p["point_index"] = item.pointIndex;
    p["case_label"] = study.cases[static_cast<std::size_t>(item.caseIndex)].label;
    p["frequency_hz"] = s.excitation.frequencyHz;
    p["gamma"] = s.excitation.gamma;
    p["amplitude_m"] = s.excitation.amplitude;
    out.append(p);
  }
  return out;
}

} // namespace

void bindScenario(py::module_& m) {
  py::class_<ScenarioSource>(
      m, "Scenario", "A scenario (docs/scenario-reference.md) with overrides; validated as pdamp run does.")
      .def_static("load", &fromFile, py::arg("path"), py::arg("set") = py::none(),
                  "Load a scenario file; `set` overrides keys: {'excitation.frequency_hz': 60} or "
                  "['excitation.frequency_hz=60'].")
      .def_static("from_dict", &fromDict, py::arg("scenario"), py::arg("base_dir") = ".",
                  py::arg("name") = "<dict>", py::arg("set") = py::none(),
                  "A scenario from a dict of the YAML keys; relative paths in it resolve against base_dir.")
      .def(
          "set",
          [](const ScenarioSource& s, const py::object& set) {
            ScenarioSource t = s;
            for (std::string& o : overridesFrom(set)) t.overrides.push_back(std::move(o));
            t.study();
            return t;
          },
          py::arg("set"), "A copy with more overrides (applied after the ones it has).")
      .def_property_readonly("name", [](const ScenarioSource& s) { return s.study().name; })
      .def_property_readonly("source", [](const ScenarioSource& s) { return s.name; })
      .def_property_readonly("overrides", [](const ScenarioSource& s) { return s.overrides; })
      .def_property_readonly(
          "text", [](const ScenarioSource& s) { return s.study().text; },
          "The scenario YAML after the overrides.")
      .def_property_readonly(
          "cases",
          [](const ScenarioSource& s) {
            std::vector<std::string> labels;
            for (const StudyCase& c : s.study().cases) labels.push_back(c.label);
            return labels;
          },
          "The labels of the study's cases (its sweep); [''] without a sweep.")
      .def_property_readonly("points", &points,
                             "Every item of the study (case x realisation x excitation point) as a dict.")
      .def("__repr__", [](const ScenarioSource& s) {
        return "<pdamp.Scenario " + s.name + " with " + std::to_string(s.overrides.size()) + " override(s)>";
      });
}

} // namespace pdamp::python
