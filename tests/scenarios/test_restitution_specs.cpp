// contact.restitution in scenario files: a number, a table, Thornton, or per material pair.
#include "core/Errors.h"
#include "scenarios/ModelSetup.h"
#include "scenarios/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <string>

namespace pdamp {
namespace {

const std::string kDir = std::string(PDAMP_SOURCE_DIR) + "/scenarios/paper";

std::string scenario(const std::string& restitution) {
  return "name: t\n"
         "container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}\n"
         "particles: [{count: 10, radius: 0.005, material: S235}]\n"
         "materials:\n"
         "  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}\n"
         "  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}\n"
         "contact:\n"
         "  restitution: " +
         restitution +
         "\n"
         "excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}\n";
}

TEST(RestitutionSpecs, PerPairTablesReachTheirPairs) {
  const Scenario s =
      loadScenarioText(scenario("{S235-S235: {table: ../../assets/cor/S235-S235_r5mm.csv}, "
                                "AL6060-S235: {table: ../../assets/cor/S235-AL6060_r5mm.csv}}"),
                       "t.yaml", kDir);
  const ModelSetup m = makeModelSetup(s);
  const auto& pp = m.table.get(0, 0);
  const auto& pw = m.table.get(0, m.table.wallIndex());
  EXPECT_FALSE(pp.restitution->isConstant());
  // The shipped tables: S235-S235 starts at 0.942, S235-AL6060 at 1.0 (clamped to 0.999) at 0.01 m/s.
  EXPECT_NEAR(pp.restitution->restitution(0.01), 0.942, 0.001);
  EXPECT_NEAR(pw.restitution->restitution(0.01), 0.999, 1e-12);
}

TEST(RestitutionSpecs, DefaultCoversPairsNotListed) {
  const Scenario s = loadScenarioText(scenario("{default: 0.7, S235-S235: 0.9}"), "t.yaml", kDir);
  const ModelSetup m = makeModelSetup(s);
  EXPECT_DOUBLE_EQ(m.table.get(0, 0).restitution->restitution(1.0), 0.9);
  EXPECT_DOUBLE_EQ(m.table.get(0, m.table.wallIndex()).restitution->restitution(1.0), 0.7);
}

TEST(RestitutionSpecs, ThorntonUsesTheBuiltInYieldData) {
  const Scenario s = loadScenarioText(scenario("{model: thornton}"), "t.yaml", kDir);
  const ModelSetup m = makeModelSetup(s);
  const auto& pp = *m.table.get(0, 0).restitution;
  // Rate-scaled Thornton: near 1 at low speed, falling with speed.
  EXPECT_GT(pp.restitution(0.001), pp.restitution(1.0));
  EXPECT_LT(pp.restitution(5.0), 0.5);
}

TEST(RestitutionSpecs, BadSpecsNameTheKey) {
  auto expectError = [](const std::string& spec, const std::string& key) {
    try {
      loadScenarioText(scenario(spec), "t.yaml", kDir);
      FAIL() << spec;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_EQ(e.line(), 8) << e.what();
    }
  };
  expectError("{table: missing.csv}", "contact.restitution.table");
  expectError("{model: hertz}", "contact.restitution.model");
  expectError("{S235-STEEL: 0.5}", "contact.restitution.S235-STEEL");
  expectError("{S235-S235: 1.5}", "contact.restitution.S235-S235");
  expectError("{table: x.csv, model: thornton}", "contact.restitution");
}

} // namespace
} // namespace pdamp
