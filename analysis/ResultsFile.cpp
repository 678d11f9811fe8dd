#include "analysis/ResultsFile.h"

#include "core/Errors.h"

#include <hdf5.h>
#include <unistd.h> // fsync

#include <algorithm>
#include <array>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace pdamp {

namespace {

// ---------------------------------------------------------------------------------------------------------
// RAII for HDF5 identifiers, and errors that name the file and say what HDF5 reported.

class Hid {
public:
  using Closer = herr_t (*)(hid_t);
  Hid() = default;
  Hid(hid_t id, Closer closer) : id_(id), close_(closer) {}
  ~Hid() { reset(); }
  Hid(Hid&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  Hid& operator=(Hid&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now; returns false if HDF5 reported an error (the destructor ignores it).
  bool close() {
    const bool ok = id_ < 0 || !close_ || close_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }
  void reset() { close(); }

private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// HDF5 prints its error stack to stderr by default; pdamp reports one line instead.
void silenceHdf5() {
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

// The innermost message on HDF5's error stack (e.g. "unable to open file"), then the stack is cleared.
std::string hdf5Detail() {
  std::string detail;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        if (e && e->desc && *e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &detail);
  H5Eclear2(H5E_DEFAULT);
  return detail.empty() ? std::string() : " (HDF5: " + detail + ")";
}

[[noreturn]] void throwHdf5Error(const std::string& path, const std::string& what) {
  throw InputError(path, 0, "", what + hdf5Detail());
}

template <class T> T check(T v, const std::string& path, const std::string& what) {
  if (v < 0) throwHdf5Error(path, what);
  return v;
}

Hid own(hid_t id, Hid::Closer close, const std::string& path, const std::string& what) {
  return Hid(check(id, path, what), close);
}

Hid stringType(const std::string& path) {
  Hid t = own(H5Tcopy(H5T_C_S1), H5Tclose, path, "cannot make a string type");
  check(H5Tset_size(t.get(), H5T_VARIABLE), path, "cannot make a string type");
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), path, "cannot make a string type");
  return t;
}

Hid scalarSpace(const std::string& path) {
  return own(H5Screate(H5S_SCALAR), H5Sclose, path, "cannot make a dataspace");
}

Hid simpleSpace(int rank, const hsize_t* dims, const hsize_t* maxDims, const std::string& path) {
  return own(H5Screate_simple(rank, dims, maxDims), H5Sclose, path, "cannot make a dataspace");
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string indexName(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04zu", i);
  return buf;
}

bool linkExists(hid_t parent, const std::string& name) {
  return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0;
}

// ---------------------------------------------------------------------------------------------------------
// Attributes (created on first write, overwritten in place afterwards).

void setAttr(hid_t obj, const char* name, hid_t fileType, hid_t memType, const void* buf,
             const std::string& path) {
  const std::string what = std::string("cannot write attribute '") + name + "'";
  Hid attr;
  if (H5Aexists(obj, name) > 0) {
    attr = own(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, path, what);
  } else {
    const Hid space = scalarSpace(path);
    attr = own(H5Acreate2(obj, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, path, what);
  }
  check(H5Awrite(attr.get(), memType, buf), path, what);
}

void setStringAttr(hid_t obj, const char* name, const std::string& v, const std::string& path) {
  const Hid t = stringType(path);
  const char* c = v.c_str();
  setAttr(obj, name, t.get(), t.get(), &c, path);
}

void setIntAttr(hid_t obj, const char* name, int v, const std::string& path) {
  setAttr(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, &v, path);
}

void setUInt64Attr(hid_t obj, const char* name, std::uint64_t v, const std::string& path) {
  setAttr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &v, path);
}

void setDoubleAttr(hid_t obj, const char* name, double v, const std::string& path) {
  setAttr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v, path);
}

// A new f64 (3) attribute.
void setVec3Attr(hid_t obj, const char* name, const Vec3& v, const std::string& path) {
  const std::string what = std::string("cannot write attribute '") + name + "'";
  const hsize_t dims[1] = {3};
  const Hid space = simpleSpace(1, dims, nullptr, path);
  const Hid attr =
      own(H5Acreate2(obj, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, path, what);
  const double buf[3] = {v.x(), v.y(), v.z()};
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, buf), path, what);
}

// An f64 (3) attribute; nothing if absent or of another shape or type.
std::optional<Vec3> getVec3Attr(hid_t obj, const char* name, const std::string& path) {
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  const std::string what = std::string("cannot read attribute '") + name + "'";
  const Hid attr = own(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, path, what);
  const Hid space = own(H5Aget_space(attr.get()), H5Sclose, path, what);
  const Hid type = own(H5Aget_type(attr.get()), H5Tclose, path, what);
  if (H5Sget_simple_extent_npoints(space.get()) != 3 || H5Tget_class(type.get()) != H5T_FLOAT)
    return std::nullopt;
  double buf[3] = {0, 0, 0};
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, buf), path, what);
  return Vec3(buf[0], buf[1], buf[2]);
}

// Opens attribute `name` and returns its type class, or nothing if absent or not scalar.
std::optional<std::pair<Hid, H5T_class_t>> openScalarAttr(hid_t obj, const char* name,
                                                          const std::string& path) {
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  Hid attr =
      own(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, path, std::string("cannot open attribute ") + name);
  const Hid space = own(H5Aget_space(attr.get()), H5Sclose, path, "cannot read an attribute");
  if (H5Sget_simple_extent_npoints(space.get()) != 1) return std::nullopt;
  const Hid type = own(H5Aget_type(attr.get()), H5Tclose, path, "cannot read an attribute");
  return std::make_pair(std::move(attr), H5Tget_class(type.get()));
}

// A string attribute (variable or fixed length); nothing if absent or not a string.
std::optional<std::string> getStringAttr(hid_t obj, const char* name, const std::string& path) {
  auto a = openScalarAttr(obj, name, path);
  if (!a || a->second != H5T_STRING) return std::nullopt;
  const hid_t attr = a->first.get();
  const Hid fileType = own(H5Aget_type(attr), H5Tclose, path, "cannot read an attribute");
  const std::string what = std::string("cannot read attribute '") + name + "'";
  // Read with the file's own string type: HDF5 does not convert between ASCII and UTF-8 strings.
  if (H5Tis_variable_str(fileType.get()) > 0) {
    char* c = nullptr;
    check(H5Aread(attr, fileType.get(), &c), path, what);
    std::string v = c ? c : "";
    const Hid space = scalarSpace(path);
    H5Dvlen_reclaim(fileType.get(), space.get(), H5P_DEFAULT, &c);
    return v;
  }
  const std::size_t n = H5Tget_size(fileType.get());
  std::string buf(n, '\0');
  check(H5Aread(attr, fileType.get(), buf.data()), path, what);
  buf.resize(std::min(buf.find('\0'), buf.size()));
  return buf;
}

std::optional<long long> getIntAttr(hid_t obj, const char* name, const std::string& path) {
  auto a = openScalarAttr(obj, name, path);
  if (!a || a->second != H5T_INTEGER) return std::nullopt;
  long long v = 0;
  check(H5Aread(a->first.get(), H5T_NATIVE_LLONG, &v), path,
        std::string("cannot read attribute '") + name + "'");
  return v;
}

std::optional<double> getDoubleAttr(hid_t obj, const char* name, const std::string& path) {
  auto a = openScalarAttr(obj, name, path);
  if (!a || (a->second != H5T_FLOAT && a->second != H5T_INTEGER)) return std::nullopt;
  double v = 0;
  check(H5Aread(a->first.get(), H5T_NATIVE_DOUBLE, &v), path,
        std::string("cannot read attribute '") + name + "'");
  return v;
}

// ---------------------------------------------------------------------------------------------------------
// The /points table: one extendible dataset per field, one row per point.

struct DoubleField {
  const char* name;
  double PointRecord::*member;
  const char* units;
};
constexpr std::array<DoubleField, 14> kDoubleFields{{
    {"frequency_hz", &PointRecord::frequencyHz, "Hz"},
    {"gamma", &PointRecord::gamma, "1"},
    {"amplitude_m", &PointRecord::amplitude, "m"},
    {"eta_star", &PointRecord::etaStar, "1"},
    {"loss_factor", &PointRecord::lossFactor, "1"},
    {"m_eff_ratio", &PointRecord::mEffRatio, "1"},
    {"e_diss_cycle_J", &PointRecord::eDissPerCycle, "J"},
    {"e_diss_ledger_J", &PointRecord::eDissLedgerPerCycle, "J"},
    {"dissipation_normal_J", &PointRecord::normalPerCycle, "J"},
    {"dissipation_friction_J", &PointRecord::frictionPerCycle, "J"},
    {"container_work_J", &PointRecord::containerWorkPerCycle, "J"},
    {"ledger_residual_ratio", &PointRecord::ledgerResidualRatio, "1"},
    {"dt_s", &PointRecord::dt, "s"},
    {"wall_s", &PointRecord::wallSeconds, "s"},
}};

struct StringField {
  const char* name;
  std::string PointRecord::*member;
};
constexpr std::array<StringField, 3> kStringFields{{
    {"case_parameters", &PointRecord::caseParameters},
    {"motion_mode", &PointRecord::motionMode},
    {"motion_mode_metrics", &PointRecord::motionModeMetrics},
}};

// Fields added after the first files: written always, read when present.
struct IntField {
  const char* name;
  std::int64_t PointRecord::*member;
};
constexpr std::array<IntField, 4> kIntFields{{
    {"item_id", &PointRecord::itemId},
    {"case_index", &PointRecord::caseIndex},
    {"point_index", &PointRecord::pointIndex},
    {"realisation", &PointRecord::realisation},
}};

constexpr hsize_t kTableChunkRows = 64;

Hid createTable(hid_t group, const char* name, hid_t fileType, hsize_t cols, const char* units,
                const std::string& path) {
  const int rank = cols > 1 ? 2 : 1;
  const hsize_t dims[2] = {0, cols}, maxDims[2] = {H5S_UNLIMITED, cols}, chunk[2] = {kTableChunkRows, cols};
  const Hid space = simpleSpace(rank, dims, maxDims, path);
  const std::string what = std::string("cannot create dataset /points/") + name;
  const Hid dcpl = own(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, what);
  check(H5Pset_chunk(dcpl.get(), rank, chunk), path, what);
  Hid ds = own(H5Dcreate2(group, name, fileType, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose,
               path, what);
  if (units) setStringAttr(ds.get(), "units", units, path);
  return ds;
}

// The transfer list of the per-point rows. HDF5's default type-conversion buffer is 1 MiB, allocated zeroed
// for each write that converts (the variable-length strings): for a one-row write that is page faults only,
// and they made appending a point cost some 20 ms. One row needs a few hundred bytes.
Hid rowTransfer(const std::string& path) {
  Hid dxpl = own(H5Pcreate(H5P_DATASET_XFER), H5Pclose, path, "cannot set up the row transfer");
  check(H5Pset_buffer(dxpl.get(), 64 * 1024, nullptr, nullptr), path, "cannot set up the row transfer");
  return dxpl;
}

void writeRow(hid_t ds, hsize_t row, hsize_t cols, hid_t memType, const void* buf, const std::string& path,
              const char* name, hid_t dxpl) {
  const std::string what = std::string("cannot append to dataset /points/") + name;
  const int rank = cols > 1 ? 2 : 1;
  const hsize_t dims[2] = {row + 1, cols};
  check(H5Dset_extent(ds, dims), path, what);
  const Hid fileSpace = own(H5Dget_space(ds), H5Sclose, path, what);
  const hsize_t start[2] = {row, 0}, count[2] = {1, cols};
  check(H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), path, what);
  const Hid memSpace = simpleSpace(rank, count, nullptr, path);
  check(H5Dwrite(ds, memType, memSpace.get(), fileSpace.get(), dxpl, buf), path, what);
}

// Reads rows [0, rows) of /points/<name> (cols values per row) into buf.
void readRows(hid_t group, const char* name, hsize_t rows, hsize_t cols, hid_t memType, void* buf,
              const std::string& path) {
  const std::string where = std::string("/points/") + name;
  if (!linkExists(group, name))
    throw InputError(path, 0, "", "damaged results file: dataset " + where + " is missing");
  const std::string what = "cannot read dataset " + where;
  const Hid ds = own(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, path, what);
  const Hid fileSpace = own(H5Dget_space(ds.get()), H5Sclose, path, what);
  const int rank = cols > 1 ? 2 : 1;
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(fileSpace.get()) != rank)
    throw InputError(path, 0, "", "damaged results file: dataset " + where + " has the wrong shape");
  H5Sget_simple_extent_dims(fileSpace.get(), dims, nullptr);
  if (dims[0] < rows || (rank == 2 && dims[1] != cols))
    throw InputError(path, 0, "",
                     "damaged results file: dataset " + where + " has fewer rows than /points@count");
  if (rows == 0) return;
  const hsize_t start[2] = {0, 0}, count[2] = {rows, cols};
  check(H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), path, what);
  const Hid memSpace = simpleSpace(rank, count, nullptr, path);
  check(H5Dread(ds.get(), memType, memSpace.get(), fileSpace.get(), H5P_DEFAULT, buf), path, what);
}

// ---------------------------------------------------------------------------------------------------------
// Fixed-size arrays (series, snapshots): chunked and compressed when the deflate filter is available, unless
// they are small: a chunked dataset's index and filter headers cost several kB, more than a small array
// (a snapshot of 58 spheres grew the file by 24 kB chunked, 7 kB contiguous).

constexpr hsize_t kArrayChunkRows = 8192;
constexpr hsize_t kMinChunkedValues = 1024;

void writeArray(hid_t group, const char* name, const double* data, hsize_t rows, hsize_t cols,
                const char* units, const std::string& path) {
  const std::string what = std::string("cannot write dataset ") + name;
  const int rank = cols > 1 ? 2 : 1;
  const hsize_t dims[2] = {rows, cols};
  const Hid space = simpleSpace(rank, dims, nullptr, path);
  const Hid dcpl = own(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, what);
  if (rows * cols >= kMinChunkedValues) {
    const hsize_t chunk[2] = {std::min(rows, kArrayChunkRows), cols};
    check(H5Pset_chunk(dcpl.get(), rank, chunk), path, what);
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
      check(H5Pset_shuffle(dcpl.get()), path, what);
      check(H5Pset_deflate(dcpl.get(), 4), path, what);
    }
  }
  const Hid ds =
      own(H5Dcreate2(group, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
          H5Dclose, path, what);
  if (rows > 0) check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path, what);
  setStringAttr(ds.get(), "units", units, path);
}

// Reads a whole array written by writeArray; nothing if the dataset is absent.
std::optional<std::vector<double>> readArray(hid_t group, const char* name, hsize_t cols,
                                             const std::string& path, const std::string& where) {
  if (!linkExists(group, name)) return std::nullopt;
  const std::string what = "cannot read dataset " + where + "/" + name;
  const Hid ds = own(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, path, what);
  const Hid space = own(H5Dget_space(ds.get()), H5Sclose, path, what);
  const int rank = cols > 1 ? 2 : 1;
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != rank)
    throw InputError(path, 0, "", "damaged results file: " + where + "/" + name + " has the wrong shape");
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (rank == 2 && dims[1] != cols)
    throw InputError(path, 0, "", "damaged results file: " + where + "/" + name + " has the wrong shape");
  std::vector<double> v(dims[0] * cols);
  if (!v.empty())
    check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), path, what);
  return v;
}

// The int32 counterpart of writeArray (vertex indices).
void writeIntArray(hid_t group, const char* name, const int* data, hsize_t rows, hsize_t cols,
                   const std::string& path) {
  const std::string what = std::string("cannot write dataset ") + name;
  const int rank = cols > 1 ? 2 : 1;
  const hsize_t dims[2] = {rows, cols};
  const Hid space = simpleSpace(rank, dims, nullptr, path);
  const Hid ds =
      own(H5Dcreate2(group, name, H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
          H5Dclose, path, what);
  if (rows > 0) check(H5Dwrite(ds.get(), H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path, what);
}

std::vector<int> readIntArray(hid_t group, const char* name, hsize_t cols, const std::string& path,
                              const std::string& where) {
  if (!linkExists(group, name))
    throw InputError(path, 0, "", "damaged results file: " + where + "/" + name + " is missing");
  const std::string what = "cannot read dataset " + where + "/" + name;
  const Hid ds = own(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, path, what);
  const Hid space = own(H5Dget_space(ds.get()), H5Sclose, path, what);
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 2)
    throw InputError(path, 0, "", "damaged results file: " + where + "/" + name + " has the wrong shape");
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (dims[1] != cols)
    throw InputError(path, 0, "", "damaged results file: " + where + "/" + name + " has the wrong shape");
  std::vector<int> v(dims[0] * cols);
  if (!v.empty())
    check(H5Dread(ds.get(), H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), path, what);
  return v;
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> f;
  f.reserve(3 * v.size());
  for (const Vec3& p : v) f.insert(f.end(), {p.x(), p.y(), p.z()});
  return f;
}

std::vector<Vec3> unflatten(const std::vector<double>& f) {
  std::vector<Vec3> v(f.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
  return v;
}

struct SeriesColumn {
  const char* name;
  std::vector<double> PointSeries::*member;
  const char* units;
};
constexpr std::array<SeriesColumn, 8> kSeriesColumns{{
    {"t_s", &PointSeries::t, "s"},
    {"container_force_N", &PointSeries::containerForce, "N"},
    {"container_velocity_m_s", &PointSeries::containerVelocity, "m/s"},
    {"container_acceleration_m_s2", &PointSeries::containerAcceleration, "m/s^2"},
    {"container_work_J", &PointSeries::containerWork, "J"},
    {"dissipation_normal_J", &PointSeries::normalDissipation, "J"},
    {"dissipation_friction_J", &PointSeries::frictionDissipation, "J"},
    {"kinetic_energy_J", &PointSeries::kineticEnergy, "J"},
}};

struct SnapshotVectors {
  const char* name;
  std::vector<Vec3> ParticleSnapshot::*member;
};
constexpr std::array<SnapshotVectors, 3> kSnapshotVectors{{
    {"position_m", &ParticleSnapshot::position},
    {"velocity_m_s", &ParticleSnapshot::velocity},
    {"relative_velocity_m_s", &ParticleSnapshot::relativeVelocity},
}};

// The optional per-particle scalars (radius_m, always present, is handled on its own).
struct SnapshotScalars {
  const char* name;
  std::vector<double> ParticleSnapshot::*member;
};
constexpr std::array<SnapshotScalars, 2> kSnapshotScalars{{
    {"speed_ratio", &ParticleSnapshot::speedRatio},
    {"relative_speed_ratio", &ParticleSnapshot::relativeSpeedRatio},
}};

Hid openGroup(hid_t parent, const std::string& name, const std::string& path) {
  return own(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, path, "cannot open group " + name);
}

Hid createGroup(hid_t parent, const std::string& name, const std::string& path) {
  return own(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path,
             "cannot create group " + name);
}

Hid openOrCreateGroup(hid_t parent, const std::string& name, const std::string& path) {
  return linkExists(parent, name) ? openGroup(parent, name, path) : createGroup(parent, name, path);
}

Hid fileAccess(bool locking, const std::string& path) {
  Hid fapl = own(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "cannot set up file access");
  check(H5Pset_fapl_sec2(fapl.get()), path, "cannot set up file access");
  // Readers never lock, so `pdamp show` works on a file a run is still writing; the writer locks where the
  // file system supports it.
  check(H5Pset_file_locking(fapl.get(), locking, true), path, "cannot set up file access");
  return fapl;
}

} // namespace

// =========================================================================================================
// Writer

struct ResultsWriter::Impl {
  std::string path;
  Hid file, points;
  std::array<Hid, kDoubleFields.size()> doubles;
  std::array<Hid, kStringFields.size()> strings;
  Hid direction, seed, steps;
  std::array<Hid, kIntFields.size()> ints;
  Hid caseLabel, drift;
  Hid stringType, rowTransfer;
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
    for (auto& d : doubles) d.close();
    for (auto& s : strings) s.close();
    direction.close();
    seed.close();
    steps.close();
    for (auto& i : ints) i.close();
    caseLabel.close();
    drift.close();
    points.close();
    if (!file.close()) throwHdf5Error(path, "cannot close the results file");
  }
};

ResultsWriter::ResultsWriter(const std::string& path, const ResultsHeader& header)
    : impl_(std::make_unique<Impl>()) {
  silenceHdf5();
  Impl& w = *impl_;
  w.path = path;
  try {
    const std::filesystem::path p(path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError(path, 0, "", std::string("cannot create the results directory: ") + e.what());
  }
  // Default (earliest) file format: its superblock has no "open for writing" flag, so a file whose writer was
  // killed opens without h5clear.
  const Hid fapl = fileAccess(true, path);
  w.file = own(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, path,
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
  const hid_t g = w.points.get();
  w.stringType = stringType(path);
  w.rowTransfer = rowTransfer(path);
  for (std::size_t i = 0; i < kDoubleFields.size(); ++i)
    w.doubles[i] = createTable(g, kDoubleFields[i].name, H5T_IEEE_F64LE, 1, kDoubleFields[i].units, path);
  for (std::size_t i = 0; i < kStringFields.size(); ++i)
    w.strings[i] = createTable(g, kStringFields[i].name, w.stringType.get(), 1, nullptr, path);
  w.direction = createTable(g, "direction", H5T_IEEE_F64LE, 3, "1", path);
  w.seed = createTable(g, "seed", H5T_STD_U64LE, 1, nullptr, path);
  w.steps = createTable(g, "steps", H5T_STD_I64LE, 1, nullptr, path);
  for (std::size_t i = 0; i < kIntFields.size(); ++i)
    w.ints[i] = createTable(g, kIntFields[i].name, H5T_STD_I64LE, 1, nullptr, path);
  w.caseLabel = createTable(g, "case_label", w.stringType.get(), 1, nullptr, path);
  w.drift = createTable(g, "eta_star_drift", H5T_IEEE_F64LE, 1, "1", path);
  setUInt64Attr(g, "count", 0, path);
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
  if (!resumable(path, header))
    throw InputError(path, 0, "", "cannot resume: not a results file of this scenario and study");
  Impl& w = *impl_;
  w.path = path;
  const Hid fapl = fileAccess(true, path);
  w.file = own(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose, path,
               "cannot reopen the results file to resume");
  const hid_t root = w.file.get();
  setStringAttr(root, "status", "running", path);
  setIntAttr(root, "complete", 0, path);
  w.points = openGroup(root, "points", path);
  const hid_t g = w.points.get();
  w.stringType = stringType(path);
  w.rowTransfer = rowTransfer(path);
  auto open = [&](const char* name) {
    return own(H5Dopen2(g, name, H5P_DEFAULT), H5Dclose, path, std::string("cannot open /points/") + name);
  };
  for (std::size_t i = 0; i < kDoubleFields.size(); ++i) w.doubles[i] = open(kDoubleFields[i].name);
  for (std::size_t i = 0; i < kStringFields.size(); ++i) w.strings[i] = open(kStringFields[i].name);
  w.direction = open("direction");
  w.seed = open("seed");
  w.steps = open("steps");
  for (std::size_t i = 0; i < kIntFields.size(); ++i) w.ints[i] = open(kIntFields[i].name);
  w.caseLabel = open("case_label");
  w.drift = open("eta_star_drift");
  w.count = static_cast<std::size_t>(getIntAttr(g, "count", path).value_or(0));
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
  const std::string& path = w.path;
  for (std::size_t i = 0; i < kDoubleFields.size(); ++i)
    writeRow(w.doubles[i].get(), row, 1, H5T_NATIVE_DOUBLE, &(point.*kDoubleFields[i].member), path,
             kDoubleFields[i].name, w.rowTransfer.get());
  for (std::size_t i = 0; i < kStringFields.size(); ++i) {
    const char* c = (point.*kStringFields[i].member).c_str();
    writeRow(w.strings[i].get(), row, 1, w.stringType.get(), &c, path, kStringFields[i].name,
             w.rowTransfer.get());
  }
  const std::array<double, 3> dir{point.direction.x(), point.direction.y(), point.direction.z()};
  writeRow(w.direction.get(), row, 3, H5T_NATIVE_DOUBLE, dir.data(), path, "direction", w.rowTransfer.get());
  writeRow(w.seed.get(), row, 1, H5T_NATIVE_UINT64, &point.seed, path, "seed", w.rowTransfer.get());
  writeRow(w.steps.get(), row, 1, H5T_NATIVE_INT64, &point.steps, path, "steps", w.rowTransfer.get());
  for (std::size_t i = 0; i < kIntFields.size(); ++i) {
    std::int64_t v = point.*kIntFields[i].member;
    if (kIntFields[i].member == &PointRecord::itemId && v < 0) v = static_cast<std::int64_t>(row);
    writeRow(w.ints[i].get(), row, 1, H5T_NATIVE_INT64, &v, path, kIntFields[i].name, w.rowTransfer.get());
  }
  const char* label = point.caseLabel.c_str();
  writeRow(w.caseLabel.get(), row, 1, w.stringType.get(), &label, path, "case_label", w.rowTransfer.get());
  writeRow(w.drift.get(), row, 1, H5T_NATIVE_DOUBLE, &point.etaStarDrift, path, "eta_star_drift",
           w.rowTransfer.get());
  // The count goes last: a reader trusts only the rows it covers.
  setUInt64Attr(w.points.get(), "count", row + 1, path);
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
  impl_->close("complete", true);
}

void ResultsWriter::fail(const std::string& message) {
  impl_->close("failed: " + message, false);
}

std::size_t ResultsWriter::pointCount() const {
  return impl_->count;
}

const std::string& ResultsWriter::path() const {
  return impl_->path;
}

// =========================================================================================================
// Reader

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
  const auto rows = static_cast<hsize_t>(*count);
  std::vector<PointRecord>& pts = r.points;
  pts.resize(rows);
  std::vector<double> d(rows);
  for (const auto& f : kDoubleFields) {
    readRows(g.get(), f.name, rows, 1, H5T_NATIVE_DOUBLE, d.data(), path);
    for (hsize_t i = 0; i < rows; ++i) pts[i].*f.member = d[i];
  }
  const Hid st = stringType(path);
  std::vector<char*> s(rows, nullptr);
  for (const auto& f : kStringFields) {
    readRows(g.get(), f.name, rows, 1, st.get(), s.data(), path);
    for (hsize_t i = 0; i < rows; ++i) pts[i].*f.member = s[i] ? s[i] : "";
    if (rows > 0) {
      const Hid space = simpleSpace(1, &rows, nullptr, path);
      H5Dvlen_reclaim(st.get(), space.get(), H5P_DEFAULT, s.data());
    }
  }
  std::vector<double> dir(3 * rows);
  readRows(g.get(), "direction", rows, 3, H5T_NATIVE_DOUBLE, dir.data(), path);
  std::vector<std::uint64_t> seeds(rows);
  readRows(g.get(), "seed", rows, 1, H5T_NATIVE_UINT64, seeds.data(), path);
  std::vector<std::int64_t> steps(rows);
  readRows(g.get(), "steps", rows, 1, H5T_NATIVE_INT64, steps.data(), path);
  for (hsize_t i = 0; i < rows; ++i) {
    pts[i].direction = Vec3(dir[3 * i], dir[3 * i + 1], dir[3 * i + 2]);
    pts[i].seed = seeds[i];
    pts[i].steps = steps[i];
    pts[i].itemId = static_cast<std::int64_t>(i);
    pts[i].pointIndex = static_cast<std::int64_t>(i);
  }
  // The study's place of each row, in files that have it.
  std::vector<std::int64_t> iv(rows);
  for (const auto& f : kIntFields) {
    if (!linkExists(g.get(), f.name)) continue;
    readRows(g.get(), f.name, rows, 1, H5T_NATIVE_INT64, iv.data(), path);
    for (hsize_t i = 0; i < rows; ++i) pts[i].*f.member = iv[i];
  }
  if (linkExists(g.get(), "case_label")) {
    readRows(g.get(), "case_label", rows, 1, st.get(), s.data(), path);
    for (hsize_t i = 0; i < rows; ++i) pts[i].caseLabel = s[i] ? s[i] : "";
    if (rows > 0) {
      const Hid space = simpleSpace(1, &rows, nullptr, path);
      H5Dvlen_reclaim(st.get(), space.get(), H5P_DEFAULT, s.data());
    }
  }
  if (linkExists(g.get(), "eta_star_drift")) {
    readRows(g.get(), "eta_star_drift", rows, 1, H5T_NATIVE_DOUBLE, d.data(), path);
    for (hsize_t i = 0; i < rows; ++i) pts[i].etaStarDrift = d[i];
  }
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
  const auto g = impl_->pointGroup("snapshots", index);
  if (!g) return 0;
  std::size_t k = 0;
  for (;; ++k) {
    const std::string name = indexName(k);
    if (!linkExists(g->get(), name)) break;
    const Hid s = openGroup(g->get(), name, impl_->path);
    if (!getIntAttr(s.get(), "particles", impl_->path)) break;
  }
  return k;
}

ParticleSnapshot ResultsReader::snapshot(std::size_t index, std::size_t k) const {
  const Impl& r = *impl_;
  if (k >= snapshotCount(index))
    throw InputError(r.path, 0, "",
                     "point " + std::to_string(index) + " has no snapshot " + std::to_string(k));
  const auto point = r.pointGroup("snapshots", index);
  const Hid g = openGroup(point->get(), indexName(k), r.path);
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
  if (k >= snapshotCount(index))
    throw InputError(r.path, 0, "",
                     "point " + std::to_string(index) + " has no snapshot " + std::to_string(k));
  const auto point = r.pointGroup("snapshots", index);
  const Hid g = openGroup(point->get(), indexName(k), r.path);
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
