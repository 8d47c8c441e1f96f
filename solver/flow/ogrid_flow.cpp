#include "ogrid_flow.h"

#include "simd_dispatch.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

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
struct Upwind3 {
  double operator()(double speed, double m2, double m1, double c, double p1, double p2) const {
    return speed > 0 ? (m2 - 6.0 * m1 + 3.0 * c + 2.0 * p1) / 6.0
                     : (-2.0 * m1 - 3.0 * c + 6.0 * p1 - p2) / 6.0;
  }
};
// The same by second-order upwinding.
struct Upwind2 {
  double operator()(double speed, double m2, double m1, double c, double p1, double p2) const {
    return speed > 0 ? 0.5 * (3.0 * c - 4.0 * m1 + m2) : 0.5 * (-3.0 * c + 4.0 * p1 - p2);
  }
};
// The flux form's face values between c and p1, upwinded by the sign of the flux through the
// face: the differences of consecutive faces are the stencils above when the flux is uniform.
struct Face3 {
  // (both values, then a select: a branch would keep the loops from vectorizing)
  double operator()(double flux, double m1, double c, double p1, double p2) const {
    const double pos = (-m1 + 5.0 * c + 2.0 * p1) / 6.0, neg = (2.0 * c + 5.0 * p1 - p2) / 6.0;
    return flux > 0 ? pos : neg;
  }
};
struct Face2 {
  double operator()(double flux, double m1, double c, double p1, double p2) const {
    const double pos = 0.5 * (3.0 * c - m1), neg = 0.5 * (3.0 * p1 - p2);
    return flux > 0 ? pos : neg;
  }
};
// Face3 with Koren's limiter: the same third-order value where omega is smooth and monotone
// across the stencil, bounded by the two neighbours of the face where it is not (no new
// extremum is made: at a local extremum of the upwind cell, first-order upwinding). The
// unlimited scheme is dispersive, and in a thin shear layer a few cells thick its overshoots
// are vorticity of the wrong sign next to the layer; the limiter removes them at the price of
// clipping real peaks by a cell's worth.
struct FaceKoren {
  static double limited(double up2, double up, double down) {
    // value = up + phi(r) (up - up2) / 2, r = (down - up) / (up - up2),
    // phi = max(0, min(2 r, (1 + 2 r) / 3, 2)) (Koren 1993), written without the division
    // At an extremum (d_up d_down <= 0) the value is `up`: a select, not a branch, because
    // in the far field, where omega is round-off, the sign of d_up d_down is a coin toss.
    const double d_up = up - up2, d_down = down - up;
    const double half = d_up * d_down > 0.0 ? 0.5 : 0.0;
    const double a = std::abs(d_up), b = std::abs(d_down);
    const double slope = std::min(std::min(2.0 * b, (a + 2.0 * b) / 3.0), 2.0 * a);
    return up + half * std::copysign(slope, d_up);
  }
  // (the upwind stencil chosen first, then limited once: half the work of limiting both)
  double operator()(double flux, double m1, double c, double p1, double p2) const {
    const bool pos = flux > 0;
    return limited(pos ? m1 : p2, pos ? c : p1, pos ? p1 : c);
  }
};
} // namespace

double ogrid_stable_dt(const OGrid& g, double nu, double u_max, double cfl) {
  // Advection (both directions, AB2) and the diffusion along the wall are explicit; the
  // diffusion across is implicit with the wall vorticity solved with it, so it sets no limit.
  double rate = 0.0, diff = 0.0;
  const double de = g.d_eta();
  for (int j = 0; j <= g.m(); ++j)
    for (int i = 0; i < g.n(); ++i) {
      const int k = i + g.n() * j;
      rate = std::max(rate, u_max / (std::sqrt(g.h2(k)) * de));
      diff = std::max(diff, 4.0 * nu / (g.h2(k) * de * de));
    }
  return std::min(cfl / rate, 0.8 / diff);
}

double ogrid_ab2_cfl_limit(int advection_order) {
  // From a scan of the AB2 amplification factor over the symbols of the two stencils below
  // (wavenumbers 0..pi in both directions, every split of the CFL number between them).
  // The limited scheme is the third-order one where omega is smooth and first-order
  // upwinding at extrema; the lower of the two limits (0.58, 0.5) holds for both. Being
  // nonlinear it has no symbol; run as written here on periodic advection
  // (scripts/koren3_ab2_limit.py) it makes no new extrema up to CFL 0.40 (1D) / 0.45 (2D),
  // overshoots at 0.50 and blows up at 0.55: 0.5 is its limit, not only a bound.
  if (advection_order == kOGridKoren)
    return 0.5;
  return advection_order == 2 ? 0.25 : 0.58;
}

double ogrid_ab2_cfl_limit(const OGridFlowParams& p) {
  return std::min(ogrid_ab2_cfl_limit(p.advection_across), ogrid_ab2_cfl_limit(p.advection_along));
}

const std::vector<std::string>& ogrid_upwind_names() {
  static const std::vector<std::string> names = {"koren3", "upwind3", "upwind2"};
  return names;
}

const std::vector<std::string>& ogrid_form_names() {
  static const std::vector<std::string> names = {"flux", "advective"};
  return names;
}

int ogrid_upwind_order(const std::string& name) {
  if (name == "upwind3")
    return 3;
  if (name == "upwind2")
    return 2;
  if (name == "koren3")
    return kOGridKoren;
  throw std::invalid_argument("O-grid: unknown upwinding '" + name +
                              "' (upwind3, upwind2, koren3)");
}

std::string ogrid_upwind_name(int order) {
  if (order == 2)
    return "upwind2";
  if (order == 3)
    return "upwind3";
  if (order == kOGridKoren)
    return "koren3";
  throw std::invalid_argument("O-grid: the advection codes are 2, 3 and " +
                              std::to_string(kOGridKoren) + " (koren3)");
}

std::string ogrid_scheme_conflict(const std::string& across, const std::string& along,
                                  const std::string& form) {
  const std::string koren = ogrid_upwind_name(kOGridKoren);
  if ((across == koren || along == koren) && form != ogrid_form_name(OGridAdvectionForm::flux))
    return " must be \"flux\" with koren3 (it limits the flux form's face values); koren3 is "
           "the default advection, so the advective form also needs the advection set to "
           "\"upwind3\" or \"upwind2\"";
  return "";
}

OGridAdvectionForm ogrid_advection_form(const std::string& name) {
  if (name == "flux")
    return OGridAdvectionForm::flux;
  if (name == "advective")
    return OGridAdvectionForm::advective;
  throw std::invalid_argument("O-grid: unknown advection form '" + name + "' (flux, advective)");
}

std::string ogrid_form_name(OGridAdvectionForm form) {
  return form == OGridAdvectionForm::flux ? "flux" : "advective";
}

std::string ogrid_default_upwind_name() {
  const OGridFlowParams defaults;
  // Both directions share one default; a reader that sets both from one key relies on it.
  if (defaults.advection_across != defaults.advection_along)
    throw std::logic_error("OGridFlowParams: the two directions' default schemes differ");
  return ogrid_upwind_name(defaults.advection_across);
}

std::string ogrid_default_form_name() {
  return ogrid_form_name(OGridFlowParams{}.advection_form);
}

std::string ogrid_advection_name(const OGridFlowParams& p) {
  const auto name = ogrid_upwind_name;
  const std::string form = p.advection_form == OGridAdvectionForm::flux ? " flux" : "";
  if (p.advection_across == p.advection_along)
    return name(p.advection_across) + form;
  return name(p.advection_across) + "-across/" + name(p.advection_along) + "-along" + form;
}

OGridFlow::OGridFlow(const OGridSpec& spec, OGridFlowParams params, const Pose& initial)
    : grid_(spec), params_(std::move(params)), poisson_(grid_) {
  if (!(params_.nu > 0) || !(params_.dt > 0))
    throw std::invalid_argument("O-grid flow: nu and dt must be positive");
  for (int order : {params_.advection_across, params_.advection_along}) {
    if (order != 2 && order != 3 && order != kOGridKoren)
      throw std::invalid_argument("O-grid flow: the advection codes must be 2, 3 or " +
                                  std::to_string(kOGridKoren));
    if (order == kOGridKoren && params_.advection_form != OGridAdvectionForm::flux)
      throw std::invalid_argument(
          "O-grid flow: koren3 limits face values, so it needs the flux form");
  }
  substep_cfl_ = std::min(params_.target_cfl, 0.7 * ogrid_ab2_cfl_limit(params_));
  const int nodes = grid_.nodes(), n = grid_.n();
  omega_.assign(nodes, 0.0);
  omega_p_.assign(nodes, 0.0);
  psi_.assign(nodes, 0.0);
  r_.assign(nodes, 0.0);
  r_old_.assign(nodes, 0.0);
  corner_.assign(static_cast<std::size_t>(n) * grid_.m(), 0.0);
  face_flux_.assign(static_cast<std::size_t>(n) * grid_.m(), 0.0);
  along_flux_.assign(static_cast<std::size_t>(n) * grid_.m(), 0.0);
  outflow_.assign(n, 0);
  s1_ = grid_.xi(1) - grid_.xi(0);
  s2_ = grid_.xi(2) - grid_.xi(0);
  d0_ = -(s1_ + s2_) / (s1_ * s2_);
  d1_ = s2_ / (s1_ * (s2_ - s1_));
  d2_ = -s1_ / (s2_ * (s2_ - s1_));
  // The wall vorticity from psi: -(c1 (psi_1 - psi_0) - c2 (psi_2 - psi_0)) / h^2, the wall
  // curvature of psi = psi_0 + alpha s^2 + beta s^3 (zero slope: no slip) through lines 1
  // and 2, second order. Kept as c1 and c2 / c1 for the scaled rows of the wall system.
  {
    const double D = s1_ * s1_ * s2_ * s2_ * (s2_ - s1_);
    wall_c1_ = 2.0 * s2_ * s2_ * s2_ / D;
    wall_c2_ = (2.0 * s1_ * s1_ * s1_ / D) / wall_c1_;
  }
  inv_h2_.resize(nodes);
  for (int k = 0; k < nodes; ++k)
    inv_h2_[k] = 1.0 / grid_.h2(k);
  wall_.resize(n);
  for (int i = 0; i < n; ++i)
    wall_[i] = {grid_.position(i), grid_.e_xi(i), grid_.e_eta(i), std::sqrt(grid_.h2(i))};
  // The harmonic function that is 1 on the wall and 0 at the far field.
  phi_.assign(nodes, 0.0);
  for (int i = 0; i < n; ++i)
    phi_[i] = 1.0;
  poisson_.solve(phi_);
  wall_rhs_.resize(n + 1);
  near_wall_.assign(2 * static_cast<std::size_t>(n), 0.0);
  dt_prev_ = params_.dt;
  pose_ = initial;
  start_impulsively(initial);
}

const OGridFlow::Implicit& OGridFlow::implicit(int count) {
  if (implicit_[count])
    return *implicit_[count];
  const int nodes = grid_.nodes(), n = grid_.n(), m = grid_.m();
  const double dt = params_.dt / count, nu = params_.nu;
  auto made = std::make_unique<Implicit>();
  Implicit& op = *made;
  // Crank-Nicolson across: (1 - beta D) w = rhs per line i, beta = dt nu / (2 h^2); its
  // Thomas factors, and G, the response of each line to a unit wall vorticity.
  op.tri_c.assign(nodes, 0.0);
  op.tri_inv.assign(nodes, 0.0);
  op.green.assign(nodes, 0.0);
  for (int j = 1; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = i + n * j;
      const double beta = 0.5 * dt * nu * inv_h2_[k];
      const double a = -beta * grid_.lower(j), b = 1.0 - beta * grid_.diag(j);
      const double c = -beta * grid_.upper(j);
      const double cprev = j == 1 ? 0.0 : op.tri_c[k - n];
      op.tri_inv[k] = 1.0 / (b - a * cprev);
      op.tri_c[k] = c * op.tri_inv[k];
      // forward sweep of the unit wall value (right-hand side -a on line 1 only)
      op.green[k] = ((j == 1 ? -a : 0.0) - a * (j == 1 ? 0.0 : op.green[k - n])) * op.tri_inv[k];
    }
  for (int j = m - 2; j >= 1; --j)
    for (int i = 0; i < n; ++i) {
      const int k = i + n * j;
      op.green[k] -= op.tri_c[k] * op.green[k + n];
    }
  for (int i = 0; i < n; ++i)
    op.green[i] = 1.0;
  // G decays away from the wall within a few diffusion lengths sqrt(nu dt); beyond the last
  // line where it exceeds 1e-17 of the wall value it is dropped (below round-off of w0).
  op.support = 1;
  for (int j = 1; j < m; ++j)
    for (int i = 0; i < n; ++i)
      if (std::abs(op.green[i + n * j]) > 1e-17)
        op.support = std::max(op.support, j);
  for (int j = op.support + 1; j < m; ++j)
    for (int i = 0; i < n; ++i)
      op.green[i + n * j] = 0.0;
  op.tail = poisson_.local_tail(op.support + 1);
  // The wall system: unknowns the wall vorticities and psi_b. Row i (divided by c1) is the
  // no-slip wall vorticity above,
  //   w0_i h_i^2 / c1 + (psi_1 - psi_b) - c2/c1 (psi_2 - psi_b) = 2 Omega h_i^2 / c1,
  // where psi_1, psi_2 depend on every w0_j through the streamfunction of w0_j G_j; row N is
  // the single-valued pressure, sum_i (d0 w0 + d1 w1 + d2 w2)_i = sum_i h_i a_wall,i . e_eta / nu.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 1, n + 1);
  std::vector<double> col(nodes);
  for (int jj = 0; jj < n; ++jj) {
    std::fill(col.begin(), col.end(), 0.0);
    for (int j = 1; j < m; ++j)
      col[jj + n * j] = -grid_.h2(jj + n * j) * op.green[jj + n * j];
    poisson_.solve(col);
    for (int i = 0; i < n; ++i)
      A(i, jj) = col[i + n] - wall_c2_ * col[i + 2 * n];
    A(n, jj) = d0_ + d1_ * op.green[jj + n] + d2_ * op.green[jj + 2 * n];
  }
  for (int i = 0; i < n; ++i) {
    A(i, i) += grid_.h2(i) / wall_c1_;
    A(i, n) = phi_[i + n] - 1.0 - wall_c2_ * (phi_[i + 2 * n] - 1.0);
  }
  op.wall_lu = Eigen::PartialPivLU<Eigen::MatrixXd>(A);
  implicit_[count] = std::move(made);
  return op;
}

double OGridFlow::wall_curvature(double p0, double p1) const {
  // d2 psi / dxi2 at the wall by Thom's formula (psi = p0 + alpha s^2: zero slope, no slip).
  // Locally first order but globally second order for the vorticity (Hou & Wetton 1992);
  // the second-order cubic through two lines (Wilkes, Briley) was tried and was unstable in
  // an explicit step (an antisymmetric mode grew 6 % per step on a fixed symmetric foil).
  return 2.0 * (p1 - p0) / (s1_ * s1_);
}

double OGridFlow::wall_acceleration_t(int i, const Pose& pose, Vec2 ap) const {
  const Vec2 X = wall_[i].position;
  const double w2 = pose.omega * pose.omega;
  const Vec2 a{ap.x - pose.alpha * X.y - w2 * X.x, ap.y + pose.alpha * X.x - w2 * X.y};
  return dot(a, wall_[i].tangent);
}

void OGridFlow::far_field_streamfunction(const Pose& pose, double t,
                                         std::vector<double>& psi) const {
  const int n = grid_.n(), m = grid_.m();
  const double Om = pose.omega;
  const Vec2 W = unrotate(pose.angle, params_.freestream(t) - pose.velocity);
  for (int i = 0; i < n; ++i) {
    const int k = i + n * m;
    const Vec2 X = grid_.position(k);
    psi[k] = W.x * X.y - W.y * X.x + 0.5 * Om * (X.x * X.x + X.y * X.y);
  }
}

double OGridFlow::wall_circulation_target(const Pose& pose) const {
  const Vec2 ap = unrotate(pose.angle, pose.acceleration);
  double T = 0.0;
  for (int i = 0; i < grid_.n(); ++i)
    T += wall_[i].h * wall_acceleration_t(i, pose, ap);
  return T / params_.nu;
}

void OGridFlow::streamfunction_with_zero_wall(const Pose& pose) {
  const int n = grid_.n(), m = grid_.m();
  for (int i = 0; i < n; ++i)
    psi_[i] = 0.0;
  far_field_streamfunction(pose, t_, psi_);
  for (int k = n; k < n * m; ++k)
    psi_[k] = -grid_.h2(k) * (omega_[k] - 2.0 * pose.omega);
  poisson_.solve(psi_);
}

void OGridFlow::start_impulsively(const Pose& pose) {
  // The flow at t = 0: no vorticity inside, potential flow round the body, the wall's
  // vorticity from Thom's formula and psi_b from the pressure condition (the wall-only
  // version of the system above).
  const int n = grid_.n();
  const double Om = pose.omega;
  streamfunction_with_zero_wall(pose);
  double S = 0.0, Q = 0.0;
  for (int i = 0; i < n; ++i) {
    omega_[i] = -wall_curvature(0.0, psi_[i + n]) / grid_.h2(i) + 2.0 * Om;
    S += d0_ * omega_[i] + d1_ * omega_[i + n] + d2_ * omega_[i + 2 * n];
    Q += d0_ * (-wall_curvature(1.0, phi_[i + n]) / grid_.h2(i));
  }
  psi_b_ = (wall_circulation_target(pose) - S) / Q;
  for (int k = 0; k < grid_.nodes(); ++k)
    psi_[k] += psi_b_ * phi_[k];
  for (int i = 0; i < n; ++i)
    omega_[i] += psi_b_ * (-wall_curvature(1.0, phi_[i + n]) / grid_.h2(i));
}

// The advective form: at each node the index velocities from central differences of psi
// times the upwinded derivatives of omega (kept for comparison: not conservative).
template <class Across, class Along> double OGridFlow::advective_rhs(std::vector<double>& r) const {
  const int n = grid_.n(), m = grid_.m();
  const double de = grid_.d_eta(), ide2 = 1.0 / (de * de), nu = params_.nu;
  const Across across{};
  const Along along{};
  double cfl = 0.0;
#pragma omp parallel for reduction(max : cfl) schedule(static)
  for (int j = 1; j < m; ++j) {
    const double inv_dxi = 1.0 / grid_.dxi_dj(j);
    const double* w = omega_.data() + static_cast<std::size_t>(n) * j;
    const double* p = psi_.data() + static_cast<std::size_t>(n) * j;
    for (int i = 0; i < n; ++i) {
      const int ip = i + 1 == n ? 0 : i + 1, im = i == 0 ? n - 1 : i - 1;
      const int ip2 = ip + 1 == n ? 0 : ip + 1, im2 = im == 0 ? n - 1 : im - 1;
      const int k = i + n * j;
      const double ih2 = inv_h2_[k];
      const double psi_eta = (p[ip] - p[im]) / (2.0 * de);
      const double psi_j = 0.5 * (p[i + n] - p[i - n]);
      const double Uz = psi_eta * ih2 * inv_dxi; // d(index j)/dt
      const double Ue = -psi_j * ih2 * inv_dxi;  // d(eta)/dt
      double dz;
      if (j == 1 && Uz > 0)
        dz = 0.5 * (w[i + n] - w[i - n]);
      else if (j == m - 1 && Uz < 0)
        dz = w[i + n] - w[i];
      else
        dz = across(Uz, j >= 2 ? w[i - 2 * n] : 0.0, w[i - n], w[i], w[i + n],
                    j <= m - 2 ? w[i + 2 * n] : 0.0);
      const double de_w = along(Ue, w[im2], w[im], w[i], w[ip], w[ip2]) / de;
      const double d2_eta = (w[ip] - 2.0 * w[i] + w[im]) * ide2;
      r[k] = -(Uz * dz + Ue * de_w) + nu * ih2 * d2_eta;
      cfl = std::max(cfl, std::abs(Uz) + std::abs(Ue) / de);
    }
  }
  return cfl;
}

// The flux (conservative) form: the cell of node (i, j) spans half an index each way; the
// volume flux through a face is the difference of psi at its two corners (each the mean of
// four nodes), so the fluxes out of every cell sum to zero exactly and the advection moves
// vorticity between cells without making or losing any, also where the velocity varies
// over a stencil (next to the wall, in a vortex eruption).
template <class Across, class Along>
WAP_SIMD_CLONES double OGridFlow::flux_rhs(std::vector<double>& r) const {
  const int n = grid_.n(), m = grid_.m();
  const double de = grid_.d_eta(), ide2 = 1.0 / (de * de), nu = params_.nu;
  const Across across{};
  const Along along{};
  // Every loop below runs over the interior of a line with plain neighbours (i - 1, i + 1, ...)
  // and does the nodes whose stencil wraps round the line (i = 0, n - 1, ...) apart, so that
  // the compiler vectorizes the interior; each value is the same expression either way, so
  // the results are bit for bit those of one loop with wrapped indices.
// Pass 1, per face line jf + 1/2 (between lines jf and jf + 1, jf = 0 .. M-1): psi at its
// corners (i + 1/2, jf + 1/2) and the vorticity flux through its faces towards +j. Each
// face is computed once, so the two cells that share it see the same flux.
#pragma omp parallel for schedule(static)
  for (int jf = 0; jf < m; ++jf) {
    const double* q = psi_.data() + static_cast<std::size_t>(n) * jf;
    const double* c = omega_.data() + static_cast<std::size_t>(n) * jf;
    double* corner = corner_.data() + static_cast<std::size_t>(n) * jf;
    double* flux_j = face_flux_.data() + static_cast<std::size_t>(n) * jf;
    const auto corner_at = [&](int i, int ip) {
      corner[i] = 0.25 * ((q[i] + q[ip]) + (q[i + n] + q[ip + n]));
    };
#pragma omp simd
    for (int i = 0; i < n - 1; ++i)
      corner_at(i, i + 1);
    corner_at(n - 1, 0);
    // the face line's faces, given the face value for a volume flux f at i
    const auto faces = [&](auto value) {
      const auto face = [&](int i, int im) {
        const double f = corner[i] - corner[im]; // volume flux
        flux_j[i] = f * value(f, i);
      };
      face(0, n - 1);
#pragma omp simd
      for (int i = 1; i < n; ++i)
        face(i, i - 1);
    };
    if (jf == 0) // the wall face: central where the flow leaves the wall
      faces([&](double f, int i) {
        const double central = 0.5 * (c[i] + c[i + n]);
        const double upwind = across(f, 0.0, c[i], c[i + n], c[i + 2 * n]);
        return f > 0 ? central : upwind;
      });
    else if (jf == m - 1) // the far-field face: upwind from the far field
      faces([&](double f, int i) {
        const double upwind = across(f, c[i - n], c[i], c[i + n], 0.0);
        return f < 0 ? c[i + n] : upwind;
      });
    else
      faces([&](double f, int i) { return across(f, c[i - n], c[i], c[i + n], c[i + 2 * n]); });
  }
  // Pass 2, per node line: the faces along the line (face i + 1/2 into along_flux_[i], each
  // computed once), the net flux out of each cell, the diffusion along.
  double cfl = 0.0;
#pragma omp parallel for reduction(max : cfl) schedule(static)
  for (int j = 1; j < m; ++j) {
    const double inv_vol = 1.0 / (grid_.dxi_dj(j) * de);
    const double* w = omega_.data() + static_cast<std::size_t>(n) * j;
    const double* up = corner_.data() + static_cast<std::size_t>(n) * j;
    const double* down = up - n;
    const double* flux_up = face_flux_.data() + static_cast<std::size_t>(n) * j;
    const double* flux_down = flux_up - n;
    double* flux_along = along_flux_.data() + static_cast<std::size_t>(n) * j;
    double* rj = r.data() + static_cast<std::size_t>(n) * j;
    const double* ih2j = inv_h2_.data() + static_cast<std::size_t>(n) * j;
    // face i + 1/2: the flux towards +eta times the upwinded value
    const auto face_along = [&](int im, int i, int ip, int ip2) {
      const double g = -(up[i] - down[i]);
      flux_along[i] = g * along(g, w[im], w[i], w[ip], w[ip2]);
    };
    face_along(n - 1, 0, 1, 2);
#pragma omp simd
    for (int i = 1; i < n - 2; ++i)
      face_along(i - 1, i, i + 1, i + 2);
    face_along(n - 3, n - 2, n - 1, 0);
    face_along(n - 2, n - 1, 0, 1);
    // the node's right-hand side; returns its advective CFL rate
    const auto node = [&](int im, int i, int ip) {
      const double ih2 = ih2j[i];
      const double out = flux_up[i] - flux_down[i] + flux_along[i] - flux_along[im];
      const double d2_eta = (w[ip] - 2.0 * w[i] + w[im]) * ide2;
      rj[i] = -out * ih2 * inv_vol + nu * ih2 * d2_eta;
      // index speeds at the node, from the mean volume fluxes through opposite faces
      const double Uz = 0.5 * ((up[i] - up[im]) + (down[i] - down[im])) * ih2 * inv_vol;
      const double Ue = -0.5 * ((up[i] - down[i]) + (up[im] - down[im])) * ih2 * inv_vol * de;
      return std::abs(Uz) + std::abs(Ue) / de;
    };
    double line_cfl = std::max(node(n - 1, 0, 1), node(n - 2, n - 1, 0));
#pragma omp simd reduction(max : line_cfl)
    for (int i = 1; i < n - 1; ++i)
      line_cfl = std::max(line_cfl, node(i - 1, i, i + 1));
    cfl = std::max(cfl, line_cfl);
  }
  return cfl;
}

double OGridFlow::rhs(std::vector<double>& r) const {
  // One loop per pair of schemes (a functor type each, so the stencils are inlined).
  const bool across2 = params_.advection_across == 2, along2 = params_.advection_along == 2;
  if (params_.advection_form == OGridAdvectionForm::flux) {
    const auto with_across = [&](auto across) {
      using Across = decltype(across);
      switch (params_.advection_along) {
      case 2:
        return flux_rhs<Across, Face2>(r);
      case kOGridKoren:
        return flux_rhs<Across, FaceKoren>(r);
      default:
        return flux_rhs<Across, Face3>(r);
      }
    };
    switch (params_.advection_across) {
    case 2:
      return with_across(Face2{});
    case kOGridKoren:
      return with_across(FaceKoren{});
    default:
      return with_across(Face3{});
    }
  }
  if (across2)
    return along2 ? advective_rhs<Upwind2, Upwind2>(r) : advective_rhs<Upwind2, Upwind3>(r);
  return along2 ? advective_rhs<Upwind3, Upwind2>(r) : advective_rhs<Upwind3, Upwind3>(r);
}

StepStats OGridFlow::step(const Pose& pose) {
  const StepStats st = advance(pose);
  set_pose(pose);
  return st;
}

namespace {
// The pose a fraction f of the way from a to b (the substeps' poses inside one step).
Pose between(const Pose& a, const Pose& b, double f) {
  auto mix = [f](double x, double y) { return x + f * (y - x); };
  Pose p;
  p.position = {mix(a.position.x, b.position.x), mix(a.position.y, b.position.y)};
  p.velocity = {mix(a.velocity.x, b.velocity.x), mix(a.velocity.y, b.velocity.y)};
  p.acceleration = {mix(a.acceleration.x, b.acceleration.x),
                    mix(a.acceleration.y, b.acceleration.y)};
  p.angle = mix(a.angle, b.angle);
  p.omega = mix(a.omega, b.omega);
  p.alpha = mix(a.alpha, b.alpha);
  return p;
}
} // namespace

StepStats OGridFlow::advance(const Pose& target) {
  const double dt = params_.dt;
  double rate = rhs(r_);
  // Substeps: the fewest that keep the advective CFL number at or below the target (the
  // nose's suction peak can run at several times the free stream), which stays inside the
  // scheme's stability limit: second-order upwinding at the default 0.4 grew a grid-scale
  // mode wherever the flow was fast (sixth session's upwind2 runs). Until the fortieth
  // session this was the next power of two, which spent up to twice the substeps needed.
  const double needed = std::ceil(rate * dt / substep_cfl_);
  // (a NaN rate takes one substep, whose CFL check below reports it)
  const int substeps = !(needed > 1.0)          ? 1
                       : needed >= kMaxSubsteps ? kMaxSubsteps
                                                : static_cast<int>(needed);
  const double dt_in = dt / substeps;
  StepStats st;
  st.substeps = substeps;
  const Pose start = pose_;
  for (int k = 0; k < substeps; ++k) {
    if (k > 0)
      rate = rhs(r_);
    st.cfl = std::max(st.cfl, rate * dt_in);
    if (!(rate * dt_in <= params_.max_cfl))
      throw DivergenceError("O-grid: CFL " + std::to_string(rate * dt_in) +
                            " at t = " + std::to_string(t_));
    substep(implicit(substeps), dt_in);
    if (k + 1 < substeps)
      solve_wall(implicit(substeps), between(start, target, double(k + 1) / substeps));
  }
  count_ = substeps;
  ++n_;
  return st;
}

WAP_SIMD_CLONES void OGridFlow::substep(const Implicit& op, double dt) {
  const int n = grid_.n(), m = grid_.m();
  const double nu = params_.nu;
  // Adams-Bashforth 2 for a step dt after one of dt_prev_ (Euler on the first).
  const double ratio = have_old_ ? dt / dt_prev_ : 0.0;
  const double ca = 1.0 + 0.5 * ratio, cb = -0.5 * ratio;
  // The far-field line: zero where the relative flow enters, zero gradient where it leaves
  // (the sign of d(psi)/d(eta) there is the sign of the outward velocity).
  double* far = omega_p_.data() + static_cast<std::size_t>(n) * m;
  const double* far_psi = psi_.data() + static_cast<std::size_t>(n) * m;
  for (int i = 0; i < n; ++i) {
    const int ip = i + 1 == n ? 0 : i + 1, im = i == 0 ? n - 1 : i - 1;
    outflow_[i] = far_psi[ip] - far_psi[im] > 0;
    far[i] = outflow_[i] ? omega_[i + n * (m - 1)] : 0.0;
  }
  // (1 - dt/2 nu/h^2 D) w^{n+1} = w^n + dt AB2 + dt/2 nu/h^2 D w^n (D the second difference
  // across), solved here with a zero wall value: the particular part. solve_wall adds the
  // wall vorticity's response w0_i G_i.
  // (The first and last lines are told apart at compile time, so that the loop along each
  // line has no branch and vectorizes.)
  const auto forward = [&](int j, auto first_line, auto last_line) {
    const double lo = grid_.lower(j), di = grid_.diag(j), up = grid_.upper(j);
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      const int k = i + n * j;
      const double beta = 0.5 * dt * nu * inv_h2_[k];
      double rhs = omega_[k] + dt * (ca * r_[k] + cb * r_old_[k]) +
                   beta * (lo * omega_[k - n] + di * omega_[k] + up * omega_[k + n]);
      if constexpr (decltype(last_line)::value)
        rhs += beta * up * far[i];
      double prev = 0.0;
      if constexpr (!decltype(first_line)::value)
        prev = omega_p_[k - n];
      omega_p_[k] = (rhs + beta * lo * prev) * op.tri_inv[k];
    }
  };
  const std::true_type yes;
  const std::false_type no;
  for (int j = 1; j < m; ++j) {
    if (j == 1)
      j == m - 1 ? forward(j, yes, yes) : forward(j, yes, no);
    else
      j == m - 1 ? forward(j, no, yes) : forward(j, no, no);
  }
  for (int j = m - 2; j >= 1; --j)
    for (int i = 0; i < n; ++i) {
      const int k = i + n * j;
      omega_p_[k] -= op.tri_c[k] * omega_p_[k + n];
    }
  for (int i = 0; i < n; ++i) {
    omega_p_[i] = 0.0;
    if (outflow_[i])
      far[i] = omega_p_[i + n * (m - 1)];
  }
  std::swap(r_, r_old_);
  have_old_ = true;
  dt_prev_ = dt;
  t_ += dt;
}

void OGridFlow::set_pose(const Pose& pose) {
  solve_wall(implicit(count_), pose);
}

void OGridFlow::add_vorticity(const std::function<double(Vec2)>& w) {
  const int n = grid_.n(), m = grid_.m();
  // solve_wall takes the interior vorticity from omega_p_ (zero on the wall) and finds the
  // wall vorticity that keeps the wall no-slip with it.
  std::fill(omega_p_.begin(), omega_p_.begin() + n, 0.0);
  for (int k = n; k < n * m; ++k)
    omega_p_[k] = omega_[k] + w(pose_.to_lab(grid_.position(k)));
  std::copy(omega_.begin() + n * m, omega_.end(), omega_p_.begin() + n * m);
  solve_wall(implicit(count_), pose_);
}

void OGridFlow::start_from(const OGridFlow& src, const Pose& pose) {
  const OGridSpec &a = grid_.spec(), &b = src.grid_.spec();
  const auto same = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::abs(x); };
  if (!same(a.a, b.a) || !same(a.b, b.b) || !same(a.centre.x, b.centre.x) ||
      !same(a.centre.y + 1.0, b.centre.y + 1.0))
    throw std::invalid_argument("O-grid start: the source flow is round another ellipse (semi-"
                                "axes or centre differ)");
  // Every node's vorticity from src, the wall's too, and the streamfunction for it with src's
  // wall value psi_b: on src's own grid this is src's state. The wall is not solved here: the
  // wall system adds its response along each line to the interior (the implicit diffusion of
  // a step), which src's interior already holds; the first step solves it.
  for (int k = 0; k < grid_.nodes(); ++k) {
    Vec2 w;
    double omega = 0.0;
    omega_[k] = src.sample(grid_.position(k), w, omega) ? omega : 0.0;
  }
  t_ = src.t_;
  psi_b_ = src.psi_b_;
  pose_ = pose;
  streamfunction_with_zero_wall(pose);
  for (int k = 0; k < grid_.nodes(); ++k)
    psi_[k] += psi_b_ * phi_[k];
  n_ = 0;
  have_old_ = false;
  std::fill(r_old_.begin(), r_old_.end(), 0.0);
  dt_prev_ = params_.dt;
  count_ = 1;
}

void OGridFlow::solve_wall(const Implicit& op, const Pose& pose) {
  pose_ = pose;
  const int n = grid_.n(), m = grid_.m(), L = op.support;
  const double Om = pose.omega;
  // The particular streamfunction: the particular vorticity, zero on the wall; only its
  // lines 1 and 2 are needed here, its spectrum is kept for the sum below.
  for (int i = 0; i < n; ++i)
    psi_[i] = 0.0;
  far_field_streamfunction(pose, t_, psi_);
  for (int k = n; k < n * m; ++k)
    psi_[k] = -grid_.h2(k) * (omega_p_[k] - 2.0 * Om);
  poisson_.solve_spectrum(psi_.data(), m + 1, spectrum_);
  poisson_.field_rows(spectrum_, 1, 2, near_wall_.data());
  double flux = 0.0;
  for (int i = 0; i < n; ++i) {
    wall_rhs_(i) = 2.0 * Om * grid_.h2(i) / wall_c1_ - near_wall_[i] + wall_c2_ * near_wall_[i + n];
    flux += d1_ * omega_p_[i + n] + d2_ * omega_p_[i + 2 * n];
  }
  wall_rhs_(n) = wall_circulation_target(pose) - flux;
  wall_z_ = op.wall_lu.solve(wall_rhs_);
  const Eigen::VectorXd& z = wall_z_;
  psi_b_ = z(n);
  // The vorticity at the new time: the particular part plus each wall value's response along
  // its line, which lives on lines 0 .. support only; the streamfunction is the particular one
  // plus that of this near-wall part (and psi_b on the wall), summed as spectra.
  std::copy(omega_p_.begin(), omega_p_.end(), omega_.begin());
  for (int i = 0; i < n; ++i) {
    omega_[i] = z(i);
    psi_[i] = psi_b_;
  }
  for (int j = 1; j <= L; ++j) {
    const std::size_t row = static_cast<std::size_t>(n) * j;
    for (int i = 0; i < n; ++i) {
      const std::size_t k = row + i;
      const double w = z(i) * op.green[k];
      omega_[k] += w;
      psi_[k] = -grid_.h2(static_cast<int>(k)) * w;
    }
  }
  poisson_.add_local_solution(psi_.data(), op.tail, spectrum_);
  poisson_.field_rows(spectrum_, 0, m + 1, psi_.data());
}

std::vector<double> OGridFlow::wall_pressure() const {
  const int n = grid_.n();
  const double de = grid_.d_eta(), nu = params_.nu;
  const Vec2 ap = unrotate(pose_.angle, pose_.acceleration);
  // dp/deta = -h a_wall . e_eta + nu d(omega)/dxi, trapezoid from p_0 = 0 (a constant does not
  // change the force on a closed body).
  const auto gradient = [&](int k) {
    const double w_xi = d0_ * omega_[k] + d1_ * omega_[k + n] + d2_ * omega_[k + 2 * n];
    return -wall_[k].h * wall_acceleration_t(k, pose_, ap) + nu * w_xi;
  };
  std::vector<double> p(n, 0.0);
  double g_prev = gradient(0);
  for (int i = 1; i < n; ++i) {
    const double g = gradient(i);
    p[i] = p[i - 1] + 0.5 * de * (g_prev + g);
    g_prev = g;
  }
  return p;
}

Forces OGridFlow::forces() const {
  const int n = grid_.n();
  const double de = grid_.d_eta(), nu = params_.nu, Om = pose_.omega;
  const std::vector<double> p = wall_pressure();
  Vec2 fp, fv;
  double moment = 0.0;
  for (int k = 0; k < n; ++k) {
    const Vec2 X = wall_[k].position, en = wall_[k].normal, et = wall_[k].tangent;
    const double ds = wall_[k].h * de;
    const Vec2 pres = (-p[k] * ds) * en;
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

std::vector<OGridFlow::WallPoint> OGridFlow::wall_profile() const {
  const int n = grid_.n();
  const double de = grid_.d_eta();
  const std::vector<double> p = wall_pressure();
  double mean = 0.0, length = 0.0;
  for (int k = 0; k < n; ++k) {
    mean += p[k] * wall_[k].h * de;
    length += wall_[k].h * de;
  }
  mean /= length;
  std::vector<WallPoint> out(n);
  double arc = 0.0;
  for (int k = 0; k < n; ++k) {
    if (k > 0)
      arc += 0.5 * de * (wall_[k - 1].h + wall_[k].h);
    out[k] = {wall_[k].position, arc, p[k] - mean, omega_[k]};
  }
  return out;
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
  // (a point on the wall or the far field, within round-off of the map, is on it)
  const double slack = 1e-12 * grid_.xi(m);
  if (xi < grid_.xi(0) - slack || xi > grid_.xi(m) + slack)
    return false;
  xi = std::clamp(xi, grid_.xi(0), grid_.xi(m));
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
                           dt_prev_,
                           -static_cast<double>(count_)}; // negated: see load()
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
  dt_prev_ = h[14];
  // The last step's substep count, stored negated; a value >= 0 is a state written before the
  // fortieth session, which held the power-of-two level (count 2^level), so old checkpoints
  // resume on the wall operator they stopped with.
  const double c = h[15];
  if (c != std::floor(c) || c < -kMaxSubsteps || c > 5.0) // (a NaN fails the first test)
    throw std::invalid_argument("O-grid state: substep count out of range");
  count_ = c < 0.0 ? static_cast<int>(-c) : 1 << static_cast<int>(c);
}

} // namespace wap
