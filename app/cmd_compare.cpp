// wap compare: a run's force histories against a reference CSV on the same motion (means,
// rms, amplitudes, correlation, relative rms difference) and a figure per quantity.
#include "atomic_file.h"
#include "chart.h"
#include "cli_util.h"
#include "commands.h"
#include "error.h"
#include "history_compare.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace wap::cli {

namespace {
struct CompareOptions {
  std::string run, reference, json_file, figure_prefix;
  double from = 0.0, to = 1e300;
  bool json = false;
};

void write_figures(const History& run, const History& ref, const HistoryComparison& c,
                   const std::string& prefix) {
  for (const QuantityComparison& q : c.quantities) {
    render::FigureSpec fig;
    fig.title = q.name + ": run against reference";
    fig.xlabel = "t U/C";
    fig.ylabel = q.name;
    fig.width = 1200;
    fig.height = 420;
    fig.xrange = {c.t0, c.t1};
    auto series = [&](const History& h, const std::string& label, int colour, double width) {
      render::Series s;
      s.label = label;
      s.style = render::Series::Style::line;
      s.color = render::palette(colour);
      s.width = width;
      const std::vector<double>& y = h.columns.at(q.name);
      for (std::size_t k = 0; k < h.t.size(); ++k)
        if (h.t[k] >= c.t0 && h.t[k] <= c.t1) {
          s.x.push_back(h.t[k]);
          s.y.push_back(y[k]);
        }
      return s;
    };
    fig.series.push_back(series(ref, "reference", 7, 2.5));
    fig.series.push_back(series(run, "run", 0, 1.5));
    render::render_figure(fig, prefix + "_" + q.name + ".png");
  }
}
} // namespace

Action add_compare(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare a run's C_T, C_L, C_M histories with a reference CSV on the same motion");
  cmd->add_option("run", o->run, "Run directory (its timeseries.csv) or a history CSV")
      ->required();
  cmd->add_option("reference", o->reference, "Reference CSV: t and CT (or CD), CL, CM")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--from", o->from, "Window start (time)")->check(in_range(-1e9, 1e9));
  cmd->add_option("--to", o->to, "Window end (time; default: the end of both)");
  cmd->add_flag("--json", o->json, "Print JSON instead of the table");
  cmd->add_option("--json-file", o->json_file, "Also write the JSON here");
  cmd->add_option("--figure", o->figure_prefix,
                  "Write PREFIX_CT.png, PREFIX_CL.png, PREFIX_CM.png (run over reference)");
  return [o]() {
    std::filesystem::path run = o->run;
    if (std::filesystem::is_directory(run))
      run /= "timeseries.csv";
    const History a = read_history(run.string());
    const History b = read_history(o->reference);
    const HistoryComparison c = compare_histories(a, b, o->from, o->to);
    nlohmann::json j;
    j["run"] = run.string();
    j["reference"] = o->reference;
    j["window"] = {c.t0, c.t1};
    j["samples"] = c.samples;
    for (const QuantityComparison& q : c.quantities)
      j[q.name] = {{"mean", q.mean},
                   {"mean_ref", q.mean_ref},
                   {"mean_error", q.mean_error()},
                   {"rms", q.rms},
                   {"rms_ref", q.rms_ref},
                   {"amplitude", q.amplitude},
                   {"amplitude_ref", q.amplitude_ref},
                   {"amplitude_error", q.amplitude_error()},
                   {"correlation", q.correlation},
                   {"rel_rms_diff", q.rel_rms_diff}};
    if (!o->json_file.empty())
      write_file_atomic(o->json_file, j.dump(2) + "\n");
    if (!o->figure_prefix.empty())
      write_figures(a, b, c, o->figure_prefix);
    if (o->json) {
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << run.string() << " against " << o->reference << ", t in [" << num(c.t0, 4)
              << ", " << num(c.t1, 4) << "], " << c.samples << " samples\n"
              << "  qty   mean     (ref)     err      rms      (ref)    amplitude (ref)    err"
                 "      corr    rel.rms diff\n";
    for (const QuantityComparison& q : c.quantities) {
      std::printf("  %-4s %8.4f %8.4f %+7.1f%% %8.4f %8.4f %8.4f %8.4f %+7.1f%% %7.3f %8.3f\n",
                  q.name.c_str(), q.mean, q.mean_ref, 100 * q.mean_error(), q.rms, q.rms_ref,
                  q.amplitude, q.amplitude_ref, 100 * q.amplitude_error(), q.correlation,
                  q.rel_rms_diff);
    }
    return 0;
  };
}

} // namespace wap::cli
