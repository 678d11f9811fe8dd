// `pdamp mesh export SCENARIO.yaml OUT.stl`: writes the container a scenario builds, as the run's mesh path
// sees it (a primitive tessellated as for `walls: mesh`, an imported mesh after units, transform, welding and
// orientation), so a user can inspect it in any CAD viewer or feed it back as a mesh container.
#include "apps/pdamp/Commands.h"
#include "containers/Container.h"
#include "core/Errors.h"
#include "geometry/MeshExport.h"
#include "scenarios/ScenarioLoader.h"

#include <cstdio>

namespace pdamp {

namespace {

constexpr const char* kUsage =
    "usage: pdamp mesh export SCENARIO.yaml OUT.stl [--units m|mm|in] [--ascii] [--outward] [--lab] "
    "[--set KEY=VALUE]...";

} // namespace

int meshCommand(const std::vector<std::string>& args) {
  if (args.empty() || args[0] != "export") throw InputError(std::string("pdamp mesh: ") + kUsage);
  std::string scenario, out;
  std::vector<std::string> overrides;
  StlWriteOptions stl;
  stl.units = LengthUnit::Millimetre;
  bool lab = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError("pdamp mesh export: " + a + " needs a value");
      return args[++i];
    };
    if (a == "--units")
      stl.units = parseLengthUnit(value(), "", "--units");
    else if (a == "--ascii")
      stl.format = StlFormat::Ascii;
    else if (a == "--outward")
      stl.outwardNormals = true;
    else if (a == "--lab")
      lab = true;
    else if (a == "--set")
      overrides.push_back(value());
    else if (!a.empty() && a[0] == '-')
      throw InputError("pdamp mesh export: unknown option '" + a + "'; " + kUsage);
    else if (scenario.empty())
      scenario = a;
    else if (out.empty())
      out = a;
    else
      throw InputError(std::string("pdamp mesh export: too many arguments; ") + kUsage);
  }
  if (out.empty()) throw InputError(std::string("pdamp mesh export: ") + kUsage);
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
