// wap compare: a run's force histories against a reference CSV on the same motion (means,
// rms, amplitudes, correlation, relative rms difference) and a figure per quantity.
#include "atomic_file.h"
#include "chart.h"
#include "cli_util.h"
#include "commands.h"
#include "error.h"
#include "history_compare.h"
#include "validation_section.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace wap::cli {

namespace {
struct CompareOptions {
  std::string run, reference, json_file, figure_prefix;
  double from = 0.0, to = 1e300;
  std::vector<double> pieces; // edges cutting the window into pieces
  bool json = false, pitch = false;
};

// A WAP run's metrics.json; empty when the file is missing. `required`: --pitch needs it.
nlohmann::json read_run_metrics(const std::filesystem::path& dir, bool required) {
  const std::filesystem::path path = dir / "metrics.json";
  std::ifstream in(path);
  if (!in) {
    if (required)
      throw InputError("--pitch needs a WAP run directory: " + path.string() + " is missing");
    return {};
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    if (!required)
      return {};
    throw InputError(path.string() + ": not JSON (" + e.what() + ")");
  }
}

// I, c and K of a WAP run, from its metrics.json (`m`, read from `path`).
PitchCoefficients run_pitch_coefficients(const nlohmann::json& m,
                                         const std::filesystem::path& path) {
  auto number = [&](const char* key, bool required) {
    if (!m.contains(key) || !m[key].is_number()) {
      if (required)
        throw InputError(path.string() + ": no number '" + key +
                         "' (--pitch needs a WAP run's metrics)");
      return 0.0;
    }
    return m[key].get<double>();
  };
  PitchCoefficients p{number("I", true), number("damping", false), number("K", true)};
  if (m.contains("moment_scale"))
    p.moment_scale = number("moment_scale", true);
  p.static_moment = number("static_moment", false);
  return p;
}

nlohmann::json extremes_json(const Extremes& e) {
  if (!e.found)
    return nullptr;
  return {{"max", e.max}, {"t_max", e.t_max}, {"min", e.min}, {"t_min", e.t_min}};
}

// "value at t" of one extreme, or a dash where the history has no sample in the window.
std::string extreme_text(const Extremes& e, bool is_max) {
  if (!e.found)
    return "        -          ";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%8.4f at %-8.4f", is_max ? e.max : e.min,
                is_max ? e.t_max : e.t_min);
  return buf;
}

// The run's extreme minus the reference's, in time: positive when the run's comes later.
std::string shift_text(const Extremes& a, const Extremes& b, bool is_max) {
  if (!a.found || !b.found)
    return "      -";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+7.4f", is_max ? a.t_max - b.t_max : a.t_min - b.t_min);
  return buf;
}

void write_pitch_figure(const History& run, const History& ref, const PitchCoefficients& p,
                        const PitchResidual& with_ref, const std::string& prefix) {
  render::FigureSpec fig;
  fig.title = "Pitch equation on the run's theta(t)";
  fig.xlabel = "t U/C";
  fig.ylabel = "moment";
  fig.width = 1200;
  fig.height = 420;
  fig.xrange = {with_ref.t0, with_ref.t1};
  auto series = [&](const std::vector<double>& t, const std::vector<double>& y,
                    const std::string& label, int colour, double width) {
    render::Series s;
    s.label = label;
    s.style = render::Series::Style::line;
    s.color = render::palette(colour);
    s.width = width;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= with_ref.t0 && t[k] <= with_ref.t1) {
        s.x.push_back(t[k]);
        s.y.push_back(y[k]);
      }
    return s;
  };
  fig.series.push_back(series(ref.t, ref.columns.at("CM"), "reference C_M", 6, 2.0));
  fig.series.push_back(series(run.t, run.columns.at("CM"), "run C_M", 0, 1.5));
  fig.series.push_back(
      series(run.t, pitch_moment_needed(run, p), "I theta'' + c theta' + K theta (run)", 1, 1.2));
  render::render_figure(fig, prefix + "_pitch.png");
}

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
  cmd->add_option("run", o->run, "Run directory (its timeseries.csv) or a history CSV")->required();
  cmd->add_option("reference", o->reference, "Reference CSV: t and CT (or CD), CL, CM")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--from", o->from, "Window start (time)")->check(in_range(-1e9, 1e9));
  cmd->add_option("--to", o->to, "Window end (time; default: the end of both)");
  cmd->add_option("--pieces", o->pieces,
                  "Cut the window at these times (comma-separated, increasing) and give each "
                  "piece's relative rms difference and its share of the whole window's squared "
                  "difference: where a long history's difference lies")
      ->delimiter(',');
  cmd->add_flag("--json", o->json, "Print JSON instead of the table");
  cmd->add_option("--json-file", o->json_file, "Also write the JSON here");
  cmd->add_option("--figure", o->figure_prefix,
                  "Write PREFIX_CT.png, PREFIX_CL.png, PREFIX_CM.png (run over reference)");
  cmd->add_flag("--pitch", o->pitch,
                "Also check the pitch equation I theta'' + c theta' + K theta = C_M on the "
                "run's theta(t) with the run's and the reference's C_M (run: a WAP run directory)");
  return [o]() {
    std::filesystem::path run = o->run;
    const bool is_dir = std::filesystem::is_directory(run);
    if (is_dir)
      run /= "timeseries.csv";
    if (o->pitch && !is_dir)
      throw InputError("--pitch needs a WAP run directory (its metrics.json and timeseries.csv), "
                       "not the file " +
                       o->run);
    const History a = read_history(run.string());
    const History b = read_history(o->reference);
    const HistoryComparison c = compare_histories(a, b, o->from, o->to);
    nlohmann::json j;
    j["run"] = run.string();
    const nlohmann::json metrics =
        is_dir ? read_run_metrics(o->run, o->pitch) : nlohmann::json::object();
    if (metrics.is_object()) { // the run's solver and grid, for the report's validation section
      const std::string grid = report::grid_description(metrics);
      if (!grid.empty())
        j["run_grid"] = grid;
    }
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
                   {"rel_rms_diff", q.rel_rms_diff},
                   {"extremes", extremes_json(q.extremes)},
                   {"extremes_ref", extremes_json(q.extremes_ref)}};
    std::vector<PieceShare> pieces;
    if (!o->pieces.empty()) {
      pieces = piece_shares(a, b, c, o->pieces);
      nlohmann::json list = nlohmann::json::array();
      for (const PieceShare& p : pieces) {
        nlohmann::json e{{"window", {p.t0, p.t1}}, {"samples", p.samples}};
        for (const QuantityComparison& q : c.quantities)
          e[q.name] = {{"rel_rms_diff", p.rel_rms_diff.at(q.name)},
                       {"share", p.share.at(q.name)},
                       {"mean_error", p.mean_error.at(q.name)}};
        list.push_back(e);
      }
      j["pieces"] = list;
    }
    PitchCoefficients pc;
    PitchResidual self, with_ref;
    if (o->pitch) {
      pc = run_pitch_coefficients(metrics, std::filesystem::path(o->run) / "metrics.json");
      self = pitch_residual(a, a, pc, c.t0, c.t1);
      with_ref = pitch_residual(a, b, pc, c.t0, c.t1);
      auto entry = [](const PitchResidual& r) {
        return nlohmann::json{{"window", {r.t0, r.t1}},
                              {"rms_moment", r.rms_moment},
                              {"rms_residual", r.rms_residual},
                              {"relative", r.relative()}};
      };
      j["pitch"] = {{"I", pc.I},
                    {"damping", pc.c},
                    {"K", pc.K},
                    {"moment_scale", pc.moment_scale},
                    {"static_moment", pc.static_moment},
                    {"rms_needed", with_ref.rms_needed},
                    {"with_run_moment", entry(self)},
                    {"with_reference_moment", entry(with_ref)}};
    }
    if (!o->json_file.empty())
      write_file_atomic(o->json_file, j.dump(2) + "\n");
    if (!o->figure_prefix.empty()) {
      write_figures(a, b, c, o->figure_prefix);
      if (o->pitch)
        write_pitch_figure(a, b, pc, with_ref, o->figure_prefix);
    }
    if (o->json) {
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << run.string() << " against " << o->reference << ", t in [" << num(c.t0, 4) << ", "
              << num(c.t1, 4) << "], " << c.samples << " samples\n"
              << "  qty   mean     (ref)     err      rms      (ref)    amplitude (ref)    err"
                 "      corr    rel.rms diff\n";
    for (const QuantityComparison& q : c.quantities) {
      std::printf("  %-4s %8.4f %8.4f %+7.1f%% %8.4f %8.4f %8.4f %8.4f %+7.1f%% %7.3f %8.3f\n",
                  q.name.c_str(), q.mean, q.mean_ref, 100 * q.mean_error(), q.rms, q.rms_ref,
                  q.amplitude, q.amplitude_ref, 100 * q.amplitude_error(), q.correlation,
                  q.rel_rms_diff);
    }
    std::cout << "  extremes, on each history's own samples (shift: the run's time minus the "
                 "reference's)\n";
    std::printf("    qty %-20s  %-20s  %-7s  %-20s  %-20s  %s\n", "max", "(ref)", "shift", "min",
                "(ref)", "shift");
    for (const QuantityComparison& q : c.quantities)
      std::cout << "    " << q.name << std::string(q.name.size() < 3 ? 3 - q.name.size() : 0, ' ')
                << " " << extreme_text(q.extremes, true) << "  "
                << extreme_text(q.extremes_ref, true) << "  "
                << shift_text(q.extremes, q.extremes_ref, true) << "  "
                << extreme_text(q.extremes, false) << "  " << extreme_text(q.extremes_ref, false)
                << "  " << shift_text(q.extremes, q.extremes_ref, false) << "\n";
    if (!pieces.empty()) {
      std::cout << "  pieces: each one's relative rms difference / its share of the whole "
                   "window's squared difference (mean error for CT)\n"
                << "    from       to         samples";
      for (const QuantityComparison& q : c.quantities)
        std::cout << "   " << q.name
                  << (q.name == "CT" ? "  mean err rel.rms share" : "  rel.rms share");
      std::cout << "\n";
      for (const PieceShare& p : pieces) {
        std::printf("    %-9.4f  %-9.4f  %7zu", p.t0, p.t1, p.samples);
        for (const QuantityComparison& q : c.quantities) {
          if (q.name == "CT")
            std::printf("   %+8.1f%%", 100 * p.mean_error.at(q.name));
          std::printf("   %7.3f %5.1f%%", p.rel_rms_diff.at(q.name), 100 * p.share.at(q.name));
        }
        std::cout << "\n";
      }
    }
    if (o->pitch) {
      std::printf("  pitch equation I theta'' + c theta' + K theta = C_M on the run's theta(t) "
                  "(I %.4g, c %.4g, K %.4g):\n"
                  "    rms of the moment theta(t) needs       %8.4f\n",
                  pc.I, pc.c, pc.K, with_ref.rms_needed);
      if (pc.moment_scale != 1.0 || pc.static_moment != 0.0)
        std::printf("    (the run's readings: moment_scale %.4g, static_moment %.4g; the moment "
                    "needed is (I theta'' + c theta' + K theta + S h'' cos theta) / scale)\n",
                    pc.moment_scale, pc.static_moment);
      std::printf("    residual with the run's C_M        %8.4f (%5.1f %% of its rms %.4f)\n",
                  self.rms_residual, 100 * self.relative(), self.rms_moment);
      std::printf("    residual with the reference's C_M  %8.4f (%5.1f %% of its rms %.4f)\n",
                  with_ref.rms_residual, 100 * with_ref.relative(), with_ref.rms_moment);
    }
    return 0;
  };
}

} // namespace wap::cli
