#pragma once
// What both integrators' per-particle passes share: the state as flat arrays of 3N doubles (std::vector<Vec3>
// is contiguous and unpadded, so the loops run on raw pointers that the compiler vectorises), cut into
// fixed chunks of components on the step's pool when there is one. Each component is updated by the same
// expression whatever the split, so the results do not depend on it.
#include "core/Vec3.h"
#include "core/WorkerPool.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace pdamp::passes {

inline double* flat(std::vector<Vec3>& v) {
  return v.empty() ? nullptr : v[0].data();
}
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be unpadded for the flat loops");

// Components per chunk of the threaded updates (a multiple of the vector width).
inline constexpr std::size_t kComponentChunk = 8192;

// Runs update(offset, count) over [0, m), in chunks on the pool if there is one.
template <class Update> void forChunks(WorkerPool* pool, std::size_t m, Update update) {
  if (!pool || m <= kComponentChunk) {
    update(std::size_t{0}, m);
    return;
  }
  auto task = [&](int c) {
    const std::size_t begin = static_cast<std::size_t>(c) * kComponentChunk;
    update(begin, std::min(kComponentChunk, m - begin));
  };
  pool->run(static_cast<int>((m + kComponentChunk - 1) / kComponentChunk), task);
}

} // namespace pdamp::passes
