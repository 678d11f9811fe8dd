// The report of a study: its plan (cases, model choices, threads) before it runs, a progress line and a JSON
// line per finished point, and after it how each bed was made and the realisation statistics.
#include "analysis/RealisationStats.h"
#include "apps/pdamp/Progress.h"
#include "apps/pdamp/RunReport.h"
#include "containers/Capacity.h"
#include "results/PointJson.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace pdamp {

namespace {

// The container of a case against its bed, for each point's JSON (paper Eq. 21).
struct CaseContainer {
  ClearanceEstimate fill;
  bool meshWalls = false;
};

// One JSON line per finished point: the point's fields, its place in the study, and the case's swept values
// under "case".
std::string studyPointJson(const PointRecord& p, const PointResult* r, const CaseContainer& c) {
  JsonLine j = pointJson(p);
  containerJson(j, c.fill, c.meshWalls);
  studyPlaceJson(j, p);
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

class StudyReport : public RunReport {
public:
  explicit StudyReport(const RunContext& run) : run_(run) {}

  // Each case's capacity and clearance; the first case's also go to the file for the maps' X_opt line
  // (paper Eqs. 18, 21).
  void annotate(ResultsHeader& header) override {
    const Study& study = run_.study;
    for (std::size_t c = 0; c < study.cases.size(); ++c) {
      const Scenario& cs = study.cases[c].scenario;
      const auto model = run_.runner.model(static_cast<int>(c));
      const Vec3 down = downDirection(model->settings.gravity);
      containers_.push_back({clearanceEstimate(*model->container, bedSize(cs), model->maxRadius, down,
                                               model->toContainer(cs.excitation.direction)),
                             model->walls.isMesh()});
    }
    header.nMax = containers_[0].fill.nMax;
    header.kappa = containers_[0].fill.kappa;
    header.clearance = containers_[0].fill.clearance;
    header.length = containers_[0].fill.length;
  }

  void begin(ResultsWriter&, int already) override {
    const Study& study = run_.study;
    const Scenario& s0 = study.cases[0].scenario;
    StudyRunner& runner = run_.runner;
    std::FILE* say = run_.say;
    std::fprintf(say, "pdamp run: %s (%s): %zu case(s) x %d realisation(s) x %zu point(s) = %zu points\n",
                 study.name.c_str(), run_.options.scenario.c_str(), study.cases.size(), study.realisations,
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
      std::fprintf(say,
                   "  note: output.series and output.snapshots are recorded for single-point runs only\n");
    {
      // As StudyRunner resolves it: the points running at once share the cores.
      const int concurrent =
          std::max(1, std::min(runner.threads(), static_cast<int>(study.items.size()) - already));
      const int asked = run_.mpi ? pointThreads(s0, 1, 1) : pointThreads(s0, runner.cores(), concurrent);
      const int used = bedSize(s0) >= kParallelMinParticles ? asked : 1;
      std::fprintf(say, "  step loop of each point (case 0): %s\n", describeThreads(s0, asked, used).c_str());
    }
    std::fprintf(say, "  running on %s; results: %s\n",
                 run_.mpi
                     ? (std::to_string(run_.mpi->size() - 1) + " MPI worker rank(s), rank 0 writes").c_str()
                     : (std::to_string(runner.threads()) + " thread(s)").c_str(),
                 run_.out.c_str());
    std::fflush(say);
    progress_.emplace(static_cast<int>(study.items.size()), already, stderr);
  }

  void pointDone(const PointRecord& record, const PointResult* r, std::size_t) override {
    if (run_.options.json)
      std::printf("%s\n",
                  studyPointJson(record, r, containers_[static_cast<std::size_t>(record.caseIndex)]).c_str());
    std::fflush(stdout); // one line per finished point, as it finishes, also into a pipe or file
    char what[224];
    std::snprintf(what, sizeof what, "f = %.4g Hz, Gamma = %.4g: eta* = %.4f, %s%s", record.frequencyHz,
                  record.gamma, record.etaStar, record.motionMode.c_str(),
                  record.capDeficitRatio > kCapDeficitFlag ? ", FLAG: caps withheld > 1 % of E_diss" : "");
    progress_->pointDone(record.caseLabel.empty() ? std::string(what) : record.caseLabel + ", " + what);
  }

  void loopEnded() override {
    if (progress_) progress_->finish();
  }

  void end(const std::vector<PointRecord>& records, bool resumed) override {
    const Study& study = run_.study;
    std::FILE* say = run_.say;
    // How each bed was made (prepared once per case and realisation, reused by the cases that share it).
    for (std::size_t c = 0; c < study.cases.size(); ++c) {
      if (study.cases[c].sharesBedWith >= 0 || resumed) continue;
      for (const auto& line : run_.runner.bed(static_cast<int>(c), 0)->description)
        std::fprintf(say, "  %s%s\n",
                     study.cases.size() > 1 ? ("case " + std::to_string(c) + " ").c_str() : "", line.c_str());
    }
    reportRealisations(study, records, run_.options.json, say);
    std::fprintf(say, "results written to %s (%zu points; pdamp show %s, pdamp plot %s)\n", run_.out.c_str(),
                 records.size(), run_.out.c_str(), run_.out.c_str());
  }

private:
  const RunContext& run_;
  std::vector<CaseContainer> containers_;
  std::optional<Progress> progress_;
};

} // namespace

std::unique_ptr<RunReport> makeStudyReport(const RunContext& run) {
  return std::make_unique<StudyReport>(run);
}

} // namespace pdamp
