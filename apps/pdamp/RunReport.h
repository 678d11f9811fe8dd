#pragma once
// What `pdamp run` tells its user. Every run is a study (a single point is a study of one item) and takes
// the same path through RunCommand: the study runner, one results file, a save per finished point. The
// report is what differs: a study prints its plan, progress and a realisations table; a single point prints
// the long summary of its bed, excitation and results, and records its time series and snapshots.
#include "containers/Capacity.h"
#include "results/JsonLine.h"
#include "results/ResultsWriter.h"
#include "scenarios/MpiDistributor.h"
#include "scenarios/PointRecorder.h"
#include "scenarios/Study.h"
#include "scenarios/StudyRunner.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace pdamp {

struct RunOptions {
  std::string scenario;
  bool json = false;
  std::vector<std::string> overrides;
  std::string exportState;
  std::string out;    // HDF5 results file
  int threads = 0;    // 0: all cores
  bool fresh = false; // start over even if the results file could be resumed
};

// The run a report describes; everything outlives the report.
struct RunContext {
  const RunOptions& options;
  const Study& study;
  StudyRunner& runner;
  const std::string& out;    // the results file
  std::FILE* say;            // human-readable lines (stderr with --json, so stdout stays JSON)
  const MpiDistributor* mpi; // null when not run under MPI
};

class RunReport {
public:
  virtual ~RunReport() = default;
  // Adds to the results file's header what the report knows of the study before the writer is opened.
  virtual void annotate(ResultsHeader& header) = 0;
  // Before the first point, the results file open (`already` points kept from a resumed run).
  virtual void begin(ResultsWriter& writer, int already) = 0;
  // What records the point's output (a single point's `output:` keys), or none.
  virtual PointRecorder* recorder() { return nullptr; }
  // A finished point, saved as point `index` of the file; r is null for a point an MPI rank ran.
  virtual void pointDone(const PointRecord& record, const PointResult* r, std::size_t index) = 0;
  // The points stopped running: all done, stopped by a signal, or failed.
  virtual void loopEnded() {}
  // After the results file is finished; `records` are all its points, `resumed` whether the run continued
  // an earlier file.
  virtual void end(const std::vector<PointRecord>& records, bool resumed) = 0;
};

std::unique_ptr<RunReport> makePointReport(const RunContext& run);
// The JSON line's fields of a case's container and bed: N_max, fill ratio, kappa, clearance, wall kind.
JsonLine& containerJson(JsonLine& j, const ClearanceEstimate& fill, bool meshWalls);
std::unique_ptr<RunReport> makeStudyReport(const RunContext& run);

// What the step loop of one point of `s` runs on, for the summaries: `asked` is simulation.threads
// resolved, `used` what the point ran on.
std::string describeThreads(const Scenario& s, int asked, int used);
int bedSize(const Scenario& s);

} // namespace pdamp
