// wap demo: the embedded default job. Runs the quick study (cases/quick.toml, compiled in)
// with every core, renders one run's vorticity movie and snapshot strip, writes the HTML
// report and prints the path of its index.html.
#include "atomic_file.h"
#include "cli_util.h"
#include "commands.h"
#include "quick_study.h"
#include "study.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

namespace wap::cli {

namespace fs = std::filesystem;

namespace {
struct DemoOptions {
  std::string out = "demo-out";
  int jobs = 0;
  bool resume = false;
};

int run_self(const std::vector<std::string>& args) {
  std::string cmd = "'" + self_exe() + "'";
  for (const auto& a : args)
    cmd += " '" + a + "'";
  return std::system(cmd.c_str());
}
} // namespace

Action add_demo(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "The embedded default: a small study (cases/quick.toml), a movie and the HTML report");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Cases at a time (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_flag("--resume", o->resume, "Keep the cases a previous demo finished");
  return [o]() {
    fs::create_directories(o->out);
    const fs::path study = fs::path(o->out) / "quick.toml";
    write_file_atomic(study, kQuickStudy);
    const StudyConfig s = load_study(study);
    const int jobs = o->jobs > 0 ? o->jobs : std::max(1u, std::thread::hardware_concurrency());
    std::cout << "wap demo: study '" << s.name << "' (" << expand(s).size() << " cases, " << jobs
              << " at a time) into " << o->out << "\n"
              << std::flush;
    std::vector<std::string> args{"study", "run",    study.string(),      "--out",
                                  o->out,  "--jobs", std::to_string(jobs)};
    if (o->resume)
      args.push_back("--resume");
    if (run_self(args) != 0)
      std::cout << "some cases failed; the report marks them\n";
    if (!s.render_case.empty()) {
      const fs::path run = fs::path(o->out) / "runs" / s.render_case;
      if (fs::exists(run / "fields.pvd") &&
          run_self({"render", run.string(), "--snapshots", "6"}) != 0)
        std::cout << "rendering " << run.string() << " failed\n";
    }
    return run_self({"report", o->out});
  };
}

} // namespace wap::cli
