#pragma once
// What a scenario says of its container (the `container:` keys, in SI units): the shape and its sizes, the
// inserts, the orientation, how its walls are represented, its material and mass. scenarios/ScenarioLoader
// fills it from YAML; makeContainer (Container.h) builds the container from it.
#include "core/Vec3.h"

#include <string>

namespace pdamp {

// The cylinder of `container: {shape: cylinder, cylinder: {...}}`: inner radius, nominal inner height, and
// the cap offset that screws the cap out (+) or in (-): the cavity is height + cap_offset long.
struct CylinderSpec {
  double radius = 0.02;
  double height = 0.05;
  double capOffset = 0.0;
  int axis = 0; // the container axis the cylinder lies along (0 = x)
};

// An imported cavity mesh (`container: {shape: mesh, mesh: {...}}`).
struct MeshSpec {
  std::string file;   // resolved by the loader
  std::string units;  // m | mm | in (required)
  double scale = 1.0; // extra factor on the coordinates
  Vec3 rotationAxis = Vec3::UnitZ();
  double rotationDeg = 0.0;
  Vec3 translation = Vec3::Zero(); // [m], after the rotation
  // Neighbouring triangles whose normals differ by less than this are one smooth wall (a tessellated curved
  // wall must not give a contact per facet); larger angles are edges.
  double flatAngleDeg = 2.0;
};

// Horizontal inserts: `count` plates of `thickness`, equally spaced across the container's z axis, dividing
// it into count + 1 compartments of equal height.
struct LayersSpec {
  int count = 0;
  double thickness = 0.0;
};

enum class WallMode { Auto, Analytic, Mesh };

struct ContainerSpec {
  std::string shape = "box";          // box | cylinder | mesh
  Vec3 size = Vec3(0.04, 0.04, 0.04); // box: inner edge lengths along the container's x, y, z [m]
  CylinderSpec cylinder;
  MeshSpec mesh;
  LayersSpec layers;
  // Container axes -> lab: the container's x, y, z axes are the columns.
  Mat3 orientation = Mat3::Identity();
  std::string orientationLabel = "none"; // as given (preset name, axis-angle or Euler angles)
  WallMode walls = WallMode::Auto;       // Auto: analytic for primitives, mesh for meshes
  std::string material;                  // key into Scenario::materials
  double mass = 0.0; // container mass [kg]; enters only P_max and the loss factor eta, never eta*
};

} // namespace pdamp
