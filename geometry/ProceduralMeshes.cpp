#include "geometry/ProceduralMeshes.h"

#include "core/Errors.h"
#include "geometry/MeshTopology.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace pdamp {

namespace {

// i-th of n + 1 grid coordinates from -half to +half, with both ends exact (shared by adjacent faces).
double gridCoordinate(int i, int n, double half) {
  if (i == 0) return -half;
  if (i == n) return half;
  return -half + 2.0 * half * static_cast<double>(i) / static_cast<double>(n);
}

} // namespace

TriangleMesh makeBox(const Vec3& size, int divisions) {
  if (!(size.array() > 0).all() || !size.allFinite())
    throw InputError("box mesh: every edge length must be positive and finite");
  if (divisions < 1)
    throw InputError("box mesh: divisions must be at least 1, got " + std::to_string(divisions));
  const Vec3 half = 0.5 * size;
  const int n = divisions;
  std::vector<Vec3> verts;
  std::vector<TriangleMesh::Triangle> tris;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const int base = static_cast<int>(verts.size());
      for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
          Vec3 p;
          p[axis] = side == 0 ? -half[axis] : half[axis];
          p[u] = gridCoordinate(i, n, half[u]);
          p[v] = gridCoordinate(j, n, half[v]);
          verts.push_back(p);
        }
      }
      auto at = [&](int i, int j) { return base + j * (n + 1) + i; };
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          // Wound with normal u x v = +axis; the wall at +half must face -axis (into the box).
          TriangleMesh::Triangle t1{at(i, j), at(i + 1, j), at(i + 1, j + 1)};
          TriangleMesh::Triangle t2{at(i, j), at(i + 1, j + 1), at(i, j + 1)};
          if (side == 1) {
            std::swap(t1[1], t1[2]);
            std::swap(t2[1], t2[2]);
          }
          tris.push_back(t1);
          tris.push_back(t2);
        }
      }
    }
  }
  // The faces' shared border vertices are bitwise equal; weld them (a tolerance far below any grid step).
  return weldVertices(TriangleMesh(std::move(verts), std::move(tris)), 1e-12).mesh;
}

TriangleMesh makeCylinder(double radius, double height, int segments, int heightSegments) {
  if (!(radius > 0) || !(height > 0) || !std::isfinite(radius) || !std::isfinite(height))
    throw InputError("cylinder mesh: radius and height must be positive and finite");
  if (segments < 3)
    throw InputError("cylinder mesh: segments must be at least 3, got " + std::to_string(segments));
  if (heightSegments < 1)
    throw InputError("cylinder mesh: heightSegments must be at least 1, got " +
                     std::to_string(heightSegments));
  const int s = segments, rings = heightSegments + 1;
  std::vector<Vec3> verts;
  for (int j = 0; j < rings; ++j) {
    const double z = gridCoordinate(j, heightSegments, 0.5 * height);
    for (int i = 0; i < s; ++i) {
      const double phi = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(s);
      verts.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
    }
  }
  const int bottomCentre = static_cast<int>(verts.size());
  verts.emplace_back(0.0, 0.0, -0.5 * height);
  const int topCentre = static_cast<int>(verts.size());
  verts.emplace_back(0.0, 0.0, 0.5 * height);
  auto at = [&](int i, int j) { return j * s + (i % s); };
  std::vector<TriangleMesh::Triangle> tris;
  for (int j = 0; j + 1 < rings; ++j) {
    for (int i = 0; i < s; ++i) { // side faces the axis
      tris.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
      tris.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
    }
  }
  for (int i = 0; i < s; ++i) {
    tris.push_back({bottomCentre, at(i, 0), at(i + 1, 0)});              // faces +z
    tris.push_back({topCentre, at(i + 1, rings - 1), at(i, rings - 1)}); // faces -z
  }
  return TriangleMesh(std::move(verts), std::move(tris));
}

} // namespace pdamp
