#include "analysis/MotionModes.h"

#include "core/Errors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>

namespace pdamp {

namespace {

constexpr double kUnitTolerance = 1e-6; // |d| and |g| must be 1 (or 0 for g) within this

// Sufficient statistics of a group of particles in one snapshot (weights w = r^3, i.e. mass at one density).
struct Sums {
  double w = 0.0;        // sum w
  Vec3 p = Vec3::Zero(); // sum w v_rel
  double q = 0.0;        // sum w |v_rel|^2
  double wh = 0.0;       // sum w height
  double n = 0.0;        // particle count
  void add(double wi, const Vec3& u, double h) {
    w += wi;
    p += wi * u;
    q += wi * u.squaredNorm();
    wh += wi * h;
    n += 1.0;
  }
  void add(const Sums& o) {
    w += o.w;
    p += o.p;
    q += o.q;
    wh += o.wh;
    n += o.n;
  }
  // sum w |v_rel - mean|^2: the irregular part of the relative motion.
  double spreadSq() const { return w > 0.0 ? std::max(0.0, q - p.squaredNorm() / w) : 0.0; }
};

// How far the bed can translate rigidly along `dir` before a sphere touches a wall: for each sphere the
// largest t with |x_k + t dir_k| <= a_k - r on every axis, minimised over the spheres; clamped at 0.
double clearanceAlong(const Vec3& dir, const ModeSnapshot& s, const ModeBed& bed) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    const Vec3 x = s.position[i] - bed.centre;
    const double r = bed.radius[i];
    for (int k = 0; k < 3; ++k) {
      if (std::abs(dir[k]) < 1e-12) continue;
      const double room = bed.halfExtents[k] - r - (dir[k] > 0.0 ? x[k] : -x[k]);
      best = std::min(best, room / std::abs(dir[k]));
    }
  }
  return std::max(0.0, best);
}

// Length of the box along d through its centre (the chord), the L of paper Eq. (21).
double boxLengthAlong(const Vec3& d, const Vec3& half) {
  double len = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (std::abs(d[k]) > 1e-12) len = std::min(len, 2.0 * half[k] / std::abs(d[k]));
  return len;
}

bool finite(const Vec3& v) {
  return v.allFinite();
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// One inequality of a mode's region: value <= bound (upper) or value >= bound (lower). The violation is
// measured in units of `scale`, so distances of different metrics add up comparably.
struct Constraint {
  const char* label;
  double value;
  bool upper;
  double bound;
  double scale;
  double violation() const {
    const double v = upper ? value - bound : bound - value;
    return std::max(0.0, v) / scale;
  }
  std::string text() const {
    const bool ok = violation() == 0.0;
    const char* op = upper ? (ok ? " <= " : " > ") : (ok ? " >= " : " < ");
    return std::string(label) + " " + fmt(value) + op + fmt(bound);
  }
};

// One condition of a region: met if any of its alternatives is (an empty second alternative is unused).
struct Condition {
  Constraint a;
  std::optional<Constraint> b;
  double violation() const { return b ? std::min(a.violation(), b->violation()) : a.violation(); }
  std::string text() const { return b ? "(" + a.text() + " or " + b->text() + ")" : a.text(); }
};

struct Region {
  MotionMode mode;
  std::vector<Condition> conditions;
  double distance() const {
    double s = 0.0;
    for (const auto& c : conditions) s += c.violation() * c.violation();
    return std::sqrt(s);
  }
  // The conditions that decide: all of them for a fit, the violated ones otherwise.
  std::string explain(bool violatedOnly) const {
    std::string out;
    for (const auto& c : conditions) {
      if (violatedOnly && c.violation() == 0.0) continue;
      if (!out.empty()) out += ", ";
      out += c.text();
    }
    return out;
  }
};

void validate(std::span<const ModeSnapshot> snapshots, const ModeBed& bed, double speedAmplitude,
              const MotionModeCriteria& c) {
  if (snapshots.empty())
    throw InputError("motion modes: no snapshots (sample the bed at the x = 0 crossings)");
  const std::size_t n = bed.radius.size();
  if (n == 0) throw InputError("motion modes: the bed has no particles");
  if (!(speedAmplitude > 0.0) || !std::isfinite(speedAmplitude))
    throw InputError("motion modes: the speed amplitude V must be positive, got " + fmt(speedAmplitude));
  for (double r : bed.radius)
    if (!(r > 0.0) || !std::isfinite(r)) throw InputError("motion modes: particle radii must be positive");
  if (!finite(bed.halfExtents) || bed.halfExtents.minCoeff() <= 0.0)
    throw InputError("motion modes: the box half extents must be positive");
  if (!finite(bed.excitationDirection) || std::abs(bed.excitationDirection.norm() - 1.0) > kUnitTolerance)
    throw InputError("motion modes: the excitation direction must be a unit vector");
  const double g = bed.gravityDirection.norm();
  if (!std::isfinite(g) || (g != 0.0 && std::abs(g - 1.0) > kUnitTolerance))
    throw InputError("motion modes: the gravity direction must be a unit vector or zero");
  if (!(c.layerThickness > 0.0) || c.minLayerPopulation < 1 || !(c.stillSpeed > 0.0) ||
      !(c.irregularSpread > c.stillSpeed) || !(c.shuttleMax > 0.0) || !(c.shuttleMin > c.shuttleMax) ||
      !(c.minClearance > 0.0) || !(c.bodySpread > 0.0) || !(bed.freeTravel >= 0.0) ||
      !(c.decoupledCounter > c.coupledCounter) || !(c.coupledSpeed > c.decoupledSpeed) ||
      !(c.decoupledSpeed > 0.0))
    throw InputError("motion modes: criteria need positive layerThickness, minLayerPopulation, stillSpeed, "
                     "shuttleMax, minClearance and decoupledSpeed, and irregularSpread > "
                     "stillSpeed, shuttleMin > shuttleMax, decoupledCounter > coupledCounter, coupledSpeed > "
                     "decoupledSpeed (otherwise the mode regions overlap), positive bodySpread and a "
                     "non-negative freeTravel");
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const ModeSnapshot& s = snapshots[k];
    const std::string where = "motion modes: snapshot " + std::to_string(k) + ": ";
    if (s.position.size() != n || s.relativeVelocity.size() != n ||
        (!s.absoluteVelocity.empty() && s.absoluteVelocity.size() != n))
      throw InputError(where +
                       "position, relativeVelocity and absoluteVelocity (if given) need one entry per "
                       "particle (" +
                       std::to_string(n) + ")");
    if (!finite(s.containerVelocity)) throw InputError(where + "container velocity is not finite");
    const double vc = s.containerVelocity.dot(bed.excitationDirection);
    const bool plus = s.crossing == Crossing::PlusV;
    if ((plus && !(vc > 0.0)) || (!plus && !(vc < 0.0)))
      throw InputError(where + "crossing labelled " + (plus ? "+V" : "-V") +
                       " but container velocity . d = " + fmt(vc) + " m/s");
    for (std::size_t i = 0; i < n; ++i)
      if (!finite(s.position[i]) || !finite(s.relativeVelocity[i]) ||
          (!s.absoluteVelocity.empty() && !finite(s.absoluteVelocity[i])))
        throw InputError(where + "particle " + std::to_string(i) + " has a non-finite position or velocity");
  }
}

// Groups the raw slabs (index 0 at the bottom) so that each holds at least minPop particles per snapshot:
// from the top down a sparse slab joins the one below; a sparse bottom group joins the group above.
// Returns, per group, the range [first, last] of raw slabs, bottom group first.
std::vector<std::array<std::size_t, 2>> groupSlabs(const std::vector<double>& pop, double minPop) {
  std::vector<std::array<std::size_t, 2>> groups; // built top first
  std::size_t top = pop.size();
  double acc = 0.0;
  for (std::size_t k = pop.size(); k-- > 0;) {
    acc += pop[k];
    if (acc >= minPop) {
      groups.push_back({k, top - 1});
      top = k;
      acc = 0.0;
    }
  }
  if (top > 0) { // a sparse remainder at the bottom
    if (groups.empty())
      groups.push_back({0, top - 1});
    else
      groups.back()[0] = 0;
  }
  std::reverse(groups.begin(), groups.end());
  return groups;
}

} // namespace

double MotionModeResult::metric(const std::string& name) const {
  const auto it = metrics.find(name);
  if (it == metrics.end()) throw InputError("motion modes: no metric named '" + name + "'");
  return it->second;
}

std::string toString(MotionMode mode) {
  switch (mode) {
  case MotionMode::SolidLike:
    return "solid-like";
  case MotionMode::LocalFluidization:
    return "local-fluidization";
  case MotionMode::GlobalFluidization:
    return "global-fluidization";
  case MotionMode::BouncingBed:
    return "bouncing-bed";
  case MotionMode::Decoupled:
    return "decoupled";
  case MotionMode::Transition:
    return "transition";
  }
  return "transition";
}

MotionModeResult classifyMotionMode(std::span<const ModeSnapshot> snapshots, const ModeBed& bed,
                                    double speedAmplitude, const MotionModeCriteria& criteria) {
  validate(snapshots, bed, speedAmplitude, criteria);
  const std::size_t n = bed.radius.size();
  const double nSnap = static_cast<double>(snapshots.size());
  const double V = speedAmplitude;
  const Vec3& d = bed.excitationDirection;
  const bool zeroGravity = bed.gravityDirection.norm() == 0.0;

  double meanRadius = 0.0;
  for (double r : bed.radius) meanRadius += r;
  meanRadius /= static_cast<double>(n);
  const double diameter = 2.0 * meanRadius;
  const double thickness = criteria.layerThickness * diameter;
  const double gapFloor = criteria.minClearance * diameter;

  // Per snapshot: whole-bed sums, absolute-speed sum, the raw slabs, and the clearance split.
  std::vector<std::vector<Sums>> slabs(snapshots.size());
  Sums bedAll;
  double bedSpreadSq = 0.0, absSq = 0.0, counter = 0.0;
  double driftPlus = 0.0, driftMinus = 0.0, posPlus = 0.0, posMinus = 0.0, clearanceSum = 0.0;
  double comPlus = 0.0, comMinus = 0.0; // sums of the bed's centre of mass along d (container frame)
  int nPlus = 0, nMinus = 0;
  double pcSum = 0.0, wcSum = 0.0, forceSum = 0.0;
  int contactSnapshots = 0;
  std::size_t maxSlab = 0;
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const ModeSnapshot& s = snapshots[k];
    const double sign = s.crossing == Crossing::PlusV ? 1.0 : -1.0;
    // Height axis: against gravity; in zero gravity along s d, away from the wall that pushed the bed during
    // the quarter period before the crossing (the inertial force -m a_c pressed the bed onto it).
    const Vec3 up = zeroGravity ? Vec3(sign * d) : Vec3(-bed.gravityDirection);
    double h0 = std::numeric_limits<double>::infinity();
    for (const Vec3& x : s.position) h0 = std::min(h0, x.dot(up));
    Sums snap;
    double wx = 0.0;
    auto& sl = slabs[k];
    for (std::size_t i = 0; i < n; ++i) {
      const double r = bed.radius[i];
      const double w = r * r * r;
      const Vec3& u = s.relativeVelocity[i];
      const Vec3 va = s.absoluteVelocity.empty() ? Vec3(u + s.containerVelocity) : s.absoluteVelocity[i];
      const double h = s.position[i].dot(up) - h0;
      // Slab k holds centres within half a thickness of k thicknesses above the lowest centre.
      const auto idx = static_cast<std::size_t>(std::floor(h / thickness + 0.5));
      if (idx >= sl.size()) sl.resize(idx + 1);
      sl[idx].add(w, u, h);
      snap.add(w, u, h);
      wx += w * (s.position[i] - bed.centre).dot(d);
      absSq += w * va.squaredNorm();
      counter += -sign * w * u.dot(d);
    }
    maxSlab = std::max(maxSlab, sl.size());
    bedAll.add(snap);
    bedSpreadSq += snap.spreadSq();
    const double meanAlongD = snap.p.dot(d) / snap.w;
    const double cPlus = clearanceAlong(d, s, bed), cMinus = clearanceAlong(-d, s, bed);
    const double gap = cPlus + cMinus;
    clearanceSum += gap;
    // +1 with the bed against the +d wall, -1 against the -d wall; damped when the free travel is below the
    // floor so that a bed filling the box does not read as shuttling.
    const double position = (cMinus - cPlus) / std::max(gap, gapFloor);
    if (sign > 0.0) {
      ++nPlus;
      driftPlus += meanAlongD;
      posPlus += position;
      comPlus += wx / snap.w;
    } else {
      ++nMinus;
      driftMinus += meanAlongD;
      posMinus += position;
      comMinus += wx / snap.w;
    }
    if (s.contacts) {
      ++contactSnapshots;
      pcSum += s.contacts->particleContacts;
      wcSum += s.contacts->wallContacts;
      forceSum += s.contacts->meanWallForce;
    }
  }

  // Pool the slabs over the snapshots, then merge the sparse ones.
  std::vector<double> pop(maxSlab, 0.0);
  for (const auto& sl : slabs)
    for (std::size_t j = 0; j < sl.size(); ++j) pop[j] += sl[j].n / nSnap;
  const auto groups = groupSlabs(pop, static_cast<double>(criteria.minLayerPopulation));

  MotionModeResult res;
  for (const auto& g : groups) {
    double w = 0.0, q = 0.0, spreadSq = 0.0, wh = 0.0, cnt = 0.0;
    for (const auto& sl : slabs) {
      Sums merged;
      for (std::size_t j = g[0]; j <= g[1] && j < sl.size(); ++j) merged.add(sl[j]);
      w += merged.w;
      q += merged.q;
      wh += merged.wh;
      cnt += merged.n;
      spreadSq += merged.spreadSq();
    }
    MotionModeResult::Layer L;
    L.height = w > 0.0 ? wh / w / diameter : 0.0;
    L.population = cnt / nSnap;
    L.relSpeed = w > 0.0 ? std::sqrt(q / w) / V : 0.0;
    L.spread = w > 0.0 ? std::sqrt(spreadSq / w) / V : 0.0;
    L.coherence = L.relSpeed > 0.0 ? 1.0 - (L.spread * L.spread) / (L.relSpeed * L.relSpeed) : 1.0;
    res.layers.push_back(L);
  }

  // Whole-bed metrics.
  const double relSpeed = std::sqrt(bedAll.q / bedAll.w) / V;
  const double absSpeed = std::sqrt(absSq / bedAll.w) / V;
  const double spread = std::sqrt(bedSpreadSq / bedAll.w) / V;
  const double coherence = relSpeed > 0.0 ? 1.0 - (spread * spread) / (relSpeed * relSpeed) : 1.0;
  const bool bothCrossings = nPlus > 0 && nMinus > 0;
  // Alternating parts (half the difference of the +V and -V means): a bed that shuttles between the walls
  // swaps its wall and the sign of its relative drift with the container's direction.
  const double drift = bothCrossings ? 0.5 * (driftPlus / nPlus - driftMinus / nMinus) / V : 0.0;
  const double shuttle = bothCrossings ? 0.5 * (posPlus / nPlus - posMinus / nMinus) : 0.0;
  // How far the centre of mass swings to the trailing wall between the crossings, half the difference of
  // the -V and +V means: it survives a bed that spreads over the box, where the extreme spheres close the
  // clearance.
  const double swing = bothCrossings ? 0.5 * (comMinus / nMinus - comPlus / nPlus) : 0.0;
  const double clearance = clearanceSum / nSnap;
  // The swing as a share of the free travel h, capped at 1: a packed bed riding alternately on the trailing
  // walls carries its centre of mass across h even when it deforms and its extreme spheres touch both walls
  // (nearly full boxes), where the clearance-based shuttle sees nothing.
  const double swingRatio = bed.freeTravel > 0.0 ? std::clamp(2.0 * swing / bed.freeTravel, 0.0, 1.0) : 0.0;
  const double boxLength = boxLengthAlong(d, bed.halfExtents);

  // Layer-profile metrics.
  const auto& layers = res.layers;
  const std::size_t nL = layers.size();
  int moving = 0, irregular = 0;
  std::vector<double> rel;
  double minSpread = std::numeric_limits<double>::infinity(), maxSpread = 0.0;
  for (const auto& L : layers) {
    if (L.relSpeed >= criteria.stillSpeed) ++moving;
    if (L.spread >= criteria.irregularSpread) ++irregular;
    rel.push_back(L.relSpeed);
    minSpread = std::min(minSpread, L.spread);
    maxSpread = std::max(maxSpread, L.spread);
  }
  std::sort(rel.begin(), rel.end(), std::greater<>());
  const double secondRel = nL >= 2 ? rel[1] : rel[0];
  const double topSpread =
      nL >= 2 ? std::min(layers[nL - 1].spread, layers[nL - 2].spread) : layers[0].spread;

  auto& m = res.metrics;
  m["snapshots"] = nSnap;
  m["crossingsPlusV"] = nPlus;
  m["crossingsMinusV"] = nMinus;
  m["particles"] = static_cast<double>(n);
  m["layers"] = static_cast<double>(nL);
  m["layerThickness"] = thickness;
  m["relSpeed"] = relSpeed;
  m["absSpeed"] = absSpeed;
  m["spread"] = spread;
  m["coherence"] = coherence;
  const double counterMotion = counter / bedAll.w / V;
  m["counterMotion"] = counterMotion;
  m["drift"] = drift;
  m["shuttle"] = shuttle;
  m["swing"] = swing;
  m["swingDiameters"] = swing / diameter;
  m["swingRatio"] = swingRatio;
  m["freeTravel"] = bed.freeTravel;
  m["clearance"] = clearance;
  m["clearanceDiameters"] = clearance / diameter;
  m["clearanceRatio"] = clearance / boxLength;
  m["movingLayers"] = moving;
  m["irregularLayers"] = irregular;
  m["secondLayerRelSpeed"] = secondRel;
  m["bottomRelSpeed"] = layers[0].relSpeed;
  m["bottomSpread"] = layers[0].spread;
  m["topSpread"] = topSpread;
  m["minLayerSpread"] = minSpread;
  m["maxLayerSpread"] = maxSpread;
  if (contactSnapshots > 0) {
    m["contactSnapshots"] = contactSnapshots;
    m["coordination"] = 2.0 * pcSum / (contactSnapshots * static_cast<double>(n));
    m["wallContactsPerParticle"] = wcSum / (contactSnapshots * static_cast<double>(n));
    m["meanWallForce"] = forceSum / contactSnapshots;
  }

  // The regions (docs/motion-modes.md). They are disjoint by construction: bouncing bed vs the rest by the
  // shuttle; decoupled vs solid-like and fluidized by counterMotion and absSpeed; solid-like vs fluidized
  // and local vs global because stillSpeed < irregularSpread and a layer's spread <= its relSpeed.
  const MotionModeCriteria& c = criteria;
  const double speedScale = c.stillSpeed;
  const double shuttleScale = c.shuttleMin - c.shuttleMax;
  // The bed's alternation between the walls: the shuttle of its extreme spheres, or the swing of its centre
  // of mass for a bed that moves as a body (an agitated fluid sloshes too, with a larger spread).
  const bool bodyLike = maxSpread < c.bodySpread;
  const double absShuttle = bodyLike ? std::max(std::abs(shuttle), swingRatio) : std::abs(shuttle);
  m["alternation"] = absShuttle;
  const Condition resting{{"alternation", absShuttle, true, c.shuttleMax, shuttleScale}, std::nullopt};
  const Condition coupled{{"counterMotion", counterMotion, true, c.coupledCounter, speedScale},
                          Constraint{"RMS|v_abs|/V", absSpeed, false, c.coupledSpeed, speedScale}};
  auto one = [](const char* label, double value, bool upper, double bound, double scale) {
    return Condition{{label, value, upper, bound, scale}, std::nullopt};
  };
  const std::array<Region, 5> regions{{
      {MotionMode::Decoupled,
       {one("counterMotion", counterMotion, false, c.decoupledCounter, speedScale),
        one("RMS|v_abs|/V", absSpeed, true, c.decoupledSpeed, speedScale), resting}},
      {MotionMode::BouncingBed,
       {one("alternation", absShuttle, false, c.shuttleMin, shuttleScale),
        one("free travel/diameter", std::max(clearance, 2.0 * swing) / diameter, false, c.minClearance,
            c.minClearance)}},
      {MotionMode::SolidLike,
       {one("2nd-fastest layer RMS|v_rel|/V", secondRel, true, c.stillSpeed, speedScale), resting, coupled}},
      {MotionMode::LocalFluidization,
       {one("layers", static_cast<double>(nL), false, 3.0, 1.0),
        one("bottom layer RMS|v_rel|/V", layers[0].relSpeed, true, c.stillSpeed, speedScale),
        one("top-two-layer spread/V", topSpread, false, c.irregularSpread, speedScale), resting, coupled}},
      {MotionMode::GlobalFluidization,
       {one("min layer spread/V", minSpread, false, c.irregularSpread, speedScale), resting, coupled}},
  }};

  std::array<double, 5> dist{};
  for (std::size_t r = 0; r < regions.size(); ++r) {
    dist[r] = regions[r].distance();
    m["distance." + toString(regions[r].mode)] = dist[r];
  }
  std::array<std::size_t, 5> order{0, 1, 2, 3, 4};
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return dist[a] < dist[b]; });
  const Region& first = regions[order[0]];
  const Region& second = regions[order[1]];
  res.nearest = first.mode;
  res.secondNearest = second.mode;

  const std::string profile = std::to_string(moving) + " of " + std::to_string(nL) + " layers move, " +
                              std::to_string(irregular) + " irregular";
  const std::string crossingNote =
      bothCrossings ? "" : " (only one crossing direction: shuttle and drift not measurable)";
  if (dist[order[0]] == 0.0) {
    res.mode = first.mode;
    res.reason = toString(first.mode) + ": " + first.explain(false) + "; " + profile + crossingNote;
  } else {
    res.mode = MotionMode::Transition;
    res.reason = "transition between " + toString(first.mode) + " (distance " + fmt(dist[order[0]]) + ": " +
                 first.explain(true) + ") and " + toString(second.mode) + " (distance " +
                 fmt(dist[order[1]]) + ": " + second.explain(true) + "); " + profile + crossingNote;
  }
  return res;
}

} // namespace pdamp
