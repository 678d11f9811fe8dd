#pragma once
// Graded quad mesh of the paper's wall: a cylinder whose diameter and length equal the sphere's diameter,
// outer contour clamped (Sect. 3.2.3; docs/physics.md 8.5).
#include "engine/fea/AxisymmetricMesh.h"
#include "engine/fea/MeshGrading.h"

namespace pdamp {

class CylinderMesher {
public:
  // Rectangle 0 <= r <= radius, -length <= z <= 0; the impacted face is z = 0 (the contact surface, ordered
  // from the axis). Sizes graded from the impact point (r, z) = (0, 0) in both directions with the sphere's
  // grading; the lateral face r = radius and the far face z = -length are clamped.
  static AxisymmetricMesh build(double radius, double length, double sphereRadius,
                                const MeshGrading& grading);
};

} // namespace pdamp
