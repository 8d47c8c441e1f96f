// wap report DIR: the HTML report of a study directory (see report/report.h).
#include "cli_util.h"
#include "commands.h"
#include "report.h"

#include <iostream>
#include <memory>

namespace wap::cli {

Action add_report(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto o = std::make_shared<report::ReportOptions>();
  CLI::App* cmd =
      app.add_subcommand("report", "The HTML report (paper-style figures) of a study directory");
  cmd->add_option("DIR", *dir, "Study directory (with summary.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--chord", o->design.chord_m, "Design table: chord C* (m)")
      ->check(in_range(0, 1e4, true))
      ->capture_default_str();
  cmd->add_option("--speed", o->design.speed_m_s, "Design table: speed U* (m/s)")
      ->check(in_range(0, 1e4, true))
      ->capture_default_str();
  cmd->add_option("--span", o->design.span_m, "Design table: span b* (m)")
      ->check(in_range(0, 1e4, true))
      ->capture_default_str();
  cmd->add_option("--density", o->design.density_kg_m3, "Design table: water density (kg/m^3)")
      ->check(in_range(0, 1e5, true))
      ->capture_default_str();
  cmd->add_option("--signals", o->signals_case,
                  "Sea state whose h and theta are plotted (default: the first)");
  auto compare = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--compare", *compare,
                  "Another study of the same cases (another grid): its peaks join the "
                  "validation section's table and figure (repeatable)")
      ->check(CLI::ExistingDirectory);
  return [dir, o, compare]() {
    o->compare_studies.assign(compare->begin(), compare->end());
    std::cout << report::write_report(*dir, *o).string() << "\n";
    return 0;
  };
}

} // namespace wap::cli
