#include "scenarios/PointRecords.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace pdamp {

namespace {

std::string modeMetricsJson(const MotionModeResult& m) {
  std::string out = "{";
  char buf[64];
  for (const auto& [name, value] : m.metrics) {
    std::snprintf(buf, sizeof buf, "%.17g", value);
    out += (out.size() > 1 ? ", \"" : "\"") + name + "\": " + buf;
  }
  if (m.mode == MotionMode::Transition)
    out += std::string(out.size() > 1 ? ", " : "") + "\"nearest\": \"" + toString(m.nearest) +
           "\", \"second_nearest\": \"" + toString(m.secondNearest) + "\"";
  return out + "}";
}

// Field order of the byte form; the record is small, so clarity wins over compactness.
struct Writer {
  std::string out;
  void f64(double v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void i64(std::int64_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void str(const std::string& s) {
    i64(static_cast<std::int64_t>(s.size()));
    out += s;
  }
};
struct Reader {
  const std::string& in;
  std::size_t at = 0;
  void take(void* to, std::size_t n) {
    if (at + n > in.size()) throw std::runtime_error("a point record arrived truncated");
    std::memcpy(to, in.data() + at, n);
    at += n;
  }
  double f64() {
    double v;
    take(&v, sizeof v);
    return v;
  }
  std::int64_t i64() {
    std::int64_t v;
    take(&v, sizeof v);
    return v;
  }
  std::string str() {
    const std::int64_t n = i64();
    if (n < 0 || at + static_cast<std::size_t>(n) > in.size())
      throw std::runtime_error("a point record arrived malformed");
    std::string s = in.substr(at, static_cast<std::size_t>(n));
    at += static_cast<std::size_t>(n);
    return s;
  }
};

} // namespace

PointRecord makePointRecord(const Study& study, const StudyItem& item, const Scenario& s,
                            const PointResult& r) {
  PointRecord p;
  p.frequencyHz = r.frequencyHz;
  p.gamma = r.gamma;
  p.amplitude = r.amplitude;
  p.direction = s.excitation.direction;
  p.seed = s.simulation.seed;
  p.etaStar = r.metrics.etaStar;
  p.lossFactor = r.metrics.lossFactor;
  p.mEffRatio = r.metrics.mEffRatio;
  p.eDissPerCycle = r.metrics.eDissPerCycle;
  p.eDissLedgerPerCycle = r.eDissLedgerPerCycle;
  p.normalPerCycle = r.normalPerCycle;
  p.frictionPerCycle = r.frictionPerCycle;
  p.containerWorkPerCycle = r.containerWorkPerCycle;
  p.ledgerResidualRatio = r.ledgerResidualRatio;
  p.motionMode = toString(r.motionMode.mode);
  p.motionModeMetrics = modeMetricsJson(r.motionMode);
  p.dt = r.timeStep.dt;
  p.steps = r.steps;
  p.wallSeconds = r.wallSeconds;
  const StudyCase& c = study.cases[static_cast<std::size_t>(item.caseIndex)];
  p.caseParameters = c.parameters;
  p.caseLabel = c.label;
  p.itemId = item.id;
  p.caseIndex = item.caseIndex;
  p.pointIndex = item.pointIndex;
  p.realisation = item.realisation;
  p.etaStarDrift = r.trend.relativeDrift;
  return p;
}

std::string encodePointRecord(const PointRecord& p) {
  Writer w;
  for (double v : {p.frequencyHz, p.gamma, p.amplitude, p.direction.x(), p.direction.y(), p.direction.z(),
                   p.etaStar, p.lossFactor, p.mEffRatio, p.eDissPerCycle, p.eDissLedgerPerCycle,
                   p.normalPerCycle, p.frictionPerCycle, p.containerWorkPerCycle, p.ledgerResidualRatio, p.dt,
                   p.wallSeconds, p.etaStarDrift})
    w.f64(v);
  for (std::int64_t v :
       {static_cast<std::int64_t>(p.seed), p.steps, p.itemId, p.caseIndex, p.pointIndex, p.realisation})
    w.i64(v);
  for (const std::string* s : {&p.caseParameters, &p.caseLabel, &p.motionMode, &p.motionModeMetrics})
    w.str(*s);
  return w.out;
}

PointRecord decodePointRecord(const std::string& bytes) {
  Reader r{bytes};
  PointRecord p;
  for (double* v : {&p.frequencyHz, &p.gamma, &p.amplitude}) *v = r.f64();
  const double dx = r.f64(), dy = r.f64(), dz = r.f64();
  p.direction = Vec3(dx, dy, dz);
  for (double* v : {&p.etaStar, &p.lossFactor, &p.mEffRatio, &p.eDissPerCycle, &p.eDissLedgerPerCycle,
                    &p.normalPerCycle, &p.frictionPerCycle, &p.containerWorkPerCycle, &p.ledgerResidualRatio,
                    &p.dt, &p.wallSeconds, &p.etaStarDrift})
    *v = r.f64();
  p.seed = static_cast<std::uint64_t>(r.i64());
  for (std::int64_t* v : {&p.steps, &p.itemId, &p.caseIndex, &p.pointIndex, &p.realisation}) *v = r.i64();
  for (std::string* s : {&p.caseParameters, &p.caseLabel, &p.motionMode, &p.motionModeMetrics}) *s = r.str();
  if (r.at != bytes.size()) throw std::runtime_error("a point record arrived with trailing bytes");
  return p;
}

} // namespace pdamp
