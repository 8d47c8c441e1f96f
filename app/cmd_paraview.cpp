// wap paraview RUN: writes RUN/view.py, a pvpython script that opens the run in ParaView with
// the report's colormap, range and view (paraview --script=RUN/view.py, or pvpython ... to
// save a screenshot).
#include "cli_util.h"
#include "commands.h"
#include "paraview_view.h"

#include <iostream>
#include <memory>

namespace wap::cli {

namespace {
struct ParaviewOptions {
  std::string run;
  double range = 0.0;
};
} // namespace

Action add_paraview(CLI::App& app) {
  auto o = std::make_shared<ParaviewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "paraview", "Write RUN/view.py: the run's fields in ParaView as the report shows them");
  cmd->add_option("RUN", o->run, "Run directory with fields.pvd")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--range", o->range,
                  "Colormap range: omega_z C/U in [-range, range] (default 50 for SS3, else 20)")
      ->check(in_range(0, 1e6, true));
  return [o]() {
    const auto file = write_paraview_view(o->run, o->range);
    std::cout << "wrote " << file.string() << "\n"
              << "  paraview --script=" << file.string() << "\n"
              << "  pvpython --force-offscreen-rendering " << file.string()
              << " --screenshot view.png\n"
              << "  (no display: prefix xvfb-run -a -s \"-screen 0 1280x1024x24\")\n";
    return 0;
  };
}

} // namespace wap::cli
