#include "engine/system/EnergyState.h"

#include "engine/system/DemSettings.h"
#include "engine/system/PairForces.h"
#include "engine/system/WallForces.h"

namespace pdamp {

EnergyState measureEnergyState(const ParticleSet& p, const PairForces& pairs, const WallForces& walls,
                               bool meshWalls, const DemSettings& settings, const Vec3& origin) {
  EnergyState s;
  s.kinetic = p.kineticEnergy();
  for (std::size_t i = 0; i < p.size(); ++i) s.gravity -= p.mass[i] * settings.gravity.dot(p.x[i]);
  // Springs stay zero without a spring law.
  const bool springs = hasSpring(settings.friction);
  auto spring = [&](const ContactHistory& h, double ktCoeff, double overlap) {
    return springs ? springEnergy(h, ktCoeff, overlap) : 0.0;
  };
  for (const PairForces::Contact& c : pairs.contacts()) {
    const std::size_t i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    const double overlap = p.radius[i] + p.radius[j] - (p.x[i] - p.x[j]).norm();
    const PairForces::Constants& pc = pairs.kind(c.kind);
    s.stored += normalStoredEnergy(settings.normalLaw, pc.law.k, overlap);
    s.spring += spring(c.h, pc.ktCoeff, overlap);
  }
  auto elastic = [&](std::size_t i, double overlap) {
    return normalStoredEnergy(settings.normalLaw, walls.law(i).k, overlap);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 pos = p.x[i] - origin;
    if (meshWalls) {
      // Contacts and histories are both in key order (WallForces::mesh).
      const std::vector<WallForces::MeshHistory>& history = walls.meshHistory(i);
      std::size_t old = 0;
      for (const MeshContact& c : walls.meshContactsAt(pos, p.radius[i])) {
        s.stored += elastic(i, c.overlap);
        while (old < history.size() && history[old].key < c.key) ++old;
        if (old < history.size() && history[old].key == c.key)
          s.spring += spring(history[old].h, walls.ktCoeff(i), c.overlap);
      }
      continue;
    }
    double overlaps[WallForces::kMaxWalls];
    const int count = walls.analyticOverlaps(i, pos, overlaps);
    for (int w = 0; w < count; ++w) {
      s.stored += elastic(i, overlaps[w]);
      s.spring += spring(walls.analyticHistory(i, w), walls.ktCoeff(i), overlaps[w]);
    }
  }
  s.stored += s.spring;
  return s;
}

} // namespace pdamp
