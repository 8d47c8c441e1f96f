#pragma once
// The flow part of a case file: [flow], [domain], [grid], [body], [motion], [time], [output].
// Every key is documented in docs/cases.md with its unit, default and range.
#include "body.h"
#include "config_reader.h"
#include "flow.h"
#include "grid.h"
#include "motion_path.h"
#include "ogrid.h"
#include "ogrid_flow.h"
#include "vortex.h"

#include <memory>
#include <string>

namespace wap {

struct FlowCase;
// The pressure solver a case asks for.
PoissonOptions poisson_options(const FlowCase& c);
FlowParams::Sides y_sides(const FlowCase& c);

struct FlowCase {
  // [flow]
  double re = 100.0; // Reynolds number U L / nu (used when nu = 0)
  double nu = 0.0;   // kinematic viscosity; > 0 overrides re
  double u_inf = 1.0, v_inf = 0.0;
  std::string convection = "central";
  // Initial transverse velocity bump (amplitude) 2 units downstream of the origin, to break
  // the symmetry that otherwise delays vortex shedding for hundreds of time units.
  double perturbation = 0.0;
  // Pressure solve: multigrid (MG-PCG, warm-started) or direct (CHOLMOD), and the
  // multigrid's tolerance on the divergence left, relative to the largest one removed.
  std::string pressure_solver = "multigrid";
  double pressure_tolerance = 1e-4;
  int ib_corrections = 0; // extra forcing + projection passes per step (iterated forcing)
  // cartesian: the immersed boundary on the stretched grid ([domain], [grid]); ogrid: the
  // body-fitted grid moving with an elliptic body ([ogrid]; foil_flow.h).
  std::string solver = "cartesian";
  // Cartesian only. inertial: the body moves through the grid; heave: the grid follows the
  // body's vertical motion y(t) - y0 (the far field then moves at (u_inf, v_inf - y'(t)) and the
  // forces are corrected for the frame's acceleration, as a WAP run's simulation.frame).
  std::string frame = "inertial";
  // [ogrid]
  OGridSpec ogrid;
  // [ogrid] advection = "koren3" | "upwind3" | "upwind2" sets both directions;
  // advection_across (xi) and advection_along (eta) override one each.
  // [ogrid] advection_form: flux | advective. The defaults are OGridFlowParams' (koren3, flux).
  std::string ogrid_advection_across = ogrid_default_upwind_name(),
              ogrid_advection_along = ogrid_default_upwind_name();
  std::string ogrid_advection_form = ogrid_default_form_name();
  double ogrid_sample_dx = 0.01; // spacing of the field snapshots sampled from the O-grid
  // [domain]
  double x_min = -10, x_max = 20, y_min = -10, y_max = 10;
  bool periodic_x = false, periodic_y = false;
  std::string y_sides = "free_stream"; // free_stream | no_slip | slip | open (when not periodic_y)
  // [grid]
  double box_x_min = -1, box_x_max = 3, box_y_min = -1, box_y_max = 1;
  double dx = 0.05, stretch = 1.05;
  // [body]
  std::string shape = "circle";                      // circle | ellipse | polygon | none
  double diameter = 1.0;                             // circle
  double chord = 1.0, thickness = 0.08, pivot = 0.1; // ellipse: pivot from the leading edge
  std::string polygon_file;                          // polygon: "x y" per line, body frame
  // [motion]
  std::string motion = "fixed"; // fixed | harmonic | translate | table
  // table: "t x y angle" rows (see motion_path.h), added to x0, y0, angle0; the path as
  // given and as resolved (absolute), and its splines.
  std::string motion_file;
  std::shared_ptr<const MotionPath> path;
  double x0 = 0, y0 = 0, angle0 = 0;
  double vx = 0, vy = 0; // translate
  double x_amp = 0, x_freq = 0, x_phase = 0, y_amp = 0, y_freq = 0, y_phase = 0;
  double angle_amp = 0, angle_freq = 0, angle_phase = 0; // radians
  // [time]
  double dt = 0.0, cfl = 0.3, t_end = 10.0, u_max = 0.0; // dt = 0: from cfl and u_max
  double max_cfl = 1.5;
  // A run directory (given; absolute once read) whose last checkpoint this run starts from,
  // interpolated onto this case's O-grid, instead of from rest ("": from rest).
  std::string start_from;
  // [output]
  int every = 1;
  int checkpoint_every = 2000; // steps between RUN/checkpoint/state.bin (wap run --resume)
  double reference_length = 1.0, reference_velocity = 0.0; // 0: |free stream| (or 1)
  double average_from = 0.0;                               // metrics.json averages over t >= this
  // Field files (fields/*.vtr, body/*.vtp, as WAP runs write them): simulated time between
  // them (0: none; unset: t_end / 50, so every run can be looked at) and the crop box.
  double fields_every = -1.0;
  double fields_x_min = -1.0, fields_x_max = 3.0, fields_y_min = -1.5, fields_y_max = 1.5;
  // [vortex]: a Lamb-Oseen vortex in the initial flow (circulation 0: none), lab frame.
  LambOseen vortex;
  // [control_volume]: a box round the body for the momentum-balance force (absent: none).
  bool control_volume = false;
  double cv_x_min = 0, cv_x_max = 0, cv_y_min = 0, cv_y_max = 0;

  double viscosity() const { return nu > 0 ? nu : std::hypot(u_inf, v_inf) * 1.0 / re; }
};

// Reads the tables from the case root; throws InputError naming file:line and key.
FlowCase read_flow_case(TableReader& root);
void write_flow_case(const FlowCase& c, toml::table& root);

Grid make_grid(const FlowCase& c);
// The O-grid round the case's ellipse (chord, thickness, pivot of [body]) with [ogrid]'s
// resolution.
OGridSpec make_ogrid_spec(const FlowCase& c);
// The case's O-grid advection scheme (upwinding per direction, form) into the solver's
// parameters: shared by generic and WAP runs.
void apply_ogrid_scheme(const FlowCase& c, OGridFlowParams& p);
std::unique_ptr<Shape> make_shape(const FlowCase& c, const std::string& case_dir);
// The body's pose at time t for the prescribed motion.
Pose prescribed_pose(const FlowCase& c, double t);

} // namespace wap
