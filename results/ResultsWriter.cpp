#include "results/ResultsWriter.h"

#include "core/Errors.h"
#include "results/FileLayout.h"
#include "results/Hdf5.h"
#include "results/PointsTable.h"
#include "results/ResultsReader.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h> // fsync

#include <cerrno>
#include <cstring>

#include <ctime>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

namespace pdamp {

using namespace hdf5;

namespace {

// The time now in UTC, ISO 8601.
std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

} // namespace

// One writer per results file, across processes: an exclusive flock on "NAME.h5.lock" beside it, taken
// before the file is touched and held until the writer is destroyed. The lock file is removed while still
// locked; a writer that locked a file someone else had just removed sees that its inode is no longer the
// one at the path and tries again, so two writers can never both hold "the" lock.
class WriterLock {
public:
  explicit WriterLock(const std::string& resultsPath) : path_(resultsPath + ".lock") {
    for (int attempt = 0; attempt < 100; ++attempt) {
      fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd_ < 0)
        throw InputError(resultsPath, 0, "",
                         "cannot create the lock file " + path_ + ": " + std::strerror(errno) +
                             " (is the results folder writable?)");
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        char pid[32] = {};
        const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
        ::close(fd_);
        fd_ = -1;
        throw InputError(
            resultsPath, 0, "",
            "another pdamp run" +
                (n > 0 ? " (process " + std::string(pid, static_cast<std::size_t>(n)) + ")" : std::string()) +
                " is writing this results file; wait for it to end, or give --out NEW.h5");
      }
      struct stat held {
      }, named{};
      if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
          held.st_dev == named.st_dev) {
        const std::string pid = std::to_string(::getpid());
        if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
          // The pid is only for the other run's message; the lock holds without it.
        }
        return;
      }
      ::close(fd_); // locked a lock file that was removed meanwhile: take the new one
      fd_ = -1;
    }
    throw InputError(resultsPath, 0, "", "cannot take the lock " + path_ + ": it keeps being replaced");
  }
  ~WriterLock() {
    if (fd_ < 0) return;
    ::unlink(path_.c_str());
    ::close(fd_);
  }
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

private:
  std::string path_;
  int fd_ = -1;
};

struct ResultsWriter::Impl {
  std::optional<WriterLock> lock; // first member set, last destroyed
  std::string path;               // the file being written
  std::string finalPath;          // where it ends: path itself, or the complete file it replaces at finish()
  Hid file, points;
  std::optional<PointsTableWriter> table;
  std::size_t count = 0;
  bool open = false;
  std::set<std::size_t> seriesWritten;
  std::map<std::size_t, std::size_t> snapshots; // point -> snapshots written
  bool surfaceWritten = false;

  void requireOpen() const {
    if (!open) throw std::logic_error("ResultsWriter: " + path + " is already closed");
  }
  void requirePoint(std::size_t index) const {
    if (index > count)
      throw std::invalid_argument("ResultsWriter: point " + std::to_string(index) + " does not exist (" +
                                  std::to_string(count) + " appended)");
  }

  // Everything written so far reaches the disk: HDF5's caches, then the operating system's.
  void flush() {
    check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush the results file");
    void* handle = nullptr;
    if (H5Fget_vfd_handle(file.get(), H5P_DEFAULT, &handle) >= 0 && handle)
      ::fsync(*static_cast<int*>(handle));
  }

  void close(const std::string& status, bool complete) {
    requireOpen();
    const hid_t root = file.get();
    setStringAttr(root, "finished_utc", utcNow(), path);
    setStringAttr(root, "status", status, path);
    setIntAttr(root, "complete", complete ? 1 : 0, path); // last: the flag readers trust
    flush();
    open = false;
    table->close();
    points.close();
    if (!file.close()) throwHdf5Error(path, "cannot close the results file");
  }
};

namespace {

// A complete results file is never truncated in place: its replacement is written beside it and renamed
// over it only when complete, so a run that fails early or late leaves the old file as it was.
bool holdsCompleteResults(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    return ResultsReader(path).complete();
  } catch (const InputError&) {
    return false;
  }
}

} // namespace

std::string ResultsWriter::replacementPath(const std::string& path) {
  return path + ".partial";
}

void ResultsWriter::refuseOtherScenario(const std::string& path, const ResultsHeader& header) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return;
  std::optional<ResultsReader> r;
  try {
    r.emplace(path);
  } catch (const InputError&) {
    return; // damaged or not ours: nothing finished to keep
  }
  const ResultsInfo& info = r->info();
  if (r->points().empty() || (info.scenarioText == header.scenarioText && info.itemCount == header.itemCount))
    return;
  const std::string what =
      info.scenarioText != header.scenarioText ? "a different scenario" : "a study of another size";
  throw InputError(path, 0, "",
                   "holds " + std::to_string(r->points().size()) + " finished point(s) of " + what + " ('" +
                       info.scenarioName + "'" + (info.complete ? ", complete" : ", incomplete") +
                       "); pdamp does not replace finished results: run with --fresh to replace the file, "
                       "or give --out NEW.h5 to write a new one");
}

ResultsWriter::ResultsWriter(const std::string& path, const ResultsHeader& header)
    : impl_(std::make_unique<Impl>()) {
  silenceHdf5();
  Impl& w = *impl_;
  try {
    const std::filesystem::path p(path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError(path, 0, "", std::string("cannot create the results directory: ") + e.what());
  }
  w.lock.emplace(path);
  w.finalPath = path;
  w.path = holdsCompleteResults(path) ? replacementPath(path) : path;
  // Default (earliest) file format: its superblock has no "open for writing" flag, so a file whose writer was
  // killed opens without h5clear.
  const Hid fapl = fileAccess(true, path);
  w.file = own(H5Fcreate(w.path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, w.path,
               "cannot create the results file");
  const hid_t root = w.file.get();
  setStringAttr(root, "format", kResultsFormatName, path);
  setIntAttr(root, "format_version", kResultsFormatVersion, path);
  setStringAttr(root, "program_version", header.programVersion, path);
  setStringAttr(root, "scenario_name", header.scenarioName, path);
  setStringAttr(root, "scenario_file", header.scenarioFile, path);
  setStringAttr(root, "scenario_text", header.scenarioText, path);
  setVec3Attr(root, "gravity_m_s2", header.gravity, path);
  setStringAttr(root, "created_utc", utcNow(), path);
  setStringAttr(root, "status", "running", path);
  setIntAttr(root, "complete", 0, path);
  setUInt64Attr(root, "item_count", header.itemCount, path);
  if (header.nMax >= 0) {
    setUInt64Attr(root, "n_max", static_cast<std::uint64_t>(header.nMax), path);
    setDoubleAttr(root, "kappa", header.kappa, path);
    setDoubleAttr(root, "clearance_m", header.clearance, path);
    setDoubleAttr(root, "length_m", header.length, path);
  }

  w.points = createGroup(root, "points", path);
  w.table = PointsTableWriter::create(w.points.get(), path);
  setUInt64Attr(w.points.get(), "count", 0, path);
  w.open = true;
  w.flush();
}

bool ResultsWriter::resumable(const std::string& path, const ResultsHeader& header) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    const ResultsReader r(path);
    return r.info().scenarioText == header.scenarioText && r.info().itemCount == header.itemCount &&
           r.info().formatVersion == kResultsFormatVersion;
  } catch (const InputError&) {
    return false; // damaged or not ours: start afresh
  }
}

ResultsWriter::ResultsWriter(const std::string& path, const ResultsHeader& header, Resume)
    : impl_(std::make_unique<Impl>()) {
  silenceHdf5();
  Impl& w = *impl_;
  w.lock.emplace(path);
  if (!resumable(path, header))
    throw InputError(path, 0, "", "cannot resume: not a results file of this scenario and study");
  w.path = path;
  w.finalPath = path;
  const Hid fapl = fileAccess(true, path);
  w.file = own(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose, path,
               "cannot reopen the results file to resume");
  const hid_t root = w.file.get();
  setStringAttr(root, "status", "running", path);
  setIntAttr(root, "complete", 0, path);
  w.points = openGroup(root, "points", path);
  w.table = PointsTableWriter::open(w.points.get(), path);
  w.count = static_cast<std::size_t>(getIntAttr(w.points.get(), "count", path).value_or(0));
  // Series and snapshots of a point that was running when the run stopped (index >= count) are dropped:
  // that point runs again.
  for (const char* kind : {"series", "snapshots"}) {
    if (!linkExists(root, kind)) continue;
    const Hid all = openGroup(root, kind, path);
    for (std::size_t i = w.count; i < w.count + 4096; ++i) {
      const std::string name = indexName(i);
      if (linkExists(all.get(), name.c_str())) H5Ldelete(all.get(), name.c_str(), H5P_DEFAULT);
    }
    for (std::size_t i = 0; i < w.count; ++i)
      if (std::string(kind) == "series" && linkExists(all.get(), indexName(i).c_str()))
        w.seriesWritten.insert(i);
  }
  w.surfaceWritten = linkExists(root, "container_surface");
  w.open = true;
  w.flush();
}

ResultsWriter::~ResultsWriter() {
  if (impl_ && impl_->open) {
    try {
      impl_->close("failed: closed before the run finished", false);
    } catch (...) {
      // The file stays marked incomplete (complete = 0); nothing more can be done in a destructor.
    }
  }
}

std::size_t ResultsWriter::appendPoint(const PointRecord& point) {
  Impl& w = *impl_;
  w.requireOpen();
  const hsize_t row = w.count;
  w.table->append(point, row);
  // The count goes last: a reader trusts only the rows it covers.
  setUInt64Attr(w.points.get(), "count", row + 1, w.path);
  w.flush();
  return w.count++;
}

void ResultsWriter::writeSeries(std::size_t index, const PointSeries& series) {
  Impl& w = *impl_;
  w.requireOpen();
  w.requirePoint(index);
  if (w.seriesWritten.count(index))
    throw std::invalid_argument("ResultsWriter: the series of point " + std::to_string(index) +
                                " was written");
  const std::size_t n = series.t.size();
  for (const auto& c : kSeriesColumns) {
    const std::size_t m = (series.*c.member).size();
    if (m != 0 && m != n)
      throw std::invalid_argument(std::string("ResultsWriter: series column ") + c.name + " has " +
                                  std::to_string(m) + " values, t has " + std::to_string(n));
  }
  const Hid all = openOrCreateGroup(w.file.get(), "series", w.path);
  const Hid g = createGroup(all.get(), indexName(index), w.path);
  for (const auto& c : kSeriesColumns) {
    const std::vector<double>& v = series.*c.member;
    if (c.member == &PointSeries::t || !v.empty())
      writeArray(g.get(), c.name, v.data(), n, 1, c.units, w.path);
  }
  setUInt64Attr(g.get(), "samples", n, w.path); // last: marks the series whole
  w.seriesWritten.insert(index);
  w.flush();
}

void ResultsWriter::writeSnapshot(std::size_t index, const ParticleSnapshot& snapshot) {
  writeSnapshots(index, std::span(&snapshot, 1));
}

void ResultsWriter::writeSnapshots(std::size_t index, std::span<const ParticleSnapshot> snapshots) {
  Impl& w = *impl_;
  w.requireOpen();
  w.requirePoint(index);
  // All checked before any is written, so a bad one leaves no partial batch.
  for (const ParticleSnapshot& snapshot : snapshots) {
    const std::size_t n = snapshot.position.size();
    auto lengthCheck = [&](const char* name, std::size_t m, bool optional) {
      if (m != n && !(optional && m == 0))
        throw std::invalid_argument(std::string("ResultsWriter: snapshot ") + name + " has " +
                                    std::to_string(m) + " entries, position has " + std::to_string(n));
    };
    lengthCheck("radius", snapshot.radius.size(), false);
    lengthCheck("velocity", snapshot.velocity.size(), true);
    lengthCheck("relativeVelocity", snapshot.relativeVelocity.size(), true);
    lengthCheck("speedRatio", snapshot.speedRatio.size(), true);
    lengthCheck("relativeSpeedRatio", snapshot.relativeSpeedRatio.size(), true);
  }
  if (snapshots.empty()) return;
  const Hid all = openOrCreateGroup(w.file.get(), "snapshots", w.path);
  const Hid point = openOrCreateGroup(all.get(), indexName(index), w.path);
  std::size_t& k = w.snapshots[index];
  for (const ParticleSnapshot& snapshot : snapshots) {
    const std::size_t n = snapshot.position.size();
    const Hid g = createGroup(point.get(), indexName(k), w.path);
    for (const auto& c : kSnapshotVectors) {
      const std::vector<Vec3>& v = snapshot.*c.member;
      if (c.member == &ParticleSnapshot::position || !v.empty()) {
        const std::vector<double> flat = flatten(v);
        writeArray(g.get(), c.name, flat.data(), n, 3, c.member == &ParticleSnapshot::position ? "m" : "m/s",
                   w.path);
      }
    }
    writeArray(g.get(), "radius_m", snapshot.radius.data(), n, 1, "m", w.path);
    for (const auto& c : kSnapshotScalars) {
      const std::vector<double>& v = snapshot.*c.member;
      if (!v.empty()) writeArray(g.get(), c.name, v.data(), n, 1, "1", w.path);
    }
    setDoubleAttr(g.get(), "time_s", snapshot.time, w.path);
    setUInt64Attr(g.get(), "particles", n, w.path); // last: marks the snapshot whole
    ++k;
  }
  w.flush();
}

void ResultsWriter::writeContainerSurface(const ContainerSurface& surface) {
  Impl& w = *impl_;
  w.requireOpen();
  if (w.surfaceWritten) throw std::invalid_argument("ResultsWriter: the container surface was written");
  const int n = static_cast<int>(surface.vertices.size());
  std::vector<int> flat;
  flat.reserve(3 * surface.triangles.size());
  for (const auto& t : surface.triangles) {
    for (int v : t) {
      if (v < 0 || v >= n)
        throw std::invalid_argument("ResultsWriter: container surface vertex index " + std::to_string(v) +
                                    " outside [0, " + std::to_string(n) + ")");
      flat.push_back(v);
    }
  }
  const Hid g = createGroup(w.file.get(), "container_surface", w.path);
  const std::vector<double> vertices = flatten(surface.vertices);
  writeArray(g.get(), "vertices_m", vertices.data(), surface.vertices.size(), 3, "m", w.path);
  writeIntArray(g.get(), "triangles", flat.data(), surface.triangles.size(), 3, w.path);
  setStringAttr(g.get(), "frame", "container", w.path);
  setUInt64Attr(g.get(), "triangle_count", surface.triangles.size(), w.path); // last: marks it whole
  w.surfaceWritten = true;
  w.flush();
}

void ResultsWriter::finish() {
  Impl& w = *impl_;
  w.close("complete", true);
  if (w.path == w.finalPath) return;
  std::error_code ec;
  std::filesystem::rename(w.path, w.finalPath, ec); // atomic on one file system: old or new, never neither
  if (ec)
    throw InputError(w.finalPath, 0, "",
                     "the run is complete in " + w.path +
                         " but it could not replace this file: " + ec.message());
}

void ResultsWriter::fail(const std::string& message) {
  impl_->close("failed: " + message, false);
}

std::size_t ResultsWriter::pointCount() const {
  return impl_->count;
}

const std::string& ResultsWriter::path() const {
  return impl_->finalPath;
}

} // namespace pdamp
