#include "results/PointsTable.h"

#include "core/Errors.h"

#include <cstdint>
#include <type_traits>

namespace pdamp {

using namespace hdf5;

namespace {

constexpr hsize_t kTableChunkRows = 64;

// How a column of C++ type T is stored: file and memory types, values per row. Strings are variable-length
// UTF-8 (`text` is that type).
template <class T> struct Stored;
template <> struct Stored<double> {
  static hid_t file(hid_t) { return H5T_IEEE_F64LE; }
  static hid_t memory(hid_t) { return H5T_NATIVE_DOUBLE; }
  static constexpr hsize_t kCols = 1;
};
template <> struct Stored<std::int64_t> {
  static hid_t file(hid_t) { return H5T_STD_I64LE; }
  static hid_t memory(hid_t) { return H5T_NATIVE_INT64; }
  static constexpr hsize_t kCols = 1;
};
template <> struct Stored<std::uint64_t> {
  static hid_t file(hid_t) { return H5T_STD_U64LE; }
  static hid_t memory(hid_t) { return H5T_NATIVE_UINT64; }
  static constexpr hsize_t kCols = 1;
};
template <> struct Stored<std::string> {
  static hid_t file(hid_t text) { return text; }
  static hid_t memory(hid_t text) { return text; }
  static constexpr hsize_t kCols = 1;
};
template <> struct Stored<Vec3> {
  static hid_t file(hid_t) { return H5T_IEEE_F64LE; }
  static hid_t memory(hid_t) { return H5T_NATIVE_DOUBLE; }
  static constexpr hsize_t kCols = 3;
};

// The C++ type of a column's member.
template <class M> struct MemberOf;
template <class T> struct MemberOf<T PointRecord::*> { using Type = T; };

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

// Column f of rows [0, rows) into the records.
template <class T>
void readColumn(hid_t group, const PointField& f, T PointRecord::*member, std::vector<PointRecord>& points,
                hid_t text, const std::string& path) {
  const auto rows = static_cast<hsize_t>(points.size());
  const hid_t memType = Stored<T>::memory(text);
  if constexpr (std::is_same_v<T, std::string>) {
    std::vector<char*> s(rows, nullptr);
    readRows(group, f.name, rows, 1, memType, s.data(), path);
    for (hsize_t i = 0; i < rows; ++i) points[i].*member = s[i] ? s[i] : "";
    if (rows > 0) {
      const Hid space = simpleSpace(1, &rows, nullptr, path);
      H5Dvlen_reclaim(text, space.get(), H5P_DEFAULT, s.data());
    }
  } else if constexpr (std::is_same_v<T, Vec3>) {
    std::vector<double> v(3 * rows);
    readRows(group, f.name, rows, 3, memType, v.data(), path);
    for (hsize_t i = 0; i < rows; ++i) points[i].*member = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  } else {
    std::vector<T> v(rows);
    readRows(group, f.name, rows, 1, memType, v.data(), path);
    for (hsize_t i = 0; i < rows; ++i) points[i].*member = v[i];
  }
}

} // namespace

PointsTableWriter::PointsTableWriter(const std::string& path)
    : path_(path), stringType_(stringType(path)), rowTransfer_(rowTransfer(path)) {}

PointsTableWriter PointsTableWriter::create(hid_t points, const std::string& path) {
  PointsTableWriter t(path);
  for (std::size_t i = 0; i < kPointFields.size(); ++i) {
    const PointField& f = kPointFields[i];
    std::visit(
        [&](auto member) {
          using S = Stored<typename MemberOf<decltype(member)>::Type>;
          t.datasets_[i] = createTable(points, f.name, S::file(t.stringType_.get()), S::kCols, f.units, path);
        },
        f.member);
  }
  return t;
}

PointsTableWriter PointsTableWriter::open(hid_t points, const std::string& path) {
  PointsTableWriter t(path);
  for (std::size_t i = 0; i < kPointFields.size(); ++i)
    t.datasets_[i] = own(H5Dopen2(points, kPointFields[i].name, H5P_DEFAULT), H5Dclose, path,
                         std::string("cannot open /points/") + kPointFields[i].name);
  return t;
}

void PointsTableWriter::append(const PointRecord& p, hsize_t row) {
  for (std::size_t i = 0; i < kPointFields.size(); ++i) {
    const PointField& f = kPointFields[i];
    auto write = [&](hsize_t cols, hid_t memType, const void* buf) {
      writeRow(datasets_[i].get(), row, cols, memType, buf, path_, f.name, rowTransfer_.get());
    };
    std::visit(
        [&](auto member) {
          using T = typename MemberOf<decltype(member)>::Type;
          const hid_t memType = Stored<T>::memory(stringType_.get());
          const T& v = p.*member;
          if constexpr (std::is_same_v<T, std::string>) {
            const char* c = v.c_str();
            write(1, memType, &c);
          } else if constexpr (std::is_same_v<T, Vec3>) {
            const double xyz[3] = {v.x(), v.y(), v.z()};
            write(3, memType, xyz);
          } else if constexpr (std::is_same_v<T, std::int64_t>) {
            const std::int64_t stored =
                f.ifAbsent == IfAbsent::RowIndex && v < 0 ? static_cast<std::int64_t>(row) : v;
            write(1, memType, &stored);
          } else {
            write(1, memType, &v);
          }
        },
        f.member);
  }
}

void PointsTableWriter::close() {
  for (Hid& d : datasets_) d.close();
}

std::vector<PointRecord> readPointsTable(hid_t points, hsize_t rows, const std::string& path) {
  std::vector<PointRecord> records(rows);
  const Hid text = stringType(path);
  for (const PointField& f : kPointFields) {
    if (f.ifAbsent != IfAbsent::Damaged && !linkExists(points, f.name)) {
      if (f.ifAbsent == IfAbsent::RowIndex)
        for (hsize_t i = 0; i < rows; ++i)
          records[i].*std::get<std::int64_t PointRecord::*>(f.member) = static_cast<std::int64_t>(i);
      continue; // IfAbsent::Default: the member keeps its default
    }
    std::visit([&](auto member) { readColumn(points, f, member, records, text.get(), path); }, f.member);
  }
  return records;
}

} // namespace pdamp
