#pragma once
// The (normal law, friction model) pairs a run can combine, in one list: the contact loops are compiled for
// each of them (explicit instantiations) and a run picks its pair once (withLaws), never per contact.
// liggghts-hertz comes with LIGGGHTS' history friction (or none); the history friction with nothing else.
#include "engine/contact/FrictionLaws.h"
#include "engine/contact/NormalLaws.h"

#include <stdexcept>

// X(normal law, friction model) for each combination, as enumerator names.
#define PDAMP_LAW_COMBINATIONS(X)                                                                            \
  X(Gonthier, None)                                                                                          \
  X(Gonthier, Sliding)                                                                                       \
  X(Gonthier, Sticking)                                                                                      \
  X(Linear, None)                                                                                            \
  X(Linear, Sliding)                                                                                         \
  X(Linear, Sticking)                                                                                        \
  X(LiggghtsHertz, None)                                                                                     \
  X(LiggghtsHertz, History)

namespace pdamp {

// Is (law, friction) in the list?
constexpr bool lawsCombine(NormalLaw law, FrictionModel friction) {
#define PDAMP_LAW_PAIR_MATCHES(N, F)                                                                         \
  if (law == NormalLaw::N && friction == FrictionModel::F) return true;
  PDAMP_LAW_COMBINATIONS(PDAMP_LAW_PAIR_MATCHES)
#undef PDAMP_LAW_PAIR_MATCHES
  return false;
}

// Calls run.template operator()<N, F>() for the listed pair (law, friction); lawsCombine must hold.
template <class Run> decltype(auto) withLaws(NormalLaw law, FrictionModel friction, Run&& run) {
#define PDAMP_LAW_PAIR_RUNS(N, F)                                                                            \
  if (law == NormalLaw::N && friction == FrictionModel::F)                                                   \
    return run.template operator()<NormalLaw::N, FrictionModel::F>();
  PDAMP_LAW_COMBINATIONS(PDAMP_LAW_PAIR_RUNS)
#undef PDAMP_LAW_PAIR_RUNS
  throw std::logic_error("withLaws: a law combination outside PDAMP_LAW_COMBINATIONS");
}

} // namespace pdamp
