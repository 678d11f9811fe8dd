#pragma once
// The HDF5 results file of one run or study (docs/results-file.md): root attributes that record the scenario
// and whether the run finished, one row per finished excitation point in extendible per-field datasets, and
// optional per-point time series and particle snapshots. The writer flushes after every point, so a killed
// run leaves its finished points readable and the file marked incomplete (`complete = 0`).
// HDF5 stays inside ResultsFile.cpp; nothing here needs its headers.
#include "core/Vec3.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pdamp {

inline constexpr const char* kResultsFormatName = "pdamp-results";
inline constexpr int kResultsFormatVersion = 1;

// One finished excitation point, as stored (one row of /points). Per-cycle quantities are over the measured
// window; forces and motion are along `direction`.
struct PointRecord {
  // Inputs.
  double frequencyHz = 0;         // f [Hz]
  double gamma = 0;               // Gamma = X Omega^2 / g0
  double amplitude = 0;           // X [m]
  Vec3 direction = Vec3(1, 0, 0); // unit excitation direction, lab frame
  std::string caseParameters;     // the case's swept values, JSON-ish ("" when the study sweeps nothing)
  std::uint64_t seed = 0;
  // Results.
  double etaStar = 0;               // reduced loss factor eta*
  double lossFactor = 0;            // eta
  double mEffRatio = 0;             // Re(M_eff) / m_bed
  double eDissPerCycle = 0;         // complex power [J per cycle]
  double eDissLedgerPerCycle = 0;   // energy ledger [J per cycle]
  double normalPerCycle = 0;        // normal-damping share of the ledger [J per cycle]
  double frictionPerCycle = 0;      // friction share of the ledger [J per cycle]
  double containerWorkPerCycle = 0; // [J per cycle]
  double ledgerResidualRatio = 0;   // |residual| / dissipated
  std::string motionMode;           // motion-mode name ("" when not classified)
  std::string motionModeMetrics;    // the classifier's numbers as a JSON object ("" when none)
  double dt = 0;                    // time step [s]
  std::int64_t steps = 0;
  double wallSeconds = 0; // wall-clock time of the point [s]
  // Place in the study (datasets added after the first files; a reader of an older file gets item_id = row,
  // one case, realisation 0, point_index = row).
  std::int64_t itemId = -1;    // fixed index of the item in the study (case, realisation, point order)
  std::int64_t caseIndex = 0;  // case of the study's sweep
  std::int64_t pointIndex = 0; // excitation point of the case
  std::int64_t realisation = 0;
  std::string caseLabel;   // the swept values in words ("" when nothing is swept)
  double etaStarDrift = 0; // trend of the per-period eta* over the window, relative (stationarity check)
};

// Time series of one point, sampled at times t. Every column other than t is optional: leave it empty to omit
// it, or give it t.size() values. Container quantities are components along the point's direction.
struct PointSeries {
  std::vector<double> t;                     // [s]
  std::vector<double> containerForce;        // force of the container on the bed [N]
  std::vector<double> containerVelocity;     // [m/s]
  std::vector<double> containerAcceleration; // [m/s^2]
  std::vector<double> containerWork;         // cumulative work of the walls on the bed [J]
  std::vector<double> normalDissipation;     // cumulative [J]
  std::vector<double> frictionDissipation;   // cumulative [J]
  std::vector<double> kineticEnergy;         // [J]
};

// The particles of one point at one time. Positions and velocities in the lab frame; relativeVelocity is the
// velocity relative to the container's motion. Every per-particle array has the same length (all but position
// and radius may be left empty to omit them).
struct ParticleSnapshot {
  double time = 0;                    // [s]
  std::vector<Vec3> position;         // [m]
  std::vector<double> radius;         // [m]
  std::vector<Vec3> velocity;         // [m/s]
  std::vector<Vec3> relativeVelocity; // [m/s]
  // |velocity| / V and |relativeVelocity| / V, V = X Omega: stored because ParaView cannot derive them from
  // the vectors it reads (the XDMF readers' functions differ, and the newer one has none).
  std::vector<double> speedRatio, relativeSpeedRatio;
};

// The container's inner surface as a triangle mesh in the container frame (origin at its centre): where the
// pictures and ParaView draw the walls. At time t the container frame sits at direction * X sin(Omega t) in
// the lab frame (docs/results-file.md).
struct ContainerSurface {
  std::vector<Vec3> vertices;                // [m]
  std::vector<std::array<int, 3>> triangles; // vertex indices; normals point into the cavity
};

// What a snapshot holds, without its arrays.
struct SnapshotInfo {
  double time = 0; // [s]
  std::size_t particles = 0;
  // Whether the optional arrays are present.
  bool velocity = false, relativeVelocity = false, speedRatio = false, relativeSpeedRatio = false;
};

// What the writer records at creation, besides the format and the creation time.
struct ResultsHeader {
  std::string programVersion; // e.g. "0.1.0"
  std::string scenarioName;
  std::string scenarioFile;         // as given on the command line ("" when built programmatically)
  std::string scenarioText;         // the YAML after --set overrides
  Vec3 gravity = Vec3(0, 0, -9.81); // [m/s^2], lab frame: "up" in the pictures
  std::uint64_t itemCount = 0;      // items of the whole study (0: not recorded)
  // The first case's container against its bed (paper Eq. 21); nMax < 0: not recorded.
  std::int64_t nMax = -1;
  double kappa = 0, clearance = 0, length = 0; // [1], [m], [m] along the excitation
};

// Writes a results file at its final path: created (replacing any old file) with complete = 0 and status
// "running"; each append is flushed to disk before it returns; finish() alone sets complete = 1. Not
// thread-safe: one writer, called from one thread at a time. Errors writing throw InputError naming the file.
class ResultsWriter {
public:
  ResultsWriter(const std::string& path, const ResultsHeader& header);
  // Reopens an existing results file of the same study to add the points it lacks (a run resumed after a
  // kill or Ctrl-C): status back to "running", complete = 0 until finish(). The file must have been written
  // for the same scenario text and item count (resumable() says whether it was).
  struct Resume {};
  ResultsWriter(const std::string& path, const ResultsHeader& header, Resume);
  // True if `path` is a readable results file of exactly this scenario text and item count.
  static bool resumable(const std::string& path, const ResultsHeader& header);
  // Closes the file. If neither finish() nor fail() was called (an exception unwinding past the writer), the
  // status becomes "failed: closed before the run finished" and complete stays 0.
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  // Appends one row to /points and flushes; returns its index (0, 1, ...).
  std::size_t appendPoint(const PointRecord& point);
  // Time series of point `index` (an appended point, or index == pointCount() for the point about to be
  // appended), written once per point; flushed.
  void writeSeries(std::size_t index, const PointSeries& series);
  // Adds a snapshot to point `index` (same rule as writeSeries); snapshots are numbered in order; flushed.
  void writeSnapshot(std::size_t index, const ParticleSnapshot& snapshot);
  // Adds several, flushed once (each flush syncs the disk: milliseconds).
  void writeSnapshots(std::size_t index, std::span<const ParticleSnapshot> snapshots);
  // The container surface (once per file); flushed. Throws std::invalid_argument for an index outside the
  // vertices.
  void writeContainerSurface(const ContainerSurface& surface);
  // Marks the run finished: complete = 1, status "complete"; closes the file.
  void finish();
  // Marks the run failed: complete = 0, status "failed: <message>"; closes the file.
  void fail(const std::string& message);

  std::size_t pointCount() const;
  const std::string& path() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Root attributes of a results file.
struct ResultsInfo {
  std::string format; // kResultsFormatName
  int formatVersion = 0;
  std::string programVersion, scenarioName, scenarioFile, scenarioText;
  std::string createdUtc;      // ISO 8601, e.g. "2025-01-31T12:00:00Z"
  std::string finishedUtc;     // "" until finish() or fail()
  bool complete = false;       // true only if the writer called finish()
  std::string status;          // "running", "complete" or "failed: <message>"
  std::optional<Vec3> gravity; // [m/s^2]; absent in files written before it was recorded
  std::uint64_t itemCount = 0; // items of the whole study; 0 if not recorded
  std::int64_t nMax = -1;      // container capacity and clearance of the first case; -1 if not recorded
  double kappa = 0, clearance = 0, length = 0;
};

// Reads a results file, also one a running or killed run is still writing (it never takes the HDF5 file lock,
// and it reads only the points the writer had counted at its last flush). A missing, non-HDF5 or non-pdamp
// file, or one of a newer format version, throws InputError naming the file.
class ResultsReader {
public:
  explicit ResultsReader(const std::string& path);
  ~ResultsReader();
  ResultsReader(const ResultsReader&) = delete;
  ResultsReader& operator=(const ResultsReader&) = delete;

  const ResultsInfo& info() const;
  bool complete() const { return info().complete; }
  const std::vector<PointRecord>& points() const;

  bool hasSeries(std::size_t index) const;
  PointSeries series(std::size_t index) const; // throws InputError if the point has none
  std::size_t snapshotCount(std::size_t index) const;
  ParticleSnapshot snapshot(std::size_t index, std::size_t k) const; // throws InputError if absent
  SnapshotInfo snapshotInfo(std::size_t index, std::size_t k) const; // throws InputError if absent

  bool hasContainerSurface() const;
  ContainerSurface containerSurface() const; // throws InputError if the file has none

  const std::string& path() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace pdamp
