#include "geometry/MeshTopology.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <unordered_map>

namespace pdamp {

namespace {

// Union-find with path halving; find() returns the smallest member's root after compress().
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b); // root = smallest index
  }
  // Labels 0, 1, ... in order of each set's smallest member; returns the number of sets.
  int label(std::vector<int>& out) {
    const int n = static_cast<int>(parent.size());
    out.assign(parent.size(), -1);
    int count = 0;
    for (int i = 0; i < n; ++i) {
      const int root = find(i);
      if (out[root] < 0) out[root] = count++;
      out[i] = out[root];
    }
    return count;
  }
};

struct EdgeUse {
  int a, b; // a < b
  int t, k;
};

bool isOwnerKind(EdgeKind kind) {
  return kind == EdgeKind::Convex || kind == EdgeKind::Boundary || kind == EdgeKind::NonManifold;
}

} // namespace

MeshTopology::MeshTopology(const TriangleMesh& mesh, const TopologyOptions& options)
    : vertexCount_(mesh.vertexCount()), flatAngle_(options.flatAngle) {
  const int nt = mesh.triangleCount();
  const int nv = mesh.vertexCount();
  const double diag = mesh.boundingBox().diagonal();
  lengthTolerance_ = options.featureTolerance * (diag > 0 ? diag : 1.0);

  // Frames: unit normal and inward in-plane edge normals.
  frames_.resize(static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    TriangleFrame& f = frames_[t];
    f.normal = mesh.normal(t);
    for (int k = 0; k < 3; ++k) {
      const Vec3 along = mesh.corner(t, (k + 1) % 3) - mesh.corner(t, k);
      const Vec3 m = f.normal.cross(along);
      const double len = m.norm();
      f.edgeNormal[k] = len > 0 ? Vec3(m / len) : Vec3::Zero();
    }
  }

  // Edges: sort the 3 nt uses by (a, b, t, k) and group.
  std::vector<EdgeUse> uses;
  uses.reserve(3 * static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int p = mesh.triangle(t)[k], q = mesh.triangle(t)[(k + 1) % 3];
      uses.push_back({std::min(p, q), std::max(p, q), t, k});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    if (x.t != y.t) return x.t < y.t;
    return x.k < y.k;
  });
  triangleEdges_.assign(3 * static_cast<std::size_t>(nt), -1);
  const double cosFlat = std::cos(options.flatAngle);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    MeshEdge e;
    e.v0 = uses[i].a;
    e.v1 = uses[i].b;
    e.useCount = static_cast<int>(j - i);
    for (std::size_t u = i; u < j && u < i + 2; ++u) {
      e.tri[u - i] = uses[u].t;
      e.slot[u - i] = uses[u].k;
    }
    const int id = static_cast<int>(edges_.size());
    for (std::size_t u = i; u < j; ++u) triangleEdges_[3 * uses[u].t + uses[u].k] = id;
    if (e.useCount == 1) {
      e.kind = EdgeKind::Boundary;
      ++boundaryEdges_;
    } else if (e.useCount > 2) {
      e.kind = EdgeKind::NonManifold;
      ++nonManifoldEdges_;
    } else {
      const int A = e.tri[0], B = e.tri[1];
      const bool forwardA = mesh.triangle(A)[e.slot[0]] == e.v0;
      const bool forwardB = mesh.triangle(B)[e.slot[1]] == e.v0;
      e.consistent = forwardA != forwardB;
      if (!e.consistent) ++inconsistentEdges_;
      const TriangleFrame& fa = frames_[A];
      const TriangleFrame& fb = frames_[B];
      if (fa.normal.isZero() || fb.normal.isZero() || fa.normal.dot(fb.normal) >= cosFlat) {
        e.kind = EdgeKind::Flat;
      } else {
        // B bends towards A's front side (and A towards B's) in a concave crease.
        const double s = fa.normal.dot(fb.edgeNormal[e.slot[1]]) + fb.normal.dot(fa.edgeNormal[e.slot[0]]);
        e.kind = s > 0 ? EdgeKind::Concave : EdgeKind::Convex;
      }
    }
    if (isOwnerKind(e.kind)) e.owner = e.tri[0];
    edges_.push_back(e);
    i = j;
  }

  // Vertex -> vertices and vertex -> triangles (CSR), and vertex owners.
  std::vector<int> degree(static_cast<std::size_t>(nv) + 1, 0);
  for (const MeshEdge& e : edges_) {
    if (e.v0 == e.v1) continue;
    ++degree[e.v0 + 1];
    ++degree[e.v1 + 1];
  }
  neighbourStart_.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (int v = 0; v < nv; ++v) neighbourStart_[v + 1] = neighbourStart_[v] + degree[v + 1];
  neighbourList_.assign(static_cast<std::size_t>(neighbourStart_[nv]), -1);
  {
    std::vector<int> fill(neighbourStart_.begin(), neighbourStart_.end() - 1);
    for (const MeshEdge& e : edges_) {
      if (e.v0 == e.v1) continue;
      neighbourList_[fill[e.v0]++] = e.v1;
      neighbourList_[fill[e.v1]++] = e.v0;
    }
    for (int v = 0; v < nv; ++v)
      std::sort(neighbourList_.begin() + neighbourStart_[v], neighbourList_.begin() + neighbourStart_[v + 1]);
  }
  vtStart_.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) ++vtStart_[mesh.triangle(t)[k] + 1];
  }
  for (int v = 0; v < nv; ++v) vtStart_[v + 1] += vtStart_[v];
  vtList_.assign(static_cast<std::size_t>(vtStart_[nv]), -1);
  {
    std::vector<int> fill(vtStart_.begin(), vtStart_.end() - 1);
    for (int t = 0; t < nt; ++t) {
      for (int k = 0; k < 3; ++k) vtList_[fill[mesh.triangle(t)[k]]++] = t; // increasing t
    }
  }
  vertexOwner_.assign(static_cast<std::size_t>(nv), -1);
  for (const MeshEdge& e : edges_) {
    if (!isOwnerKind(e.kind)) continue;
    for (int v : {e.v0, e.v1}) {
      if (vtStart_[v + 1] > vtStart_[v]) vertexOwner_[v] = vtList_[vtStart_[v]]; // lowest triangle
    }
  }

  // Flags per triangle.
  for (int t = 0; t < nt; ++t) {
    TriangleFrame& f = frames_[t];
    for (int k = 0; k < 3; ++k) {
      const MeshEdge& e = edges_[triangleEdge(t, k)];
      if (e.owner == t) f.flags |= static_cast<std::uint16_t>(kOwnsEdge << k);
      if (e.kind == EdgeKind::Flat) f.flags |= static_cast<std::uint16_t>(kFlatEdge << k);
      const int v = mesh.triangle(t)[k];
      // A triangle with a repeated vertex owns it at its first corner only.
      const bool firstCorner = k == 0 || (mesh.triangle(t)[0] != v && (k == 1 || mesh.triangle(t)[1] != v));
      if (vertexOwner_[v] == t && firstCorner) f.flags |= static_cast<std::uint16_t>(kOwnsVertex << k);
    }
  }

  // Components through any shared edge; patches through flat edges.
  DisjointSets comp(nt), flat(nt);
  for (int e = 0; e < edgeCount(); ++e) {
    const MeshEdge& me = edges_[e];
    if (me.useCount < 2) continue;
    comp.unite(me.tri[0], me.tri[1]);
    if (me.kind == EdgeKind::Flat) flat.unite(me.tri[0], me.tri[1]);
  }
  // Uses beyond the first two of a non-manifold edge join the component too.
  for (std::size_t i = 0; i + 1 < uses.size(); ++i) {
    if (uses[i].a == uses[i + 1].a && uses[i].b == uses[i + 1].b) comp.unite(uses[i].t, uses[i + 1].t);
  }
  componentCount_ = comp.label(component_);
  patchCount_ = flat.label(patch_);
}

int MeshTopology::neighbour(int t, int k) const {
  const MeshEdge& e = edges_[triangleEdge(t, k)];
  if (e.useCount != 2) return -1;
  return e.tri[0] == t ? e.tri[1] : e.tri[0];
}

std::span<const int> MeshTopology::vertexNeighbours(int v) const {
  return std::span<const int>(neighbourList_)
      .subspan(neighbourStart_[v], neighbourStart_[v + 1] - neighbourStart_[v]);
}

std::span<const int> MeshTopology::vertexTriangles(int v) const {
  return std::span<const int>(vtList_).subspan(vtStart_[v], vtStart_[v + 1] - vtStart_[v]);
}

// ---------------------------------------------------------------------------------------------- welding

WeldResult weldVertices(const TriangleMesh& mesh, double relativeTolerance) {
  WeldResult out;
  const Aabb box = mesh.boundingBox();
  const double tol = relativeTolerance * box.diagonal();
  out.tolerance = tol;
  const int nv = mesh.vertexCount();

  std::vector<char> used(static_cast<std::size_t>(nv), 0);
  for (const auto& tri : mesh.triangles()) {
    for (int v : tri) used[v] = 1;
  }

  // Grid of cell size tol (at least a tiny positive size): a vertex's match lies in one of the 27 cells
  // around its own. Representatives are the first vertex (in input order) of each cluster.
  const double cell = tol > 0 ? tol : std::max(1e-300, 1e-15 * box.diagonal());
  struct KeyHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
      std::uint64_t h = 1469598103934665603ull;
      for (std::int64_t x : k) h = (h ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, KeyHash> grid;
  std::vector<int> rep(static_cast<std::size_t>(nv), -1);
  const double tolSq = tol * tol;
  auto cellOf = [&](const Vec3& p) {
    const Vec3 q = (p - box.lower) / cell;
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(q.x())),
                                       static_cast<std::int64_t>(std::floor(q.y())),
                                       static_cast<std::int64_t>(std::floor(q.z()))};
  };
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    const Vec3& p = mesh.vertex(v);
    const auto key = cellOf(p);
    int best = -1;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == grid.end()) continue;
          for (int r : it->second) {
            if ((mesh.vertex(r) - p).squaredNorm() <= tolSq && (best < 0 || r < best)) best = r;
          }
        }
      }
    }
    if (best >= 0) {
      rep[v] = best;
      ++out.mergedVertices;
    } else {
      rep[v] = v;
      grid[key].push_back(v);
    }
  }

  // New numbering: representatives that a kept triangle uses, in input order.
  std::vector<TriangleMesh::Triangle> tris;
  tris.reserve(mesh.triangles().size());
  for (const auto& tri : mesh.triangles()) {
    const TriangleMesh::Triangle r{rep[tri[0]], rep[tri[1]], rep[tri[2]]};
    bool degenerate = r[0] == r[1] || r[1] == r[2] || r[2] == r[0];
    if (!degenerate) {
      const Vec3 &a = mesh.vertex(r[0]), &b = mesh.vertex(r[1]), &c = mesh.vertex(r[2]);
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      const double twiceArea = (b - a).cross(c - a).norm();
      degenerate = twiceArea <= tol * longest; // height over the longest edge <= tol
    }
    if (degenerate) {
      ++out.droppedDegenerate;
      continue;
    }
    tris.push_back(r);
  }
  std::vector<int> newIndex(static_cast<std::size_t>(nv), -1);
  std::vector<char> keep(static_cast<std::size_t>(nv), 0);
  for (const auto& tri : tris) {
    for (int v : tri) keep[v] = 1;
  }
  std::vector<Vec3> verts;
  for (int v = 0; v < nv; ++v) {
    if (keep[v]) {
      newIndex[v] = static_cast<int>(verts.size());
      verts.push_back(mesh.vertex(v));
    }
  }
  for (auto& tri : tris) {
    for (int& v : tri) v = newIndex[v];
  }
  out.mesh = TriangleMesh(std::move(verts), std::move(tris));
  return out;
}

// ------------------------------------------------------------------------------------------ orientation

OrientationFix makeOrientationConsistent(TriangleMesh& mesh, const MeshTopology& topology) {
  OrientationFix fix;
  const int nt = mesh.triangleCount();
  std::vector<signed char> flip(static_cast<std::size_t>(nt), -1); // -1 unvisited, 0 keep, 1 flip
  auto forward = [&](int t, int k, int v0) { return mesh.triangle(t)[k] == v0; };
  std::vector<int> queue, members;
  std::vector<int> toFlip;
  for (int seed = 0; seed < nt; ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    queue.assign(1, seed);
    members.clear();
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int t = queue[q];
      members.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const MeshEdge& e = topology.edge(topology.triangleEdge(t, k));
        if (e.useCount != 2) continue;
        const int side = e.tri[0] == t ? 0 : 1;
        const int u = e.tri[1 - side];
        // Consistent when the two uses, after flips, run in opposite directions.
        const bool ft = forward(t, e.slot[side], e.v0) != (flip[t] == 1);
        const bool fuNeeded = !ft;
        const bool fuRaw = forward(u, e.slot[1 - side], e.v0);
        const signed char need = (fuRaw != fuNeeded) ? 1 : 0;
        if (flip[u] < 0) {
          flip[u] = need;
          queue.push_back(u);
        } else if (flip[u] != need) {
          fix.orientable = false;
          fix.flippedTriangles = 0;
          return fix; // nothing changed yet
        }
      }
    }
    int ones = 0;
    for (int t : members) ones += flip[t];
    const bool invert = 2 * ones > static_cast<int>(members.size());
    for (int t : members) {
      if ((flip[t] == 1) != invert) toFlip.push_back(t);
    }
  }
  for (int t : toFlip) mesh.flipTriangle(t);
  fix.flippedTriangles = static_cast<int>(toFlip.size());
  return fix;
}

double windingNumber(const TriangleMesh& mesh, std::span<const int> triangles, const Vec3& p) {
  double sum = 0;
  for (int t : triangles) {
    const Vec3 a = mesh.corner(t, 0) - p, b = mesh.corner(t, 1) - p, c = mesh.corner(t, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2.0 * std::atan2(num, den); // solid angle (Van Oosterom & Strackee 1983)
  }
  return sum / (4.0 * std::numbers::pi);
}

std::vector<int> nestingDepths(const TriangleMesh& mesh, const MeshTopology& topology) {
  const int nc = topology.componentCount();
  std::vector<std::vector<int>> members(static_cast<std::size_t>(nc));
  for (int t = 0; t < mesh.triangleCount(); ++t) members[topology.componentOf(t)].push_back(t);
  std::vector<Aabb> bounds(static_cast<std::size_t>(nc));
  std::vector<Vec3> probes(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    int largest = members[c].front();
    for (int t : members[c]) {
      for (int k = 0; k < 3; ++k) bounds[c].extend(mesh.corner(t, k));
      if (mesh.area(t) > mesh.area(largest)) largest = t;
    }
    probes[c] = (mesh.corner(largest, 0) + mesh.corner(largest, 1) + mesh.corner(largest, 2)) / 3.0;
  }
  // A closed surface encloses only points inside its bounding box, so the winding number (the costly part,
  // linear in the surface's triangles) is evaluated only for the components whose box holds the probe:
  // disjoint components cost one box test per pair instead of a pass over every triangle.
  std::vector<int> depth(static_cast<std::size_t>(nc), 0);
  for (int c = 0; c < nc; ++c) {
    for (int d = 0; d < nc; ++d) {
      if (d == c || !bounds[d].contains(probes[c])) continue;
      if (std::abs(windingNumber(mesh, members[d], probes[c])) > 0.5) ++depth[c];
    }
  }
  return depth;
}

std::vector<int> orientIntoCavity(TriangleMesh& mesh, const MeshTopology& topology) {
  const int nc = topology.componentCount();
  const std::vector<int> depth = nestingDepths(mesh, topology);
  const Vec3 o = mesh.boundingBox().centre();
  std::vector<double> volume(static_cast<std::size_t>(nc), 0.0);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Vec3 a = mesh.corner(t, 0) - o, b = mesh.corner(t, 1) - o, cc = mesh.corner(t, 2) - o;
    volume[topology.componentOf(t)] += a.dot(b.cross(cc)) / 6.0;
  }
  std::vector<int> flipped;
  for (int c = 0; c < nc; ++c) {
    const bool wantPositive = depth[c] % 2 == 1; // an insert faces out of its own volume
    if ((volume[c] > 0) != wantPositive) flipped.push_back(c);
  }
  if (!flipped.empty()) {
    std::vector<char> flip(static_cast<std::size_t>(nc), 0);
    for (int c : flipped) flip[c] = 1;
    for (int t = 0; t < mesh.triangleCount(); ++t)
      if (flip[topology.componentOf(t)]) mesh.flipTriangle(t);
  }
  return flipped;
}

} // namespace pdamp
