// Hostile inputs replayed with a deadline: every parse runs in a child process with a wall-clock alarm and
// an address-space cap, so an input that makes a reader spin (yaml-cpp 0.7's LoadAll on a lone ',') or grow
// without bound fails this test in seconds instead of hanging the suite or exhausting the machine.
//
// - every file of the scenario corpus tests/scenarios/bad/ must be refused (or, for files whose mistake is
//   found when the bed is prepared, accepted) by the loader within the deadline;
// - mesh import stays bounded for many components and refuses what is not one cavity.
#include "core/Errors.h"
#include "fuzz/Entries.h"
#include "geometry/MeshExport.h"
#include "geometry/MeshImport.h"
#include "geometry/ProceduralMeshes.h"
#include "geometry/TriangleMesh.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/Study.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PDAMP_ASAN_BY_FEATURE 1 // clang's spelling of __SANITIZE_ADDRESS__
#endif
#endif

namespace {

// A parse that has not finished after this long is hung: every corpus input is refused in milliseconds, and
// the slowest legitimate one here (12 000 tetrahedra through assimp) takes well under a second.
constexpr unsigned kDeadlineSeconds = 20;
// 4 GB of address space: far above any of these parses (tens of MB), far below what a runaway allocation
// reaches in the deadline.
constexpr rlim_t kAddressSpace = rlim_t{4} << 30;

// What the child reports through its exit code.
enum Outcome : int { kAccepted = 0, kRefused = 2, kOtherError = 3 };

struct ChildResult {
  bool hung = false;    // killed by the alarm
  bool crashed = false; // killed by any other signal (e.g. out of memory under the cap)
  int exitCode = -1;
  std::string message; // the InputError's text
};

// Runs `parse` in a child; it returns normally (accepted) or throws (InputError: refused).
ChildResult inChild(const std::function<void()>& parse, const fs::path& messageFile) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::alarm(kDeadlineSeconds);
#if !defined(__SANITIZE_ADDRESS__) && !defined(PDAMP_ASAN_BY_FEATURE)
    // (AddressSanitizer reserves terabytes of address space for its shadow: no cap under it.)
    const rlimit cap{kAddressSpace, kAddressSpace};
    ::setrlimit(RLIMIT_AS, &cap);
#endif
    int code = kAccepted;
    std::string message;
    try {
      parse();
    } catch (const pdamp::InputError& e) {
      code = kRefused;
      message = e.what();
    } catch (const std::exception& e) {
      code = kOtherError;
      message = e.what();
    }
    std::ofstream(messageFile) << message;
    std::_Exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ChildResult r;
  if (WIFSIGNALED(status)) {
    r.hung = WTERMSIG(status) == SIGALRM;
    r.crashed = !r.hung;
    return r;
  }
  r.exitCode = WEXITSTATUS(status);
  std::ifstream in(messageFile);
  std::getline(in, r.message, '\0');
  return r;
}

fs::path scratchDir() {
  return fs::temp_directory_path() / ("pdamp-hostile-" + std::to_string(::getpid()));
}

fs::path scratch(const std::string& name) {
  fs::create_directories(scratchDir());
  return scratchDir() / name;
}

// Removes the scratch files once all tests have run (the children leave through _Exit and never get here).
class ScratchCleanup : public ::testing::Environment {
public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratchDir(), ec);
  }
};
[[maybe_unused]] const ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

std::vector<fs::path> scenarioCorpus() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(PDAMP_SOURCE_DIR) / "tests/scenarios/bad"))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Finished in time, refused with InputError, the message holding `fragment`.
void expectRefused(const ChildResult& r, const std::string& fragment) {
  ASSERT_FALSE(r.hung) << "did not finish within " << kDeadlineSeconds << " s";
  ASSERT_FALSE(r.crashed) << "killed (memory beyond the cap?)";
  EXPECT_EQ(r.exitCode, kRefused) << r.message;
  EXPECT_NE(r.message.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << r.message;
}

bool foundAtBedStage(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  return first.find("stage: bed") != std::string::npos;
}

} // namespace

TEST(HostileInputs, EveryBadScenarioIsRefusedWithinTheDeadline) {
  const std::vector<fs::path> corpus = scenarioCorpus();
  ASSERT_FALSE(corpus.empty());
  for (const fs::path& file : corpus) {
    SCOPED_TRACE(file.filename().string());
    const ChildResult r =
        inChild([&] { (void)pdamp::loadStudy(file.string()); }, scratch(file.stem().string() + ".msg"));
    ASSERT_FALSE(r.hung) << "the loader did not finish within " << kDeadlineSeconds << " s";
    ASSERT_FALSE(r.crashed) << "the loader was killed (memory beyond the cap?)";
    EXPECT_EQ(r.exitCode, foundAtBedStage(file) ? kAccepted : kRefused) << r.message;
  }
}

TEST(HostileInputs, LoneCommaIsASyntaxErrorNotASpin) {
  expectRefused(
      inChild([] { (void)pdamp::loadScenarioText(",", "comma.yaml", "", {}); }, scratch("comma.msg")),
      "comma.yaml:1: YAML syntax error: unexpected ','");
}

namespace {

// n disjoint tetrahedra of edge 1 mm on a cubic grid of pitch 2 mm (23 per row): n closed surfaces, none
// inside another, in a block of a few cm (a plausible container size).
pdamp::TriangleMesh disjointTetrahedra(int n) {
  std::vector<pdamp::Vec3> v;
  std::vector<pdamp::TriangleMesh::Triangle> t;
  for (int k = 0; k < n; ++k) {
    const pdamp::Vec3 o(2e-3 * (k % 23), 2e-3 * ((k / 23) % 23), 2e-3 * (k / 529));
    const int b = static_cast<int>(v.size());
    v.push_back(o + pdamp::Vec3(0, 0, 0));
    v.push_back(o + pdamp::Vec3(1e-3, 0, 0));
    v.push_back(o + pdamp::Vec3(0, 1e-3, 0));
    v.push_back(o + pdamp::Vec3(0, 0, 1e-3));
    t.push_back({b, b + 2, b + 1});
    t.push_back({b, b + 1, b + 3});
    t.push_back({b, b + 3, b + 2});
    t.push_back({b + 1, b + 2, b + 3});
  }
  return {std::move(v), std::move(t)};
}

ChildResult importInChild(const pdamp::TriangleMesh& mesh, const std::string& name) {
  const fs::path stl = scratch(name + ".stl");
  pdamp::writeStl(mesh, stl.string());
  return inChild([&] { (void)pdamp::importMesh(stl.string(), pdamp::MeshImportOptions{}); },
                 scratch(name + ".msg"));
}

} // namespace

// 12 000 disjoint tetrahedra took 13 s (a winding number for every pair of components) and were then taken
// for one container; now they are refused before the nesting test, by their count.
TEST(HostileInputs, TwelveThousandSeparateSurfacesAreRefusedByTheirCount) {
  expectRefused(importInChild(disjointTetrahedra(12000), "tets12000"),
                "the mesh holds 12000 separate closed surfaces");
}

// Below the count limit the nesting test runs; surfaces side by side are separate cavities, not a container.
TEST(HostileInputs, SurfacesSideBySideAreSeparateCavities) {
  expectRefused(importInChild(disjointTetrahedra(200), "tets200"), "the mesh holds 200 separate cavities");
}

// One outer wall with an insert inside it is one cavity and still imports.
TEST(HostileInputs, AnInsertInsideTheWallIsOneCavity) {
  pdamp::TriangleMesh outer = pdamp::makeBox(pdamp::Vec3(0.04, 0.04, 0.04));
  const pdamp::TriangleMesh inner = pdamp::makeBox(pdamp::Vec3(0.01, 0.01, 0.01));
  std::vector<pdamp::Vec3> v(outer.vertices().begin(), outer.vertices().end());
  std::vector<pdamp::TriangleMesh::Triangle> t(outer.triangles().begin(), outer.triangles().end());
  const int b = static_cast<int>(v.size());
  for (const pdamp::Vec3& p : inner.vertices()) v.push_back(p);
  for (const auto& tri : inner.triangles()) t.push_back({tri[0] + b, tri[2] + b, tri[1] + b});
  const ChildResult r = importInChild(pdamp::TriangleMesh(std::move(v), std::move(t)), "insert");
  ASSERT_FALSE(r.hung);
  ASSERT_FALSE(r.crashed);
  EXPECT_EQ(r.exitCode, kAccepted) << r.message;
}

// The fuzz targets' regression inputs (fuzz/regressions/TARGET/), through the targets' own functions: each
// must end, accepted or refused with InputError, within the deadline.
TEST(HostileInputs, FuzzRegressionInputsReplay) {
  using Entry = void (*)(const std::uint8_t*, std::size_t);
  const std::map<std::string, Entry> targets{
      {"scenario", pdamp::fuzz::scenarioText}, {"set", pdamp::fuzz::setOverrides},
      {"mesh", pdamp::fuzz::meshFile},         {"state", pdamp::fuzz::stateFile},
      {"cor", pdamp::fuzz::corTable},          {"results", pdamp::fuzz::resultsFile}};
  const fs::path root = fs::path(PDAMP_SOURCE_DIR) / "fuzz/regressions";
  int replayed = 0;
  for (const auto& dir : fs::directory_iterator(root)) {
    const std::string target = dir.path().filename().string();
    ASSERT_TRUE(targets.count(target)) << "fuzz/regressions/" << target << " is no fuzz target";
    for (const auto& file : fs::directory_iterator(dir.path())) {
      SCOPED_TRACE(target + "/" + file.path().filename().string());
      std::ifstream in(file.path(), std::ios::binary);
      const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      const Entry entry = targets.at(target);
      const ChildResult r =
          inChild([&] { entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()); },
                  scratch(target + "-" + file.path().filename().string() + ".msg"));
      ASSERT_FALSE(r.hung) << "did not finish within " << kDeadlineSeconds << " s";
      ASSERT_FALSE(r.crashed);
      EXPECT_EQ(r.exitCode, kAccepted) << r.message; // the entry itself swallows InputError
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0);
}
