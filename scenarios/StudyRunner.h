#pragma once
// Runs the items of a study on a pool of threads: one excitation point per thread at a time, handed out in
// item order as threads become free. Every point is a deterministic function of its case, realisation and
// point alone (its own DemSystem, its own bed copy), so the results do not depend on the thread count or on
// which thread ran what; only the order in which they finish does, and results are keyed by item id.
//
// Beds are settled once per (bed key, realisation) and shared by the cases whose sweep leaves the bed
// unchanged; model setups once per case. Both are built on first use, by the first thread that needs them.
#include "scenarios/BedPreparation.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/Study.h"

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace pdamp {

struct RunnerOptions {
  int threads = 0; // points running at once; 0: every core
  // The cores those points share (simulation.threads `auto` takes each point's part); 0: every core. A
  // one-point study gives its point the cores asked for (`pdamp run --threads`).
  int cores = 0;
  const std::atomic<bool>* stop = nullptr; // when set, no new item starts (running ones finish)
};

// What a finished item reports (called from the worker threads, one at a time).
struct FinishedItem {
  const StudyItem& item;
  const Scenario& scenario; // the item's scenario (case, seed, excitation)
  const ModelSetup& model;
  const PreparedBed& bed;
  const PointResult& result;
};

class StudyRunner {
public:
  StudyRunner(const Study& study, RunnerOptions options);
  ~StudyRunner();
  StudyRunner(const StudyRunner&) = delete;
  StudyRunner& operator=(const StudyRunner&) = delete;

  // Runs every item whose id is not marked in `done` (done.size() == items, or empty for none). onFinished
  // is called for each finished item, never concurrently; an exception from a point (or from onFinished)
  // stops the pool and is rethrown here after running items have finished. Returns how many items ran.
  // `recorder`, for a study of one point, records that point's output (scenario key `output`).
  int run(const std::vector<char>& done, const std::function<void(const FinishedItem&)>& onFinished,
          PointRecorder* recorder = nullptr);

  // Runs one item on the calling thread (an MPI worker's unit of work).
  PointResult runOne(const StudyItem& item);

  int threads() const { return threads_; }
  int cores() const { return cores_; }
  // The bed prepared for a case and realisation (prepared now if needed), e.g. for --export-state.
  std::shared_ptr<const PreparedBed> bed(int caseIndex, int realisation);
  std::shared_ptr<const ModelSetup> model(int caseIndex);

private:
  struct Cache;
  const Study& study_;
  RunnerOptions options_;
  int threads_ = 1;
  int cores_ = 1;
  std::unique_ptr<Cache> cache_;
};

} // namespace pdamp
