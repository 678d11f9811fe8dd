#pragma once
// The HDF5 C API as the results library uses it: identifiers that close themselves, errors that name the
// file and say what HDF5 reported (InputError), and typed attributes and arrays. Included only by
// results/*.cpp, so no public pdamp header pulls in hdf5.h.
#include "core/Vec3.h"

#include <hdf5.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pdamp::hdf5 {

// An HDF5 identifier and the function that closes it.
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

// HDF5 prints its error stack to stderr by default; pdamp reports one line instead. Call before any other.
void silenceHdf5();

// Throws InputError naming the file: what failed, then the innermost message on HDF5's error stack.
[[noreturn]] void throwHdf5Error(const std::string& path, const std::string& what);

template <class T> T check(T v, const std::string& path, const std::string& what) {
  if (v < 0) throwHdf5Error(path, what);
  return v;
}

// Takes ownership of a new identifier; throws if HDF5 returned an error instead.
Hid own(hid_t id, Hid::Closer close, const std::string& path, const std::string& what);

Hid stringType(const std::string& path); // variable-length UTF-8
Hid scalarSpace(const std::string& path);
Hid simpleSpace(int rank, const hsize_t* dims, const hsize_t* maxDims, const std::string& path);
bool linkExists(hid_t parent, const std::string& name);

Hid openGroup(hid_t parent, const std::string& name, const std::string& path);
Hid createGroup(hid_t parent, const std::string& name, const std::string& path);
Hid openOrCreateGroup(hid_t parent, const std::string& name, const std::string& path);
// Readers never lock; the writer locks where the file system supports it.
Hid fileAccess(bool locking, const std::string& path);

// Scalar attributes: created on first write, overwritten in place afterwards.
void setStringAttr(hid_t obj, const char* name, const std::string& v, const std::string& path);
void setIntAttr(hid_t obj, const char* name, int v, const std::string& path); // i32
void setUInt64Attr(hid_t obj, const char* name, std::uint64_t v, const std::string& path);
void setDoubleAttr(hid_t obj, const char* name, double v, const std::string& path);
// A new f64 (3) attribute.
void setVec3Attr(hid_t obj, const char* name, const Vec3& v, const std::string& path);

// Attribute readers: nothing if absent or of another kind.
std::optional<std::string> getStringAttr(hid_t obj, const char* name, const std::string& path);
std::optional<long long> getIntAttr(hid_t obj, const char* name, const std::string& path);
std::optional<double> getDoubleAttr(hid_t obj, const char* name, const std::string& path); // float or integer
std::optional<Vec3> getVec3Attr(hid_t obj, const char* name, const std::string& path);

// Fixed-size f64 arrays of rows x cols (rank 1 when cols is 1) with a units attribute.
void writeArray(hid_t group, const char* name, const double* data, hsize_t rows, hsize_t cols,
                const char* units, const std::string& path);
// A whole array written by writeArray; nothing if the dataset is absent. `where` names the group in errors.
std::optional<std::vector<double>> readArray(hid_t group, const char* name, hsize_t cols,
                                             const std::string& path, const std::string& where);
// The i32 counterparts (vertex indices); rank 2. Reading a missing one is an error.
void writeIntArray(hid_t group, const char* name, const int* data, hsize_t rows, hsize_t cols,
                   const std::string& path);
std::vector<int> readIntArray(hid_t group, const char* name, hsize_t cols, const std::string& path,
                              const std::string& where);

} // namespace pdamp::hdf5
