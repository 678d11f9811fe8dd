#include "scenarios/CorTableFile.h"

#include "core/Errors.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pdamp {

CorTable readCorTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "contact.restitution.table", "cannot open the restitution table");
  CorTable t;
  std::string line;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line.rfind("speed_m_s,restitution", 0) != 0)
        throw InputError(path, lineNo, "", "the header must start with 'speed_m_s,restitution'");
      header = true;
      continue;
    }
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || (*end != '\0' && *end != '\r') || !std::isfinite(v))
        throw InputError(path, lineNo, "", "'" + cell + "' is not a finite number");
      f.push_back(v);
    }
    if (f.size() < 2) throw InputError(path, lineNo, "", "expected at least speed_m_s and restitution");
    t.speeds.push_back(f[0]);
    t.restitutions.push_back(f[1]);
    t.contactTimes.push_back(f.size() > 2 ? f[2] : 0.0);
    t.maxPlasticStrains.push_back(f.size() > 3 ? f[3] : 0.0);
  }
  if (!header) throw InputError(path, lineNo, "", "empty restitution table");
  return t;
}

void writeCorTable(const std::string& path, const CorTable& t, const std::string& comment) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const std::string part = path + ".part";
  {
    std::ofstream out(part);
    if (!out) throw InputError(path, 0, "--out", "cannot write the restitution table");
    if (!comment.empty()) out << "# " << comment << '\n';
    out << "speed_m_s,restitution,contact_time_s,max_plastic_strain\n";
    char buf[160];
    for (std::size_t k = 0; k < t.speeds.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g,%.6f,%.6e,%.6e\n", t.speeds[k], t.restitutions[k],
                    t.contactTimes[k], t.maxPlasticStrains[k]);
      out << buf;
    }
    if (!out) throw InputError(path, 0, "--out", "writing the restitution table failed");
  }
  std::filesystem::rename(part, path);
}

} // namespace pdamp
