#pragma once
// Helpers for the geometry tests: scratch files in the build tree, independent OBJ/PLY writers (the import
// must read what a third-party tool would write), and InputError checks.
#include "core/Errors.h"
#include "geometry/TriangleMesh.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <string>
#include <vector>

namespace pdamp::test {

// A path in <build>/test-meshes/, created on first use.
inline std::string scratchPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(PDAMP_BINARY_DIR) / "test-meshes";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream os(path, std::ios::binary);
  os << text;
}

// Wavefront OBJ, 1-based indices, coordinates multiplied by `scale`.
inline void writeObj(const TriangleMesh& mesh, const std::string& path, double scale = 1.0) {
  std::ofstream os(path);
  os << std::setprecision(std::numeric_limits<double>::max_digits10) << "# pdamp test\no box\n";
  for (const Vec3& v : mesh.vertices())
    os << "v " << v.x() * scale << " " << v.y() * scale << " " << v.z() * scale << "\n";
  for (const auto& t : mesh.triangles()) os << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

// ASCII PLY with a vertex and a face element.
inline void writePly(const TriangleMesh& mesh, const std::string& path, double scale = 1.0) {
  std::ofstream os(path);
  os << "ply\nformat ascii 1.0\ncomment pdamp test\nelement vertex " << mesh.vertexCount()
     << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << mesh.triangleCount()
     << "\nproperty list uchar int vertex_indices\nend_header\n";
  os << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const Vec3& v : mesh.vertices())
    os << v.x() * scale << " " << v.y() * scale << " " << v.z() * scale << "\n";
  for (const auto& t : mesh.triangles()) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

// Runs f, expects an InputError whose message contains every one of `parts`; returns the message.
inline std::string expectInputError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const std::string& p : parts)
      EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
    return what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected InputError, nothing thrown";
  return {};
}

// Every normal points into the cavity: towards `inside` (a point of a convex cavity).
inline bool normalsPointTowards(const TriangleMesh& mesh, const Vec3& inside) {
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Vec3 centroid = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    if (!(mesh.normal(t).dot(inside - centroid) > 0)) return false;
  }
  return true;
}

} // namespace pdamp::test
