#include "engine/system/WallForces.h"

#include "core/Lanes.h"
#include "engine/collision/MeshWallQuery.h"
#include "engine/contact/ContactForces.h"
#include "engine/contact/LawCombinations.h"
#include "engine/system/DampingCaps.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <type_traits>

namespace pdamp {

namespace {

// The analytic wall kinds, as analyticKind sees them: all overlaps of one particle, and wall normals.
// A box without compartments also gives the overlaps of kLanes particles at once (`blockOverlaps`), with
// BoxWalls' formula in lanes, and which walls each of them touches: the scalar tests and the bit assembly
// of one particle at a time cost more than a tenth of the step of a 58-sphere bed.
struct BoxEval {
  static constexpr int kWallCount = BoxWalls::kWallCount;
  const BoxWalls* boxes;
  const int* compartment;
  bool single = false; // one box: blockOverlaps applies
  void eval(std::size_t i, const Vec3& p, double r, double (&out)[kWallCount]) const {
    boxes[compartment[i]].overlaps(p, r, out);
  }
  static Vec3 normal(int w) { return BoxWalls::inwardNormal(w); }
  // Particles x[0 .. kLanes) of radii r[..], container at c0: their overlaps with wall w in out[w], and in
  // lane l of the result, bit w set where particle l touches wall w (overlap > 0 or NaN).
  lanes::Bits blockOverlaps(const Vec3* x, const double* r, const Vec3& c0,
                            lanes::Real (&out)[kWallCount]) const {
    using lanes::Real;
    const Real radius = lanes::gather([&](int l) { return r[l]; });
    lanes::Bits touching{};
    for (int a = 0; a < 3; ++a) {
      const Real p = lanes::gather([&](int l) { return x[l][a]; }) - c0[a]; // x[i] - c0
      boxes[0].axisOverlaps(a, p, radius, out[2 * a], out[2 * a + 1]);
      touching |= lanes::Bits(~(out[2 * a] <= 0.0)) & (std::uint64_t{1} << (2 * a));
      touching |= lanes::Bits(~(out[2 * a + 1] <= 0.0)) & (std::uint64_t{1} << (2 * a + 1));
    }
    return touching;
  }
};
struct CylinderEval {
  static constexpr int kWallCount = CylinderWalls::kWallCount;
  CylinderWalls c;
  Vec3 curvedNormal; // of the particle last evaluated
  void eval(std::size_t, const Vec3& p, double r, double (&out)[kWallCount]) {
    c.overlaps(p, r, out, curvedNormal);
  }
  Vec3 normal(int w) const { return w == 0 ? curvedNormal : c.capNormal(w); }
};

} // namespace

WallForces::WallForces(ParticleSet& particles, const PairTable& table, const ContainerWalls& walls,
                       const DemSettings& settings, const StepGuards& guards, bool uniformSpheres,
                       const Vec3& startOrigin)
    : particles_(particles), table_(table), walls_(walls), settings_(settings),
      guards_(guards), friction_{settings.mu, settings.tau, settings.dt}, uniformSpheres_(uniformSpheres) {
  const std::size_t n = particles_.size();
  if (walls_.isMesh()) {
    double rMax = 0.0;
    for (double r : particles_.radius) rMax = std::max(rMax, r);
    meshQuery_ = std::make_unique<MeshWallQuery>(walls_.triangles(), particles_.radius, settings_.skin);
    meshHistory_.resize(n);
    escapeBounds_ = walls_.bounds();
    escapeBounds_.lower -= Vec3::Constant(rMax);
    escapeBounds_.upper += Vec3::Constant(rMax);
  } else {
    wallContacts_.assign(n * kMaxWalls, ContactHistory{});
    wallMask_.assign(n, 0);
  }
  compartment_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) compartment_[i] = walls_.compartmentOf(particles_.x[i] - startOrigin);
  law_.resize(n);
  kt_.resize(n);
  mt_.resize(n);
  maxDamping_.resize(n);
  frictionCap_.resize(n);
  const int wall = table_.wallIndex();
  for (std::size_t i = 0; i < n; ++i) {
    const PairProperties& pp = table_.get(particles_.material[i], wall);
    const double sr = std::sqrt(particles_.radius[i]); // R* = r_i against a flat wall
    law_[i] = normalLawCoefficients(settings_.normalLaw, pp.eStar, pp.gStar, particles_.radius[i],
                                    particles_.mass[i], pp.restitution->restitution(1.0),
                                    settings_.linearReferenceSpeed);
    kt_[i] = 8.0 * pp.gStar * sr;
    mt_[i] = 2.0 / 7.0 * particles_.mass[i]; // the damping caps: scaleCaps, at the first list rebuild
  }
}

WallForces::~WallForces() = default;

void WallForces::countContacts(std::vector<int>& z) const {
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (walls_.isMesh())
      z[i] += static_cast<int>(meshHistory_[i].size());
    else
      z[i] += std::popcount(static_cast<unsigned>(wallMask_[i]));
  }
}

void WallForces::scaleCaps(const std::vector<int>& z, double dt) {
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double s = capShare(z[i]);
    maxDamping_[i] = kDampingStability / dt * particles_.mass[i] * s;
    frictionCap_[i] = kFrictionStability / dt * mt_[i] * s;
  }
}

double WallForces::boxOverlap(int i, int w, const Vec3& origin) const {
  const std::size_t k = static_cast<std::size_t>(i);
  const Vec3 p = particles_.x[k] - origin;
  return walls_.boxes()[static_cast<std::size_t>(compartment_[k])].overlap(w, p, particles_.radius[k]);
}

long WallForces::meshQueries() const {
  return meshQuery_ ? static_cast<long>(meshQuery_->queries()) : 0L;
}

int WallForces::analyticOverlaps(std::size_t i, const Vec3& pos, double (&out)[kMaxWalls]) const {
  const double r = particles_.radius[i];
  if (walls_.kind() == ContainerWalls::Kind::Box) {
    BoxEval{walls_.boxes().data(), compartment_.data()}.eval(i, pos, r, out);
    return BoxWalls::kWallCount;
  }
  double o[CylinderWalls::kWallCount];
  CylinderEval{walls_.cylinderWalls(), Vec3::Zero()}.eval(i, pos, r, o);
  std::copy(o, o + CylinderWalls::kWallCount, out);
  return CylinderWalls::kWallCount;
}

std::vector<MeshContact> WallForces::meshContactsAt(const Vec3& pos, double r) const {
  std::vector<int> near;
  meshQuery_->query(pos, r, near);
  return sphereMeshContacts(walls_.triangles(), walls_.topology(), pos, r, near);
}

struct WallForces::Group {
  int count = 0;
  std::size_t i[lanes::kLanes];
  int wall[lanes::kLanes];
  ContactHistory* c[lanes::kLanes];
  Vec3 n[lanes::kLanes]; // inward wall normal
  double overlap[lanes::kLanes];
};

template <NormalLaw N, FrictionModel F>
void WallForces::analytic(double t, std::size_t begin, std::size_t end, const WallPose& pose,
                          ContactSums& sums) {
  if (walls_.kind() == ContainerWalls::Kind::Box)
    analyticKind<N, F>(BoxEval{walls_.boxes().data(), compartment_.data(), walls_.boxes().size() == 1}, t,
                       begin, end, pose, sums);
  else
    analyticKind<N, F>(CylinderEval{walls_.cylinderWalls(), Vec3::Zero()}, t, begin, end, pose, sums);
}

// All overlaps of a particle without branches, then only the walls touched now or last step, in increasing
// wall order. Most particles of a bed touch one wall, none more than three, so a short bit loop replaces a
// data-dependent branch per wall. The touching contacts are collected in that order and evaluated kLanes
// at a time (group).
template <NormalLaw N, FrictionModel F, class Walls>
void WallForces::analyticKind(Walls walls, double t, std::size_t begin, std::size_t end, const WallPose& pose,
                              ContactSums& sums) {
  constexpr int kWalls = Walls::kWallCount;
  static_assert(kWalls <= kMaxWalls);
  const Vec3 c0 = pose.origin;
  const Vec3* __restrict x = particles_.x.data();
  const double* __restrict radius = particles_.radius.data();
  unsigned char* __restrict wallMask = wallMask_.data();
  Group g;
  // The contacts of particle i: the walls it touches now (bits of `touching`, overlaps overlap(w)) or
  // touched last step.
  auto contacts = [&](std::size_t i, unsigned touching, auto overlap) {
    unsigned todo = touching | wallMask[i];
    if (todo == 0) return;
    wallMask[i] = static_cast<unsigned char>(touching);
    do {
      const int wi = std::countr_zero(todo);
      todo &= todo - 1;
      ContactHistory& c = wallContacts_[i * kMaxWalls + static_cast<std::size_t>(wi)];
      if (((touching >> wi) & 1u) == 0) { // touched last step, released now
        release<F>(c);
        continue;
      }
      g.i[g.count] = i;
      g.wall[g.count] = wi;
      g.c[g.count] = &c;
      g.n[g.count] = walls.normal(wi);
      g.overlap[g.count] = overlap(wi);
      if (++g.count == lanes::kLanes) {
        group<N, F>(g, t, pose, sums);
        g.count = 0;
      }
    } while (todo != 0);
  };
  std::size_t i = begin;
  if constexpr (std::is_same_v<Walls, BoxEval>) {
    if (walls.single) {
      constexpr std::size_t kBlock = lanes::kLanes;
      for (; i + kBlock <= end; i += kBlock) {
        lanes::Real overlaps[kWalls];
        const lanes::Bits touching = walls.blockOverlaps(x + i, radius + i, c0, overlaps);
        for (std::size_t l = 0; l < kBlock; ++l)
          contacts(i + l, static_cast<unsigned>(touching[l]),
                   [&](int w) { return overlaps[w][static_cast<int>(l)]; });
      }
    }
  }
  for (; i < end; ++i) {
    double overlaps[kWalls];
    walls.eval(i, x[i] - c0, radius[i], overlaps);
    unsigned touching = 0;
    for (int wi = 0; wi < kWalls; ++wi)
      touching |= static_cast<unsigned>(!(overlaps[wi] <= 0.0)) << wi; // NaN counts as touching
    contacts(i, touching, [&](int w) { return overlaps[w]; });
  }
  if (g.count > 0) group<N, F>(g, t, pose, sums);
}

// The analytic-wall contacts of one group, as contact() does them one at a time: the velocities in lanes,
// the overlap guard, the approach speeds lane by lane, the laws (groupForces), the spring laws and the sums
// in the group's order (the contacts' order). Unused lanes repeat lane 0 and are discarded.
template <NormalLaw N, FrictionModel F>
void WallForces::group(Group& g, double t, const WallPose& pose, ContactSums& sums) {
  using lanes::kLanes;
  using lanes::Real;
  ParticleSet& p = particles_;
  const int count = g.count;
  repeatFirstLane(count, g.i, g.wall, g.c, g.n, g.overlap);
  // The contacts' geometry and velocities, built in registers (lanes::gather).
  const lanes::Vec nrm = lanes::gatherVec([&](int l) -> const Vec3& { return g.n[l]; });
  const Real overlap = lanes::gather([&](int l) { return g.overlap[l]; });
  // A sphere's constant in lanes: one value for a bed of one kind of sphere, else per lane.
  auto perSphere = [&](auto get) {
    return uniformSpheres_ ? lanes::splat(get(g.i[0])) : lanes::gather([&](int l) { return get(g.i[l]); });
  };
  const Real radius = perSphere([&](std::size_t i) { return p.radius[i]; });
  const Vec3& vw = pose.velocity;
  const lanes::Vec vWall = {lanes::splat(vw.x()), lanes::splat(vw.y()), lanes::splat(vw.z())};
  lanes::Vec vRel = lanes::gatherVec([&](int l) -> const Vec3& { return p.v[g.i[l]]; }) - vWall;
  const Real arm = leverArm<N>(radius, overlap);
  if constexpr (F != FrictionModel::None) {
    vRel =
        vRel - arm * lanes::cross(lanes::gatherVec([&](int l) -> const Vec3& { return p.w[g.i[l]]; }), nrm);
  }
  const Real overlapRate = -lanes::dot(vRel, nrm);

  for (int l = 0; l < count; ++l) {
    const std::size_t i = g.i[l];
    ContactHistory& c = *g.c[l];
    if (guards_.overlapTooLarge(overlap[l], radius[l]))
      guards_.overlapFailure(overlap[l], radius[l], static_cast<int>(i), -1 - g.wall[l], t);
    if (takesApproach<N>(c, overlapRate[l]))
      updateApproach<F>(c, overlapRate[l], table_.get(p.material[i], table_.wallIndex()));
  }
  // The laws' inputs, built in registers (lanes::gather).
  GroupLaw law; // not value-initialised: each law fills the fields it reads (zeroing them all cost a memset)
  law.k = perSphere([&](std::size_t i) { return law_[i].k; });
  law.damping = perSphere([&](std::size_t i) { return law_[i].damping; });
  if constexpr (N == NormalLaw::Gonthier) {
    law.gonthierDamping = lanes::gather([&](int l) { return g.c[l]->damping; });
    law.maxDamping = lanes::gather([&](int l) { return maxDamping_[g.i[l]]; });
  }
  if constexpr (F == FrictionModel::Sliding)
    law.frictionCap = lanes::gather([&](int l) { return frictionCap_[g.i[l]]; });
  if constexpr (F == FrictionModel::History) {
    law.ktCoeff = perSphere([&](std::size_t i) { return kt_[i]; });
    law.historyDamping = perSphere([&](std::size_t i) { return law_[i].tangentialDamping; });
    for (int l = 0; l < kLanes; ++l) law.springs[l] = &g.c[l]->spring;
  }
  const GroupForces lf = groupForces<N, F>(law, count, vRel, nrm, overlap, overlapRate, friction_);

  for (int l = 0; l < count; ++l) {
    const std::size_t i = g.i[l];
    ++sums.evaluations;
    tallyCaps(sums.caps, lf, l);
    sums.normalPower += lf.normalPower[l];
    Vec3 fi(lf.f.x[l], lf.f.y[l], lf.f.z[l]);
    if constexpr (F == FrictionModel::Sliding || F == FrictionModel::History) {
      sums.frictionPower += lf.frictionPower[l];
      p.torque[i] -= arm[l] * Vec3(lf.nxf.x[l], lf.nxf.y[l], lf.nxf.z[l]);
    } else if constexpr (F == FrictionModel::Sticking) { // the spring law, one contact at a time
      const Vec3 ft = tangentialForce<F>(*g.c[l], g.n[l], Vec3(vRel.x[l], vRel.y[l], vRel.z[l]), lf.fn[l],
                                         overlap[l], kt_[i], mt_[i], frictionCap_[i],
                                         law_[i].tangentialDamping, friction_, sums.frictionPower, sums.caps);
      fi += ft;
      p.torque[i] -= radius[l] * g.n[l].cross(ft);
    }
    p.force[i] += fi;
    sums.bed += fi;
  }
}

template <NormalLaw N, FrictionModel F>
inline void WallForces::contact(std::size_t i, ContactHistory& c, const Vec3& nrm, double overlap,
                                const Vec3& vWall, double t, int wall, ContactSums& sums) {
  ParticleSet& p = particles_;
  const double r = p.radius[i];
  ++sums.evaluations;
  if (guards_.overlapTooLarge(overlap, r))
    guards_.overlapFailure(overlap, r, static_cast<int>(i), -1 - wall, t);
  const double arm = leverArm<N>(r, overlap);
  Vec3 vRel = p.v[i] - vWall;
  if constexpr (F != FrictionModel::None) vRel -= arm * p.w[i].cross(nrm);
  const double overlapRate = -vRel.dot(nrm);
  if (takesApproach<N>(c, overlapRate))
    updateApproach<F>(c, overlapRate, table_.get(p.material[i], table_.wallIndex()));
  const NormalForce fn = normalForce<N>(law_[i], overlap, overlapRate, c.damping, maxDamping_[i], sums.caps);
  sums.normalPower += fn.dissipatedPower;
  Vec3 fi = fn.force * nrm;
  if constexpr (F != FrictionModel::None) {
    const Vec3 ft = tangentialForce<F>(c, nrm, vRel, fn.force, overlap, kt_[i], mt_[i], frictionCap_[i],
                                       law_[i].tangentialDamping, friction_, sums.frictionPower, sums.caps);
    fi += ft;
    p.torque[i] -= arm * nrm.cross(ft);
  }
  p.force[i] += fi;
  sums.bed += fi;
}

// Each particle's candidate triangles (refreshed after it moved half the skin relative to the container),
// its contacts one per wall feature, and their histories matched by feature key.
template <NormalLaw N, FrictionModel F>
void WallForces::mesh(double t, long step, const WallPose& pose, ContactSums& sums) {
  const Vec3 c0 = pose.origin;
  const Vec3 vWall = pose.velocity;
  const TriangleMesh& mesh = walls_.triangles();
  const MeshTopology& topology = walls_.topology();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Vec3 pos = particles_.x[i] - c0;
    if (!escapeBounds_.contains(pos)) guards_.escapeFailure(static_cast<int>(i), pos, t, step);
    const int id = static_cast<int>(i);
    meshQuery_->refresh(id, pos);
    const std::span<const int> candidates = meshQuery_->candidates(id);
    std::vector<MeshHistory>& history = meshHistory_[i];
    if (candidates.empty() && history.empty()) continue;
    sphereMeshContacts(mesh, topology, pos, particles_.radius[i], candidates, meshContacts_);
    meshNext_.clear();
    std::size_t old = 0;
    for (const MeshContact& mc : meshContacts_) {
      while (old < history.size() && history[old].key < mc.key) release<F>(history[old++].h);
      ContactHistory h;
      if (old < history.size() && history[old].key == mc.key) h = history[old++].h;
      contact<N, F>(i, h, mc.normal, mc.overlap, vWall, t, mc.triangle, sums);
      meshNext_.push_back({mc.key, h});
    }
    while (old < history.size()) release<F>(history[old++].h);
    history.assign(meshNext_.begin(), meshNext_.end());
  }
}

#define PDAMP_WALL_FORCES(N, F)                                                                              \
  template void WallForces::analytic<NormalLaw::N, FrictionModel::F>(double, std::size_t, std::size_t,       \
                                                                     const WallPose&, ContactSums&);         \
  template void WallForces::mesh<NormalLaw::N, FrictionModel::F>(double, long, const WallPose&, ContactSums&);
PDAMP_LAW_COMBINATIONS(PDAMP_WALL_FORCES)
#undef PDAMP_WALL_FORCES

} // namespace pdamp
