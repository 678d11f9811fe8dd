#pragma once
// Whether test(begin, end) holds for any chunk of [0, n): the chunks of `chunk` items run on the pool when
// there is one and n spans more than two chunks, else one call covers [0, n). Each chunk sets its own flag
// in `flags` (kept by the caller, so that a step allocates nothing), and any flag set is the answer, which
// does not depend on how the threads took the chunks. For the per-step checks of a threaded step (the
// broadphase's displacement check, the finiteness of the positions), which at 10^5 spheres would otherwise
// stream the positions serially while the other threads wait.
#include "core/WorkerPool.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace pdamp {

template <class Test>
bool anyChunk(WorkerPool* pool, std::size_t n, std::size_t chunk, std::vector<unsigned char>& flags,
              Test test) {
  if (!pool || n <= 2 * chunk) return test(std::size_t{0}, n);
  const std::size_t chunks = (n + chunk - 1) / chunk;
  flags.assign(chunks, 0);
  auto task = [&](int c) {
    const std::size_t begin = static_cast<std::size_t>(c) * chunk;
    flags[static_cast<std::size_t>(c)] = test(begin, std::min(n, begin + chunk)) ? 1 : 0;
  };
  pool->run(static_cast<int>(chunks), task);
  return std::any_of(flags.begin(), flags.end(), [](unsigned char f) { return f != 0; });
}

} // namespace pdamp
