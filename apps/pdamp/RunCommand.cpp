// `pdamp run`: load a scenario, prepare the bed once, simulate its excitation point, report.
#include "analysis/ResultsFile.h"
#include "analysis/XdmfWriter.h"
#include "apps/pdamp/Commands.h"
#include "apps/pdamp/PointJson.h"
#include "engine/core/Errors.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/PointRecorder.h"
#include "scenarios/PointSimulation.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/StateFile.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace pdamp {

namespace {

struct RunOptions {
  std::string scenario;
  bool json = false;
  std::vector<std::string> overrides;
  std::string exportState;
  std::string out; // HDF5 results file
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
    else if (a == "--series") // shorthands for output keys, applied in order with the --set overrides
      o.overrides.push_back("output.series=true");
    else if (a == "--snapshots")
      o.overrides.push_back("output.snapshots=" + snapshotsValue(value("--snapshots")));
    else if (!a.empty() && a[0] == '-')
      throw InputError("pdamp run: unknown option '" + a +
                       "'; allowed: --json, --set KEY=VALUE, --export-state FILE, --out FILE.h5, --series, "
                       "--snapshots none|crossings|N");
    else if (o.scenario.empty())
      o.scenario = a;
    else
      throw InputError("pdamp run: more than one scenario file given ('" + o.scenario + "', '" + a + "')");
  }
  if (o.scenario.empty())
    throw InputError("pdamp run: no scenario file given (usage: pdamp run SCENARIO.yaml)");
  return o;
}

std::string modeMetricsJson(const MotionModeResult& m) {
  JsonLine j;
  for (const auto& [name, value] : m.metrics) j.number(name, value);
  if (m.mode == MotionMode::Transition)
    j.text("nearest", toString(m.nearest)).text("second_nearest", toString(m.secondNearest));
  return j.str();
}

PointRecord toRecord(const Scenario& s, const ExcitationSpec& e, const PointResult& r) {
  PointRecord p;
  p.frequencyHz = r.frequencyHz;
  p.gamma = r.gamma;
  p.amplitude = r.amplitude;
  p.direction = e.direction;
  p.seed = s.simulation.seed;
  p.etaStar = r.metrics.etaStar;
  p.lossFactor = r.metrics.lossFactor;
  p.mEffRatio = r.metrics.mEffRatio;
  p.eDissPerCycle = r.metrics.eDissPerCycle;
  p.eDissLedgerPerCycle = r.eDissLedgerPerCycle;
  p.normalPerCycle = r.normalPerCycle;
  p.frictionPerCycle = r.frictionPerCycle;
  p.containerWorkPerCycle = r.containerWorkPerCycle;
  p.ledgerResidualRatio = r.ledgerResidualRatio;
  p.motionMode = toString(r.motionMode.mode);
  p.motionModeMetrics = modeMetricsJson(r.motionMode);
  p.dt = r.timeStep.dt;
  p.steps = r.steps;
  p.wallSeconds = r.wallSeconds;
  return p;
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
} // namespace

int runCommand(const std::vector<std::string>& args) {
  const RunOptions o = parseRun(args);
  const Scenario s = loadScenarioFile(o.scenario, o.overrides);
  // Human-readable lines go to stderr with --json, so stdout stays one JSON object per line.
  std::FILE* say = o.json ? stderr : stdout;

  // The results file exists from the start, marked running, so a run that is killed or fails leaves a file
  // that can never be read as complete.
  const std::string out = o.out.empty() ? "results/" + s.name + ".h5" : o.out;
  ResultsWriter writer(out, {PDAMP_VERSION, s.name, o.scenario, s.text, s.gravity});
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
  std::fprintf(say,
               "  excitation: f = %.4g Hz, Gamma = %.4g, X = %.4g mm, V = %.4g m/s along [%.3g, %.3g, %.3g]; "
               "%d periods, first %d discarded\n",
               e.frequencyHz, e.gamma, 1e3 * e.amplitude, e.amplitude * 2 * 3.141592653589793 * e.frequencyHz,
               e.direction.x(), e.direction.y(), e.direction.z(), s.simulation.periods,
               s.simulation.discardPeriods);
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

  const PointResult r = simulatePoint(s, model, bed.state, e, recording ? &recorder : nullptr);
  std::fprintf(say, "  time step: %s\n", r.timeStep.reason.c_str());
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
               "  %ld steps in %.3g s (%.3g us per step), %ld contact evaluations, %ld broadphase rebuilds",
               r.steps, r.wallSeconds, 1e6 * r.wallSeconds / static_cast<double>(r.steps),
               r.contactEvaluations, r.broadphaseRebuilds);
  if (r.dampingCaps > 0)
    std::fprintf(say, ", damping capped for stability in %ld evaluations", r.dampingCaps);
  std::fprintf(say, "\n");

  const PointRecord record = toRecord(s, e, r);
  if (o.json) {
    JsonLine j = pointJson(record);
    j.number("speed_amplitude_m_s", r.speedAmplitude)
        .number("p_diss_W", r.metrics.pDiss)
        .number("p_max_W", r.metrics.pMax)
        .number("e_diss_rad_J", r.metrics.eDissPerRad)
        .integer("measured_periods", r.measuredPeriods)
        .integer("damping_caps", r.dampingCaps);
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

} // namespace pdamp
