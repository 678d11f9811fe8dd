// LIGGGHTS (Debian's liggghts package) runs the deck `pdamp liggghts` writes, and `pdamp metrics` analyses
// its force: one sphere rolling without slipping on the floor of the shaken box. A uniform sphere rolling on
// a floor that accelerates at a moves at (2/7) a (the floor's friction F accelerates it, F r / I turns it: F
// = m a_s, r F = (2/5) m r^2 (a - a_s) / r), so the container's force on it is (2/7) m a in phase with a:
// m_eff / m_bed = 2/7 and no dissipation. It rolls if mu N exceeds the friction it needs, (2/7) m a_max, i.e.
// mu > (2/7) Gamma; here mu = 0.5 at Gamma = 1. The sphere starts at the rolling state (v = (2/7) V,
// omega = -(5/7) V / r about y), so it does not drift. This checks the deck's motion, time origin, start
// velocities, force sign and units against physics, end to end, and pdamp's liggghts-hertz law from the same
// state against both. Skipped when LIGGGHTS is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const std::string kPdamp = std::string(PDAMP_BINARY_DIR) + "/pdamp";
const std::string kBaseline = std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double jsonNumber(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return NAN;
  }
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

bool liggghtsMissing() {
  return shell("command -v liggghts > /dev/null 2>&1") != 0;
}
#define SKIP_WITHOUT_LIGGGHTS()                                                                              \
  if (liggghtsMissing())                                                                                     \
  GTEST_SKIP()                                                                                               \
      << "LIGGGHTS is not installed (apt-get install liggghts; bench/peers/liggghts/run.sh installs it)"

// A fresh directory under the build tree with the one-sphere state file (container frame, at rest on the
// floor unless v and w say otherwise).
fs::path sphereState(const std::string& name, double x, double vx, double wy) {
  const fs::path dir = fs::path(PDAMP_BINARY_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream state(dir / "state.csv");
  char buf[256];
  std::snprintf(buf, sizeof buf, "0,0.005,7800,%.17g,0,%.17g,%.17g,0,0,0,%.17g,0\n", x, -0.02 + 0.005, vx,
                wy);
  state << "id,radius,density,x,y,z,vx,vy,vz,wx,wy,wz\n" << buf;
  return dir;
}

// LIGGGHTS runs the deck `pdamp liggghts` writes for `scenario` from dir/state.csv with the overrides `set`;
// `pdamp metrics` analyses its force as `pdamp run` does its own. Returns that JSON line.
std::string liggghtsMetrics(const fs::path& dir, const std::string& scenario, const std::string& set) {
  const fs::path deck = dir / "deck";
  EXPECT_EQ(shell(kPdamp + " liggghts " + scenario + " " + deck.string() + " --state " +
                  (dir / "state.csv").string() + set + " > " + (dir / "deck.log").string() + " 2>&1"),
            0)
      << slurp(dir / "deck.log");
  EXPECT_EQ(shell("cd " + deck.string() + " && liggghts -in in.liggghts -log log.liggghts > screen.txt 2>&1"),
            0)
      << slurp(deck / "screen.txt");

  // fix ave/time's step column j as time = (j + 1) dt, the deck's dt: the deck's `run 1` has moved the mesh
  // one step along the sine already, and its clock goes on from there.
  const std::string in = slurp(deck / "in.liggghts");
  const auto at = in.find("\ntimestep ");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no timestep in the deck";
    return "";
  }
  const double dt = std::strtod(in.c_str() + at + 10, nullptr);
  {
    std::ifstream force(deck / "force.txt");
    std::ofstream csv(deck / "force.csv");
    csv << "time_s,bed_force_N\n";
    std::string line;
    long rows = 0;
    while (std::getline(force, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream l(line);
      long step;
      std::string f;
      l >> step >> f;
      char t[64];
      std::snprintf(t, sizeof t, "%.17g", static_cast<double>(step + 1) * dt);
      csv << t << "," << f << "\n";
      ++rows;
    }
    EXPECT_GT(rows, 0);
  }
  EXPECT_EQ(shell(kPdamp + " metrics " + scenario + " " + (deck / "force.csv").string() + " --json" + set +
                  " > " + (dir / "metrics.json").string() + " 2>&1"),
            0)
      << slurp(dir / "metrics.json");
  return slurp(dir / "metrics.json");
}

// pdamp from the same state file, with LIGGGHTS's contact law (the side by side's scenario).
std::string pdampMetrics(const fs::path& dir, const std::string& set) {
  const std::string lig = std::string(PDAMP_SOURCE_DIR) + "/bench/peers/liggghts/baseline_liggghts.yaml";
  EXPECT_EQ(shell(kPdamp + " run " + lig + " --json --out " + (dir / "pdamp.h5").string() +
                  " --set initial_state.file=" + (dir / "state.csv").string() + set + " > " +
                  (dir / "pdamp.json").string() + " 2> " + (dir / "pdamp.log").string()),
            0)
      << slurp(dir / "pdamp.log");
  return slurp(dir / "pdamp.json");
}

TEST(LiggghtsPeer, ARollingSphereCouplesTwoSeventhsOfItsMass) {
  SKIP_WITHOUT_LIGGGHTS();
  const double omega = 2 * std::numbers::pi * 40.0, V = 9.81 / omega, r = 0.005;
  const fs::path dir = sphereState("test-liggghts-peer", 0.0, -5.0 / 7.0 * V, -5.0 / 7.0 * V / r);
  const std::string set = " --set particles.0.count=1 --set contact.friction.mu=0.5"
                          " --set excitation.frequency_hz=40 --set excitation.gamma=1"
                          " --set simulation.periods=10 --set simulation.discard_periods=4";
  const std::string json = liggghtsMetrics(dir, kBaseline, set);
  // The tangential spring's compliance shifts the coupled mass by about (f / f_t)^2, f_t the sphere's
  // frequency on that spring (kHz): well under 0.1 %. Measured: 0.28573 (2/7 = 0.285714).
  EXPECT_NEAR(jsonNumber(json, "m_eff_ratio"), 2.0 / 7.0, 1e-3 * 2.0 / 7.0) << json;
  // No slip, no loss: eta* = 0 up to what is left of the start's settling onto the floor (measured -9e-5);
  // a slipping sphere would show eta* of order 0.1.
  EXPECT_LT(std::abs(jsonNumber(json, "eta_star")), 2e-3) << json;

  // pdamp with LIGGGHTS's contact law from the same state: the same physics (measured 0.285731 against
  // LIGGGHTS's 0.285732).
  const std::string p = pdampMetrics(dir, set);
  EXPECT_NEAR(jsonNumber(p, "m_eff_ratio"), 2.0 / 7.0, 1e-3 * 2.0 / 7.0) << p;
  EXPECT_LT(std::abs(jsonNumber(p, "eta_star")), 2e-3) << p;
  EXPECT_NEAR(jsonNumber(p, "m_eff_ratio"), jsonNumber(json, "m_eff_ratio"), 1e-4) << p << json;
}

// The side by side's periodic point: the scene's 40 Hz, Gamma = 1 with one sphere, mu = 0.1, all 25
// periods. Once its start has passed (within the discarded periods) the sphere slides all the time, the
// friction force turning round twice a period, where the two codes' tangential springs act; its response is
// periodic (the same eta* to 9 digits from any start on the floor), so the two codes must agree closely from
// the same start: the target is eta* within 2 %. Both run velocity Verlet, LIGGGHTS's integrator, the same
// contact law and dt, so they agree much more closely: measured eta* 0.10674773 (LIGGGHTS) against
// 0.10674781 (pdamp), m_eff 0.069399244 against 0.069399298, both 8e-7 apart, which is the resolution of
// LIGGGHTS's force file (six digits: its force differs from pdamp's by 7.8e-7 of the rms force where the
// sphere slides). The tolerance, 5e-6, catches the lever arm r in place of LIGGGHTS's r - delta/2 in the
// spin terms (2.5e-6 in eta*, 8.6e-6 in m_eff) and a force series labelled one step off (LIGGGHTS's step j
// is pdamp's t = (j + 1) dt; it turns M_eff by Omega dt = 6.5e-4 rad: 4e-4 in eta*, 1e-3 in m_eff). The rigid
// Coulomb model gives 0.10637 and 0.06997 (tests/scenarios/test_shaken_sphere.cpp). The sphere starts at rest
// on the floor 10 mm behind the centre: its centre drifts by 5/7 V on average, 17.5 mm over the run, clear of
// the far wall.
TEST(LiggghtsPeer, ASlidingSphereAgreesAtThePeriodicPoint) {
  SKIP_WITHOUT_LIGGGHTS();
  const fs::path dir = sphereState("test-liggghts-peer-sliding", -0.01, 0.0, 0.0);
  const std::string lig = std::string(PDAMP_SOURCE_DIR) + "/bench/peers/liggghts/baseline_liggghts.yaml";
  const std::string set =
      " --set particles.0.count=1 --set excitation.frequency_hz=40 --set excitation.gamma=1";
  const std::string json = liggghtsMetrics(dir, lig, set);
  const std::string p = pdampMetrics(dir, set);
  EXPECT_NEAR(jsonNumber(json, "eta_star") / jsonNumber(p, "eta_star"), 1.0, 5e-6) << p << json;
  EXPECT_NEAR(jsonNumber(json, "m_eff_ratio") / jsonNumber(p, "m_eff_ratio"), 1.0, 5e-6) << p << json;
  // Both against the rigid Coulomb model, which neither code's tangential spring quite is (see
  // test_shaken_sphere.cpp): within 1 % and 2 %.
  EXPECT_NEAR(jsonNumber(json, "eta_star") / 0.10637, 1.0, 0.01) << json;
  EXPECT_NEAR(jsonNumber(json, "m_eff_ratio") / 0.06997, 1.0, 0.02) << json;
}

} // namespace
} // namespace pdamp
