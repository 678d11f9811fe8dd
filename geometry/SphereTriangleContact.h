#pragma once
// Sphere-triangle narrowphase for mesh walls, in double, in the mesh (container) frame.
//
// closestPointOnTriangle: the closest point of a triangle to a point, and the region it lies in (Ericson,
// Real-Time Collision Detection, 5.1.5).
//
// sphereMeshContacts: the contacts of one sphere with a mesh wall, given candidate triangles (e.g. from
// MeshWallQuery) and the ownership data of MeshTopology, each wall contact counted once:
//   - face of triangle t: the centre is on the front side at plane distance h < r and projects into t;
//     overlap r - h, normal n_t, point c - h n_t;
//   - owned edge: the centre projects onto the edge's interior and lies in the edge's Voronoi wedge (outside
//     both faces' half-planes, on the front side); overlap r - |c - p|, normal (c - p)/|c - p|;
//   - owned vertex: the centre lies in the vertex's normal cone (behind every edge leaving it).
// These regions partition the particle side of the mesh; each test is widened by the topology's length
// tolerance (flat edges also by h * flatAngle), so no contact is lost to rounding, and the duplicates that
// ties create (a centre exactly over a shared flat edge, over a fan vertex, on a face/edge boundary) are
// merged: two contacts whose points lie within 4 tol + flatAngle * distance are one, and the face, then the
// deeper, then the lower triangle index is kept. A flat wall of any triangulation thus gives one contact with
// the plane's overlap and normal; a concave box edge two and a corner three (one per wall); a convex edge or
// vertex one.
#include "core/Vec3.h"
#include "geometry/MeshTopology.h"
#include "geometry/TriangleMesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace pdamp {

// Face; Edge k runs from corner k to corner k + 1 (Edge0 = ab, Edge1 = bc, Edge2 = ca); Vertex k is corner k.
enum class TriangleRegion : std::uint8_t { Face, Edge0, Edge1, Edge2, Vertex0, Vertex1, Vertex2 };

struct TrianglePoint {
  Vec3 point;
  TriangleRegion region;
};

TrianglePoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
double squaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

enum class MeshFeature : std::uint8_t { Face, Edge, Vertex };

struct MeshContact {
  int triangle = -1; // the face's triangle, or the owner of the edge or vertex
  MeshFeature feature = MeshFeature::Face;
  int featureIndex = -1; // triangle, edge or vertex index
  // History key, unique per mesh: the coplanar patch for a face (so history slides across the triangles
  // of one flat wall), patchCount + edge for an edge, patchCount + edgeCount + vertex for a vertex. Two
  // contacts share a key only if a flatAngle large enough to join a curved wall into one patch lets a sphere
  // touch that patch at two far-apart places.
  int key = -1;
  Vec3 point = Vec3::Zero();  // on the wall
  Vec3 normal = Vec3::Zero(); // unit, from the wall towards the sphere centre
  double overlap = 0;         // r - distance > 0
};

// Clears `out` and fills it with the contacts of the sphere (centre, radius) with the candidate triangles
// (any order; a triangle listed twice counts once), sorted by (key, triangle). `topology` must be that of
// `mesh`. Allocates nothing once `out` has grown to the largest contact count.
void sphereMeshContacts(const TriangleMesh& mesh, const MeshTopology& topology, const Vec3& centre,
                        double radius, std::span<const int> candidates, std::vector<MeshContact>& out);
std::vector<MeshContact> sphereMeshContacts(const TriangleMesh& mesh, const MeshTopology& topology,
                                            const Vec3& centre, double radius,
                                            std::span<const int> candidates);

} // namespace pdamp
