#pragma once
// Running energy totals of a DEM run. The balance over any window is
//   W_container = dE_kin + dE_grav + dE_stored + E_normal + E_friction + residual,
// where E_stored is the elastic energy held in contacts (normal Hertz 2/5 F d, tangential springs).
// The friction forces' work against the relative motion, W_friction, is summed step by step; the part of it
// the tangential springs hold is stored energy, so E_friction = W_friction - dE_spring over the window. A
// spring that lets go (or slips back to the Coulomb limit) leaves E_spring, and so counts as dissipated.
namespace pdamp {

struct EnergyTotals {
  double containerWork = 0.0;     // work of all wall forces on the particles [J]
  double normalDissipation = 0.0; // Gonthier damping [J]
  double frictionWork = 0.0;      // of the sliding or sticking friction, -sum F_t . v_t dt [J]
  // Not part of the balance: what the uncapped laws would have dissipated at the same states minus what the
  // capped laws did, where a stability cap acted (engine/contact/CapTally.h) [J].
  double normalCapDeficit = 0.0, frictionCapDeficit = 0.0;
};

struct EnergyState {
  double kinetic = 0.0; // translation + rotation, lab frame
  double gravity = 0.0; // -sum m g.x
  double stored = 0.0;  // elastic energy in contacts
  double spring = 0.0;  // the part of `stored` held by the tangential springs
  double total() const { return kinetic + gravity + stored; }
};

struct EnergyBalance {
  double containerWork, deltaEnergy, normalDissipation, frictionDissipation;
  double dissipated() const { return normalDissipation + frictionDissipation; }
  double residual() const { return containerWork - deltaEnergy - dissipated(); }
};

inline EnergyBalance balanceBetween(const EnergyTotals& t0, const EnergyState& s0, const EnergyTotals& t1,
                                    const EnergyState& s1) {
  return {t1.containerWork - t0.containerWork, s1.total() - s0.total(),
          t1.normalDissipation - t0.normalDissipation,
          (t1.frictionWork - t0.frictionWork) - (s1.spring - s0.spring)};
}

} // namespace pdamp
