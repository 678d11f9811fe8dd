#include "scenarios/StateFile.h"

#include "core/Errors.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace pdamp {

namespace {
constexpr const char* kHeader = "id,radius,density,x,y,z,vx,vy,vz,wx,wy,wz";

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}
} // namespace

BedState readStateFile(const std::string& path, const std::map<double, int>& densityToMaterial) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "initial_state.file", "cannot open the particle-state file");
  std::string line;
  int lineNo = 0;
  if (!std::getline(in, line))
    throw InputError(path, 1, "", "empty particle-state file; expected header " + std::string(kHeader));
  ++lineNo;
  std::string header;
  for (char ch : trim(line))
    if (ch != ' ') header += ch;
  if (header != kHeader)
    throw InputError(path, 1, "", "header must be '" + std::string(kHeader) + "', got '" + trim(line) + "'");
  BedState s;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty()) continue;
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const std::string c = trim(cell);
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(path, lineNo, "", "'" + c + "' is not a finite number");
      f.push_back(v);
    }
    if (f.size() != 12)
      throw InputError(path, lineNo, "",
                       "expected 12 comma-separated values, got " + std::to_string(f.size()));
    if (f[0] != static_cast<double>(s.size()))
      throw InputError(path, lineNo, "id",
                       "ids must run 0, 1, 2, ... in order; expected " + std::to_string(s.size()));
    if (f[1] <= 0.0) throw InputError(path, lineNo, "radius", "radius must be > 0");
    int material = -1;
    for (const auto& [rho, id] : densityToMaterial)
      if (std::abs(rho - f[2]) <= 1e-9 * rho) material = id;
    if (material < 0)
      throw InputError(path, lineNo, "density",
                       "density " + cell + " matches no particle material of the scenario");
    s.add(f[1], f[2], material, Vec3(f[3], f[4], f[5]), Vec3(f[6], f[7], f[8]), Vec3(f[9], f[10], f[11]));
  }
  if (s.size() == 0) throw InputError(path, lineNo, "", "the particle-state file holds no particles");
  return s;
}

void writeStateFile(const std::string& path, const BedState& s) {
  const std::string part = path + ".part";
  {
    std::ofstream out(part);
    if (!out) throw InputError(path, 0, "--export-state", "cannot write the particle-state file");
    out << kHeader << '\n';
    char buf[512];
    for (std::size_t i = 0; i < s.size(); ++i) {
      std::snprintf(buf, sizeof buf,
                    "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", i, s.radius[i],
                    s.density[i], s.x[i].x(), s.x[i].y(), s.x[i].z(), s.v[i].x(), s.v[i].y(), s.v[i].z(),
                    s.w[i].x(), s.w[i].y(), s.w[i].z());
      out << buf;
    }
    if (!out) throw InputError(path, 0, "--export-state", "writing the particle-state file failed");
  }
  std::filesystem::rename(part, path);
}

} // namespace pdamp
