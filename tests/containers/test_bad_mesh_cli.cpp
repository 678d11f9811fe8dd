// Broken container meshes seen from the command line. The test writes a corpus of bad files (each a mistake a
// CAD export or a user makes) into a temporary directory, puts each into a scenario with `shape: mesh`, and
// runs `pdamp run` on it. A refused mesh must stop the run with exit code 2 and one error line naming the
// file and the problem, and leave no results file that reads as complete. A mesh the import repairs
// (docs/meshes.md: wrong-way or mixed winding on a closed surface) must run and say in the summary what it
// fixed.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Point = std::array<double, 3>;
using Triangle = std::array<Point, 3>;

// The 40 mm cube centred on the origin, in mm, normals out of the solid (the usual CAD export of the cavity).
std::vector<Triangle> cube(double half = 20.0) {
  const double h = half;
  const std::array<Point, 8> v{
      {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::vector<Triangle> out;
  for (const auto& f : faces) out.push_back({v[f[0]], v[f[1]], v[f[2]]});
  return out;
}

// The six-vertex real projective plane: 10 triangles, every edge in exactly two (closed), but no orientation
// makes neighbours agree. In space it must pass through itself; the import only needs its topology.
std::vector<Triangle> projectivePlane() {
  const std::array<Point, 6> p{
      {{0, 0, 20}, {19, 0, 6}, {6, 18, -6}, {-16, 11, -6}, {-16, -11, -6}, {6, -18, -6}}};
  const int faces[10][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
                            {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}};
  std::vector<Triangle> out;
  for (const auto& f : faces) out.push_back({p[f[0]], p[f[1]], p[f[2]]});
  return out;
}

std::vector<Triangle> shifted(std::vector<Triangle> tris, const Point& by) {
  for (Triangle& t : tris)
    for (Point& p : t)
      for (int k = 0; k < 3; ++k) p[static_cast<std::size_t>(k)] += by[static_cast<std::size_t>(k)];
  return tris;
}

// ASCII STL as a third-party tool writes it (facet normals left zero: readers recompute them).
void writeStl(const fs::path& path, const std::vector<Triangle>& tris, double scale = 1.0) {
  std::ofstream os(path);
  os.precision(17);
  os << "solid corpus\n";
  for (const Triangle& t : tris) {
    os << " facet normal 0 0 0\n  outer loop\n";
    for (const Point& p : t)
      os << "   vertex " << scale * p[0] << " " << scale * p[1] << " " << scale * p[2] << "\n";
    os << "  endloop\n endfacet\n";
  }
  os << "endsolid corpus\n";
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream os(path, std::ios::binary);
  os << bytes;
}

std::string readFile(const fs::path& path) {
  std::ifstream is(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>()};
}

std::vector<std::string> nonEmptyLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

struct CliResult {
  int exitCode = -1;
  std::string out, err;
};

// Runs the pdamp binary with `args`, stdout and stderr captured in files beside the scenario.
CliResult pdamp(const std::string& args, const fs::path& capture) {
  const fs::path out = capture.string() + ".out", err = capture.string() + ".err";
  const std::string cmd =
      "'" PDAMP_BINARY_DIR "/pdamp' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

class BadMeshCli : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("pdamp-bad-mesh-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // A scenario in the corpus directory with the baseline's materials and contact, a small bed (four spheres
  // in ordered layers, one period: a mesh that imports runs in a fraction of a second) and the given mesh.
  static fs::path scenario(const std::string& name, const std::string& meshFile, const std::string& units) {
    const fs::path path = dir_ / (name + ".yaml");
    std::ofstream os(path);
    os << "name: " << name << "\n"
       << "container:\n  shape: mesh\n  mesh: {file: " << meshFile << ", units: " << units << "}\n"
       << "  material: AL6060\n"
       << "particles: [{count: 4, radius: 0.005, material: S235}]\n"
       << "materials:\n"
       << "  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}\n"
       << "  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}\n"
       << "contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}\n"
       << "excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}\n"
       << "gravity: [0, 0, -9.81]\n"
       << "simulation: {periods: 1, discard_periods: 0}\n"
       << "initial_state: {fill: ordered}\n";
    return path;
  }

  static CliResult run(const std::string& name, const std::string& meshFile, const std::string& units) {
    const fs::path yaml = scenario(name, meshFile, units);
    return pdamp("run '" + yaml.string() + "' --out '" + results(name).string() + "'", dir_ / name);
  }

  static fs::path results(const std::string& name) { return dir_ / (name + ".h5"); }

  // Exit code 2, one error line naming the mesh file and every part of the problem, nothing readable left.
  static void expectRefused(const std::string& name, const std::string& meshFile, const std::string& units,
                            const std::vector<std::string>& problem) {
    SCOPED_TRACE(name + " (" + meshFile + ", units " + units + ")");
    const CliResult r = run(name, meshFile, units);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    const std::vector<std::string> lines = nonEmptyLines(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    const std::string& line = lines[0];
    EXPECT_EQ(line.rfind("pdamp: input error: ", 0), 0u) << line;
    EXPECT_NE(line.find(meshFile), std::string::npos)
        << "the error does not name " << meshFile << ": " << line;
    for (const std::string& p : problem)
      EXPECT_NE(line.find(p), std::string::npos) << "'" << p << "' not in: " << line;
    if (fs::exists(results(name))) {
      const CliResult show = pdamp("show '" + results(name).string() + "'", dir_ / (name + "-show"));
      EXPECT_NE(show.exitCode, 0) << "a refused run left a results file that reads as complete:\n"
                                  << show.out;
    }
  }

  // Exit code 0, the import's note in the run summary, a complete results file.
  static void expectRepaired(const std::string& name, const std::string& meshFile,
                             const std::vector<std::string>& notes) {
    SCOPED_TRACE(name + " (" + meshFile + ")");
    const CliResult r = run(name, meshFile, "mm");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const std::string& n : notes)
      EXPECT_NE(r.out.find("mesh import: " + n), std::string::npos) << "note '" << n << "' not in:\n"
                                                                    << r.out;
    EXPECT_EQ(pdamp("show '" + results(name).string() + "'", dir_ / (name + "-show")).exitCode, 0);
  }

  void SetUp() override {
    ASSERT_TRUE(fs::exists(PDAMP_BINARY_DIR "/pdamp"))
        << "the test runs the pdamp binary: build the pdamp target";
  }

  static fs::path dir_;
};

fs::path BadMeshCli::dir_;

TEST_F(BadMeshCli, OpenSurfaceIsRefused) {
  std::vector<Triangle> open = cube();
  open.erase(open.begin(), open.begin() + 2); // the floor
  writeStl(dir_ / "open_cube.stl", open);
  expectRefused("open", "open_cube.stl", "mm",
                {"the surface is not watertight", "4 edges belong to one triangle only (holes)"});
}

TEST_F(BadMeshCli, TwoCubesSharingAnEdgeAreRefused) {
  // Closed, but the shared edge belongs to four triangles: no side of it is "the" cavity.
  std::vector<Triangle> pair = shifted(cube(10.0), {-10, -10, 0});
  const std::vector<Triangle> other = shifted(cube(10.0), {10, 10, 0});
  pair.insert(pair.end(), other.begin(), other.end());
  writeStl(dir_ / "edge_pair.stl", pair);
  expectRefused("non-manifold", "edge_pair.stl", "mm",
                {"the surface is not watertight", "shared by more than two triangles"});
}

TEST_F(BadMeshCli, NonOrientableSurfaceIsRefused) {
  writeStl(dir_ / "projective_plane.stl", projectivePlane());
  expectRefused("non-orientable", "projective_plane.stl", "mm",
                {"inconsistent normals that cannot be fixed", "not orientable"});
}

TEST_F(BadMeshCli, OutwardNormalsAreFlippedAndRun) {
  writeStl(dir_ / "outward_cube.stl", cube());
  expectRepaired("outward", "outward_cube.stl", {"the normals pointed out of the cavity"});
}

TEST_F(BadMeshCli, InconsistentWindingIsFixedAndRuns) {
  std::vector<Triangle> mixed = cube();
  for (int k : {4, 5})
    std::swap(mixed[static_cast<std::size_t>(k)][1], mixed[static_cast<std::size_t>(k)][2]);
  writeStl(dir_ / "mixed_cube.stl", mixed);
  expectRepaired("mixed", "mixed_cube.stl",
                 {"fixed the orientation of 2 triangles wound opposite to their neighbours",
                  "the normals pointed out of the cavity"});
}

TEST_F(BadMeshCli, EmptyFileIsRefused) {
  writeBytes(dir_ / "empty.stl", "");
  expectRefused("empty", "empty.stl", "mm", {"the mesh file is empty"});
}

TEST_F(BadMeshCli, GarbageBytesAreRefused) {
  std::string bytes;
  unsigned state = 12345;
  for (int k = 0; k < 1000; ++k) {
    state = state * 1103515245u + 12345u;
    bytes.push_back(static_cast<char>(state >> 24));
  }
  writeBytes(dir_ / "garbage.stl", bytes);
  expectRefused("garbage", "garbage.stl", "mm", {"assimp could not read the file as STL"});
}

TEST_F(BadMeshCli, StepFileIsRefused) {
  writeBytes(dir_ / "part.step", "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n");
  expectRefused("step", "part.step", "mm", {"assimp cannot read STEP or IGES files", "export", "as STL"});
}

TEST_F(BadMeshCli, AllDegenerateTrianglesAreRefused) {
  const std::vector<Triangle> flat{{{{0, 0, 0}, {10, 0, 0}, {20, 0, 0}}},   // collinear
                                   {{{0, 0, 0}, {0, 0, 0}, {5, 5, 5}}},     // a repeated vertex
                                   {{{1, 1, 1}, {2, 2, 2}, {30, 30, 30}}}}; // collinear
  writeStl(dir_ / "degenerate.stl", flat);
  expectRefused("degenerate", "degenerate.stl", "mm", {"all 3 triangles are degenerate"});
}

TEST_F(BadMeshCli, MillimetreCoordinatesDeclaredMetresAreRefused) {
  writeStl(dir_ / "cube_in_mm.stl", cube());
  expectRefused("mm-as-m", "cube_in_mm.stl", "m",
                {"key 'units'", "69.3 m with units 'm'", "did you mean units: mm?"});
}

TEST_F(BadMeshCli, MetreCoordinatesDeclaredMillimetresAreRefused) {
  writeStl(dir_ / "cube_in_m.stl", cube(), 1e-3);
  expectRefused("m-as-mm", "cube_in_m.stl", "mm",
                {"key 'units'", "69.3 um with units 'mm'", "did you mean units: m?"});
}

TEST_F(BadMeshCli, MissingFileIsRefused) {
  expectRefused("missing", "no_such_cavity.stl", "mm", {"key 'container.mesh.file'", "not found"});
  EXPECT_FALSE(fs::exists(results("missing"))); // refused while loading, before any results file
}

} // namespace
