#pragma once
// Candidate triangles of a mesh wall for each sphere: the container's triangles in a Bullet
// btBvhTriangleMeshShape over a zero-copy btTriangleIndexVertexArray (docs/architecture.md, "Mesh wall
// query"), queried per sphere, in the container frame, with the sphere's box fattened by the skin s, and
// filtered by the exact distance in double. No Bullet type appears here.
//
// Laziness: a sphere's list is the set of triangles within r + s of its centre at its last query (plus a
// rounding guard of 1e-9 of the mesh's bounding-box diagonal), and it is requeried only when the centre has
// moved more than s/2 from there, relative to the container. So after refresh(i, x) every triangle within r
// of x is listed: it is within r + s/2 of the query point.
//
// The mesh is referenced, not copied: it must outlive the query and not change.
#include "core/Vec3.h"
#include "geometry/TriangleMesh.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace pdamp {

class MeshWallQuery {
public:
  // radii: one per sphere (copied); skin s > 0. Throws InputError for an empty mesh, a non-positive or
  // non-finite radius or skin.
  MeshWallQuery(const TriangleMesh& mesh, std::span<const double> radii, double skin);
  ~MeshWallQuery();
  MeshWallQuery(MeshWallQuery&&) noexcept;
  MeshWallQuery& operator=(MeshWallQuery&&) noexcept;
  MeshWallQuery(const MeshWallQuery&) = delete;
  MeshWallQuery& operator=(const MeshWallQuery&) = delete;

  // Brings sphere i's list up to date for its centre x (container frame). Returns true if it requeried
  // (the first call for a sphere always does). Throws NumericalError for a non-finite centre.
  bool refresh(int sphere, const Vec3& centre);
  // refresh() for every sphere; returns how many requeried. InputError if centres.size() != size().
  int update(std::span<const Vec3> centres);

  // Sphere i's candidate triangles, sorted by index, valid until its next requery.
  std::span<const int> candidates(int sphere) const;

  // All triangles within `reach` of p (plus the rounding guard), sorted: one BVH query, no caching.
  void query(const Vec3& p, double reach, std::vector<int>& out) const;
  // Reference: the same by testing every triangle.
  static std::vector<int> bruteForce(const TriangleMesh& mesh, const Vec3& p, double reach);

  int size() const;
  double skin() const;
  double roundingGuard() const;
  std::int64_t queries() const; // BVH queries made by refresh (one per requery)

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace pdamp
