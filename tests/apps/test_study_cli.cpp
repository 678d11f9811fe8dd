// Studies through the real `pdamp run`: the same results (bit for bit, item by item) on one thread, two
// threads and two MPI ranks, and a study killed with SIGKILL part-way then run again ends with exactly the
// results of an uninterrupted run.
#include "results/ResultsReader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const std::string kPdamp = std::string(PDAMP_BINARY_DIR) + "/pdamp";
const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

// A small study: 2 cases x 2 x 2 points of 20 spheres, 5 periods each.
std::vector<std::string> studyArgs(const std::string& out) {
  return {"run",   kBaseline,
          "--out", out,
          "--set", "excitation={direction: [1, 0, 0], grid: {frequency_hz: [120, 400], gamma: [4, 15]}}",
          "--set", "simulation.periods=5",
          "--set", "simulation.discard_periods=1",
          "--set", "particles.0.count=20",
          "--set", "sweep={contact.friction.mu: [0.1, 0.3]}"};
}

std::string dir() {
  const fs::path d = fs::path(PDAMP_BINARY_DIR) / "test-study-cli";
  fs::create_directories(d);
  return d.string();
}

std::string quote(const std::string& a) {
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int run(const std::vector<std::string>& args, const std::string& prefix = "") {
  std::string cmd = prefix + quote(kPdamp);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every finished item's numbers, by item id.
std::map<std::int64_t, std::vector<double>> results(const std::string& path) {
  const ResultsReader r(path);
  std::map<std::int64_t, std::vector<double>> out;
  for (const PointRecord& p : r.points())
    out[p.itemId] = {p.frequencyHz,
                     p.gamma,
                     p.etaStar,
                     p.mEffRatio,
                     p.eDissPerCycle,
                     p.normalPerCycle,
                     p.frictionPerCycle,
                     static_cast<double>(p.steps),
                     static_cast<double>(p.caseIndex)};
  return out;
}

void expectSame(const std::map<std::int64_t, std::vector<double>>& a,
                const std::map<std::int64_t, std::vector<double>>& b, const char* what) {
  ASSERT_EQ(a.size(), 8u) << what;
  ASSERT_EQ(b.size(), 8u) << what;
  for (const auto& [id, v] : a) {
    ASSERT_TRUE(b.count(id)) << what << ": item " << id;
    for (std::size_t k = 0; k < v.size(); ++k)
      EXPECT_EQ(v[k], b.at(id)[k]) << what << ": item " << id << " field " << k;
  }
}

TEST(StudyCli, OneThreadTwoThreadsAndTwoMpiRanksGiveBitIdenticalResults) {
  const std::string one = dir() + "/threads1.h5", two = dir() + "/threads2.h5", mpi = dir() + "/mpi2.h5";
  auto args = [](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> a = studyArgs(out);
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  ASSERT_EQ(run(args(one, {"--threads", "1", "--fresh"})), 0);
  ASSERT_EQ(run(args(two, {"--threads", "2", "--fresh"})), 0);
  expectSame(results(one), results(two), "1 vs 2 threads");
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not installed";
  ASSERT_EQ(
      run(args(mpi, {"--fresh"}),
          "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
          "mpirun -np 2 --oversubscribe "),
      0);
  expectSame(results(one), results(mpi), "1 thread vs 2 MPI ranks");
  EXPECT_TRUE(ResultsReader(mpi).complete());
}

TEST(StudyCli, AStudyKilledPartWayAndRunAgainEndsWithTheUninterruptedResults) {
  const std::string whole = dir() + "/whole.h5", killed = dir() + "/killed.h5";
  ASSERT_EQ(run([&] {
              auto a = studyArgs(whole);
              a.push_back("--fresh");
              return a;
            }()),
            0);
  fs::remove(killed);
  // Start it, wait until some points are saved (not all), and kill it without warning.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::vector<std::string> a = studyArgs(killed);
    a.push_back("--threads");
    a.push_back("1");
    std::vector<char*> argv{const_cast<char*>(kPdamp.c_str())};
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execv(kPdamp.c_str(), argv.data());
    _exit(127);
  }
  std::size_t saved = 0;
  for (int k = 0; k < 1200 && saved < 3; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      saved = ResultsReader(killed).points().size();
    } catch (const std::exception&) {
      saved = 0; // not created yet
    }
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_GE(saved, 3u);
  {
    const ResultsReader partial(killed);
    EXPECT_FALSE(partial.complete());
    EXPECT_LT(partial.points().size(), 8u) << "killed too late to test resuming";
  }
  ASSERT_EQ(run(studyArgs(killed)), 0); // the same command again
  expectSame(results(whole), results(killed), "uninterrupted vs killed and resumed");
  EXPECT_TRUE(ResultsReader(killed).complete());
}

} // namespace
} // namespace pdamp
