#include "scenarios/ForceSeries.h"

#include "core/Errors.h"
#include "core/Harmonic.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace pdamp {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  return out;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

} // namespace

ForceSeries readForceSeries(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the force series file");
  ForceSeries s;
  s.source = path;
  std::string line;
  int lineNo = 0;
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> c = cells(t);
    if (columns == 0) {
      if (c == std::vector<std::string>{"time_s", "bed_force_N"})
        columns = 2;
      else if (c == std::vector<std::string>{"time_s", "bed_force_N", "velocity_m_s"})
        columns = 3;
      else
        throw InputError(path, lineNo, "",
                         "header must be 'time_s,bed_force_N' or 'time_s,bed_force_N,velocity_m_s', got '" +
                             t + "'");
      s.hasVelocity = columns == 3;
      continue;
    }
    if (c.size() != columns)
      throw InputError(path, lineNo, "",
                       "expected " + std::to_string(columns) + " comma-separated values, got " +
                           std::to_string(c.size()));
    double v[3] = {0, 0, 0};
    for (std::size_t k = 0; k < columns; ++k) {
      char* end = nullptr;
      v[k] = std::strtod(c[k].c_str(), &end);
      if (c[k].empty() || *end != '\0' || !std::isfinite(v[k]))
        throw InputError(path, lineNo, "", "'" + c[k] + "' is not a finite number");
    }
    if (!s.t.empty() && !(v[0] > s.t.back()))
      throw InputError(path, lineNo, "time_s",
                       "times must increase; " + c[0] + " s follows " + number(s.t.back()) + " s");
    s.t.push_back(v[0]);
    s.force.push_back(v[1]);
    if (s.hasVelocity) s.velocity.push_back(v[2]);
  }
  if (columns == 0) throw InputError(path, lineNo, "", "no header line 'time_s,bed_force_N[,velocity_m_s]'");
  if (s.t.empty()) throw InputError(path, lineNo, "", "the force series holds no samples");
  return s;
}

SeriesPointMetrics seriesMetrics(const Scenario& s, const ModelSetup& m, const ForceSeries& series) {
  if (s.points.size() > 1)
    throw InputError(s.sourceFile, 0, "excitation",
                     "a force series is one excitation point, but the scenario has " +
                         std::to_string(s.points.size()) +
                         "; pick one with --set excitation.frequency_hz=F --set excitation.gamma=G");
  const ExcitationSpec& e = s.excitation;
  SeriesPointMetrics r;
  r.timeStep = chooseTimeStep(s, m, e);
  const double dt = r.timeStep.dt;
  const long n = r.timeStep.stepsPerPeriod;
  const double omega = angularFrequency(e.frequencyHz);
  r.speedAmplitude = speedAmplitude(e.amplitude, omega);
  r.measuredPeriods = s.simulation.periods - s.simulation.discardPeriods;
  // The samples `pdamp run` analyses: after steps d n + 1 ... P n (simulatePoint).
  r.firstStep = n * s.simulation.discardPeriods + 1;
  r.lastStep = n * s.simulation.periods;
  const std::size_t count = static_cast<std::size_t>(r.lastStep - r.firstStep + 1);
  std::vector<double> force, velocity;
  force.reserve(count);
  velocity.reserve(count);
  for (std::size_t k = 0; k < series.t.size(); ++k) {
    const double steps = series.t[k] / dt;
    const long j = std::lround(steps);
    if (std::abs(steps - static_cast<double>(j)) > 1e-6)
      throw InputError(series.source, 0, "time_s",
                       "sample " + std::to_string(k) + " at t = " + number(series.t[k]) +
                           " s is not a whole step of the scenario's dt = " + number(dt) + " s (" +
                           r.timeStep.reason + "); run the other code with this dt from t = 0");
    if (j < r.firstStep || j > r.lastStep) continue;
    const long expected = r.firstStep + static_cast<long>(force.size());
    if (j != expected)
      throw InputError(series.source, 0, "time_s",
                       "no sample at step " + std::to_string(expected) +
                           " (t = " + number(static_cast<double>(expected) * dt) +
                           " s); the measured window needs every step from " + std::to_string(r.firstStep) +
                           " to " + std::to_string(r.lastStep) + " (dt = " + number(dt) + " s)");
    force.push_back(series.force[k]);
    // Without a velocity column: the prescribed motion's, as simulatePoint records it.
    velocity.push_back(series.hasVelocity ? series.velocity[k]
                                          : r.speedAmplitude * std::cos(omega * static_cast<double>(j) * dt));
  }
  if (force.size() != count)
    throw InputError(series.source, 0, "time_s",
                     "the series ends at t = " + number(series.t.back()) + " s, " +
                         std::to_string(count - force.size()) +
                         " steps before the measured window does (step " + std::to_string(r.lastStep) +
                         ", t = " + number(static_cast<double>(r.lastStep) * dt) + " s)");
  r.prescribedVelocity = !series.hasVelocity;
  r.window = windowMetrics(force, velocity, dt, omega, static_cast<double>(r.firstStep) * dt, n,
                           r.speedAmplitude, m.bedMass, s.container.mass);
  return r;
}

} // namespace pdamp
