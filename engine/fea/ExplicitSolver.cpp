#include "engine/fea/ExplicitSolver.h"

#include "core/Errors.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace pdamp {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::size_t at(int i) {
  return static_cast<std::size_t>(i);
}

} // namespace

ExplicitSolver::ExplicitSolver(SolverOptions options) : options_(options) {
  if (!(options_.timeStepFactor > 0.0 && options_.timeStepFactor <= 1.0))
    throw InputError("FEA time-step factor must lie in (0, 1]");
  if (!(options_.hourglassCoefficient >= 0.0 && options_.hourglassCoefficient <= 0.5))
    throw InputError("FEA hourglass coefficient must lie in [0, 0.5]");
  if (!(options_.penaltyScale > 0.0 && options_.penaltyScale <= 1.0))
    throw InputError("FEA penalty scale must lie in (0, 1]");
}

int ExplicitSolver::addBody(const AxisymmetricMesh& mesh, const J2PerzynaMaterial& material,
                            double velocityZ) {
  if (initialized_) throw InputError("FEA: add bodies before initialize()");
  if (mesh.elementCount() == 0) throw InputError("FEA: body mesh has no elements");
  Body b;
  b.nodeBegin = static_cast<int>(r0_.size());
  b.nodeEnd = b.nodeBegin + mesh.nodeCount();
  b.elemBegin = static_cast<int>(hoop_.size());
  b.elemEnd = b.elemBegin + mesh.elementCount();
  b.material = material;
  for (int n : mesh.contactSurface()) b.surface.push_back(b.nodeBegin + n);
  b.centre = mesh.centreNode() >= 0 ? b.nodeBegin + mesh.centreNode() : -1;

  const auto nodes = mesh.nodes();
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    r0_.push_back(nodes[at(i)].x());
    z0_.push_back(nodes[at(i)].y());
    const bool clamped = mesh.isClamped(i);
    freeR_.push_back(clamped ? 0.0 : 1.0);
    freeZ_.push_back(clamped ? 0.0 : 1.0);
    vz_.push_back(clamped ? 0.0 : velocityZ);
  }
  for (int i : mesh.axisNodes()) freeR_[at(b.nodeBegin + i)] = 0.0; // u_r = 0 on the axis (8.2)
  for (const auto& q : mesh.quads())
    for (int n : q) conn_.push_back(b.nodeBegin + n);
  hoop_.resize(at(b.elemEnd), 0.0);
  if (b.surface.size() >= 2) b.surfaceLeft = surfaceIsLeft(mesh);
  bodies_.push_back(std::move(b));
  return static_cast<int>(bodies_.size()) - 1;
}

void ExplicitSolver::addRigidPlane(int body, double zPlane) {
  if (body < 0 || body >= static_cast<int>(bodies_.size())) throw InputError("FEA: unknown body for plane");
  if (bodies_[at(body)].surface.empty()) throw InputError("FEA: body has no contact surface");
  planes_.push_back({body, zPlane});
}

void ExplicitSolver::addSurfaceContact(int bodyA, int bodyB) {
  const int nb = static_cast<int>(bodies_.size());
  if (bodyA < 0 || bodyA >= nb || bodyB < 0 || bodyB >= nb || bodyA == bodyB)
    throw InputError("FEA: surface contact needs two different existing bodies");
  for (int b : {bodyA, bodyB})
    if (bodies_[at(b)].surface.size() < 2) throw InputError("FEA: contact surface needs at least two nodes");
  passes_.push_back({bodyA, bodyB});
  passes_.push_back({bodyB, bodyA});
}

bool ExplicitSolver::surfaceIsLeft(const AxisymmetricMesh& mesh) {
  // Which side of the first contact-surface segment the body is on: find the quad holding both its nodes.
  const int a = mesh.contactSurface()[0];
  const int b = mesh.contactSurface()[1];
  const auto nodes = mesh.nodes();
  for (const auto& q : mesh.quads()) {
    if (std::find(q.begin(), q.end(), a) == q.end() || std::find(q.begin(), q.end(), b) == q.end()) continue;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int n : q) c += 0.25 * nodes[at(n)];
    const Eigen::Vector2d t = nodes[at(b)] - nodes[at(a)];
    const Eigen::Vector2d d = c - nodes[at(a)];
    return t.x() * d.y() - t.y() * d.x() > 0.0;
  }
  throw InputError("FEA: the first two contact-surface nodes do not share an element");
}

double ExplicitSolver::elementTimeStep(int e, const J2PerzynaMaterial& mat, const double* elemMass) const {
  // Largest eigenvalue of M_e^-1 K_e for the element's own lumped masses, elastic stiffness with the hoop
  // row, plus the hourglass springs; dt = factor * 2 / omega_max.
  Eigen::Matrix<double, 4, 8> bm = Eigen::Matrix<double, 4, 8>::Zero();
  for (int i = 0; i < 4; ++i) {
    bm(0, 2 * i) = br_[at(4 * e + i)];
    bm(1, 2 * i + 1) = bz_[at(4 * e + i)];
    bm(2, 2 * i) = hoop_[at(e)];
    bm(3, 2 * i) = bz_[at(4 * e + i)];
    bm(3, 2 * i + 1) = br_[at(4 * e + i)];
  }
  const double lam = mat.lameLambda();
  const double mu = mat.shearModulus();
  Eigen::Matrix4d cm;
  cm << lam + 2 * mu, lam, lam, 0, lam, lam + 2 * mu, lam, 0, lam, lam, lam + 2 * mu, 0, 0, 0, 0, mu;
  Eigen::Matrix<double, 8, 8> k = weight_[at(e)] * bm.transpose() * cm * bm;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double h = khg_[at(e)] * gam_[at(4 * e + i)] * gam_[at(4 * e + j)];
      k(2 * i, 2 * j) += h;
      k(2 * i + 1, 2 * j + 1) += h;
    }
  Eigen::Matrix<double, 8, 1> s;
  for (int i = 0; i < 4; ++i) s(2 * i) = s(2 * i + 1) = 1.0 / std::sqrt(elemMass[i]);
  const Eigen::Matrix<double, 8, 8> a = s.asDiagonal() * k * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>> es(a, Eigen::EigenvaluesOnly);
  const double omega = std::sqrt(std::max(es.eigenvalues().maxCoeff(), 0.0));
  return options_.timeStepFactor * 2.0 / omega;
}

void ExplicitSolver::initialize() {
  if (initialized_) throw InputError("FEA: initialize() called twice");
  if (bodies_.empty()) throw InputError("FEA: no bodies");
  const std::size_t nn = r0_.size();
  ur_.assign(nn, 0.0);
  uz_.assign(nn, 0.0);
  vr_.assign(nn, 0.0);
  vrPrev_.assign(nn, 0.0);
  vzPrev_ = vz_;
  fr_.assign(nn, 0.0);
  fz_.assign(nn, 0.0);
  mass_.assign(nn, 0.0);
  const std::size_t ne = hoop_.size();
  br_.assign(4 * ne, 0.0);
  bz_.assign(4 * ne, 0.0);
  gam_.assign(4 * ne, 0.0);
  sig_.assign(4 * ne, 0.0);
  weight_.assign(ne, 0.0);
  khg_.assign(ne, 0.0);
  eqps_.assign(ne, 0.0);
  yield_.assign(ne, 0.0);
  std::vector<double> elemMass(4 * ne, 0.0);

  const double gp = 1.0 / std::sqrt(3.0);
  const double xiN[4] = {-1, 1, 1, -1};
  const double etaN[4] = {-1, -1, 1, 1};
  for (Body& body : bodies_) {
    const double rho = body.material.density();
    const double pwave = body.material.pWaveModulus();
    const double sy0 = body.material.initialYieldStress();
    for (int e = body.elemBegin; e < body.elemEnd; ++e) {
      double r[4], z[4];
      for (int i = 0; i < 4; ++i) {
        r[i] = r0_[at(conn_[at(4 * e + i)])];
        z[i] = z0_[at(conn_[at(4 * e + i)])];
      }
      // Centroid gradients b = dN/dx at (0, 0) (Flanagan & Belytschko 1981): exact mean over the quad.
      const double area = 0.5 * ((r[2] - r[0]) * (z[3] - z[1]) - (r[3] - r[1]) * (z[2] - z[0]));
      const double inv = 1.0 / (2.0 * area);
      const double brE[4] = {inv * (z[1] - z[3]), inv * (z[2] - z[0]), inv * (z[3] - z[1]),
                             inv * (z[0] - z[2])};
      const double bzE[4] = {inv * (r[3] - r[1]), inv * (r[0] - r[2]), inv * (r[1] - r[3]),
                             inv * (r[2] - r[0])};
      const double rc = 0.25 * (r[0] + r[1] + r[2] + r[3]);
      hoop_[at(e)] = 0.25 / rc;   // N_I(0,0) / r_c (8.2)
      weight_[at(e)] = rc * area; // r_c A_e per radian, A_e = 4 det J(0,0)
      // Hourglass base vector gamma = (h - (h.r) b_r - (h.z) b_z) / 4, h = (1, -1, 1, -1) (8.2).
      const double h[4] = {1, -1, 1, -1};
      const double hr = r[0] - r[1] + r[2] - r[3];
      const double hz = z[0] - z[1] + z[2] - z[3];
      double bb = 0.0;
      for (int i = 0; i < 4; ++i) {
        br_[at(4 * e + i)] = brE[i];
        bz_[at(4 * e + i)] = bzE[i];
        gam_[at(4 * e + i)] = 0.25 * (h[i] - hr * brE[i] - hz * bzE[i]);
        bb += brE[i] * brE[i] + bzE[i] * bzE[i];
      }
      yield_[at(e)] = sy0;
      khg_[at(e)] = options_.hourglassCoefficient * pwave * bb * weight_[at(e)];
      // Lumped mass: row sums of the consistent mass, integral rho N_I r dA by 2x2 Gauss (8.4).
      for (int g = 0; g < 4; ++g) {
        const double xi = gp * xiN[g], eta = gp * etaN[g];
        double n[4], dxi[4], deta[4];
        for (int i = 0; i < 4; ++i) {
          n[i] = 0.25 * (1 + xiN[i] * xi) * (1 + etaN[i] * eta);
          dxi[i] = 0.25 * xiN[i] * (1 + etaN[i] * eta);
          deta[i] = 0.25 * etaN[i] * (1 + xiN[i] * xi);
        }
        double rg = 0, jrx = 0, jre = 0, jzx = 0, jze = 0;
        for (int i = 0; i < 4; ++i) {
          rg += n[i] * r[i];
          jrx += dxi[i] * r[i];
          jre += deta[i] * r[i];
          jzx += dxi[i] * z[i];
          jze += deta[i] * z[i];
        }
        const double detj = jrx * jze - jre * jzx;
        if (!(detj > 0.0))
          throw NumericalError("FEA: element " + std::to_string(e) +
                               " has a non-positive Jacobian; check the mesh");
        for (int i = 0; i < 4; ++i) elemMass[at(4 * e + i)] += rho * n[i] * rg * detj;
      }
      for (int i = 0; i < 4; ++i) mass_[at(conn_[at(4 * e + i)])] += elemMass[at(4 * e + i)];
    }
  }
  dt_ = std::numeric_limits<double>::infinity();
  for (const Body& body : bodies_)
    for (int e = body.elemBegin; e < body.elemEnd; ++e)
      dt_ = std::min(dt_, elementTimeStep(e, body.material, &elemMass[at(4 * e)]));
  if (!(dt_ > 0.0 && std::isfinite(dt_))) throw NumericalError("FEA: no finite stable time step");

  eInitial_ = 0.0;
  for (std::size_t i = 0; i < nn; ++i) eInitial_ += 0.5 * mass_[i] * (vr_[i] * vr_[i] + vz_[i] * vz_[i]);
  if (!(eInitial_ > 0.0)) throw InputError("FEA: nothing moves (zero initial kinetic energy)");
  contactForce_.assign(bodies_.size(), 0.0);
  std::size_t hitCapacity = 0;
  for (const SurfacePass& p : passes_) hitCapacity += bodies_[at(p.slave)].surface.size();
  for (const Plane& p : planes_) hitCapacity += bodies_[at(p.body)].surface.size();
  hits_.reserve(hitCapacity);
  constraints_.reserve(hitCapacity);
  double segMin = std::numeric_limits<double>::infinity();
  for (const Body& b : bodies_)
    for (std::size_t k = 0; k + 1 < b.surface.size(); ++k)
      segMin = std::min(segMin, std::hypot(r0_[at(b.surface[k + 1])] - r0_[at(b.surface[k])],
                                           z0_[at(b.surface[k + 1])] - z0_[at(b.surface[k])]));
  gapTolerance_ = std::isfinite(segMin) ? 1e-6 * segMin : 0.0;
  std::size_t chainMax = 0;
  for (const Body& b : bodies_) chainMax = std::max(chainMax, b.surface.size());
  chainR_.resize(chainMax);
  energy_ = EnergyState{};
  energy_.initial = energy_.kinetic = kTwoPi * eInitial_;
  initialized_ = true;
}

void ExplicitSolver::computeElementForces(const Body& body) {
  const J2PerzynaMaterial& mat = body.material;
  const double dt = dt_;
  double wInt = 0.0, wPl = 0.0, eHg = 0.0;
  for (int e = body.elemBegin; e < body.elemEnd; ++e) {
    const int* c = &conn_[at(4 * e)];
    const double* br = &br_[at(4 * e)];
    const double* bz = &bz_[at(4 * e)];
    const double* g = &gam_[at(4 * e)];
    double vr[4], vz[4], ur[4], uz[4];
    for (int i = 0; i < 4; ++i) {
      vr[i] = vr_[at(c[i])];
      vz[i] = vz_[at(c[i])];
      ur[i] = ur_[at(c[i])];
      uz[i] = uz_[at(c[i])];
    }
    const double hoop = hoop_[at(e)];
    // Strain increment B (u^n - u^(n-1)) = dt B v^(n-1/2): rr, zz, tt, engineering rz (8.2).
    double de[4];
    de[0] = dt * (br[0] * vr[0] + br[1] * vr[1] + br[2] * vr[2] + br[3] * vr[3]);
    de[1] = dt * (bz[0] * vz[0] + bz[1] * vz[1] + bz[2] * vz[2] + bz[3] * vz[3]);
    de[2] = dt * hoop * (vr[0] + vr[1] + vr[2] + vr[3]);
    de[3] = dt * (bz[0] * vr[0] + bz[1] * vr[1] + bz[2] * vr[2] + bz[3] * vr[3] + br[0] * vz[0] +
                  br[1] * vz[1] + br[2] * vz[2] + br[3] * vz[3]);
    double* s = &sig_[at(4 * e)];
    const double s0[4] = {s[0], s[1], s[2], s[3]};
    const double dp = mat.updateStress(s, de, eqps_[at(e)], yield_[at(e)], dt);
    const double w = weight_[at(e)];
    // Trapezoidal stress work (independent of the nodal forces, so the balance checks mass vs stiffness).
    wInt +=
        0.5 * w *
        ((s0[0] + s[0]) * de[0] + (s0[1] + s[1]) * de[1] + (s0[2] + s[2]) * de[2] + (s0[3] + s[3]) * de[3]);
    if (dp > 0.0) {
      const double mean = (s[0] + s[1] + s[2]) / 3.0;
      const double d0 = s[0] - mean, d1 = s[1] - mean, d2 = s[2] - mean;
      wPl += w * dp * std::sqrt(1.5 * (d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * s[3] * s[3]));
    }
    // Hourglass: generalised displacements q = gamma . u, resisting force k gamma q (8.2).
    const double k = khg_[at(e)];
    const double qr = g[0] * ur[0] + g[1] * ur[1] + g[2] * ur[2] + g[3] * ur[3];
    const double qz = g[0] * uz[0] + g[1] * uz[1] + g[2] * uz[2] + g[3] * uz[3];
    eHg += 0.5 * k * (qr * qr + qz * qz);
    // f_int = B^T sigma r_c A (8.2), plus the hourglass force.
    for (int i = 0; i < 4; ++i) {
      fr_[at(c[i])] -= w * (br[i] * s[0] + hoop * s[2] + bz[i] * s[3]) + k * g[i] * qr;
      fz_[at(c[i])] -= w * (bz[i] * s[1] + br[i] * s[3]) + k * g[i] * qz;
    }
  }
  wInternal_ += wInt;
  wPlastic_ += wPl;
  eHourglass_ += eHg;
}

bool ExplicitSolver::project(const Body& master, double xs, double ys, Projection& p) const {
  const std::vector<int>& chain = master.surface;
  const std::size_t nm = chain.size();
  // chainR_ holds the master chain's current r (monotone along the chain near the contact).
  const auto end = chainR_.begin() + static_cast<long>(nm);
  const auto it = std::upper_bound(chainR_.begin(), end, xs);
  if (it == end) return false; // beyond the master surface
  std::size_t seg = it == chainR_.begin() ? 0 : static_cast<std::size_t>(it - chainR_.begin()) - 1;
  // Outward normal of a master segment with tangent t: (t_z, -t_r) when the body is left of t.
  const double sign = master.surfaceLeft ? 1.0 : -1.0;
  for (int tries = 0; tries < 3; ++tries) {
    p.a = chain[seg];
    p.b = chain[seg + 1];
    const double xa = r0_[at(p.a)] + ur_[at(p.a)], ya = z0_[at(p.a)] + uz_[at(p.a)];
    const double tr = r0_[at(p.b)] + ur_[at(p.b)] - xa, tz = z0_[at(p.b)] + uz_[at(p.b)] - ya;
    const double len2 = tr * tr + tz * tz;
    p.xi = ((xs - xa) * tr + (ys - ya) * tz) / len2;
    const double inv = 1.0 / std::sqrt(len2);
    p.nr = sign * tz * inv;
    p.nz = -sign * tr * inv;
    p.gap = (xs - xa) * p.nr + (ys - ya) * p.nz;
    // A tilted segment can project the node onto its neighbour.
    if (p.xi < 0.0 && seg > 0)
      --seg;
    else if (p.xi > 1.0 && seg + 2 < nm)
      ++seg;
    else
      break;
  }
  p.xi = std::clamp(p.xi, 0.0, 1.0);
  return true;
}

void ExplicitSolver::computePenaltyForces() {
  const double invDt2 = 1.0 / (dt_ * dt_);
  for (const SurfacePass& pass : passes_) {
    const Body& sb = bodies_[at(pass.slave)];
    const Body& mb = bodies_[at(pass.master)];
    for (std::size_t k = 0; k < mb.surface.size(); ++k)
      chainR_[k] = r0_[at(mb.surface[k])] + ur_[at(mb.surface[k])];
    for (int s : sb.surface) {
      Projection p;
      if (!project(mb, r0_[at(s)] + ur_[at(s)], z0_[at(s)] + uz_[at(s)], p) || p.gap >= 0.0) continue;
      const double mm = (1.0 - p.xi) * mass_[at(p.a)] + p.xi * mass_[at(p.b)];
      const double ms = mass_[at(s)];
      const double kp = options_.penaltyScale * ms * mm / (ms + mm) * invDt2;
      const double fn = -kp * p.gap;
      maxPenetration_ = std::max(maxPenetration_, -p.gap);
      const double fr = fn * p.nr, fz = fn * p.nz;
      fr_[at(s)] += fr;
      fz_[at(s)] += fz;
      fr_[at(p.a)] -= (1.0 - p.xi) * fr;
      fz_[at(p.a)] -= (1.0 - p.xi) * fz;
      fr_[at(p.b)] -= p.xi * fr;
      fz_[at(p.b)] -= p.xi * fz;
      contactForce_[at(pass.slave)] += fz;
      contactForce_[at(pass.master)] -= fz;
      hits_.push_back({s, p.a, p.b, fr, fz, p.xi});
    }
  }
}

void ExplicitSolver::applySurfaceConstraints() {
  // Forward-increment constraint: with v the predicted v^(n+1/2), find forces F_c >= 0 (slave s pushed along
  // the master normal n, master nodes a, b pulled back by their shape functions) so that every gap at
  // t^(n+1) is >= 0 and F_c g_c = 0. Geometry (xi, n) from t^n, gaps from x^n + dt v. Projected Gauss-Seidel;
  // the pairs couple only through shared master nodes, so a few sweeps suffice.
  const double dt = dt_;
  constraints_.clear();
  const auto gapOf = [&](const Constraint& c) {
    const auto x = [&](int n) { return r0_[at(n)] + ur_[at(n)] + dt * vr_[at(n)]; };
    const auto y = [&](int n) { return z0_[at(n)] + uz_[at(n)] + dt * vz_[at(n)]; };
    const double xm = (1.0 - c.xi) * x(c.a) + c.xi * x(c.b);
    const double ym = (1.0 - c.xi) * y(c.a) + c.xi * y(c.b);
    return (x(c.s) - xm) * c.nr + (y(c.s) - ym) * c.nz;
  };
  double worst = 0.0;
  for (const SurfacePass& pass : passes_) {
    const Body& sb = bodies_[at(pass.slave)];
    const Body& mb = bodies_[at(pass.master)];
    for (std::size_t k = 0; k < mb.surface.size(); ++k)
      chainR_[k] = r0_[at(mb.surface[k])] + ur_[at(mb.surface[k])];
    for (int s : sb.surface) {
      Projection p;
      if (!project(mb, r0_[at(s)] + ur_[at(s)], z0_[at(s)] + uz_[at(s)], p)) continue;
      Constraint c{s, p.a, p.b, pass.slave, pass.master, p.xi, p.nr, p.nz, 0.0, 0.0};
      const double g = gapOf(c);
      // Candidates: pairs that would close within this step or are within a segment length of doing so
      // (the correction of a neighbour can pull a master segment towards them).
      if (g > std::abs(r0_[at(p.b)] - r0_[at(p.a)])) continue;
      c.w =
          dt * dt *
          (1.0 / mass_[at(s)] + (1.0 - p.xi) * (1.0 - p.xi) / mass_[at(p.a)] + p.xi * p.xi / mass_[at(p.b)]);
      constraints_.push_back(c);
      worst = std::max(worst, -g);
    }
  }
  if (worst <= 0.0) return; // nothing closes this step
  // Converged when no sweep moves a gap by more than a millionth of the finest surface segment (15 pm for
  // the paper's mesh): far below any indentation, far above round-off of the coordinates.
  const double tol = std::max(1e-8 * worst, gapTolerance_);
  for (int sweep = 0; sweep < 200; ++sweep) {
    double change = 0.0;
    for (Constraint& c : constraints_) {
      const double g = gapOf(c);
      const double f = std::max(0.0, c.force - g / c.w);
      const double df = f - c.force;
      if (df == 0.0) continue;
      c.force = f;
      change = std::max(change, std::abs(df) * c.w);
      const double ir = dt * df * c.nr, iz = dt * df * c.nz; // impulse dt dF along n
      vr_[at(c.s)] += ir / mass_[at(c.s)] * freeR_[at(c.s)];
      vz_[at(c.s)] += iz / mass_[at(c.s)] * freeZ_[at(c.s)];
      vr_[at(c.a)] -= (1.0 - c.xi) * ir / mass_[at(c.a)] * freeR_[at(c.a)];
      vz_[at(c.a)] -= (1.0 - c.xi) * iz / mass_[at(c.a)] * freeZ_[at(c.a)];
      vr_[at(c.b)] -= c.xi * ir / mass_[at(c.b)] * freeR_[at(c.b)];
      vz_[at(c.b)] -= c.xi * iz / mass_[at(c.b)] * freeZ_[at(c.b)];
    }
    if (change <= tol) break;
  }
  for (const Constraint& c : constraints_) {
    maxPenetration_ = std::max(maxPenetration_, -gapOf(c));
    if (c.force <= 0.0) continue;
    const double fr = c.force * c.nr, fz = c.force * c.nz;
    contactForce_[at(c.slaveBody)] += fz;
    contactForce_[at(c.masterBody)] -= fz;
    hits_.push_back({c.s, c.a, c.b, fr, fz, c.xi});
  }
}

void ExplicitSolver::applyPlanes() {
  // Kinematic constraint (8.5 b): a node that would cross the plane lands on it; the implied force
  // m dv/dt is compressive by construction, and a node whose free motion leaves the plane is released.
  for (const Plane& plane : planes_) {
    const Body& body = bodies_[at(plane.body)];
    for (int n : body.surface) {
      const double z = z0_[at(n)] + uz_[at(n)];
      if (z + dt_ * vz_[at(n)] >= plane.z) continue;
      const double vc = (plane.z - z) / dt_;
      const double f = mass_[at(n)] * (vc - vz_[at(n)]) / dt_;
      vz_[at(n)] = vc;
      contactForce_[at(plane.body)] += f;
      hits_.push_back({n, -1, -1, 0.0, f, 0.0});
    }
  }
}

void ExplicitSolver::step() {
  if (!initialized_) throw InputError("FEA: call initialize() before step()");
  std::fill(fr_.begin(), fr_.end(), 0.0);
  std::fill(fz_.begin(), fz_.end(), 0.0);
  std::fill(contactForce_.begin(), contactForce_.end(), 0.0);
  hits_.clear();
  eHourglass_ = 0.0;
  for (const Body& body : bodies_) computeElementForces(body);
  if (options_.surfaceContact == SurfaceContactMethod::Penalty) computePenaltyForces();

  const std::size_t nn = mass_.size();
  const double dt = dt_;
  for (std::size_t i = 0; i < nn; ++i) {
    vrPrev_[i] = vr_[i];
    vzPrev_[i] = vz_[i];
    const double im = dt / mass_[i];
    vr_[i] = (vr_[i] + im * fr_[i]) * freeR_[i];
    vz_[i] = (vz_[i] + im * fz_[i]) * freeZ_[i];
  }
  applyPlanes();
  if (options_.surfaceContact == SurfaceContactMethod::Kinematic) applySurfaceConstraints();

  // Kinetic energy at step n from v^n = (v^(n-1/2) + v^(n+1/2))/2, then u^(n+1) = u^n + dt v^(n+1/2).
  double ek = 0.0;
  for (std::size_t i = 0; i < nn; ++i) {
    const double vr = 0.5 * (vrPrev_[i] + vr_[i]);
    const double vz = 0.5 * (vzPrev_[i] + vz_[i]);
    ek += mass_[i] * (vr * vr + vz * vz);
    ur_[i] += dt * vr_[i];
    uz_[i] += dt * vz_[i];
  }
  eKinetic_ = 0.5 * ek;
  // Contact work f^n . (u^(n+1) - u^(n-1))/2 = dt f^n . v^n.
  const auto vmid = [&](int n, double& vr, double& vz) {
    vr = 0.5 * (vrPrev_[at(n)] + vr_[at(n)]);
    vz = 0.5 * (vzPrev_[at(n)] + vz_[at(n)]);
  };
  for (const Hit& h : hits_) {
    double vr, vz;
    vmid(h.s, vr, vz);
    double p = h.fr * vr + h.fz * vz;
    if (h.a >= 0) {
      vmid(h.a, vr, vz);
      p -= (1.0 - h.xi) * (h.fr * vr + h.fz * vz);
      vmid(h.b, vr, vz);
      p -= h.xi * (h.fr * vr + h.fz * vz);
    }
    wContact_ += dt * p;
  }
  time_ += dt;
  ++steps_;

  energy_.kinetic = kTwoPi * eKinetic_;
  energy_.internal = kTwoPi * wInternal_;
  energy_.plastic = kTwoPi * wPlastic_;
  energy_.hourglass = kTwoPi * eHourglass_;
  energy_.contactWork = kTwoPi * wContact_;
  if (!std::isfinite(eKinetic_) || std::abs(energy_.balanceError()) > 0.5)
    throw NumericalError("FEA diverged at step " + std::to_string(steps_) + " (t = " + std::to_string(time_) +
                         " s): energy balance error " + std::to_string(energy_.balanceError()) +
                         "; try a smaller time-step factor or a larger hourglass coefficient");
}

double ExplicitSolver::contactForce(int body) const {
  return kTwoPi * contactForce_.at(at(body));
}

double ExplicitSolver::bodyMass(int body) const {
  const Body& b = bodies_.at(at(body));
  double m = 0.0;
  for (int i = b.nodeBegin; i < b.nodeEnd; ++i) m += mass_[at(i)];
  return kTwoPi * m;
}

double ExplicitSolver::meanVelocityZ(int body) const {
  const Body& b = bodies_.at(at(body));
  double p = 0.0, m = 0.0;
  for (int i = b.nodeBegin; i < b.nodeEnd; ++i) {
    p += mass_[at(i)] * 0.5 * (vzPrev_[at(i)] + vz_[at(i)]);
    m += mass_[at(i)];
  }
  return p / m;
}

double ExplicitSolver::kineticEnergy(int body) const {
  const Body& b = bodies_.at(at(body));
  double e = 0.0;
  for (int i = b.nodeBegin; i < b.nodeEnd; ++i) {
    const double vr = 0.5 * (vrPrev_[at(i)] + vr_[at(i)]);
    const double vz = 0.5 * (vzPrev_[at(i)] + vz_[at(i)]);
    e += 0.5 * mass_[at(i)] * (vr * vr + vz * vz);
  }
  return kTwoPi * e;
}

double ExplicitSolver::nodeVelocityZ(int body, int localNode) const {
  const int n = bodies_.at(at(body)).nodeBegin + localNode;
  return 0.5 * (vzPrev_.at(at(n)) + vz_.at(at(n)));
}

int ExplicitSolver::centreNode(int body) const {
  const Body& b = bodies_.at(at(body));
  return b.centre >= 0 ? b.centre - b.nodeBegin : -1;
}

double ExplicitSolver::maxPlasticStrain(int body) const {
  const Body& b = bodies_.at(at(body));
  double p = 0.0;
  for (int e = b.elemBegin; e < b.elemEnd; ++e) p = std::max(p, eqps_[at(e)]);
  return p;
}

} // namespace pdamp
