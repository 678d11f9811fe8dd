#include "scenarios/PointRecords.h"

#include <cstdio>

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
  p.contactEvaluations = r.contactEvaluations;
  p.normalCaps = r.dampingCaps;
  p.frictionCaps = r.frictionCaps;
  p.normalCapDeficitPerCycle = r.normalCapDeficitPerCycle;
  p.frictionCapDeficitPerCycle = r.frictionCapDeficitPerCycle;
  p.capDeficitRatio = r.capDeficitRatio;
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

} // namespace pdamp
