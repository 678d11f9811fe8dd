// A closed cylinder with an adjustable cap (the paper's Fig. 17): inner radius R, nominal height H, and the
// cap screwed out (+) or in (-) by cap_offset, so the cavity is H + cap_offset long. The frame's origin is on
// the axis, mid-way between the caps at zero offset: the fixed cap stays at -H/2 whatever the offset.
#include "containers/ContainerKinds.h"
#include "core/Errors.h"
#include "geometry/ProceduralMeshes.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace pdamp {

namespace {

// Tessellation of the curved wall for the mesh path: the vertices lie on the true circle and the chords
// cut inside it by the sagitta R (1 - cos(pi / N)); N is the smallest count that keeps it within
// kChordError R (2 um on the paper's 20 mm radius, far below a particle radius or a clearance).
constexpr double kChordError = 1e-4;

int segmentsFor(double relativeChordError) {
  return static_cast<int>(std::ceil(std::numbers::pi / std::acos(1.0 - relativeChordError)));
}

class CylinderContainer final : public Container {
public:
  CylinderContainer(const ContainerSpec& spec, const std::string& file) : spec_(spec.cylinder) {
    walls_.axis = spec_.axis;
    walls_.radius = spec_.radius;
    walls_.lo = -0.5 * spec_.height;
    walls_.hi = 0.5 * spec_.height + spec_.capOffset;
    if (!(walls_.hi > walls_.lo))
      throw InputError(file, 0, "container.cylinder.cap_offset",
                       "screws the cap in past the bottom; allowed: cap_offset > -height");
    segments_ = segmentsFor(kChordError);
  }
  std::string shape() const override { return "cylinder"; }
  ContainerWalls naturalWalls() const override { return ContainerWalls::cylinder(walls_); }
  TriangleMesh surface() const override {
    TriangleMesh m = makeCylinder(walls_.radius, walls_.length(), segments_);
    // makeCylinder lies along z, centred: turn z onto the axis, then move it between the caps.
    Mat3 turn = Mat3::Identity();
    if (walls_.axis == 0) turn = Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitY()).toRotationMatrix();
    if (walls_.axis == 1) turn = Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
    m.transform(turn, 0.5 * (walls_.lo + walls_.hi) * Vec3::Unit(walls_.axis));
    return m;
  }
  TopologyOptions surfaceTopology() const override {
    // Neighbouring side facets meet at 2 pi / N: below the flat angle they are one smooth wall, so a sphere
    // in the crease between two facets gets one contact, not two.
    TopologyOptions o;
    o.flatAngle = 1.5 * 2.0 * std::numbers::pi / segments_;
    return o;
  }
  double innerVolume() const override { return walls_.volume(); }
  double innerLength(const Vec3& d) const override {
    const double along = std::abs(d[walls_.axis]);
    const double across = std::sqrt(std::max(0.0, 1.0 - along * along));
    return along * walls_.length() + across * 2.0 * walls_.radius;
  }
  std::vector<FillRegion> fillRegions(const Vec3&) const override {
    // Filled standing on its fixed cap with the adjustable cap as the lid, as a real one is; the run then
    // settles the bed under the scenario's gravity.
    FillRegion r{naturalWalls(), walls_.axis, -1.0, walls_.lo, walls_.hi, {}};
    const CylinderWalls base = walls_;
    r.withLid = [base](double lidAt) {
      CylinderWalls c = base;
      c.hi = lidAt;
      return ContainerWalls::cylinder(c);
    };
    return {r};
  }
  std::vector<std::string> describe() const override {
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "container: cylinder along %c, inner radius %.4g mm, height %.4g mm with the cap %s by %.4g "
        "mm: cavity %.4g mm long (inner volume %.4g cm^3); mesh path: %d segments (chord error "
        "<= %.0e R)",
        "xyz"[walls_.axis], 1e3 * walls_.radius, 1e3 * spec_.height, spec_.capOffset >= 0 ? "out" : "in",
        1e3 * std::abs(spec_.capOffset), 1e3 * walls_.length(), 1e6 * innerVolume(), segments_, kChordError);
    return {buf};
  }

private:
  CylinderSpec spec_;
  CylinderWalls walls_;
  int segments_ = 0;
};

} // namespace

std::unique_ptr<Container> makeCylinderContainer(const ContainerSpec& spec, const std::string& file) {
  return std::make_unique<CylinderContainer>(spec, file);
}

} // namespace pdamp
