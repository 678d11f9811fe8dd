// A CAD cavity: any closed triangle mesh read with assimp (geometry/MeshImport), in the file's frame after
// units and transform. No lid to press with: the bed is filled from sites inside the cavity and settled.
#include "containers/ContainerKinds.h"
#include "core/Errors.h"
#include "geometry/MeshImport.h"

#include <cstdio>
#include <numbers>

namespace pdamp {

namespace {

class MeshContainer final : public Container {
public:
  MeshContainer(const ContainerSpec& spec, const std::string& file) : spec_(spec.mesh) {
    MeshImportOptions o;
    o.units = parseLengthUnit(spec_.units, file, "container.mesh.units");
    o.scale = spec_.scale;
    o.transform.axis = spec_.rotationAxis;
    o.transform.angle = spec_.rotationDeg * std::numbers::pi / 180.0;
    o.transform.translation = spec_.translation;
    ImportedMesh imported = importMesh(spec_.file, o);
    mesh_ = std::make_shared<const TriangleMesh>(std::move(imported.mesh));
    notes_ = imported.report.notes;
    topology_.flatAngle = spec_.flatAngleDeg * std::numbers::pi / 180.0;
  }
  std::string shape() const override { return "mesh"; }
  ContainerWalls naturalWalls() const override { return ContainerWalls::mesh(mesh_, topology_); }
  TriangleMesh surface() const override { return *mesh_; }
  TopologyOptions surfaceTopology() const override { return topology_; }
  double innerVolume() const override { return mesh_->cavityVolume(); }
  double innerLength(const Vec3& d) const override {
    double lo = 1e300, hi = -1e300;
    for (const Vec3& v : mesh_->vertices()) {
      lo = std::min(lo, d.dot(v));
      hi = std::max(hi, d.dot(v));
    }
    return hi - lo;
  }
  std::vector<FillRegion> fillRegions(const Vec3& down) const override {
    FillRegion r{naturalWalls(), 2, -1.0, 0.0, 0.0, {}};
    fillAxisFor(down, r.axis, r.downSign);
    const Aabb b = mesh_->boundingBox();
    r.floor = r.downSign < 0 ? b.lower[r.axis] : b.upper[r.axis];
    r.lid = r.downSign < 0 ? b.upper[r.axis] : b.lower[r.axis];
    return {r};
  }
  std::vector<std::string> describe() const override {
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "container: mesh %s (%s), %d triangles, inner volume %.4g cm^3, smooth below %.3g deg between "
        "neighbouring triangles",
        spec_.file.c_str(), spec_.units.c_str(), mesh_->triangleCount(), 1e6 * innerVolume(),
        spec_.flatAngleDeg);
    std::vector<std::string> out{buf};
    for (const auto& n : notes_) out.push_back("mesh import: " + n);
    return out;
  }

private:
  MeshSpec spec_;
  std::shared_ptr<const TriangleMesh> mesh_;
  TopologyOptions topology_;
  std::vector<std::string> notes_;
};

} // namespace

std::unique_ptr<Container> makeMeshContainer(const ContainerSpec& spec, const std::string& file) {
  return std::make_unique<MeshContainer>(spec, file);
}

} // namespace pdamp
