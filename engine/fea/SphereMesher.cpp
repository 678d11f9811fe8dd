#include "engine/fea/SphereMesher.h"

#include "core/Errors.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace pdamp {

namespace {

// Merges nodes that blocks share (computed twice, possibly a few ulps apart).
class NodeRegistry {
public:
  NodeRegistry(AxisymmetricMesh& mesh, double scale) : mesh_(mesh), quantum_(1e-7 * scale) {}

  int get(const AxisymmetricMesh::Point& x) {
    const long long kr = std::llround(x.x() / quantum_);
    const long long kz = std::llround(x.y() / quantum_);
    for (long long dr = -1; dr <= 1; ++dr)
      for (long long dz = -1; dz <= 1; ++dz) {
        const auto it = index_.find({kr + dr, kz + dz});
        if (it != index_.end() && (mesh_.nodes()[static_cast<std::size_t>(it->second)] - x).norm() < quantum_)
          return it->second;
      }
    const int id = mesh_.addNode(x);
    index_[{kr, kz}] = id;
    return id;
  }

private:
  AxisymmetricMesh& mesh_;
  double quantum_;
  std::map<std::pair<long long, long long>, int> index_;
};

using Grid = std::vector<std::vector<int>>; // grid[i][j]

void addQuads(AxisymmetricMesh& mesh, const Grid& g) {
  for (std::size_t i = 0; i + 1 < g.size(); ++i)
    for (std::size_t j = 0; j + 1 < g[i].size(); ++j)
      mesh.addQuad({g[i][j], g[i + 1][j], g[i + 1][j + 1], g[i][j + 1]});
}

} // namespace

AxisymmetricMesh SphereMesher::build(double radius, const MeshGrading& grading) {
  if (!(radius > 0.0)) throw InputError("sphere mesh: radius must be > 0");
  grading.validate();
  using Point = AxisymmetricMesh::Point;
  const double pi = std::numbers::pi;
  const double rad = radius;
  const double hMin = grading.minSize(rad);
  const double hMax = grading.maxSize(rad);
  const double q = grading.growthRatio();

  // Core corner at half the radius along the 45-degree diagonal from the centre.
  const double kappa = 0.5;
  const double c = kappa * rad / std::sqrt(2.0);
  const Point centre(0.0, rad);
  const auto arcPoint = [&](double theta) { // polar angle from the contact pole
    return Point(rad * std::sin(theta), rad - rad * std::cos(theta));
  };

  // Bottom block: arc 0..45 deg graded from hMin at the pole; its inner edge (the core's bottom) takes a
  // half-graded, half-uniform distribution, which keeps the radial lines near the axis close to normal to
  // the surface without making the core's axis column thinner than hMin.
  const std::vector<double> tArc = gradedFractions(rad * pi / 4.0, hMin, q, hMax);
  const int na = static_cast<int>(tArc.size()) - 1;
  std::vector<double> rInner(tArc.size());
  for (int i = 0; i <= na; ++i)
    rInner[static_cast<std::size_t>(i)] =
        c * (0.5 * tArc[static_cast<std::size_t>(i)] + 0.5 * i / double(na));
  // Radial fractions from the surface inwards, graded from hMin at the surface.
  const std::vector<double> tRad = gradedFractions(rad * (1.0 - kappa), hMin, q, hMax);
  const int nr = static_cast<int>(tRad.size()) - 1;
  // Side block: 45..135 deg, uniform, an even count so the core has a node at the centre.
  int nb = static_cast<int>(std::ceil(rad * pi / 2.0 / hMax));
  nb = std::max(2, nb + (nb % 2));

  AxisymmetricMesh mesh;
  NodeRegistry reg(mesh, rad);
  // Outer block from the inner polyline to the arc along straight lines; j = 0 on the inner edge.
  const auto outerBlock = [&](const std::vector<Point>& inner, const std::vector<Point>& arc) {
    Grid g(inner.size(), std::vector<int>(static_cast<std::size_t>(nr) + 1));
    for (std::size_t i = 0; i < inner.size(); ++i)
      for (int j = 0; j <= nr; ++j) {
        const double t = tRad[static_cast<std::size_t>(nr - j)]; // 0 at the arc
        g[i][static_cast<std::size_t>(j)] = reg.get(arc[i] + t * (inner[i] - arc[i]));
      }
    return g;
  };

  std::vector<Point> innerB, arcB, innerT, arcT;
  for (int i = 0; i <= na; ++i) {
    const double theta = tArc[static_cast<std::size_t>(i)] * pi / 4.0;
    const double ri = rInner[static_cast<std::size_t>(i)];
    innerB.emplace_back(ri, rad - c);
    arcB.push_back(arcPoint(theta));
    innerT.emplace_back(ri, rad + c); // mirror image about z = R
    arcT.push_back(arcPoint(pi - theta));
  }
  std::vector<Point> innerS, arcS;
  for (int k = 0; k <= nb; ++k) {
    innerS.emplace_back(c, rad - c + 2.0 * c * k / nb);
    arcS.push_back(arcPoint(pi / 4.0 + (pi / 2.0) * k / nb));
  }
  const Grid gB = outerBlock(innerB, arcB);
  const Grid gS = outerBlock(innerS, arcS);
  const Grid gT = outerBlock(innerT, arcT);
  Grid gC(static_cast<std::size_t>(na) + 1, std::vector<int>(static_cast<std::size_t>(nb) + 1));
  for (int i = 0; i <= na; ++i)
    for (int k = 0; k <= nb; ++k)
      gC[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] =
          reg.get(Point(rInner[static_cast<std::size_t>(i)], rad - c + 2.0 * c * k / nb));
  addQuads(mesh, gB);
  addQuads(mesh, gS);
  addQuads(mesh, gT);
  addQuads(mesh, gC);

  std::vector<int> chain;
  for (int i = 0; i <= na; ++i)
    chain.push_back(gB[static_cast<std::size_t>(i)][static_cast<std::size_t>(nr)]);
  mesh.setContactSurface(std::move(chain));
  mesh.setCentreNode(reg.get(centre));
  return mesh;
}

} // namespace pdamp
