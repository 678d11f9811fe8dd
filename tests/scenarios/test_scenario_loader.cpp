// Scenario loading: the baseline values, amplitude <-> Gamma, --set overrides, and that every kind of bad
// input is an InputError naming the file, the exact line and the dotted key.
#include "scenarios/ScenarioLoader.h"

#include "core/Errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const std::string kFile = "test.yaml";

// Block style so that every key has its own line; the numbers on the right are what the tests assert.
const std::string kValid = "name: test\n"                                                             // 1
                           "container:\n"                                                             // 2
                           "  shape: box\n"                                                           // 3
                           "  size: [0.04, 0.04, 0.04]\n"                                             // 4
                           "  material: AL6060\n"                                                     // 5
                           "  mass: 0.165\n"                                                          // 6
                           "particles:\n"                                                             // 7
                           "  - count: 58\n"                                                          // 8
                           "    radius: 0.005\n"                                                      // 9
                           "    material: S235\n"                                                     // 10
                           "materials:\n"                                                             // 11
                           "  S235: {density: 7800, youngs_modulus: 208e9, poisson_ratio: 0.30}\n"    // 12
                           "  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}\n" // 13
                           "contact:\n"                                                               // 14
                           "  normal: gonthier\n"                                                     // 15
                           "  restitution: 0.8\n"                                                     // 16
                           "  friction: {model: sliding, mu: 0.1}\n"                                  // 17
                           "excitation:\n"                                                            // 18
                           "  direction: [1, 0, 0]\n"                                                 // 19
                           "  frequency_hz: 100\n"                                                    // 20
                           "  gamma: 10\n"                                                            // 21
                           "gravity: [0, 0, -9.81]\n"                                                 // 22
                           "simulation: {periods: 25, discard_periods: 5, "                           // 23
                           "integrator: gear5, dt: auto, seed: 1}\n";

// kValid with `from` (which must occur exactly once) replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  const std::size_t at = kValid.find(from);
  EXPECT_NE(at, std::string::npos) << "test text lacks '" << from << "'";
  EXPECT_EQ(kValid.find(from, at + 1), std::string::npos) << "'" << from << "' occurs twice";
  if (at == std::string::npos) return kValid;
  std::string text = kValid;
  text.replace(at, from.size(), to);
  return text;
}

Scenario load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return loadScenarioText(text, kFile, "", overrides);
}

std::string baselinePath() {
  return std::string(PDAMP_SOURCE_DIR) + "/scenarios/baseline.yaml";
}

// Loads and expects an InputError at exactly (file, line, key) whose message contains `fragment`.
void expectError(const std::string& text, const std::vector<std::string>& overrides, const std::string& file,
                 int line, const std::string& key, const std::string& fragment) {
  try {
    load(text, overrides);
    ADD_FAILURE() << "no InputError; expected " << file << ":" << line << " key '" << key << "'";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), file) << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(e.key(), key) << what;
    EXPECT_NE(what.find(file), std::string::npos) << what;
    if (line > 0) {
      EXPECT_NE(what.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << what;
    }
    if (!key.empty()) {
      EXPECT_NE(what.find("key '" + key + "'"), std::string::npos) << what;
    }
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

void expectFileError(const std::string& text, int line, const std::string& key, const std::string& fragment) {
  expectError(text, {}, kFile, line, key, fragment);
}

// A scratch directory for tests that need real files; removed afterwards.
class TempDir {
public:
  TempDir()
      : path_(fs::temp_directory_path() /
              ("pdamp-scen-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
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
  const fs::path& path() const { return path_; }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path_ / name) << text; }

private:
  fs::path path_;
};

double expectedAmplitude(double gamma, double frequencyHz) {
  const double omega = 2.0 * std::numbers::pi * frequencyHz;
  return gamma * kStandardGravity / (omega * omega);
}

// --- valid input -------------------------------------------------------------------------------------------

TEST(ScenarioLoader, BaselineHasThePapersValues) {
  const Scenario s = loadScenarioFile(baselinePath());
  EXPECT_EQ(s.name, "baseline");
  EXPECT_EQ(s.sourceFile, baselinePath());
  EXPECT_EQ(s.container.shape, "box");
  EXPECT_EQ(s.container.size, Vec3(0.04, 0.04, 0.04));
  EXPECT_EQ(s.container.material, "AL6060");
  EXPECT_EQ(s.container.mass, 0.0);
  ASSERT_EQ(s.particles.size(), 1u);
  EXPECT_EQ(s.particles[0].count, 58);
  EXPECT_EQ(s.particles[0].radius, 0.005);
  EXPECT_EQ(s.particles[0].material, "S235");
  ASSERT_EQ(s.materials.size(), 2u);
  const Material& steel = s.materials.at("S235");
  EXPECT_EQ(steel.name, "S235");
  EXPECT_EQ(steel.density, 7800.0);
  EXPECT_EQ(steel.youngsModulus, 208e9);
  EXPECT_EQ(steel.poissonRatio, 0.30);
  const Material& aluminium = s.materials.at("AL6060");
  EXPECT_EQ(aluminium.density, 2702.0);
  EXPECT_EQ(aluminium.youngsModulus, 67.7e9);
  EXPECT_EQ(aluminium.poissonRatio, 0.33);
  EXPECT_EQ(s.contact.normal, NormalLaw::Gonthier);
  EXPECT_EQ(s.contact.restitution.value, 0.8);
  EXPECT_EQ(s.contact.friction.model, FrictionModel::Sliding);
  EXPECT_EQ(s.contact.friction.mu, 0.1);
  EXPECT_EQ(s.contact.friction.tau, 1000.0);
  EXPECT_EQ(s.excitation.direction, Vec3(1, 0, 0));
  EXPECT_EQ(s.excitation.frequencyHz, 100.0);
  EXPECT_EQ(s.excitation.gamma, 10.0);
  // X = Gamma g0 / Omega^2 = 10 * 9.81 / (2 pi 100)^2, written out independently of the loader's formula.
  EXPECT_NEAR(s.excitation.amplitude, 2.4849e-4, 1e-8);
  EXPECT_NEAR(s.excitation.amplitude, 98.1 / (4e4 * std::numbers::pi * std::numbers::pi), 1e-12 * 2.4849e-4);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(s.simulation.periods, 25);
  EXPECT_EQ(s.simulation.discardPeriods, 5);
  EXPECT_EQ(s.simulation.integrator, IntegratorChoice::Gear5);
  EXPECT_FALSE(s.simulation.dt.has_value());
  EXPECT_EQ(s.simulation.seed, 1ul);
  EXPECT_TRUE(s.initialState.file.empty());
  EXPECT_NE(s.text.find("name: baseline"), std::string::npos) << s.text;
}

TEST(ScenarioLoader, DefaultsFillOptionalSections) {
  const std::string minimal = "name: m\n"
                              "container: {size: [0.1, 0.2, 0.3], material: A}\n"
                              "particles: [{count: 3, radius: 0.01, material: A}]\n"
                              "materials: {A: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}}\n"
                              "excitation: {frequency_hz: 50, amplitude_m: 1e-3}\n";
  const Scenario s = load(minimal);
  EXPECT_EQ(s.container.shape, "box");
  EXPECT_EQ(s.container.size, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(s.container.mass, 0.0);
  EXPECT_EQ(s.contact.normal, NormalLaw::Gonthier);
  EXPECT_EQ(s.contact.restitution.value, 0.8);
  EXPECT_EQ(s.contact.friction.model, FrictionModel::Sliding);
  EXPECT_EQ(s.contact.friction.mu, 0.1);
  EXPECT_EQ(s.contact.friction.tau, 1000.0);
  EXPECT_EQ(s.excitation.direction, Vec3(1, 0, 0));
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(s.simulation.periods, 25);
  EXPECT_EQ(s.simulation.discardPeriods, 5);
  EXPECT_EQ(s.simulation.integrator, IntegratorChoice::Gear5);
  EXPECT_FALSE(s.simulation.dt.has_value());
  EXPECT_EQ(s.simulation.seed, 1ul);
}

TEST(ScenarioLoader, AmplitudeGivenComputesGamma) {
  const Scenario s = load(edited("  gamma: 10\n", "  amplitude_m: 1e-3\n"));
  EXPECT_EQ(s.excitation.amplitude, 1e-3);
  // Gamma = X Omega^2 / g0 = 1e-3 (200 pi)^2 / 9.81 = 40.24...
  const double omega = 200.0 * std::numbers::pi;
  EXPECT_NEAR(s.excitation.gamma, 1e-3 * omega * omega / 9.81, 1e-12 * 40.0);
  EXPECT_NEAR(s.excitation.gamma, 40.24304, 1e-5);
}

TEST(ScenarioLoader, DirectionIsNormalised) {
  const Scenario s = load(edited("direction: [1, 0, 0]", "direction: [3, 0, 4]"));
  EXPECT_NEAR(s.excitation.direction.x(), 0.6, 1e-15);
  EXPECT_NEAR(s.excitation.direction.y(), 0.0, 1e-15);
  EXPECT_NEAR(s.excitation.direction.z(), 0.8, 1e-15);
}

TEST(ScenarioLoader, AllKeysOtherThanDefaultsAreRead) {
  std::string text =
      edited("friction: {model: sliding, mu: 0.1}", "friction: {model: sticking, mu: 0.3, tau: 50}");
  const std::size_t at = text.find("simulation:");
  text = text.substr(0, at) +
         "simulation: {periods: 7, discard_periods: 0, integrator: verlet, dt: 2.5e-7, seed: "
         "18446744073709551615}\n";
  const Scenario s = load(text);
  EXPECT_EQ(s.container.mass, 0.165);
  EXPECT_EQ(s.contact.friction.model, FrictionModel::Sticking);
  EXPECT_EQ(s.contact.friction.mu, 0.3);
  EXPECT_EQ(s.contact.friction.tau, 50.0);
  EXPECT_EQ(s.simulation.periods, 7);
  EXPECT_EQ(s.simulation.discardPeriods, 0);
  EXPECT_EQ(s.simulation.integrator, IntegratorChoice::VelocityVerlet);
  ASSERT_TRUE(s.simulation.dt.has_value());
  EXPECT_EQ(*s.simulation.dt, 2.5e-7);
  EXPECT_EQ(s.simulation.seed, 18446744073709551615ul);

  const Scenario none = load(edited("model: sliding", "model: none"));
  EXPECT_EQ(none.contact.friction.model, FrictionModel::None);
}

TEST(ScenarioLoader, NormalLawsAndTheirOwnKeys) {
  // liggghts-hertz brings the history friction model without being asked for it, with the file's mu.
  const std::string from = "  normal: gonthier\n  restitution: 0.8\n  friction: {model: sliding, mu: 0.1}\n";
  const Scenario l =
      load(edited(from, "  normal: liggghts-hertz\n  restitution: 0.7\n  friction: {mu: 0.25}\n"));
  EXPECT_EQ(l.contact.normal, NormalLaw::LiggghtsHertz);
  EXPECT_EQ(l.contact.friction.model, FrictionModel::History);
  EXPECT_EQ(l.contact.friction.mu, 0.25);
  EXPECT_EQ(l.contact.restitution.value, 0.7);
  const Scenario lin = load(edited(
      from,
      "  normal: linear\n  restitution: 0.8\n  reference_speed_m_s: 0.75\n  friction: {model: sliding}\n"));
  EXPECT_EQ(lin.contact.normal, NormalLaw::Linear);
  ASSERT_TRUE(lin.contact.referenceSpeed.has_value());
  EXPECT_EQ(*lin.contact.referenceSpeed, 0.75);
  EXPECT_EQ(lin.contact.friction.model, FrictionModel::Sliding);
}

TEST(ScenarioLoader, InitialStateResolvesAgainstTheScenarioDirectory) {
  TempDir dir;
  dir.write("state.csv", "id,x,y,z\n");
  dir.write("s.yaml", kValid + "initial_state: {file: state.csv}\n");
  const Scenario s = loadScenarioFile((dir.path() / "s.yaml").string());
  EXPECT_EQ(fs::path(s.initialState.file), dir.path() / "state.csv");

  const Scenario fromText =
      loadScenarioText(kValid + "initial_state: {file: state.csv}\n", "x.yaml", dir.path().string());
  EXPECT_EQ(fs::path(fromText.initialState.file), dir.path() / "state.csv");
}

// --- overrides ---------------------------------------------------------------------------------------------

TEST(ScenarioLoader, OverridesChangeValues) {
  const Scenario s = loadScenarioFile(
      baselinePath(), {"excitation.frequency_hz=60", "particles.0.count=40", "gravity=[0,0,0]",
                       "simulation.dt=1e-6", "contact.friction.tau=500", "contact.friction.mu=0.2"});
  EXPECT_EQ(s.excitation.frequencyHz, 60.0);
  EXPECT_EQ(s.excitation.gamma, 10.0);
  EXPECT_NEAR(s.excitation.amplitude, expectedAmplitude(10.0, 60.0), 1e-12 * expectedAmplitude(10.0, 60.0));
  EXPECT_EQ(s.particles[0].count, 40);
  EXPECT_EQ(s.gravity, Vec3(0, 0, 0));
  ASSERT_TRUE(s.simulation.dt.has_value());
  EXPECT_EQ(*s.simulation.dt, 1e-6);
  EXPECT_EQ(s.contact.friction.tau, 500.0); // a key the file does not have
  EXPECT_EQ(s.contact.friction.mu, 0.2);
  // Untouched values stay.
  EXPECT_EQ(s.particles[0].radius, 0.005);
  EXPECT_EQ(s.contact.restitution.value, 0.8);
}

TEST(ScenarioLoader, LaterOverrideWinsAndWholeSectionsCanBeReplaced) {
  const Scenario s = load(kValid, {"excitation.frequency_hz=60", "excitation.frequency_hz=80",
                                   "excitation={direction: [0, 0, 1], frequency_hz: 30, amplitude_m: 2e-3}"});
  EXPECT_EQ(s.excitation.frequencyHz, 30.0);
  EXPECT_EQ(s.excitation.amplitude, 2e-3);
  EXPECT_EQ(s.excitation.direction, Vec3(0, 0, 1));
}

TEST(ScenarioLoader, OverrideCreatesAMissingOptionalSection) {
  const std::string noSimulation = kValid.substr(0, kValid.find("simulation:"));
  const Scenario s = load(noSimulation, {"simulation.dt=1e-6", "simulation.periods=10"});
  ASSERT_TRUE(s.simulation.dt.has_value());
  EXPECT_EQ(*s.simulation.dt, 1e-6);
  EXPECT_EQ(s.simulation.periods, 10);
  EXPECT_EQ(s.simulation.discardPeriods, 5);
}

TEST(ScenarioLoader, TextRecordsTheOverriddenTreeAndLoadsBack) {
  const Scenario s =
      load(edited("name: test", "name: \"007\""), {"particles.0.count=40", "simulation.dt=1e-6"});
  const Scenario again = loadScenarioText(s.text, "record.yaml", "");
  EXPECT_EQ(again.name, "007");
  EXPECT_EQ(again.particles[0].count, 40);
  ASSERT_TRUE(again.simulation.dt.has_value());
  EXPECT_EQ(*again.simulation.dt, 1e-6);
  EXPECT_EQ(again.excitation.amplitude, s.excitation.amplitude);
  EXPECT_EQ(again.container.mass, s.container.mass);
  EXPECT_EQ(again.materials.at("S235").youngsModulus, 208e9);
}

// --- errors in the file: exact file, line and key ----------------------------------------------------------

TEST(ScenarioLoaderErrors, UnknownKeyNamesTheAllowedOnes) {
  expectFileError(edited("  frequency_hz: 100\n", "  frequncy_hz: 100\n"), 20, "excitation.frequncy_hz",
                  "unknown key 'frequncy_hz'; allowed: direction, frequency_hz, gamma, amplitude_m");
  expectFileError(kValid + "gravitty: [0, 0, 0]\n", 24, "gravitty", "unknown key 'gravitty'; allowed: name,");
  expectFileError(edited("mu: 0.1}", "mu: 0.1, muu: 2}"), 17, "contact.friction.muu",
                  "allowed: model, mu, tau");
}

TEST(ScenarioLoaderErrors, WrongTypeIsNeverCoerced) {
  expectFileError(edited("radius: 0.005", "radius: abc"), 9, "particles.0.radius",
                  "must be a number > 0 [m], got 'abc'");
  expectFileError(edited("frequency_hz: 100", "frequency_hz: \"100\""), 20, "excitation.frequency_hz",
                  "got the string '100'");
  expectFileError(edited("particles:\n  - count: 58\n    radius: 0.005\n    material: S235\n",
                         "particles:\n  count: 58\n  radius: 0.005\n  material: S235\n"),
                  8, "particles", "must be a non-empty list of particle groups");
  expectFileError(edited("gravity: [0, 0, -9.81]", "gravity: {x: 0}"), 22, "gravity",
                  "must be a list of 3 numbers [x, y, z], got a map");
  expectFileError(edited("size: [0.04, 0.04, 0.04]", "size: [0.04, 0.04]"), 4, "container.size",
                  "got a list of 2");
  expectFileError(edited("gravity: [0, 0, -9.81]", "gravity: [0, x, -9.81]"), 22, "gravity.1",
                  "must be a number, got 'x'");
  expectFileError(edited("  mass: 0.165\n", "  mass:\n"), 6, "container.mass", "got nothing (null)");
  expectFileError(
      edited("contact:\n  normal: gonthier\n  restitution: 0.8\n  friction: {model: sliding, mu: 0.1}\n",
             "contact: 3\n"),
      14, "contact", "must be a map with keys normal, restitution, friction, reference_speed_m_s, got '3'");
  expectFileError(edited("  restitution: 0.8\n", "  restitution: .nan\n"), 16, "contact.restitution",
                  "must be a number in (0, 1)");
}

TEST(ScenarioLoaderErrors, IntegersMustBeIntegers) {
  expectFileError(edited("count: 58", "count: 2.5"), 8, "particles.0.count",
                  "must be an integer >= 1, got '2.5'");
  expectFileError(edited("periods: 25", "periods: 1e2"), 23, "simulation.periods", "must be an integer >= 1");
  expectFileError(edited("seed: 1", "seed: -1"), 23, "simulation.seed",
                  "must be a non-negative integer, got '-1'");
}

TEST(ScenarioLoaderErrors, OutOfRangeValues) {
  expectFileError(edited("restitution: 0.8", "restitution: 1.0"), 16, "contact.restitution",
                  "must be a number in (0, 1), {table: FILE} or {model: thornton}, got '1.0'");
  expectFileError(edited("count: 58", "count: 0"), 8, "particles.0.count",
                  "must be an integer >= 1, got '0'");
  expectFileError(edited("poisson_ratio: 0.30", "poisson_ratio: 0.5"), 12, "materials.S235.poisson_ratio",
                  "must be a number in (-1, 0.5)");
  expectFileError(edited("size: [0.04, 0.04, 0.04]", "size: [0.04, 0, 0.04]"), 4, "container.size.1",
                  "must be a number > 0 [m], got '0'");
  expectFileError(edited("discard_periods: 5", "discard_periods: 25"), 23, "simulation.discard_periods",
                  "must be less than periods (25)");
  expectFileError(edited("direction: [1, 0, 0]", "direction: [0, 0, 0]"), 19, "excitation.direction",
                  "must not be the zero vector");
  expectFileError(edited("dt: auto", "dt: -1"), 23, "simulation.dt",
                  "must be 'auto', {steps_per_contact: N} or a number > 0 [s], got '-1'");
  expectFileError(edited("dt: auto", "dt: {steps_per_contact: 0.5}"), 23, "simulation.dt.steps_per_contact",
                  "must be a number >= 1 (steps per Hertz contact time t_c), got '0.5'");
  expectFileError(edited("dt: auto", "dt: {steps: 50}"), 23, "simulation.dt.steps",
                  "unknown key 'steps'; allowed: steps_per_contact");
  expectFileError(edited("dt: auto", "dt: {}"), 23, "simulation.dt.steps_per_contact",
                  "required key 'steps_per_contact' is missing");
  expectFileError(edited("mu: 0.1", "mu: -0.1"), 17, "contact.friction.mu", "must be a number >= 0");
}

TEST(ScenarioLoaderErrors, MissingRequiredKeyIsReportedOnItsParentsLine) {
  expectFileError(edited("  frequency_hz: 100\n", ""), 18, "excitation.frequency_hz",
                  "required key 'frequency_hz' is missing");
  expectFileError(edited("    radius: 0.005\n", ""), 8, "particles.0.radius",
                  "required key 'radius' is missing");
  expectFileError(edited("name: test\n", ""), 1, "name", "required key 'name' is missing");
  expectFileError(edited("density: 7800, ", ""), 12, "materials.S235.density", "required key 'density'");
}

TEST(ScenarioLoaderErrors, ExactlyOneOfGammaAndAmplitude) {
  expectFileError(edited("  gamma: 10\n", "  gamma: 10\n  amplitude_m: 1e-4\n"), 18, "excitation",
                  "gamma and amplitude_m are both given; give exactly one");
  expectFileError(edited("  gamma: 10\n", ""), 18, "excitation", "needs exactly one of gamma");
}

TEST(ScenarioLoaderErrors, NamedChoicesListWhatIsAllowed) {
  expectFileError(edited("model: sliding", "model: coulomb"), 17, "contact.friction.model",
                  "unknown value 'coulomb'; allowed: none, sliding, sticking");
  expectFileError(edited("shape: box", "shape: sphere"), 3, "container.shape",
                  "allowed: box, cylinder, mesh");
  expectFileError(edited("normal: gonthier", "normal: hertz"), 15, "contact.normal", "allowed: gonthier");
  expectFileError(edited("integrator: gear5", "integrator: rk4"), 23, "simulation.integrator",
                  "allowed: gear5, verlet");
  expectFileError(edited("material: AL6060", "material: Steel"), 5, "container.material",
                  "unknown material 'Steel'; defined in materials: AL6060, S235");
}

TEST(ScenarioLoaderErrors, DuplicateKeysAreNotSilentlyDropped) {
  expectFileError(edited("  gamma: 10\n", "  gamma: 10\n  gamma: 12\n"), 22, "excitation.gamma",
                  "duplicate key");
}

TEST(ScenarioLoaderErrors, YamlSyntaxErrorHasFileAndLine) {
  expectFileError(edited("  shape: box\n", "  shape: box: round\n"), 3, "", "YAML syntax error");
  expectFileError(edited("  restitution: 0.8\n", " restitution: 0.8\n"), 16, "", "YAML syntax error");
}

TEST(ScenarioLoaderErrors, EmptyOrMultiDocumentFiles) {
  expectFileError("# nothing here\n", 0, "", "the scenario is empty");
  expectFileError(kValid + "---\nname: second\n", 25, "", "one YAML document");
  expectFileError("- a\n- b\n", 1, "", "the scenario must be a map");
}

TEST(ScenarioLoaderErrors, MissingInitialStateFile) {
  expectError(kValid + "initial_state:\n  file: nowhere.csv\n", {}, kFile, 25, "initial_state.file",
              "file 'nowhere.csv' not found");
  expectFileError(kValid + "initial_state: {}\n", 24, "initial_state",
                  "needs file: STATE.csv or fill: random|ordered");
}

TEST(ScenarioLoaderErrors, UnreadableFileNamesThePath) {
  TempDir dir;
  const std::string missing = (dir.path() / "absent.yaml").string();
  try {
    loadScenarioFile(missing);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing);
    EXPECT_NE(std::string(e.what()).find(missing + ": cannot open scenario file"), std::string::npos)
        << e.what();
  }
  try {
    loadScenarioFile(dir.path().string());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a directory"), std::string::npos) << e.what();
  }
}

TEST(ScenarioLoaderErrors, ErrorsInAFileNameThatFile) {
  TempDir dir;
  dir.write("bad.yaml", edited("count: 58", "count: many"));
  const std::string path = (dir.path() / "bad.yaml").string();
  try {
    loadScenarioFile(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 8);
    EXPECT_EQ(e.key(), "particles.0.count");
    EXPECT_NE(std::string(e.what()).find(path + ":8: key 'particles.0.count'"), std::string::npos)
        << e.what();
  }
}

// --- errors in overrides -----------------------------------------------------------------------------------

TEST(ScenarioLoaderErrors, BadOverridePaths) {
  expectError(
      kValid, {"particles.3.count=1"}, "--set", 0, "particles.3.count",
      "'particles' has 1 element(s), so there is no index 3 (--set cannot append to a list), in --set "
      "particles.3.count=1");
  expectError(kValid, {"particles.first.count=1"}, "--set", 0, "particles.first.count",
              "'particles' is a list, so 'first' must be an index 0..0");
  expectError(kValid, {"name.x=1"}, "--set", 0, "name.x", "'name' is 'test', not a map or list");
  expectError(kValid, {"excitation..gamma=1"}, "--set", 0, "excitation..gamma", "empty component");
  expectError(kValid, {"gravity=[0, 0"}, "--set", 0, "gravity", "is not valid YAML");
}

TEST(ScenarioLoaderErrors, MalformedOverride) {
  expectError(kValid, {"excitation.frequency_hz"}, "--set", 0, "",
              "malformed override 'excitation.frequency_hz'; expected KEY=VALUE");
  expectError(kValid, {"=5"}, "--set", 0, "", "malformed override '=5'");
}

TEST(ScenarioLoaderErrors, OverriddenValuesAreValidatedLikeTheFile) {
  expectError(kValid, {"excitation.frequency_hz=-5"}, "--set", 0, "excitation.frequency_hz",
              "must be a number > 0 [Hz], got '-5' (from --set excitation.frequency_hz=-5)");
  expectError(kValid, {"excitation.frequncy_hz=60"}, "--set", 0, "excitation.frequncy_hz",
              "unknown key 'frequncy_hz'; allowed: direction, frequency_hz, gamma, amplitude_m");
  expectError(kValid, {"particles.0.count=2.5"}, "--set", 0, "particles.0.count", "must be an integer >= 1");
  expectError(kValid, {"particles=[{count: 3}]"}, "--set", 0, "particles.0.radius",
              "required key 'radius' is missing (from --set particles=[{count: 3}])");
  expectError(kValid, {"contact.friction.model=coulomb"}, "--set", 0, "contact.friction.model",
              "allowed: none, sliding, sticking");
  // A file value that clashes with an override keeps its file line and names the override.
  expectError(
      kValid, {"excitation.amplitude_m=1e-4"}, kFile, 18, "excitation",
      "gamma and amplitude_m are both given; give exactly one (after --set excitation.amplitude_m=1e-4)");
  expectError(kValid, {"simulation.periods=3"}, kFile, 23, "simulation.discard_periods",
              "must be less than periods (3) so that some periods are evaluated, got '5' (after --set "
              "simulation.periods=3)");
  // An override elsewhere does not hide errors in the file, which keep their line.
  expectError(edited("count: 58", "count: 2.5"), {"excitation.frequency_hz=60"}, kFile, 8,
              "particles.0.count", "must be an integer >= 1");
}

} // namespace
} // namespace pdamp

namespace pdamp {
namespace {

TEST(ScenarioLoader, ContainerPathIsExactUnlessLiggghtsWiggleIsAsked) {
  EXPECT_FALSE(load(kValid).simulation.liggghtsWiggle);
  EXPECT_FALSE(load(kValid, {"simulation.container_path=exact"}).simulation.liggghtsWiggle);
  EXPECT_TRUE(load(kValid, {"simulation.container_path=liggghts-wiggle"}).simulation.liggghtsWiggle);
  try {
    load(kValid, {"simulation.container_path=euler"});
    ADD_FAILURE() << "no InputError for container_path: euler";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.key(), "simulation.container_path") << what;
    EXPECT_NE(what.find("exact"), std::string::npos) << what;
    EXPECT_NE(what.find("liggghts-wiggle"), std::string::npos) << what;
  }
}

} // namespace
} // namespace pdamp
