#include "containers/Orientation.h"

#include "core/Errors.h"

#include <cmath>
#include <numbers>

namespace pdamp {

Mat3 axisAngleRotation(const Vec3& axis, double angleDeg) {
  return Eigen::AngleAxisd(angleDeg * std::numbers::pi / 180.0, axis.normalized()).toRotationMatrix();
}

Mat3 eulerRotation(const Vec3& a) {
  return axisAngleRotation(Vec3::UnitZ(), a.z()) * axisAngleRotation(Vec3::UnitY(), a.y()) *
         axisAngleRotation(Vec3::UnitX(), a.x());
}

std::vector<std::string> orientationPresetNames() {
  return {"x45", "y45", "corner"};
}

Mat3 orientationPreset(std::string_view name, const std::string& file, int line, const std::string& key) {
  if (name == "x45") return axisAngleRotation(Vec3::UnitX(), 45.0);
  if (name == "y45") return axisAngleRotation(Vec3::UnitY(), 45.0);
  if (name == "corner") {
    // Rz(-45) takes (1, 1, 1) to (sqrt 2, 0, 1); Ry(atan(1 / sqrt 2)) then lays it on x.
    const double tilt = std::atan(1.0 / std::numbers::sqrt2) * 180.0 / std::numbers::pi;
    return axisAngleRotation(Vec3::UnitY(), tilt) * axisAngleRotation(Vec3::UnitZ(), -45.0);
  }
  throw InputError(file, line, key,
                   "unknown orientation preset '" + std::string(name) + "'; allowed: x45, y45, corner");
}

} // namespace pdamp
