#pragma once
// Welding, adjacency, the closed-surface checks, orientation, and edge/vertex ownership of a triangle mesh
// (docs/architecture.md, "Mesh walls"; docs/meshes.md has the rules in prose).
//
// Ownership is what lets the narrowphase (SphereTriangleContact) count every wall contact exactly once:
//   - a face belongs to its triangle;
//   - a convex edge, a boundary edge (open mesh) and a non-manifold edge belong to exactly one of their
//     triangles (the lowest index), which alone reports contacts on it;
//   - a flat edge (neighbours coplanar within flatAngle) has no owner: the faces on either side cover it, and
//     their tie exactly on the edge is merged by the narrowphase;
//   - a concave edge has no owner either: its Voronoi region on the particle side is empty (a sphere in the
//     crease touches each wall in its face), so a concave edge gives one contact per wall;
//   - a vertex with at least one convex, boundary or non-manifold edge belongs to its lowest-index triangle;
//     a vertex whose edges are all flat or concave has none, for the same reasons.
// Convex and concave are seen from the side the normals point to (the particles' side), so ownership is
// meaningful only for a consistently oriented mesh.
#include "core/Vec3.h"
#include "geometry/TriangleMesh.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace pdamp {

enum class EdgeKind : std::uint8_t { Flat, Convex, Concave, Boundary, NonManifold };

struct MeshEdge {
  int v0 = -1, v1 = -1;            // vertex indices, v0 < v1
  std::array<int, 2> tri{-1, -1};  // the first two triangles using the edge (tri[0] < tri[1]), -1 if none
  std::array<int, 2> slot{-1, -1}; // the edge's slot k in each: edge k runs from corner k to corner k + 1
  int useCount = 0;                // triangles using the edge: 2 in a closed manifold surface
  bool consistent = true;          // two uses that run in opposite directions (or fewer than two uses)
  EdgeKind kind = EdgeKind::Boundary;
  int owner = -1; // the triangle that reports contacts on this edge; -1 if none
};

struct TopologyOptions {
  // Neighbours whose unit normals differ by at most this angle [rad] are coplanar (the edge is flat).
  // 1e-4 is well above float32 rounding of CAD exports (about 1e-7) and well below any designed crease
  // (a 500-segment cylinder has 1.3e-2).
  double flatAngle = 1e-4;
  // Region boundaries are widened by this fraction of the bounding-box diagonal, so no contact is lost to
  // rounding; the duplicates it creates at ties are merged (SphereTriangleContact).
  double featureTolerance = 1e-10;
};

class MeshTopology {
public:
  // Per triangle: what the narrowphase needs in one place.
  struct TriangleFrame {
    Vec3 normal = Vec3::Zero();       // unit; zero for a degenerate triangle
    std::array<Vec3, 3> edgeNormal{}; // unit, in the plane, perpendicular to edge k, into the triangle
    std::uint16_t flags = 0;          // kOwnsEdge << k, kOwnsVertex << k, kFlatEdge << k
  };
  static constexpr std::uint16_t kOwnsEdge = 1;   // bits 0-2
  static constexpr std::uint16_t kOwnsVertex = 8; // bits 3-5
  static constexpr std::uint16_t kFlatEdge = 64;  // bits 6-8

  explicit MeshTopology(const TriangleMesh& mesh, const TopologyOptions& options = {});

  int vertexCount() const { return vertexCount_; }
  int triangleCount() const { return static_cast<int>(frames_.size()); }
  int edgeCount() const { return static_cast<int>(edges_.size()); }
  std::span<const MeshEdge> edges() const { return edges_; }
  const MeshEdge& edge(int e) const { return edges_[e]; }
  // Edge k of triangle t (from corner k to corner k + 1).
  int triangleEdge(int t, int k) const { return triangleEdges_[3 * t + k]; }
  // The triangle across edge k of t; -1 at a boundary or non-manifold edge.
  int neighbour(int t, int k) const;
  // Vertices joined to v by an edge, and triangles using v, in increasing order.
  std::span<const int> vertexNeighbours(int v) const;
  std::span<const int> vertexTriangles(int v) const;

  // Closed-surface checks.
  int boundaryEdgeCount() const { return boundaryEdges_; }
  int nonManifoldEdgeCount() const { return nonManifoldEdges_; }
  bool isWatertight() const { return boundaryEdges_ == 0 && nonManifoldEdges_ == 0; }
  int inconsistentEdgeCount() const { return inconsistentEdges_; }
  bool isConsistentlyOriented() const { return inconsistentEdges_ == 0; }

  // Connected components (through shared edges) and coplanar patches (through flat edges), numbered in
  // order of their lowest triangle.
  int componentCount() const { return componentCount_; }
  int componentOf(int t) const { return component_[t]; }
  int patchCount() const { return patchCount_; }
  int patchOf(int t) const { return patch_[t]; }

  // Ownership (see the header comment).
  int edgeOwner(int e) const { return edges_[e].owner; }
  int vertexOwner(int v) const { return vertexOwner_[v]; }
  bool ownsEdge(int t, int k) const { return (frames_[t].flags & (kOwnsEdge << k)) != 0; }
  bool ownsVertex(int t, int k) const { return (frames_[t].flags & (kOwnsVertex << k)) != 0; }
  bool edgeIsFlat(int t, int k) const { return (frames_[t].flags & (kFlatEdge << k)) != 0; }

  const TriangleFrame& frame(int t) const { return frames_[t]; }
  double lengthTolerance() const { return lengthTolerance_; } // featureTolerance x bounding-box diagonal [m]
  double flatAngle() const { return flatAngle_; }

private:
  int vertexCount_ = 0;
  std::vector<MeshEdge> edges_;
  std::vector<int> triangleEdges_; // 3 per triangle
  std::vector<TriangleFrame> frames_;
  std::vector<int> vertexOwner_;
  std::vector<int> neighbourStart_, neighbourList_; // CSR: vertex -> vertices
  std::vector<int> vtStart_, vtList_;               // CSR: vertex -> triangles
  std::vector<int> component_, patch_;
  int componentCount_ = 0, patchCount_ = 0;
  int boundaryEdges_ = 0, nonManifoldEdges_ = 0, inconsistentEdges_ = 0;
  double lengthTolerance_ = 0;
  double flatAngle_ = 0;
};

// Merges vertices closer than relativeTolerance x the bounding-box diagonal (in double, first vertex wins, in
// input order), then drops degenerate triangles: those left with a repeated vertex or whose height over
// their longest edge is at most that tolerance (three collinear points), and the vertices no triangle uses.
struct WeldResult {
  TriangleMesh mesh;
  double tolerance = 0;      // the absolute weld tolerance used [length units of the mesh]
  int mergedVertices = 0;    // used input vertices merged into another
  int droppedDegenerate = 0; // degenerate triangles removed
};
WeldResult weldVertices(const TriangleMesh& mesh, double relativeTolerance = 1e-6);

// Makes the winding consistent inside each connected component by propagation across manifold edges,
// flipping the minority of each component (the cavity rule below then sets the side). Leaves the mesh
// unchanged and returns orientable = false if some component cannot be oriented (a contradiction around a
// loop: a non-orientable or self-overlapping surface). `topology` must be the topology of `mesh`.
struct OrientationFix {
  bool orientable = true;
  int flippedTriangles = 0;
};
OrientationFix makeOrientationConsistent(TriangleMesh& mesh, const MeshTopology& topology);

// pdamp's cavity rule for a closed, consistently oriented mesh: each component's normals must point into
// the particles' region. A component nested inside an even number of others (the outer wall) must face into
// its own enclosed volume (signed volume < 0); one nested in an odd number (an insert inside the cavity)
// must face out of it (signed volume > 0). Nesting is decided by the generalised winding number. Flips
// whole components that break the rule and returns their ids (componentOf numbering).
std::vector<int> orientIntoCavity(TriangleMesh& mesh, const MeshTopology& topology);
// For each component (componentOf numbering), how many other components enclose it, tested at the centroid
// of its largest triangle. Costs one bounding-box test per pair of components plus a winding number only
// where a box holds the probe.
std::vector<int> nestingDepths(const TriangleMesh& mesh, const MeshTopology& topology);

// Generalised winding number of the closed triangles `triangles` of `mesh` about point p: +-1 inside, 0
// outside (sign + when the normals point outwards). Van Oosterom & Strackee's solid angle per triangle.
double windingNumber(const TriangleMesh& mesh, std::span<const int> triangles, const Vec3& p);

} // namespace pdamp
