// `pdamp liggghts`: the LIGGGHTS deck of a scenario's point holds the scene pdamp runs, checked against
// numbers computed here from the scenario (no LIGGGHTS needed): the stroke X = Gamma g0 / Omega^2 and period,
// dt and all periods in one run, the materials and the per-pair restitution, the bed's mass and the start
// velocities (the state's plus the container's V = X Omega at t = 0), the sign of the bed force; what
// LIGGGHTS cannot run is refused with the key named.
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

fs::path dir() {
  const fs::path d = fs::path(PDAMP_BINARY_DIR) / "test-liggghts-deck";
  fs::create_directories(d);
  return d;
}

std::string quote(const std::string& a) {
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Exit code; the output goes to `log`.
int run(const std::vector<std::string>& args, const fs::path& log) {
  std::string cmd = quote(kPdamp);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " > " + quote(log.string()) + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The numbers after `prefix` on the first line that starts with it.
std::vector<double> numbersAfter(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream rest(line.substr(prefix.size()));
    std::vector<double> v;
    std::string word;
    while (rest >> word) {
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (*end == '\0') v.push_back(x);
    }
    return v;
  }
  ADD_FAILURE() << "no line starting with '" << prefix << "'";
  return {};
}

// 8 spheres of r = 5 mm in two layers on the floor of the 4 cm cube, with their own small velocities.
struct State {
  std::vector<std::array<double, 12>> rows;
  State() {
    int id = 0;
    for (double z : {-0.015, -0.005})
      for (double y : {-0.01, 0.01})
        for (double x : {-0.01, 0.01}) {
          rows.push_back({double(id), 0.005, 7800, x, y, z, 1e-3 * id, -2e-4, 3e-4, 0.0, 2.0 * id, 0.0});
          ++id;
        }
  }
  void write(const fs::path& p) const {
    std::ofstream out(p);
    out << "id,radius,density,x,y,z,vx,vy,vz,wx,wy,wz\n";
    char buf[64];
    for (const auto& r : rows) {
      for (std::size_t k = 0; k < r.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.17g", r[k]);
        out << (k ? "," : "") << buf;
      }
      out << "\n";
    }
  }
};

const std::vector<std::string> kSet = {"--set", "particles.0.count=8",
                                       "--set", "simulation.dt=1e-6",
                                       "--set", "excitation.frequency_hz=40",
                                       "--set", "excitation.gamma=1",
                                       "--set", "contact.restitution={default: 0.8, S235-AL6060: 0.6}"};

TEST(LiggghtsDeck, HoldsTheScenariosSceneStateAndTimeStep) {
  const fs::path out = dir() / "deck";
  fs::remove_all(out);
  const State state;
  state.write(dir() / "state.csv");
  std::vector<std::string> args = {"liggghts", kBaseline, out.string(), "--state",
                                   (dir() / "state.csv").string()};
  args.insert(args.end(), kSet.begin(), kSet.end());
  ASSERT_EQ(run(args, dir() / "deck.log"), 0) << slurp(dir() / "deck.log");
  const std::string in = slurp(out / "in.liggghts");

  const double omega = 2 * std::numbers::pi * 40.0, X = 9.81 / (omega * omega), V = X * omega;
  // 40 Hz at dt = 1e-6 s: 25000 steps per period, 25 periods in one run.
  EXPECT_EQ(numbersAfter(in, "timestep "), std::vector<double>{1e-6});
  // One step of the mesh alone, then all periods in one run with the integrator.
  const std::size_t preRun = in.find("\nrun 1\nreset_timestep 0\nfix integrate all nve/sphere\n");
  ASSERT_NE(preRun, std::string::npos) << in;
  EXPECT_EQ(in.find("nve/sphere"),
            in.find("fix integrate all nve/sphere", preRun) + std::string("fix integrate all ").size())
      << "the integrator must not run in the mesh's step";
  EXPECT_GT(in.find("ave/time"), preRun) << "the force file must count the steps from the reset";
  EXPECT_LT(in.find("fix shake"), preRun);
  const std::size_t mainRun = in.find("\nrun ", preRun + 1);
  ASSERT_NE(mainRun, std::string::npos);
  EXPECT_EQ(numbersAfter(in.substr(mainRun + 1), "run "), std::vector<double>{625000});
  EXPECT_EQ(in.find("\nrun ", mainRun + 1), std::string::npos) << "more than two run commands";
  const std::vector<double> wiggle = numbersAfter(in, "fix shake all move/mesh mesh cad wiggle amplitude ");
  ASSERT_EQ(wiggle.size(), 4u);
  EXPECT_NEAR(wiggle[0], X, 1e-12 * X);
  EXPECT_EQ(wiggle[1], 0.0);
  EXPECT_EQ(wiggle[2], 0.0);
  EXPECT_NEAR(wiggle[3], 0.025, 1e-15);
  // Types: 1 = S235 (the spheres), 2 = AL6060 (the container).
  EXPECT_EQ(numbersAfter(in, "fix m1 all property/global youngsModulus peratomtype "),
            (std::vector<double>{208e9, 67.7e9}));
  EXPECT_EQ(numbersAfter(in, "fix m2 all property/global poissonsRatio peratomtype "),
            (std::vector<double>{0.30, 0.33}));
  const std::vector<double> e =
      numbersAfter(in, "fix m3 all property/global coefficientRestitution peratomtypepair ");
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[0], 2);
  EXPECT_EQ(e[1], 0.8); // S235-S235: the default
  EXPECT_EQ(e[2], 0.6); // sphere on wall, both orders
  EXPECT_EQ(e[3], 0.6);
  EXPECT_EQ(numbersAfter(in, "fix m4 all property/global coefficientFriction peratomtypepair "),
            (std::vector<double>{2, 0.1, 0.1, 0.1, 0.1}));
  EXPECT_EQ(numbersAfter(in, "fix cad all mesh/surface/stress file container.stl type "),
            std::vector<double>{2});
  EXPECT_EQ(numbersAfter(in, "fix gravity all gravity "), (std::vector<double>{9.81, 0, 0, -1}));
  // The stress fix reports the particles' force on the mesh: the bed force is minus that, along x.
  EXPECT_NE(in.find("variable bedforce equal -(f_cad[1]*1+f_cad[2]*0+f_cad[3]*0)"), std::string::npos);
  EXPECT_NE(in.find("hard_particles yes"), std::string::npos);

  // The data file: pdamp's state after its first step (t = dt = 1e-6 s, the mesh then at X sin(Omega dt)),
  // from the state co-moving with the container (its V at t = 0 added along x). These spheres touch the
  // floor and each other with zero overlap, so that step is free fall: x + v dt - g dt^2 / 2 and v - g dt
  // (exact for Gear5's step under a constant force), the spins kept. What the floor adds is the force of an
  // overlap of g dt^2 / 2 = 5e-12 m, a velocity of about 1e-11 m/s over the step.
  const double dt = 1e-6, g = 9.81;
  std::istringstream data(slurp(out / "particles.data"));
  std::string line;
  double mass = 0;
  int atoms = 0, velocities = 0;
  std::string section;
  while (std::getline(data, line)) {
    if (line == "Atoms" || line == "Velocities") {
      section = line;
      continue;
    }
    std::istringstream l(line);
    std::vector<double> v;
    double x;
    while (l >> x) v.push_back(x);
    if (section == "Atoms" && v.size() == 7) {
      const auto& r = state.rows[static_cast<std::size_t>(atoms++)];
      EXPECT_EQ(v[1], 1);
      mass += v[3] * std::numbers::pi * v[2] * v[2] * v[2] / 6.0;
      EXPECT_NEAR(v[4], r[3] + (r[6] + V) * dt, 1e-15);
      EXPECT_NEAR(v[5], r[4] + r[7] * dt, 1e-15);
      EXPECT_NEAR(v[6], r[5] + r[8] * dt - 0.5 * g * dt * dt, 1e-15);
    } else if (section == "Velocities" && v.size() == 7) {
      const auto& r = state.rows[static_cast<std::size_t>(velocities++)];
      EXPECT_NEAR(v[1], r[6] + V, 1e-9);
      EXPECT_NEAR(v[2], r[7], 1e-9);
      EXPECT_NEAR(v[3], r[8] - g * dt, 1e-9);
      EXPECT_NEAR(v[5], r[10], 1e-9);
    }
  }
  EXPECT_EQ(atoms, 8);
  EXPECT_EQ(velocities, 8);
  EXPECT_NEAR(mass, 8 * 7800 * 4.0 / 3.0 * std::numbers::pi * 1.25e-7, 1e-12);
  // The start state goes beside the deck unchanged, for `pdamp run --set initial_state.file=...`.
  EXPECT_EQ(slurp(out / "state.csv").substr(0, 40),
            std::string("id,radius,density,x,y,z,vx,vy,vz,wx,wy,wz\n").substr(0, 40));
  EXPECT_TRUE(fs::file_size(out / "container.stl") > 0);
  EXPECT_NE(slurp(out / "container.stl").find("facet normal"), std::string::npos);
}

// The side-by-side scenario of bench/peers/liggghts loads and runs LIGGGHTS's law in pdamp too; the
// baseline's Gonthier law is flagged as a different law.
TEST(LiggghtsDeck, SaysWhetherBothCodesRunTheSameLaw) {
  State().write(dir() / "state.csv");
  const std::string bench = std::string(PDAMP_SOURCE_DIR) + "/bench/peers/liggghts/baseline_liggghts.yaml";
  const fs::path log = dir() / "law.log";
  for (const std::string& scenario : {bench, kBaseline}) {
    ASSERT_EQ(run({"liggghts", scenario, (dir() / "law").string(), "--state", (dir() / "state.csv").string(),
                   "--set", "particles.0.count=8"},
                  log),
              0)
        << slurp(log);
    const bool same = scenario == bench;
    EXPECT_EQ(slurp(log).find("both codes run LIGGGHTS's hertz") != std::string::npos, same) << slurp(log);
    EXPECT_EQ(slurp(log).find("pdamp's normal law is gonthier") != std::string::npos, !same) << slurp(log);
    EXPECT_EQ(numbersAfter(slurp(dir() / "law" / "in.liggghts"),
                           "fix m4 all property/global coefficientFriction peratomtypepair "),
              (std::vector<double>{2, 0.1, 0.1, 0.1, 0.1}));
  }
}

TEST(LiggghtsDeck, RefusesWhatLiggghtsCannotRun) {
  const fs::path log = dir() / "refused.log";
  auto refused = [&](const std::vector<std::string>& extra, const std::string& fragment) {
    std::vector<std::string> args = {"liggghts",
                                     kBaseline,
                                     (dir() / "refused").string(),
                                     "--set",
                                     "particles.0.count=8",
                                     "--state",
                                     (dir() / "state.csv").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EQ(run(args, log), 2) << fragment;
    EXPECT_NE(slurp(log).find(fragment), std::string::npos) << slurp(log);
  };
  State().write(dir() / "state.csv");
  refused({"--set", "contact.restitution={table: ../assets/cor/S235-S235_r5mm.csv}"},
          "constant coefficient of restitution");
  refused({"--set", "excitation={grid: {frequency_hz: [40, 60], gamma: [1]}}"}, "one excitation point");
  refused({"--set", "container={shape: cylinder, cylinder: {radius: 0.02, height: 0.04}, material: AL6060}"},
          "container.walls: mesh");
}

} // namespace
} // namespace pdamp
