// A cuboid of any edge lengths, optionally divided by horizontal inserts (plates across the container's z
// axis) into equal compartments, each filled with its share of the particles.
#include "containers/ContainerKinds.h"
#include "core/Errors.h"
#include "geometry/ProceduralMeshes.h"

#include <cstdio>

namespace pdamp {

namespace {

class BoxContainer final : public Container {
public:
  BoxContainer(const ContainerSpec& spec, const std::string& file) : size_(spec.size), layers_(spec.layers) {
    const int k = layers_.count + 1;
    const double h = (size_.z() - layers_.count * layers_.thickness) / k;
    if (!(h > 0.0)) {
      char buf[200];
      std::snprintf(
          buf, sizeof buf,
          "%d plates of %.4g m leave no room in the %.4g m high box; allowed: count * thickness < %.4g m",
          layers_.count, layers_.thickness, size_.z(), size_.z());
      throw InputError(file, 0, "container.layers", buf);
    }
    for (int c = 0; c < k; ++c) {
      BoxWalls b;
      b.half = Vec3(0.5 * size_.x(), 0.5 * size_.y(), 0.5 * h);
      b.centre = Vec3(0, 0, -0.5 * size_.z() + 0.5 * h + c * (h + layers_.thickness));
      if (k == 1) b.centre.setZero(); // exactly centred, as the plain cuboid's planes always were
      boxes_.push_back(b);
    }
  }
  std::string shape() const override { return "box"; }
  ContainerWalls naturalWalls() const override {
    return boxes_.size() == 1 ? ContainerWalls(boxes_[0]) : ContainerWalls::compartments(boxes_);
  }
  TriangleMesh surface() const override {
    TriangleMesh out;
    for (const BoxWalls& b : boxes_) {
      TriangleMesh m = makeBox(2.0 * b.half);
      m.translate(b.centre);
      out.append(m);
    }
    return out;
  }
  double innerVolume() const override {
    double v = 0.0;
    for (const BoxWalls& b : boxes_) v += b.volume();
    return v;
  }
  double innerLength(const Vec3& d) const override {
    const Vec3 edge = 2.0 * boxes_[0].half;
    return std::abs(d.x()) * edge.x() + std::abs(d.y()) * edge.y() + std::abs(d.z()) * edge.z();
  }
  std::vector<FillRegion> fillRegions(const Vec3& down) const override {
    std::vector<FillRegion> out;
    for (const BoxWalls& b : boxes_) out.push_back(boxFillRegion(b, down));
    return out;
  }
  std::vector<int> shareParticles(int count) const override {
    const int k = static_cast<int>(boxes_.size());
    std::vector<int> share(static_cast<std::size_t>(k), count / k);
    for (int c = 0; c < count % k; ++c) ++share[static_cast<std::size_t>(c)]; // the lowest get the rest
    return share;
  }
  std::vector<std::string> describe() const override {
    char buf[240];
    std::snprintf(buf, sizeof buf, "container: box %.4g x %.4g x %.4g mm (inner volume %.4g cm^3)",
                  1e3 * size_.x(), 1e3 * size_.y(), 1e3 * size_.z(), 1e6 * innerVolume());
    std::vector<std::string> out{buf};
    if (layers_.count > 0) {
      std::snprintf(
          buf, sizeof buf,
          "inserts: %d horizontal plates of %.4g mm, %zu compartments %.4g mm high, filled one by one",
          layers_.count, 1e3 * layers_.thickness, boxes_.size(), 2e3 * boxes_[0].half.z());
      out.emplace_back(buf);
    }
    return out;
  }

private:
  Vec3 size_;
  LayersSpec layers_;
  std::vector<BoxWalls> boxes_;
};

} // namespace

std::unique_ptr<Container> makeBoxContainer(const ContainerSpec& spec, const std::string& file) {
  return std::make_unique<BoxContainer>(spec, file);
}

} // namespace pdamp
