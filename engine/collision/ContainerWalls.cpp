#include "engine/collision/ContainerWalls.h"

#include "engine/collision/MeshWallQuery.h"
#include "core/Errors.h"
#include "geometry/SphereTriangleContact.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace pdamp {

ContainerWalls::ContainerWalls(const BoxWalls& box) : kind_(Kind::Box), boxes_{box} {
  bounds_.extend(box.centre - box.half);
  bounds_.extend(box.centre + box.half);
}

ContainerWalls ContainerWalls::compartments(std::vector<BoxWalls> boxes) {
  if (boxes.empty()) throw InputError("a box container needs at least one compartment");
  ContainerWalls w;
  w.kind_ = Kind::Box;
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    for (std::size_t b = a + 1; b < boxes.size(); ++b) {
      // Compartments may touch (an insert of zero thickness): allow rounding of the shared face.
      const Vec3 gap = (boxes[a].centre - boxes[b].centre).cwiseAbs() - boxes[a].half - boxes[b].half;
      if (gap.maxCoeff() < -1e-12 * (boxes[a].half + boxes[b].half).maxCoeff())
        throw InputError("container compartments " + std::to_string(a) + " and " + std::to_string(b) +
                         " overlap");
    }
    w.bounds_.extend(boxes[a].centre - boxes[a].half);
    w.bounds_.extend(boxes[a].centre + boxes[a].half);
  }
  w.boxes_ = std::move(boxes);
  return w;
}

ContainerWalls ContainerWalls::cylinder(const CylinderWalls& c) {
  if (!(c.radius > 0.0) || !(c.hi > c.lo) || c.axis < 0 || c.axis > 2)
    throw InputError("a cylinder needs a positive radius, hi > lo and an axis 0, 1 or 2");
  ContainerWalls w;
  w.kind_ = Kind::Cylinder;
  w.cylinder_ = c;
  Vec3 lo = Vec3::Constant(-c.radius), hi = Vec3::Constant(c.radius);
  lo[c.axis] = c.lo;
  hi[c.axis] = c.hi;
  w.bounds_.extend(lo);
  w.bounds_.extend(hi);
  return w;
}

ContainerWalls ContainerWalls::mesh(std::shared_ptr<const TriangleMesh> mesh,
                                    const TopologyOptions& options) {
  if (!mesh || mesh->empty()) throw InputError("a mesh container needs triangles");
  ContainerWalls w;
  w.kind_ = Kind::Mesh;
  w.topology_ = std::make_shared<const MeshTopology>(*mesh, options);
  if (!w.topology_->isWatertight())
    throw InputError("a mesh container must be closed: " + std::to_string(w.topology_->boundaryEdgeCount()) +
                     " open and " + std::to_string(w.topology_->nonManifoldEdgeCount()) +
                     " non-manifold edges");
  w.bounds_ = mesh->boundingBox();
  w.allTriangles_.resize(static_cast<std::size_t>(mesh->triangleCount()));
  std::iota(w.allTriangles_.begin(), w.allTriangles_.end(), 0);
  w.mesh_ = std::move(mesh);
  return w;
}

int ContainerWalls::compartmentOf(const Vec3& p) const {
  if (kind_ != Kind::Box || boxes_.size() == 1) return 0;
  int best = 0;
  double bestGap = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    const double gap = ((p - boxes_[k].centre).cwiseAbs() - boxes_[k].half).maxCoeff();
    if (gap < bestGap) {
      bestGap = gap;
      best = static_cast<int>(k);
    }
  }
  return best;
}

bool ContainerWalls::containsCentre(const Vec3& p) const {
  switch (kind_) {
  case Kind::Box:
    for (const BoxWalls& b : boxes_)
      if (((p - b.centre).cwiseAbs() - b.half).maxCoeff() <= 0.0) return true;
    return false;
  case Kind::Cylinder:
    return cylinder_.fits(p, 0.0);
  case Kind::Mesh:
    break;
  }
  if (!bounds_.contains(p)) return false;
  // The cavity rule makes the winding number -1 in the particles' region (outer wall facing in) and 0
  // outside it or inside an insert.
  return windingNumber(*mesh_, allTriangles_, p) < -0.5;
}

double ContainerWalls::maxOverlap(const Vec3& p, double r) const {
  switch (kind_) {
  case Kind::Box: {
    const BoxWalls& b = boxes_[static_cast<std::size_t>(compartmentOf(p))];
    double o[BoxWalls::kWallCount];
    b.overlaps(p, r, o);
    return *std::max_element(o, o + BoxWalls::kWallCount);
  }
  case Kind::Cylinder: {
    double o[CylinderWalls::kWallCount];
    Vec3 n;
    cylinder_.overlaps(p, r, o, n);
    return *std::max_element(o, o + CylinderWalls::kWallCount);
  }
  case Kind::Mesh:
    break;
  }
  if (!containsCentre(p)) return std::numeric_limits<double>::infinity();
  double deepest = -std::numeric_limits<double>::infinity();
  const std::vector<int> near = MeshWallQuery::bruteForce(*mesh_, p, r);
  for (const MeshContact& c : sphereMeshContacts(*mesh_, *topology_, p, r, near))
    deepest = std::max(deepest, c.overlap);
  return near.empty() ? -r : deepest;
}

double ContainerWalls::volume() const {
  switch (kind_) {
  case Kind::Box: {
    double v = 0.0;
    for (const BoxWalls& b : boxes_) v += b.volume();
    return v;
  }
  case Kind::Cylinder:
    return cylinder_.volume();
  case Kind::Mesh:
    break;
  }
  return mesh_->cavityVolume();
}

std::string ContainerWalls::describe() const {
  char buf[200];
  switch (kind_) {
  case Kind::Box:
    if (boxes_.size() == 1) return "analytic planes of the box (no mesh needed)";
    std::snprintf(buf, sizeof buf, "analytic planes of %zu box compartments (no mesh needed)", boxes_.size());
    return buf;
  case Kind::Cylinder:
    return "analytic cylinder: curved wall and two flat caps (no tessellation)";
  case Kind::Mesh:
    break;
  }
  std::snprintf(buf, sizeof buf,
                "mesh: %d triangles in a Bullet BVH, sphere-triangle narrowphase (flat angle %.3g deg)",
                mesh_->triangleCount(), topology_->flatAngle() * 180.0 / 3.14159265358979323846);
  return buf;
}

} // namespace pdamp
