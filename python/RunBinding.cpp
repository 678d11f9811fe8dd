// pdamp.run: a scenario's study (one point or many) on this process's threads, the way `pdamp run` runs it
// (the same StudyRunner and the same records), without a results file. The study runs on a thread of its
// own while the calling thread, holding the interpreter, hands each finished point to the progress callback
// and watches for Ctrl-C: then no new point starts, the running ones finish, and KeyboardInterrupt is raised.
#include "python/Bindings.h"

#include "scenarios/PointRecorder.h"
#include "scenarios/PointRecords.h"
#include "scenarios/StudyRunner.h"

#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace py = pybind11;

namespace pdamp::python {

namespace {

constexpr auto kSignalPoll = std::chrono::milliseconds(100); // how soon Ctrl-C is seen

Results runStudy(const ScenarioSource& source, int threads, const py::object& progress, bool series) {
  if (threads < 0) throw py::value_error("threads must be >= 0 (0: every core)");
  const Study study = source.study();
  const bool onePoint = study.items.size() == 1;
  if (series && !onePoint)
    throw py::value_error("series=True records one point; this study has " +
                          std::to_string(study.items.size()) +
                          " (read series of a study from a results file of pdamp run --series)");
  std::atomic<bool> stop{false};
  RunnerOptions options;
  options.threads = threads;
  if (onePoint) options.cores = threads; // as pdamp run: a single point has the cores asked for
  options.stop = &stop;
  StudyRunner runner(study, options);
  std::optional<PointRecorder> recorder;
  if (series) {
    OutputSpec spec = study.cases[0].scenario.output;
    spec.series = true;
    recorder.emplace(spec, PointRecorder::SnapshotSink{}, runner.model(0)->orientation);
  }

  std::mutex mutex;
  std::condition_variable wake;
  std::deque<PointRecord> finished;
  bool ended = false;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      runner.run(
          {},
          [&](const FinishedItem& f) {
            PointRecord record = makePointRecord(study, f.item, f.scenario, f.result);
            const std::lock_guard lock(mutex);
            finished.push_back(std::move(record));
            wake.notify_one();
          },
          recorder ? &*recorder : nullptr);
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    ended = true;
    wake.notify_one();
  });

  Results results;
  std::vector<std::optional<PointRecord>> byItem(study.items.size());
  std::optional<py::error_already_set> interrupt; // Ctrl-C, or an exception from the callback
  std::size_t done = 0;
  for (bool last = false; !last;) {
    std::deque<PointRecord> batch;
    {
      const py::gil_scoped_release release;
      std::unique_lock lock(mutex);
      wake.wait_for(lock, kSignalPoll, [&] { return ended || !finished.empty(); });
      batch.swap(finished);
      last = ended;
    }
    for (PointRecord& r : batch) {
      ++done;
      const std::size_t id = static_cast<std::size_t>(r.itemId);
      byItem[id] = std::move(r);
      if (progress.is_none() || interrupt) continue;
      try {
        progress(done, study.items.size(), *byItem[id]);
      } catch (py::error_already_set& e) {
        interrupt.emplace(std::move(e));
        stop = true;
      }
    }
    if (!interrupt && PyErr_CheckSignals() != 0) {
      interrupt.emplace(); // takes the KeyboardInterrupt Python just raised
      stop = true;
    }
  }
  {
    const py::gil_scoped_release release;
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (failure) std::rethrow_exception(failure);
  for (auto& r : byItem)
    if (r) results.points.push_back(std::move(*r));
  if (recorder) results.series[0] = recorder->series();
  return results;
}

} // namespace

void bindRun(py::module_& m) {
  m.def("run", &runStudy, py::arg("scenario"), py::arg("threads") = 0, py::arg("progress") = py::none(),
        py::arg("series") = false,
        "Run the scenario's study (a single point or cases x realisations x points) as pdamp run does and "
        "return its Results in study order. progress(done, total, point) is called as points finish; Ctrl-C "
        "lets the running points finish and raises KeyboardInterrupt. series=True (one point) records the "
        "measured window's time series: Results.series(0).");
}

} // namespace pdamp::python
