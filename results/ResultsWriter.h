#pragma once
// Writes the HDF5 results file (docs/results-file.md); the layout of /points follows results/PointFields.h.
#include "results/ResultsFile.h"

#include <cstddef>
#include <memory>
#include <span>
#include <string>

namespace pdamp {

// Writes a results file: created with complete = 0 and status "running"; each append is flushed to disk
// before it returns; finish() alone sets complete = 1. Where a complete results file already exists at the
// path, the new one is written to replacementPath(path) beside it and renamed over it by finish(): a run
// that fails or is killed leaves the complete file as it was (and its own, incomplete, file beside it).
// Not thread-safe: one writer, called from one thread at a time. Errors writing throw InputError naming the
// file.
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
  // Throws InputError (saying to use --fresh or --out) if `path` holds finished points of another scenario
  // text or study size: a changed scenario never replaces finished results unasked.
  static void refuseOtherScenario(const std::string& path, const ResultsHeader& header);
  // Where the replacement of a complete file at `path` is written until it is complete.
  static std::string replacementPath(const std::string& path);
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
  const std::string& path() const; // the final path (the file being replaced, while a replacement runs)

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace pdamp
