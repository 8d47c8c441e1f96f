#include "wap_case.h"

#include "error.h"

#include <cmath>
#include <numbers>

namespace wap {

double read_ogrid_growth(TableReader& table, const std::string& key, double fallback) {
  const double g = table.number(key, fallback, {0.0, 1.5});
  if (g > 0 && g < 1)
    throw InputError(table.where(key) + " must be 0 (the preset's) or in [1, 1.5]");
  return g;
}

WapConfig read_wap_config(TableReader& root) {
  WapConfig c;
  {
    TableReader p = root.section("pitch");
    c.f_ratio = p.number("f_ratio", c.f_ratio, {0.01, 1000.0});
    c.K = p.number("K", c.K, {0.0, 1e9});
    c.inertia = p.number("inertia", c.inertia, {1e-4, 1e6});
    c.pivot = p.number("pivot", c.pivot, {0.0, 1.0});
    c.thickness = p.number("thickness", c.thickness, {0.01, 1.0});
    c.damping = p.number("damping", c.damping, {0.0, 1e6});
    c.theta_max = p.number("theta_max", c.theta_max, {0.0, 1.5});
    c.initial_angle = p.number("initial_angle", c.initial_angle, {-1.5, 1.5});
    c.moment_scale = p.number("moment_scale", c.moment_scale, {0.01, 100.0});
    c.static_moment = p.number("static_moment", c.static_moment, {-100.0, 100.0});
    p.finish();
  }
  {
    TableReader k = root.section("coupling");
    c.scheme = k.text("scheme", c.scheme, {"explicit", "iterative"});
    c.tolerance = k.number("tolerance", c.tolerance, {1e-14, 1.0});
    c.max_iterations = static_cast<int>(k.integer("max_iterations", c.max_iterations, 1, 1000));
    k.finish();
  }
  {
    TableReader s = root.section("simulation");
    c.preset = s.text("preset", c.preset, {"coarse", "medium", "paper"});
    c.frame = s.text("frame", c.frame, {"inertial", "heave"});
    c.solver = s.text("solver", c.solver, {"cartesian", "ogrid"});
    c.around = static_cast<int>(s.integer("around", c.around, 0, 8192));
    if (c.around % 2 != 0)
      throw InputError(s.where("around") + " must be even (a real FFT round the foil)");
    c.wall_spacing = s.number("wall_spacing", c.wall_spacing, {0.0, 0.2});
    c.growth = read_ogrid_growth(s, "growth", c.growth);
    c.outer_growth = read_ogrid_growth(s, "outer_growth", c.outer_growth);
    c.far_field = s.number("far_field", c.far_field, {2.0, 1000.0});
    c.advection_across = s.text("advection_across", c.advection_across, ogrid_upwind_names());
    c.advection_along = s.text("advection_along", c.advection_along, ogrid_upwind_names());
    c.advection_form = s.text("advection_form", c.advection_form, ogrid_form_names());
    if (const auto why =
            ogrid_scheme_conflict(c.advection_across, c.advection_along, c.advection_form);
        !why.empty())
      throw InputError(s.where("advection_form") + why);
    c.heave_box = s.number("heave_box", c.heave_box, {0.5, 6.0});
    c.re = s.number("re", c.re, {1.0, 1e7});
    c.dx = s.number("dx", c.dx, {0.0, 0.5});
    c.convection = s.text("convection", c.convection, {"", "central", "quick"});
    c.pressure_solver = s.text("pressure_solver", c.pressure_solver, {"multigrid", "direct"});
    c.pressure_tolerance = s.number("pressure_tolerance", c.pressure_tolerance, {1e-14, 1e-2});
    c.ib_corrections = static_cast<int>(s.integer("ib_corrections", c.ib_corrections, 0, 10));
    c.cfl = s.number("cfl", c.cfl, {1e-3, 1.0});
    c.transient_periods = s.number("transient_periods", c.transient_periods, {0.0, 1000.0});
    c.averaging_periods =
        static_cast<int>(s.integer("averaging_periods", c.averaging_periods, 1, 1000));
    c.ramp_time = s.number("ramp_time", c.ramp_time, {0.0, 1e4});
    c.checkpoint_every =
        static_cast<int>(s.integer("checkpoint_every", c.checkpoint_every, 1, 100000000));
    c.output_every = static_cast<int>(s.integer("output_every", c.output_every, 1, 1000000));
    c.t_end = s.number("t_end", c.t_end, {0.0, 1e7});
    c.fields_every = s.number("fields_every", c.fields_every, {0.0, 1e6});
    c.fields_x_min = s.number("fields_x_min", c.fields_x_min, {-100.0, 100.0});
    c.fields_x_max = s.number("fields_x_max", c.fields_x_max, {-100.0, 100.0});
    c.fields_y_min = s.number("fields_y_min", c.fields_y_min, {-100.0, 100.0});
    c.fields_y_max = s.number("fields_y_max", c.fields_y_max, {-100.0, 100.0});
    c.fields_frame = s.text("fields_frame", c.fields_frame, {"lab", "moving"});
    s.finish();
  }
  return c;
}

void write_wap_config(const WapConfig& c, toml::table& root) {
  root.insert_or_assign("pitch", toml::table{{"f_ratio", c.f_ratio},
                                             {"K", c.K},
                                             {"inertia", c.inertia},
                                             {"pivot", c.pivot},
                                             {"thickness", c.thickness},
                                             {"damping", c.damping},
                                             {"theta_max", c.theta_max},
                                             {"initial_angle", c.initial_angle},
                                             {"moment_scale", c.moment_scale},
                                             {"static_moment", c.static_moment}});
  root.insert_or_assign("coupling", toml::table{{"scheme", c.scheme},
                                                {"tolerance", c.tolerance},
                                                {"max_iterations", c.max_iterations}});
  root.insert_or_assign("simulation", toml::table{{"preset", c.preset},
                                                  {"frame", c.frame},
                                                  {"solver", c.solver},
                                                  {"around", c.around},
                                                  {"wall_spacing", c.wall_spacing},
                                                  {"growth", c.growth},
                                                  {"outer_growth", c.outer_growth},
                                                  {"far_field", c.far_field},
                                                  {"advection_across", c.advection_across},
                                                  {"advection_along", c.advection_along},
                                                  {"advection_form", c.advection_form},
                                                  {"heave_box", c.heave_box},
                                                  {"re", c.re},
                                                  {"dx", c.dx},
                                                  {"convection", c.convection},
                                                  {"pressure_solver", c.pressure_solver},
                                                  {"pressure_tolerance", c.pressure_tolerance},
                                                  {"ib_corrections", c.ib_corrections},
                                                  {"cfl", c.cfl},
                                                  {"transient_periods", c.transient_periods},
                                                  {"averaging_periods", c.averaging_periods},
                                                  {"ramp_time", c.ramp_time},
                                                  {"checkpoint_every", c.checkpoint_every},
                                                  {"output_every", c.output_every},
                                                  {"t_end", c.t_end},
                                                  {"fields_every", c.fields_every},
                                                  {"fields_x_min", c.fields_x_min},
                                                  {"fields_x_max", c.fields_x_max},
                                                  {"fields_y_min", c.fields_y_min},
                                                  {"fields_y_max", c.fields_y_max},
                                                  {"fields_frame", c.fields_frame}});
}

PresetGrid preset_grid(const std::string& preset) {
  if (preset == "coarse")
    return {0.025, 1.08, "quick"};
  if (preset == "medium")
    return {0.0125, 1.05, "quick"};
  if (preset == "paper")
    return {0.0045, 1.05, "central"};
  throw InputError("simulation.preset: unknown preset '" + preset +
                   "' (allowed: coarse, medium, paper)");
}

PresetOGrid preset_ogrid(const std::string& preset) {
  // Cells round the foil set the mid-chord spacing (0.016, 0.012, 0.008 C) and, at the nose,
  // the time step; the first spacing across is 4e-5 C at the nose, 5e-4 C at mid-chord.
  if (preset == "coarse")
    return {192, 1e-3};
  if (preset == "medium")
    return {256, 1e-3};
  if (preset == "paper")
    return {384, 1e-3};
  throw InputError("simulation.preset: unknown preset '" + preset +
                   "' (allowed: coarse, medium, paper)");
}

WapSetup make_wap_setup(const WaveConfig& waves, const WapConfig& w) {
  WaveConfig wc = waves;
  wc.ramp_time = w.ramp_time;
  WapSetup s{make_wave_forcing(wc), 0, 0, 0, 0, 0, 0, {}};
  if (s.forcing.f_eff <= 0.0 && w.K <= 0.0)
    throw InputError(
        "pitch.K must be given (> 0) when there is no heave (sea_state.forcing = 'none')");
  s.f_theta = w.f_ratio * s.forcing.f_eff;
  s.K = w.K > 0 ? w.K : w.inertia * std::pow(2 * std::numbers::pi * s.f_theta, 2);
  if (w.K > 0)
    s.f_theta = std::sqrt(s.K / w.inertia) / (2 * std::numbers::pi);
  s.period = s.forcing.lines.period;
  s.t_end = w.t_end > 0 ? w.t_end : (w.transient_periods + w.averaging_periods) * s.period;
  // Heave range and peak speed, sampled finely over one period.
  for (int i = 0; i <= 20000; ++i) {
    const HeaveState h = s.forcing.heave.at(w.ramp_time + s.period * i / 20000.0);
    s.h_max = std::max(s.h_max, std::abs(h.h));
    s.hdot_max = std::max(s.hdot_max, std::abs(h.hdot));
  }
  const PresetGrid pg = preset_grid(w.preset);
  FlowCase& f = s.flow;
  f.re = w.re;
  f.nu = 1.0 / w.re;
  f.convection = w.convection.empty() ? pg.convection : w.convection;
  f.pressure_solver = w.pressure_solver;
  f.pressure_tolerance = w.pressure_tolerance;
  f.ib_corrections = w.ib_corrections;
  f.solver = w.solver;
  f.shape = "ellipse";
  f.chord = 1.0;
  f.thickness = w.thickness;
  f.pivot = w.pivot;
  f.t_end = s.t_end;
  // Fixed step: free stream + peak heave speed + a trailing-edge pitch speed of 1.
  f.u_max = 1.0 + s.hdot_max + 1.0;
  f.cfl = w.cfl;
  f.max_cfl = 1.0;
  if (w.solver == "ogrid") {
    const PresetOGrid po = preset_ogrid(w.preset);
    f.ogrid.around = w.around > 0 ? w.around : po.around;
    f.ogrid.wall_spacing = w.wall_spacing > 0 ? w.wall_spacing : po.wall_spacing;
    f.ogrid.growth = w.growth > 0 ? w.growth : po.growth;
    f.ogrid.outer_growth = w.outer_growth > 0 ? w.outer_growth : po.outer_growth;
    f.ogrid.far_field = w.far_field;
    f.ogrid_advection_across = w.advection_across;
    f.ogrid_advection_along = w.advection_along;
    f.ogrid_advection_form = w.advection_form;
    return s; // the Cartesian domain and box below do not apply
  }
  // The paper's domain: 10 C x 13 C, leading edge 4.5 C from the inlet; pivot at x = 0.
  f.x_min = -w.pivot - 4.5;
  f.x_max = f.x_min + 10.0;
  f.y_min = -6.5;
  f.y_max = 6.5;
  const bool heave_frame = w.frame == "heave";
  if (!heave_frame && s.h_max + 0.8 > 6.0)
    throw InputError("the heave range +-" + std::to_string(s.h_max) +
                     " does not fit the 13 C high domain (simulation.frame = 'heave' would)");
  f.dx = w.dx > 0 ? w.dx : pg.dx;
  f.stretch = pg.stretch;
  f.box_x_min = -w.pivot - 0.25;
  f.box_x_max = 1.0 - w.pivot + 0.75;
  // In the heave frame the foil only pitches: the box holds it and its near wake (a
  // trailing edge at 0.9 C from the pivot reaches 0.45 C at 0.5 rad).
  const double half_box = heave_frame ? w.heave_box : s.h_max + 0.6;
  f.box_y_min = -half_box;
  f.box_y_max = half_box;

  const double cells = ((f.box_x_max - f.box_x_min) / f.dx) * ((f.box_y_max - f.box_y_min) / f.dx);
  if (cells > 5e7)
    throw InputError("simulation.dx: the refined box needs " +
                     std::to_string(static_cast<long long>(cells)) + " cells; the limit is 5e7");
  return s;
}

} // namespace wap
