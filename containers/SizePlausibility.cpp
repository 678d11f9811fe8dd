#include "containers/SizePlausibility.h"

#include "core/Errors.h"
#include "geometry/MeshImport.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace pdamp {
namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// What is wrong with the extent, or "".
std::string scaleFault(const Vec3& extent, double maxRadius) {
  const double diagonal = extent.norm();
  if (diagonal < kMinMeshDiagonal || diagonal > kMaxMeshDiagonal)
    return "its diagonal " + fmt("%.3g", diagonal) + " m is outside the plausible range 1 mm to 10 m";
  const double across = extent.maxCoeff() / (2.0 * maxRadius);
  if (across > kMaxDiametersAcross)
    return "it is " + fmt("%.0f", across) + " sphere diameters across for spheres of radius " +
           fmt("%g", maxRadius) + " m, more than the plausible " + fmt("%.0f", kMaxDiametersAcross);
  return "";
}

std::string listOf(const Vec3& v) {
  return "[" + fmt("%g", v.x()) + ", " + fmt("%g", v.y()) + ", " + fmt("%g", v.z()) + "]";
}

double physicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * static_cast<double>(pageSize) : 0.0;
}

} // namespace

std::string containerScaleProblem(const std::string& shape, const Vec3& extent, double maxRadius) {
  const std::string fault = scaleFault(extent, maxRadius);
  if (fault.empty()) return "";
  std::string msg = "the " + shape + " is " + fmt("%g", extent.x()) + " x " + fmt("%g", extent.y()) + " x " +
                    fmt("%g", extent.z()) + " m: " + fault + "; lengths are in m";
  const Vec3 inMm = 1e-3 * extent;
  if (scaleFault(inMm, maxRadius).empty() && inMm.minCoeff() >= 2.0 * maxRadius) {
    msg += ": did you mean mm? (" + listOf(extent) + " mm is " + listOf(inMm) + " m)";
  } else {
    msg += "; check the sizes against the particle radius";
  }
  return msg;
}

double latticeSiteEstimate(const Aabb& bounds, double radius) {
  double sites = 1.0;
  for (int i = 0; i < 3; ++i) sites *= std::floor(std::max(0.0, bounds.size()[i]) / (2.0 * radius)) + 1.0;
  return sites;
}

void checkLatticeSize(const Aabb& bounds, double radius) {
  const double sites = latticeSiteEstimate(bounds, radius);
  const double bytes = sites * kBytesPerLatticeSite;
  const double memory = physicalMemoryBytes();
  const bool tooMany = !(sites <= kMaxLatticeSites);
  const bool tooBig = memory > 0.0 && bytes > 0.5 * memory;
  if (!tooMany && !tooBig) return;
  throw InputError("the fill lattice for spheres of radius " + fmt("%g", radius) + " m in " +
                   fmt("%g", bounds.size().x()) + " x " + fmt("%g", bounds.size().y()) + " x " +
                   fmt("%g", bounds.size().z()) + " m would hold about " + fmt("%.3g", sites) +
                   " sites and need about " + fmt("%.3g", bytes / 1e9) + " GB of memory (this machine has " +
                   fmt("%.3g", memory / 1e9) + " GB; allowed: at most " + fmt("%.0e", kMaxLatticeSites) +
                   " sites); check the container's size and units against the particle radius");
}

} // namespace pdamp
