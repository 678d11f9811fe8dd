// The tanh of the contact loop against libm over its whole working range.
#include "core/FastMath.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pdamp {
namespace {

TEST(FastMath, TanhMatchesLibmToAFewUlp) {
  double worst = 0.0;
  for (double x = -25.0; x < 25.0; x += 0.0003317) {
    const double ref = std::tanh(x);
    const double err = std::abs(fastTanh(x) - ref);
    worst = std::max(worst, ref != 0.0 ? err / std::abs(ref) : err);
  }
  for (double x = 1e-12; x < 0.1; x *= 1.37)
    worst = std::max(worst, std::abs(fastTanh(x) - std::tanh(x)) / std::tanh(x));
  EXPECT_LT(worst, 5e-15); // 1 - 2/(e^2x + 1) loses about 4 bits just above x = 0.05
  EXPECT_EQ(fastTanh(0.0), 0.0);
  EXPECT_EQ(fastTanh(30.0), 1.0);
}

} // namespace
} // namespace pdamp
