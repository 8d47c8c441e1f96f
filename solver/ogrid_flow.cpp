#include "ogrid_flow.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wap {

namespace {
Vec2 rotate(double angle, Vec2 v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
Vec2 unrotate(double angle, Vec2 v) {
  return rotate(-angle, v);
}
// d(omega)/d(index) by third-order upwinding (uniform index spacing).
inline double upwind3(double speed, double m2, double m1, double c, double p1, double p2) {
  return speed > 0 ? (m2 - 6.0 * m1 + 3.0 * c + 2.0 * p1) / 6.0
                   : (-2.0 * m1 - 3.0 * c + 6.0 * p1 - p2) / 6.0;
}
} // namespace

double ogrid_stable_dt(const OGrid& g, double nu, double u_max, double cfl, bool implicit_across) {
  double rate = 0.0; // largest convective rate (1 / time) and diffusion rate
  double diff = 0.0;
  const double de = g.d_eta();
  for (int j = 0; j <= g.m(); ++j)
    for (int i = 0; i < g.n(); ++i) {
      const int k = i + g.n() * j;
      const double h = std::sqrt(g.h2(k));
      rate = std::max(rate, u_max / (h * de));
      double d = 4.0 * nu / (g.h2(k) * de * de);
      if (j > 0 && j < g.m()) {
        const double across = nu * (g.lower(j) + g.upper(j)) / g.h2(k);
        // Explicit: AB2's limit. Crank-Nicolson with the previous step's wall vorticity is
        // stable only while nu dt / dn^2 stays below about 1 at the wall (measured: 0.77
        // ran, 1.36 and 1.5 diverged within ten steps), so it keeps a milder limit.
        d += implicit_across ? (j == 1 ? 0.8 * across : 0.0) : 2.0 * across;
      }
      diff = std::max(diff, d);
    }
  return std::min(cfl / rate, 0.8 / diff);
}

OGridFlow::OGridFlow(const OGridSpec& spec, OGridFlowParams params, const Pose& initial)
    : grid_(spec), params_(std::move(params)), poisson_(grid_) {
  if (!(params_.nu > 0) || !(params_.dt > 0))
    throw std::invalid_argument("O-grid flow: nu and dt must be positive");
  const int nodes = grid_.nodes(), n = grid_.n(), m = grid_.m();
  omega_.assign(nodes, 0.0);
  psi_.assign(nodes, 0.0);
  r_.assign(nodes, 0.0);
  r_old_.assign(nodes, 0.0);
  work_.assign(nodes, 0.0);
  tri_c_.assign(nodes, 0.0);
  tri_d_.assign(nodes, 0.0);
  outflow_.assign(n, 0);
  s1_ = grid_.xi(1) - grid_.xi(0);
  s2_ = grid_.xi(2) - grid_.xi(0);
  d0_ = -(s1_ + s2_) / (s1_ * s2_);
  d1_ = s2_ / (s1_ * (s2_ - s1_));
  d2_ = -s1_ / (s2_ * (s2_ - s1_));
  // The harmonic function that is 1 on the wall and 0 at the far field, and the wall
  // vorticity it carries per unit psi_b.
  phi_.assign(nodes, 0.0);
  for (int i = 0; i < n; ++i)
    phi_[i] = 1.0;
  poisson_.solve(phi_);
  q_.assign(n, 0.0);
  for (int i = 0; i < n; ++i)
    q_[i] = -wall_curvature(1.0, phi_[i + n]) / grid_.h2(i);
  (void)m;
  pose_ = initial;
  solve_streamfunction(initial, 0.0);
}

double OGridFlow::wall_curvature(double p0, double p1) const {
  // d2 psi / dxi2 at the wall by Thom's formula (psi = p0 + alpha s^2: zero slope, no slip).
  // Locally first order but globally second order for the vorticity (Hou & Wetton 1992);
  // the second-order cubic through two lines (Wilkes, Briley) was tried and is unstable with
  // this explicit step at the wall spacings needed here (an antisymmetric mode grew 6 % per
  // step on a fixed symmetric foil).
  return 2.0 * (p1 - p0) / (s1_ * s1_);
}

double OGridFlow::wall_acceleration_t(int i, const Pose& pose) const {
  const Vec2 X = grid_.position(i);
  const Vec2 ap = unrotate(pose.angle, pose.acceleration);
  const double w2 = pose.omega * pose.omega;
  const Vec2 a{ap.x - pose.alpha * X.y - w2 * X.x, ap.y + pose.alpha * X.x - w2 * X.y};
  return dot(a, grid_.e_eta(i));
}

void OGridFlow::solve_streamfunction(const Pose& pose, double t) {
  const int n = grid_.n(), m = grid_.m();
  const double Om = pose.omega;
  const Vec2 W = unrotate(pose.angle, params_.freestream(t) - pose.velocity);
  for (int i = 0; i < n; ++i) {
    psi_[i] = 0.0;
    const int k = i + n * m;
    const Vec2 X = grid_.position(k);
    psi_[k] = W.x * X.y - W.y * X.x + 0.5 * Om * (X.x * X.x + X.y * X.y);
  }
  for (int k = n; k < n * m; ++k)
    psi_[k] = -grid_.h2(k) * (omega_[k] - 2.0 * Om);
  poisson_.solve(psi_);
  // psi = psi_A + psi_b phi; choose psi_b so that the wall's vorticity flux balances the
  // circulation of the wall's acceleration (single-valued pressure).
  double S = 0.0, T = 0.0, Q = 0.0;
  for (int i = 0; i < n; ++i) {
    const double w0 = -wall_curvature(0.0, psi_[i + n]) / grid_.h2(i) + 2.0 * Om;
    omega_[i] = w0;
    S += d0_ * w0 + d1_ * omega_[i + n] + d2_ * omega_[i + 2 * n];
    T += std::sqrt(grid_.h2(i)) * wall_acceleration_t(i, pose) / params_.nu;
    Q += q_[i];
  }
  psi_b_ = (T - S) / (d0_ * Q);
  for (int k = 0; k < grid_.nodes(); ++k)
    psi_[k] += psi_b_ * phi_[k];
  for (int i = 0; i < n; ++i)
    omega_[i] += psi_b_ * q_[i];
}

double OGridFlow::rhs(std::vector<double>& r) const {
  const int n = grid_.n(), m = grid_.m();
  const double de = grid_.d_eta(), ide2 = 1.0 / (de * de), nu = params_.nu;
  const bool explicit_across = !params_.implicit_across;
  double cfl = 0.0;
#pragma omp parallel for reduction(max : cfl) schedule(static)
  for (int j = 1; j < m; ++j) {
    const double lo = grid_.lower(j), di = grid_.diag(j), up = grid_.upper(j);
    const double inv_dxi = 1.0 / grid_.dxi_dj(j);
    const double* w = omega_.data() + static_cast<std::size_t>(n) * j;
    const double* p = psi_.data() + static_cast<std::size_t>(n) * j;
    for (int i = 0; i < n; ++i) {
      const int ip = i + 1 == n ? 0 : i + 1, im = i == 0 ? n - 1 : i - 1;
      const int ip2 = ip + 1 == n ? 0 : ip + 1, im2 = im == 0 ? n - 1 : im - 1;
      const int k = i + n * j;
      const double ih2 = 1.0 / grid_.h2(k);
      const double psi_eta = (p[ip] - p[im]) / (2.0 * de);
      const double psi_j = 0.5 * (p[i + n] - p[i - n]);
      const double Uz = psi_eta * ih2 * inv_dxi;       // d(index j)/dt
      const double Ue = -psi_j * ih2 * inv_dxi;        // d(eta)/dt
      double dz;
      if (j == 1 && Uz > 0)
        dz = 0.5 * (w[i + n] - w[i - n]);
      else if (j == m - 1 && Uz < 0)
        dz = w[i + n] - w[i];
      else
        dz = upwind3(Uz, j >= 2 ? w[i - 2 * n] : 0.0, w[i - n], w[i], w[i + n],
                     j <= m - 2 ? w[i + 2 * n] : 0.0);
      const double de_w = upwind3(Ue, w[im2], w[im], w[i], w[ip], w[ip2]) / de;
      double diffusion = (w[ip] - 2.0 * w[i] + w[im]) * ide2;
      if (explicit_across)
        diffusion += lo * w[i - n] + di * w[i] + up * w[i + n];
      r[k] = -(Uz * dz + Ue * de_w) + nu * ih2 * diffusion;
      cfl = std::max(cfl, std::abs(Uz) + std::abs(Ue) / de);
    }
  }
  return cfl * params_.dt;
}

StepStats OGridFlow::step(const Pose& pose) {
  const StepStats st = advance();
  set_pose(pose);
  return st;
}

void OGridFlow::set_pose(const Pose& pose) {
  pose_ = pose;
  solve_streamfunction(pose, t_);
}

StepStats OGridFlow::advance() {
  const int n = grid_.n(), m = grid_.m();
  const double dt = params_.dt, nu = params_.nu;
  StepStats st;
  st.cfl = rhs(r_);
  if (!(st.cfl <= params_.max_cfl))
    throw DivergenceError("O-grid: CFL " + std::to_string(st.cfl) + " at t = " +
                          std::to_string(t_));
  const double ca = have_old_ ? 1.5 : 1.0, cb = have_old_ ? -0.5 : 0.0;
  // The far-field line: zero where the relative flow enters, zero gradient where it leaves
  // (the sign of d(psi)/d(eta) there is the sign of the outward velocity).
  double* far = omega_.data() + static_cast<std::size_t>(n) * m;
  const double* far_psi = psi_.data() + static_cast<std::size_t>(n) * m;
  for (int i = 0; i < n; ++i) {
    const int ip = i + 1 == n ? 0 : i + 1, im = i == 0 ? n - 1 : i - 1;
    outflow_[i] = far_psi[ip] - far_psi[im] > 0;
    far[i] = outflow_[i] ? omega_[i + n * (m - 1)] : 0.0;
  }
  if (!params_.implicit_across) {
    for (int k = n; k < n * m; ++k)
      omega_[k] += dt * (ca * r_[k] + cb * r_old_[k]);
  } else {
    // (1 - dt/2 nu/h^2 D) omega^{n+1} = omega^n + dt AB2 + dt/2 nu/h^2 D omega^n, D the
    // second difference across; the wall and far-field values are those of step n.
    for (int j = 1; j < m; ++j) {
      const double lo = grid_.lower(j), di = grid_.diag(j), up = grid_.upper(j);
      for (int i = 0; i < n; ++i) {
        const int k = i + n * j;
        const double beta = 0.5 * dt * nu / grid_.h2(k);
        double rhs = omega_[k] + dt * (ca * r_[k] + cb * r_old_[k]) +
                     beta * (lo * omega_[k - n] + di * omega_[k] + up * omega_[k + n]);
        const double a = -beta * lo, b = 1.0 - beta * di, c = -beta * up;
        if (j == 1)
          rhs -= a * omega_[k - n];
        if (j == m - 1)
          rhs -= c * omega_[k + n];
        const double cprev = j == 1 ? 0.0 : tri_c_[k - n];
        const double dprev = j == 1 ? 0.0 : tri_d_[k - n];
        const double denom = b - a * cprev;
        tri_c_[k] = c / denom;
        tri_d_[k] = (rhs - a * dprev) / denom;
      }
    }
    for (int i = 0; i < n; ++i)
      omega_[i + n * (m - 1)] = tri_d_[i + n * (m - 1)];
    for (int j = m - 2; j >= 1; --j)
      for (int i = 0; i < n; ++i) {
        const int k = i + n * j;
        omega_[k] = tri_d_[k] - tri_c_[k] * omega_[k + n];
      }
  }
  for (int i = 0; i < n; ++i)
    if (outflow_[i])
      far[i] = omega_[i + n * (m - 1)];
  std::swap(r_, r_old_);
  have_old_ = true;
  t_ += dt;
  ++n_;
  return st;
}

Forces OGridFlow::forces() const {
  const int n = grid_.n();
  const double de = grid_.d_eta(), nu = params_.nu, Om = pose_.omega;
  Vec2 fp, fv;
  double moment = 0.0, p = 0.0, g_prev = 0.0;
  // Wall pressure from dp/deta = -h a_wall . e_eta + nu d(omega)/dxi (trapezoid, p_0 = 0; a
  // constant does not change the force on a closed body).
  for (int i = 0; i <= n; ++i) {
    const int k = i % n;
    const double h = std::sqrt(grid_.h2(k));
    const double w_xi = d0_ * omega_[k] + d1_ * omega_[k + n] + d2_ * omega_[k + 2 * n];
    const double g = -h * wall_acceleration_t(k, pose_) + nu * w_xi;
    if (i > 0)
      p += 0.5 * de * (g_prev + g);
    g_prev = g;
    if (i == n)
      break;
    const Vec2 X = grid_.position(k), en = grid_.e_xi(k), et = grid_.e_eta(k);
    const double ds = h * de;
    const Vec2 pres = (-p * ds) * en;
    const Vec2 visc = (nu * (omega_[k] - 2.0 * Om) * ds) * et;
    fp = fp + pres;
    fv = fv + visc;
    moment += cross(X, pres + visc);
  }
  Forces f;
  f.pressure_force = rotate(pose_.angle, fp);
  f.viscous_force = rotate(pose_.angle, fv);
  f.force = f.pressure_force + f.viscous_force;
  f.moment = moment;
  return f;
}

bool OGridFlow::sample(Vec2 X, Vec2& w, double& omega) const {
  const OGridSpec& s = grid_.spec();
  const std::complex<double> z((X.x - s.centre.x) / grid_.focal(), X.y / grid_.focal());
  const std::complex<double> zeta = std::acosh(z);
  double xi = std::abs(zeta.real());
  double eta = zeta.real() >= 0 ? zeta.imag() : -zeta.imag();
  const double two_pi = 2.0 * std::numbers::pi;
  eta = std::fmod(eta + two_pi, two_pi);
  const int n = grid_.n(), m = grid_.m();
  if (xi < grid_.xi(0) || xi > grid_.xi(m))
    return false;
  int j = 0;
  {
    int lo = 0, hi = m;
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      (grid_.xi(mid) <= xi ? lo : hi) = mid;
    }
    j = std::min(lo, m - 1);
  }
  const double fj = (xi - grid_.xi(j)) / (grid_.xi(j + 1) - grid_.xi(j));
  const double ei = eta / grid_.d_eta();
  const int i0 = static_cast<int>(ei) % n, i1 = (i0 + 1) % n;
  const double fi = ei - std::floor(ei);
  auto node_velocity = [&](int i, int jj) {
    const int k = i + n * jj;
    const int ip = (i + 1) % n, im = (i + n - 1) % n;
    const double h = std::sqrt(grid_.h2(k));
    const double psi_eta = (psi_[ip + n * jj] - psi_[im + n * jj]) / (2.0 * grid_.d_eta());
    double psi_xi;
    if (jj == 0)
      psi_xi = 0.0;
    else if (jj == m)
      psi_xi = (psi_[k] - psi_[k - n]) / (grid_.xi(m) - grid_.xi(m - 1));
    else
      psi_xi = (psi_[k + n] - psi_[k - n]) / (grid_.xi(jj + 1) - grid_.xi(jj - 1));
    return (psi_eta / h) * grid_.e_xi(k) + (-psi_xi / h) * grid_.e_eta(k);
  };
  const double c00 = (1 - fi) * (1 - fj), c10 = fi * (1 - fj), c01 = (1 - fi) * fj, c11 = fi * fj;
  w = c00 * node_velocity(i0, j) + c10 * node_velocity(i1, j) + c01 * node_velocity(i0, j + 1) +
      c11 * node_velocity(i1, j + 1);
  omega = c00 * omega_[i0 + n * j] + c10 * omega_[i1 + n * j] + c01 * omega_[i0 + n * (j + 1)] +
          c11 * omega_[i1 + n * (j + 1)];
  return true;
}

void OGridFlow::save(std::vector<double>& out) const {
  const std::size_t nodes = omega_.size();
  out.resize(3 * nodes + 16);
  std::copy(omega_.begin(), omega_.end(), out.begin());
  std::copy(psi_.begin(), psi_.end(), out.begin() + nodes);
  std::copy(r_old_.begin(), r_old_.end(), out.begin() + 2 * nodes);
  double* h = out.data() + 3 * nodes;
  const double head[16] = {psi_b_,
                           t_,
                           static_cast<double>(n_),
                           have_old_ ? 1.0 : 0.0,
                           pose_.position.x,
                           pose_.position.y,
                           pose_.angle,
                           pose_.velocity.x,
                           pose_.velocity.y,
                           pose_.omega,
                           pose_.acceleration.x,
                           pose_.acceleration.y,
                           pose_.alpha,
                           static_cast<double>(nodes),
                           0.0,
                           0.0};
  std::copy(head, head + 16, h);
}

void OGridFlow::load(const std::vector<double>& in) {
  const std::size_t nodes = omega_.size();
  if (in.size() != 3 * nodes + 16 || in[3 * nodes + 13] != static_cast<double>(nodes))
    throw std::invalid_argument("O-grid state: size does not match this grid");
  std::copy(in.begin(), in.begin() + nodes, omega_.begin());
  std::copy(in.begin() + nodes, in.begin() + 2 * nodes, psi_.begin());
  std::copy(in.begin() + 2 * nodes, in.begin() + 3 * nodes, r_old_.begin());
  const double* h = in.data() + 3 * nodes;
  psi_b_ = h[0];
  t_ = h[1];
  n_ = static_cast<long long>(h[2]);
  have_old_ = h[3] != 0.0;
  pose_.position = {h[4], h[5]};
  pose_.angle = h[6];
  pose_.velocity = {h[7], h[8]};
  pose_.omega = h[9];
  pose_.acceleration = {h[10], h[11]};
  pose_.alpha = h[12];
}

} // namespace wap
