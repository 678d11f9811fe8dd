#include "scenarios/StudyRunner.h"

#include <exception>
#include <future>
#include <map>
#include <mutex>
#include <thread>

namespace pdamp {

// Lazily built, shared objects: the first thread to ask builds, the others wait on the same future.
struct StudyRunner::Cache {
  std::mutex mutex;
  std::map<int, std::shared_future<std::shared_ptr<const ModelSetup>>> models;
  std::map<std::pair<int, int>, std::shared_future<std::shared_ptr<const PreparedBed>>> beds;

  template <class Key, class T, class Make>
  std::shared_ptr<const T> get(std::map<Key, std::shared_future<std::shared_ptr<const T>>>& map,
                               const Key& key, Make make) {
    std::promise<std::shared_ptr<const T>> promise;
    std::shared_future<std::shared_ptr<const T>> future;
    bool mine = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = map.find(key);
      if (it == map.end()) {
        future = promise.get_future().share();
        map.emplace(key, future);
        mine = true;
      } else {
        future = it->second;
      }
    }
    if (mine) {
      try {
        promise.set_value(make());
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    return future.get();
  }
};

StudyRunner::StudyRunner(const Study& study, RunnerOptions options)
    : study_(study), options_(options), cache_(std::make_unique<Cache>()) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  threads_ = options_.threads > 0 ? options_.threads : static_cast<int>(cores);
  cores_ = options_.cores > 0 ? options_.cores : static_cast<int>(cores);
}

StudyRunner::~StudyRunner() = default;

std::shared_ptr<const ModelSetup> StudyRunner::model(int caseIndex) {
  return cache_->get(cache_->models, caseIndex, [&] {
    return std::make_shared<const ModelSetup>(
        makeModelSetup(study_.cases[static_cast<std::size_t>(caseIndex)].scenario));
  });
}

std::shared_ptr<const PreparedBed> StudyRunner::bed(int caseIndex, int realisation) {
  const StudyCase& c = study_.cases[static_cast<std::size_t>(caseIndex)];
  const int owner = c.sharesBedWith >= 0 ? c.sharesBedWith : caseIndex;
  return cache_->get(cache_->beds, std::make_pair(owner, realisation), [&] {
    StudyItem item;
    item.caseIndex = owner;
    item.realisation = realisation;
    const Scenario s = itemScenario(study_, item);
    return std::make_shared<const PreparedBed>(prepareBed(s, *model(owner)));
  });
}

PointResult StudyRunner::runOne(const StudyItem& item) {
  Scenario s = itemScenario(study_, item);
  s.simulation.threads = pointThreads(s, 1, 1); // an MPI rank is one core unless asked
  const std::shared_ptr<const ModelSetup> m = model(item.caseIndex);
  const std::shared_ptr<const PreparedBed> b = bed(item.caseIndex, item.realisation);
  return simulatePoint(s, *m, b->state, s.excitation);
}

int StudyRunner::run(const std::vector<char>& done,
                     const std::function<void(const FinishedItem&)>& onFinished, PointRecorder* recorder) {
  std::vector<const StudyItem*> todo;
  for (const StudyItem& item : study_.items)
    if (done.empty() || !done[static_cast<std::size_t>(item.id)]) todo.push_back(&item);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::atomic<int> ran{0};
  std::mutex reportMutex;
  std::exception_ptr error;
  // Points running at once share the cores: with simulation.threads `auto` a point takes what is left.
  const int concurrent = std::max(1, std::min(threads_, static_cast<int>(todo.size())));
  auto worker = [&] {
    while (!failed && !(options_.stop && options_.stop->load())) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const StudyItem& item = *todo[k];
      try {
        Scenario s = itemScenario(study_, item);
        s.simulation.threads = pointThreads(s, cores_, concurrent);
        const std::shared_ptr<const ModelSetup> m = model(item.caseIndex);
        const std::shared_ptr<const PreparedBed> b = bed(item.caseIndex, item.realisation);
        const PointResult r = simulatePoint(s, *m, b->state, s.excitation, recorder);
        std::lock_guard<std::mutex> lock(reportMutex);
        if (failed) return;
        onFinished(FinishedItem{item, s, *m, *b, r});
        ++ran;
      } catch (...) {
        std::lock_guard<std::mutex> lock(reportMutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  const int n = concurrent;
  if (n == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  return ran;
}

} // namespace pdamp
