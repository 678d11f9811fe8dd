#pragma once
// The /points group of a results file: one extendible dataset per column of results/PointFields.h, one row
// per finished point, and the attribute `count` of the rows a reader may trust. Used by ResultsWriter and
// ResultsReader only.
#include "results/Hdf5.h"
#include "results/PointFields.h"
#include "results/PointRecord.h"

#include <array>
#include <string>
#include <vector>

namespace pdamp {

// The open datasets of /points, for appending rows.
class PointsTableWriter {
public:
  // Creates every column's dataset in group `points` (empty, chunked, extendible), or opens them in a file
  // being resumed.
  static PointsTableWriter create(hid_t points, const std::string& path);
  static PointsTableWriter open(hid_t points, const std::string& path);

  // Writes row `row` of every column (the caller then sets `count`).
  void append(const PointRecord& p, hsize_t row);
  void close();

private:
  explicit PointsTableWriter(const std::string& path);

  std::string path_;
  std::array<hdf5::Hid, kPointFields.size()> datasets_;
  hdf5::Hid stringType_, rowTransfer_;
};

// Rows [0, rows) of the group `points`. A column the file lacks is an error, or its IfAbsent rule supplies
// it.
std::vector<PointRecord> readPointsTable(hid_t points, hsize_t rows, const std::string& path);

} // namespace pdamp
