// The report of a single point: the bed, the model choices, capacity and excitation before it runs; the
// time step, the step loop and the full results after; its time series and snapshots in the results file.
#include "apps/pdamp/RunReport.h"
#include "containers/Capacity.h"
#include "core/Harmonic.h"
#include "results/PointJson.h"
#include "results/XdmfWriter.h"
#include "scenarios/StateFile.h"

#include <algorithm>
#include <optional>

namespace pdamp {

namespace {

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

class PointReport : public RunReport {
public:
  explicit PointReport(const RunContext& run) : run_(run), s_(run.study.cases[0].scenario) {}

  void annotate(ResultsHeader&) override {} // the capacity goes to the summary, measured against the bed

  void begin(ResultsWriter& writer, int) override {
    writer_ = &writer;
    model_ = run_.runner.model(0);
    bed_ = run_.runner.bed(0, 0);
    const ModelSetup& model = *model_;
    const PreparedBed& bed = *bed_;
    std::FILE* say = run_.say;
    if (!run_.options.exportState.empty()) writeStateFile(run_.options.exportState, bed.state);

    const ExcitationSpec& e = s_.excitation;
    std::fprintf(say, "pdamp run: %s (%s)\n", s_.name.c_str(), run_.options.scenario.c_str());
    std::fprintf(say, "  bed: %zu spheres, m_bed = %.4g kg\n", bed.state.size(), model.bedMass);
    for (const auto& d : bed.description) std::fprintf(say, "  %s\n", d.c_str());
    for (const auto& c : model.choices) std::fprintf(say, "  %s\n", c.c_str());
    const Vec3 down = downDirection(model.settings.gravity);
    const int nMax = bed.capacity > 0 ? bed.capacity : capacity(*model.container, model.maxRadius, down);
    fill_ = clearanceEstimate(*model.container, static_cast<int>(bed.state.size()), nMax,
                              model.toContainer(s_.excitation.direction));
    std::fprintf(say,
                 "  capacity: N_max = %d (ordered layers), fill ratio N/N_max = %.4g, kappa = %.4g (Eq. 21), "
                 "clearance kappa L = %.4g mm along the excitation (L = %.4g mm)\n",
                 fill_.nMax, fill_.fillRatio, fill_.kappa, 1e3 * fill_.clearance, 1e3 * fill_.length);
    std::fprintf(say,
                 "  excitation: f = %.4g Hz, Gamma = %.4g, X = %.4g mm, V = %.4g m/s along [%.3g, %.3g, "
                 "%.3g]; %d periods, first %d discarded\n",
                 e.frequencyHz, e.gamma, 1e3 * e.amplitude,
                 speedAmplitude(e.amplitude, angularFrequency(e.frequencyHz)), e.direction.x(),
                 e.direction.y(), e.direction.z(), s_.simulation.periods, s_.simulation.discardPeriods);
    std::fflush(say);

    // Snapshots go to the file in batches while the point runs, so a long run never holds them all.
    recorder_.emplace(
        s_.output,
        [&writer](std::span<const ParticleSnapshot> batch) {
          writer.writeSnapshots(writer.pointCount(), batch);
        },
        model.orientation);
    if (recorder_->recordsSnapshots()) writer.writeContainerSurface(toSurface(containerSurfaceMesh(model)));
  }

  PointRecorder* recorder() override {
    return recorder_->recordsSeries() || recorder_->recordsSnapshots() ? &*recorder_ : nullptr;
  }

  void pointDone(const PointRecord& record, const PointResult* result, std::size_t index) override {
    const PointResult& r = *result; // a single point never runs under MPI
    std::FILE* say = run_.say;
    // A single point has the machine to itself: `auto` threads are every core (or --threads).
    const int asked = pointThreads(s_, run_.runner.cores(), 1);
    std::fprintf(say, "  time step: %s\n", r.timeStep.reason.c_str());
    std::fprintf(say, "  step loop: %s\n", describeThreads(s_, asked, r.threads).c_str());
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
        r.balance.containerWork, r.balance.deltaEnergy, r.balance.dissipated(),
        100.0 * r.ledgerResidualRatio);
    std::fprintf(
        say,
        "  %ld steps in %.3g s (%.3g us per step; the step loop alone %.3g s, %.3g us per step), %ld "
        "contact evaluations, %ld broadphase rebuilds",
        r.steps, r.wallSeconds, 1e6 * r.wallSeconds / static_cast<double>(r.steps), r.stepSeconds,
        1e6 * r.stepSeconds / static_cast<double>(r.steps), r.contactEvaluations, r.broadphaseRebuilds);
    std::fprintf(say, "\n");
    const double evaluations = static_cast<double>(std::max(1L, r.contactEvaluations));
    std::fprintf(
        say,
        "  caps: normal %ld evaluations (%.3g %%), friction %ld (%.3g %%); exact-law dissipation minus "
        "this run's: %.4g J per cycle (normal %.4g J, friction %.4g J; %.3g %% of E_diss, a same-state "
        "estimate)%s\n",
        r.dampingCaps, 100.0 * static_cast<double>(r.dampingCaps) / evaluations, r.frictionCaps,
        100.0 * static_cast<double>(r.frictionCaps) / evaluations,
        r.normalCapDeficitPerCycle + r.frictionCapDeficitPerCycle, r.normalCapDeficitPerCycle,
        r.frictionCapDeficitPerCycle, 100.0 * r.capDeficitRatio,
        r.capDeficitRatio > kCapDeficitFlag
            ? "\n  FLAG: the caps withheld more than 1 % of E_diss: the contact laws here are not the "
              "paper's; a smaller simulation.dt brings them closer (simulation.exact_laws: true stops "
              "such a point)"
            : "");

    if (run_.options.json) {
      JsonLine j = pointJson(record);
      j.number("speed_amplitude_m_s", r.speedAmplitude)
          .number("step_s", r.stepSeconds)
          .number("p_diss_W", r.metrics.pDiss)
          .number("p_max_W", r.metrics.pMax)
          .number("e_diss_rad_J", r.metrics.eDissPerRad)
          .integer("measured_periods", r.measuredPeriods)
          .integer("damping_caps", r.dampingCaps);
      containerJson(j, fill_, model_->walls.isMesh());
      std::printf("%s\n", j.str().c_str());
    }
    if (recorder_->recordsSeries()) writer_->writeSeries(index, recorder_->series());
  }

  void end(const std::vector<PointRecord>&, bool) override {
    const std::string& out = run_.out;
    std::FILE* say = run_.say;
    std::fprintf(say, "results written to %s (pdamp show %s)\n", out.c_str(), out.c_str());
    if (recorder_->recordsSeries())
      std::fprintf(say, "  time series: %zu samples, every %d steps of the measured window\n",
                   recorder_->series().t.size(), s_.output.seriesStride);
    if (recorder_->recordsSnapshots()) {
      const std::string xdmf = xdmfPathFor(out);
      writeXdmf(out, xdmf);
      std::fprintf(say, "  %zu particle snapshots; for ParaView: %s; pictures: pdamp snapshot %s\n",
                   recorder_->snapshotCount(), xdmf.c_str(), out.c_str());
    }
  }

private:
  const RunContext& run_;
  const Scenario& s_;
  ResultsWriter* writer_ = nullptr;
  std::shared_ptr<const ModelSetup> model_;
  std::shared_ptr<const PreparedBed> bed_;
  ClearanceEstimate fill_;
  std::optional<PointRecorder> recorder_;
};

} // namespace

std::unique_ptr<RunReport> makePointReport(const RunContext& run) {
  return std::make_unique<PointReport>(run);
}

} // namespace pdamp
