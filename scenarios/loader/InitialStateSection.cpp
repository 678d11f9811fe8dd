// `initial_state:`: a particle-state file, or how the bed is filled.
#include "scenarios/loader/Sections.h"

#include <filesystem>
#include <system_error>

namespace pdamp::loader {

namespace fs = std::filesystem;

InitialStateSpec readInitialState(const YamlReader& in, const Entry& e) {
  in.requireMap(e, {"file", "fill", "fill_direction"});
  InitialStateSpec spec;
  const auto fill = in.find(e, "fill");
  const auto file = in.find(e, "file");
  const auto direction = in.find(e, "fill_direction");
  if (fill && file) in.fail(e.line, e.key, "give either file or fill, not both");
  if (direction) {
    if (file)
      in.fail(direction->line, direction->key, "a state read from a file is not filled: drop fill_direction");
    const Vec3 d = in.vec3(*direction, "a number", [](double x) { return std::isfinite(x); });
    if (!(d.norm() > 0.0)) in.failValue(*direction, "must be a non-zero vector [x, y, z]");
    spec.fillDirection = d.normalized();
    if (!fill) return spec;
  }
  if (fill) {
    spec.fill =
        in.choice(*fill, {"random", "ordered"}) == "ordered" ? FillMethod::Ordered : FillMethod::Random;
    return spec;
  }
  if (!file) in.fail(e.line, e.key, "needs file: STATE.csv or fill: random|ordered");
  const Entry f = *file;
  const std::string name = in.text(f);
  fs::path path(name);
  if (path.is_relative() && !in.baseDir().empty()) path = fs::path(in.baseDir()) / path;
  path = path.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    in.failValue(f, "file '" + name + "' not found (looked for '" + path.string() +
                        "'; relative paths are taken from the scenario file's directory)");
  spec.file = path.string();
  return spec;
}

} // namespace pdamp::loader
