#pragma once
// Particle-state CSV files: a header line `id,radius,density,x,y,z,vx,vy,vz,wx,wy,wz`, then one sphere per
// line, SI units, positions and velocities in the container frame (origin at the box centre, axes along the
// box edges, container at rest).
#include "engine/system/BedState.h"

#include <map>
#include <string>
#include <vector>

namespace pdamp {

// Material ids are assigned by density match against `densityToMaterial` (a sphere whose density matches
// no scenario material is an error naming the line). Rows may come in any order, with ids 0..n-1 or 1..n
// (as LIGGGHTS numbers atoms); the state is in id order and `lines` (if given) gets each particle's line.
// A missing value, a value that is not a finite number, a duplicate or missing id: an error with the line
// and column.
BedState readStateFile(const std::string& path, const std::map<double, int>& densityToMaterial,
                       std::vector<int>* lines = nullptr);

// Refuses two particles of `s` that overlap by more than maxOverlapRatio R* (the overlap at which a run
// stops, DemSettings::maxOverlapRatio), naming both lines (`lines` from readStateFile).
void checkStateOverlaps(const std::string& path, const BedState& s, const std::vector<int>& lines,
                        double maxOverlapRatio);

// Writes atomically: to path + ".part", renamed into place when complete.
void writeStateFile(const std::string& path, const BedState& state);

} // namespace pdamp
