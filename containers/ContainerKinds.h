#pragma once
// The container kinds behind makeContainer (one file each).
#include "containers/Container.h"

namespace pdamp {

std::unique_ptr<Container> makeBoxContainer(const ContainerSpec& spec, const std::string& file);
std::unique_ptr<Container> makeCylinderContainer(const ContainerSpec& spec, const std::string& file);
std::unique_ptr<Container> makeMeshContainer(const ContainerSpec& spec, const std::string& file);

// A fill region that is an axis-aligned box, with its lid on the side of the axis away from gravity.
FillRegion boxFillRegion(const BoxWalls& box, const Vec3& down);

} // namespace pdamp
