#pragma once
// A body's mesh in the (r, z) half plane, r >= 0: nodes, 4-node quads (counter-clockwise), the ordered
// surface chain that may touch the partner, clamped nodes, and the node used for the paper's centre-node
// velocity (docs/physics.md 8.2, 8.6).
#include <Eigen/Core>

#include <array>
#include <span>
#include <vector>

namespace pdamp {

class AxisymmetricMesh {
public:
  using Point = Eigen::Vector2d; // (r, z)
  using Quad = std::array<int, 4>;

  int addNode(const Point& x);
  // Adds a quad; reorders it counter-clockwise. InputError for a degenerate (zero-area) quad.
  void addQuad(Quad quad);

  std::span<const Point> nodes() const { return nodes_; }
  std::span<const Quad> quads() const { return quads_; }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }
  int elementCount() const { return static_cast<int>(quads_.size()); }

  // Surface nodes that can come into contact, ordered along the surface starting on the axis.
  void setContactSurface(std::vector<int> chain) { contactSurface_ = std::move(chain); }
  const std::vector<int>& contactSurface() const { return contactSurface_; }

  void clampNode(int node);
  bool isClamped(int node) const { return clamped_[static_cast<std::size_t>(node)] != 0; }

  void setCentreNode(int node) { centreNode_ = node; }
  int centreNode() const { return centreNode_; }

  void translate(const Point& offset);

  // Area of a quad, its shortest altitude (area / longest edge), and r dA integrated over the mesh times 2 pi
  // (the body's volume).
  double area(int element) const;
  double altitude(int element) const;
  double minAltitude() const;
  double volume() const;

  // Nodes on the axis (r within 1e-12 of the largest coordinate of 0).
  std::vector<int> axisNodes() const;

private:
  std::vector<Point> nodes_;
  std::vector<Quad> quads_;
  std::vector<int> contactSurface_;
  std::vector<char> clamped_;
  int centreNode_ = -1;
};

} // namespace pdamp
