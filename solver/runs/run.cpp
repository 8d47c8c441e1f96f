#include "run.h"

#include "atomic_file.h"
#include "checkpoint.h"
#include "control_volume.h"
#include "error.h"
#include "field_output.h"
#include "foil_flow.h"
#include "forces.h"
#include "threads.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

namespace wap {

namespace {
double shedding_frequency(const std::vector<double>& t, const std::vector<double>& y) {
  if (t.size() < 3)
    return 0.0;
  double lo = y[0], hi = y[0];
  for (double v : y) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double mid = 0.5 * (lo + hi);
  std::vector<double> up;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (y[k - 1] < mid && y[k] >= mid)
      up.push_back(t[k - 1] + (mid - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]));
  return up.size() > 2 ? static_cast<double>(up.size() - 1) / (up.back() - up.front()) : 0.0;
}

// Version 2 adds the start time (runs started from another run's flow); version 1 files
// (from rest) are still read.
constexpr CheckpointTag kTag = {'W', 'A', 'P', 'C', 'K', 'P', 'F', '2'};
constexpr CheckpointTag kTagV1 = {'W', 'A', 'P', 'C', 'K', 'P', 'F', '1'};

// Everything besides the flow's state that a resumed run needs to continue bit for bit.
struct PrescribedState {
  long long step = 0;
  long long ts_bytes = 0; // length of timeseries.csv at the checkpoint
  double max_cfl = 0.0;
  long long field_index = 0; // field outputs written so far
  Vec2 m_box[3];             // the control volume's momentum at the last three steps
  double t0 = 0.0;           // the time the run started at (0, or its source's: start_from)
  std::vector<double> head() const {
    return {static_cast<double>(step),
            static_cast<double>(ts_bytes),
            max_cfl,
            static_cast<double>(field_index),
            m_box[0].x,
            m_box[0].y,
            m_box[1].x,
            m_box[1].y,
            m_box[2].x,
            m_box[2].y,
            t0};
  }
  static PrescribedState from(const std::vector<double>& h) {
    PrescribedState r;
    r.step = static_cast<long long>(h.at(0));
    r.ts_bytes = static_cast<long long>(h.at(1));
    r.max_cfl = h.at(2);
    r.field_index = static_cast<long long>(h.at(3));
    for (int k = 0; k < 3; ++k)
      r.m_box[k] = {h.at(4 + 2 * k), h.at(5 + 2 * k)};
    r.t0 = h.size() > 10 ? h[10] : 0.0;
    return r;
  }
};
constexpr std::size_t kHeadSize = 11, kHeadSizeV1 = 10;

// A prescribed run's checkpoint (either version) into `flow`.
PrescribedState read_state(const std::filesystem::path& file, FoilFlow& flow) {
  const bool v1 = read_checkpoint_tag(file) == kTagV1;
  return PrescribedState::from(
      read_checkpoint_file(file, v1 ? kTagV1 : kTag, v1 ? kHeadSizeV1 : kHeadSize, flow));
}

} // namespace

// (run.h; the source of a run that starts from another's flow, time.start_from)
std::unique_ptr<FoilFlow> load_ogrid_run_flow(const std::string& where,
                                              const std::filesystem::path& dir) {
  const std::filesystem::path case_file = dir / "case.toml", state = dir / "checkpoint/state.bin";
  if (!std::filesystem::exists(case_file) || !std::filesystem::exists(state))
    throw InputError(where + ": " + dir.string() +
                     " is not a run directory with a checkpoint (case.toml and "
                     "checkpoint/state.bin)");
  const CaseConfig sc = load_case(case_file);
  if (!sc.flow || sc.flow->solver != "ogrid")
    throw InputError(where + ": " + case_file.string() +
                     " is not an O-grid run (flow.solver = 'ogrid'): only an O-grid flow maps "
                     "onto an O-grid");
  const FlowCase& f = *sc.flow;
  OGridFlowParams p;
  p.nu = f.viscosity();
  p.dt = 1.0; // (the source is only sampled, never stepped)
  const Vec2 U{f.u_inf, f.v_inf};
  p.freestream = [U](double) { return U; };
  apply_ogrid_scheme(f, p);
  std::unique_ptr<FoilFlow> flow =
      make_ogrid_flow(make_ogrid_spec(f), p, prescribed_pose(f, 0.0), f.ogrid_sample_dx);
  read_state(state, *flow);
  return flow;
}

namespace {

// The columns the metrics average, from the written timeseries.csv, so that a resumed run's
// metrics are those of an uninterrupted one: t, CD, CL and, with a control volume, CD_cv, CL_cv.
struct Averaged {
  std::vector<double> t, cd, cl, cd_cv, cl_cv;
};
Averaged read_averaged(const std::filesystem::path& file, double from, bool cv) {
  Averaged a;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ','))
      v.push_back(std::stod(cell));
    if (v.size() < (cv ? 15u : 13u) || v[0] < from)
      continue;
    a.t.push_back(v[0]);
    a.cd.push_back(v[7]);
    a.cl.push_back(v[8]);
    a.cd_cv.push_back(cv ? v[13] : 0.0);
    a.cl_cv.push_back(cv ? v[14] : 0.0);
  }
  return a;
}
} // namespace

int run_prescribed(const CaseConfig& c, const std::filesystem::path& out,
                   const PrescribedControl& control) {
  namespace fs = std::filesystem;
  if (!c.flow)
    throw InputError(
        "the case '" + c.name +
        "' has no flow tables ([flow], [domain], [grid], [body], ...): nothing to run");
  const FlowCase& fc = *c.flow;
  std::error_code ec;
  std::ostringstream resolved;
  resolved << "# resolved by wap: every default written out\n" << to_toml(c) << "\n";
  const fs::path ts_path = out / "timeseries.csv", ck_dir = out / "checkpoint";
  if (control.resume) {
    require_same_case(out, resolved.str());
  } else {
    fs::create_directories(out, ec);
    if (ec)
      throw std::runtime_error("cannot create the run directory " + out.string() + ": " +
                               ec.message());
    fs::remove_all(ck_dir, ec);
    write_file_atomic(out / "case.toml", resolved.str());
  }
  fs::remove(out / "metrics.json", ec); // until this run finishes, it does not look finished
  // A kill between writing and renaming an output leaves its temporary file behind.
  for (const fs::path& d : {out, out / "fields", out / "body", ck_dir})
    remove_stale_temporaries(d);
  const bool body_fitted = fc.solver == "ogrid";
  const Grid grid = body_fitted ? Grid{} : make_grid(fc);
  if (!body_fitted)
    check_memory(grid);
  const auto shape = make_shape(fc, c.directory);
  const bool heave_frame = fc.frame == "heave";
  if (heave_frame && !shape)
    throw InputError(c.name + ": flow.frame = 'heave' follows a body: [body] shape is 'none'");
  if (heave_frame && fc.control_volume)
    throw InputError(c.name + ": [control_volume] needs flow.frame = 'inertial'");
  if (body_fitted && (fc.control_volume || fc.perturbation > 0))
    throw InputError(c.name + ": [control_volume] and flow.perturbation need flow.solver = "
                              "'cartesian'");
  FlowParams params;
  params.nu = fc.viscosity();
  const Vec2 U{fc.u_inf, fc.v_inf};
  // The heave frame follows the body's y(t) - y0: the far field moves at U - (0, y'(t)).
  if (heave_frame)
    params.freestream = [U, &fc](double t) {
      return Vec2{U.x, U.y - prescribed_pose(fc, t).velocity.y};
    };
  else
    params.freestream = [U](double) { return U; };
  // The body's pose on the grid: in the heave frame without its vertical motion.
  auto grid_pose = [&](Pose p) {
    if (heave_frame) {
      p.position.y = fc.y0;
      p.velocity.y = 0.0;
      p.acceleration.y = 0.0;
    }
    return p;
  };
  params.convection = fc.convection == "quick" ? Convection::quick : Convection::central;
  const double u_scale = fc.u_max > 0 ? fc.u_max : 1.5 * std::max(std::hypot(U.x, U.y), 1.0);
  const OGridSpec ospec = make_ogrid_spec(fc);
  std::optional<OGrid> og; // the O-grid's geometry, for the step and the log
  if (body_fitted)
    og.emplace(ospec);
  OGridFlowParams op;
  op.nu = params.nu;
  op.freestream = params.freestream;
  op.max_cfl = fc.max_cfl;
  apply_ogrid_scheme(fc, op);
  if (body_fitted)
    op.dt = fc.dt > 0 ? fc.dt : ogrid_stable_dt(*og, op.nu, u_scale, fc.cfl);
  params.dt = body_fitted ? op.dt : fc.dt > 0 ? fc.dt : stable_dt(grid, params.nu, u_scale, fc.cfl);
  params.max_cfl = fc.max_cfl;
  params.poisson = poisson_options(fc);
  params.y_sides = y_sides(fc);
  params.ib_corrections = fc.ib_corrections;
  const double U_ref = fc.reference_velocity > 0
                           ? fc.reference_velocity
                           : (std::hypot(U.x, U.y) > 0 ? std::hypot(U.x, U.y) : 1.0);
  const double q = 0.5 * U_ref * U_ref * fc.reference_length;
  std::ofstream log(out / "log.txt", control.resume ? std::ios::app : std::ios::trunc);
  log << "case " << c.name << ": ";
  if (body_fitted)
    log << "body-fitted O-grid " << og->n() << " x " << og->m() + 1 << " = " << og->nodes()
        << " nodes, wall spacing " << ospec.wall_spacing << " (xi), far field " << ospec.far_field;
  else
    log << "grid " << grid.nx() << " x " << grid.ny() << " = " << grid.cells() << " cells, dx_min "
        << std::min(grid.x.min_width(), grid.y.min_width()) << ", convection " << fc.convection
        << ", " << fc.frame << " frame";
  log << ", dt " << params.dt << ", nu " << params.nu << ", " << thread_count() << " thread(s)"
      << std::endl; // a long run's log says what it runs while it runs
  const auto t_start = std::chrono::steady_clock::now();
  const std::unique_ptr<FoilFlow> flow =
      body_fitted ? make_ogrid_flow(ospec, op, prescribed_pose(fc, 0.0), fc.ogrid_sample_dx)
                  : make_cartesian_flow(grid, params, shape.get(), false);
  FoilFlow& solver = *flow;
  FlowSolver* cartesian = solver.cartesian();
  std::optional<ControlVolume> cv;
  if (fc.control_volume) {
    // read_flow_case checked it against this grid
    cv.emplace(cartesian->grid(), ControlBox{fc.cv_x_min, fc.cv_x_max, fc.cv_y_min, fc.cv_y_max});
    const ControlBox b = cv->snapped();
    log << "control volume snapped to x [" << b.x_min << ", " << b.x_max << "], y [" << b.y_min
        << ", " << b.y_max << "]\n";
  }
  const bool vortex = fc.vortex.circulation != 0.0;
  if (cartesian && (fc.perturbation > 0 || vortex))
    cartesian->set_velocity([&](double x, double y) {
      const double r2 = (x - 2.0) * (x - 2.0) + y * y;
      // the free stream of the grid's frame at t = 0 (in the heave frame U - (0, y'(0)))
      const Vec2 u0 = params.freestream(0.0) + Vec2{0.0, fc.perturbation * std::exp(-r2)};
      return vortex ? u0 + fc.vortex.velocity({x, y}) : u0;
    });
  if (vortex && solver.body_fitted())
    solver.body_fitted()->add_vorticity([&](Vec2 x) { return fc.vortex.vorticity(x); });
  if (cartesian)
    log << "pressure solver (" << fc.pressure_solver << ") set up in "
        << cartesian->poisson_factor_seconds() << " s\n";
  PrescribedState r;
  std::vector<double> scratch; // the flow's state, reused by every checkpoint
  auto write_checkpoint = [&](std::ofstream& ts) {
    ts.flush();
    r.ts_bytes = static_cast<long long>(fs::file_size(ts_path));
    write_checkpoint_file(ck_dir / "state.bin", kTag, r.head(), solver, scratch);
  };
  if (control.resume) {
    r = read_state(ck_dir / "state.bin", solver);
    if (!fs::exists(ts_path) || fs::file_size(ts_path) < static_cast<std::uintmax_t>(r.ts_bytes))
      throw InputError("cannot resume " + out.string() + ": " + ts_path.string() +
                       " is shorter than at the checkpoint");
    fs::resize_file(ts_path, static_cast<std::uintmax_t>(r.ts_bytes));
    log << "resumed at step " << r.step << std::endl;
  } else {
    if (!fc.start_from.empty()) {
      // Another run's flow, interpolated onto this grid: same body, same motion at its time.
      const std::string where = c.name + ": time.start_from";
      if (!solver.body_fitted())
        throw InputError(where + " needs flow.solver = 'ogrid'");
      const std::unique_ptr<FoilFlow> src = load_ogrid_run_flow(where, fc.start_from);
      const OGridFlow& from = *src->body_fitted();
      r.t0 = from.time();
      if (!(r.t0 < fc.t_end - params.dt))
        throw InputError(where + ": the run " + fc.start_from +
                         " is at t = " + std::to_string(r.t0) +
                         ", not before time.t_end = " + std::to_string(fc.t_end));
      const Pose pose = grid_pose(prescribed_pose(fc, r.t0)), was = from.pose();
      const double off =
          std::max({std::abs(pose.position.x - was.position.x),
                    std::abs(pose.position.y - was.position.y), std::abs(pose.angle - was.angle)});
      if (off > 1e-6)
        throw InputError(where + ": at t = " + std::to_string(r.t0) + " the body of " +
                         fc.start_from + " is " + std::to_string(off) +
                         " away from this case's pose (a different motion?)");
      try {
        solver.body_fitted()->start_from(from, pose);
      } catch (const std::invalid_argument& e) {
        throw InputError(where + ": " + e.what());
      }
      log << "started from " << fc.start_from << " at t = " << r.t0 << " (" << from.grid().n()
          << " x " << from.grid().m() + 1 << " nodes there)" << std::endl;
    }
    // CD_viscous, CL_viscous: the shear stress's part of CD and CL (the rest is pressure).
    std::ofstream(ts_path) << "t,x,y,angle,vx,vy,omega,CD,CL,CM,cfl,CD_viscous,CL_viscous"
                           << (cv ? ",CD_cv,CL_cv" : "") << "\n";
    // The box's momentum at the last three steps, for a second-order dM/dt.
    if (cv)
      r.m_box[0] = r.m_box[1] = r.m_box[2] = cv->momentum(*cartesian);
  }
  const long long steps_at_start = r.step; // this session's work, for the timings
  long long substeps = 0;                  // this session's, summed over its steps
  const auto substeps_per = [&](long long steps) {
    return steps > 0 ? double(substeps) / double(steps) : 0.0;
  };
  std::ofstream ts(ts_path, std::ios::app);
  ts.precision(12);
  // Steps from the start time (0, or the source's) to t_end.
  const long long total = static_cast<long long>(std::ceil((fc.t_end - r.t0) / params.dt - 1e-9));
  std::string status = "finished", message;
  RunProgress pr;
  pr.total_steps = total;
  pr.t_end = fc.t_end;
  pr.start_step = steps_at_start;
  // Field files at constant simulated-time spacing from t = 0, as WAP runs write them.
  const CropBox crop{fc.fields_x_min, fc.fields_x_max, fc.fields_y_min, fc.fields_y_max};
  if (!control.resume) {
    for (const fs::path& d : {out / "fields", out / "body"})
      fs::remove_all(d, ec); // a rerun into the same directory starts its series afresh
    fs::remove(out / "fields.pvd", ec);
    fs::remove(out / "body.pvd", ec);
  }
  FieldSeries series(out, control.resume ? static_cast<std::size_t>(r.field_index) : 0);
  // The physical force and moment (about the pivot) for the body at lab pose `pose`.
  auto body_forces = [&](const Pose& pose) {
    const Pose g = grid_pose(pose);
    const Forces f = solver.forces(g);
    return heave_frame ? in_accelerating_frame(f, *shape, g, {0.0, pose.acceleration.y}) : f;
  };
  auto output_fields = [&](const Pose& pose) {
    // the grid's height below the lab's: the heave frame follows the body, the inertial
    // frame (Cartesian or O-grid: the O-grid's snapshots are sampled in the lab) does not
    const double shift = heave_frame ? pose.position.y - fc.y0 : 0.0;
    CropBox box = crop;
    box.y0 -= shift;
    box.y1 -= shift;
    FieldSnapshot snap = solver.snapshot(shape.get(), grid_pose(pose), box);
    if (heave_frame)
      shift_to_lab_frame(snap, shift, pose.velocity.y, pose.acceleration.y);
    const Forces f = body_forces(pose);
    snap.CD = f.force.x / q;
    snap.CL = f.force.y / q;
    snap.CM = f.moment / (q * fc.reference_length);
    snap.h = pose.position.y;
    snap.theta = pose.angle;
    snap.CT = -snap.CD;
    series.add(static_cast<int>(r.field_index++), snap);
  };
  // One row of timeseries.csv for the step just taken (and the progress shown for it).
  auto write_row = [&](const Pose& pose, const StepStats& st) {
    const Forces f = body_forces(pose);
    const double CD = f.force.x / q, CL = f.force.y / q, CM = f.moment / (q * fc.reference_length);
    if (!std::isfinite(CD) || !std::isfinite(CL))
      throw DivergenceError("the forces became NaN at t = " + std::to_string(solver.time()));
    ts << solver.time() << "," << pose.position.x << "," << pose.position.y << "," << pose.angle
       << "," << pose.velocity.x << "," << pose.velocity.y << "," << pose.omega << "," << CD << ","
       << CL << "," << CM << "," << st.cfl << "," << f.viscous_force.x / q << ","
       << f.viscous_force.y / q;
    if (cv) {
      // One-sided second-order difference (first order on the first two steps).
      const Vec2 dmdt = solver.steps() >= 2 ? (1.0 / (2.0 * params.dt)) *
                                                  (3.0 * r.m_box[0] - 4.0 * r.m_box[1] + r.m_box[2])
                                            : (1.0 / params.dt) * (r.m_box[0] - r.m_box[1]);
      // The box's momentum counts the body's own volume at the rigid velocity (the solid
      // nodes hold it); the fluid's rate of change is the rest.
      Vec2 body_inertia;
      if (shape)
        body_inertia = shape->area() * pose.acceleration_at(pose.to_lab(shape->centroid()));
      const Vec2 f_cv = -1.0 * (dmdt - body_inertia + cv->face_term(*cartesian));
      ts << "," << f_cv.x / q << "," << f_cv.y / q;
    }
    ts << "\n";
    pr.step = solver.steps();
    pr.t = solver.time();
    pr.cd = CD;
    pr.cl = CL;
    pr.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    if (control.progress)
      control.progress(pr);
  };
  try {
    if (fc.fields_every > 0 && !control.resume)
      output_fields(prescribed_pose(fc, r.t0));
    for (long long n = r.step; n < total; ++n) {
      if (control.stop_requested && control.stop_requested()) {
        write_checkpoint(ts);
        log << "stopped on request at step " << n << "; checkpoint written (this session "
            << n - steps_at_start << " steps, " << substeps_per(n - steps_at_start)
            << " substeps per step)" << std::endl;
        return 4;
      }
      const Pose pose = prescribed_pose(fc, solver.time() + params.dt);
      const StepStats st = solver.step(grid_pose(pose));
      substeps += st.substeps;
      r.step = n + 1;
      r.max_cfl = std::max(r.max_cfl, st.cfl);
      if (fc.fields_every > 0 &&
          solver.time() - r.t0 >=
              static_cast<double>(r.field_index) * fc.fields_every - 0.5 * params.dt)
        output_fields(pose);
      if (cv) {
        r.m_box[2] = r.m_box[1];
        r.m_box[1] = r.m_box[0];
        r.m_box[0] = cv->momentum(*cartesian);
      }
      if (solver.steps() % fc.every == 0 || n + 1 == total)
        write_row(pose, st);
      // After this step's outputs, so that the resumed run writes the next step's.
      // (and at the end: a finished run is a source for time.start_from)
      if (r.step % fc.checkpoint_every == 0 || r.step == total)
        write_checkpoint(ts);
    }
  } catch (const DivergenceError& e) {
    status = "diverged";
    message = e.what();
    log << "diverged: " << message << "\n";
  }
  ts.close();
  if (!ts)
    throw std::runtime_error("cannot write " + ts_path.string() + " (disk full?)");
  const Averaged avg = read_averaged(ts_path, fc.average_from, cv.has_value());
  const std::vector<double>&tt = avg.t, &cd = avg.cd, &cl = avg.cl, &cd_cv = avg.cd_cv,
        &cl_cv = avg.cl_cv;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  nlohmann::json m;
  m["status"] = status;
  if (!message.empty())
    m["message"] = message;
  m["case"] = c.name;
  m["solver"] = fc.solver;
  m["frame"] = body_fitted ? "body" : fc.frame;
  m["cells"] = solver.cells();
  if (body_fitted) {
    m["nx"] = og->n();                                     // round the body
    m["ny"] = og->m() + 1;                                 // across
    m["dx_min"] = fc.thickness * 0.5 * ospec.wall_spacing; // first cell at the nose
  } else {
    m["nx"] = grid.nx();
    m["ny"] = grid.ny();
    m["dx_min"] = std::min(grid.x.min_width(), grid.y.min_width());
  }
  m["dt"] = params.dt;
  m["steps"] = solver.steps();
  m["t_end"] = solver.time();
  m["nu"] = params.nu;
  // The O-grid has its own schemes: upwinded vorticity advection, a direct streamfunction solve.
  m["convection"] = body_fitted ? ogrid_advection_name(op) : fc.convection;
  m["max_cfl"] = r.max_cfl;
  m["threads"] = thread_count();
  // This session's work: a resumed run times its own steps.
  const long long timed = solver.steps() - steps_at_start;
  m["wall_s"] = wall;
  m["timed_steps"] = timed;
  m["ns_per_cell_step"] = timed > 0 ? 1e9 * wall / (double(timed) * solver.cells()) : 0;
  // What a step cost in solves: the O-grid splits steps where the flow is fast (1 otherwise).
  m["substeps_per_step"] = substeps_per(timed);
  m["average_from"] = fc.average_from;
  m["pressure"] = {{"solver", body_fitted ? "fft-tridiagonal" : fc.pressure_solver},
                   {"tolerance", fc.pressure_tolerance},
                   {"iterations_per_step",
                    timed > 0 ? double(solver.pressure_iterations()) / double(timed) : 0.0}};
  if (!cd.empty()) {
    double mcd = 0, mcl = 0, lo = cl[0], hi = cl[0];
    for (std::size_t k = 0; k < cd.size(); ++k) {
      mcd += cd[k];
      mcl += cl[k];
      lo = std::min(lo, cl[k]);
      hi = std::max(hi, cl[k]);
    }
    m["CD_mean"] = mcd / cd.size();
    m["CL_mean"] = mcl / cl.size();
    m["CL_amplitude"] = 0.5 * (hi - lo);
    m["CT_mean"] = -mcd / cd.size();
    m["St"] = shedding_frequency(tt, cl) * fc.reference_length / U_ref;
    if (cv) {
      const ControlBox b = cv->snapped();
      const auto [lo_cv, hi_cv] = std::minmax_element(cl_cv.begin(), cl_cv.end());
      double s_cd = 0, s_cl = 0;
      for (std::size_t k = 0; k < cd_cv.size(); ++k) {
        s_cd += cd_cv[k];
        s_cl += cl_cv[k];
      }
      m["control_volume"] = {{"box", {b.x_min, b.x_max, b.y_min, b.y_max}},
                             {"CD_mean", s_cd / cd_cv.size()},
                             {"CL_mean", s_cl / cl_cv.size()},
                             {"CL_amplitude", 0.5 * (*hi_cv - *lo_cv)}};
    }
  }
  write_file_atomic(out / "metrics.json", m.dump(2) + "\n");
  log << status << " after " << solver.steps() << " steps in " << wall << " s (this session "
      << timed << " steps, " << substeps_per(timed) << " substeps per step)\n";
  return status == "finished" ? 0 : 3;
}

} // namespace wap
