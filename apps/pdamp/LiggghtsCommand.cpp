// `pdamp liggghts SCENARIO.yaml OUT_DIR [--state STATE.csv]`: writes a LIGGGHTS input deck of the scenario's
// excitation point (apps/pdamp/LiggghtsDeck.h) with its container surface, particle data and the start state
// as a pdamp particle-state file, so that both codes run the same scene from the same bed
// (bench/peers/liggghts/ runs them side by side).
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "apps/pdamp/LiggghtsDeck.h"
#include "core/Errors.h"
#include "geometry/MeshExport.h"
#include "scenarios/BedPreparation.h"
#include "scenarios/ScenarioLoader.h"
#include "scenarios/StateFile.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace pdamp {

namespace {

constexpr const char* kUsage =
    "pdamp liggghts SCENARIO.yaml OUT_DIR [--state STATE.csv] [--set KEY=VALUE]...";

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!out || !(out << text)) throw InputError(path.string(), 0, "", "cannot write the file");
}

} // namespace

int liggghtsCommand(const std::vector<std::string>& args) {
  CommandLine cli("pdamp liggghts",
                  "Write a LIGGGHTS 3.8 input deck of the scenario's excitation point (mesh, "
                  "materials, friction, dt and the start state).");
  cli.positional("scenario", "SCENARIO.yaml", "the scenario file");
  cli.positional("out_dir", "OUT_DIR", "the folder to write the deck to");
  std::vector<std::string> overrides;
  std::string state;
  cli.value("--state", state, "STATE.csv", "start from this particle-state file instead of a fresh bed");
  cli.repeated("--set", overrides, "KEY=VALUE", "override a scenario key by its dotted path (repeatable)");
  if (!cli.parse(args)) return 0;
  cli.count(2, 2, "scenario file and output folder", kUsage);
  const std::string& scenario = cli.files()[0];
  const std::string& outDir = cli.files()[1];
  // The state as if the scenario said initial_state.file (an absolute path: --set paths are otherwise taken
  // beside the scenario file).
  if (!state.empty()) {
    if (!std::filesystem::exists(state))
      throw InputError(state, 0, "--state", "the particle-state file does not exist");
    overrides.push_back("initial_state.file=" + std::filesystem::absolute(state).string());
  }
  const Scenario s = loadScenarioFile(scenario, overrides);
  const ModelSetup model = makeModelSetup(s);
  checkLiggghtsScene(s, model); // before the bed, which may take a fill and settle
  const PreparedBed bed = prepareBed(s, model);
  const LiggghtsDeck deck = liggghtsDeck(s, model, bed.state);

  const std::filesystem::path dir(outDir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(outDir, 0, "OUT_DIR", "cannot create the directory: " + ec.message());
  writeText(dir / "in.liggghts", deck.input);
  writeText(dir / deck.dataFile, deck.data);
  StlWriteOptions stl;
  stl.format = StlFormat::Ascii;
  stl.units = LengthUnit::Metre;
  stl.solidName = s.name;
  writeStl(model.container->surface(), (dir / deck.meshFile).string(), stl);
  writeStateFile((dir / "state.csv").string(), bed.state);

  std::printf("pdamp liggghts: %s (%s) -> %s\n", s.name.c_str(), scenario.c_str(), outDir.c_str());
  for (const auto& d : bed.description) std::printf("  bed: %s\n", d.c_str());
  std::printf("  %zu spheres, m_bed = %.6g kg; dt = %.10g s (%s)\n", bed.state.size(), model.bedMass,
              deck.timeStep.dt, deck.timeStep.reason.c_str());
  std::printf("  %d periods x %d steps = %ld steps in one run; force file %s from step %ld\n",
              s.simulation.periods, deck.timeStep.stepsPerPeriod, deck.totalSteps, deck.forceFile.c_str(),
              deck.recordFromStep);
  for (const auto& n : deck.notes) std::printf("  note: %s\n", n.c_str());
  std::printf("  files: in.liggghts, %s, %s, state.csv (the start state, for pdamp run --set "
              "initial_state.file=...)\n",
              deck.dataFile.c_str(), deck.meshFile.c_str());
  return 0;
}

} // namespace pdamp
