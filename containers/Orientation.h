#pragma once
// How a container sits in the lab: a rotation whose columns are the container's x, y, z axes in lab
// coordinates. The container translates with the drive but never turns, so pdamp simulates a rotated
// container in its own axes and rotates gravity and the drive direction into them (exact, and the walls stay
// analytic).
#include "core/Vec3.h"

#include <string>
#include <string_view>
#include <vector>

namespace pdamp {

// The paper's three rotated cubes (Sect. 4.2, Fig. 16):
//   x45:    45 deg about the lab x axis (the excitation direction);
//   y45:    45 deg about the lab y axis: the x-z section becomes a diamond whose corner (an edge parallel
//           to y) leads along x, and the drive runs along a face diagonal (L = 56.6 mm in the 4 cm cube);
//   corner: a body diagonal along x: Ry(atan(1/sqrt 2)) Rz(-45 deg), taking the container's (1, 1, 1) to x.
// Throws InputError (key `key`) for an unknown name, listing the names.
Mat3 orientationPreset(std::string_view name, const std::string& file = "", int line = 0,
                       const std::string& key = "container.orientation.preset");
std::vector<std::string> orientationPresetNames();

// Right-handed rotation by angleDeg about axis (any non-zero length).
Mat3 axisAngleRotation(const Vec3& axis, double angleDeg);
// Euler angles [a, b, c] in degrees: rotate by a about the lab x axis, then b about the lab y axis, then c
// about the lab z axis (extrinsic x-y-z), i.e. R = Rz(c) Ry(b) Rx(a).
Mat3 eulerRotation(const Vec3& anglesDeg);

} // namespace pdamp
