#pragma once
// The laws of a contact put together, normal law N then friction model F, in both forms: a group of up to
// lanes::kLanes contacts (groupForces, used by the particle pairs and the analytic walls alike) and the
// friction of one contact (tangentialForce: the mesh walls, whose contacts come one or two per particle, and
// the sticking spring, which runs one contact at a time in every loop). Both call the same law templates
// (NormalLaws.h, FrictionLaws.h, HistoryFriction.h), so the forms cannot drift apart.
#include "core/Lanes.h"
#include "engine/contact/ContactHistory.h"
#include "engine/contact/FrictionLaws.h"
#include "engine/contact/HistoryFriction.h"
#include "engine/contact/NormalLaws.h"

namespace pdamp {

// Friction of one contact (sliding, sticking or history law), the force on body i; adds the power and tallies
// a capped sliding friction.
// Forced inline: called from every contact loop, GCC otherwise keeps it out of line and passes n, v_rel and
// the result through memory for every contact.
template <FrictionModel F>
[[gnu::always_inline]] inline Vec3
tangentialForce(ContactHistory& h, const Vec3& nrm, const Vec3& vRel, double fn, double overlap,
                double ktCoeff, double tangentialMass, double frictionCap, double historyDamping,
                const FrictionConstants& fc, double& frictionPower, CapTally& caps) {
  const Vec3 vt = law::tangential(vRel, nrm);
  if constexpr (F == FrictionModel::Sliding) {
    return slidingFriction(vt, fn, fc.mu, fc.tau, frictionCap, frictionPower, caps);
  } else if constexpr (F == FrictionModel::History) {
    const double root = std::sqrt(overlap);
    return historyFriction(h.spring, nrm, vt, fn, fc.mu, ktCoeff * root, historyDamping * std::sqrt(root),
                           fc.dt, frictionPower);
  } else {
    const double kt = ktCoeff * std::sqrt(overlap);
    const double ct = 2.0 * h.zetaT * std::sqrt(tangentialMass * kt);
    return stickingFriction(h.spring, nrm, vt, fn, fc.mu, kt, ct, fc.dt, frictionPower);
  }
}

// What the laws of one group read (a contact's constants and history, lane by lane). Only the fields the
// run's laws read are filled: zeroing them all cost a memset per group.
struct GroupLaw {
  lanes::Real k, damping;                  // NormalLawCoefficients
  lanes::Real gonthierDamping, maxDamping; // gonthier
  lanes::Real frictionCap;                 // sliding
  lanes::Real ktCoeff, historyDamping;     // history
  SpringState* springs[lanes::kLanes];     // history
};
// What they give: the force on i, n x F_t, the powers, and which lanes had Gonthier's damping or the sliding
// friction capped, with the power the caps withheld (CapTally.h).
struct GroupForces { // not value-initialised: groupForces sets every field
  lanes::Real fn, normalPower, frictionPower;
  lanes::Mask normalCapped, frictionCapped;
  lanes::Real normalDeficit, frictionDeficit;
  lanes::Vec f, nxf;
};

// Lane l's caps added to `caps`, in the order the loops sum their contacts.
[[gnu::always_inline]] inline void tallyCaps(CapTally& caps, const GroupForces& r, int l) {
  tallyNormalCap(caps, r.normalCapped[l] != 0, r.normalDeficit[l]);
  tallyFrictionCap(caps, r.frictionCapped[l] != 0, r.frictionDeficit[l]);
}

// Lanes [count, kLanes) of each per-lane array take lane 0's entry: a group's unused lanes repeat a used
// contact (and are discarded), so that they compute nothing that could trap or slow down.
template <class... Lanes> inline void repeatFirstLane(int count, Lanes&... perLane) {
  for (int l = count; l < lanes::kLanes; ++l) ((perLane[l] = perLane[0]), ...);
}

// The normal law, then the sliding or the history friction, of `count` contacts in lanes (the sticking
// spring runs one contact at a time in the callers, through tangentialForce: its rotation of the spring into
// the tangent plane is written for one contact only). Each history spring is read from and written back to
// springs[l], lanes below `count` only. Unused lanes repeat a used one.
template <NormalLaw N, FrictionModel F>
[[gnu::always_inline]] inline GroupForces
groupForces(const GroupLaw& law, int count, const lanes::Vec& vRel, const lanes::Vec& nrm,
            const lanes::Real& overlap, const lanes::Real& overlapRate, const FrictionConstants& fc) {
  using lanes::Real;
  GroupForces r; // filled here field by field: zeroing it whole (640 bytes at 8 lanes) cost a memset call
  if constexpr (F != FrictionModel::History) { // the sliding law sets them only when mu > 0
    r.frictionPower = Real{};
    r.nxf = {Real{}, Real{}, Real{}};
  }
  r.frictionCapped = lanes::Mask{}; // only the sliding law has a cap
  r.frictionDeficit = Real{};
  const BasicNormalForce<Real> fn =
      normalLaw<N>(law.k, law.damping, overlap, overlapRate, law.gonthierDamping, law.maxDamping);
  r.fn = fn.force;
  r.normalPower = fn.dissipatedPower;
  r.normalCapped = fn.capped;
  r.normalDeficit = fn.capDeficit;
  r.f = r.fn * nrm;
  if constexpr (F == FrictionModel::Sliding) {
    if (fc.mu > 0.0) {
      const TangentialForce<Real> ft =
          slidingLaw(law::tangential(vRel, nrm), r.fn, fc.mu, fc.tau, law.frictionCap);
      r.f = r.f + ft.force;
      r.nxf = lanes::cross(nrm, ft.force); // the torque on a sphere is -r n x F_t (docs/physics.md 3.1)
      r.frictionPower = ft.power;
      r.frictionCapped = ft.capped;
      r.frictionDeficit = ft.capDeficit;
    }
  } else if constexpr (F == FrictionModel::History) {
    const Real root = lanes::sqrt(overlap);
    lanes::Vec xi = lanes::gatherVec([&](int l) -> const Vec3& { return law.springs[l]->xi; });
    const TangentialForce<Real> ft =
        historyLaw(xi, nrm, law::tangential(vRel, nrm), r.fn, fc.mu, Real(law.ktCoeff * root),
                   Real(law.historyDamping * lanes::sqrt(root)), fc.dt);
    for (int l = 0; l < count; ++l) law.springs[l]->xi = Vec3(xi.x[l], xi.y[l], xi.z[l]);
    r.f = r.f + ft.force;
    r.nxf = lanes::cross(nrm, ft.force);
    r.frictionPower = ft.power;
  }
  return r;
}

} // namespace pdamp
