#include "scenarios/BedPreparation.h"

#include "containers/Capacity.h"
#include "core/Errors.h"
#include "core/Harmonic.h"
#include "core/SplitMix.h"
#include "engine/contact/RestitutionModel.h"
#include "engine/system/Settler.h"
#include "geometry/LatticeFill.h"
#include "scenarios/StateFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace pdamp {

namespace {

constexpr double kRestDrag = 200.0;     // settling drag while the compacted bed comes to rest [1/s]
constexpr double kRestCheck = 1e-3;     // interval of the quiet checks then [s]
constexpr double kCalmTime = 0.05;      // after the tap, before the bed's height is measured [s]
constexpr double kPressStepTime = 5e-3; // per lid step of 1 % of the radius [s]

// The compaction only has to reach a packing, so its contacts use a constant e = 0.8 whatever the
// scenario's restitution: an e(v) table damps fast impacts so hard that the time step has to shrink about
// fourfold (TimeStepRule) for nothing the packing would show. The bed comes to rest with the scenario's own
// contacts afterwards.
constexpr double kFillRestitution = 0.8;

PairTable compactionTable(const PairTable& real) {
  std::vector<Material> particles;
  for (int a = 0; a < real.wallIndex(); ++a) particles.push_back(real.material(a));
  return PairTable(std::move(particles), real.material(real.wallIndex()),
                   std::make_shared<ConstantRestitution>(kFillRestitution));
}

int totalCount(const Scenario& s) {
  int n = 0;
  for (const auto& g : s.particles) n += g.count;
  return n;
}

PreparedBed fromFile(const Scenario& s, const ModelSetup& m) {
  std::map<double, int> byDensity;
  for (const auto& [name, id] : m.materialIndex) {
    const double rho = s.materials.at(name).density;
    if (byDensity.count(rho))
      throw InputError(s.sourceFile, 0, "initial_state.file",
                       "particle materials share the density " + std::to_string(rho) +
                           " kg/m^3, so a state file cannot tell them apart");
    byDensity[rho] = id;
  }
  PreparedBed bed;
  std::vector<int> lines;
  bed.state = readStateFile(s.initialState.file, byDensity, &lines);
  const int expected = totalCount(s);
  if (static_cast<int>(bed.state.size()) != expected)
    throw InputError(s.initialState.file, 0, "initial_state.file",
                     "holds " + std::to_string(bed.state.size()) +
                         " particles, the scenario's particles list " + std::to_string(expected));
  for (std::size_t i = 0; i < bed.state.size(); ++i) {
    if (m.walls.maxOverlap(bed.state.x[i], bed.state.radius[i]) > 0.1 * bed.state.radius[i])
      throw InputError(s.initialState.file, lines[i], "x,y,z",
                       "particle " + std::to_string(i) +
                           " lies outside the container (positions are in the container frame; a box's "
                           "origin is its centre)");
  }
  checkStateOverlaps(s.initialState.file, bed.state, lines, m.settings.maxOverlapRatio);
  bed.description.push_back("initial state: " + std::to_string(bed.state.size()) + " particles read from " +
                            s.initialState.file);
  return bed;
}

// Which particle group each of the n spheres belongs to: groups in order, then a seeded shuffle so mixed
// beds are mixed.
std::vector<int> groupOrder(const Scenario& s, SplitMix& rng) {
  std::vector<int> group;
  for (std::size_t g = 0; g < s.particles.size(); ++g)
    for (int k = 0; k < s.particles[g].count; ++k) group.push_back(static_cast<int>(g));
  if (s.particles.size() > 1)
    for (std::size_t i = group.size() - 1; i > 0; --i) std::swap(group[i], group[rng.below(i + 1)]);
  return group;
}

// Spheres of the given groups on the sites, with a small seeded velocity that breaks the symmetry of a grid
// while the bed settles.
BedState placeOnSites(const Scenario& s, const ModelSetup& m, const std::vector<Vec3>& sites,
                      const std::vector<int>& group, SplitMix& rng) {
  BedState placed;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const auto& g = s.particles[static_cast<std::size_t>(group[i])];
    const Vec3 jitter(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    placed.add(g.radius, s.materials.at(g.material).density, m.materialIndex.at(g.material), sites[i],
               2e-3 * jitter);
  }
  return placed;
}

void append(BedState& to, const BedState& from) {
  for (std::size_t i = 0; i < from.size(); ++i)
    to.add(from.radius[i], from.density[i], from.material[i], from.x[i], from.v[i], from.w[i]);
}

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g s", t);
  return buf;
}

// Height of the topmost sphere surface above the region's floor.
double bedTop(const BedState& bed, const FillRegion& region) {
  double top = 0.0;
  for (std::size_t i = 0; i < bed.size(); ++i)
    top = std::max(top, -region.downSign * (bed.x[i][region.axis] - region.floor) + bed.radius[i]);
  return top;
}

// Loose sites for the compaction fill: a grid of pitch 2.1 r_max with a seeded jitter that keeps
// neighbours apart. With a lid: layers of the region's cross-section stacked from the floor as high as
// needed (the lid is raised above them); without one: the lowest grid points of the cavity itself.
std::vector<Vec3> looseSites(const FillRegion& region, double r, int count, unsigned long seed,
                             double& stackHeight) {
  const int a = region.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  const Aabb bounds = region.walls.bounds();
  const double pitch = 2.1 * r;
  const double jitter = 0.5 * (pitch - 2.0 * r);
  const int nb = static_cast<int>(std::floor(bounds.size()[b] / pitch));
  const int nc = static_cast<int>(std::floor(bounds.size()[c] / pitch));
  if (nb < 1 || nc < 1)
    throw InputError("the container is narrower than one particle of radius " + std::to_string(r));
  // Centre the grid in the cross-section so the free space is shared by both sides.
  const double b0 = bounds.centre()[b] - 0.5 * nb * pitch + 0.5 * pitch;
  const double c0 = bounds.centre()[c] - 0.5 * nc * pitch + 0.5 * pitch;
  const bool lid = static_cast<bool>(region.withLid);
  const int maxLayers = lid ? count : static_cast<int>(std::floor(region.height() / pitch));
  // With a lid only the cross-section matters (the region is prismatic along its axis): test the sites in
  // the region raised well above one pitch, at mid-height.
  const double probeHeight = std::max(region.height(), 4.0 * pitch);
  const ContainerWalls probeWalls =
      lid ? region.withLid(region.floor - region.downSign * probeHeight) : region.walls;
  const double probeAt = region.floor - region.downSign * 0.5 * probeHeight;
  SplitMix rng(seed ^ 0xf111ULL);
  std::vector<Vec3> sites;
  for (int k = 0; k < maxLayers && static_cast<int>(sites.size()) < count; ++k) {
    const double u = 0.5 * pitch + k * pitch; // height above the floor
    for (int i = 0; i < nb && static_cast<int>(sites.size()) < count; ++i) {
      for (int j = 0; j < nc && static_cast<int>(sites.size()) < count; ++j) {
        Vec3 p;
        p[a] = region.floor - region.downSign * u;
        p[b] = b0 + i * pitch;
        p[c] = c0 + j * pitch;
        Vec3 probe = p;
        if (lid) probe[a] = probeAt;
        if (!probeWalls.fits(probe, lid ? r : 0.5 * pitch)) continue;
        p[b] += jitter * (2.0 * rng.uniform() - 1.0);
        p[c] += jitter * (2.0 * rng.uniform() - 1.0);
        p[a] += jitter * (2.0 * rng.uniform() - 1.0);
        sites.push_back(p);
        stackHeight = u + 0.5 * pitch;
      }
    }
  }
  return sites;
}

// Random dense fill of one region: loose sites fall frictionless under the fill gravity (along the region's
// axis) to a random packing, are tapped, and, where the region has a lid, pressed in by it. Returns nothing
// if the bed ends above the lid (the caller then uses ordered layers).
std::optional<BedState> compactedRandomBed(const Scenario& s, const ModelSetup& m, const FillRegion& region,
                                           const std::vector<int>& group, const PairTable& table,
                                           DemSettings settle, double quietDt,
                                           std::vector<std::string>& notes) {
  const int n = static_cast<int>(group.size());
  double stack = 0.0;
  const std::vector<Vec3> sites = looseSites(region, m.maxRadius, n, s.simulation.seed, stack);
  if (static_cast<int>(sites.size()) < n) {
    notes.emplace_back("fill: a loose grid in the cavity holds " + std::to_string(sites.size()) + " of " +
                       std::to_string(n) +
                       " spheres and there is no lid to pour above: ordered layers instead");
    return std::nullopt;
  }
  SplitMix rng(s.simulation.seed ^ 0x5eedULL);
  BedState loose = placeOnSites(s, m, sites, group, rng);
  settle.friction = FrictionModel::None; // frictionless spheres reach a random close packing
  const double g = settle.gravity.norm() > 0.0 ? settle.gravity.norm() : kStandardGravity;
  settle.gravity = g * region.downSign * Vec3::Unit(region.axis);
  const bool lid = static_cast<bool>(region.withLid);
  const double height = region.height();
  const ContainerWalls raised =
      lid ? region.withLid(region.floor - region.downSign * std::max(height, stack)) : region.walls;
  SettleResult compact;
  BedState tapped;
  try {
    compact = settleBed(loose, table, raised, settle, 2e-3, 2.0);
  } catch (const NumericalError&) {
    // Frictionless spheres in a single layer on a flat floor never stop sliding: nothing to compact.
    notes.emplace_back(
        "fill: the random packing did not come to rest (a single layer slides freely): ordered "
        "layers instead");
    return std::nullopt;
  }
  // After the pour every impact is slow (tapping, pressing): the step of a fall through one diameter will
  // do, two to three times longer than the pour's.
  settle.dt = std::max(settle.dt, quietDt);
  // After the tap and while the lid presses, the bed only rearranges quasi-statically: a strong drag (time
  // constant 5 ms, ten times the pour's) keeps it from ringing, and the packing it reaches is the same kind
  // (frictionless spheres sliding into the holes beneath them). Its terminal speed under gravity, 5 cm/s, is
  // still ten times the lid's.
  DemSettings rest = settle;
  rest.settlingDrag = kRestDrag;
  // Tap it: vertical shaking at Gamma = 1.5 and 50 Hz for 0.3 s lets the loose random packing find a denser
  // one (as a real damper is filled: shaken before the lid goes on), then let it calm down.
  const Vec3 up = -region.downSign * Vec3::Unit(region.axis);
  const double omega = angularFrequency(50.0);
  const double pourTime = compact.simulatedTime;
  tapped =
      shakeBed(compact.state, table, raised, settle, SineMotion(up, strokeFromGamma(1.5, omega), omega), 0.3);
  BedState bed = shakeBed(tapped, table, raised, rest, SineMotion(), kCalmTime);
  double top = bedTop(bed, region);
  // Press it: a bed standing up to one radius above the rim is pushed down by the lid, lowered by 1 % of the
  // radius every 5 ms (5 mm/s; each step's overlap stays far below the stability bound), the frictionless
  // spheres rearranging under it. The floor stays fixed throughout. Waiting for rest after every step
  // instead costs twenty times as long (about 0.1 s per step for 550 spheres) for the same packing.
  int pressSteps = 0;
  const double rMax = m.maxRadius;
  const bool press = lid && top > height && top < height + rMax;
  double level = std::max(top, height);
  try {
    if (press) {
      for (double h = top - 0.01 * rMax;; h -= 0.01 * rMax) {
        level = std::max(h, height);
        bed = shakeBed(bed, table, region.withLid(region.floor - region.downSign * level), rest, SineMotion(),
                       kPressStepTime);
        ++pressSteps;
        if (level <= height) break;
      }
    }
    compact = settleBed(bed, table, press ? region.withLid(region.floor - region.downSign * height) : raised,
                        rest, 2e-3, 2.0, kRestCheck);
  } catch (const NumericalError&) {
    // A bed that the lid overloads, or that keeps moving under it, is jammed: too full for a random packing.
    notes.emplace_back(press ? "fill: the lid could not press the random packing below " +
                                   std::to_string(1e3 * level) + " mm: ordered layers instead"
                             : std::string("fill: the tapped random packing did not come to rest: ordered "
                                           "layers instead"));
    return std::nullopt;
  }
  const double pressTime = pressSteps * kPressStepTime;
  const double restTime = kCalmTime + compact.simulatedTime;
  bed = compact.state;
  for (auto& v : bed.v) v.setZero();
  for (auto& w : bed.w) w.setZero();
  top = bedTop(bed, region);
  char buf[320];
  // A pressed bed touches the lid: its top stands above it by a contact overlap (far below 0.1 % of r).
  if (top > height + 1e-3 * rMax) {
    std::snprintf(
        buf, sizeof buf,
        "fill: random compaction stood %.4g mm high, above the lid at %.4g mm: ordered layers instead",
        1e3 * top, 1e3 * height);
    notes.emplace_back(buf);
    return std::nullopt;
  }
  std::snprintf(
      buf, sizeof buf,
      "fill: random, %d spheres from a loose grid compacted frictionless (e = 0.8) along %c%c (fall %.2g s, "
      "0.3 s "
      "of tapping at Gamma 1.5, rest %.2g s%s) to %.4g mm high (%s %.4g mm)",
      n, region.downSign < 0 ? '-' : '+', "xyz"[region.axis], pourTime, restTime,
      lid ? (", " + std::to_string(pressSteps) + " steps of the lid pressing " + seconds(pressTime)).c_str()
          : "",
      1e3 * top, lid ? "lid at" : "cavity", 1e3 * height);
  notes.emplace_back(buf);
  return bed;
}

// Ordered layers of one region (the lattice kept where a sphere fits the cavity).
BedState orderedBed(const Scenario& s, const ModelSetup& m, const FillRegion& region,
                    const std::vector<int>& group, std::vector<std::string>& notes) {
  const Aabb b = region.walls.bounds();
  const ContainerWalls& walls = region.walls;
  const double r = m.maxRadius;
  SiteFilter keep;
  if (walls.kind() != ContainerWalls::Kind::Box)
    keep = [&walls, r](const Vec3& p) { return walls.fits(p, r); };
  LatticeFillResult fill;
  try {
    fill = latticeFill(b.lower, b.upper, r, static_cast<int>(group.size()),
                       region.downSign * Vec3::Unit(region.axis), s.simulation.seed, keep);
  } catch (const InputError& e) {
    throw InputError(s.sourceFile, 0, "particles", e.what()); // name the scenario and the key to change
  }
  notes.push_back("fill: " + fill.description);
  SplitMix rng(s.simulation.seed ^ 0x5eedULL);
  return placeOnSites(s, m, fill.sites, group, rng);
}

} // namespace

PreparedBed prepareBed(const Scenario& s, const ModelSetup& m) {
  if (!s.initialState.file.empty()) return fromFile(s, m);

  const int n = totalCount(s);
  const Vec3 gravity = m.settings.gravity; // container frame
  // Filled along the given direction (as a damper filled lying on a side and then mounted), else along
  // gravity; the bed settles under the real gravity afterwards either way.
  const Vec3 down = s.initialState.fillDirection ? *s.initialState.fillDirection : downDirection(gravity);
  PreparedBed bed;
  try {
    bed.capacity = capacity(*m.container, m.maxRadius, down);
  } catch (const InputError& e) {
    throw InputError(s.sourceFile, 0, "container", e.what()); // a lattice too large: name the scenario
  }
  if (n > bed.capacity) {
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "%d spheres of radius %.4g m do not fit in the container: its ordered-layer fill holds at most "
        "%d; use fewer or smaller particles or a larger container",
        n, m.maxRadius, bed.capacity);
    throw InputError(s.sourceFile, 0, "particles", buf);
  }

  // The settling step resolves impacts at the speed of a fall through one diameter (ordered layers start
  // touching) or, for the random fill, through the raised region.
  // dampingFactor: that of the contacts used, dbar/e (negative: the scenario's largest up to the impact
  // speed).
  auto settleSettings = [&](double fallHeight, double dampingFactor) {
    DemSettings d = m.settings;
    // simulation.container_path is the excitation run's, not the fill's.
    d.containerPath = ContainerPath::Exact;
    const double g = gravity.norm() > 0.0 ? gravity.norm() : kStandardGravity;
    const double vFall = referenceImpactSpeed(0.0, g, fallHeight);
    const double a = dampingFactor >= 0.0 ? dampingFactor : maxDampingFactor(m, 2.0 * vFall);
    d.dt = autoTimeStep(contactCandidates(s, m), vFall, a, 1e-3, 0.0, m.settings.normalLaw,
                        m.settings.linearReferenceSpeed)
               .dt;
    return d;
  };
  const DemSettings settle = settleSettings(2.0 * m.maxRadius, -1.0);
  const PairTable fillTable = compactionTable(m.table);
  const double fillFactor = ConstantRestitution(kFillRestitution).gonthierFactor(1.0);

  SplitMix groupRng(s.simulation.seed ^ 0x5eedULL);
  const std::vector<int> groups = groupOrder(s, groupRng);
  const std::vector<FillRegion> regions = m.container->fillRegions(down);
  const std::vector<int> shares = m.container->shareParticles(n);
  BedState placed;
  std::size_t next = 0;
  for (std::size_t k = 0; k < regions.size(); ++k) {
    const FillRegion& region = regions[k];
    const std::vector<int> group(groups.begin() + static_cast<long>(next),
                                 groups.begin() + static_cast<long>(next) + shares[k]);
    next += static_cast<std::size_t>(shares[k]);
    if (group.empty()) continue;
    std::optional<BedState> part;
    if (s.initialState.fill == FillMethod::Random)
      part = compactedRandomBed(s, m, region, group, fillTable,
                                settleSettings(4.0 * region.walls.bounds().size().maxCoeff(), fillFactor),
                                settleSettings(2.0 * m.maxRadius, fillFactor).dt, bed.description);
    append(placed, part ? *part : orderedBed(s, m, region, group, bed.description));
  }
  // Up to 3 s: spheres lying on others in a curved trough can take a while to roll off and come to rest.
  const SettleResult settled = settleBed(placed, m.table, m.walls, settle, 2e-3, 3.0);
  bed.state = settled.state;
  char buf[64];
  std::snprintf(buf, sizeof buf, " (dt %.3g s)", settle.dt);
  bed.description.push_back("settle: " + settled.description + (settle.gravity.norm() > 0 ? buf : ""));
  return bed;
}

} // namespace pdamp
