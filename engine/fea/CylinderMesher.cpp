#include "engine/fea/CylinderMesher.h"

#include "core/Errors.h"

namespace pdamp {

AxisymmetricMesh CylinderMesher::build(double radius, double length, double sphereRadius,
                                       const MeshGrading& grading) {
  if (!(radius > 0.0 && length > 0.0 && sphereRadius > 0.0))
    throw InputError("cylinder mesh: radius, length and sphere radius must be > 0");
  grading.validate();
  const double hMin = grading.minSize(sphereRadius);
  const double hMax = grading.maxSize(sphereRadius);
  const double q = grading.growthRatio();
  const std::vector<double> tr = gradedFractions(radius, hMin, q, hMax);
  const std::vector<double> tz = gradedFractions(length, hMin, q, hMax);
  const std::size_t nr = tr.size() - 1;
  const std::size_t nz = tz.size() - 1;

  AxisymmetricMesh mesh;
  std::vector<std::vector<int>> id(nr + 1, std::vector<int>(nz + 1));
  for (std::size_t i = 0; i <= nr; ++i)
    for (std::size_t j = 0; j <= nz; ++j) {
      id[i][j] = mesh.addNode({radius * tr[i], -length * tz[j]});
      if (i == nr || j == nz) mesh.clampNode(id[i][j]);
    }
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t j = 0; j < nz; ++j)
      mesh.addQuad({id[i][j], id[i + 1][j], id[i + 1][j + 1], id[i][j + 1]});
  std::vector<int> chain;
  for (std::size_t i = 0; i <= nr; ++i) chain.push_back(id[i][0]);
  mesh.setContactSurface(std::move(chain));
  mesh.setCentreNode(id[0][0]);
  return mesh;
}

} // namespace pdamp
