#include "results/ResultsReader.h"

#include "core/Errors.h"
#include "results/FileLayout.h"
#include "results/Hdf5.h"
#include "results/PointsTable.h"

#include <filesystem>
#include <optional>

namespace pdamp {

using namespace hdf5;

struct ResultsReader::Impl {
  std::string path;
  Hid file;
  ResultsInfo info;
  std::vector<PointRecord> points;

  // The group of one point under /series or /snapshots, if present.
  std::optional<Hid> pointGroup(const char* top, std::size_t index) const {
    if (index >= points.size() || !linkExists(file.get(), top)) return std::nullopt;
    const Hid all = openGroup(file.get(), top, path);
    const std::string name = indexName(index);
    if (!linkExists(all.get(), name)) return std::nullopt;
    return openGroup(all.get(), name, path);
  }
  // The whole snapshots of a point: those with the attribute `particles`, written last.
  std::size_t snapshotCount(std::size_t index) const {
    const auto g = pointGroup("snapshots", index);
    if (!g) return 0;
    std::size_t k = 0;
    for (;; ++k) {
      const std::string name = indexName(k);
      if (!linkExists(g->get(), name)) break;
      const Hid s = openGroup(g->get(), name, path);
      if (!getIntAttr(s.get(), "particles", path)) break;
    }
    return k;
  }

  // Snapshot k of point `index`; throws InputError if it is absent or not whole.
  Hid snapshotGroup(std::size_t index, std::size_t k) const {
    if (k >= snapshotCount(index))
      throw InputError(path, 0, "",
                       "point " + std::to_string(index) + " has no snapshot " + std::to_string(k));
    const auto point = pointGroup("snapshots", index);
    return openGroup(point->get(), indexName(k), path);
  }
};

ResultsReader::ResultsReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  silenceHdf5();
  Impl& r = *impl_;
  r.path = path;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, "", "no such results file");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, 0, "", "not a regular file");
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw InputError(path, 0, "", "not an HDF5 file, so not a pdamp results file");
  }
  const Hid fapl = fileAccess(false, path);
  r.file = own(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose, path,
               "cannot open the results file (damaged? a run killed while it was writing)");
  const hid_t root = r.file.get();
  ResultsInfo& info = r.info;
  info.format = getStringAttr(root, "format", path).value_or("");
  if (info.format != kResultsFormatName)
    throw InputError(path, 0, "",
                     std::string("an HDF5 file but not a pdamp results file (no root attribute "
                                 "format = \"") +
                         kResultsFormatName + "\")");
  const auto version = getIntAttr(root, "format_version", path);
  if (!version || *version < 1)
    throw InputError(path, 0, "", "damaged results file: no valid root attribute format_version");
  if (*version > kResultsFormatVersion)
    throw InputError(path, 0, "",
                     "results format version " + std::to_string(*version) +
                         " is newer than this pdamp reads (" + std::to_string(kResultsFormatVersion) +
                         "); use a newer pdamp");
  info.formatVersion = static_cast<int>(*version);
  info.programVersion = getStringAttr(root, "program_version", path).value_or("");
  info.scenarioName = getStringAttr(root, "scenario_name", path).value_or("");
  info.scenarioFile = getStringAttr(root, "scenario_file", path).value_or("");
  info.scenarioText = getStringAttr(root, "scenario_text", path).value_or("");
  info.gravity = getVec3Attr(root, "gravity_m_s2", path);
  info.createdUtc = getStringAttr(root, "created_utc", path).value_or("");
  info.finishedUtc = getStringAttr(root, "finished_utc", path).value_or("");
  info.status = getStringAttr(root, "status", path).value_or("");
  // Finished means both marks of finish(): anything else is reported as incomplete.
  info.complete = getIntAttr(root, "complete", path).value_or(0) == 1 && info.status == "complete";
  info.itemCount = static_cast<std::uint64_t>(getIntAttr(root, "item_count", path).value_or(0));
  info.nMax = getIntAttr(root, "n_max", path).value_or(-1);
  info.kappa = getDoubleAttr(root, "kappa", path).value_or(0.0);
  info.clearance = getDoubleAttr(root, "clearance_m", path).value_or(0.0);
  info.length = getDoubleAttr(root, "length_m", path).value_or(0.0);

  if (!linkExists(root, "points")) throw InputError(path, 0, "", "damaged results file: no group /points");
  const Hid g = openGroup(root, "points", path);
  const auto count = getIntAttr(g.get(), "count", path);
  if (!count || *count < 0) throw InputError(path, 0, "", "damaged results file: no attribute /points@count");
  r.points = readPointsTable(g.get(), static_cast<hsize_t>(*count), path);
}

ResultsReader::~ResultsReader() = default;

const ResultsInfo& ResultsReader::info() const {
  return impl_->info;
}

const std::vector<PointRecord>& ResultsReader::points() const {
  return impl_->points;
}

const std::string& ResultsReader::path() const {
  return impl_->path;
}

bool ResultsReader::hasSeries(std::size_t index) const {
  const auto g = impl_->pointGroup("series", index);
  return g && getIntAttr(g->get(), "samples", impl_->path).has_value();
}

PointSeries ResultsReader::series(std::size_t index) const {
  const Impl& r = *impl_;
  const std::string where = "/series/" + indexName(index);
  const auto g = r.pointGroup("series", index);
  if (!g || !getIntAttr(g->get(), "samples", r.path))
    throw InputError(r.path, 0, "", "point " + std::to_string(index) + " has no time series");
  PointSeries s;
  for (const auto& c : kSeriesColumns) {
    auto v = readArray(g->get(), c.name, 1, r.path, where);
    if (v) s.*c.member = std::move(*v);
  }
  for (const auto& c : kSeriesColumns)
    if (!(s.*c.member).empty() && (s.*c.member).size() != s.t.size())
      throw InputError(r.path, 0, "",
                       "damaged results file: " + where + "/" + c.name + " and t_s differ in length");
  return s;
}

std::size_t ResultsReader::snapshotCount(std::size_t index) const {
  return impl_->snapshotCount(index);
}

ParticleSnapshot ResultsReader::snapshot(std::size_t index, std::size_t k) const {
  const Impl& r = *impl_;
  const Hid g = r.snapshotGroup(index, k);
  const std::string where = "/snapshots/" + indexName(index) + "/" + indexName(k);
  ParticleSnapshot s;
  s.time = getDoubleAttr(g.get(), "time_s", r.path).value_or(0.0);
  for (const auto& c : kSnapshotVectors) {
    auto v = readArray(g.get(), c.name, 3, r.path, where);
    if (v) s.*c.member = unflatten(*v);
  }
  auto radius = readArray(g.get(), "radius_m", 1, r.path, where);
  if (radius) s.radius = std::move(*radius);
  if (s.radius.size() != s.position.size())
    throw InputError(r.path, 0, "",
                     "damaged results file: " + where + " radius_m and position_m differ in length");
  for (const auto& c : kSnapshotScalars) {
    auto v = readArray(g.get(), c.name, 1, r.path, where);
    if (!v) continue;
    if (v->size() != s.position.size())
      throw InputError(r.path, 0, "",
                       "damaged results file: " + where + " " + c.name + " and position_m differ in length");
    s.*c.member = std::move(*v);
  }
  return s;
}

SnapshotInfo ResultsReader::snapshotInfo(std::size_t index, std::size_t k) const {
  const Impl& r = *impl_;
  const Hid g = r.snapshotGroup(index, k);
  SnapshotInfo info;
  info.time = getDoubleAttr(g.get(), "time_s", r.path).value_or(0.0);
  info.particles = static_cast<std::size_t>(getIntAttr(g.get(), "particles", r.path).value_or(0));
  info.velocity = linkExists(g.get(), "velocity_m_s");
  info.relativeVelocity = linkExists(g.get(), "relative_velocity_m_s");
  info.speedRatio = linkExists(g.get(), "speed_ratio");
  info.relativeSpeedRatio = linkExists(g.get(), "relative_speed_ratio");
  return info;
}

bool ResultsReader::hasContainerSurface() const {
  const Impl& r = *impl_;
  if (!linkExists(r.file.get(), "container_surface")) return false;
  const Hid g = openGroup(r.file.get(), "container_surface", r.path);
  return getIntAttr(g.get(), "triangle_count", r.path).has_value();
}

ContainerSurface ResultsReader::containerSurface() const {
  const Impl& r = *impl_;
  if (!hasContainerSurface()) throw InputError(r.path, 0, "", "the file has no container surface");
  const Hid g = openGroup(r.file.get(), "container_surface", r.path);
  const std::string where = "/container_surface";
  ContainerSurface s;
  const auto vertices = readArray(g.get(), "vertices_m", 3, r.path, where);
  if (!vertices) throw InputError(r.path, 0, "", "damaged results file: " + where + "/vertices_m is missing");
  s.vertices = unflatten(*vertices);
  const std::vector<int> flat = readIntArray(g.get(), "triangles", 3, r.path, where);
  const int n = static_cast<int>(s.vertices.size());
  s.triangles.resize(flat.size() / 3);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    for (std::size_t c = 0; c < 3; ++c) {
      const int v = flat[3 * t + c];
      if (v < 0 || v >= n)
        throw InputError(r.path, 0, "",
                         "damaged results file: " + where + "/triangles has an index outside the vertices");
      s.triangles[t][c] = v;
    }
  }
  return s;
}

} // namespace pdamp
