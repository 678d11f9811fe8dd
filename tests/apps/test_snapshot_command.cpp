// `pdamp snapshot`: on a small results file it writes a PNG (signature and size checked), picks the crossing
// asked for, and bad input (missing file, point out of range, no snapshots, a crossing the file lacks) stops
// with exit code 2 and a message naming the file and what is allowed.
#include "geometry/ProceduralMeshes.h"
#include "results/ResultsWriter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const std::string kPdamp = std::string(PDAMP_BINARY_DIR) + "/pdamp";

class TempDir {
public:
  TempDir()
      : path_(fs::temp_directory_path() / ("pdamp-snap-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  fs::path path_;
};

struct Outcome {
  int exitCode = -1;
  std::string output; // stdout and stderr
};

// Runs `pdamp snapshot ARGS` (no file name here needs shell quoting).
Outcome snapshot(const std::string& args) {
  Outcome o;
  FILE* p = ::popen((kPdamp + " snapshot " + args + " 2>&1").c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) o.output += buf.data();
  const int status = ::pclose(p);
  o.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

bool plottingAvailable() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, h5py, numpy' >/dev/null 2>&1") == 0;
}

// One point at 100 Hz with a 4 x 2 x 2 block of spheres in a 40 mm box, snapshots at the x = 0 crossings
// (t = 0.02 s at +V, 0.025 s at -V) or, with `onlyPlus`, at the +V crossing alone.
std::string writeResults(const TempDir& dir, bool snapshots = true, bool onlyPlus = false) {
  const std::string path = dir.file(snapshots ? (onlyPlus ? "plus.h5" : "small.h5") : "bare.h5");
  ResultsWriter w(path, ResultsHeader{"test", "small", "", "", Vec3(0, 0, -9.81)});
  PointRecord p;
  p.frequencyHz = 100;
  p.amplitude = 2.5e-4;
  p.gamma = 10;
  p.direction = Vec3(1, 0, 0);
  p.dt = 1e-6;
  p.motionMode = "bouncing-bed";
  if (snapshots) {
    const TriangleMesh box = makeBox(Vec3(0.04, 0.04, 0.04));
    ContainerSurface surface;
    surface.vertices.assign(box.vertices().begin(), box.vertices().end());
    surface.triangles.assign(box.triangles().begin(), box.triangles().end());
    w.writeContainerSurface(surface);
    const double omega = 2 * std::numbers::pi * p.frequencyHz, V = p.amplitude * omega;
    for (double t : onlyPlus ? std::vector<double>{0.02} : std::vector<double>{0.02, 0.025}) {
      ParticleSnapshot s;
      s.time = t;
      const Vec3 vc = V * std::cos(omega * t) * p.direction;
      for (int i = 0; i < 16; ++i) {
        s.position.emplace_back(-0.015 + 0.01 * (i % 4), -0.005 + 0.01 * ((i / 4) % 2),
                                -0.015 + 0.01 * (i / 8));
        s.radius.push_back(0.005);
        s.velocity.emplace_back(V * (i % 4) / 3.0, 0.0, 0.02 * i);
        s.relativeVelocity.push_back(s.velocity.back() - vc);
      }
      w.writeSnapshot(0, s);
    }
  }
  w.appendPoint(p);
  w.finish();
  return path;
}

bool isPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 8> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  const std::array<unsigned char, 8> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return in.gcount() == 8 && head == png;
}

TEST(SnapshotCommand, WritesAPngOfTheCrossingAskedFor) {
  if (!plottingAvailable()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib, h5py and numpy";
  TempDir dir;
  const std::string results = writeResults(dir);
  for (const char* view : {"", " --relative", " --absolute"}) {
    const std::string png = dir.file("both.png");
    fs::remove(png);
    const Outcome o = snapshot(results + view + " --out " + png);
    SCOPED_TRACE(view);
    ASSERT_EQ(o.exitCode, 0) << o.output;
    EXPECT_TRUE(isPng(png)) << o.output;
    EXPECT_GT(fs::file_size(png), 10000u);
    EXPECT_NE(o.output.find("snapshot 0 (t = 0.02 s, x = 0, moving at +V)"), std::string::npos) << o.output;
  }
  const Outcome minus = snapshot(results + " --crossing - --out " + dir.file("minus.png"));
  ASSERT_EQ(minus.exitCode, 0) << minus.output;
  EXPECT_NE(minus.output.find("snapshot 1 (t = 0.025 s, x = 0, moving at -V)"), std::string::npos)
      << minus.output;
  EXPECT_TRUE(isPng(dir.file("minus.png")));
  // Without --out the picture goes beside the results file, named for what it shows.
  for (const auto& [args, name] : {std::pair<std::string, std::string>{"", "small_point0_plusV.png"},
                                   {" --snapshot 1", "small_point0_snapshot1.png"}}) {
    const Outcome o = snapshot(results + args);
    ASSERT_EQ(o.exitCode, 0) << o.output;
    EXPECT_TRUE(isPng(dir.file(name))) << name;
  }
}

TEST(SnapshotCommand, ACrossingTheFileLacksIsBadInputNamingWhatThereIs) {
  if (!plottingAvailable()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib, h5py and numpy";
  TempDir dir;
  const std::string results = writeResults(dir, true, true);
  const Outcome o = snapshot(results + " --crossing - --out " + dir.file("x.png"));
  EXPECT_EQ(o.exitCode, 2) << o.output;
  EXPECT_NE(o.output.find(results), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("no snapshot at an x = 0 crossing at -V"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("--snapshot 0..0"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir.file("x.png")));
}

TEST(SnapshotCommand, BadInputIsExitCode2NamingTheFileAndWhatIsAllowed) {
  TempDir dir;
  const std::string results = writeResults(dir);
  const std::string bare = writeResults(dir, false);
  const std::string missing = dir.file("missing.h5");
  struct Case {
    std::string args, fragment;
  };
  const std::vector<Case> cases{
      {missing, missing + ": no such results file"},
      {results + " --point 3", results + ": no point 3; the file has 1 point(s) (--point 0 to 0)"},
      {bare, bare + ": point 0 has no particle snapshots; record them with `pdamp run SCENARIO --snapshots"},
      {results + " --snapshot 5", results + ": point 0 has no snapshot 5 (--snapshot 0 to 1)"},
      {results + " --crossing x", "--crossing needs + (x = 0 at +V) or - (x = 0 at -V), got 'x'"},
      {results + " --crossing + --snapshot 0", "give either --crossing or --snapshot, not both"},
      {results + " --point -1", "--point needs an integer >= 0, got '-1'"},
      {results + " --colour red", "unknown option '--colour'"},
      {"", "no results file given"},
      {results + " --out " + dir.file("nowhere/x.png"), "the folder"},
  };
  for (const Case& c : cases) {
    const Outcome o = snapshot(c.args);
    SCOPED_TRACE(c.args);
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find(c.fragment), std::string::npos) << o.output;
  }
}

} // namespace
} // namespace pdamp
