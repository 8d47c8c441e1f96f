#pragma once
// The second flow solver: 2D incompressible Navier-Stokes on the body-fitted O-grid (ogrid.h)
// that moves rigidly with the foil, in vorticity-streamfunction form. No immersed boundary:
// the wall is a grid line, the nose (radius b^2/a = 0.0032 C for the 25:2 foil) is resolved by
// the conformal map itself.
//
// Unknowns, in the body frame (origin at the pivot, axes turning with the foil):
//   omega — the absolute vorticity, a scalar that every rigidly moving frame shares;
//   psi   — the streamfunction of the velocity relative to the grid, w = u - u_rigid.
// Equations: d(omega)/dt + w . grad(omega) = nu lap(omega) (no fictitious terms: in 2D the
// absolute vorticity is carried by the relative velocity), lap(psi) = -(omega - 2 Omega).
// Boundary conditions:
//   far field (c cosh xi = far_field): psi of the relative free stream
//     W_x Y - W_y X + Omega (X^2 + Y^2) / 2, W = R^T (U_inf - V_pivot); omega = 0 where the
//     flow enters, d(omega)/dxi = 0 where it leaves;
//   wall: psi = psi_b(t), d(psi)/dxi = 0 (no slip). The wall vorticity follows from psi (the
//     zero-slope cubic through two lines, second order; Thom's formula only for the
//     impulsive start). psi_b is set by the pressure being single-valued round the body: the
//     tangential momentum balance at the wall, dp/ds = -a_wall . s + nu d(omega)/dn,
//     integrated round the wall must vanish.
// Advection in flux form (by default): the volume flux through each cell face from psi at
// its corners, times an upwinded face value (third order by default, chosen per index
// direction), so that the vorticity leaving one cell is what the next receives; the
// advective form (node velocity times upwinded derivative, kept for comparison) is not
// conservative, its mismatch largest next to the wall, where omega is large and the velocity
// varies fast across the stencil; it left the moment's history 38 % rms from a body-fitted
// reference where the flux form is 13 % (docs/validation.md, "Eleventh session").
// Time: Adams-Bashforth 2 for advection and
// the diffusion along the wall; the diffusion across (the stiff direction, cells of 1e-4 C at
// the nose) Crank-Nicolson, with the wall vorticity at the new time solved together with it
// by an influence matrix (the no-slip wall vorticity at every wall node, and psi_b): one
// dense (N+1)^2 LU per run, a back-solve and two streamfunction solves per step. (With the
// previous step's wall vorticity instead, CN diverged once nu dt / dn^2 > ~1 at the nose.)
// Forces: surface integral of the wall pressure (from the balance above) and the shear
// nu (omega - 2 Omega) s, on the grid's own wall nodes.
#include "flow.h"
#include "forces.h"
#include "ogrid.h"
#include "ogrid_poisson.h"

#include <Eigen/Dense>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wap {

// How the advective term w . grad(omega) is discretised: at the nodes, the velocity times
// the upwinded derivative (advective); or as the difference of upwinded face fluxes whose
// volume fluxes come from psi at the cell corners (flux: conserves the circulation exactly).
enum class OGridAdvectionForm { advective, flux };

// The code of "koren3" among the advection orders: the third-order face value of the flux
// form with Koren's limiter (no new extrema; flux form only).
inline constexpr int kOGridKoren = 4;

struct OGridFlowParams {
  double nu = 1e-4;
  double dt = 1e-4;
  double max_cfl = 1.0; // a substep above this is divergence
  // Substeps (2, 4, ... 32) when a step of dt would exceed this CFL number, or 0.7 of the
  // stability limit of Adams-Bashforth 2 with the chosen upwinding, whichever is lower.
  double target_cfl = 0.4;
  // Upwinding of the advective term in each index direction: across the wall (xi) and along
  // it (eta); kOGridKoren (third order with Koren's limiter, flux form only: the default since
  // the sixteenth session, because it is the scheme whose results converge towards the
  // body-fitted reference under refinement, docs/validation.md), 3 (third order unlimited,
  // the default before) or 2 (second order, more dissipative).
  int advection_across = kOGridKoren;
  int advection_along = kOGridKoren;
  OGridAdvectionForm advection_form = OGridAdvectionForm::flux;
  std::function<Vec2(double)> freestream = [](double) { return Vec2{1.0, 0.0}; };
};

// The largest stable step for speeds up to u_max: convective CFL `cfl` on the smallest
// cell along the wall, and 0.8 of AB2's limit for the explicit diffusion along the wall.
double ogrid_stable_dt(const OGrid& g, double nu, double u_max, double cfl);

// The largest CFL number (summed over both index directions) at which Adams-Bashforth 2 with
// upwinding of `advection_order` is stable (von Neumann, every wavenumber pair): 0.58 for
// third order, 0.25 for second order (its k = pi mode is -4 CFL on the real axis, where AB2
// stops at -1). Above it the grid-scale mode grows: 27 % per step at 0.3 with second order.
// With different orders in the two directions the limit is the lower one (the worst split
// puts all of the CFL number on that direction).
double ogrid_ab2_cfl_limit(int advection_order);
double ogrid_ab2_cfl_limit(const OGridFlowParams& p);

// The names case files give the O-grid's schemes, the default first: the upwinding of each
// direction ("upwind3" third order, "upwind2" second, "koren3" third order limited) and the
// form of the advective term.
const std::vector<std::string>& ogrid_upwind_names();
const std::vector<std::string>& ogrid_form_names();
// "upwind3" -> 3, "upwind2" -> 2, and back; "flux" / "advective" -> the form. A name not in
// the lists above throws std::invalid_argument (the readers check them first).
int ogrid_upwind_order(const std::string& name);
std::string ogrid_upwind_name(int order);
OGridAdvectionForm ogrid_advection_form(const std::string& name);
std::string ogrid_form_name(OGridAdvectionForm form);
// The defaults of OGridFlowParams by name, for the case readers' structs: the default scheme
// is chosen in one place (OGridFlowParams) and every reader follows it.
std::string ogrid_default_upwind_name();
std::string ogrid_default_form_name();
// Why a combination of scheme names cannot run, for the readers to append to the key's
// location ("" when it can): koren3 limits the flux form's face values, so it needs that form.
std::string ogrid_scheme_conflict(const std::string& across, const std::string& along,
                                  const std::string& form);

// The scheme's name for logs and metrics: "upwind3", "upwind2", or
// "upwind2-across/upwind3-along" when the directions differ; " flux" appended for the flux form.
std::string ogrid_advection_name(const OGridFlowParams& p);

class OGridFlow {
public:
  // The flow at rest relative to the free stream round the body at `initial` (impulsive
  // start: potential flow, vorticity only on the wall).
  OGridFlow(const OGridSpec& spec, OGridFlowParams params, const Pose& initial);

  // Advances by dt; `pose` is the body's pose at t + dt. The same as advance() then
  // set_pose(pose).
  StepStats step(const Pose& pose);
  // The vorticity transport to t + dt, in substeps when the CFL number asks for them (the
  // intermediate poses interpolated between the current one and `target`). Apart from its
  // last substep's wall solve it needs only the state at t.
  StepStats advance(const Pose& target);
  // The streamfunction and the wall vorticity for the body at `pose` at the current time
  // (after advance()). May be called again with another pose: a coupling sub-iteration costs
  // two streamfunction solves, not a step.
  void set_pose(const Pose& pose);
  // Adds vorticity w(lab point) inside the flow (not on the wall or the far field) and solves
  // the streamfunction and the wall vorticity for it: an initial condition (a vortex to be
  // convected past the body), to be called before the first step.
  void add_vorticity(const std::function<double(Vec2)>& w);
  // Starts this flow from another O-grid's flow round the same ellipse (another resolution,
  // spacing or far field), as OpenFOAM's mapFields starts a finer grid from a coarser one:
  // at src's time, with src's vorticity interpolated at every node (bilinear in src's
  // elliptic coordinates; zero beyond src's far field), the streamfunction solved for it with
  // src's wall value, and an Euler first step (the AB2 history belongs to src's step), whose
  // wall solve makes the wall no-slip on this grid. Throws std::invalid_argument when the
  // ellipses differ.
  void start_from(const OGridFlow& src, const Pose& pose);

  // Force on the body (lab frame, density 1) and moment about the pivot, at the current time
  // and pose.
  Forces forces() const;
  // The wall's state at each wall node, in the body frame: what forces() integrates.
  struct WallPoint {
    Vec2 position;          // body frame
    double arc = 0.0;       // arc length from node 0 (the trailing edge), counter-clockwise
    double pressure = 0.0;  // relative to its arc-length mean round the wall (the vorticity-
                            // streamfunction form fixes the wall pressure up to a constant)
    double vorticity = 0.0; // the fluid's (lab-frame) vorticity at the wall
  };
  std::vector<WallPoint> wall_profile() const;

  const OGrid& grid() const { return grid_; }
  const OGridFlowParams& params() const { return params_; }
  double time() const { return t_; }
  long long steps() const { return n_; }
  const Pose& pose() const { return pose_; }
  const std::vector<double>& vorticity() const { return omega_; }
  const std::vector<double>& streamfunction() const { return psi_; }
  double wall_streamfunction() const { return psi_b_; }

  // Relative velocity (body frame) and vorticity at a body-frame point, interpolated; false
  // when the point is inside the body or beyond the far field.
  bool sample(Vec2 body_point, Vec2& w, double& omega) const;

  void save(std::vector<double>& out) const;
  void load(const std::vector<double>& in);

private:
  // The implicit part for `count` substeps of dt / count: Crank-Nicolson factors across, the
  // wall-vorticity influence functions G and the LU of the wall system. Built on first use.
  struct Implicit {
    std::vector<double> tri_c, tri_inv, green;
    int support = 1;              // the last line where G is not negligible
    OGridPoisson::LocalTail tail; // the streamfunction of lines 0 .. support, beyond them
    Eigen::PartialPivLU<Eigen::MatrixXd> wall_lu;
  };
  // Any whole number of substeps up to this, not only powers of two: a power of two wastes up
  // to half a step's substeps when the CFL rate sits just above one (fortieth session).
  static constexpr int kMaxSubsteps = 32;
  const Implicit& implicit(int count);
  void substep(const Implicit& op, double dt);
  void solve_wall(const Implicit& op, const Pose& pose);
  // The explicit terms into r; returns the advective CFL rate (CFL number per unit time).
  double rhs(std::vector<double>& r) const;
  // rhs() in each form, for a pair of stencil functors (the upwinding across and along).
  template <class Across, class Along> double advective_rhs(std::vector<double>& r) const;
  template <class Across, class Along> double flux_rhs(std::vector<double>& r) const;
  void start_impulsively(const Pose& pose);
  // psi from the vorticity inside (omega_), zero on the wall and the far field's at t_.
  void streamfunction_with_zero_wall(const Pose& pose);
  void far_field_streamfunction(const Pose& pose, double t, std::vector<double>& psi) const;
  double wall_circulation_target(const Pose& pose) const;
  double wall_curvature(double p0, double p1) const;
  // a_wall . e_eta at wall node i; ap the pivot's acceleration in body axes
  double wall_acceleration_t(int i, const Pose& pose, Vec2 ap) const;
  // The wall pressure at the n wall nodes, 0 at node 0: the integral along the wall of
  // dp/deta = -h a_wall . e_eta + nu d(omega)/dxi (trapezoid).
  std::vector<double> wall_pressure() const;

  OGrid grid_;
  OGridFlowParams params_;
  OGridPoisson poisson_;
  std::vector<double> omega_, omega_p_, psi_, r_, r_old_, phi_, inv_h2_;
  struct WallNode {
    Vec2 position, normal, tangent;
    double h;
  };
  std::vector<WallNode> wall_;
  std::array<std::unique_ptr<Implicit>, kMaxSubsteps + 1> implicit_; // by count; [0] unused
  Eigen::VectorXd wall_rhs_, wall_z_;
  OGridPoisson::Spectrum spectrum_;
  std::vector<double> near_wall_; // lines 1 and 2 of the particular streamfunction
  // The flux form's scratch, per face line j + 1/2: psi at the corners, the vorticity fluxes
  // across; per node line, the fluxes along (rhs() fills them first; mutable, as they carry
  // nothing between calls).
  mutable std::vector<double> corner_, face_flux_, along_flux_;
  double substep_cfl_ = 0.4;  // target_cfl within 0.7 of the scheme's AB2 limit
  int count_ = 1;             // substeps of the last step (set_pose solves its wall)
  double dt_prev_ = 0.0;      // the last substep's length (variable-step AB2)
  std::vector<char> outflow_; // far-field nodes where the flow leaves
  double s1_ = 0, s2_ = 0, d0_ = 0, d1_ = 0, d2_ = 0; // wall stencils in xi
  double wall_c1_ = 0, wall_c2_ = 0;                  // wall vorticity from psi (c2 / c1)
  double psi_b_ = 0.0, t_ = 0.0;
  long long n_ = 0;
  bool have_old_ = false;
  Pose pose_;
};

} // namespace wap
