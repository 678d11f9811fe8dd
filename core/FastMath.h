#pragma once
// Elementary functions the contact loop calls per contact, faster than the libm versions at full accuracy.
#include <bit>
#include <cmath>
#include <cstdint>

namespace pdamp {

namespace detail {

// 2^(j/64), j = 0..63, as a correctly rounded head and the rounded remainder (generated with 60-digit decimal
// arithmetic); the tail keeps the table's rounding out of the result.
struct Exp2Entry {
  double head, tail;
};
inline constexpr Exp2Entry kExp2By64[64] = {
    {0x1.0000000000000p+0, 0x0.0p+0},
    {0x1.02c9a3e778061p+0, -0x1.19083535b085dp-56},
    {0x1.059b0d3158574p+0, 0x1.d73e2a475b465p-55},
    {0x1.0874518759bc8p+0, 0x1.186be4bb284ffp-57},
    {0x1.0b5586cf9890fp+0, 0x1.8a62e4adc610bp-54},
    {0x1.0e3ec32d3d1a2p+0, 0x1.03a1727c57b53p-59},
    {0x1.11301d0125b51p+0, -0x1.6c51039449b3ap-54},
    {0x1.1429aaea92de0p+0, -0x1.32fbf9af1369ep-54},
    {0x1.172b83c7d517bp+0, -0x1.19041b9d78a76p-55},
    {0x1.1a35beb6fcb75p+0, 0x1.e5b4c7b4968e4p-55},
    {0x1.1d4873168b9aap+0, 0x1.e016e00a2643cp-54},
    {0x1.2063b88628cd6p+0, 0x1.dc775814a8495p-55},
    {0x1.2387a6e756238p+0, 0x1.9b07eb6c70573p-54},
    {0x1.26b4565e27cddp+0, 0x1.2bd339940e9d9p-55},
    {0x1.29e9df51fdee1p+0, 0x1.612e8afad1255p-55},
    {0x1.2d285a6e4030bp+0, 0x1.0024754db41d5p-54},
    {0x1.306fe0a31b715p+0, 0x1.6f46ad23182e4p-55},
    {0x1.33c08b26416ffp+0, 0x1.32721843659a6p-54},
    {0x1.371a7373aa9cbp+0, -0x1.63aeabf42eae2p-54},
    {0x1.3a7db34e59ff7p+0, -0x1.5e436d661f5e3p-56},
    {0x1.3dea64c123422p+0, 0x1.ada0911f09ebcp-55},
    {0x1.4160a21f72e2ap+0, -0x1.ef3691c309278p-58},
    {0x1.44e086061892dp+0, 0x1.89b7a04ef80d0p-59},
    {0x1.486a2b5c13cd0p+0, 0x1.3c1a3b69062f0p-56},
    {0x1.4bfdad5362a27p+0, 0x1.d4397afec42e2p-56},
    {0x1.4f9b2769d2ca7p+0, -0x1.4b309d25957e3p-54},
    {0x1.5342b569d4f82p+0, -0x1.07abe1db13cadp-55},
    {0x1.56f4736b527dap+0, 0x1.9bb2c011d93adp-54},
    {0x1.5ab07dd485429p+0, 0x1.6324c054647adp-54},
    {0x1.5e76f15ad2148p+0, 0x1.ba6f93080e65ep-54},
    {0x1.6247eb03a5585p+0, -0x1.383c17e40b497p-54},
    {0x1.6623882552225p+0, -0x1.bb60987591c34p-54},
    {0x1.6a09e667f3bcdp+0, -0x1.bdd3413b26456p-54},
    {0x1.6dfb23c651a2fp+0, -0x1.bbe3a683c88abp-57},
    {0x1.71f75e8ec5f74p+0, -0x1.16e4786887a99p-55},
    {0x1.75feb564267c9p+0, -0x1.0245957316dd3p-54},
    {0x1.7a11473eb0187p+0, -0x1.41577ee04992fp-55},
    {0x1.7e2f336cf4e62p+0, 0x1.05d02ba15797ep-56},
    {0x1.82589994cce13p+0, -0x1.d4c1dd41532d8p-54},
    {0x1.868d99b4492edp+0, -0x1.fc6f89bd4f6bap-54},
    {0x1.8ace5422aa0dbp+0, 0x1.6e9f156864b27p-54},
    {0x1.8f1ae99157736p+0, 0x1.5cc13a2e3976cp-55},
    {0x1.93737b0cdc5e5p+0, -0x1.75fc781b57ebcp-57},
    {0x1.97d829fde4e50p+0, -0x1.d185b7c1b85d1p-54},
    {0x1.9c49182a3f090p+0, 0x1.c7c46b071f2bep-56},
    {0x1.a0c667b5de565p+0, -0x1.359495d1cd533p-54},
    {0x1.a5503b23e255dp+0, -0x1.d2f6edb8d41e1p-54},
    {0x1.a9e6b5579fdbfp+0, 0x1.0fac90ef7fd31p-54},
    {0x1.ae89f995ad3adp+0, 0x1.7a1cd345dcc81p-54},
    {0x1.b33a2b84f15fbp+0, -0x1.2805e3084d708p-57},
    {0x1.b7f76f2fb5e47p+0, -0x1.5584f7e54ac3bp-56},
    {0x1.bcc1e904bc1d2p+0, 0x1.23dd07a2d9e84p-55},
    {0x1.c199bdd85529cp+0, 0x1.11065895048ddp-55},
    {0x1.c67f12e57d14bp+0, 0x1.2884dff483cadp-54},
    {0x1.cb720dcef9069p+0, 0x1.503cbd1e949dbp-56},
    {0x1.d072d4a07897cp+0, -0x1.cbc3743797a9cp-54},
    {0x1.d5818dcfba487p+0, 0x1.2ed02d75b3707p-55},
    {0x1.da9e603db3285p+0, 0x1.c2300696db532p-54},
    {0x1.dfc97337b9b5fp+0, -0x1.1a5cd4f184b5cp-54},
    {0x1.e502ee78b3ff6p+0, 0x1.39e8980a9cc8fp-55},
    {0x1.ea4afa2a490dap+0, -0x1.e9c23179c2893p-54},
    {0x1.efa1bee615a27p+0, 0x1.dc7f486a4b6b0p-54},
    {0x1.f50765b6e4540p+0, 0x1.9d3e12dd8a18bp-54},
    {0x1.fa7c1819e90d8p+0, 0x1.74853f3a5931ep-55},
};

// e^y for 0 <= y <= 40 (the range fastTanh needs; no overflow, underflow or NaN handling), inline instead of
// a call into libm's exp, whose range reduction and special cases dominate the sliding-friction cost.
// y = (64 m + j) ln2/64 + r with |r| <= ln2/128; e^y = 2^m 2^(j/64) e^r, e^r - 1 by its degree-5 Taylor
// polynomial (truncation < 4e-17 relative). ln2/64 is split Cody-Waite style (hi has 33 significant bits,
// so n hi is exact for n < 2^20) and round(y 64/ln2) comes from the 1.5 2^52 shifter, both exact in IEEE
// double with round-to-nearest: the result is within about 0.5 ulp and deterministic on every x86-64.
// The constants and the polynomial are shared with the vector-lane copy (core/Lanes.h).
inline constexpr double kExpShift = 0x1.8p52;
inline constexpr double kInvLn2By64 = 0x1.71547652b82fep+6;
inline constexpr double kLn2By64Hi = 0x1.62e42fef00000p-7;
inline constexpr double kLn2By64Lo = 0x1.473de6af278edp-40;
// e^r - 1 for |r| <= ln2/128, for double and for a vector of doubles.
template <class T> inline T expMinus1Poly(T r) {
  return r + r * r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0))));
}

inline double expSmallPositive(double y) {
  const double kd = y * kInvLn2By64 + kExpShift;
  const std::uint64_t n = std::bit_cast<std::uint64_t>(kd) & 0xffffffffu; // round(y 64/ln2) >= 0
  const double kn = kd - kExpShift;
  const double r = (y - kn * kLn2By64Hi) - kn * kLn2By64Lo;
  const double poly = expMinus1Poly(r);
  // e^r 2^(j/64) from the head and tail, then 2^m (n >> 6 <= 57), exact as a power-of-two multiply.
  const Exp2Entry& e = kExp2By64[n & 63u];
  const double pow2m = std::bit_cast<double>(((n >> 6) + 1023u) << 52);
  return pow2m * (e.head + (e.tail + e.head * poly));
}

} // namespace detail

// tanh to a few ulp: odd Taylor series below 0.05 (next term < 1e-19 relative), 1 - 2/(e^{2x} + 1) above
// (no cancellation there; the inline exp above is several times cheaper than glibc's expm1-based tanh),
// exactly 1 beyond 19.5 where tanh rounds to 1 in double precision.
inline double fastTanh(double x) {
  const double a = std::abs(x);
  double t;
  if (a > 19.5) {
    t = 1.0;
  } else if (a < 0.05) {
    const double a2 = a * a;
    t = a * (1.0 + a2 * (-1.0 / 3.0 + a2 * (2.0 / 15.0 + a2 * (-17.0 / 315.0 + a2 * (62.0 / 2835.0)))));
  } else {
    t = 1.0 - 2.0 / (detail::expSmallPositive(2.0 * a) + 1.0);
  }
  return std::copysign(t, x);
}

} // namespace pdamp
