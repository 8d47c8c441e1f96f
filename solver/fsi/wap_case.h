#pragma once
// The paper's simulation: the elliptic foil (25:2, chord 1, pivot X_e from the leading edge)
// heaving with a sea state's h(t) and pitching passively on a torsional spring.
// Tables [pitch], [coupling], [simulation] of a case file; the grid and time step follow
// from a resolution preset and the heave range.
#include "config_reader.h"
#include "flow_case.h"
#include "wave_forcing.h"

#include <string>

namespace wap {

struct WapConfig {
  // [pitch]
  double f_ratio = 5.0;  // f_theta / f_eff; K = I (2 pi f_ratio f_eff)^2
  double K = 0.0;        // > 0: the stiffness directly (f_ratio then ignored)
  double inertia = 0.28; // I
  double pivot = 0.1;    // X_e, from the leading edge, in chords
  double thickness = 0.08;
  double damping = 0.0;
  double theta_max = 0.0;     // rad; 0 = no limiter
  double initial_angle = 0.0; // rad at t = 0 (the paper starts from 0)
  double moment_scale = 1.0;  // readings of the model (pitch.h): 1 and 0 are the paper's
  double static_moment = 0.0;
  // [coupling]
  std::string scheme = "iterative"; // explicit | iterative
  double tolerance = 1e-3;          // on C_M, relative to 1 + |C_M|
  int max_iterations = 30;
  // [simulation]
  std::string preset = "coarse"; // coarse | medium | paper
  // inertial: the foil heaves through a grid whose refined box holds the heave range;
  // heave: the grid follows the heave (free stream (1, -hdot(t)), the box only round the
  // foil), a fraction of the cells.
  std::string frame = "inertial";
  // cartesian: the immersed boundary (frame, heave_box, dx, convection, pressure_* apply);
  // ogrid: the body-fitted grid moving with the foil (the preset sets around and
  // wall_spacing; frame does not apply: the O-grid always moves with the foil).
  std::string solver = "cartesian";
  int around = 0;          // > 0 overrides the O-grid preset's cells round the foil
  double wall_spacing = 0; // > 0 overrides the O-grid preset's first spacing (in xi)
  double growth = 0;       // > 0 overrides the O-grid preset's growth across (ogrid.growth)
  double outer_growth = 0; // > 0 overrides the preset's growth beyond ogrid.outer_from
  // The O-grid's outer boundary, C from the ellipse's centre. 20 keeps the far field out of
  // the answer (docs/validation.md); smaller values read how much a tighter domain, like the
  // paper's 10 C x 13 C box, confines the flow.
  double far_field = 20.0;
  // The O-grid's upwinding across the wall and along it: "koren3" | "upwind3" | "upwind2".
  // The defaults are OGridFlowParams' (koren3, flux form).
  std::string advection_across = ogrid_default_upwind_name(),
              advection_along = ogrid_default_upwind_name();
  std::string advection_form = ogrid_default_form_name(); // flux | advective (see FlowCase)
  double heave_box = 0.8; // heave frame: half-height of the refined box round the pivot, C
  double re = 1e4;
  double dx = 0.0;                           // > 0 overrides the preset's spacing
  std::string convection;                    // empty: the preset's
  std::string pressure_solver = "multigrid"; // multigrid | direct (see FlowCase)
  double pressure_tolerance = 1e-4;
  int ib_corrections = 0; // see FlowCase
  double cfl = 0.3;
  double transient_periods = 1.0;
  int averaging_periods = 1;
  double ramp_time = 5.0;
  int checkpoint_every = 2000; // steps
  int output_every = 1;        // steps per timeseries row
  double t_end = 0.0;          // > 0: stop here instead of after the periods (short checks)
  double fields_every = 0.0;   // simulated time between field outputs; 0 = none
  double fields_x_min = -1.5, fields_x_max = 4.5; // crop box of the field files
  double fields_y_min = 0.0, fields_y_max = 0.0;  // both 0: the heave range +- 1.5
  // Frame of the field files of a heave-frame run: "lab" (the grid shifted by h(t), lab
  // velocity and pressure: what a user comparing with an inertial run or the paper's movies
  // expects) or "moving" (the solver's own frame, the foil at y = 0). Other runs are in the lab.
  std::string fields_frame = "lab";
};

WapConfig read_wap_config(TableReader& root);
// A growth key of the O-grid's spacing across (growth, outer_growth) in a case's
// [simulation] or a study's [study]: 0 keeps the preset's, else a ratio in [1, 1.5].
double read_ogrid_growth(TableReader& table, const std::string& key, double fallback);
void write_wap_config(const WapConfig& c, toml::table& root);

struct PresetGrid {
  double dx, stretch;
  std::string convection;
};
// coarse: dx 0.025, QUICK; medium: 0.0125, QUICK; paper: 0.0045 (the paper's), central.
PresetGrid preset_grid(const std::string& preset);
// The O-grid's presets (cells round the foil, first spacing in xi); docs/validation.md.
struct PresetOGrid {
  int around;
  double wall_spacing;
  // Across the wall, per cell (ogrid.growth). 1.015 since the forty-first session (1.03
  // before): from one state in a strong leading-edge event (t = 42.3 of the SS2 replay) every
  // grid from 192 to 1024 round lies within 1.6-6.1 % in C_M of the reference refined across
  // until it stopped moving (OpenFOAM G9), while at 1.03 384-768 round were 12-17 % off: the
  // reversed flow behind the nose needs the finer cells across (docs/validation.md, thirty-
  // eighth and thirty-ninth sessions). The AVX2 loops paid for it (docs/performance.md).
  double growth = 1.015;
  double outer_growth = 1.0; // beyond ogrid.outer_from (1: square cells to the far field)
};
PresetOGrid preset_ogrid(const std::string& preset);

struct WapSetup {
  WaveForcing forcing;
  double f_theta = 0.0, K = 0.0;
  double period = 0.0; // averaging period (37.5 for the paper's discretisation)
  double t_end = 0.0;
  double h_max = 0.0, hdot_max = 0.0;
  FlowCase flow; // the generated grid/body/time description (for the run directory)
};

// Everything a WAP run derives from its case: forcing, spring, grid, time step.
WapSetup make_wap_setup(const WaveConfig& waves, const WapConfig& w);

} // namespace wap
