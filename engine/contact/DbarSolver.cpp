#include "engine/contact/DbarSolver.h"

#include "core/Errors.h"

#include <cmath>
#include <string>

namespace pdamp {

namespace {

// g(dbar) = ln(e + dbar) - ln e - ln(1 - dbar) - dbar (1 + e) / e; negative just above the trivial root
// dbar = 0 (g''(0) < 0) and +inf as dbar -> 1, with a single sign change in between.
double residual(double dbar, double e) {
  return std::log(e + dbar) - std::log(e) - std::log1p(-dbar) - dbar * (1.0 + e) / e;
}

} // namespace

double solveDbar(double e) {
  if (!(e > 0.0 && e < 1.0))
    throw InputError("coefficient of restitution " + std::to_string(e) + " is outside (0, 1)");
  // Near e -> 1 the root approaches 0 like 1.5 (1 - e); start the bracket well below it, where g < 0.
  double lo = std::min(1e-3, 0.1 * (1.0 - e));
  while (residual(lo, e) >= 0.0 && lo > 1e-300) lo *= 0.5;
  double hi = 1.0 - 1e-16;
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (residual(mid, e) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

double restitutionFromDbar(double dbar) {
  // The residual of solveDbar read as a function of e for fixed dbar; bisect on e in (0, 1).
  double lo = 1e-12;
  double hi = 1.0 - 1e-15;
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    const double mid = 0.5 * (lo + hi);
    // dbar(e) falls as e rises: residual(dbar, mid) > 0 means dbar lies above the root of mid, i.e. mid is
    // higher than the restitution dbar delivers.
    if (residual(dbar, mid) > 0.0)
      hi = mid;
    else
      lo = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace pdamp
