#include "core/WorkerPool.h"

#include "core/Errors.h"

#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace pdamp {

namespace {

// A few microseconds of spinning before a thread sleeps: about the serial gap between the runs of one step.
// Longer spins would burn the time slices of a machine shared with other work.
constexpr int kSpin = 500;

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

} // namespace

WorkerPool::WorkerPool(int threads) {
  if (threads < 1)
    throw InputError("a worker pool needs at least one thread, got " + std::to_string(threads));
  cursors_ = std::vector<Cursor>(static_cast<std::size_t>(threads));
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { workerMain(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::work(int self) {
  // fn_, task_ and chunks_ stay fixed while any thread is in here: a worker enters only after it
  // registered as busy under the mutex, and a new run is set up only when no worker is busy.
  const int blocks = threads();
  for (int b = 0; b < blocks; ++b) {
    const int block = (self + b) % blocks; // own block first, then the others'
    const int end = blockBegin(block + 1);
    Cursor& cursor = cursors_[static_cast<std::size_t>(block)];
    for (;;) {
      if (cursor.next.load(std::memory_order_relaxed) >= end) break;
      const int c = cursor.next.fetch_add(1);
      if (c >= end) break;
      runChunk(c);
    }
  }
}

void WorkerPool::runChunk(int c) {
  try {
    fn_(task_, c);
  } catch (...) {
    std::lock_guard<std::mutex> lock(errorMutex_);
    if (errorChunk_ < 0 || c < errorChunk_) {
      errorChunk_ = c;
      error_ = std::current_exception();
    }
  }
  if (finished_.fetch_add(1) + 1 == chunks_) {
    std::lock_guard<std::mutex> lock(mutex_);
    done_.notify_all();
  }
}

void WorkerPool::workerMain(int self) {
  unsigned seen = 0;
  for (;;) {
    for (int s = 0; s < kSpin && generation_.load(std::memory_order_acquire) == seen; ++s) relax();
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_.load() != seen; });
      if (stop_) return;
      seen = generation_.load();
      ++busy_;
    }
    work(self);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busy_;
    }
    done_.notify_all();
  }
}

void WorkerPool::runErased(int chunks, Trampoline fn, void* task) {
  if (chunks <= 0) return;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; }); // a late worker may still be leaving the last run
    fn_ = fn;
    task_ = task;
    chunks_ = chunks;
    for (int b = 0; b < threads(); ++b) cursors_[static_cast<std::size_t>(b)].next.store(blockBegin(b));
    finished_.store(0);
    errorChunk_ = -1;
    error_ = nullptr;
    generation_.fetch_add(1);
  }
  if (!workers_.empty() && chunks > 1) wake_.notify_all();
  work(0);
  for (int s = 0; s < kSpin && finished_.load(std::memory_order_acquire) != chunks; ++s) relax();
  if (finished_.load() != chunks) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_.load() == chunks; });
  }
  if (error_) std::rethrow_exception(error_);
}

} // namespace pdamp
