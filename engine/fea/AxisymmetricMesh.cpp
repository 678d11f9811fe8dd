#include "engine/fea/AxisymmetricMesh.h"

#include "core/Errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace pdamp {

namespace {

double signedArea(std::span<const AxisymmetricMesh::Point> x, const AxisymmetricMesh::Quad& q) {
  const auto& a = x[static_cast<std::size_t>(q[0])];
  const auto& b = x[static_cast<std::size_t>(q[1])];
  const auto& c = x[static_cast<std::size_t>(q[2])];
  const auto& d = x[static_cast<std::size_t>(q[3])];
  // Half the cross product of the diagonals (exact for a planar quad).
  return 0.5 * ((c.x() - a.x()) * (d.y() - b.y()) - (d.x() - b.x()) * (c.y() - a.y()));
}

} // namespace

int AxisymmetricMesh::addNode(const Point& x) {
  if (x.x() < -1e-12 * std::max(1.0, x.norm()))
    throw InputError("axisymmetric mesh: node at r = " + std::to_string(x.x()) + " < 0");
  nodes_.emplace_back(std::max(0.0, x.x()), x.y());
  clamped_.push_back(0);
  return nodeCount() - 1;
}

void AxisymmetricMesh::addQuad(Quad quad) {
  for (int n : quad)
    if (n < 0 || n >= nodeCount()) throw InputError("axisymmetric mesh: quad refers to a missing node");
  double a = signedArea(nodes_, quad);
  if (a < 0.0) {
    std::swap(quad[1], quad[3]);
    a = -a;
  }
  if (!(a > 0.0)) throw InputError("axisymmetric mesh: degenerate quad (zero area)");
  quads_.push_back(quad);
}

void AxisymmetricMesh::clampNode(int node) {
  clamped_.at(static_cast<std::size_t>(node)) = 1;
}

void AxisymmetricMesh::translate(const Point& offset) {
  for (auto& x : nodes_) x += offset;
}

double AxisymmetricMesh::area(int element) const {
  return signedArea(nodes_, quads_[static_cast<std::size_t>(element)]);
}

double AxisymmetricMesh::altitude(int element) const {
  const Quad& q = quads_[static_cast<std::size_t>(element)];
  double longest = 0.0;
  for (int k = 0; k < 4; ++k)
    longest = std::max(longest, (nodes_[static_cast<std::size_t>(q[static_cast<std::size_t>(k)])] -
                                 nodes_[static_cast<std::size_t>(q[static_cast<std::size_t>((k + 1) % 4)])])
                                    .norm());
  return area(element) / longest;
}

double AxisymmetricMesh::minAltitude() const {
  double h = std::numeric_limits<double>::infinity();
  for (int e = 0; e < elementCount(); ++e) h = std::min(h, altitude(e));
  return h;
}

double AxisymmetricMesh::volume() const {
  // Pappus per quad: 2 pi r_centroid A, with the exact area centroid of the two triangles.
  double v = 0.0;
  for (const Quad& q : quads_) {
    const auto& a = nodes_[static_cast<std::size_t>(q[0])];
    const auto& b = nodes_[static_cast<std::size_t>(q[1])];
    const auto& c = nodes_[static_cast<std::size_t>(q[2])];
    const auto& d = nodes_[static_cast<std::size_t>(q[3])];
    const auto tri = [](const Point& p0, const Point& p1, const Point& p2) {
      const double at = 0.5 * ((p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y()));
      return at * (p0.x() + p1.x() + p2.x()) / 3.0;
    };
    v += tri(a, b, c) + tri(a, c, d);
  }
  return 2.0 * std::numbers::pi * v;
}

std::vector<int> AxisymmetricMesh::axisNodes() const {
  double scale = 0.0;
  for (const auto& x : nodes_) scale = std::max(scale, x.cwiseAbs().maxCoeff());
  std::vector<int> out;
  for (int i = 0; i < nodeCount(); ++i)
    if (nodes_[static_cast<std::size_t>(i)].x() <= 1e-12 * scale) out.push_back(i);
  return out;
}

} // namespace pdamp
