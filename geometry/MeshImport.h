#pragma once
// Reads a container surface from a mesh file with assimp and turns it into a pdamp cavity mesh: SI units,
// vertices welded in double, degenerate triangles dropped, checked closed, normals pointing into the cavity.
//
// Formats: STL (binary and ASCII), OBJ, PLY. assimp cannot read STEP or IGES; those (.step, .stp, .igs,
// .iges) are refused with a message saying to export STL. The steps, in order, and what each refuses or
// notes (every refusal is an InputError naming the file; docs/meshes.md lists the messages):
//   1. the file: missing, not a regular file, unreadable, empty, unsupported extension, or a file assimp
//      cannot parse / that holds no triangles (points and lines are ignored, with a note);
//   2. units and scale: coordinates x metresPerUnit(units) x scale; the bounding-box diagonal must then lie
//      in [1 mm, 10 m] (checkSize), else the message says which of m, mm, in would fit;
//   3. transform: rotation about `axis` by `angle`, then translation, in metres;
//   4. welding (weldVertices, weldTolerance x diagonal) and degenerate triangles: dropped, with a count;
//   5. watertight: every edge shared by exactly two triangles, else refused ("not watertight");
//   6. orientation: inconsistent winding is fixed by propagation across edges (a closed manifold surface has
//      exactly one consistent orientation per component), with a note giving the count, or refused if
//      inconsistentOrientation = Refuse or if no consistent orientation exists ("inconsistent normals");
//   7. one cavity: more than kMaxMeshComponents closed surfaces, or more than one outer wall (surfaces side
//      by side, not nested), are refused;
//   8. cavity side (orientIntoCavity): a surface whose normals point out of the cavity, as a CAD export of
//      the cavity as a solid has them, is flipped with a note; inserts nested inside are made to face out of
//      themselves, into the cavity.
#include "core/Vec3.h"
#include "geometry/LengthUnit.h"
#include "geometry/TriangleMesh.h"

#include <string>
#include <vector>

namespace pdamp {

enum class OrientationPolicy { Fix, Refuse };

struct MeshTransform {
  Vec3 axis = Vec3::UnitZ();       // rotation axis (any length > 0)
  double angle = 0;                // [rad], right-handed about axis
  Vec3 translation = Vec3::Zero(); // [m], applied after the rotation
};

struct MeshImportOptions {
  LengthUnit units = LengthUnit::Metre; // what one file unit is
  double scale = 1.0;                   // an extra factor on the coordinates (> 0)
  MeshTransform transform;
  double weldTolerance = 1e-6; // relative to the bounding-box diagonal
  OrientationPolicy inconsistentOrientation = OrientationPolicy::Fix;
  bool checkSize = true; // refuse a bounding-box diagonal outside [1 mm, 10 m] after scaling
};

struct MeshImportReport {
  int fileTriangles = 0;          // triangles read (after assimp's triangulation of polygons)
  int fileVertices = 0;           // vertices read (STL repeats each vertex per facet)
  int ignoredPrimitives = 0;      // points and lines in the file
  int mergedVertices = 0;         // removed by welding
  int droppedDegenerate = 0;      // zero-area triangles removed
  int reorientedTriangles = 0;    // flipped to agree with their neighbours
  bool flippedIntoCavity = false; // the whole outer surface was reversed (normals pointed outwards)
  int flippedInserts = 0;         // nested components reversed to face out of themselves
  double weldTolerance = 0;       // absolute [m]
  std::vector<std::string> notes; // one line each, for the run summary
};

struct ImportedMesh {
  TriangleMesh mesh; // SI, welded, closed, normals into the cavity
  MeshImportReport report;
};

ImportedMesh importMesh(const std::string& path, const MeshImportOptions& options);

// The plausible container size the import checks: bounding-box diagonal in [kMinDiagonal, kMaxDiagonal].
inline constexpr double kMinMeshDiagonal = 1e-3; // [m]
inline constexpr double kMaxMeshDiagonal = 10.0; // [m]
// At most this many closed surfaces (one outer wall and its inserts): the nesting test costs up to
// components x triangles winding-number terms.
inline constexpr int kMaxMeshComponents = 256;

} // namespace pdamp
