#pragma once
// Each subcommand registers its options on the app and returns the function that runs it.
#include <CLI/CLI.hpp>
#include <functional>

namespace wap::cli {

using Action = std::function<int()>;

Action add_sea_state(CLI::App& app);
Action add_levbm(CLI::App& app);
Action add_demo(CLI::App& app);
Action add_run(CLI::App& app);
Action add_report(CLI::App& app);
Action add_study(CLI::App& app);
Action add_render(CLI::App& app);
Action add_bench(CLI::App& app);
Action add_compare(CLI::App& app);
Action add_paraview(CLI::App& app);
Action add_tune(CLI::App& app);
Action add_figure(CLI::App& app);
Action add_sample(CLI::App& app);

} // namespace wap::cli
