#include "geometry/TriangleMesh.h"

#include "core/Errors.h"

#include <string>
#include <utility>

namespace pdamp {

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (!vertices_[v].allFinite())
      throw InputError("triangle mesh: vertex " + std::to_string(v) + " is not finite");
  }
  const int n = vertexCount();
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (triangles_[t][k] < 0 || triangles_[t][k] >= n)
        throw InputError("triangle mesh: triangle " + std::to_string(t) + " refers to vertex " +
                         std::to_string(triangles_[t][k]) + " of " + std::to_string(n));
    }
  }
}

Vec3 TriangleMesh::areaVector(int t) const {
  const Vec3& a = corner(t, 0);
  return (corner(t, 1) - a).cross(corner(t, 2) - a);
}

Vec3 TriangleMesh::normal(int t) const {
  const Vec3 n = areaVector(t);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double TriangleMesh::area() const {
  double sum = 0;
  for (int t = 0; t < triangleCount(); ++t) sum += area(t);
  return sum;
}

double TriangleMesh::signedVolume() const {
  if (empty()) return 0.0;
  const Vec3 o = boundingBox().centre();
  double sum = 0;
  for (const Triangle& tri : triangles_) {
    const Vec3 a = vertices_[tri[0]] - o, b = vertices_[tri[1]] - o, c = vertices_[tri[2]] - o;
    sum += a.dot(b.cross(c));
  }
  return sum / 6.0;
}

Aabb TriangleMesh::boundingBox() const {
  Aabb box;
  for (const Triangle& tri : triangles_) {
    for (int v : tri) box.extend(vertices_[v]);
  }
  return box;
}

void TriangleMesh::flip() {
  for (Triangle& tri : triangles_) std::swap(tri[1], tri[2]);
}

void TriangleMesh::flipTriangle(int t) {
  std::swap(triangles_[t][1], triangles_[t][2]);
}

void TriangleMesh::transform(const Mat3& rotation, const Vec3& translation) {
  for (Vec3& v : vertices_) v = rotation * v + translation;
}

void TriangleMesh::scale(double factor) {
  for (Vec3& v : vertices_) v *= factor;
}

void TriangleMesh::translate(const Vec3& offset) {
  for (Vec3& v : vertices_) v += offset;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = vertexCount();
  vertices_.insert(vertices_.end(), other.vertices_.begin(), other.vertices_.end());
  for (const Triangle& tri : other.triangles_)
    triangles_.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
}

} // namespace pdamp
