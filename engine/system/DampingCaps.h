#pragma once
// The damping caps keep one contact's damping (the Gonthier dashpot, and friction in its linear range, where
// c = tau mu F_N) inside Gear's stable range; a sphere held by z contacts sees their sum (in a packed bed z
// is 6-12), so each contact's caps shrink by kCapNeighbours / z once z exceeds kCapNeighbours. Without it a
// resting 550-sphere bed shaken at 40 Hz, Gamma 1 gained 9 % of its dissipation at dt = t_c/20 and the run
// was stopped. z counts the candidate pairs of the list (touching or within the skin) and the walls touched
// at the rebuild: an upper bound of the contacts until the next rebuild, fixed between rebuilds and computed
// serially, so the caps are the same whatever the thread count. The caps tend to the laws themselves as
// dt -> 0, but at the auto time step they bind often (baseline point: damping in 28.6 %, friction in 60.8 %
// of all evaluations); every point reports where and by how much (engine/contact/CapTally.h).

namespace pdamp {

// Contacts per sphere up to which the per-contact damping caps hold as they are. A sphere with z capped
// contacts sees z dampers on its translation and, for friction, on its rotation (r^2 / I = 2.5 / m), and its
// neighbours' share through the contacts: the largest mass-normalised damping rate of the bed is about
// 2 z times one contact's share. With the caps at 0.1 per contact (kDampingStability, kFrictionStability,
// on m* = m/2 and m_t = m/7) that is 0.07 z per step for friction, and Gear's corrector is stable below
// 0.16 (docs/physics.md 4.5): z up to 2.
inline constexpr double kCapNeighbours = 2.0;

// The share of its caps a contact of a sphere with z contacts keeps.
inline double capShare(int z) {
  return z > kCapNeighbours ? kCapNeighbours / z : 1.0;
}

} // namespace pdamp
