#pragma once
// The plausible ranges of the scenario's physical magnitudes. Each is wide enough for every damper the
// models apply to (docs/physics.md) and narrow enough that a unit or exponent typo is refused at its key
// instead of producing a time step of 1e-150 s or a lattice of 1e12 sites. Bounds are inclusive.
#include "scenarios/loader/YamlReader.h"

namespace pdamp::loader {

// Below 1 um adhesion and lubrication dominate a grain (no law of pdamp's models them); above 1 m a sphere
// is no damper grain.
inline constexpr Range kParticleRadius{1e-6, 1.0, "m"};
// A container's inner lengths, each on its own: wide, because the box or cylinder as a whole is checked
// against its particles once they are read (containerScaleProblem, containers/SizePlausibility.h), which
// is where a size in mm gets its "did you mean mm?".
inline constexpr Range kContainerLength{1e-5, 1e3, "m"};
// Shaking frequencies: the paper's grid is 40-1000 Hz; 1 mHz to 100 kHz covers seismic to ultrasonic.
inline constexpr Range kFrequency{1e-3, 1e5, "Hz"};
// Gamma = X Omega^2 / g0: the paper's grid is 1-40.
inline constexpr Range kGamma{1e-6, 1e6, ""};
inline constexpr Range kAmplitude{1e-12, 10.0, "m"};
// From aerogels (~1 kg/m^3) to beyond osmium (22 600 kg/m^3).
inline constexpr Range kDensity{1.0, 1e5, "kg/m^3"};
// From soft foams (~1 kPa) to beyond diamond (1.2e12 Pa).
inline constexpr Range kYoungsModulus{1e3, 1e13, "Pa"};
// A fixed time step: contact times of steel spheres are ~1e-5 s, of the finest grains ~1e-9 s.
inline constexpr Range kTimeStep{1e-12, 1.0, "s"};

// Points on one excitation grid axis.
inline constexpr int kMaxGridAxisPoints = 10000;

} // namespace pdamp::loader
