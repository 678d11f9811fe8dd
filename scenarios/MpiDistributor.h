#pragma once
// Dynamic distribution of study items over MPI ranks (`mpirun -np K pdamp run study.yaml`): rank 0 hands out
// item ids one at a time as workers ask, receives each result as an opaque byte string and is the only
// writer; ranks 1..K-1 run the items. Every rank loads the same study from the same file, so an item id is
// all a worker needs. Built only when CMake finds MPI (PDAMP_HAVE_MPI); otherwise launchedUnderMpi() still
// detects mpirun so that the run can refuse clearly instead of running K copies of the whole study.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace pdamp {

class MpiDistributor {
public:
  // True when the process was started by an MPI launcher with more than one rank (OpenMPI, MPICH, PMIx).
  static bool launchedUnderMpi();
  static bool available(); // built with MPI

  MpiDistributor();  // MPI_Init; throws InputError when built without MPI
  ~MpiDistributor(); // MPI_Finalize
  MpiDistributor(const MpiDistributor&) = delete;
  MpiDistributor& operator=(const MpiDistributor&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0: hands out the ids in `todo` (in order) and calls onResult(id, bytes) for every result, one at a
  // time, until all are done or `stop` is set (then no new item starts; running ones still report). A
  // worker's error stops the distribution and is rethrown here with the worker's message.
  void coordinate(const std::vector<int>& todo, const std::function<void(int, const std::string&)>& onResult,
                  const std::atomic<bool>* stop);
  // Ranks > 0: ask for items, run them, send the results, until rank 0 says stop.
  void work(const std::function<std::string(int)>& run);

private:
  int rank_ = 0, size_ = 1;
};

} // namespace pdamp
