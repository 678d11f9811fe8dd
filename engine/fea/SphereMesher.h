#pragma once
// Graded quad mesh of a sphere's meridian half disc (docs/physics.md 8.6; the paper's CAX4R mesh, Sect.
// 3.2.3): fine at the contact pole, coarse far from it.
#include "engine/fea/AxisymmetricMesh.h"
#include "engine/fea/MeshGrading.h"

namespace pdamp {

class SphereMesher {
public:
  // Half disc r >= 0 of the given radius, centre at (0, radius), contact pole at the origin. Layout: a core
  // block around the centre and three blocks between it and the surface (bottom, side, top) meeting along
  // straight radial lines; the bottom block is graded towards the pole along the arc, all outer blocks
  // towards the surface. The top block mirrors the bottom one. The contact surface is the bottom block's arc
  // (polar angle 0-45 deg); the centre node sits at (0, radius).
  static AxisymmetricMesh build(double radius, const MeshGrading& grading);
};

} // namespace pdamp
