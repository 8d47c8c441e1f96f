#pragma once
// The HTML report of a study directory: DIR/report/index.html with every figure type of the
// paper as a PNG (rendered off-screen) and the CSV of its data beside it. Reads the study
// directory only (summary.csv, runs/*/metrics.json and timeseries.csv, sea_states/*.csv,
// lev_model.csv, a rendered run's snapshots.png and movie.mp4); never calls the solver.
#include <filesystem>
#include <string>

namespace wap::report {

struct DesignScales {
  double chord_m = 1.0, speed_m_s = 1.0, span_m = 1.0, density_kg_m3 = 1025.0;
};

struct ReportOptions {
  DesignScales design;
  std::string signals_case; // sea state whose h, theta are plotted ("" = the first)
  std::string version = "0.1.0";
};

// Returns the path of index.html. Throws std::runtime_error when DIR is not a study.
std::filesystem::path write_report(const std::filesystem::path& dir, const ReportOptions& o);

} // namespace wap::report
