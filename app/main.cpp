// wap: the command line. It only parses and dispatches; every error is caught here once.
#include "commands.h"
#include "error.h"

#include <csignal>
#include <iostream>
#include <map>

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write, like a full disk, instead of killing
  // the process: the error reaches the user with the file's name.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"wap: wave-assisted propulsion simulator and report generator.\n"
               "All quantities are non-dimensional: lengths by the chord C, velocities by U,\n"
               "time by C/U (see docs/)."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  std::map<CLI::App*, wap::cli::Action> actions;
  auto add = [&](auto adder) {
    const std::size_t before = app.get_subcommands({}).size();
    wap::cli::Action act = adder(app);
    actions[app.get_subcommands({}).at(before)] = std::move(act);
  };
  add(wap::cli::add_sea_state);
  add(wap::cli::add_tune);
  add(wap::cli::add_levbm);
  add(wap::cli::add_run);
  add(wap::cli::add_render);
  add(wap::cli::add_paraview);
  add(wap::cli::add_study);
  add(wap::cli::add_report);
  add(wap::cli::add_figure);
  add(wap::cli::add_demo);
  add(wap::cli::add_bench);
  add(wap::cli::add_compare);
  add(wap::cli::add_sample);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "wap: error: " << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [sub, act] : actions)
      if (sub->parsed())
        return act();
  } catch (const wap::InputError& e) {
    std::cerr << "wap: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wap: failed: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
