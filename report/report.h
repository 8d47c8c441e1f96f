#pragma once
// The HTML report of a study directory: DIR/report/index.html with every figure type of the
// paper as a PNG (rendered off-screen) and the CSV of its data beside it. Reads the study
// directory only (summary.csv, runs/*/metrics.json and timeseries.csv, sea_states/*.csv,
// lev_model.csv, a rendered run's snapshots.png and movie.mp4); never calls the solver.
#include "chart_svg.h"

#include <filesystem>
#include <string>
#include <vector>

namespace wap::report {

struct DesignScales {
  double chord_m = 1.0, speed_m_s = 1.0, span_m = 1.0, density_kg_m3 = 1025.0;
};

struct ReportOptions {
  DesignScales design;
  std::string signals_case; // sea state whose h, theta are plotted ("" = the first)
  // Other studies of the same cases (on other grids) whose peaks the validation section shows
  std::vector<std::filesystem::path> compare_studies;
  std::string version = "0.1.0";
};

// Returns the path of index.html. Throws std::runtime_error when DIR is not a study.
std::filesystem::path write_report(const std::filesystem::path& dir, const ReportOptions& o);

// One figure of the paper for `wap figure`, by the label the paper's source gives it.
struct StudyFigure {
  std::string name;
  std::vector<render::FigureSpec> panels; // drawn `columns` across, lettered (a), (b), …
  int columns = 1;
  std::filesystem::path raster; // instead of panels: a PNG (the vorticity snapshots)
};

// The figures a study directory can give, in the report's order; reads the study as the
// report does and writes nothing. Throws std::runtime_error when DIR is not a study.
std::vector<StudyFigure> study_figures(const std::filesystem::path& dir, const ReportOptions& o);

// The names `wap figure` knows and what each needs from the study ("<ss>" stands for a sea
// state's name in lower case).
struct FigureKind {
  std::string name, shows, needs;
};
const std::vector<FigureKind>& figure_kinds();

// Writes `f` as "svg", "pdf" or "png" (at `dpi`) of size `size`; the file appears whole or not
// at all. Throws std::runtime_error (std::invalid_argument for an unknown format).
void write_study_figure(const StudyFigure& f, const std::string& format,
                        const render::VectorSize& size, double dpi,
                        const std::filesystem::path& out);

} // namespace wap::report
