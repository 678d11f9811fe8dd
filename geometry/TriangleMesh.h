#pragma once
// An indexed triangle mesh in double precision: vertices and triangles (three vertex indices each). The
// orientation of a triangle (a, b, c) is its winding: its normal is (b - a) x (c - a) / |...|.
//
// pdamp's convention for container walls: every normal points INTO the cavity, towards the particles
// (docs/meshes.md). The outer surface of a cavity therefore faces inwards, and the surface of a solid insert
// inside the cavity (a layer plate) faces out of the insert. MeshImport turns files into this convention.
#include "core/Vec3.h"
#include "geometry/Aabb.h"

#include <array>
#include <span>
#include <vector>

namespace pdamp {

class TriangleMesh {
public:
  using Triangle = std::array<int, 3>; // vertex indices, counter-clockwise seen from the normal side

  TriangleMesh() = default;
  // Throws InputError if an index is outside [0, vertices.size()) or a vertex is not finite.
  TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles);

  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  int triangleCount() const { return static_cast<int>(triangles_.size()); }
  bool empty() const { return triangles_.empty(); }
  std::span<const Vec3> vertices() const { return vertices_; }
  std::span<const Triangle> triangles() const { return triangles_; }
  const Vec3& vertex(int v) const { return vertices_[v]; }
  const Triangle& triangle(int t) const { return triangles_[t]; }
  // Corner k (0, 1, 2) of triangle t.
  const Vec3& corner(int t, int k) const { return vertices_[triangles_[t][k]]; }

  // (b - a) x (c - a): twice the area, along the normal.
  Vec3 areaVector(int t) const;
  // Unit normal; zero for a degenerate (zero-area) triangle.
  Vec3 normal(int t) const;
  double area(int t) const { return 0.5 * areaVector(t).norm(); }
  double area() const; // total surface area

  // Volume by the divergence theorem, V = 1/6 sum (a . (b x c)), with the coordinates taken relative to the
  // bounding-box centre (exact for a closed mesh, and free of the cancellation large offsets cause).
  // Positive when the normals point out of the enclosed region (the usual solid/CAD convention), so negative
  // for a pdamp cavity mesh. Meaningful only for a closed, consistently oriented mesh.
  double signedVolume() const;
  // The volume available to the particles of a pdamp cavity mesh (normals into the cavity): -signedVolume().
  // For a cavity with inserts it is the outer volume minus the inserts'.
  double cavityVolume() const { return -signedVolume(); }

  Aabb boundingBox() const;

  // Reverses the winding (and so the normal) of every triangle, or of one.
  void flip();
  void flipTriangle(int t);
  // x -> rotation * x + translation for every vertex.
  void transform(const Mat3& rotation, const Vec3& translation);
  void scale(double factor);
  void translate(const Vec3& offset);
  // Adds the vertices and triangles of another mesh (as a separate part; nothing is welded).
  void append(const TriangleMesh& other);

private:
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
};

} // namespace pdamp
