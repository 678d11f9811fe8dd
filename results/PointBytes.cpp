#include "results/PointBytes.h"

#include "results/PointFields.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace pdamp {

namespace {

// The record is small, so clarity wins over compactness: eight bytes per number, a length before a string.
struct ByteWriter {
  std::string out;
  template <class T> void raw(const T& v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void put(double v) { raw(v); }
  void put(std::int64_t v) { raw(v); }
  void put(std::uint64_t v) { raw(v); }
  void put(const Vec3& v) {
    for (int c = 0; c < 3; ++c) raw(v[c]);
  }
  void put(const std::string& s) {
    raw(static_cast<std::int64_t>(s.size()));
    out += s;
  }
};

struct ByteReader {
  const std::string& in;
  std::size_t at = 0;
  template <class T> void raw(T& v) {
    if (in.size() - at < sizeof v) throw std::runtime_error("a point record arrived truncated");
    std::memcpy(&v, in.data() + at, sizeof v);
    at += sizeof v;
  }
  void get(double& v) { raw(v); }
  void get(std::int64_t& v) { raw(v); }
  void get(std::uint64_t& v) { raw(v); }
  void get(Vec3& v) {
    double c[3];
    for (double& x : c) raw(x);
    v = Vec3(c[0], c[1], c[2]);
  }
  void get(std::string& s) {
    std::int64_t n = 0;
    raw(n);
    if (n < 0 || static_cast<std::size_t>(n) > in.size() - at)
      throw std::runtime_error("a point record arrived malformed");
    s = in.substr(at, static_cast<std::size_t>(n));
    at += static_cast<std::size_t>(n);
  }
};

} // namespace

std::string encodePointRecord(const PointRecord& p) {
  ByteWriter w;
  for (const PointField& f : kPointFields) std::visit([&](auto member) { w.put(p.*member); }, f.member);
  return w.out;
}

PointRecord decodePointRecord(const std::string& bytes) {
  ByteReader r{bytes};
  PointRecord p;
  for (const PointField& f : kPointFields) std::visit([&](auto member) { r.get(p.*member); }, f.member);
  if (r.at != bytes.size()) throw std::runtime_error("a point record arrived with trailing bytes");
  return p;
}

} // namespace pdamp
