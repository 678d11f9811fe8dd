// pdamp.Point (one PointRecord) and pdamp.Results (the points of a run or a results file). A point's
// attributes are the columns of results/PointFields.h under their dataset names, so the Python names are the
// HDF5 file's and the JSON line's; Results.array(name) gives a column as a numpy array.
#include "python/Bindings.h"

#include "core/Errors.h"
#include "results/FileLayout.h"
#include "results/PointFields.h"
#include "results/PointJson.h"
#include "results/ResultsReader.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string_view>

namespace py = pybind11;

namespace pdamp::python {

namespace {

py::array_t<double> toArray(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::array_t<double> toArray(const std::vector<Vec3>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t(3)});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (py::ssize_t k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = v[i][static_cast<int>(k)];
  return a;
}

// One field of a point as a Python value; the JSON-object strings (motion-mode metrics, swept values) as
// dicts.
py::object fieldValue(const PointField& f, const PointRecord& p) {
  return std::visit(
      [&](auto member) -> py::object {
        const auto& v = p.*member;
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Vec3>) {
          return py::make_tuple(v.x(), v.y(), v.z());
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (f.jsonObject) return py::module_::import("json").attr("loads")(metricsJson(v));
          return py::str(v);
        } else {
          return py::cast(v);
        }
      },
      f.member);
}

const PointField& field(const std::string& name) {
  for (const PointField& f : kPointFields)
    if (name == f.name) return f;
  std::string names;
  for (const PointField& f : kPointFields) names += (names.empty() ? "" : ", ") + std::string(f.name);
  throw py::key_error("no point field '" + name + "'; fields: " + names);
}

py::dict pointDict(const PointRecord& p) {
  py::dict d;
  for (const PointField& f : kPointFields) d[f.name] = fieldValue(f, p);
  return d;
}

// A numeric column over all points (integers as int64, the direction as an (n, 3) array).
py::object column(const Results& r, const std::string& name) {
  const PointField& f = field(name);
  return std::visit(
      [&](auto member) -> py::object {
        using T = std::decay_t<decltype(r.points[0].*member)>;
        const auto n = static_cast<py::ssize_t>(r.points.size());
        if constexpr (std::is_same_v<T, Vec3>) {
          std::vector<Vec3> v;
          for (const PointRecord& p : r.points) v.push_back(p.*member);
          return toArray(v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          py::list l;
          for (const PointRecord& p : r.points) l.append(fieldValue(f, p));
          return l;
        } else {
          py::array_t<T> a(n);
          auto w = a.template mutable_unchecked<1>();
          for (py::ssize_t i = 0; i < n; ++i) w(i) = r.points[static_cast<std::size_t>(i)].*member;
          return a;
        }
      },
      f.member);
}

// Under the names of the results file's datasets (results/FileLayout.h), as in h5py.
py::dict seriesDict(const PointSeries& s) {
  py::dict d;
  for (const SeriesColumn& c : kSeriesColumns) d[c.name] = toArray(s.*c.member);
  return d;
}

py::dict snapshotDict(const ParticleSnapshot& s) {
  py::dict d;
  d["time_s"] = s.time;
  d["radius_m"] = toArray(s.radius);
  for (const auto& a : kSnapshotVectors) d[a.name] = toArray(s.*a.member);
  for (const auto& a : kSnapshotScalars) d[a.name] = toArray(s.*a.member);
  return d;
}

// The row of item `index` in study order (the file stores rows in the order points finished).
std::size_t fileRow(const ResultsReader& reader, const PointRecord& p) {
  const auto& rows = reader.points();
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].itemId == p.itemId) return i;
  throw InputError(reader.path(), 0, "", "no row of item " + std::to_string(p.itemId));
}

const PointRecord& at(const Results& r, std::size_t k) {
  if (k >= r.points.size())
    throw py::index_error("no point " + std::to_string(k) + "; the results have " +
                          std::to_string(r.points.size()));
  return r.points[k];
}

Results readResults(const std::string& path) {
  const ResultsReader reader(path);
  Results r;
  r.path = path;
  r.info = reader.info();
  r.points = reader.points();
  std::stable_sort(r.points.begin(), r.points.end(),
                   [](const PointRecord& a, const PointRecord& b) { return a.itemId < b.itemId; });
  return r;
}

py::dict infoDict(const ResultsInfo& i) {
  py::dict d;
  d["scenario_name"] = i.scenarioName;
  d["scenario_file"] = i.scenarioFile;
  d["scenario_text"] = i.scenarioText;
  d["program_version"] = i.programVersion;
  d["created_utc"] = i.createdUtc;
  d["finished_utc"] = i.finishedUtc;
  d["complete"] = i.complete;
  d["status"] = i.status;
  d["item_count"] = i.itemCount;
  return d;
}

} // namespace

void bindResults(py::module_& m) {
  py::class_<PointRecord> point(m, "Point",
                                "One finished excitation point; attributes as in the results file.");
  for (const PointField& f : kPointFields)
    point.def_property_readonly(f.name, [&f](const PointRecord& p) { return fieldValue(f, p); });
  point.def("to_dict", &pointDict, "Every field by its name.")
      .def(
          "json",
          [](const PointRecord& p) {
            JsonLine j = pointJson(p);
            return studyPlaceJson(j, p).str();
          },
          "The JSON line pdamp show --json prints for the point.")
      .def("__repr__", [](const PointRecord& p) {
        return "<pdamp.Point f=" + py::repr(py::float_(p.frequencyHz)).cast<std::string>() +
               " Hz gamma=" + py::repr(py::float_(p.gamma)).cast<std::string>() +
               " eta_star=" + py::repr(py::float_(p.etaStar)).cast<std::string>() + " " + p.caseLabel + ">";
      });

  py::class_<Results>(m, "Results", "The points of a run or of a results file, in study order.")
      .def("__len__", [](const Results& r) { return r.points.size(); })
      .def("__getitem__", [](const Results& r, std::size_t k) { return at(r, k); })
      .def_property_readonly("points", [](const Results& r) { return r.points; })
      .def("array", &column, py::arg("name"),
           "One field over all points: a numpy array (int64 for counts, (n, 3) for the direction), a list "
           "for text and JSON objects.")
      .def(
          "arrays",
          [](const Results& r) {
            py::dict d;
            for (const PointField& f : kPointFields)
              if (!std::holds_alternative<std::string PointRecord::*>(f.member))
                d[f.name] = column(r, f.name);
            return d;
          },
          "Every numeric field as a numpy array, by name.")
      .def(
          "series",
          [](const Results& r, std::size_t k) {
            const PointRecord& p = at(r, k);
            if (r.path.empty()) {
              const auto it = r.series.find(k);
              if (it == r.series.end())
                throw InputError("point " + std::to_string(k) +
                                 " has no time series; run one point with series=True");
              return seriesDict(it->second);
            }
            const ResultsReader reader(r.path);
            return seriesDict(reader.series(fileRow(reader, p)));
          },
          py::arg("k"),
          "The measured window's time series of point k as numpy arrays, named as in the results file.")
      .def(
          "snapshot",
          [](const Results& r, std::size_t k, std::size_t index) {
            if (r.path.empty())
              throw InputError("snapshots are read from results files (pdamp.read_results)");
            const ResultsReader reader(r.path);
            return snapshotDict(reader.snapshot(fileRow(reader, at(r, k)), index));
          },
          py::arg("k"), py::arg("m"), "Particle snapshot m of point k (lab frame) as numpy arrays.")
      .def_property_readonly("info",
                             [](const Results& r) -> py::object {
                               if (!r.info) return py::none();
                               return infoDict(*r.info);
                             })
      .def_property_readonly("complete", [](const Results& r) { return !r.info || r.info->complete; })
      .def("__repr__", [](const Results& r) {
        return "<pdamp.Results " + std::to_string(r.points.size()) + " point(s)" +
               (r.path.empty() ? std::string() : " from " + r.path) + ">";
      });

  m.def("read_results", &readResults, py::arg("path"),
        "Read a results file (docs/results-file.md); points in study order. An unfinished file reads too: "
        "check .complete.");
}

} // namespace pdamp::python
