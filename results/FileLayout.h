#pragma once
// Names the results file gives the groups and arrays of a point's series and snapshots, shared by the writer
// and the reader (docs/results-file.md). The columns of /points are in results/PointFields.h.
#include "core/Vec3.h"
#include "results/ResultsFile.h"

#include <array>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace pdamp {

// A point's group under /series or /snapshots, and a snapshot's group under its point: "0000", "0001", ...
inline std::string indexName(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04zu", i);
  return buf;
}

// Vectors as the flat (n, 3) arrays the file stores, and back.
inline std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> f;
  f.reserve(3 * v.size());
  for (const Vec3& p : v) f.insert(f.end(), {p.x(), p.y(), p.z()});
  return f;
}

inline std::vector<Vec3> unflatten(const std::vector<double>& f) {
  std::vector<Vec3> v(f.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
  return v;
}

// The columns of a point's time series, /series/<point>/<name>.
struct SeriesColumn {
  const char* name;
  std::vector<double> PointSeries::*member;
  const char* units;
};
inline constexpr std::array<SeriesColumn, 8> kSeriesColumns{{
    {"t_s", &PointSeries::t, "s"},
    {"container_force_N", &PointSeries::containerForce, "N"},
    {"container_velocity_m_s", &PointSeries::containerVelocity, "m/s"},
    {"container_acceleration_m_s2", &PointSeries::containerAcceleration, "m/s^2"},
    {"container_work_J", &PointSeries::containerWork, "J"},
    {"dissipation_normal_J", &PointSeries::normalDissipation, "J"},
    {"dissipation_friction_J", &PointSeries::frictionDissipation, "J"},
    {"kinetic_energy_J", &PointSeries::kineticEnergy, "J"},
}};

// The per-particle arrays of a snapshot, /snapshots/<point>/<snapshot>/<name>: vectors (n, 3), and the
// optional scalars (n) (radius_m, always present, is handled on its own).
template <class T> struct SnapshotArray {
  const char* name;
  std::vector<T> ParticleSnapshot::*member;
};
inline constexpr std::array<SnapshotArray<Vec3>, 3> kSnapshotVectors{{
    {"position_m", &ParticleSnapshot::position},
    {"velocity_m_s", &ParticleSnapshot::velocity},
    {"relative_velocity_m_s", &ParticleSnapshot::relativeVelocity},
}};
inline constexpr std::array<SnapshotArray<double>, 2> kSnapshotScalars{{
    {"speed_ratio", &ParticleSnapshot::speedRatio},
    {"relative_speed_ratio", &ParticleSnapshot::relativeSpeedRatio},
}};

} // namespace pdamp
