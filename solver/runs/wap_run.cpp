#include "wap_run.h"

#include "atomic_file.h"
#include "checkpoint.h"
#include "error.h"
#include "foil_flow.h"
#include "forces.h"
#include "lev_model.h"
#include "metrics.h"
#include "pitch.h"
#include "threads.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

namespace wap {

namespace {
namespace fs = std::filesystem;
// Version 2 (fortieth session) adds the previous step's moment, for the coupling's predictor;
// a version-1 checkpoint resumes with the lagged moment on its first step.
constexpr CheckpointTag kTagV1 = {'W', 'A', 'P', 'C', 'K', 'P', 'T', '1'};
constexpr CheckpointTag kTag = {'W', 'A', 'P', 'C', 'K', 'P', 'T', '2'};
constexpr std::size_t kHeadSizeV1 = 11, kHeadSize = 13;

// Everything besides the flow fields that a resumed run needs to continue bit for bit.
struct RunState {
  long long step = 0;
  PitchState pitch;
  double CM = 0.0;
  double CM_prev = 0.0; // the moment one step before CM (valid when has_prev)
  bool has_prev = false;
  long long ts_bytes = 0; // length of timeseries.csv at the checkpoint
  double max_cfl = 0.0;
  long long iterations = 0, max_iterations = 0, unconverged = 0;
  long long field_index = 0; // outputs written so far; the next is due at index * interval
};

void write_checkpoint(const fs::path& dir, const RunState& r, const FoilFlow& flow,
                      std::vector<double>& scratch) {
  const std::vector<double> head = {static_cast<double>(r.step),
                                    r.pitch.theta,
                                    r.pitch.omega,
                                    r.pitch.alpha,
                                    r.CM,
                                    static_cast<double>(r.ts_bytes),
                                    r.max_cfl,
                                    static_cast<double>(r.iterations),
                                    static_cast<double>(r.max_iterations),
                                    static_cast<double>(r.unconverged),
                                    static_cast<double>(r.field_index),
                                    r.CM_prev,
                                    r.has_prev ? 1.0 : 0.0};
  write_checkpoint_file(dir / "state.bin", kTag, head, flow, scratch);
}

RunState read_checkpoint(const fs::path& file, FoilFlow& flow) {
  const bool v1 = read_checkpoint_tag(file) == kTagV1;
  const std::vector<double> head =
      read_checkpoint_file(file, v1 ? kTagV1 : kTag, v1 ? kHeadSizeV1 : kHeadSize, flow);
  RunState r;
  r.step = static_cast<long long>(head[0]);
  r.pitch = {head[1], head[2], head[3]};
  r.CM = head[4];
  r.ts_bytes = static_cast<long long>(head[5]);
  r.max_cfl = head[6];
  r.iterations = static_cast<long long>(head[7]);
  r.max_iterations = static_cast<long long>(head[8]);
  r.unconverged = static_cast<long long>(head[9]);
  r.field_index = static_cast<long long>(head[10]);
  if (!v1) {
    r.CM_prev = head[11];
    r.has_prev = head[12] != 0.0;
  }
  return r;
}

// Columns t, CT, theta of timeseries.csv.
void read_series(const fs::path& p, std::vector<double>& t, std::vector<double>& ct,
                 std::vector<double>& th, std::vector<double>& cl) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    double v[11];
    std::istringstream s(line);
    char comma;
    for (int k = 0; k < 11; ++k) {
      s >> v[k];
      if (k < 10)
        s >> comma;
    }
    if (!s)
      continue;
    t.push_back(v[0]);
    th.push_back(v[4]);
    ct.push_back(v[6]);
    cl.push_back(v[7]);
  }
}
} // namespace

int run_wap(const CaseConfig& c, const fs::path& out, const RunControl& control) {
  if (!c.wap)
    throw InputError("the case '" + c.name + "' has no [pitch]/[simulation] tables");
  const WapConfig& w = *c.wap;
  const WapSetup s = make_wap_setup(c.waves, w);
  const bool body_fitted = s.flow.solver == "ogrid";
  const Grid grid = body_fitted ? Grid{} : make_grid(s.flow);
  if (!body_fitted)
    check_memory(grid);
  const auto shape = make_shape(s.flow, c.directory);
  FlowParams fp;
  fp.nu = s.flow.nu;
  // The O-grid always moves with the foil: no frame to choose.
  const bool heave_frame = w.frame == "heave" && !body_fitted;
  // In the heave-following frame the far field moves at -hdot(t) past a foil that only
  // pitches.
  const HeaveSignal& heave = s.forcing.heave;
  if (heave_frame)
    fp.freestream = [&heave](double t) { return Vec2{1.0, -heave.at(t).hdot}; };
  else
    fp.freestream = [](double) { return Vec2{1.0, 0.0}; };
  fp.convection = s.flow.convection == "quick" ? Convection::quick : Convection::central;
  const OGridSpec ospec = make_ogrid_spec(s.flow);
  std::optional<OGrid> og; // the O-grid's geometry, for the step and the log
  OGridFlowParams op;
  if (body_fitted) {
    og.emplace(ospec);
    op.nu = fp.nu;
    op.dt = ogrid_stable_dt(*og, op.nu, s.flow.u_max, w.cfl);
    op.max_cfl = s.flow.max_cfl;
    apply_ogrid_scheme(s.flow, op);
  } else {
    fp.dt = stable_dt(grid, fp.nu, s.flow.u_max, w.cfl);
    fp.max_cfl = s.flow.max_cfl;
    fp.poisson = poisson_options(s.flow);
    fp.ib_corrections = s.flow.ib_corrections;
  }
  const double dt = body_fitted ? op.dt : fp.dt;
  const long long total = static_cast<long long>(std::ceil(s.t_end / dt - 1e-9));

  // The case as run: every default written out, and on the O-grid the grid the preset gave
  // written into its own keys, so that the run directory keeps its grid when a later binary's
  // presets change (as the growth across did in the forty-first session).
  CaseConfig as_run = c;
  if (body_fitted) {
    WapConfig& grid_keys = *as_run.wap;
    grid_keys.around = s.flow.ogrid.around;
    grid_keys.wall_spacing = s.flow.ogrid.wall_spacing;
    grid_keys.growth = s.flow.ogrid.growth;
    grid_keys.outer_growth = s.flow.ogrid.outer_growth;
  }
  const auto case_text = [](const CaseConfig& k) {
    std::ostringstream t;
    t << "# resolved by wap: every default written out\n" << to_toml(k) << "\n";
    return t.str();
  };
  const std::string resolved = case_text(as_run);
  const fs::path ts_path = out / "timeseries.csv", ck_dir = out / "checkpoint";
  // A run directory written before the O-grid was written out holds the preset's zeros: it
  // resumes on this binary's presets, which its checkpoint then has to fit.
  bool written_before_the_grid = false;
  if (control.resume) {
    written_before_the_grid =
        body_fitted && !same_case(out, resolved) && same_case(out, case_text(c));
    if (!written_before_the_grid)
      require_same_case(out, resolved);
  } else {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec)
      throw std::runtime_error("cannot create " + out.string() + ": " + ec.message());
    fs::remove(out / "metrics.json", ec);
    fs::remove_all(ck_dir, ec);
    write_file_atomic(out / "case.toml", resolved);
  }
  // A kill between writing and renaming an output leaves its temporary file behind.
  for (const fs::path& d : {out, out / "fields", out / "body", ck_dir})
    remove_stale_temporaries(d);
  std::ofstream log(out / "log.txt", control.resume ? std::ios::app : std::ios::trunc);
  const auto wall0 = std::chrono::steady_clock::now();
  const bool iterative = w.scheme != "explicit";
  std::unique_ptr<FoilFlow> flow_ptr;
  if (body_fitted) {
    const HeaveState h0 = s.forcing.heave.at(0.0);
    Pose p0;
    p0.position = {0.0, h0.h};
    p0.velocity = {0.0, h0.hdot};
    p0.acceleration = {0.0, h0.hddot};
    p0.angle = w.initial_angle;
    flow_ptr = make_ogrid_flow(ospec, op, p0, s.flow.ogrid_sample_dx);
  } else {
    flow_ptr = make_cartesian_flow(grid, fp, shape.get(), iterative);
  }
  FoilFlow& flow = *flow_ptr;
  // The force and the moment about the pivot; in the heave frame corrected for the
  // frame's acceleration (the solver has no fictitious force, see in_accelerating_frame).
  auto force_on_foil = [&](const Pose& pose, const HeaveState& h) {
    const Forces f = flow.forces(pose);
    return heave_frame ? in_accelerating_frame(f, *shape, pose, {0.0, h.hddot}) : f;
  };
  RunState r;
  std::vector<double> scratch;
  if (control.resume) {
    try {
      r = read_checkpoint(ck_dir / "state.bin", flow);
    } catch (const InputError& e) {
      // A run that took its O-grid from a preset resumes on the preset of this binary; the
      // presets' growth across changed in the forty-first session (1.03 -> 1.015).
      if (written_before_the_grid && w.growth <= 0.0)
        throw InputError(std::string(e.what()) +
                         " (the O-grid presets' growth across is 1.015 since the forty-first "
                         "session, 1.03 before: a run made before then resumes with "
                         "simulation.growth = 1.03 written into its case.toml)");
      throw;
    }
    fs::resize_file(ts_path, static_cast<std::uintmax_t>(r.ts_bytes));
    log << "resumed at step " << r.step << "\n";
  } else {
    r.pitch.theta = w.initial_angle;
    r.pitch.alpha = -s.K * w.initial_angle / w.inertia;
    std::ofstream(ts_path) << "t,h,hdot,hddot,theta,thetadot,CT,CL,CM,cfl,iterations\n";
    r.ts_bytes = static_cast<long long>(fs::file_size(ts_path));
  }
  // This session's work, for the performance block: a resumed run's wall time starts anew.
  const long long fluid_steps_at_start = r.iterations, steps_at_start = r.step;
  long long substeps = 0; // this session's, of each step's first fluid solve
  log << "case " << c.name << ": preset " << w.preset << ", ";
  if (body_fitted) {
    log << "body-fitted O-grid " << og->n() << " x " << og->m() + 1 << " = " << og->nodes()
        << " nodes, wall spacing " << ospec.wall_spacing << " (xi), far field " << ospec.far_field;
  } else {
    log << "grid " << grid.nx() << " x " << grid.ny() << " = " << grid.cells() << " cells, dx "
        << s.flow.dx << ", convection " << s.flow.convection;
  }
  log << ", dt " << dt << ", " << total << " steps, coupling " << w.scheme << ", St_w "
      << s.forcing.St_w << ", f_eff " << s.forcing.f_eff << ", K " << s.K << ", " << thread_count()
      << " thread(s)\n";
  std::ofstream ts(ts_path, std::ios::app);
  ts.precision(12);
  const PitchParams pp{w.inertia, s.K, w.damping, w.theta_max, w.moment_scale, w.static_moment};
  // The moment that drives the pitch over the step to t + dt, for a hydrodynamic C_M.
  auto driving = [&](const PitchState& from, double cm, double hddot) {
    return driving_moment(pp, cm, hddot, predicted_angle(from, dt));
  };
  // Field outputs at constant simulated-time spacing (smooth movies), from t = 0.
  const bool write_fields = w.fields_every > 0;
  const double field_interval =
      write_fields ? w.fields_every : (control.on_fields ? control.stream_interval : 0.0);
  CropBox crop{w.fields_x_min, w.fields_x_max, w.fields_y_min, w.fields_y_max};
  if (crop.y0 == 0.0 && crop.y1 == 0.0) {
    crop.y0 = -(s.h_max + 1.5);
    crop.y1 = s.h_max + 1.5;
  }
  FieldSeries series(out,
                     control.resume && write_fields ? static_cast<std::size_t>(r.field_index) : 0);
  auto output_fields = [&](const Pose& pose, const HeaveState& h, const PitchState& q, double CT) {
    // A heave-frame grid holds the lab's crop box shifted by -h; its fields go back to the
    // lab unless the case asks for the moving frame.
    const bool to_lab = heave_frame && w.fields_frame == "lab";
    CropBox c = crop;
    if (to_lab) {
      c.y0 -= h.h;
      c.y1 -= h.h;
    }
    FieldSnapshot snap = flow.snapshot(shape.get(), pose, c);
    if (heave_frame)
      snap.lab_frame = false;
    if (to_lab)
      shift_to_lab_frame(snap, h.h, h.hdot, h.hddot);
    snap.h = h.h;
    snap.theta = q.theta;
    snap.CT = CT;
    if (write_fields)
      series.add(static_cast<int>(r.field_index), snap);
    if (control.on_fields)
      control.on_fields(snap);
    ++r.field_index;
  };
  std::string status = "finished", message;
  WapProgress pr;
  pr.total_steps = total;
  pr.t_end = s.t_end;
  double ct_sum = 0.0;
  long long ct_n = 0;
  try {
    for (long long n = r.step; n < total; ++n) {
      if (control.stop_requested && control.stop_requested()) {
        ts.flush();
        r.ts_bytes = static_cast<long long>(fs::file_size(ts_path));
        write_checkpoint(ck_dir, r, flow, scratch);
        log << "stopped on request at step " << n << "; checkpoint written\n";
        return 4;
      }
      const HeaveState h = s.forcing.heave.at(static_cast<double>(n + 1) * dt);
      auto pose_for = [&](const PitchState& q) {
        Pose p;
        if (!heave_frame) {
          p.position = {0.0, h.h};
          p.velocity = {0.0, h.hdot};
          p.acceleration = {0.0, h.hddot};
        }
        p.angle = q.theta;
        p.omega = q.omega;
        p.alpha = q.alpha;
        return p;
      };
      // The explicit scheme drives the step with the last step's moment (the paper's coupling).
      // The iterative one starts from the moment extrapolated from the last two steps: the
      // lagged moment was accepted whenever it was within the tolerance of the flow's, so a
      // passive run carried a lag of one step in its moment, an error of order dt that a
      // sensitive leading-edge event could grow (fortieth session); extrapolated, what is
      // accepted is off by order dt^2. Only on the O-grid: the Cartesian solver's moment
      // carries the immersed boundary's step-to-step sawtooth, which the extrapolation would
      // carry forward (SS2 coarse to t = 8: 6 % more sub-iterations, theta within 7e-5 rad).
      const bool extrapolate = iterative && body_fitted && r.has_prev;
      const double cm_start = extrapolate ? 2.0 * r.CM - r.CM_prev : r.CM;
      PitchState next = pitch_step(pp, r.pitch, dt, driving(r.pitch, cm_start, h.hddot));
      Pose pose = pose_for(next);
      StepStats st;
      Forces f;
      int iters = 1;
      if (!iterative) {
        st = flow.step(pose);
        f = force_on_foil(pose, h);
      } else {
        // Sub-iterations on the moment with Aitken's dynamic relaxation (Kuettler & Wall).
        double cm_guess = cm_start, relax = 0.5, res_prev = 0.0;
        bool converged = false;
        for (iters = 1; iters <= w.max_iterations; ++iters) {
          if (iters > 1) {
            next = pitch_step(pp, r.pitch, dt, driving(r.pitch, cm_guess, h.hddot));
            pose = pose_for(next);
            flow.redo(pose);
          } else {
            st = flow.step(pose);
          }
          f = force_on_foil(pose, h);
          // Converged when the moment the structure was advanced with is the moment the
          // flow returns at the end of the step (relative to 1 + |C_M|).
          const double cm_new = 2.0 * f.moment;
          if (std::abs(cm_new - cm_guess) <= w.tolerance * (1.0 + std::abs(cm_new))) {
            converged = true;
            break;
          }
          const double res = cm_new - cm_guess;
          if (iters > 1 && res != res_prev)
            relax = std::clamp(-relax * res_prev / (res - res_prev), -2.0, 2.0);
          cm_guess += relax * res;
          res_prev = res;
        }
        iters = std::min(iters, w.max_iterations);
        if (!converged)
          ++r.unconverged;
      }
      r.pitch = next;
      r.CM_prev = r.CM;
      r.has_prev = true;
      r.CM = 2.0 * f.moment;
      r.step = n + 1;
      r.max_cfl = std::max(r.max_cfl, st.cfl);
      r.iterations += iters;
      substeps += st.substeps;
      r.max_iterations = std::max<long long>(r.max_iterations, iters);
      const double CT = -2.0 * f.force.x, CL = 2.0 * f.force.y;
      if (!std::isfinite(CT) || !std::isfinite(r.CM) || !std::isfinite(next.theta))
        throw DivergenceError("the forces or the pitch became NaN at t = " +
                              std::to_string(flow.time()));
      if (r.step % w.output_every == 0 || r.step == total)
        ts << flow.time() << "," << h.h << "," << h.hdot << "," << h.hddot << "," << next.theta
           << "," << next.omega << "," << CT << "," << CL << "," << r.CM << "," << st.cfl << ","
           << iters << "\n";
      if (field_interval > 0 &&
          flow.time() >= static_cast<double>(r.field_index) * field_interval - 0.5 * dt)
        output_fields(pose, h, next, CT);
      if (r.step % w.checkpoint_every == 0 && r.step < total) {
        ts.flush();
        r.ts_bytes = static_cast<long long>(fs::file_size(ts_path));
        write_checkpoint(ck_dir, r, flow, scratch);
      }
      ct_sum += CT;
      ++ct_n;
      pr.step = r.step;
      pr.t = flow.time();
      pr.CT = CT;
      pr.CT_mean = ct_sum / ct_n;
      pr.theta = next.theta;
      pr.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (control.progress)
        control.progress(pr);
    }
  } catch (const DivergenceError& e) {
    status = "diverged";
    message = e.what();
    log << "diverged: " << message << " (the last checkpoint is kept)\n";
  }
  ts.close();
  if (!ts)
    throw std::runtime_error("cannot write " + ts_path.string() + " (disk full?)");
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  std::vector<double> t, ct, th, cl;
  read_series(ts_path, t, ct, th, cl);
  nlohmann::json m;
  m["status"] = status;
  if (!message.empty())
    m["message"] = message;
  m["case"] = c.name;
  m["forcing"] = c.waves.forcing;
  m["realization"] = c.waves.realization;
  m["seed"] = c.waves.seed;
  m["St_w"] = s.forcing.St_w;
  m["f_eff"] = s.forcing.f_eff;
  m["E_total"] = s.forcing.E_total;
  m["lambda_E"] = s.forcing.lambda_E && std::isfinite(*s.forcing.lambda_E)
                      ? nlohmann::json(*s.forcing.lambda_E)
                      : nlohmann::json(nullptr);
  m["f_ratio"] = w.K > 0 ? (s.forcing.f_eff > 0 ? s.f_theta / s.forcing.f_eff : 0.0) : w.f_ratio;
  m["f_theta"] = s.f_theta;
  m["K"] = s.K;
  m["I"] = w.inertia;
  m["damping"] = w.damping;
  m["moment_scale"] = w.moment_scale;
  m["static_moment"] = w.static_moment;
  m["period"] = s.period;
  m["transient"] = w.transient_periods * s.period;
  m["ramp_time"] = w.ramp_time;
  std::vector<std::string> warnings;
  if (t.size() >= 2) {
    const CycleMetrics cm = cycle_metrics(t, ct, th, w.transient_periods * s.period, s.period);
    m["n_cycles"] = cm.n_cycles();
    m["CT_mean_per_cycle"] = cm.CT_mean;
    m["theta0_per_cycle"] = cm.theta0;
    if (cm.n_cycles() > 0) {
      m["CT_mean"] = cm.CT_mean_all;
      m["theta0"] = cm.theta0_all;
    } else {
      warnings.push_back("no whole averaging period after the transient");
    }
    double cl_mean = 0;
    for (double v : cl)
      cl_mean += v / static_cast<double>(cl.size());
    m["CL_mean"] = cl_mean;
  }
  const LevPrediction lev = lev_model(s.forcing.St_w);
  m["lev_theta0_opt"] = lev.theta0_opt;
  m["lev_CT_opt"] = lev.CT_opt;
  m["lev_CT_opt_ueff2"] = lev.CT_opt_ueff2;
  m["preset"] = w.preset;
  m["convection"] = body_fitted ? ogrid_advection_name(op) // the O-grid's own
                                : s.flow.convection;
  m["solver"] = s.flow.solver;
  m["cells"] = flow.cells();
  if (body_fitted) {
    m["nx"] = og->n();     // round the foil
    m["ny"] = og->m() + 1; // across
    m["dx"] = ospec.wall_spacing;
  } else {
    m["nx"] = grid.nx();
    m["ny"] = grid.ny();
    m["dx"] = s.flow.dx;
  }
  m["dt"] = dt;
  m["steps"] = r.step;
  m["max_cfl"] = r.max_cfl;
  m["coupling"] = {{"scheme", w.scheme},
                   {"mean_iterations", r.step > 0 ? double(r.iterations) / r.step : 0.0},
                   {"max_iterations", r.max_iterations},
                   {"unconverged_steps", r.unconverged}};
  if (r.unconverged > 0)
    warnings.push_back("coupling not converged in " + std::to_string(r.unconverged) + " steps");
  if (body_fitted && w.frame == "heave")
    warnings.push_back("simulation.frame = 'heave' does not apply to the O-grid (it moves with "
                       "the foil); the run is the same as an inertial one");
  m["warnings"] = warnings;
  m["pressure"] = {{"solver", body_fitted ? "fft-tridiagonal" : s.flow.pressure_solver},
                   {"tolerance", s.flow.pressure_tolerance}};
  // per fluid step: a Cartesian sub-iteration repeats the step, an O-grid one only re-solves
  // the streamfunction
  const long long fluid_steps = r.iterations - fluid_steps_at_start;
  const long long timed_steps = body_fitted ? r.step - steps_at_start : fluid_steps;
  m["performance"] = {
      {"wall_s", wall},
      {"timed_steps", timed_steps},
      // where this session began: 0 from rest, else the step of the checkpoint it resumed at
      {"steps_at_start", steps_at_start},
      // this session's (a resumed run counts anew), like the wall time
      {"pressure_iterations_per_fluid_step",
       fluid_steps > 0 ? double(flow.pressure_iterations()) / double(fluid_steps) : 0.0},
      {"threads", thread_count()},
      // the O-grid splits steps where the flow is fast (1 otherwise)
      {"substeps_per_step",
       r.step > steps_at_start ? double(substeps) / double(r.step - steps_at_start) : 0.0},
      {"ns_per_cell_step",
       timed_steps > 0 ? 1e9 * wall / (double(timed_steps) * flow.cells()) : 0.0}};
  write_file_atomic(out / "metrics.json", m.dump(2) + "\n");
  log << status << " at step " << r.step << " (" << wall << " s this session)\n";
  return status == "finished" ? 0 : 3;
}

} // namespace wap
