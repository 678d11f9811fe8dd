#include "geometry/MeshExport.h"

#include "core/Errors.h"

#include <array>
#include <bit>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <string>

namespace pdamp {

namespace {

void putU32(std::ofstream& os, std::uint32_t x) {
  const std::array<char, 4> bytes{static_cast<char>(x & 0xffu), static_cast<char>((x >> 8) & 0xffu),
                                  static_cast<char>((x >> 16) & 0xffu), static_cast<char>((x >> 24) & 0xffu)};
  os.write(bytes.data(), 4);
}

// Little-endian IEEE float, as the STL format requires, on any host.
void putFloat(std::ofstream& os, double x) {
  putU32(os, std::bit_cast<std::uint32_t>(static_cast<float>(x)));
}

} // namespace

void writeStl(const TriangleMesh& mesh, const std::string& path, const StlWriteOptions& options) {
  std::ofstream os(path, options.format == StlFormat::Binary ? std::ios::binary : std::ios::out);
  if (!os) throw InputError(path, 0, "", "cannot open the file for writing");
  const double toFile = 1.0 / metresPerUnit(options.units);
  const int nt = mesh.triangleCount();
  auto corner = [&](int t, int k) -> const Vec3& {
    // Reversing a triangle = swapping corners 1 and 2.
    const int kk = options.outwardNormals && k > 0 ? 3 - k : k;
    return mesh.corner(t, kk);
  };
  if (options.format == StlFormat::Binary) {
    // The header must not start with "solid", or readers take the file for ASCII.
    std::string header =
        "pdamp binary STL, units " + std::string(unitName(options.units)) +
        (options.outwardNormals ? ", normals out of the cavity solid" : ", normals into the cavity");
    header.resize(80, ' ');
    os.write(header.data(), 80);
    putU32(os, static_cast<std::uint32_t>(nt));
    for (int t = 0; t < nt; ++t) {
      const Vec3 n = options.outwardNormals ? Vec3(-mesh.normal(t)) : mesh.normal(t);
      for (int i = 0; i < 3; ++i) putFloat(os, n[i]);
      for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 3; ++i) putFloat(os, corner(t, k)[i] * toFile);
      }
      const std::array<char, 2> attribute{0, 0};
      os.write(attribute.data(), 2);
    }
  } else {
    os << std::setprecision(std::numeric_limits<double>::max_digits10);
    os << "solid " << options.solidName << "\n";
    for (int t = 0; t < nt; ++t) {
      const Vec3 n = options.outwardNormals ? Vec3(-mesh.normal(t)) : mesh.normal(t);
      // + 0.0 writes -0 as 0.
      os << "  facet normal " << n.x() + 0.0 << " " << n.y() + 0.0 << " " << n.z() + 0.0
         << "\n    outer loop\n";
      for (int k = 0; k < 3; ++k) {
        const Vec3 p = corner(t, k) * toFile;
        os << "      vertex " << p.x() + 0.0 << " " << p.y() + 0.0 << " " << p.z() + 0.0 << "\n";
      }
      os << "    endloop\n  endfacet\n";
    }
    os << "endsolid " << options.solidName << "\n";
  }
  os.close();
  if (!os) throw InputError(path, 0, "", "writing the file failed (disk full or no permission?)");
}

} // namespace pdamp
