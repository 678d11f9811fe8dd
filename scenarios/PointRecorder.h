#pragma once
// What one excitation point records for the results file besides its metrics (scenario key `output`): the
// time series of the measured window, sampled every few steps, and particle snapshots at the container's
// x = 0 crossings or N times per period. simulatePoint calls it at the window's start, after each measured
// step and at the end. Without a recorder a point runs its steps between mode snapshots as one fused
// DemSystem::run; with one it takes single steps, since the recorder reads the particles after each.
#include "results/ResultsFile.h"
#include "scenarios/Scenario.h"

#include <functional>
#include <span>

namespace pdamp {

class DemSystem;

class PointRecorder {
public:
  // Receives the snapshots in batches of at most kBatchBytes (and the rest at end()), so a long run never
  // holds them all in memory, and the results file is synced once per batch rather than per snapshot.
  using SnapshotSink = std::function<void(std::span<const ParticleSnapshot>)>;
  static constexpr std::size_t kBatchBytes = std::size_t(16) << 20;

  // Without a sink the snapshots are kept and returned by snapshots(). `toLab` turns the simulation's axes
  // into the lab's (identity unless the simulation runs in a rotated container's axes); snapshots are stored
  // in the lab's axes.
  explicit PointRecorder(const OutputSpec& spec, SnapshotSink sink = {},
                         const Mat3& toLab = Mat3::Identity());

  bool recordsSeries() const { return spec_.series; }
  bool recordsSnapshots() const { return spec_.snapshots != SnapshotTiming::None; }

  // At the start of the measured window (before its first step), which lasts `steps` steps of
  // `stepsPerPeriod` each. Takes the series' first sample. Throws InputError when more snapshots per period
  // are asked for than the period has steps.
  void begin(const DemSystem& sys, long stepsPerPeriod, long steps);
  // After measured step number `done` (1, 2, ..., steps).
  void afterStep(const DemSystem& sys, long done);
  // After the window's last step: hands the snapshots still held to the sink.
  void end();

  const PointSeries& series() const { return series_; }
  // The snapshots held: all of them without a sink, none after end() with one.
  const std::vector<ParticleSnapshot>& snapshots() const { return kept_; }
  std::size_t snapshotCount() const { return taken_; }

private:
  void sample(const DemSystem& sys);
  void snapshot(const DemSystem& sys);

  OutputSpec spec_;
  SnapshotSink sink_;
  Mat3 toLab_;
  PointSeries series_;
  std::vector<ParticleSnapshot> kept_;
  std::size_t keptBytes_ = 0;
  std::size_t taken_ = 0;
  long stepsPerPeriod_ = 0;
  long long perPeriod_ = 0;    // snapshots per period (2 for the crossings)
  long long nextSnapshot_ = 1; // in units of stepsPerPeriod / perPeriod steps after the window starts
  double work0_ = 0, normal0_ = 0, friction0_ = 0; // ledger totals at the window start
  double spring0_ = 0;                             // the springs' stored energy there
  bool springs_ = false; // a spring friction law: the series then reads the springs' energy
};

} // namespace pdamp
