#pragma once
// 2D incompressible Navier-Stokes on a staggered stretched grid (fractional step):
//   u* = u^n + dt (3/2 H^n - 1/2 H^{n-1}),  H = -(u.grad)u + nu lap u   (AB2, Euler first step)
//   immersed boundary: direct forcing of u* at the body (see immersed_boundary.h)
//   D G phi = D u* / dt,  u^{n+1} = u* - dt G phi,  p^{n+1/2} = phi
// With every term explicit the projection adds no splitting error, so the scheme is second
// order in time; central differences are second order in space (QUICK is offered for coarse
// grids at high Re). The Poisson matrix depends only on the grid: one factorisation per run.
#include "body.h"
#include "field.h"
#include "grid.h"
#include "immersed_boundary.h"
#include "poisson.h"

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace wap {

enum class Convection { central, quick };
std::string to_string(Convection c);

struct FlowParams {
  double nu = 1e-4;
  // Free-stream velocity (lab frame) as a function of time: inflow and top/bottom values.
  std::function<Vec2(double)> freestream = [](double) { return Vec2{1.0, 0.0}; };
  Convection convection = Convection::central;
  double dt = 1e-3;
  double max_cfl = 2.0; // a step above this is divergence
  PoissonOptions poisson;
  // Extra forcing + projection passes per step (iterated direct forcing); 0: one pass.
  int ib_corrections = 0;
  // The bottom and top sides when not periodic: the free stream (u, v given), no-slip walls
  // at rest (u = v = 0), slip walls (du/dy = 0, v = 0), or open sides (u given, dv/dy = 0:
  // the flow may leave or enter, so a body's wake displaces no fluid back into the domain).
  enum class Sides { free_stream, no_slip, slip, open } y_sides = Sides::free_stream;
};

// A time step inside the stability limits of the explicit scheme: convective CFL `cfl` for
// speeds up to u_max on the finest cell, and 0.8 of AB2's diffusion limit h^2 / (8 nu).
double stable_dt(const Grid& g, double nu, double u_max, double cfl);

class DivergenceError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct StepStats {
  double cfl = 0.0;
  int substeps = 1; // the O-grid splits a step where its CFL number would pass its target
  double max_divergence = 0.0; // after projection, fluid cells
};

class FlowSolver {
public:
  // shape may be null (no body). The grid's periodic flags choose periodic sides; other x
  // sides are inflow (left) and convective outflow (right), other y sides free stream.
  FlowSolver(Grid grid, FlowParams params, const Shape* shape);

  // Sets u, v from a function of (x, y) (ghosts and boundaries updated).
  void set_velocity(const std::function<Vec2(double, double)>& f);
  // Advances by dt; `pose` is the body's pose at the new time t + dt.
  StepStats step(const Pose& pose);

  const Grid& grid() const { return grid_; }
  const FlowParams& params() const { return params_; }
  double time() const { return t_; }
  long long steps() const { return n_; }
  const Field& u() const { return u_; }
  const Field& v() const { return v_; }
  const Field& p() const { return p_; }
  // Velocity and pressure at any point (bilinear on each staggered lattice).
  Vec2 velocity_at(Vec2 x) const;
  double pressure_at(Vec2 x) const;
  // omega_z = dv/dx - du/dy at the grid points (cell corners), (nx + 1) (ny + 1), x fastest:
  // the natural place of vorticity on a staggered grid.
  void vorticity_at_corners(std::vector<float>& out) const;
  // Velocity and pressure at the same points, for field output: u, v interpolated linearly
  // along the face they live on (ghosts carry the boundary conditions), p the mean of the
  // cells that share the corner (one or two at the domain's edges).
  void velocity_pressure_at_corners(std::vector<float>& u, std::vector<float>& v,
                                    std::vector<float>& p) const;
  double poisson_factor_seconds() const { return poisson_.factor_seconds(); }
  const PoissonSolver& poisson() const { return poisson_; }

  // Time spent per part since construction (seconds): advection/diffusion, IB, Poisson.
  struct Timing {
    double rhs = 0, ib = 0, poisson = 0, other = 0;
  };
  const Timing& timing() const { return timing_; }

  // The state needed to continue bit for bit (fields, AB2 history, time, step count).
  void save(std::vector<double>& out) const;
  void load(const std::vector<double>& in);

private:
  void fill_ghosts(Field& u, Field& v, double t) const;
  double side_normal_velocity(double t) const; // v on the bottom and top sides
  // u -= dt grad(phi) with phi the cell values in rhs_ (after a pressure solve).
  void subtract_gradient_of_rhs(double dt);
  void momentum_rhs(Field& Hu, Field& Hv) const;
  // The body's velocity on u and v (the two components in parallel); classify first when
  // the pose is new.
  void force_body(Field& u, Field& v, const Pose* new_pose);
  double face_value(double ut, double um, double uc, double up, double upp) const;

  Grid grid_;
  FlowParams params_;
  const Shape* shape_;
  // Coordinates extended by two ghost cells each side (wrapped when periodic).
  std::vector<double> xf_, xc_, wx_, yf_, yc_, wy_; // access with +2 offset helpers
  double XF(int i) const { return xf_[i + 2]; }
  double XC(int i) const { return xc_[i + 2]; }
  double WX(int i) const { return wx_[i + 2]; }
  double YF(int j) const { return yf_[j + 2]; }
  double YC(int j) const { return yc_[j + 2]; }
  double WY(int j) const { return wy_[j + 2]; }
  // Stencil metrics computed once, so the momentum kernels multiply instead of divide:
  // 1 / width, 1 / (distance from centre i to centre i + 1), and the fraction of that
  // distance from centre i to face i + 1 (per axis, same +2 offset).
  std::vector<double> iwx_, igx_, fwx_, iwy_, igy_, fwy_;
  double IWX(int i) const { return iwx_[i + 2]; }
  double IGX(int i) const { return igx_[i + 2]; }
  double FWX(int i) const { return fwx_[i + 2]; }
  double IWY(int j) const { return iwy_[j + 2]; }
  double IGY(int j) const { return igy_[j + 2]; }
  double FWY(int j) const { return fwy_[j + 2]; }

  Lattice ulat_, vlat_, plat_;
  Field u_, v_, p_, us_, vs_, Hu_, Hv_, Hu_old_, Hv_old_;
  std::vector<double> rhs_;
  PoissonSolver poisson_;
  // Forcing of u and v, classified once per step (null without a body).
  std::unique_ptr<ImmersedBoundary> ib_u_, ib_v_;
  double t_ = 0.0;
  long long n_ = 0;
  bool have_old_ = false;
  Timing timing_;
};

} // namespace wap
