#include "results/Hdf5.h"

#include "core/Errors.h"

#include <algorithm>
#include <utility>

namespace pdamp::hdf5 {

namespace {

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

// Writes a scalar attribute.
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

} // namespace

// HDF5 prints its error stack to stderr by default; pdamp reports one line instead.
void silenceHdf5() {
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

[[noreturn]] void throwHdf5Error(const std::string& path, const std::string& what) {
  throw InputError(path, 0, "", what + hdf5Detail());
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
bool linkExists(hid_t parent, const std::string& name) {
  return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0;
}

// ---------------------------------------------------------------------------------------------------------
// Attributes (created on first write, overwritten in place afterwards).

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

// ---------------------------------------------------------------------------------------------------------
// Groups and file access.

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

} // namespace pdamp::hdf5
