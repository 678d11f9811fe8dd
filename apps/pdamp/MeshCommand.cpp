// `pdamp mesh export SCENARIO.yaml OUT.stl`: writes the container a scenario builds, as the run's mesh path
// sees it (a primitive tessellated as for `walls: mesh`, an imported mesh after units, transform, welding and
// orientation), so a user can inspect it in any CAD viewer or feed it back as a mesh container.
#include "apps/pdamp/CommandLine.h"
#include "apps/pdamp/Commands.h"
#include "containers/Container.h"
#include "core/Errors.h"
#include "geometry/MeshExport.h"
#include "scenarios/ScenarioLoader.h"

#include <cstdio>

namespace pdamp {

namespace {

constexpr const char* kUsage =
    "pdamp mesh export SCENARIO.yaml OUT.stl [--units m|mm|in] [--ascii] [--outward] [--lab] "
    "[--set KEY=VALUE]...";

} // namespace

int meshCommand(const std::vector<std::string>& args) {
  CommandLine cli("pdamp mesh export", "Write the container a scenario builds as STL (container frame by "
                                       "default), as the run's mesh path sees it.");
  cli.positional("scenario", "SCENARIO.yaml", "the scenario file");
  cli.positional("stl", "OUT.stl", "the STL file to write");
  std::vector<std::string> overrides;
  std::string units = "mm";
  bool ascii = false, outward = false, lab = false;
  cli.value("--units", units, "m|mm|in", "length unit of the STL coordinates (default mm)");
  cli.flag("--ascii", ascii, "ASCII STL instead of binary");
  cli.flag("--outward", outward, "normals out of the cavity (a CAD solid) instead of into it");
  cli.flag("--lab", lab, "the container as it sits in the lab (its orientation applied)");
  cli.repeated("--set", overrides, "KEY=VALUE", "override a scenario key by its dotted path (repeatable)");
  const bool help = !args.empty() && (args[0] == "--help" || args[0] == "-h");
  if (!help && (args.empty() || args[0] != "export"))
    throw InputError(std::string("pdamp mesh: usage: ") + kUsage);
  if (!cli.parse(std::vector<std::string>(args.begin() + (help ? 0 : 1), args.end()))) return 0;
  cli.count(2, 2, "scenario file and STL file", kUsage);
  const std::string& scenario = cli.files()[0];
  const std::string& out = cli.files()[1];
  StlWriteOptions stl;
  stl.units = parseLengthUnit(units, "", "--units");
  if (ascii) stl.format = StlFormat::Ascii;
  stl.outwardNormals = outward;
  const Scenario s = loadScenarioFile(scenario, overrides);
  const auto container = makeContainer(s.container, s.sourceFile);
  TriangleMesh mesh = container->surface();
  // The container frame by default (what `shape: mesh` reads back unchanged); --lab turns it as it sits.
  if (lab) mesh.transform(s.container.orientation, Vec3::Zero());
  stl.solidName = s.name;
  writeStl(mesh, out, stl);
  std::printf("wrote %s: %d triangles, %s units, %s frame, normals %s (inner volume %.6g cm^3)\n",
              out.c_str(), mesh.triangleCount(), unitName(stl.units), lab ? "lab" : "container",
              stl.outwardNormals ? "out of the cavity (CAD solid)" : "into the cavity",
              1e6 * container->innerVolume());
  for (const auto& line : container->describe()) std::printf("  %s\n", line.c_str());
  return 0;
}

} // namespace pdamp
