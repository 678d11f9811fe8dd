// `pdamp run`: load a scenario, expand its study (cases x realisations x excitation points), prepare each bed
// once, simulate every point on all cores (or over MPI ranks), save each finished point at once, report. A
// single point is a study of one item whose report prints the full summary (apps/pdamp/RunReport.h); a study
// prints progress and a table. Running the same command again resumes a study that was stopped or killed.
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "apps/pdamp/RunReport.h"
#include "apps/pdamp/StopSignal.h"
#include "core/Errors.h"
#include "results/ResultsReader.h"
#include "results/ResultsWriter.h"
#include "scenarios/MpiDistributor.h"
#include "scenarios/PointRecords.h"
#include "scenarios/Study.h"
#include "scenarios/StudyRunner.h"

#include <memory>

namespace pdamp {

namespace {

// Checked here so that a wrong value is reported against the flag, not against the override it becomes.
std::string snapshotsValue(const std::string& v) {
  const bool count = !v.empty() && v.size() < 10 && v.find_first_not_of("0123456789") == std::string::npos &&
                     std::stol(v) >= 1;
  if (v != "none" && v != "crossings" && !count)
    throw InputError(
        "pdamp run: --snapshots needs none, crossings (the container's x = 0 crossings) or N >= 1 "
        "(snapshots per period), got '" +
        v + "'");
  return v;
}

constexpr const char* kRunUsage = "pdamp run SCENARIO.yaml [OPTIONS]";

// Parses the arguments; false when --help was asked for (printed).
bool parseRun(const std::vector<std::string>& args, RunOptions& o) {
  CommandLine cli("pdamp run",
                  "Simulate a scenario: one excitation point (a summary) or a study of cases x "
                  "realisations x points (progress and a table), saved to an HDF5 results file.");
  cli.positional("scenario", "SCENARIO.yaml", "the scenario file (docs/scenario-reference.md)");
  std::vector<std::string> sets, snapshots;
  std::string threads;
  bool series = false;
  cli.flag("--json", o.json, "one JSON object per excitation point on stdout (the summary goes to stderr)");
  CLI::Option* setOption = cli.repeated("--set", sets, "KEY=VALUE",
                                        "override a scenario key by its dotted path, e.g. "
                                        "excitation.frequency_hz=60 (repeatable)");
  cli.value("--export-state", o.exportState, "FILE", "write the settled bed as a particle-state CSV file");
  cli.value("--out", o.out, "FILE.h5", "the results file (default results/NAME.h5)");
  CLI::Option* seriesOption =
      cli.flag("--series", series, "record the measured window's time series (same as output.series=true)");
  CLI::Option* snapshotsOption =
      cli.repeated("--snapshots", snapshots, "none|crossings|N",
                   "record particle snapshots at the x = 0 crossings or N per period (output.snapshots)");
  cli.value("--threads", threads, "N", "use at most N threads (default: every core)");
  cli.flag("--fresh", o.fresh, "start a study over instead of resuming its results file");
  if (!cli.parse(args)) return false;
  cli.count(1, 1, "scenario file", kRunUsage);
  o.scenario = cli.files()[0];
  if (cli.app().count("--threads") > 0) {
    const std::string& t = threads;
    if (t.empty() || t.size() > 4 || t.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(t) < 1)
      throw InputError("pdamp run: --threads needs a whole number >= 1, got '" + t + "'");
    o.threads = std::stoi(t);
  }
  // --series and --snapshots are shorthands for output keys, applied in command-line order with the --set
  // overrides (a later one wins).
  std::size_t nextSet = 0, nextSnapshots = 0;
  for (const CLI::Option* opt : cli.app().parse_order()) {
    if (opt == setOption)
      o.overrides.push_back(sets.at(nextSet++));
    else if (opt == seriesOption)
      o.overrides.push_back("output.series=true");
    else if (opt == snapshotsOption)
      o.overrides.push_back("output.snapshots=" + snapshotsValue(snapshots.at(nextSnapshots++)));
  }
  return true;
}

// Every run, one point or many: the results file (resumed for a study unless --fresh), the points on the
// runner's threads or the MPI ranks, each saved as it finishes, and the report at each stage.
int runStudy(const RunOptions& o, const Study& study, bool onePoint, std::FILE* say, const std::string& out) {
  std::unique_ptr<MpiDistributor> mpi;
  if (MpiDistributor::launchedUnderMpi()) mpi = std::make_unique<MpiDistributor>();
  const bool coordinator = !mpi || mpi->rank() == 0;
  RunnerOptions options;
  options.threads = mpi ? 1 : o.threads; // one point per rank under MPI
  // A single point has the machine to itself: --threads (or every core) are its step loop's. Ctrl-C lets a
  // study's running points finish and be saved; a single point has nothing to keep, so it ends the run.
  if (onePoint) options.cores = o.threads;
  options.stop = onePoint ? nullptr : &installStopSignal();
  StudyRunner runner(study, options);
  if (!coordinator) {
    mpi->work([&](int id) {
      const StudyItem& item = study.items[static_cast<std::size_t>(id)];
      const PointResult r = runner.runOne(item);
      return encodePointRecord(makePointRecord(study, item, itemScenario(study, item), r));
    });
    return 0;
  }

  const RunContext run{o, study, runner, out, say, mpi.get()};
  const std::unique_ptr<RunReport> report = onePoint ? makePointReport(run) : makeStudyReport(run);
  const Scenario& s0 = study.cases[0].scenario;
  ResultsHeader header{PDAMP_VERSION, study.name, o.scenario, study.text, s0.gravity};
  header.itemCount = study.items.size();
  report->annotate(header);
  // Resume: the same scenario text and study size, and not --fresh. A single point always runs afresh.
  std::vector<char> done(study.items.size(), 0);
  std::vector<PointRecord> records;
  if (!o.fresh) ResultsWriter::refuseOtherScenario(out, header); // finished points are never replaced unasked
  const bool resume = !onePoint && !o.fresh && ResultsWriter::resumable(out, header);
  if (resume) {
    const ResultsReader previous(out);
    for (const PointRecord& p : previous.points()) {
      if (p.itemId >= 0 && p.itemId < static_cast<std::int64_t>(done.size())) {
        done[static_cast<std::size_t>(p.itemId)] = 1;
        records.push_back(p);
      }
    }
  }
  // The results file exists from the start, marked running, so a run that is killed or fails leaves a file
  // that can never be read as complete.
  std::unique_ptr<ResultsWriter> writer =
      resume ? std::make_unique<ResultsWriter>(out, header, ResultsWriter::Resume{})
             : std::make_unique<ResultsWriter>(out, header);

  auto save = [&](const PointRecord& record, const PointResult* r) {
    const std::size_t index = writer->appendPoint(record);
    records.push_back(record);
    report->pointDone(record, r, index);
  };
  try {
    report->begin(*writer, static_cast<int>(records.size()));
    if (mpi) {
      std::vector<int> todo;
      for (const StudyItem& item : study.items)
        if (!done[static_cast<std::size_t>(item.id)]) todo.push_back(item.id);
      mpi->coordinate(
          todo, [&](int, const std::string& bytes) { save(decodePointRecord(bytes), nullptr); },
          options.stop);
    } else {
      runner.run(
          done,
          [&](const FinishedItem& f) {
            save(makePointRecord(study, f.item, f.scenario, f.result), &f.result);
          },
          report->recorder());
    }
  } catch (const std::exception& ex) {
    report->loopEnded();
    writer->fail(ex.what());
    throw;
  }
  report->loopEnded();
  const bool stopped = options.stop && options.stop->load() && records.size() < study.items.size();
  if (stopped) {
    writer->fail("stopped by a signal after " + std::to_string(records.size()) + " of " +
                 std::to_string(study.items.size()) + " points; run the same command again to resume");
    std::fprintf(say, "stopped: %zu of %zu points saved in %s; run the same command again to finish them\n",
                 records.size(), study.items.size(), out.c_str());
    return 130;
  }
  writer->finish();
  report->end(records, resume);
  return 0;
}

} // namespace

int runCommand(const std::vector<std::string>& args) {
  RunOptions o;
  if (!parseRun(args, o)) return 0;
  const Study study = loadStudy(o.scenario, o.overrides);
  // Human-readable lines go to stderr with --json, so stdout stays one JSON object per line.
  std::FILE* say = o.json ? stderr : stdout;
  const std::string out = o.out.empty() ? "results/" + study.name + ".h5" : o.out;
  const bool onePoint = study.items.size() == 1 && !MpiDistributor::launchedUnderMpi();
  return runStudy(o, study, onePoint, say, out);
}

} // namespace pdamp
