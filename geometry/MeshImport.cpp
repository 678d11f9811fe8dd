#include "geometry/MeshImport.h"

#include "core/Errors.h"
#include "geometry/MeshTopology.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <system_error>

namespace pdamp {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext;
}

std::string formatLength(double metres) {
  std::ostringstream os;
  os.precision(3);
  const double a = std::abs(metres);
  if (a >= 1.0)
    os << metres << " m";
  else if (a >= 1e-3)
    os << metres * 1e3 << " mm";
  else
    os << metres * 1e6 << " um";
  return os.str();
}

std::string formatPoint(const Vec3& p) {
  std::ostringstream os;
  os.precision(6);
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return os.str();
}

[[noreturn]] void refuse(const std::string& path, const std::string& message, const std::string& key = "") {
  throw InputError(path, 0, key, message);
}

// assimp 5.2.5's PLY reader loops forever or aborts (an internal assertion) on headers it does not
// understand (found by fuzzing: a header without end_header, a misspelt "property", an element count
// followed by garbage). The header is plain text in every PLY variant, so its grammar is checked here first:
//   format ascii|binary_little_endian|binary_big_endian VERSION
//   element NAME COUNT
//   property TYPE NAME | property list TYPE TYPE NAME
//   comment ... | obj_info ...
// closed by end_header within kMaxPlyHeaderLines lines.
bool isPlyType(const std::string& t) {
  static const char* const kTypes[] = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                       "float", "double", "int8",    "uint8",  "int16", "uint16",
                                       "int32", "uint32", "float32", "float64"};
  return std::find(std::begin(kTypes), std::end(kTypes), t) != std::end(kTypes);
}

bool isCount(const std::string& t) {
  return !t.empty() && t.size() <= 10 &&
         std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
}

void checkPlyHeader(const std::string& path) {
  constexpr int kMaxPlyHeaderLines = 1000;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int n = 1; n <= kMaxPlyHeaderLines && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    const std::string keyword = w.empty() ? std::string() : w[0];
    bool ok = false;
    if (n == 1) {
      ok = line == "ply";
    } else if (keyword == "end_header") {
      return;
    } else if (keyword == "comment" || keyword == "obj_info") {
      ok = true;
    } else if (keyword == "format") {
      ok =
          w.size() == 3 && (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian");
    } else if (keyword == "element") {
      ok = w.size() == 3 && isCount(w[2]);
    } else if (keyword == "property") {
      ok = (w.size() == 3 && isPlyType(w[1])) ||
           (w.size() == 5 && w[1] == "list" && isPlyType(w[2]) && isPlyType(w[3]));
    }
    if (!ok)
      refuse(path, "line " + std::to_string(n) + " of the PLY header is not valid PLY: '" +
                       line.substr(0, 80) +
                       "' (expected ply, format, element NAME COUNT, property TYPE NAME, property list TYPE "
                       "TYPE NAME, comment or end_header)");
  }
  refuse(path, "the PLY header has no end_header line within its first " +
                   std::to_string(kMaxPlyHeaderLines) + " lines");
}

void checkFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".step" || ext == ".stp" || ext == ".igs" || ext == ".iges")
    refuse(path, "assimp cannot read STEP or IGES files (CAD boundary representations, not meshes); export "
                 "the part from the CAD tool as STL (binary STL preferred) and give that file");
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) refuse(path, "cannot open the mesh file: it does not exist");
  if (!std::filesystem::is_regular_file(status))
    refuse(path, "cannot open the mesh file: it is not a regular file");
  std::ifstream probe(path, std::ios::binary);
  char first = 0;
  if (!probe) refuse(path, "cannot open the mesh file: it is not readable (permissions?)");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) refuse(path, "cannot read the mesh file's size: " + ec.message());
  if (size == 0 || !probe.get(first)) refuse(path, "the mesh file is empty");
  if (ext != ".stl" && ext != ".obj" && ext != ".ply")
    refuse(path, "unsupported mesh format '" + (ext.empty() ? std::string("(no extension)") : ext) +
                     "'; pdamp reads STL (binary or ASCII), OBJ and PLY");
  if (ext == ".ply") checkPlyHeader(path);
}

// The file's triangles in the file's own coordinates (double), node transforms applied.
struct RawMesh {
  std::vector<Vec3> vertices;
  std::vector<TriangleMesh::Triangle> triangles;
  int ignored = 0;
};

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, RawMesh& out) {
  const aiMatrix4x4 m = parent * node.mTransformation;
  for (unsigned int i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned int v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      // In double: the file's float coordinates are exact, the transform is not.
      Vec3 q;
      for (unsigned int r = 0; r < 3; ++r) {
        q[r] = static_cast<double>(m[r][0]) * p.x + static_cast<double>(m[r][1]) * p.y +
               static_cast<double>(m[r][2]) * p.z + static_cast<double>(m[r][3]);
      }
      out.vertices.push_back(q);
    }
    for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) {
        ++out.ignored;
        continue;
      }
      out.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                               base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned int c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], m, out);
}

RawMesh readWithAssimp(const std::string& path) {
  Assimp::Importer importer;
  // Validation runs after the check for an empty scene, whose own message is clearer than assimp's.
  // Triangulation runs last, on validated and consistent faces: assimp 5.2.5's triangulation aborts the
  // process (an internal assertion) on a mesh flagged as holding polygons that holds none, which its PLY
  // reader produces from malformed face lists (found by fuzzing).
  const aiScene* scene = importer.ReadFile(path, 0);
  const std::string format = lowerExtension(path).substr(1);
  std::string upper = format;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
  if (scene == nullptr)
    refuse(path, "assimp could not read the file as " + upper + ": " + importer.GetErrorString());
  if (scene->mNumMeshes > 0) scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure);
  if (scene == nullptr)
    refuse(path, "assimp found the file's " + upper + " data invalid: " + importer.GetErrorString());
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    bool polygon = false;
    for (unsigned int f = 0; f < mesh.mNumFaces; ++f) polygon = polygon || mesh.mFaces[f].mNumIndices > 3;
    if (polygon != ((mesh.mPrimitiveTypes & aiPrimitiveType_POLYGON) != 0))
      refuse(path, "the " + upper +
                       " file's face list is malformed (assimp read faces that do not match "
                       "their declared kinds); export the mesh again");
  }
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
  if (scene == nullptr)
    refuse(path, "assimp could not triangulate the file's " + upper + " faces: " + importer.GetErrorString());
  RawMesh raw;
  if (scene->mRootNode != nullptr) collect(*scene, *scene->mRootNode, aiMatrix4x4(), raw);
  if (raw.triangles.empty())
    refuse(path, "the file holds no triangles (assimp read it as " + upper + " but found " +
                     (raw.ignored > 0 ? std::to_string(raw.ignored) + " points or lines only"
                                      : std::string("no faces")) +
                     "); is it really a mesh in the " + upper + " format?");
  return raw;
}

void checkSize(const std::string& path, double diagonalMetres, LengthUnit units, double scale) {
  if (diagonalMetres >= kMinMeshDiagonal && diagonalMetres <= kMaxMeshDiagonal) return;
  const double inFileUnits = diagonalMetres / (metresPerUnit(units) * scale);
  std::string suggestion;
  double bestScore = 0;
  for (LengthUnit u : {LengthUnit::Millimetre, LengthUnit::Metre, LengthUnit::Inch}) {
    if (u == units) continue;
    const double d = inFileUnits * metresPerUnit(u) * scale;
    if (d < kMinMeshDiagonal || d > kMaxMeshDiagonal) continue;
    const double score = std::abs(std::log(d / 0.1)); // closest to a 10 cm container
    if (suggestion.empty() || score < bestScore) {
      bestScore = score;
      suggestion = std::string("with units '") + unitName(u) + "' it would be " + formatLength(d) +
                   ": did you mean units: " + unitName(u) + "?";
    }
  }
  if (suggestion.empty()) suggestion = "no unit of m, mm, in brings it into range: check the scale";
  std::ostringstream msg;
  msg << "the mesh's bounding-box diagonal is " << formatLength(diagonalMetres) << " with units '"
      << unitName(units) << "'" << (scale != 1.0 ? " and scale " + std::to_string(scale) : std::string())
      << ", outside the plausible range 1 mm to 10 m for a container; " << suggestion;
  refuse(path, msg.str(), "units");
}

// A container is one cavity: one outer wall and the inserts inside it. Many closed surfaces are refused
// before their nesting is worked out (that costs up to components x triangles), and so are several
// surfaces side by side, which would be separate cavities taken for one container.
void checkCavityCount(const std::string& path, const TriangleMesh& mesh, const MeshTopology& topo) {
  const int nc = topo.componentCount();
  if (nc > kMaxMeshComponents)
    refuse(path, "the mesh holds " + std::to_string(nc) +
                     " separate closed surfaces; a container is one cavity with at most " +
                     std::to_string(kMaxMeshComponents - 1) +
                     " inserts inside it. Is it a mesh of the particles or of a solid part?");
  const std::vector<int> depth = nestingDepths(mesh, topo);
  const int outer = static_cast<int>(std::count(depth.begin(), depth.end(), 0));
  if (outer > 1)
    refuse(path, "the mesh holds " + std::to_string(outer) +
                     " separate cavities (closed surfaces not inside one another); a container is one "
                     "cavity: keep one outer wall and put the others in scenarios of their own");
}

} // namespace

ImportedMesh importMesh(const std::string& path, const MeshImportOptions& options) {
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    refuse(path, "the scale must be positive and finite, got " + std::to_string(options.scale), "scale");
  const MeshTransform& tf = options.transform;
  if (!tf.axis.allFinite() || !std::isfinite(tf.angle) || !tf.translation.allFinite())
    refuse(path, "the transform must be finite", "transform");
  if (tf.angle != 0 && !(tf.axis.norm() > 0)) refuse(path, "the rotation axis must not be zero", "transform");

  checkFile(path);
  RawMesh raw = readWithAssimp(path);

  ImportedMesh result;
  MeshImportReport& rep = result.report;
  rep.fileTriangles = static_cast<int>(raw.triangles.size());
  rep.fileVertices = static_cast<int>(raw.vertices.size());
  rep.ignoredPrimitives = raw.ignored;
  if (raw.ignored > 0) rep.notes.push_back("ignored " + std::to_string(raw.ignored) + " points and lines");

  TriangleMesh mesh(std::move(raw.vertices), std::move(raw.triangles));
  mesh.scale(metresPerUnit(options.units) * options.scale);
  if (options.checkSize) checkSize(path, mesh.boundingBox().diagonal(), options.units, options.scale);
  if (tf.angle != 0 || !tf.translation.isZero()) {
    const Mat3 rotation =
        tf.angle != 0 ? Mat3(Eigen::AngleAxisd(tf.angle, tf.axis.normalized())) : Mat3(Mat3::Identity());
    mesh.transform(rotation, tf.translation);
  }

  WeldResult weld = weldVertices(mesh, options.weldTolerance);
  rep.mergedVertices = weld.mergedVertices;
  rep.droppedDegenerate = weld.droppedDegenerate;
  rep.weldTolerance = weld.tolerance;
  if (weld.mesh.empty())
    refuse(path, "all " + std::to_string(rep.fileTriangles) + " triangles are degenerate (zero area)");
  if (weld.droppedDegenerate > 0)
    rep.notes.push_back("dropped " + std::to_string(weld.droppedDegenerate) +
                        " degenerate (zero-area) triangles");
  mesh = std::move(weld.mesh);

  {
    const MeshTopology topo(mesh);
    if (!topo.isWatertight()) {
      std::ostringstream msg;
      msg << "the surface is not watertight: ";
      if (topo.boundaryEdgeCount() > 0) {
        const MeshEdge* open = nullptr;
        for (const MeshEdge& e : topo.edges()) {
          if (e.useCount == 1) {
            open = &e;
            break;
          }
        }
        msg << topo.boundaryEdgeCount() << (topo.boundaryEdgeCount() == 1 ? " edge belongs" : " edges belong")
            << " to one triangle only (holes), e.g. the edge from " << formatPoint(mesh.vertex(open->v0))
            << " to " << formatPoint(mesh.vertex(open->v1));
      }
      if (topo.nonManifoldEdgeCount() > 0) {
        msg << (topo.boundaryEdgeCount() > 0 ? "; " : "") << topo.nonManifoldEdgeCount()
            << (topo.nonManifoldEdgeCount() == 1 ? " edge is" : " edges are")
            << " shared by more than two triangles (duplicate or touching faces)";
      }
      msg << ". A container must be a closed surface: close it in the CAD tool or a mesh repair tool and "
             "export again";
      if (rep.droppedDegenerate > 0)
        msg << " (pdamp dropped " << rep.droppedDegenerate
            << " degenerate triangles first; if the surface needed them, repair those too)";
      refuse(path, msg.str());
    }
    if (!topo.isConsistentlyOriented()) {
      TriangleMesh trial = mesh;
      const OrientationFix fix = makeOrientationConsistent(trial, topo);
      if (!fix.orientable)
        refuse(path,
               "inconsistent normals that cannot be fixed: " + std::to_string(topo.inconsistentEdgeCount()) +
                   " edges join triangles wound the same way, and no flip of whole triangles makes the "
                   "surface consistent (it is not orientable or overlaps itself)");
      if (options.inconsistentOrientation == OrientationPolicy::Refuse)
        refuse(path, "inconsistent normals: " + std::to_string(fix.flippedTriangles) + " of " +
                         std::to_string(mesh.triangleCount()) +
                         " triangles are wound opposite to their neighbours (" +
                         std::to_string(topo.inconsistentEdgeCount()) + " edges disagree)");
      mesh = std::move(trial);
      rep.reorientedTriangles = fix.flippedTriangles;
      rep.notes.push_back("fixed the orientation of " + std::to_string(fix.flippedTriangles) +
                          " triangles wound opposite to their neighbours");
    }
  }
  {
    const MeshTopology topo(mesh);
    checkCavityCount(path, mesh, topo);
    const std::vector<int> flipped = orientIntoCavity(mesh, topo);
    // After the flip an outer wall faces into its own volume (< 0), an insert out of its own (> 0).
    const Vec3 o = mesh.boundingBox().centre();
    std::vector<double> volume(static_cast<std::size_t>(topo.componentCount()), 0.0);
    for (int t = 0; t < mesh.triangleCount(); ++t)
      volume[topo.componentOf(t)] +=
          (mesh.corner(t, 0) - o).dot((mesh.corner(t, 1) - o).cross(mesh.corner(t, 2) - o));
    for (int c : flipped) {
      if (volume[c] < 0) {
        rep.flippedIntoCavity = true;
      } else {
        ++rep.flippedInserts;
      }
    }
    if (rep.flippedIntoCavity)
      rep.notes.push_back("the normals pointed out of the cavity (the usual CAD convention for a solid); "
                          "flipped them to point into the cavity, towards the particles");
    if (rep.flippedInserts > 0)
      rep.notes.push_back("flipped " + std::to_string(rep.flippedInserts) +
                          " insert surfaces to face out of the insert, into the cavity");
  }
  result.mesh = std::move(mesh);
  return result;
}

} // namespace pdamp
