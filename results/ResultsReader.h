#pragma once
// Reads the HDF5 results file (docs/results-file.md); /points is read through results/PointFields.h.
#include "results/ResultsFile.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pdamp {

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
