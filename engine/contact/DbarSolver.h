#pragma once
// The Gonthier damping parameter dbar(e) of paper Eq. (12), solved exactly (docs/physics.md 1.3).
//
// For F = k d^n (1 + (dbar/e) d_dot/d_dot_a) a single impact rebounds with restitution e_out where
//   ln((1 + a) / (1 - a e_out)) = a (1 + e_out),   a = dbar/e.
// Demanding e_out = e gives one scalar equation in dbar with exactly one root in (0, 1) besides the useless
// dbar = 0; k, the effective mass, the impact speed and even the exponent n drop out.
namespace pdamp {

// Exact dbar for restitution e in (0, 1): bisection to machine precision (no approximation formula).
double solveDbar(double e);

// The restitution a given dbar really delivers, from the same relation (used to verify solveDbar and to
// judge closed-form approximations).
double restitutionFromDbar(double dbar);

} // namespace pdamp
