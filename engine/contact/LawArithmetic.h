#pragma once
// The arithmetic the contact laws are written in, for one contact (double, Vec3) and for a register's width
// of contacts (lanes::Real, lanes::Vec) alike: each law is one function template over the value type, and
// these overloads map its sqrt, tanh, select, dot and norm onto the scalar or the lane primitive. The scalar
// overloads call exactly what the scalar laws always called (std::sqrt, fastTanh, Eigen's dot and norm), the
// lane ones their lane twins (core/Lanes.h), which round every lane as the scalar call does: so a contact's
// numbers do not depend on which form evaluated it.
//
// A branch of a law is a select: both sides are computed and one kept. For one contact that costs a side
// that is thrown away, never a different number.
#include "core/FastMath.h"
#include "core/Lanes.h"
#include "core/Vec3.h"

#include <cmath>
#include <type_traits>

namespace pdamp::law {

// The vector and the mask (result of a comparison) of a value type.
template <class T> struct Types;
template <> struct Types<double> {
  using Vec = Vec3;
  using Mask = bool;
};
template <> struct Types<lanes::Real> {
  using Vec = lanes::Vec;
  using Mask = lanes::Mask;
};
template <class T> using VecOf = typename Types<T>::Vec;
template <class T> using MaskOf = typename Types<T>::Mask;

template <class T> inline T splat(double a) {
  if constexpr (std::is_same_v<T, double>)
    return a;
  else
    return lanes::splat(a);
}

inline double sqrt(double a) {
  return std::sqrt(a);
}
inline lanes::Real sqrt(const lanes::Real& a) {
  return lanes::sqrt(a);
}
inline double abs(double a) {
  return std::abs(a);
}
inline lanes::Real abs(const lanes::Real& a) {
  return lanes::abs(a);
}
inline double tanh(double a) {
  return fastTanh(a);
}
inline lanes::Real tanh(const lanes::Real& a) {
  return lanes::tanh(a);
}

inline bool either(bool a, bool b) {
  return a || b;
}
inline lanes::Mask either(const lanes::Mask& a, const lanes::Mask& b) {
  return a | b;
}

// a and not b.
inline bool andNot(bool a, bool b) {
  return a && !b;
}
inline lanes::Mask andNot(const lanes::Mask& a, const lanes::Mask& b) {
  return a & ~b;
}
// Is the mask set for one contact, or for any lane?
inline bool any(bool a) {
  return a;
}
inline bool any(const lanes::Mask& a) {
  return lanes::any(a);
}

inline double select(bool m, double a, double b) {
  return m ? a : b;
}
inline lanes::Real select(const lanes::Mask& m, const lanes::Real& a, const lanes::Real& b) {
  return lanes::select(m, a, b);
}
inline Vec3 select(bool m, const Vec3& a, const Vec3& b) {
  return m ? a : b;
}
inline lanes::Vec select(const lanes::Mask& m, const lanes::Vec& a, const lanes::Vec& b) {
  return {lanes::select(m, a.x, b.x), lanes::select(m, a.y, b.y), lanes::select(m, a.z, b.z)};
}

inline double dot(const Vec3& a, const Vec3& b) {
  return a.dot(b);
}
inline lanes::Real dot(const lanes::Vec& a, const lanes::Vec& b) {
  return lanes::dot(a, b);
}
inline double squaredNorm(const Vec3& a) {
  return a.squaredNorm();
}
inline lanes::Real squaredNorm(const lanes::Vec& a) {
  return lanes::dot(a, a);
}
inline double norm(const Vec3& a) {
  return a.norm();
}
inline lanes::Real norm(const lanes::Vec& a) {
  return lanes::sqrt(lanes::dot(a, a));
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return a.cross(b);
}
inline lanes::Vec cross(const lanes::Vec& a, const lanes::Vec& b) {
  return lanes::cross(a, b);
}
inline Vec3 zeroVec(const Vec3&) {
  return Vec3::Zero();
}
inline lanes::Vec zeroVec(const lanes::Vec&) {
  return {lanes::Real{}, lanes::Real{}, lanes::Real{}};
}

// The part of v normal to the unit vector n removed: the tangential velocity of a contact point.
template <class V> inline V tangential(const V& v, const V& n) {
  return v - law::dot(v, n) * n;
}

} // namespace pdamp::law
