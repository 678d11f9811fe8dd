#include "engine/fea/MeshGrading.h"

#include "core/Errors.h"

#include <algorithm>
#include <cmath>

namespace pdamp {

double MeshGrading::growthRatio() const {
  return std::pow(growth, 1.0 / refinement);
}

void MeshGrading::validate() const {
  if (!(refinement > 0.0)) throw InputError("mesh refinement must be > 0");
  if (!(minSizeOverRadius > 0.0 && maxSizeOverRadius >= minSizeOverRadius && maxSizeOverRadius <= 1.0))
    throw InputError("mesh sizes must satisfy 0 < min <= max <= radius");
  if (!(growth >= 1.0 && growth <= 2.0)) throw InputError("mesh growth ratio must lie in [1, 2]");
}

std::vector<double> gradedFractions(double length, double firstSize, double growth, double maxSize) {
  if (!(length > 0.0 && firstSize > 0.0 && maxSize >= firstSize && growth >= 1.0))
    throw InputError("graded edge: invalid length, sizes or growth");
  std::vector<double> sizes;
  double sum = 0.0;
  double h = firstSize;
  while (sum + 0.5 * std::min(h, maxSize) < length) { // round to the nearest count
    sizes.push_back(std::min(h, maxSize));
    sum += sizes.back();
    h *= growth;
  }
  if (sizes.empty()) {
    sizes.push_back(length);
    sum = length;
  }
  // Keep the first (finest) element exact and stretch the rest to fit; with a single element take it whole.
  if (sizes.size() == 1) {
    sizes[0] = length;
  } else {
    const double stretch = (length - sizes[0]) / (sum - sizes[0]);
    for (std::size_t k = 1; k < sizes.size(); ++k) sizes[k] *= stretch;
  }
  std::vector<double> t(sizes.size() + 1, 0.0);
  for (std::size_t k = 0; k < sizes.size(); ++k) t[k + 1] = t[k] + sizes[k] / length;
  t.back() = 1.0;
  return t;
}

std::vector<double> uniformFractions(int n) {
  if (n < 1) throw InputError("uniform edge: at least one element");
  std::vector<double> t(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) t[static_cast<std::size_t>(k)] = static_cast<double>(k) / n;
  return t;
}

} // namespace pdamp
