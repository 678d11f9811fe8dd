#include "scenarios/StateFile.h"

#include "core/Errors.h"

#include <algorithm>
#include <array>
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

namespace {

constexpr const char* kColumns[12] = {"id", "radius", "density", "x",  "y",  "z",
                                      "vx", "vy",     "vz",      "wx", "wy", "wz"};

struct Row {
  long long id = 0;
  int line = 0;
  double v[12] = {};
};

// The rows in id order. Ids are a permutation of 0..n-1 (pdamp) or of 1..n (LIGGGHTS numbers atoms from 1);
// anything else is refused with the row and how to renumber.
std::vector<Row> inIdOrder(const std::string& path, std::vector<Row> rows) {
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
  const long long base = rows.front().id;
  if (base != 0 && base != 1)
    throw InputError(path, rows.front().line, "id",
                     "the smallest id is " + std::to_string(base) +
                         "; ids must be 0..n-1 or 1..n (as LIGGGHTS writes them), in any order: renumber the "
                         "rows");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].id == rows[k - 1].id)
      throw InputError(path, rows[k].line, "id",
                       "id " + std::to_string(rows[k].id) + " is also on line " +
                           std::to_string(rows[k - 1].line) + "; each particle needs its own id");
    if (rows[k].id != base + static_cast<long long>(k))
      throw InputError(path, rows[k].line, "id",
                       "id " + std::to_string(base + static_cast<long long>(k)) +
                           " is missing (ids must be " + std::to_string(base) + ".." +
                           std::to_string(base + static_cast<long long>(rows.size()) - 1) + " for " +
                           std::to_string(rows.size()) + " particles, in any order): renumber the rows");
  }
  return rows;
}

} // namespace

BedState readStateFile(const std::string& path, const std::map<double, int>& densityToMaterial,
                       std::vector<int>* lines) {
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
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty()) continue;
    Row row;
    row.line = lineNo;
    std::size_t n = 0;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const std::string c = trim(cell);
      if (n >= 12)
        throw InputError(path, lineNo, "",
                         "more than 12 comma-separated values; the columns are " + std::string(kHeader));
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(path, lineNo, kColumns[n], "'" + c + "' is not a finite number");
      row.v[n++] = v;
    }
    if (n != 12)
      throw InputError(
          path, lineNo, n < 12 ? kColumns[n] : "",
          "expected 12 comma-separated values (" + std::string(kHeader) + "), got " + std::to_string(n) +
              (n < 12 ? ": column '" + std::string(kColumns[n]) + "' and after are missing" : std::string()));
    if (row.v[0] != std::floor(row.v[0]) || std::abs(row.v[0]) > 1e15)
      throw InputError(path, lineNo, "id", "the id must be a whole number, got " + std::to_string(row.v[0]));
    row.id = static_cast<long long>(row.v[0]);
    if (row.v[1] <= 0.0) throw InputError(path, lineNo, "radius", "radius must be > 0");
    rows.push_back(row);
  }
  if (rows.empty()) throw InputError(path, lineNo, "", "the particle-state file holds no particles");
  BedState s;
  if (lines) lines->clear();
  for (const Row& r : inIdOrder(path, std::move(rows))) {
    int material = -1;
    for (const auto& [rho, id] : densityToMaterial)
      if (std::abs(rho - r.v[2]) <= 1e-9 * rho) material = id;
    if (material < 0) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.17g", r.v[2]);
      throw InputError(path, r.line, "density",
                       std::string("density ") + buf + " matches no particle material of the scenario");
    }
    s.add(r.v[1], r.v[2], material, Vec3(r.v[3], r.v[4], r.v[5]), Vec3(r.v[6], r.v[7], r.v[8]),
          Vec3(r.v[9], r.v[10], r.v[11]));
    if (lines) lines->push_back(r.line);
  }
  return s;
}

void checkStateOverlaps(const std::string& path, const BedState& s, const std::vector<int>& lines,
                        double maxOverlapRatio) {
  // Cells of the largest diameter: touching spheres are in the same or a neighbouring cell.
  double rMax = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) rMax = std::max(rMax, s.radius[i]);
  const double cell = 2.0 * rMax;
  auto key = [cell](const Vec3& p, int dx, int dy, int dz) {
    // Clamped so that an absurd coordinate cannot overflow the index (the distance test below stays exact;
    // such a particle only shares its clamped cell).
    const auto c = [cell](double u, int d) {
      return static_cast<long long>(std::clamp(std::floor(u / cell), -1e15, 1e15)) + d;
    };
    return std::array<long long, 3>{c(p.x(), dx), c(p.y(), dy), c(p.z(), dz)};
  };
  std::map<std::array<long long, 3>, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < s.size(); ++i) cells[key(s.x[i], 0, 0, 0)].push_back(i);
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key(s.x[i], dx, dy, dz));
          if (it == cells.end()) continue;
          for (std::size_t j : it->second) {
            if (j <= i) continue;
            const double ri = s.radius[i], rj = s.radius[j];
            const double overlap = ri + rj - (s.x[i] - s.x[j]).norm();
            const double rStar = ri * rj / (ri + rj);
            if (overlap <= maxOverlapRatio * rStar) continue;
            char buf[256];
            std::snprintf(buf, sizeof buf,
                          "particles on lines %d and %d overlap by %.3g m = %.3g R*, beyond the %.3g R* at "
                          "which a run stops (the contact law's limit); move them apart",
                          lines.at(i), lines.at(j), overlap, overlap / rStar, maxOverlapRatio);
            throw InputError(path, lines.at(j), "x,y,z", buf);
          }
        }
  }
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
