// wap figure NAME STUDY_DIR: one of the paper's figures from a study, as PDF, SVG or PNG at a
// journal's column width, without building the report (see report/report.h, docs/report.md).
#include "cli_util.h"
#include "commands.h"
#include "error.h"
#include "report.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace wap::cli {

namespace {
struct FigureOptions {
  std::string name, dir, format = "pdf", width = "3.5in", height, font = "8pt", out;
  double dpi = 300;
  bool list = false;
  report::ReportOptions report;
};

double font_pt(const std::string& text) {
  double v = 0;
  try {
    v = render::to_pt(text);
  } catch (const std::invalid_argument&) {
    v = 0;
  }
  if (!(v >= 4 && v <= 30))
    throw InputError("--font-size '" + text +
                     "': a size in [4, 30] pt, e.g. 8pt (or in mm, cm, in)");
  return v;
}

int list_figures(const FigureOptions& o) {
  std::vector<report::StudyFigure> have;
  if (!o.dir.empty())
    have = report::study_figures(o.dir, o.report);
  std::cout << "Figures (wap figure NAME STUDY_DIR), by the paper's labels:\n";
  for (const auto& k : report::figure_kinds())
    std::cout << "  " << std::left << std::setw(24) << k.name << k.shows << "\n"
              << "  " << std::setw(24) << ""
              << "needs: " << k.needs << "\n";
  if (!o.dir.empty()) {
    std::cout << "In " << o.dir << ":";
    for (const auto& f : have)
      std::cout << " " << f.name;
    std::cout << (have.empty() ? " none\n" : "\n");
  }
  return 0;
}
} // namespace

Action add_figure(CLI::App& app) {
  auto o = std::make_shared<FigureOptions>();
  CLI::App* cmd = app.add_subcommand(
      "figure", "One of the paper's figures from a study directory, as PDF, SVG or PNG");
  cmd->add_option("NAME", o->name, "Figure name (wap figure --list)");
  cmd->add_option("STUDY_DIR", o->dir, "Study directory (with summary.csv)")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--list", o->list,
                "List the figure names and what each needs (of STUDY_DIR: "
                "wap figure --list DIR)");
  cmd->add_option("--format", o->format, "pdf, svg or png")
      ->check(CLI::IsMember({"pdf", "svg", "png"}))
      ->capture_default_str();
  cmd->add_option("--width", o->width, "Width: 3.5in (one column), 7in (two), 89mm, 252pt")
      ->capture_default_str();
  cmd->add_option("--height", o->height, "Height (default: the figure's aspect ratio)");
  cmd->add_option("--font-size", o->font, "Tick labels and legend (titles 1.1x)")
      ->capture_default_str();
  cmd->add_option("--dpi", o->dpi, "PNG resolution")
      ->check(in_range(30, 2400))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output file (default: NAME.FORMAT here)");
  cmd->add_option("--signals", o->report.signals_case,
                  "Sea state whose h and theta signals_ss1a shows (default: the first)");
  return [o]() {
    if (o->list) {
      if (o->dir.empty() && !o->name.empty() && std::filesystem::is_directory(o->name))
        o->dir = o->name; // wap figure --list DIR
      return list_figures(*o);
    }
    if (o->name.empty() || o->dir.empty())
      throw InputError("wap figure NAME STUDY_DIR (names: wap figure --list)");
    render::VectorSize size;
    try {
      size.width_pt = render::parse_length_pt(o->width);
      size.height_pt = o->height.empty() ? 0.0 : render::parse_length_pt(o->height);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string(o->height.empty() ? "--width " : "--width/--height ") +
                       e.what());
    }
    size.font_pt = font_pt(o->font);
    const auto figures = report::study_figures(o->dir, o->report);
    for (const auto& f : figures)
      if (f.name == o->name) {
        const std::string out = o->out.empty() ? o->name + "." + o->format : o->out;
        report::write_study_figure(f, o->format, size, o->dpi, out);
        std::cout << out << "\n";
        return 0;
      }
    std::string names;
    for (const auto& f : figures)
      names += (names.empty() ? "" : ", ") + f.name;
    throw InputError("no figure '" + o->name + "' in " + o->dir +
                     " (it has: " + (names.empty() ? "none" : names) +
                     "; wap figure --list says what each needs)");
  };
}

} // namespace wap::cli
