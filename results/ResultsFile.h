#pragma once
// What the HDF5 results file of one run or study holds (docs/results-file.md), as plain data: root attributes
// that record the scenario and whether the run finished, one PointRecord per finished excitation point, and
// optional per-point time series and particle snapshots. ResultsWriter.h writes a file, ResultsReader.h reads
// one; HDF5 stays inside results/*.cpp, so nothing here needs its headers.
#include "core/Vec3.h"
#include "results/PointRecord.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pdamp {

inline constexpr const char* kResultsFormatName = "pdamp-results";
inline constexpr int kResultsFormatVersion = 1;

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

} // namespace pdamp
