#pragma once
// The XDMF 3 description of a results file's particle snapshots, for ParaView (docs/paraview.md). It holds
// no particle data: every array is a reference to a dataset of the HDF5 file by its path. Per point with
// snapshots a temporal collection; per snapshot the particles (a Polyvertex grid with radius, velocities and
// speed ratios) and, when the file has one, the container surface placed where the container was.
#include <string>

namespace pdamp {

// results/name.h5 -> results/name.xdmf (the extension replaced, or appended when there is none).
std::string xdmfPathFor(const std::string& resultsPath);

// Reads the results file and writes xdmfPath, referring to the results file by its path relative to the
// XDMF file's folder. Returns the number of snapshots described. Throws InputError naming the file when the
// results file cannot be read, has no snapshots, or the XDMF file cannot be written.
std::size_t writeXdmf(const std::string& resultsPath, const std::string& xdmfPath);

} // namespace pdamp
