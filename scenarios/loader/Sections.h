#pragma once
// The scenario's sections, each read from its YAML entry and checked against docs/scenario-reference.md.
// scenarios/ScenarioLoader walks the top level and calls these; every error names file, line and key.
#include "scenarios/Scenario.h"
#include "scenarios/loader/YamlReader.h"

#include <map>
#include <string>
#include <vector>

namespace pdamp::loader {

using MaterialMap = std::map<std::string, Material>;

// materials: {NAME: {density, youngs_modulus, poisson_ratio}, ...}
MaterialMap readMaterials(const YamlReader& in, const Entry& e);
// A name that must be one of `materials` (the container's and each particle group's).
std::string readMaterialName(const YamlReader& in, const Entry& e, const MaterialMap& materials);
// particles: [{count, radius, material}, ...]
std::vector<ParticleGroupSpec> readParticles(const YamlReader& in, const Entry& e,
                                             const MaterialMap& materials);

ContainerSpec readContainer(const YamlReader& in, const Entry& e, const MaterialMap& materials);
// A box or cylinder whose size is implausible for the particles (a size in mm, say) is refused at its key.
void checkContainerScale(const YamlReader& in, const Entry& e, const ContainerSpec& c,
                         const std::vector<ParticleGroupSpec>& particles);
ContactSpec readContact(const YamlReader& in, const Entry& e, const MaterialMap& mats);

// excitation: every point, in grid order (frequency fastest); sweep: the study's axes.
std::vector<ExcitationSpec> readExcitationPoints(const YamlReader& in, const Entry& e);
std::vector<SweepAxis> readSweep(const YamlReader& in, const Entry& e);

SimulationSpec readSimulation(const YamlReader& in, const Entry& e);
InitialStateSpec readInitialState(const YamlReader& in, const Entry& e);
OutputSpec readOutput(const YamlReader& in, const Entry& e);

} // namespace pdamp::loader
