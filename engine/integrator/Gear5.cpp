#include "engine/integrator/Gear5.h"

#include "engine/integrator/ComponentPasses.h"

#include <algorithm>
#include <cmath>

namespace pdamp {

namespace {
// Second-order corrector, velocity-dependent forces (docs/physics.md 4.2, q = 6).
constexpr double kC0 = 3.0 / 16.0, kC1 = 251.0 / 360.0, kC3 = 11.0 / 18.0, kC4 = 1.0 / 6.0, kC5 = 1.0 / 60.0;
// First-order corrector, 5 values (docs/physics.md 4.2).
constexpr double kZ0 = 251.0 / 720.0, kZ2 = 11.0 / 12.0, kZ3 = 1.0 / 3.0, kZ4 = 1.0 / 24.0;
} // namespace

void Gear5::initialize(ParticleSet& p, double dt, bool rotation) {
  dt_ = dt;
  rotation_ = rotation;
  const std::size_t n = p.size();
  for (auto& a : y_) a.assign(n, Vec3::Zero());
  for (auto& a : z_) a.assign(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    y_[1][i] = dt * p.v[i];
    y_[2][i] = 0.5 * dt * dt * p.invMass[i] * p.force[i];
    if (rotation_) z_[1][i] = dt * p.invInertia[i] * p.torque[i];
  }
  updateScales(p);
}

void Gear5::setHigherDerivatives(std::size_t i, const Vec3& d3, const Vec3& d4, const Vec3& d5) {
  y_[3][i] = std::pow(dt_, 3) / 6.0 * d3;
  y_[4][i] = std::pow(dt_, 4) / 24.0 * d4;
  y_[5][i] = std::pow(dt_, 5) / 120.0 * d5;
}

namespace {
// The Nordsieck updates act on every Cartesian component alike, so they run over flat arrays of 3N doubles
// (ComponentPasses.h), in free functions on raw pointers that the compiler vectorises.
using passes::flat;

// One component's updates. The loops below are made of them, so a fused corrector and predictor does the
// same arithmetic as the two passes; once inlined, the values passed by reference stay in registers.
//
// Pascal-triangle (Taylor) predictor of the 6-value translational set; returns the new y1 (v = y1 / dt).
[[gnu::always_inline]] inline double predictTranslation(double& x, double& y1, double& y2, double& y3,
                                                        double& y4, double y5) {
  const double a1 = y1, a2 = y2, a3 = y3, a4 = y4, a5 = y5;
  x += a1 + a2 + a3 + a4 + a5;
  y1 = a1 + 2.0 * a2 + 3.0 * a3 + 4.0 * a4 + 5.0 * a5;
  y2 = a2 + 3.0 * a3 + 6.0 * a4 + 10.0 * a5;
  y3 = a3 + 4.0 * a4 + 10.0 * a5;
  y4 = a4 + 5.0 * a5;
  return y1;
}
// Predictor of the 5-value first-order rotational set.
[[gnu::always_inline]] inline void predictRotation(double& w, double& z1, double& z2, double& z3, double z4) {
  const double a1 = z1, a2 = z2, a3 = z3, a4 = z4;
  w += a1 + a2 + a3 + a4;
  z1 = a1 + 2.0 * a2 + 3.0 * a3 + 4.0 * a4;
  z2 = a2 + 3.0 * a3 + 6.0 * a4;
  z3 = a3 + 4.0 * a4;
}
// Corrector of the translational set with delta = dt^2/2 F/m - y2; returns the new y1.
[[gnu::always_inline]] inline double correctTranslation(double delta, double& x, double& y1, double& y2,
                                                        double& y3, double& y4, double& y5) {
  x += kC0 * delta;
  y1 += kC1 * delta;
  y2 += delta;
  y3 += kC3 * delta;
  y4 += kC4 * delta;
  y5 += kC5 * delta;
  return y1;
}
// Corrector of the rotational set with delta = dt M/I - z1.
[[gnu::always_inline]] inline void correctRotation(double delta, double& w, double& z1, double& z2,
                                                   double& z3, double& z4) {
  w += kZ0 * delta;
  z1 += delta;
  z2 += kZ2 * delta;
  z3 += kZ3 * delta;
  z4 += kZ4 * delta;
}

// The passes over m components: the corrector, the predictor, or the corrector and then the predictor.
// scale[k] = dt^2/(2 m) (translation) or dt/I (rotation) per component.
template <bool Correct, bool Predict>
void translationPass(std::size_t m, double invDt, const double* __restrict scale, const double* __restrict f,
                     double* __restrict x, double* __restrict v, double* __restrict y1, double* __restrict y2,
                     double* __restrict y3, double* __restrict y4, double* __restrict y5) {
  for (std::size_t k = 0; k < m; ++k) {
    double b1 = 0.0;
    if constexpr (Correct)
      b1 = correctTranslation(scale[k] * f[k] - y2[k], x[k], y1[k], y2[k], y3[k], y4[k], y5[k]);
    if constexpr (Predict) b1 = predictTranslation(x[k], y1[k], y2[k], y3[k], y4[k], y5[k]);
    v[k] = invDt * b1;
  }
}

template <bool Correct, bool Predict>
void rotationPass(std::size_t m, const double* __restrict scale, const double* __restrict torque,
                  double* __restrict w, double* __restrict z1, double* __restrict z2, double* __restrict z3,
                  double* __restrict z4) {
  for (std::size_t k = 0; k < m; ++k) {
    if constexpr (Correct) correctRotation(scale[k] * torque[k] - z1[k], w[k], z1[k], z2[k], z3[k], z4[k]);
    if constexpr (Predict) predictRotation(w[k], z1[k], z2[k], z3[k], z4[k]);
  }
}
} // namespace

void Gear5::updateScales(const ParticleSet& p) {
  accelScale_.resize(3 * p.size());
  spinScale_.resize(3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      accelScale_[3 * i + c] = 0.5 * dt_ * dt_ * p.invMass[i];
      spinScale_[3 * i + c] = dt_ * p.invInertia[i];
    }
  }
}

template <bool Correct, bool Predict> void Gear5::pass(ParticleSet& p) {
  const std::size_t m = 3 * p.size();
  double *x = flat(p.x), *v = flat(p.v), *w = flat(p.w);
  const double *f = flat(p.force), *tq = flat(p.torque);
  double *y1 = flat(y_[1]), *y2 = flat(y_[2]), *y3 = flat(y_[3]), *y4 = flat(y_[4]), *y5 = flat(y_[5]);
  double *z1 = flat(z_[1]), *z2 = flat(z_[2]), *z3 = flat(z_[3]), *z4 = flat(z_[4]);
  const double *as = accelScale_.data(), *ss = spinScale_.data();
  const double invDt = 1.0 / dt_;
  const bool rotation = rotation_;
  passes::forChunks(pool_, m, [=](std::size_t o, std::size_t count) {
    translationPass<Correct, Predict>(count, invDt, as + o, f + o, x + o, v + o, y1 + o, y2 + o, y3 + o,
                                      y4 + o, y5 + o);
    if (rotation)
      rotationPass<Correct, Predict>(count, ss + o, tq + o, w + o, z1 + o, z2 + o, z3 + o, z4 + o);
  });
}

void Gear5::predict(ParticleSet& p) {
  pass<false, true>(p);
}

void Gear5::correct(ParticleSet& p) {
  pass<true, false>(p);
}

void Gear5::correctAndPredict(ParticleSet& p) {
  pass<true, true>(p);
}

void Gear5::setTimeStep(double dt) {
  const double s = dt / dt_;
  double f = 1.0;
  for (int k = 1; k < 6; ++k) {
    f *= s;
    for (auto& y : y_[static_cast<std::size_t>(k)]) y *= f;
    if (k < 5)
      for (auto& z : z_[static_cast<std::size_t>(k)]) z *= f;
  }
  dt_ = dt;
  for (auto& a : accelScale_) a *= s * s;
  for (auto& a : spinScale_) a *= s;
}

} // namespace pdamp
