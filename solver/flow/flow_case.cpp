#include "flow_case.h"

#include "control_volume.h"
#include "error.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wap {

FlowParams::Sides y_sides(const FlowCase& c) {
  if (c.y_sides == "no_slip")
    return FlowParams::Sides::no_slip;
  if (c.y_sides == "slip")
    return FlowParams::Sides::slip;
  if (c.y_sides == "open")
    return FlowParams::Sides::open;
  return FlowParams::Sides::free_stream;
}

PoissonOptions poisson_options(const FlowCase& c) {
  PoissonOptions o;
  o.method = c.pressure_solver == "direct" ? PoissonMethod::direct : PoissonMethod::multigrid;
  o.tolerance = c.pressure_tolerance;
  return o;
}

FlowCase read_flow_case(TableReader& root) {
  FlowCase c;
  const double inf = Range{}.hi;
  const Range any{-1e6, 1e6}, pos{0.0, inf, true}, nonneg{0.0, 1e6};
  {
    TableReader f = root.section("flow");
    c.re = f.number("re", c.re, {1e-3, 1e8});
    c.nu = f.number("nu", c.nu, {0.0, 1e3});
    c.u_inf = f.number("u_inf", c.u_inf, any);
    c.v_inf = f.number("v_inf", c.v_inf, any);
    c.convection = f.text("convection", c.convection, {"central", "quick"});
    c.perturbation = f.number("perturbation", c.perturbation, {0.0, 10.0});
    c.pressure_solver = f.text("pressure_solver", c.pressure_solver, {"multigrid", "direct"});
    c.pressure_tolerance = f.number("pressure_tolerance", c.pressure_tolerance, {1e-14, 1e-2});
    c.ib_corrections = static_cast<int>(f.integer("ib_corrections", c.ib_corrections, 0, 10));
    c.solver = f.text("solver", c.solver, {"cartesian", "ogrid"});
    c.frame = f.text("frame", c.frame, {"inertial", "heave"});
    if (c.frame == "heave" && c.solver != "cartesian")
      throw InputError(f.where("frame") + " = 'heave' needs solver = 'cartesian' (the O-grid "
                                          "always moves with the body)");
    f.finish();
    if (c.nu == 0.0 && std::hypot(c.u_inf, c.v_inf) == 0.0)
      throw InputError(f.where("nu") + " must be > 0 when the free stream is zero");
  }
  {
    TableReader d = root.section("domain");
    c.x_min = d.number("x_min", c.x_min, any);
    c.x_max = d.number("x_max", c.x_max, any);
    c.y_min = d.number("y_min", c.y_min, any);
    c.y_max = d.number("y_max", c.y_max, any);
    c.periodic_x = d.boolean("periodic_x", c.periodic_x);
    c.periodic_y = d.boolean("periodic_y", c.periodic_y);
    c.y_sides = d.text("y_sides", c.y_sides, {"free_stream", "no_slip", "slip", "open"});
    d.finish();
    if (!(c.x_max > c.x_min))
      throw InputError(d.where("x_max") + " must be > domain.x_min");
    if (!(c.y_max > c.y_min))
      throw InputError(d.where("y_max") + " must be > domain.y_min");
  }
  {
    TableReader g = root.section("grid");
    c.box_x_min = g.number("box_x_min", c.box_x_min, any);
    c.box_x_max = g.number("box_x_max", c.box_x_max, any);
    c.box_y_min = g.number("box_y_min", c.box_y_min, any);
    c.box_y_max = g.number("box_y_max", c.box_y_max, any);
    c.dx = g.number("dx", c.dx, {1e-5, 10.0});
    c.stretch = g.number("stretch", c.stretch, {1.0, 1.5});
    g.finish();
    if (!(c.x_min <= c.box_x_min && c.box_x_min < c.box_x_max && c.box_x_max <= c.x_max))
      throw InputError(g.where("box_x_min") + ": the refined box must lie inside the domain");
    if (!(c.y_min <= c.box_y_min && c.box_y_min < c.box_y_max && c.box_y_max <= c.y_max))
      throw InputError(g.where("box_y_min") + ": the refined box must lie inside the domain");
    const double cells =
        ((c.box_x_max - c.box_x_min) / c.dx) * ((c.box_y_max - c.box_y_min) / c.dx);
    // About 40 doubles per cell (fields, AB2 history, the Cholesky factor).
    if (cells > 5e7)
      throw InputError(g.where("dx") + ": the refined box alone needs " +
                       std::to_string(static_cast<long long>(cells)) + " cells (about " +
                       std::to_string(static_cast<long long>(cells * 40 * 8 / 1e9)) +
                       " GB); the limit is 5e7 cells");
  }
  {
    TableReader b = root.section("body");
    c.shape = b.text("shape", c.shape, {"circle", "ellipse", "polygon", "none"});
    c.diameter = b.number("diameter", c.diameter, pos);
    c.chord = b.number("chord", c.chord, pos);
    c.thickness = b.number("thickness", c.thickness, pos);
    c.pivot = b.number("pivot", c.pivot, {0.0, 1.0});
    c.polygon_file = b.text("polygon_file", c.polygon_file);
    b.finish();
    if (c.shape == "polygon" && c.polygon_file.empty())
      throw InputError(b.where("polygon_file") + " is needed for shape = 'polygon'");
  }
  if (c.solver == "ogrid" && c.shape != "ellipse")
    throw InputError(root.where("flow") + ".solver = 'ogrid' needs body.shape = 'ellipse' (the "
                                          "O-grid is built in the ellipse's elliptic coordinates)");
  {
    TableReader o = root.section("ogrid");
    OGridSpec& g = c.ogrid;
    g.around = static_cast<int>(o.integer("around", g.around, 16, 8192));
    if (g.around % 2 != 0)
      throw InputError(o.where("around") + " must be even (a real FFT round the body)");
    g.wall_spacing = o.number("wall_spacing", g.wall_spacing, {1e-5, 0.2});
    g.growth = o.number("growth", g.growth, {1.0, 1.5});
    g.aspect = o.number("aspect", g.aspect, {0.25, 5.0});
    g.far_field = o.number("far_field", g.far_field, {2.0, 1000.0});
    g.outer_from = o.number("outer_from", g.outer_from, {0.01, 1000.0});
    g.outer_growth = o.number("outer_growth", g.outer_growth, {1.0, 1.5});
    std::string across = c.ogrid_advection_across, along = c.ogrid_advection_along;
    if (o.has("advection"))
      across = along = o.text("advection", across, ogrid_upwind_names());
    c.ogrid_advection_across = o.text("advection_across", across, ogrid_upwind_names());
    c.ogrid_advection_along = o.text("advection_along", along, ogrid_upwind_names());
    c.ogrid_advection_form = o.text("advection_form", c.ogrid_advection_form, ogrid_form_names());
    if (const auto why = ogrid_scheme_conflict(c.ogrid_advection_across, c.ogrid_advection_along,
                                               c.ogrid_advection_form);
        !why.empty())
      throw InputError(o.where("advection_form") + why);
    c.ogrid_sample_dx = o.number("sample_dx", c.ogrid_sample_dx, {1e-4, 1.0});
    o.finish();
    if (c.solver == "ogrid") {
      if (!(c.thickness < c.chord))
        throw InputError(root.where("body") + ".thickness must be < body.chord for the O-grid");
      if (!(g.far_field > c.chord))
        throw InputError(o.where("far_field") + " must exceed the chord");
      if (!(g.outer_from > 0.5 * c.chord))
        throw InputError(o.where("outer_from") + " must exceed half the chord");
    }
  }
  {
    TableReader m = root.section("motion");
    c.motion = m.text("kind", c.motion, {"fixed", "harmonic", "translate", "table"});
    c.motion_file = m.text("file", c.motion_file);
    if (c.motion == "table") {
      if (c.motion_file.empty())
        throw InputError(m.where("file") + " is needed for kind = 'table' (rows 't x y angle')");
      std::filesystem::path file = c.motion_file;
      if (file.is_relative())
        file = std::filesystem::absolute(std::filesystem::path(m.file()).parent_path() / file);
      c.motion_file = file.lexically_normal().string();
      c.path = std::make_shared<const MotionPath>(MotionPath::from_file(c.motion_file));
    }
    c.x0 = m.number("x0", c.x0, any);
    c.y0 = m.number("y0", c.y0, any);
    c.angle0 = m.number("angle0", c.angle0, {-7.0, 7.0});
    c.vx = m.number("vx", c.vx, any);
    c.vy = m.number("vy", c.vy, any);
    c.x_amp = m.number("x_amp", c.x_amp, any);
    c.x_freq = m.number("x_freq", c.x_freq, nonneg);
    c.x_phase = m.number("x_phase", c.x_phase, any);
    c.y_amp = m.number("y_amp", c.y_amp, any);
    c.y_freq = m.number("y_freq", c.y_freq, nonneg);
    c.y_phase = m.number("y_phase", c.y_phase, any);
    c.angle_amp = m.number("angle_amp", c.angle_amp, {-3.2, 3.2});
    c.angle_freq = m.number("angle_freq", c.angle_freq, nonneg);
    c.angle_phase = m.number("angle_phase", c.angle_phase, any);
    m.finish();
  }
  {
    TableReader t = root.section("time");
    c.dt = t.number("dt", c.dt, {0.0, 10.0});
    c.cfl = t.number("cfl", c.cfl, {1e-3, 1.0});
    c.u_max = t.number("u_max", c.u_max, {0.0, 1e3});
    c.t_end = t.number("t_end", c.t_end, {0.0, 1e7});
    c.max_cfl = t.number("max_cfl", c.max_cfl, {0.01, 100.0});
    c.start_from = t.text("start_from", c.start_from);
    if (!c.start_from.empty()) {
      std::filesystem::path dir = c.start_from;
      if (dir.is_relative())
        dir = std::filesystem::absolute(std::filesystem::path(t.file()).parent_path() / dir);
      c.start_from = dir.lexically_normal().string();
    }
    t.finish();
    if (c.path && c.t_end > c.path->t_last() + 1e-12)
      throw InputError(t.where("t_end") + " = " + std::to_string(c.t_end) +
                       " is beyond the motion file's last time " +
                       std::to_string(c.path->t_last()) + " (" + c.motion_file + ")");
  }
  {
    TableReader o = root.section("output");
    c.every = static_cast<int>(o.integer("every", c.every, 1, 1000000));
    c.checkpoint_every =
        static_cast<int>(o.integer("checkpoint_every", c.checkpoint_every, 1, 100000000));
    c.reference_length = o.number("reference_length", c.reference_length, pos);
    c.reference_velocity = o.number("reference_velocity", c.reference_velocity, {0.0, 1e6});
    c.average_from = o.number("average_from", c.average_from, {0.0, 1e7});
    c.fields_every = o.number("fields_every", c.t_end / 50.0, {0.0, 1e6});
    c.fields_x_min = o.number("fields_x_min", c.fields_x_min, {-1000.0, 1000.0});
    c.fields_x_max = o.number("fields_x_max", c.fields_x_max, {-1000.0, 1000.0});
    c.fields_y_min = o.number("fields_y_min", c.fields_y_min, {-1000.0, 1000.0});
    c.fields_y_max = o.number("fields_y_max", c.fields_y_max, {-1000.0, 1000.0});
    if (!(c.fields_x_max > c.fields_x_min))
      throw InputError(o.where("fields_x_max") + " must be greater than fields_x_min");
    if (!(c.fields_y_max > c.fields_y_min))
      throw InputError(o.where("fields_y_max") + " must be greater than fields_y_min");
    o.finish();
  }
  {
    TableReader v = root.section("vortex");
    c.vortex.centre.x = v.number("x", c.vortex.centre.x, any);
    c.vortex.centre.y = v.number("y", c.vortex.centre.y, any);
    c.vortex.circulation = v.number("circulation", c.vortex.circulation, {-100.0, 100.0});
    c.vortex.radius = v.number("radius", c.vortex.radius, {1e-3, 10.0});
    v.finish();
  }
  if (root.has("control_volume")) {
    TableReader v = root.section("control_volume");
    c.control_volume = true;
    const Range inside_x{c.x_min, c.x_max, true, true}, inside_y{c.y_min, c.y_max, true, true};
    for (const char* key : {"x_min", "x_max", "y_min", "y_max"})
      if (!v.has(key))
        throw InputError(v.where(key) + " is needed: the box is given by x_min, x_max, y_min, "
                                        "y_max (inside the domain, round the body)");
    c.cv_x_min = v.number("x_min", 0.0, inside_x);
    c.cv_x_max = v.number("x_max", 0.0, inside_x);
    c.cv_y_min = v.number("y_min", 0.0, inside_y);
    c.cv_y_max = v.number("y_max", 0.0, inside_y);
    v.finish();
    if (!(c.cv_x_min < c.cv_x_max))
      throw InputError(v.where("x_max") + " must be > control_volume.x_min");
    if (!(c.cv_y_min < c.cv_y_max))
      throw InputError(v.where("y_max") + " must be > control_volume.y_min");
    try {
      const Grid grid = make_grid(c);
      ControlVolume(grid, {c.cv_x_min, c.cv_x_max, c.cv_y_min, c.cv_y_max});
    } catch (const std::invalid_argument& e) {
      throw InputError(v.where("x_min") + ": " + e.what());
    }
  }
  return c;
}

void write_flow_case(const FlowCase& c, toml::table& root) {
  root.insert_or_assign("flow", toml::table{{"re", c.re},
                                            {"nu", c.nu},
                                            {"u_inf", c.u_inf},
                                            {"v_inf", c.v_inf},
                                            {"convection", c.convection},
                                            {"perturbation", c.perturbation},
                                            {"pressure_solver", c.pressure_solver},
                                            {"pressure_tolerance", c.pressure_tolerance},
                                            {"ib_corrections", c.ib_corrections},
                                            {"solver", c.solver},
                                            {"frame", c.frame}});
  if (c.solver == "ogrid")
    root.insert_or_assign("ogrid", toml::table{{"around", c.ogrid.around},
                                               {"wall_spacing", c.ogrid.wall_spacing},
                                               {"growth", c.ogrid.growth},
                                               {"aspect", c.ogrid.aspect},
                                               {"far_field", c.ogrid.far_field},
                                               {"outer_from", c.ogrid.outer_from},
                                               {"outer_growth", c.ogrid.outer_growth},
                                               {"advection_across", c.ogrid_advection_across},
                                               {"advection_along", c.ogrid_advection_along},
                                               {"advection_form", c.ogrid_advection_form},
                                               {"sample_dx", c.ogrid_sample_dx}});
  root.insert_or_assign("domain", toml::table{{"x_min", c.x_min},
                                              {"x_max", c.x_max},
                                              {"y_min", c.y_min},
                                              {"y_max", c.y_max},
                                              {"periodic_x", c.periodic_x},
                                              {"periodic_y", c.periodic_y},
                                              {"y_sides", c.y_sides}});
  root.insert_or_assign("grid", toml::table{{"box_x_min", c.box_x_min},
                                            {"box_x_max", c.box_x_max},
                                            {"box_y_min", c.box_y_min},
                                            {"box_y_max", c.box_y_max},
                                            {"dx", c.dx},
                                            {"stretch", c.stretch}});
  root.insert_or_assign("body", toml::table{{"shape", c.shape},
                                            {"diameter", c.diameter},
                                            {"chord", c.chord},
                                            {"thickness", c.thickness},
                                            {"pivot", c.pivot},
                                            {"polygon_file", c.polygon_file}});
  root.insert_or_assign("motion", toml::table{{"kind", c.motion},
                                              {"file", c.motion_file},
                                              {"x0", c.x0},
                                              {"y0", c.y0},
                                              {"angle0", c.angle0},
                                              {"vx", c.vx},
                                              {"vy", c.vy},
                                              {"x_amp", c.x_amp},
                                              {"x_freq", c.x_freq},
                                              {"x_phase", c.x_phase},
                                              {"y_amp", c.y_amp},
                                              {"y_freq", c.y_freq},
                                              {"y_phase", c.y_phase},
                                              {"angle_amp", c.angle_amp},
                                              {"angle_freq", c.angle_freq},
                                              {"angle_phase", c.angle_phase}});
  root.insert_or_assign("time", toml::table{{"dt", c.dt},
                                            {"cfl", c.cfl},
                                            {"u_max", c.u_max},
                                            {"t_end", c.t_end},
                                            {"max_cfl", c.max_cfl}});
  if (!c.start_from.empty()) // (written only when set: from-rest cases keep their text)
    root["time"].as_table()->insert_or_assign("start_from", c.start_from);
  root.insert_or_assign("output", toml::table{{"every", c.every},
                                              {"checkpoint_every", c.checkpoint_every},
                                              {"reference_length", c.reference_length},
                                              {"reference_velocity", c.reference_velocity},
                                              {"average_from", c.average_from},
                                              {"fields_every", c.fields_every},
                                              {"fields_x_min", c.fields_x_min},
                                              {"fields_x_max", c.fields_x_max},
                                              {"fields_y_min", c.fields_y_min},
                                              {"fields_y_max", c.fields_y_max}});
  if (c.vortex.circulation != 0.0)
    root.insert_or_assign("vortex", toml::table{{"x", c.vortex.centre.x},
                                                {"y", c.vortex.centre.y},
                                                {"circulation", c.vortex.circulation},
                                                {"radius", c.vortex.radius}});
  if (c.control_volume)
    root.insert_or_assign("control_volume", toml::table{{"x_min", c.cv_x_min},
                                                        {"x_max", c.cv_x_max},
                                                        {"y_min", c.cv_y_min},
                                                        {"y_max", c.cv_y_max}});
}

Grid make_grid(const FlowCase& c) {
  Grid g;
  g.x = stretched_axis(c.x_min, c.x_max, c.box_x_min, c.box_x_max, c.dx, c.stretch);
  g.y = stretched_axis(c.y_min, c.y_max, c.box_y_min, c.box_y_max, c.dx, c.stretch);
  g.periodic_x = c.periodic_x;
  g.periodic_y = c.periodic_y;
  return g;
}

void apply_ogrid_scheme(const FlowCase& c, OGridFlowParams& p) {
  p.advection_across = ogrid_upwind_order(c.ogrid_advection_across);
  p.advection_along = ogrid_upwind_order(c.ogrid_advection_along);
  p.advection_form = ogrid_advection_form(c.ogrid_advection_form);
}

OGridSpec make_ogrid_spec(const FlowCase& c) {
  OGridSpec s = c.ogrid;
  s.a = 0.5 * c.chord;
  s.b = 0.5 * c.thickness;
  s.centre = {0.5 * c.chord - c.pivot * c.chord, 0.0};
  return s;
}

std::unique_ptr<Shape> make_shape(const FlowCase& c, const std::string& case_dir) {
  if (c.shape == "none")
    return nullptr;
  if (c.shape == "circle")
    return make_ellipse(0.5 * c.diameter, 0.5 * c.diameter, {0, 0});
  if (c.shape == "ellipse") // body frame origin at the pivot, chord along +x
    return make_ellipse(0.5 * c.chord, 0.5 * c.thickness, {0.5 * c.chord - c.pivot * c.chord, 0});
  std::filesystem::path file = c.polygon_file;
  if (file.is_relative())
    file = std::filesystem::path(case_dir) / file;
  std::ifstream in(file);
  if (!in)
    throw InputError("body.polygon_file: cannot open " + file.string());
  std::vector<Vec2> v;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream s(line);
    Vec2 p;
    if (!(s >> p.x >> p.y) || !std::isfinite(p.x) || !std::isfinite(p.y))
      throw InputError(file.string() + ":" + std::to_string(lineno) + ": expected 'x y'");
    v.push_back(p);
  }
  return make_polygon(std::move(v));
}

Pose prescribed_pose(const FlowCase& c, double t) {
  Pose p;
  p.position = {c.x0, c.y0};
  p.angle = c.angle0;
  if (c.motion == "table" && c.path) {
    const Pose q = c.path->at(t);
    p.position = p.position + q.position;
    p.angle += q.angle;
    p.velocity = q.velocity;
    p.omega = q.omega;
    p.acceleration = q.acceleration;
    p.alpha = q.alpha;
  } else if (c.motion == "translate") {
    p.position = p.position + t * Vec2{c.vx, c.vy};
    p.velocity = {c.vx, c.vy};
  } else if (c.motion == "harmonic") {
    auto osc = [t](double amp, double f, double ph, double& x, double& dx, double& ddx) {
      const double w = 2 * M_PI * f;
      x += amp * std::sin(w * t + ph);
      dx += amp * w * std::cos(w * t + ph);
      ddx += -amp * w * w * std::sin(w * t + ph);
    };
    osc(c.x_amp, c.x_freq, c.x_phase, p.position.x, p.velocity.x, p.acceleration.x);
    osc(c.y_amp, c.y_freq, c.y_phase, p.position.y, p.velocity.y, p.acceleration.y);
    osc(c.angle_amp, c.angle_freq, c.angle_phase, p.angle, p.omega, p.alpha);
  }
  return p;
}

} // namespace wap
