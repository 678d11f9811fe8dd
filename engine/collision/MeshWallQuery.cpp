#include "engine/collision/MeshWallQuery.h"

#include "core/Errors.h"
#include "geometry/SphereTriangleContact.h"

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pdamp {

namespace {

// Zero copy: Bullet reads our vertex and index arrays in place.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(TriangleMesh::Triangle) == 3 * sizeof(int), "a triangle must be three packed ints");
static_assert(sizeof(btScalar) == sizeof(double),
              "pdamp needs Bullet's double-precision build (bullet-float64)");

btVector3 toBt(const Vec3& v) {
  return btVector3(v.x(), v.y(), v.z());
}

// Bullet reports every triangle whose (quantised, conservatively rounded) box overlaps the query box.
struct Collector final : public btTriangleCallback {
  std::vector<int>* out = nullptr;
  void processTriangle(btVector3* /*triangle*/, int /*partId*/, int triangleIndex) override {
    out->push_back(triangleIndex);
  }
};

} // namespace

struct MeshWallQuery::Impl {
  const TriangleMesh* mesh = nullptr;
  std::vector<double> radii;
  double skin = 0;
  double guard = 0;
  double triggerSq = 0;
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  std::vector<Vec3> ref;
  std::vector<char> valid;
  std::vector<std::vector<int>> lists;
  std::int64_t queries = 0;

  void run(const Vec3& p, double reach, std::vector<int>& out) const {
    out.clear();
    const double fat = reach + guard;
    Collector collector;
    collector.out = &out;
    shape->processAllTriangles(&collector, toBt(p - Vec3::Constant(fat)), toBt(p + Vec3::Constant(fat)));
    // Exact filter in double; Bullet's order is not ours to keep.
    const double cutSq = fat * fat;
    std::size_t kept = 0;
    for (int t : out) {
      if (squaredDistanceToTriangle(p, mesh->corner(t, 0), mesh->corner(t, 1), mesh->corner(t, 2)) < cutSq)
        out[kept++] = t;
    }
    out.resize(kept);
    std::sort(out.begin(), out.end());
  }
};

MeshWallQuery::MeshWallQuery(const TriangleMesh& mesh, std::span<const double> radii, double skin)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (mesh.empty()) throw InputError("mesh wall query: the mesh has no triangles");
  if (!(skin > 0) || !std::isfinite(skin))
    throw InputError("mesh wall query: the skin must be positive and finite, got " + std::to_string(skin));
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!(radii[i] > 0) || !std::isfinite(radii[i]))
      throw InputError("mesh wall query: sphere " + std::to_string(i) + " has radius " +
                       std::to_string(radii[i]) + "; radii must be positive and finite");
  }
  m.mesh = &mesh;
  m.radii.assign(radii.begin(), radii.end());
  m.skin = skin;
  m.triggerSq = 0.25 * skin * skin;
  m.guard = 1e-9 * mesh.boundingBox().diagonal();

  btIndexedMesh part;
  part.m_numTriangles = mesh.triangleCount();
  part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(mesh.triangles().data());
  part.m_triangleIndexStride = static_cast<int>(sizeof(TriangleMesh::Triangle));
  part.m_numVertices = mesh.vertexCount();
  part.m_vertexBase = reinterpret_cast<const unsigned char*>(mesh.vertices().data());
  part.m_vertexStride = static_cast<int>(sizeof(Vec3));
  part.m_vertexType = PHY_DOUBLE;
  m.array = std::make_unique<btTriangleIndexVertexArray>();
  m.array->addIndexedMesh(part, PHY_INTEGER);
  m.shape = std::make_unique<btBvhTriangleMeshShape>(m.array.get(), /*useQuantizedAabbCompression=*/true,
                                                     /*buildBvh=*/true);
  m.ref.assign(radii.size(), Vec3::Zero());
  m.valid.assign(radii.size(), 0);
  m.lists.resize(radii.size());
}

MeshWallQuery::~MeshWallQuery() = default;
MeshWallQuery::MeshWallQuery(MeshWallQuery&&) noexcept = default;
MeshWallQuery& MeshWallQuery::operator=(MeshWallQuery&&) noexcept = default;

bool MeshWallQuery::refresh(int sphere, const Vec3& centre) {
  Impl& m = *impl_;
  if (!centre.allFinite())
    throw NumericalError("mesh wall query: sphere " + std::to_string(sphere) +
                         " has a non-finite centre (try a smaller time step)");
  if (m.valid[sphere] && (centre - m.ref[sphere]).squaredNorm() <= m.triggerSq) return false;
  m.run(centre, m.radii[sphere] + m.skin, m.lists[sphere]);
  m.ref[sphere] = centre;
  m.valid[sphere] = 1;
  ++m.queries;
  return true;
}

int MeshWallQuery::update(std::span<const Vec3> centres) {
  if (centres.size() != impl_->radii.size())
    throw InputError("mesh wall query: update() got " + std::to_string(centres.size()) + " centres for " +
                     std::to_string(impl_->radii.size()) + " spheres");
  int requeried = 0;
  for (std::size_t i = 0; i < centres.size(); ++i)
    requeried += refresh(static_cast<int>(i), centres[i]) ? 1 : 0;
  return requeried;
}

std::span<const int> MeshWallQuery::candidates(int sphere) const {
  return impl_->lists[sphere];
}

void MeshWallQuery::query(const Vec3& p, double reach, std::vector<int>& out) const {
  impl_->run(p, reach, out);
}

std::vector<int> MeshWallQuery::bruteForce(const TriangleMesh& mesh, const Vec3& p, double reach) {
  std::vector<int> out;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    if (squaredDistanceToTriangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)) < reach * reach)
      out.push_back(t);
  }
  return out;
}

int MeshWallQuery::size() const {
  return static_cast<int>(impl_->radii.size());
}
double MeshWallQuery::skin() const {
  return impl_->skin;
}
double MeshWallQuery::roundingGuard() const {
  return impl_->guard;
}
std::int64_t MeshWallQuery::queries() const {
  return impl_->queries;
}

} // namespace pdamp
