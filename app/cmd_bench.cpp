// wap bench: cost of whole time steps (ns per cell per step) of a moving ellipse in a stream,
// following WaterLily's protocol: warm-up steps, several samples, the minimum reported.
#include "cli_util.h"
#include "commands.h"
#include "error.h"
#include "flow.h"
#include "forces.h"
#include "ogrid_flow.h"
#include "vorticity_scene.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <omp.h>

namespace wap::cli {

namespace {
struct BenchOptions {
  long cells = 262144;
  int steps = 20, warmup = 5, samples = 3, threads = 0;
  bool json = false;
  std::string convection = "quick";
  std::string pressure = "multigrid";
  double pressure_tolerance = PoissonOptions{}.tolerance;
  bool render = false;
  std::string solver = "cartesian";
  int around = 256;
  std::string advection = ogrid_default_upwind_name();
  std::string advection_form = ogrid_default_form_name();
};

// The benches' motion: the foil starts from rest (1 - cos profiles): an impulsive start at
// incidence puts a singular flow round the sharp trailing edge that fine Cartesian grids do
// not survive, and that no WAP run (which ramps its heave) sees.
Pose bench_pose(double t) {
  Pose q;
  const double w = 2 * M_PI * 0.5, c = std::cos(w * t), s = std::sin(w * t);
  q.position = {0.0, 0.25 * (1 - c)};
  q.velocity = {0.0, 0.25 * w * s};
  q.acceleration = {0.0, 0.25 * w * w * c};
  q.angle = 0.3 * (1 - c);
  q.omega = 0.3 * w * s;
  q.alpha = 0.3 * w * w * c;
  return q;
}

// The body-fitted solver on the same motion: ns per node per step, and the time per step
// and per simulated time unit.
int bench_ogrid(const BenchOptions& o) {
  if (o.threads > 0)
    omp_set_num_threads(o.threads);
  OGridSpec spec;
  spec.around = o.around;
  OGridFlowParams p;
  p.nu = 1e-4;
  p.advection_across = p.advection_along = ogrid_upwind_order(o.advection);
  p.advection_form = ogrid_advection_form(o.advection_form);
  if (const auto why = ogrid_scheme_conflict(o.advection, o.advection, o.advection_form);
      !why.empty())
    throw InputError("wap bench: --advection-form" + why);
  const OGrid g(spec);
  p.dt = ogrid_stable_dt(g, p.nu, 3.0, 0.2);
  const auto pose_at = bench_pose;
  const auto t_setup = std::chrono::steady_clock::now();
  OGridFlow f(spec, p, pose_at(0.0));
  f.step(pose_at(p.dt)); // builds the implicit operators
  const double setup =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_setup).count();
  for (int k = 0; k < o.warmup; ++k)
    f.step(pose_at(f.time() + p.dt));
  double best = 1e300;
  for (int m = 0; m < o.samples; ++m) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < o.steps; ++k) {
      f.step(pose_at(f.time() + p.dt));
      (void)f.forces();
    }
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const double per_step = best / o.steps;
  const double ns = 1e9 * per_step / g.nodes();
  const int threads = omp_get_max_threads();
  if (o.json) {
    std::cout << nlohmann::json{{"solver", "ogrid"},
                                {"advection", ogrid_advection_name(p)},
                                {"around", g.n()},
                                {"lines", g.m() + 1},
                                {"cells", g.nodes()},
                                {"dt", p.dt},
                                {"steps", o.steps},
                                {"samples", o.samples},
                                {"threads", threads},
                                {"ns_per_cell_step", ns},
                                {"seconds_per_step", per_step},
                                {"seconds_per_time_unit", per_step / p.dt},
                                {"setup_s", setup}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "O-grid (" << ogrid_advection_name(p) << ") " << g.n() << " x " << g.m() + 1
              << " = " << g.nodes() << " nodes, dt " << num(p.dt, 3) << ", " << threads
              << " thread(s), " << o.steps << " steps x " << o.samples << " samples\n  "
              << num(ns, 4) << " ns per node per step, " << num(1e3 * per_step, 4)
              << " ms per step, " << num(per_step / p.dt, 4) << " s per time unit (set-up "
              << num(setup, 3) << " s)\n";
  }
  return 0;
}

// Frames per second of the vorticity renderer at 1280 x 720 on a field of about `cells`
// cells (a Lamb-Oseen vortex street and a foil), reading excluded.
int bench_render(const BenchOptions& o) {
  const int ny = std::max(16, static_cast<int>(std::lround(std::sqrt(o.cells / 1.5))));
  const int nx = static_cast<int>(std::lround(1.5 * ny));
  render::VorticityFrame f;
  for (int i = 0; i <= nx; ++i)
    f.x.push_back(-1.0 + 5.0 * i / nx);
  for (int j = 0; j <= ny; ++j)
    f.y.push_back(-1.6 + 3.2 * j / ny);
  for (double y : f.y)
    for (double x : f.x) {
      double w = 0;
      for (int k = 0; k < 6; ++k) {
        const double cx = 0.5 + 0.6 * k, cy = (k % 2 ? 0.3 : -0.3);
        w += (k % 2 ? 30.0 : -30.0) * std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / 0.02);
      }
      f.omega.push_back(static_cast<float>(w));
    }
  for (int k = 0; k < 256; ++k)
    f.outline.push_back(
        {-0.1 + 0.5 + 0.5 * std::cos(2 * M_PI * k / 256), 0.04 * std::sin(2 * M_PI * k / 256)});
  f.title = "bench";
  render::VorticityRenderer r(render::SceneOptions{});
  r.render(f); // warm-up: shaders, textures
  double best = 1e300;
  for (int m = 0; m < o.samples; ++m) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < o.steps; ++k) {
      f.t = k;
      (void)r.render(f);
    }
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const double fps = o.steps / best;
  if (o.json)
    std::cout << nlohmann::json{{"cells", static_cast<long long>(nx) * ny},
                                {"frames", o.steps},
                                {"width", 1280},
                                {"height", 720},
                                {"frames_per_second", fps}}
                     .dump(2)
              << "\n";
  else
    std::cout << "render: " << nx << " x " << ny << " cells at 1280 x 720: " << num(fps, 3)
              << " frames/s (fastest of " << o.samples << " samples of " << o.steps << ")\n";
  return 0;
}
} // namespace

Action add_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Performance: ns per cell per step of a pitching, heaving ellipse in a stream");
  cmd->add_option("--cells", o->cells, "Approximate number of grid cells")
      ->check(CLI::Range(1000L, 20000000L))
      ->capture_default_str();
  cmd->add_option("--steps", o->steps, "Timed steps per sample")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "Untimed steps first")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--samples", o->samples, "Samples; the fastest is reported")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "OpenMP threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--convection", o->convection, "central or quick")
      ->check(CLI::IsMember({"central", "quick"}))
      ->capture_default_str();
  cmd->add_option("--pressure", o->pressure, "Pressure solver: multigrid or direct (CHOLMOD)")
      ->check(CLI::IsMember({"multigrid", "direct"}))
      ->capture_default_str();
  cmd->add_option("--pressure-tolerance", o->pressure_tolerance,
                  "Multigrid tolerance on the divergence left, relative to the largest removed")
      ->check(CLI::Range(1e-14, 1e-2))
      ->capture_default_str();
  cmd->add_option("--solver", o->solver, "cartesian (immersed boundary) or ogrid (body-fitted)")
      ->check(CLI::IsMember({"cartesian", "ogrid"}))
      ->capture_default_str();
  cmd->add_option("--around", o->around, "ogrid: cells round the foil (even)")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  cmd->add_option(
         "--advection", o->advection,
         "ogrid: the upwinding of the vorticity's advection (docs/cases.md, ogrid.advection)")
      ->check(CLI::IsMember(ogrid_upwind_names()))
      ->capture_default_str();
  cmd->add_option("--advection-form", o->advection_form,
                  "ogrid: the advective term at the nodes (advective) or as face fluxes (flux)")
      ->check(CLI::IsMember(ogrid_form_names()))
      ->capture_default_str();
  cmd->add_flag("--render", o->render,
                "Time the vorticity renderer (frames/s) instead of the solver");
  cmd->add_flag("--json", o->json,
                "Print JSON: cells, steps, threads, ns_per_cell_step, breakdown");
  return [o]() {
    if (o->render)
      return bench_render(*o);
    if (o->solver == "ogrid") {
      if (o->around % 2 != 0)
        throw InputError("--around must be even");
      return bench_ogrid(*o);
    }
    if (o->threads > 0)
      omp_set_num_threads(o->threads);
    const int threads = omp_get_max_threads();
    // A 1.5 : 1 uniform box around the foil.
    const int ny = std::max(16, static_cast<int>(std::lround(std::sqrt(o->cells / 1.5))));
    const int nx = static_cast<int>(std::lround(1.5 * ny));
    Grid g;
    g.x = uniform_axis(-1.5, 3.0, nx);
    g.y = uniform_axis(-1.5, 1.5, ny);
    FlowParams p;
    p.nu = 1e-4;
    p.dt = stable_dt(g, p.nu, 2.0, 0.3);
    p.max_cfl = 5.0;
    p.convection = o->convection == "quick" ? Convection::quick : Convection::central;
    p.poisson.method = o->pressure == "direct" ? PoissonMethod::direct : PoissonMethod::multigrid;
    p.poisson.tolerance = o->pressure_tolerance;
    auto foil = make_ellipse(0.5, 0.04, {0.4, 0.0});
    FlowSolver s(g, p, foil.get());
    const SurfaceForces forces(*foil, g, p.nu);
    const auto pose_at = bench_pose;
    auto advance = [&] {
      const Pose q = pose_at(s.time() + p.dt);
      s.step(q);
      forces(s, q, q.position);
    };
    for (int k = 0; k < o->warmup; ++k)
      advance();
    double best = 1e300;
    FlowSolver::Timing before = s.timing(), best_split{};
    const long long iterations_before = s.poisson().total_iterations();
    for (int m = 0; m < o->samples; ++m) {
      before = s.timing();
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < o->steps; ++k)
        advance();
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (dt < best) {
        best = dt;
        const auto& a = s.timing();
        best_split = {a.rhs - before.rhs, a.ib - before.ib, a.poisson - before.poisson,
                      a.other - before.other};
      }
    }
    const double per = 1e9 / (static_cast<double>(g.cells()) * o->steps);
    const double iterations =
        static_cast<double>(s.poisson().total_iterations() - iterations_before) /
        (static_cast<double>(o->steps) * o->samples);
    const double ns = best * per;
    if (o->json) {
      nlohmann::json j{{"cells", g.cells()},
                       {"nx", nx},
                       {"ny", ny},
                       {"steps", o->steps},
                       {"samples", o->samples},
                       {"threads", threads},
                       {"convection", o->convection},
                       {"pressure", o->pressure},
                       {"pressure_tolerance", o->pressure_tolerance},
                       {"ns_per_cell_step", ns},
                       {"breakdown_ns_per_cell_step",
                        {{"advection_diffusion", best_split.rhs * per},
                         {"immersed_boundary", best_split.ib * per},
                         {"poisson", best_split.poisson * per},
                         {"projection_and_rest", best_split.other * per},
                         {"forces", (best - best_split.rhs - best_split.ib - best_split.poisson -
                                     best_split.other) *
                                        per}}},
                       {"poisson_setup_s", s.poisson_factor_seconds()},
                       {"poisson_iterations_per_step", iterations}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "grid " << nx << " x " << ny << " = " << g.cells() << " cells, " << threads
                << " thread(s), " << o->steps << " steps x " << o->samples << " samples\n"
                << "  " << num(ns, 4) << " ns per cell per step (fastest sample)\n"
                << "  advection+diffusion " << num(best_split.rhs * per, 3) << ", IB "
                << num(best_split.ib * per, 3) << ", Poisson " << num(best_split.poisson * per, 3)
                << ", projection+rest " << num(best_split.other * per, 3) << "\n  Poisson set-up "
                << num(s.poisson_factor_seconds(), 3) << " s, " << num(iterations, 3)
                << " PCG iterations per step\n";
    }
    return 0;
  };
}

} // namespace wap::cli
