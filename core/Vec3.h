#pragma once
// Small fixed-size vector types used everywhere in pdamp (double precision, SI units).
#include <Eigen/Core>
#include <Eigen/Geometry> // cross products

namespace pdamp {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

} // namespace pdamp
