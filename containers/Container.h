#pragma once
// The container of a scenario: one interface over the paper's shapes and any CAD cavity. A Container knows
// its cavity in its own frame (box: origin at the centre; cylinder: origin on the axis, mid-way between the
// caps at zero cap offset; mesh: the file's frame after units and transform), and gives
//   - the walls a run uses: analytic where the shape is a primitive, the mesh when asked or imported;
//   - the surface as a triangle mesh (for `walls: mesh`, `pdamp mesh export` and ParaView);
//   - the regions the bed is filled into, each with a movable lid where the shape has one;
//   - its inner volume and inner length along a direction (for the relative clearance, paper Eq. 21).
#include "containers/ContainerSpec.h"
#include "engine/collision/ContainerWalls.h"
#include "geometry/MeshTopology.h"
#include "geometry/TriangleMesh.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pdamp {

// A part of the cavity that is filled on its own (a compartment between inserts, or the whole cavity).
struct FillRegion {
  ContainerWalls walls;   // the region alone, container frame
  int axis = 2;           // particles are stacked along this axis...
  double downSign = -1.0; // ...towards downSign * e_axis
  double floor = 0.0;     // coordinate of the floor along the axis
  double lid = 0.0;       // coordinate of the lid along the axis
  // The region with its lid at coordinate `lidAt` (raised for the pour, lowered to press the bed); empty
  // when the region has no lid that can move (an imported mesh).
  std::function<ContainerWalls(double lidAt)> withLid;
  double height() const { return std::abs(lid - floor); }
};

class Container {
public:
  virtual ~Container() = default;
  virtual std::string shape() const = 0; // box | cylinder | mesh
  // The walls in their cheapest exact form (analytic for primitives, the mesh for a mesh container).
  virtual ContainerWalls naturalWalls() const = 0;
  // The cavity surface, normals into the cavity; a primitive's is tessellated (see describe()).
  virtual TriangleMesh surface() const = 0;
  // Topology options for the mesh path (the flat angle that makes a tessellated curved wall smooth).
  virtual TopologyOptions surfaceTopology() const { return {}; }
  virtual double innerVolume() const = 0;
  // Extent of the cavity (one compartment, with inserts) along a unit direction in the container frame.
  virtual double innerLength(const Vec3& direction) const = 0;
  // The regions to fill, for gravity along `down` (container frame; zero: -z), and how many of `count`
  // particles go into each.
  virtual std::vector<FillRegion> fillRegions(const Vec3& down) const = 0;
  virtual std::vector<int> shareParticles(int count) const { return {count}; }
  virtual std::vector<std::string> describe() const = 0;

  // The walls a run uses: `walls: analytic | mesh | auto`. Refuses analytic walls for a mesh container.
  ContainerWalls walls(WallMode mode) const;
};

// Why walls `mode` cannot serve a container of `shape` ("" when they can): a mesh has no analytic walls. The
// scenario loader reports it at the key's line, Container::walls for containers specified in code.
std::string wallModeRefusal(const std::string& shape, WallMode mode);

// Builds the container of a scenario's `container` keys (file: the scenario, for error messages).
std::unique_ptr<Container> makeContainer(const ContainerSpec& spec, const std::string& file = "");

// The stacking axis and direction for gravity along `down`: the container axis closest to it.
void fillAxisFor(const Vec3& down, int& axis, double& downSign);

} // namespace pdamp
