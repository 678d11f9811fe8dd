#pragma once
// Procedural container meshes, centred on the origin (the container frame of engine/collision/BoxWalls.h),
// closed and welded, with every normal pointing into the cavity.
#include "core/Vec3.h"
#include "geometry/TriangleMesh.h"

namespace pdamp {

// A box with inner edge lengths `size` along x, y, z; each face is a divisions x divisions grid of squares
// split into two triangles each (12 divisions^2 triangles, 6 divisions^2 + 2 vertices).
// Throws InputError for a non-positive size or divisions < 1.
TriangleMesh makeBox(const Vec3& size, int divisions = 1);

// A cylinder along z with inner radius and height, its circles approximated by `segments` vertices on the
// true radius, the side split into heightSegments rings, each cap a fan around its centre
// (2 segments (heightSegments + 1) triangles). Throws InputError for a non-positive radius or height,
// segments < 3 or heightSegments < 1.
TriangleMesh makeCylinder(double radius, double height, int segments, int heightSegments = 1);

} // namespace pdamp
