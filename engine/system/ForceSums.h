#pragma once
// What the contact loops add up over one force evaluation, and the fixed chunks they add it up in: the
// chunks depend on the bed alone, never on the thread count, and the chunk sums are combined in chunk order,
// so every sum is the same however many threads ran.
#include "core/Vec3.h"
#include "engine/contact/CapTally.h"

#include <cstddef>

namespace pdamp {

struct ContactSums {
  Vec3 bed = Vec3::Zero(); // force of the walls on the particles
  double normalPower = 0, frictionPower = 0;
  long evaluations = 0;
  CapTally caps; // where the laws' stability caps acted, and what they withheld
};

inline void add(ContactSums& to, const ContactSums& part) {
  to.bed += part.bed;
  to.normalPower += part.normalPower;
  to.frictionPower += part.frictionPower;
  to.evaluations += part.evaluations;
  add(to.caps, part.caps);
}

inline constexpr std::size_t kPairChunk = 4096;
inline constexpr std::size_t kParticleChunk = 1024;

inline std::size_t chunkCount(std::size_t n, std::size_t chunk) {
  return (n + chunk - 1) / chunk;
}

} // namespace pdamp
