// wap run CASE --out DIR: one simulation into a run directory (see solver/runs/run.h and
// solver/runs/wap_run.h). `wap run --resume DIR` continues a run (WAP or prescribed) from its
// checkpoint.
#include "case_config.h"
#include "cli_util.h"
#include "commands.h"
#include "error.h"
#include "frame_labels.h"
#include "movie.h"
#include "paraview_view.h"
#include "run.h"
#include "wap_run.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <omp.h>
#include <unistd.h>

namespace wap::cli {

namespace {
// The one piece of global state in wap: a signal handler can reach nothing else. It only
// records the request; the run loop polls it, writes a checkpoint and returns.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
}

struct RunOptions {
  std::string case_file, out, resume;
  int threads = 0;
  bool quiet = false;
  bool render = false;
  double render_interval = 0.1, render_range = 20.0;
};

std::string eta_text(double s) {
  char b[32];
  if (s >= 3600)
    std::snprintf(b, sizeof b, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
  else
    std::snprintf(b, sizeof b, "%dm%02ds", int(s / 60), int(s) % 60);
  return b;
}
} // namespace

Action add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "One simulation of a case file into a run directory");
  auto* case_opt = cmd->add_option("CASE", o->case_file, "Case file (TOML, see docs/cases.md)")
                       ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Run directory (default: runs/<case name>)");
  auto* resume_opt = cmd->add_option("--resume", o->resume,
                                     "Continue the run in this run directory from its checkpoint")
                         ->check(CLI::ExistingDirectory);
  resume_opt->excludes(case_opt);
  cmd->add_option("--threads", o->threads, "OpenMP threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "No progress line even on a terminal");
  cmd->add_flag("--render", o->render,
                "Render vorticity frames while running (RUN/frames, then RUN/movie.mp4); no field "
                "files are needed");
  cmd->add_option("--render-interval", o->render_interval,
                  "Simulated time between frames when the case writes no fields")
      ->check(in_range(1e-4, 1e4, true))
      ->capture_default_str();
  cmd->add_option("--render-range", o->render_range, "Colormap range of omega_z C/U")
      ->check(in_range(0, 1e6, true))
      ->capture_default_str();
  return [o]() {
    if (o->case_file.empty() && o->resume.empty())
      throw InputError("run: give a CASE file, or --resume RUN_DIR");
    const bool resume = !o->resume.empty();
    const CaseConfig c = load_case(resume ? o->resume + "/case.toml" : o->case_file);
    if (o->threads > 0)
      omp_set_num_threads(o->threads);
    const std::string out = resume ? o->resume : (o->out.empty() ? "runs/" + c.name : o->out);
    const bool tty = !o->quiet && isatty(fileno(stderr));
    auto last = std::chrono::steady_clock::now() - std::chrono::seconds(10);
    auto should_print = [&](long long step, long long total) {
      if (!tty)
        return false;
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(250) && step < total)
        return false;
      last = now;
      return true;
    };
    int rc = 0;
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    if (c.wap) {
      RunControl ctl;
      ctl.resume = resume;
      ctl.stop_requested = [] { return g_stop_signal != 0; };
      // Streaming: each field output goes straight to the renderer, frame by frame.
      std::unique_ptr<render::VorticityRenderer> renderer;
      int frame = 0;
      if (o->render) {
        render::SceneOptions so;
        so.range = o->render_range;
        so.follow = render::SceneOptions::Follow::heave;
        so.view = {-1.0, 4.0, -2.5 * so.height / so.width, 2.5 * so.height / so.width};
        renderer = std::make_unique<render::VorticityRenderer>(so);
        std::filesystem::create_directories(std::filesystem::path(out) / "frames");
        ctl.stream_interval = o->render_interval;
        if (resume) // continue the numbering after the frames already there
          for (const auto& e :
               std::filesystem::directory_iterator(std::filesystem::path(out) / "frames"))
            if (e.path().extension() == ".png")
              ++frame;
        ctl.on_fields = [&](const FieldSnapshot& snap) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%05d.png", frame++);
          render::write_png(renderer->render(to_frame(snap, c.name)),
                            (std::filesystem::path(out) / "frames" / name).string());
        };
      }
      ctl.progress = [&](const WapProgress& p) {
        if (!should_print(p.step, p.total_steps))
          return;
        const double eta = p.step > 0 ? p.wall * (p.total_steps - p.step) / p.step : 0.0;
        std::fprintf(
            stderr,
            "\r  step %lld/%lld  t = %.2f/%.2f  CT = %+.3f (mean %+.3f)  theta = %+.3f  ETA %s   ",
            p.step, p.total_steps, p.t, p.t_end, p.CT, p.CT_mean, p.theta, eta_text(eta).c_str());
      };
      rc = run_wap(c, out, ctl);
      if (tty)
        std::fprintf(stderr, "\n");
      if (o->render && rc == 0 && frame > 0) {
        const auto movie = std::filesystem::path(out) / "movie.mp4";
        render::encode_movie((std::filesystem::path(out) / "frames" / "frame_%05d.png").string(),
                             30.0, movie, false);
        std::cout << "wrote " << frame << " frames and " << movie.string() << "\n";
      }
      if (rc == 4) {
        std::cerr << "wap: stopped by signal " << g_stop_signal << "; checkpoint written. "
                  << "Continue with: wap run --resume " << out << "\n";
        return 130;
      }
    } else {
      PrescribedControl ctl;
      ctl.resume = resume;
      ctl.stop_requested = [] { return g_stop_signal != 0; };
      ctl.progress = [&](const RunProgress& p) {
        if (!should_print(p.step, p.total_steps))
          return;
        const long long done = p.step - p.start_step; // this session's steps, timed by p.wall
        const double eta = done > 0 ? p.wall * (p.total_steps - p.step) / done : 0.0;
        std::fprintf(stderr, "\r  step %lld/%lld  t = %.3f/%.3f  CD = %+.4f  CL = %+.4f  ETA %s   ",
                     p.step, p.total_steps, p.t, p.t_end, p.cd, p.cl, eta_text(eta).c_str());
      };
      rc = run_prescribed(c, out, ctl);
      if (tty)
        std::fprintf(stderr, "\n");
      if (rc == 4) {
        std::cerr << "wap: stopped by signal " << g_stop_signal << "; checkpoint written. "
                  << "Continue with: wap run --resume " << out << "\n";
        return 130;
      }
    }
    // A run with fields gets its ParaView view (paraview --script=RUN/view.py).
    if (std::filesystem::exists(std::filesystem::path(out) / "fields.pvd"))
      write_paraview_view(out, 0.0);
    std::cout << (rc == 0 ? "finished: " : "DIVERGED (see metrics.json): ") << out << "\n";
    return rc;
  };
}

} // namespace wap::cli
