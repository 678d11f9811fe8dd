#include "engine/integrator/VelocityVerlet.h"

#include "engine/integrator/ComponentPasses.h"

namespace pdamp {

namespace {
// One array of components: the half kick v += h a with a = (1/m) F of the new forces (Correct), then the
// next step's drift x += dt (v + h a) and half kick v += h a (Predict). With both, this is exactly the two
// passes' arithmetic, done once per component in registers. Drift: false for the spins, which have no
// position.
template <bool Correct, bool Predict, bool Drift>
void verletPass(std::size_t count, double h, double dt, const double* __restrict inv,
                const double* __restrict f, double* __restrict x, double* __restrict v,
                double* __restrict a) {
  for (std::size_t k = 0; k < count; ++k) {
    double vk = v[k];
    if constexpr (Correct) {
      const double ak = inv[k] * f[k];
      a[k] = ak;
      vk += h * ak;
    }
    if constexpr (Predict) {
      const double ak = a[k];
      if constexpr (Drift) x[k] += dt * (vk + h * ak);
      vk += h * ak;
    }
    v[k] = vk;
  }
}
} // namespace

void VelocityVerlet::initialize(ParticleSet& p, double dt, bool rotation) {
  dt_ = dt;
  rotation_ = rotation;
  const std::size_t m = 3 * p.size();
  invMass3_.resize(m);
  invInertia3_.resize(m);
  a_.resize(m);
  alpha_.assign(m, 0.0);
  const double *f = passes::flat(p.force), *tq = passes::flat(p.torque);
  for (std::size_t k = 0; k < m; ++k) {
    invMass3_[k] = p.invMass[k / 3];
    invInertia3_[k] = p.invInertia[k / 3];
    a_[k] = invMass3_[k] * f[k];
    if (rotation_) alpha_[k] = invInertia3_[k] * tq[k];
  }
}

template <bool Correct, bool Predict> void VelocityVerlet::pass(ParticleSet& p) {
  const std::size_t m = 3 * p.size();
  double *x = passes::flat(p.x), *v = passes::flat(p.v), *w = passes::flat(p.w);
  const double *f = passes::flat(p.force), *tq = passes::flat(p.torque);
  const double *im = invMass3_.data(), *ii = invInertia3_.data();
  double *a = a_.data(), *alpha = alpha_.data();
  const double h = 0.5 * dt_, dt = dt_;
  const bool rotation = rotation_;
  passes::forChunks(pool_, m, [=](std::size_t o, std::size_t count) {
    verletPass<Correct, Predict, true>(count, h, dt, im + o, f + o, x + o, v + o, a + o);
    if (rotation)
      verletPass<Correct, Predict, false>(count, h, dt, ii + o, tq + o, nullptr, w + o, alpha + o);
  });
}

void VelocityVerlet::predict(ParticleSet& p) {
  pass<false, true>(p);
}
void VelocityVerlet::correct(ParticleSet& p) {
  pass<true, false>(p);
}
void VelocityVerlet::correctAndPredict(ParticleSet& p) {
  pass<true, true>(p);
}

} // namespace pdamp
