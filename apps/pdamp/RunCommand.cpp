// `pdamp run`: load a scenario, expand its study (cases x realisations x excitation points), prepare each bed
// once, simulate every point on all cores (or over MPI ranks), save each finished point at once, report. A
// single point prints the full summary; a study prints progress and a table. Running the same command again
// resumes a study that was stopped or killed.
#include "analysis/ResultsFile.h"
#include "analysis/XdmfWriter.h"
#include "apps/pdamp/Commands.h"
#include "apps/pdamp/PointJson.h"
#include "apps/pdamp/Progress.h"
#include "apps/pdamp/StopSignal.h"
#include "containers/Capacity.h"
#include "core/Errors.h"
#include "core/Harmonic.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/MpiDistributor.h"
#include "scenarios/PointRecorder.h"
#include "scenarios/PointRecords.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/StateFile.h"
#include "scenarios/Study.h"
#include "scenarios/StudyRunner.h"

#include <algorithm>
#include <map>
#include <thread>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace pdamp {

namespace {

int bedSize(const Scenario& s) {
  int n = 0;
  for (const auto& g : s.particles) n += g.count;
  return n;
}

std::string threadSetting(const Scenario& s) {
  return s.simulation.threads > 0 ? "simulation.threads: " + std::to_string(s.simulation.threads)
                                  : std::string("simulation.threads: auto");
}

// What the step loop of one point runs on, for the summary: `asked` is simulation.threads resolved.
std::string describeThreads(const Scenario& s, int asked, int used) {
  char buf[256];
  if (used > 1)
    std::snprintf(buf, sizeof buf,
                  "%d threads (%s); contact forces summed per particle in a fixed order, so the numbers are "
                  "those of one thread",
                  used, threadSetting(s).c_str());
  else if (asked > 1)
    std::snprintf(buf, sizeof buf, "1 thread (%s): %d particles are below the %d from which threads pay off",
                  threadSetting(s).c_str(), bedSize(s), kParallelMinParticles);
  else
    std::snprintf(buf, sizeof buf, "1 thread (%s)", threadSetting(s).c_str());
  return buf;
}

struct RunOptions {
  std::string scenario;
  bool json = false;
  std::vector<std::string> overrides;
  std::string exportState;
  std::string out;    // HDF5 results file
  int threads = 0;    // 0: all cores
  bool fresh = false; // start over even if the results file could be resumed
};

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

RunOptions parseRun(const std::vector<std::string>& args) {
  RunOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= args.size()) throw InputError(std::string("pdamp run: ") + flag + " needs a value");
      return args[++i];
    };
    if (a == "--json")
      o.json = true;
    else if (a == "--set")
      o.overrides.push_back(value("--set"));
    else if (a.rfind("--set=", 0) == 0)
      o.overrides.push_back(a.substr(6));
    else if (a == "--export-state")
      o.exportState = value("--export-state");
    else if (a == "--out")
      o.out = value("--out");
    else if (a == "--threads") {
      const std::string t = value("--threads");
      if (t.empty() || t.size() > 4 || t.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(t) < 1)
        throw InputError("pdamp run: --threads needs a whole number >= 1, got '" + t + "'");
      o.threads = std::stoi(t);
    } else if (a == "--fresh")
      o.fresh = true;
    else if (a == "--series") // shorthands for output keys, applied in order with the --set overrides
      o.overrides.push_back("output.series=true");
    else if (a == "--snapshots")
      o.overrides.push_back("output.snapshots=" + snapshotsValue(value("--snapshots")));
    else if (!a.empty() && a[0] == '-')
      throw InputError("pdamp run: unknown option '" + a +
                       "'; allowed: --json, --set KEY=VALUE, --export-state FILE, --out FILE.h5, --series, "
                       "--snapshots none|crossings|N, --threads N, --fresh");
    else if (o.scenario.empty())
      o.scenario = a;
    else
      throw InputError("pdamp run: more than one scenario file given ('" + o.scenario + "', '" + a + "')");
  }
  if (o.scenario.empty())
    throw InputError("pdamp run: no scenario file given (usage: pdamp run SCENARIO.yaml)");
  return o;
}

// The container's cavity surface for the pictures and ParaView: its origin is the container frame's, its axes
// the lab's (the snapshots are stored in the lab's axes).
TriangleMesh containerSurfaceMesh(const ModelSetup& model) {
  TriangleMesh mesh = model.container->surface();
  mesh.transform(model.orientation, Vec3::Zero());
  return mesh;
}

ContainerSurface toSurface(const TriangleMesh& mesh) {
  const auto v = mesh.vertices();
  const auto t = mesh.triangles();
  return {std::vector<Vec3>(v.begin(), v.end()), std::vector<std::array<int, 3>>(t.begin(), t.end())};
}

} // namespace

namespace {
int simulateAndReport(const RunOptions& o, const Scenario& s, std::FILE* say, ResultsWriter& writer,
                      const std::string& out);
int runStudy(const RunOptions& o, const Study& study, std::FILE* say, const std::string& out);
} // namespace

int runCommand(const std::vector<std::string>& args) {
  const RunOptions o = parseRun(args);
  const Study study = loadStudy(o.scenario, o.overrides);
  // Human-readable lines go to stderr with --json, so stdout stays one JSON object per line.
  std::FILE* say = o.json ? stderr : stdout;
  const std::string out = o.out.empty() ? "results/" + study.name + ".h5" : o.out;
  if (study.items.size() > 1 || MpiDistributor::launchedUnderMpi()) return runStudy(o, study, say, out);

  // One point: the full summary. The results file exists from the start, marked running, so a run that is
  // killed or fails leaves a file that can never be read as complete.
  const Scenario& s = study.cases[0].scenario;
  ResultsHeader header{PDAMP_VERSION, s.name, o.scenario, study.text, s.gravity};
  header.itemCount = 1;
  ResultsWriter writer(out, header);
  try {
    return simulateAndReport(o, s, say, writer, out);
  } catch (const std::exception& ex) {
    writer.fail(ex.what());
    throw;
  }
}

namespace {
int simulateAndReport(const RunOptions& o, const Scenario& s, std::FILE* say, ResultsWriter& writer,
                      const std::string& out) {
  const ModelSetup model = makeModelSetup(s);
  const PreparedBed bed = prepareBed(s, model);
  if (!o.exportState.empty()) writeStateFile(o.exportState, bed.state);

  const ExcitationSpec& e = s.excitation;
  std::fprintf(say, "pdamp run: %s (%s)\n", s.name.c_str(), o.scenario.c_str());
  std::fprintf(say, "  bed: %zu spheres, m_bed = %.4g kg\n", bed.state.size(), model.bedMass);
  for (const auto& d : bed.description) std::fprintf(say, "  %s\n", d.c_str());
  for (const auto& c : model.choices) std::fprintf(say, "  %s\n", c.c_str());
  const Vec3 down = downDirection(model.settings.gravity);
  const int nMax = bed.capacity > 0 ? bed.capacity : capacity(*model.container, model.maxRadius, down);
  const ClearanceEstimate fill = clearanceEstimate(*model.container, static_cast<int>(bed.state.size()), nMax,
                                                   model.toContainer(s.excitation.direction));
  std::fprintf(say,
               "  capacity: N_max = %d (ordered layers), fill ratio N/N_max = %.4g, kappa = %.4g (Eq. 21), "
               "clearance kappa L = %.4g mm along the excitation (L = %.4g mm)\n",
               fill.nMax, fill.fillRatio, fill.kappa, 1e3 * fill.clearance, 1e3 * fill.length);
  std::fprintf(say,
               "  excitation: f = %.4g Hz, Gamma = %.4g, X = %.4g mm, V = %.4g m/s along [%.3g, %.3g, %.3g]; "
               "%d periods, first %d discarded\n",
               e.frequencyHz, e.gamma, 1e3 * e.amplitude,
               speedAmplitude(e.amplitude, angularFrequency(e.frequencyHz)), e.direction.x(), e.direction.y(),
               e.direction.z(), s.simulation.periods, s.simulation.discardPeriods);
  std::fflush(say);

  // Snapshots go to the file in batches while the point runs, so a long run never holds them all.
  const OutputSpec& output = s.output;
  PointRecorder recorder(
      output,
      [&writer](std::span<const ParticleSnapshot> batch) {
        writer.writeSnapshots(writer.pointCount(), batch);
      },
      model.orientation);
  const bool recording = recorder.recordsSeries() || recorder.recordsSnapshots();
  if (recorder.recordsSnapshots()) writer.writeContainerSurface(toSurface(containerSurfaceMesh(model)));

  // A single point has the machine to itself: `auto` threads are every core (or --threads).
  Scenario point = s;
  point.simulation.threads = pointThreads(
      s, o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), 1);
  const PointResult r = simulatePoint(point, model, bed.state, e, recording ? &recorder : nullptr);
  std::fprintf(say, "  time step: %s\n", r.timeStep.reason.c_str());
  std::fprintf(say, "  step loop: %s\n", describeThreads(s, point.simulation.threads, r.threads).c_str());
  std::fprintf(say,
               "results over the last %d periods (container force on the bed, + along the excitation):\n",
               r.measuredPeriods);
  std::fprintf(say, "  reduced loss factor eta* = %.4f   loss factor eta = %.4f   m_eff/m_bed = %.4f\n",
               r.metrics.etaStar, r.metrics.lossFactor, r.metrics.mEffRatio);
  std::fprintf(say, "  motion mode: %s (%s)\n", toString(r.motionMode.mode).c_str(),
               r.motionMode.reason.c_str());
  std::fprintf(
      say,
      "  E_diss per cycle: complex power %.5g J, energy ledger %.5g J (normal %.4g J, friction %.4g J)\n",
      r.metrics.eDissPerCycle, r.eDissLedgerPerCycle, r.normalPerCycle, r.frictionPerCycle);
  std::fprintf(
      say, "  energy balance: container work %.5g J = dE %.3g J + dissipated %.5g J, residual %.3g %%\n",
      r.balance.containerWork, r.balance.deltaEnergy, r.balance.dissipated(), 100.0 * r.ledgerResidualRatio);
  std::fprintf(say,
               "  %ld steps in %.3g s (%.3g us per step; the step loop alone %.3g s, %.3g us per step), %ld "
               "contact evaluations, %ld broadphase rebuilds",
               r.steps, r.wallSeconds, 1e6 * r.wallSeconds / static_cast<double>(r.steps), r.stepSeconds,
               1e6 * r.stepSeconds / static_cast<double>(r.steps), r.contactEvaluations,
               r.broadphaseRebuilds);
  if (r.dampingCaps > 0)
    std::fprintf(say, ", damping capped for stability in %ld evaluations", r.dampingCaps);
  std::fprintf(say, "\n");

  Study one;
  one.cases.push_back(StudyCase{s, "", "", "", -1});
  PointRecord record = makePointRecord(one, StudyItem{}, s, r);
  record.itemId = 0;
  if (o.json) {
    JsonLine j = pointJson(record);
    j.number("speed_amplitude_m_s", r.speedAmplitude)
        .number("step_s", r.stepSeconds)
        .number("p_diss_W", r.metrics.pDiss)
        .number("p_max_W", r.metrics.pMax)
        .number("e_diss_rad_J", r.metrics.eDissPerRad)
        .integer("measured_periods", r.measuredPeriods)
        .integer("damping_caps", r.dampingCaps)
        .integer("n_max", fill.nMax)
        .number("fill_ratio", fill.fillRatio)
        .number("kappa", fill.kappa)
        .number("clearance_m", fill.clearance)
        .text("walls", model.walls.isMesh() ? "mesh" : "analytic");
    std::printf("%s\n", j.str().c_str());
  }
  const std::size_t index = writer.appendPoint(record);
  if (recorder.recordsSeries()) writer.writeSeries(index, recorder.series());
  writer.finish();
  std::fprintf(say, "results written to %s (pdamp show %s)\n", out.c_str(), out.c_str());
  if (recorder.recordsSeries())
    std::fprintf(say, "  time series: %zu samples, every %d steps of the measured window\n",
                 recorder.series().t.size(), output.seriesStride);
  if (recorder.recordsSnapshots()) {
    const std::string xdmf = xdmfPathFor(out);
    writeXdmf(out, xdmf);
    std::fprintf(say, "  %zu particle snapshots; for ParaView: %s; pictures: pdamp snapshot %s\n",
                 recorder.snapshotCount(), xdmf.c_str(), out.c_str());
  }
  return 0;
}

} // namespace

namespace {

// One JSON line per finished point: the point's fields, its place in the study, and the case's swept values
// under "case".
// The container of a case against its bed, for each point's JSON (paper Eq. 21).
struct CaseContainer {
  ClearanceEstimate fill;
  bool meshWalls = false;
};

std::string studyPointJson(const PointRecord& p, const PointResult* r, const CaseContainer& c) {
  JsonLine j = pointJson(p);
  j.integer("n_max", c.fill.nMax)
      .number("fill_ratio", c.fill.fillRatio)
      .number("kappa", c.fill.kappa)
      .number("clearance_m", c.fill.clearance)
      .text("walls", c.meshWalls ? "mesh" : "analytic");
  j.integer("item_id", static_cast<long>(p.itemId))
      .integer("case_index", static_cast<long>(p.caseIndex))
      .integer("point_index", static_cast<long>(p.pointIndex))
      .integer("realisation", static_cast<long>(p.realisation))
      .integer("seed", static_cast<long>(p.seed))
      .text("case_label", p.caseLabel)
      .raw("case", p.caseParameters.empty() ? "{}" : p.caseParameters)
      .number("eta_star_drift", p.etaStarDrift);
  if (r) j.integer("stationary", r->trend.stationary ? 1 : 0);
  return j.str();
}

// Realisation statistics of every (case, point) with more than one finished realisation.
void reportRealisations(const Study& study, const std::vector<PointRecord>& records, bool json,
                        std::FILE* say) {
  if (study.realisations < 2) return;
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<const PointRecord*>> groups;
  for (const PointRecord& p : records) groups[{p.caseIndex, p.pointIndex}].push_back(&p);
  std::fprintf(say, "realisations (mean, standard deviation, 95 %% interval of the mean):\n");
  for (const auto& [key, group] : groups) {
    std::vector<double> eta, meff;
    int drifting = 0;
    for (const PointRecord* p : group) {
      eta.push_back(p->etaStar);
      meff.push_back(p->mEffRatio);
      drifting += std::abs(p->etaStarDrift) > 0.1 ? 1 : 0;
    }
    const SampleStats e = sampleStats(eta), m = sampleStats(meff);
    const PointRecord& first = *group.front();
    std::fprintf(
        say,
        "  %s%sf = %.4g Hz, Gamma = %.4g: eta* %.4f +- %.4f (CI %.4f), m_eff/m_bed %.4f +- %.4f, %d of %d "
        "realisations%s\n",
        first.caseLabel.c_str(), first.caseLabel.empty() ? "" : ": ", first.frequencyHz, first.gamma, e.mean,
        e.stddev, e.ciHalfWidth, m.mean, m.stddev, e.n, study.realisations,
        drifting > 0 ? " (drifting windows: run more periods)" : "");
    if (json) {
      JsonLine j;
      j.text("summary", "realisations")
          .integer("case_index", static_cast<long>(key.first))
          .integer("point_index", static_cast<long>(key.second))
          .text("case_label", first.caseLabel)
          .raw("case", first.caseParameters.empty() ? "{}" : first.caseParameters)
          .number("frequency_hz", first.frequencyHz)
          .number("gamma", first.gamma)
          .integer("realisations", e.n)
          .number("eta_star_mean", e.mean)
          .number("eta_star_std", e.stddev)
          .number("eta_star_ci95", e.ciHalfWidth)
          .number("m_eff_ratio_mean", m.mean)
          .number("m_eff_ratio_std", m.stddev)
          .number("m_eff_ratio_ci95", m.ciHalfWidth)
          .integer("drifting_windows", drifting);
      std::printf("%s\n", j.str().c_str());
    }
  }
}

int runStudy(const RunOptions& o, const Study& study, std::FILE* say, const std::string& out) {
  std::unique_ptr<MpiDistributor> mpi;
  if (MpiDistributor::launchedUnderMpi()) mpi = std::make_unique<MpiDistributor>();
  const bool coordinator = !mpi || mpi->rank() == 0;
  RunnerOptions options;
  options.threads = mpi ? 1 : o.threads; // one point per rank under MPI
  options.stop = &installStopSignal();
  StudyRunner runner(study, options);
  if (!coordinator) {
    mpi->work([&](int id) {
      const StudyItem& item = study.items[static_cast<std::size_t>(id)];
      const PointResult r = runner.runOne(item);
      return encodePointRecord(makePointRecord(study, item, itemScenario(study, item), r));
    });
    return 0;
  }

  const Scenario& s0 = study.cases[0].scenario;
  ResultsHeader header{PDAMP_VERSION, study.name, o.scenario, study.text, s0.gravity};
  header.itemCount = study.items.size();
  // Each case's capacity and clearance; the first case's also go to the file for the maps' X_opt line
  // (paper Eqs. 18, 21).
  std::vector<CaseContainer> containers;
  for (std::size_t c = 0; c < study.cases.size(); ++c) {
    const Scenario& cs = study.cases[c].scenario;
    const auto model = runner.model(static_cast<int>(c));
    const Vec3 down = downDirection(model->settings.gravity);
    int n = 0;
    for (const auto& g : cs.particles) n += g.count;
    containers.push_back({clearanceEstimate(*model->container, n, model->maxRadius, down,
                                            model->toContainer(cs.excitation.direction)),
                          model->walls.isMesh()});
  }
  header.nMax = containers[0].fill.nMax;
  header.kappa = containers[0].fill.kappa;
  header.clearance = containers[0].fill.clearance;
  header.length = containers[0].fill.length;
  // Resume: the same scenario text and study size, and not --fresh.
  std::vector<char> done(study.items.size(), 0);
  std::vector<PointRecord> records;
  const bool resume = !o.fresh && ResultsWriter::resumable(out, header);
  if (resume) {
    const ResultsReader previous(out);
    for (const PointRecord& p : previous.points()) {
      if (p.itemId >= 0 && p.itemId < static_cast<std::int64_t>(done.size())) {
        done[static_cast<std::size_t>(p.itemId)] = 1;
        records.push_back(p);
      }
    }
  }
  std::unique_ptr<ResultsWriter> writer =
      resume ? std::make_unique<ResultsWriter>(out, header, ResultsWriter::Resume{})
             : std::make_unique<ResultsWriter>(out, header);
  const int already = static_cast<int>(records.size());

  std::fprintf(say, "pdamp run: %s (%s): %zu case(s) x %d realisation(s) x %zu point(s) = %zu points\n",
               study.name.c_str(), o.scenario.c_str(), study.cases.size(), study.realisations,
               s0.points.size(), study.items.size());
  for (std::size_t c = 0; c < study.cases.size(); ++c) {
    const StudyCase& sc = study.cases[c];
    if (sc.label.empty()) continue;
    std::fprintf(say, "  case %zu: %s (%s)\n", c, sc.label.c_str(),
                 sc.sharesBedWith >= 0
                     ? ("shares the settled bed of case " + std::to_string(sc.sharesBedWith)).c_str()
                     : "settles its own bed");
  }
  for (const auto& c : runner.model(0)->choices) std::fprintf(say, "  %s\n", c.c_str());
  if (s0.output.series || s0.output.snapshots != SnapshotTiming::None)
    std::fprintf(say, "  note: output.series and output.snapshots are recorded for single-point runs only\n");
  {
    // As StudyRunner resolves it: the points running at once share the cores.
    const int concurrent =
        std::max(1, std::min(runner.threads(), static_cast<int>(study.items.size()) - already));
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int asked = mpi ? pointThreads(s0, 1, 1) : pointThreads(s0, cores, concurrent);
    const int used = bedSize(s0) >= kParallelMinParticles ? asked : 1;
    std::fprintf(say, "  step loop of each point (case 0): %s\n", describeThreads(s0, asked, used).c_str());
  }
  std::fprintf(say, "  running on %s; results: %s\n",
               mpi ? (std::to_string(mpi->size() - 1) + " MPI worker rank(s), rank 0 writes").c_str()
                   : (std::to_string(runner.threads()) + " thread(s)").c_str(),
               out.c_str());
  std::fflush(say);

  Progress progress(static_cast<int>(study.items.size()), already, stderr);
  auto save = [&](const PointRecord& record, const PointResult* r) {
    writer->appendPoint(record);
    records.push_back(record);
    if (o.json)
      std::printf("%s\n",
                  studyPointJson(record, r, containers[static_cast<std::size_t>(record.caseIndex)]).c_str());
    std::fflush(stdout); // one line per finished point, as it finishes, also into a pipe or file
    char what[160];
    std::snprintf(what, sizeof what, "f = %.4g Hz, Gamma = %.4g: eta* = %.4f, %s", record.frequencyHz,
                  record.gamma, record.etaStar, record.motionMode.c_str());
    progress.pointDone(record.caseLabel.empty() ? std::string(what) : record.caseLabel + ", " + what);
  };
  try {
    if (mpi) {
      std::vector<int> todo;
      for (const StudyItem& item : study.items)
        if (!done[static_cast<std::size_t>(item.id)]) todo.push_back(item.id);
      mpi->coordinate(
          todo, [&](int, const std::string& bytes) { save(decodePointRecord(bytes), nullptr); },
          options.stop);
    } else {
      runner.run(done, [&](const FinishedItem& f) {
        save(makePointRecord(study, f.item, f.scenario, f.result), &f.result);
      });
    }
  } catch (const std::exception& ex) {
    progress.finish();
    writer->fail(ex.what());
    throw;
  }
  progress.finish();
  const bool stopped = options.stop->load() && records.size() < study.items.size();
  if (stopped) {
    writer->fail("stopped by a signal after " + std::to_string(records.size()) + " of " +
                 std::to_string(study.items.size()) + " points; run the same command again to resume");
    std::fprintf(say, "stopped: %zu of %zu points saved in %s; run the same command again to finish them\n",
                 records.size(), study.items.size(), out.c_str());
    return 130;
  }
  writer->finish();
  // How each bed was made (prepared once per case and realisation, reused by the cases that share it).
  for (std::size_t c = 0; c < study.cases.size(); ++c) {
    if (study.cases[c].sharesBedWith >= 0 || resume) continue;
    for (const auto& line : runner.bed(static_cast<int>(c), 0)->description)
      std::fprintf(say, "  %s%s\n", study.cases.size() > 1 ? ("case " + std::to_string(c) + " ").c_str() : "",
                   line.c_str());
  }
  reportRealisations(study, records, o.json, say);
  std::fprintf(say, "results written to %s (%zu points; pdamp show %s, pdamp plot %s)\n", out.c_str(),
               records.size(), out.c_str(), out.c_str());
  return 0;
}

} // namespace

} // namespace pdamp
