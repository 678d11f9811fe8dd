#pragma once
// The contact arithmetic of several contacts at once: kLanes doubles in one GCC vector (the compiler maps it
// to AVX or SSE2 registers, or to scalar code on other targets). Each lane does exactly the operations of the
// scalar laws (GonthierLaw.h, NormalLaws.h, FrictionLaws.h, FastMath.h), and sqrt, division and the basic
// arithmetic are correctly rounded in IEEE double whatever the register width, so a lane's result does not
// depend on the lane or on what the other lanes hold. Branches become selects: both sides are computed and
// one is kept, so a side that would divide by zero or overflow is computed and thrown away (no trap: pdamp
// runs with floating-point exceptions masked).
#include "core/FastMath.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

namespace pdamp::lanes {

// One register's width of doubles: 8 with AVX-512 (measured 2-5 % faster on the LIGGGHTS comparison's bed
// than 4 there, docs/performance.md), else 4 (AVX, or pairs of SSE2 registers). The lanes' results do not
// depend on it, only the speed.
#if defined(__AVX512F__)
inline constexpr int kLanes = 8;
#else
inline constexpr int kLanes = 4;
#endif
using Real = double __attribute__((vector_size(kLanes * sizeof(double))));
using Mask = std::int64_t __attribute__((vector_size(kLanes * sizeof(double)))); // all ones or zero per lane
using Bits = std::uint64_t __attribute__((vector_size(kLanes * sizeof(double))));

inline Real splat(double a) {
  return Real{} + a;
}
inline Real select(Mask m, Real a, Real b) {
  return m ? a : b;
}
inline bool any(Mask m) {
  std::int64_t a = 0;
  for (int l = 0; l < kLanes; ++l) a |= m[l];
  return a != 0;
}
inline Real sqrt(Real a) {
  Real r;
  for (int l = 0; l < kLanes; ++l) r[l] = std::sqrt(a[l]);
  return r;
}
inline Real abs(Real a) {
  return std::bit_cast<Real>(std::bit_cast<Bits>(a) & ~(Bits{} + (std::uint64_t{1} << 63)));
}
inline Real copysign(Real magnitude, Real sign) {
  const Bits s = Bits{} + (std::uint64_t{1} << 63);
  return std::bit_cast<Real>((std::bit_cast<Bits>(magnitude) & ~s) | (std::bit_cast<Bits>(sign) & s));
}

struct Vec {
  Real x, y, z;
};
inline Vec operator+(const Vec& a, const Vec& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec operator-(const Vec& a, const Vec& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec operator*(Real s, const Vec& a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline Real dot(const Vec& a, const Vec& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec cross(const Vec& a, const Vec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Lanes built from one value per lane, in registers. Written lane by lane (r[l] = ...), the vector may be
// assembled in memory and read back whole, and a wide load of narrow stores waits for them to retire (no
// store forwarding): in the contact loops that stall cost more than the arithmetic it fed.
template <class Get, std::size_t... L> inline Real gatherLanes(Get& get, std::index_sequence<L...>) {
  return Real{get(static_cast<int>(L))...};
}
template <class Get> inline Real gather(Get get) {
  return gatherLanes(get, std::make_index_sequence<kLanes>{});
}
// The three components of one vector per lane.
template <class Get> inline Vec gatherVec(Get get) {
  return {gather([&](int l) { return get(l).x(); }), gather([&](int l) { return get(l).y(); }),
          gather([&](int l) { return get(l).z(); })};
}

// detail::expSmallPositive, lane by lane (the table read is one load per lane).
inline Real expSmallPositive(Real y) {
  using namespace detail; // the constants and the polynomial of the scalar version
  const Real kd = y * kInvLn2By64 + kExpShift;
  const Bits n = std::bit_cast<Bits>(kd) & 0xffffffffu;
  const Real kn = kd - kExpShift;
  const Real r = (y - kn * kLn2By64Hi) - kn * kLn2By64Lo;
  const Real poly = expMinus1Poly(r);
  Real head, tail;
  for (int l = 0; l < kLanes; ++l) {
    const detail::Exp2Entry& e = detail::kExp2By64[n[l] & 63u];
    head[l] = e.head;
    tail[l] = e.tail;
  }
  const Real pow2m = std::bit_cast<Real>(((n >> 6) + 1023u) << 52);
  return pow2m * (head + (tail + head * poly));
}

// fastTanh, lane by lane: the series, the exp form (its argument kept at 19.5 or below, where it is used)
// and 1.
inline Real tanh(Real x) {
  const Real a = abs(x);
  const Real a2 = a * a;
  const Real series =
      a * (1.0 + a2 * (-1.0 / 3.0 + a2 * (2.0 / 15.0 + a2 * (-17.0 / 315.0 + a2 * (62.0 / 2835.0)))));
  const Real bounded = select(a > 19.5, splat(19.5), a);
  const Real viaExp = 1.0 - 2.0 / (expSmallPositive(2.0 * bounded) + 1.0);
  return copysign(select(a > 19.5, splat(1.0), select(a < 0.05, series, viaExp)), x);
}

} // namespace pdamp::lanes
