// wap run CASE --out DIR: one simulation into a run directory (see solver/run.h).
#include "case_config.h"
#include "cli_util.h"
#include "commands.h"
#include "run.h"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

namespace wap::cli {

namespace {
struct RunOptions {
  std::string case_file, out;
  int threads = 0;
  bool quiet = false;
};
} // namespace

Action add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "One simulation of a case file into a run directory");
  cmd->add_option("CASE", o->case_file, "Case file (TOML, see docs/cases.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Run directory (default: runs/<case name>)");
  cmd->add_option("--threads", o->threads, "OpenMP threads (0: all cores)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "No progress line even on a terminal");
  return [o]() {
    const CaseConfig c = load_case(o->case_file);
    if (o->threads > 0)
      omp_set_num_threads(o->threads);
    const std::string out = o->out.empty() ? "runs/" + c.name : o->out;
    const bool tty = !o->quiet && isatty(fileno(stderr));
    auto last = std::chrono::steady_clock::now() - std::chrono::seconds(10);
    auto progress = [&](const RunProgress& p) {
      if (!tty)
        return;
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(250) && p.step < p.total_steps)
        return;
      last = now;
      const double eta = p.step > 0 ? p.wall * (p.total_steps - p.step) / p.step : 0.0;
      std::fprintf(stderr, "\r  step %lld/%lld  t = %.3f/%.3f  CD = %+.4f  CL = %+.4f  ETA %.0f s   ",
                   p.step, p.total_steps, p.t, p.t_end, p.cd, p.cl, eta);
    };
    const int rc = run_prescribed(c, out, progress);
    if (tty)
      std::fprintf(stderr, "\n");
    std::cout << (rc == 0 ? "finished: " : "DIVERGED (see metrics.json): ") << out << "\n";
    return rc;
  };
}

} // namespace wap::cli
