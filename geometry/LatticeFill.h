#pragma once
// Initial placement of the bed: ordered layers stacked against gravity inside the closed box.
//
// A random pour of nearly-full beds settles far above the lid (58 spheres of 5 mm poured into the 4 cm cube
// stand about 42 mm high), so pdamp places spheres on the sites of a body-centred stacking of square layers:
// layer A on a square grid of pitch 2r touching the side walls, layer B in the hollows of A (offset by r in
// both directions), one layer every r sqrt(2). In the paper's 4 cm cube this holds 66 spheres of 5 mm
// (the paper quotes 65 as the maximum) and 565 of 2.5 mm (paper 573). Where square layers stacked directly
// (pitch 2r) hold more, as in a box two spheres high, they are used instead. Full layers are filled from the
// bottom; the seed chooses which sites of the top, partial layer are used. Polydisperse beds use the sites of
// the largest radius.
#include "core/Vec3.h"

#include <functional>
#include <string>
#include <vector>

namespace pdamp {

struct LatticeFillResult {
  std::vector<Vec3> sites; // chosen sites, container frame (origin at the box centre), bottom layer first
  int capacity = 0;        // all sites of the lattice inside the box
  int layers = 0;          // layers used
  int heightAxis = 2;      // container axis the layers are stacked along
  std::string description;
};

// Keeps a site (a sphere centre) only if the sphere fits the real cavity; empty: keep all.
using SiteFilter = std::function<bool(const Vec3&)>;

// half: half inner edge lengths; down: gravity direction in the container frame (zero: -z).
// Throws InputError when `count` spheres do not fit.
LatticeFillResult latticeFill(const Vec3& half, double siteRadius, int count, const Vec3& down,
                              unsigned long seed);

// Capacity only (N_max for the relative clearance of paper Eq. 21).
int latticeCapacity(const Vec3& half, double siteRadius, const Vec3& down);

// The same lattice over the box [lo, hi] (a container's bounds), keeping the sites `keep` accepts: the fill
// of any cavity, a cylinder or a mesh.
LatticeFillResult latticeFill(const Vec3& lo, const Vec3& hi, double siteRadius, int count, const Vec3& down,
                              unsigned long seed, const SiteFilter& keep);
int latticeCapacity(const Vec3& lo, const Vec3& hi, double siteRadius, const Vec3& down,
                    const SiteFilter& keep);

} // namespace pdamp
