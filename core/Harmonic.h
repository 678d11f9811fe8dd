#pragma once
// The harmonic excitation x = X sin(Omega t) in the quantities a scenario quotes: frequency f, stroke X,
// speed amplitude V = X Omega and Gamma = X Omega^2 / g0. Every layer converts through these, so a scenario
// gives the same numbers wherever they are computed: each function is one fixed sequence of floating-point
// operations, and results are bit-identical only as long as every site keeps using it.
#include "core/Gravity.h"

#include <numbers>

namespace pdamp {

// Omega = 2 pi f [rad/s].
inline double angularFrequency(double frequencyHz) {
  return 2.0 * std::numbers::pi * frequencyHz;
}

// V = X Omega [m/s].
inline double speedAmplitude(double stroke, double omega) {
  return stroke * omega;
}

// X = Gamma g0 / Omega^2 [m].
inline double strokeFromGamma(double gamma, double omega) {
  return gamma * kStandardGravity / (omega * omega);
}

// Gamma = X Omega^2 / g0.
inline double gammaFromStroke(double stroke, double omega) {
  return stroke * omega * omega / kStandardGravity;
}

} // namespace pdamp
