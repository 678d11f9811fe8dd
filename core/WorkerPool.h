#pragma once
// A small persistent pool of threads for the step loop of one simulation: run(chunks, task) calls task(c)
// once for every chunk c in [0, chunks), on the calling thread and the pool's workers, and returns when all
// have finished. The chunks are cut into one contiguous block per thread, and thread t runs its block t
// first: the step's runs (predict, pairs, particles, correct) then touch about the same particles on the same
// core, so the particle data stays in that core's cache instead of moving between cores at every run. A
// thread that finishes its block takes the remaining chunks of the others one at a time (a shared machine
// slows threads unevenly), so which thread runs a chunk varies; callers keep results deterministic by
// writing each chunk's output to its own slot and combining the slots in chunk order afterwards.
//
// The workers sleep on a condition variable between runs, after a short spin: a step issues a few runs of
// a millisecond or less each at large N, and waking a sleeping thread costs some microseconds.
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace pdamp {

class WorkerPool {
public:
  // threads >= 1 in all, the calling thread included (threads - 1 workers are started).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // If tasks throw, the exception of the lowest chunk is rethrown here once every chunk has run, so the
  // error reported does not depend on the thread count either.
  template <class Task> void run(int chunks, Task& task) {
    runErased(
        chunks, [](void* t, int c) { (*static_cast<Task*>(t))(c); }, &task);
  }

private:
  using Trampoline = void (*)(void*, int);
  void runErased(int chunks, Trampoline fn, void* task);
  // The chunk loop of thread `self` (0: the caller), shared by the caller and the workers.
  void work(int self);
  void workerMain(int self);
  void runChunk(int c);
  int blockBegin(int block) const { return static_cast<int>(static_cast<long>(chunks_) * block / threads()); }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // The current run (written under mutex_ before generation_ is bumped).
  Trampoline fn_ = nullptr;
  void* task_ = nullptr;
  int chunks_ = 0;
  // Next chunk to hand out of each thread's block, a cache line each: the threads claim from their own
  // blocks at the same time.
  struct alignas(64) Cursor {
    std::atomic<int> next{0};
  };
  std::vector<Cursor> cursors_;
  std::atomic<int> finished_{0}; // chunks finished
  std::atomic<unsigned> generation_{0};
  int busy_ = 0; // workers inside work(), under mutex_
  bool stop_ = false;
  std::mutex errorMutex_;
  int errorChunk_ = -1;
  std::exception_ptr error_;
};

} // namespace pdamp
