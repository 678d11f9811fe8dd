#pragma once
// The walls of a container in its own frame, in the cheapest form its shape allows (model no more than the
// scene needs):
//   Box:      axis-aligned boxes of analytic planes: one for a cuboid, one per compartment when horizontal
//             inserts divide it (a particle stays in the compartment it starts in, so it only ever meets
//             that compartment's six planes);
//   Cylinder: the analytic curved wall and two caps;
//   Mesh:     triangles, with Bullet's BVH for candidates and the sphere-triangle narrowphase (any
//             cavity, and every primitive when `walls: mesh` forces the mesh path).
// The container frame translates with the drive but never rotates (a rotated container is simulated in its
// own axes, with gravity and the drive rotated into them), so every wall moves with the container velocity.
#include "engine/collision/BoxWalls.h"
#include "engine/collision/CylinderWalls.h"
#include "geometry/Aabb.h"
#include "geometry/MeshTopology.h"
#include "geometry/TriangleMesh.h"

#include <memory>
#include <string>
#include <vector>

namespace pdamp {

class ContainerWalls {
public:
  enum class Kind { Box, Cylinder, Mesh };
  // Most analytic walls a particle can meet (box: 6; cylinder: 3): the size of its per-particle history.
  static constexpr int kMaxAnalyticWalls = BoxWalls::kWallCount;

  ContainerWalls(const BoxWalls& box); // NOLINT(google-explicit-constructor): a box is the common case
  // Compartments: disjoint boxes (at least one). Throws InputError if two overlap.
  static ContainerWalls compartments(std::vector<BoxWalls> boxes);
  static ContainerWalls cylinder(const CylinderWalls& c);
  // A cavity mesh in pdamp's convention (closed, normals into the cavity; geometry/MeshImport makes it so).
  static ContainerWalls mesh(std::shared_ptr<const TriangleMesh> mesh, const TopologyOptions& options = {});

  Kind kind() const { return kind_; }
  bool isMesh() const { return kind_ == Kind::Mesh; }
  const std::vector<BoxWalls>& boxes() const { return boxes_; }
  const CylinderWalls& cylinderWalls() const { return cylinder_; }
  const TriangleMesh& triangles() const { return *mesh_; }
  const MeshTopology& topology() const { return *topology_; }

  // Bounds of the cavity (container frame).
  Aabb bounds() const { return bounds_; }
  // The compartment a particle at p belongs to: the box containing p, else the nearest; 0 for other kinds.
  int compartmentOf(const Vec3& p) const;
  // Deepest overlap of a sphere with any wall (<= 0: touching none). A mesh sphere whose centre is outside
  // the cavity gets +infinity.
  double maxOverlap(const Vec3& p, double r) const;
  // Does the sphere lie inside the cavity, touching no wall?
  bool fits(const Vec3& p, double r) const { return maxOverlap(p, r) <= 1e-9 * r; }
  // Is the centre inside the cavity (mesh: by the winding number; analytic: inside some compartment)?
  bool containsCentre(const Vec3& p) const;
  // Volume available to the particles [m^3].
  double volume() const;
  std::string describe() const;

private:
  ContainerWalls() = default;
  Kind kind_ = Kind::Box;
  std::vector<BoxWalls> boxes_;
  CylinderWalls cylinder_;
  std::shared_ptr<const TriangleMesh> mesh_;
  std::shared_ptr<const MeshTopology> topology_;
  std::vector<int> allTriangles_;
  Aabb bounds_;
};

} // namespace pdamp
