#include "scenarios/MpiDistributor.h"

#include "core/Errors.h"

#include <cstdlib>
#include <stdexcept>

#ifdef PDAMP_HAVE_MPI
// The C API only: OpenMPI's and MPICH's headers otherwise pull in the removed C++ bindings.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace pdamp {

namespace {

int envInt(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : 0;
}

#ifdef PDAMP_HAVE_MPI
// Messages: a worker sends kReady (empty) or kResult (id, bytes) or kFailed (message); rank 0 answers
// kAssign (id) or kStop.
enum Tag : int { kReady = 1, kResult = 2, kFailed = 3, kAssign = 4, kStop = 5 };
#endif

} // namespace

bool MpiDistributor::launchedUnderMpi() {
  return envInt("OMPI_COMM_WORLD_SIZE") > 1 || envInt("PMI_SIZE") > 1 || envInt("PMIX_SIZE") > 1 ||
         envInt("MPI_LOCALNRANKS") > 1;
}

bool MpiDistributor::available() {
#ifdef PDAMP_HAVE_MPI
  return true;
#else
  return false;
#endif
}

MpiDistributor::MpiDistributor() {
#ifdef PDAMP_HAVE_MPI
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  throw InputError("pdamp was started by mpirun but built without MPI: install libopenmpi-dev (Debian) and "
                   "rebuild, or run without mpirun (all cores are used by default)");
#endif
}

MpiDistributor::~MpiDistributor() {
#ifdef PDAMP_HAVE_MPI
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
#endif
}

void MpiDistributor::coordinate(const std::vector<int>& todo,
                                const std::function<void(int, const std::string&)>& onResult,
                                const std::atomic<bool>* stop) {
#ifdef PDAMP_HAVE_MPI
  std::size_t next = 0;
  int active = size_ - 1; // workers not yet told to stop
  std::string failure;
  while (active > 0) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    std::string message(static_cast<std::size_t>(bytes), '\0');
    MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kResult && failure.empty()) {
      const std::size_t colon = message.find(':');
      try {
        onResult(std::atoi(message.substr(0, colon).c_str()), message.substr(colon + 1));
      } catch (const std::exception& e) {
        failure = e.what(); // stop every worker before rethrowing, or they would wait for ever
      }
    } else if (status.MPI_TAG == kFailed && failure.empty()) {
      failure = "rank " + std::to_string(status.MPI_SOURCE) + ": " + message;
    }
    // Hand out the next item, or stop this worker.
    const bool more = failure.empty() && next < todo.size() && !(stop && stop->load());
    if (more) {
      const int id = todo[next++];
      MPI_Send(&id, 1, MPI_INT, status.MPI_SOURCE, kAssign, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_INT, status.MPI_SOURCE, kStop, MPI_COMM_WORLD);
      --active;
    }
  }
  if (!failure.empty()) throw std::runtime_error(failure);
#else
  (void)todo;
  (void)onResult;
  (void)stop;
#endif
}

void MpiDistributor::work(const std::function<std::string(int)>& run) {
#ifdef PDAMP_HAVE_MPI
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kReady, MPI_COMM_WORLD);
  while (true) {
    MPI_Status status;
    int id = -1;
    MPI_Recv(&id, 1, MPI_INT, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) return;
    try {
      const std::string result = std::to_string(id) + ":" + run(id);
      MPI_Send(result.data(), static_cast<int>(result.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      MPI_Send(what.data(), static_cast<int>(what.size()), MPI_CHAR, 0, kFailed, MPI_COMM_WORLD);
    }
  }
#else
  (void)run;
#endif
}

} // namespace pdamp
