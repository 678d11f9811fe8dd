#pragma once
// Whether a container's size is plausible for its particles, checked before anything is allocated for it.
//
// A box written in mm where metres are expected (size: [40, 40, 40] for 5 mm spheres) is a valid scenario
// on its face, but its fill lattice has 6e10 sites: the run grows to gigabytes before any other check
// fails. Meshes get a units check at import (geometry/MeshImport); the primitives get the same here, with
// the particles as the yardstick, and every fill lattice is bounded by the memory it would take.
#include "core/Vec3.h"
#include "geometry/Aabb.h"

#include <string>

namespace pdamp {

// A container is at most this many sphere diameters across: a 4 cm box holds 4 of 5 mm spheres, a
// fine-powder damper a few hundred; beyond it the lattice and the pair list outgrow any machine.
inline constexpr double kMaxDiametersAcross = 1000.0;
// A fill lattice (geometry/LatticeFill, used for N_max and the ordered fill) of more sites than this is
// refused: 5e7 sites are ~2.4 GB of site lists and a bed no DEM run here could step.
inline constexpr double kMaxLatticeSites = 5e7;
// Bytes a lattice site costs while the fill runs (its position in the layer and in the pool it is drawn
// from).
inline constexpr double kBytesPerLatticeSite = 48.0;

// Why a box or cylinder with inner extent `extent` [m] is implausible for spheres up to `maxRadius` [m], with
// the mm reading suggested where it would be plausible; "" when it is plausible. `shape` is "box" or
// "cylinder" (for the message).
std::string containerScaleProblem(const std::string& shape, const Vec3& extent, double maxRadius);

// The number of sites a lattice of spheres of `radius` in `bounds` has, about (square layers, an upper
// bound of the hollow-stacked count).
double latticeSiteEstimate(const Aabb& bounds, double radius);
// Throws InputError naming the estimate when the lattice in `bounds` would have more than kMaxLatticeSites
// sites or need more than half of this machine's memory.
void checkLatticeSize(const Aabb& bounds, double radius);

} // namespace pdamp
