#include "containers/Container.h"

#include "containers/ContainerKinds.h"
#include "core/Errors.h"

#include <memory>

namespace pdamp {

ContainerWalls Container::walls(WallMode mode) const {
  if (mode == WallMode::Mesh && shape() != "mesh") {
    return ContainerWalls::mesh(std::make_shared<const TriangleMesh>(surface()), surfaceTopology());
  }
  if (const std::string why = wallModeRefusal(shape(), mode); !why.empty())
    throw InputError("container.walls: " + why);
  return naturalWalls();
}

std::string wallModeRefusal(const std::string& shape, WallMode mode) {
  if (mode == WallMode::Analytic && shape == "mesh")
    return "a mesh container has no analytic walls; allowed here: auto, mesh";
  return "";
}

void fillAxisFor(const Vec3& down, int& axis, double& downSign) {
  axis = 2;
  downSign = -1.0;
  if (down.norm() > 0.0) {
    down.cwiseAbs().maxCoeff(&axis);
    downSign = down[axis] < 0.0 ? -1.0 : 1.0;
  }
}

FillRegion boxFillRegion(const BoxWalls& box, const Vec3& down) {
  FillRegion r{box, 2, -1.0, 0.0, 0.0, {}};
  fillAxisFor(down, r.axis, r.downSign);
  const int a = r.axis;
  r.floor = box.centre[a] + r.downSign * box.half[a];
  r.lid = box.centre[a] - r.downSign * box.half[a];
  const double floor = r.floor;
  r.withLid = [box, a, floor](double lidAt) {
    BoxWalls b = box;
    b.half[a] = 0.5 * std::abs(lidAt - floor);
    b.centre[a] = 0.5 * (lidAt + floor);
    return ContainerWalls(b);
  };
  return r;
}

std::unique_ptr<Container> makeContainer(const ContainerSpec& spec, const std::string& file) {
  if (spec.shape == "cylinder") return makeCylinderContainer(spec, file);
  if (spec.shape == "mesh") return makeMeshContainer(spec, file);
  return makeBoxContainer(spec, file);
}

} // namespace pdamp
