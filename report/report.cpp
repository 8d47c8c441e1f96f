#include "report.h"

#include "atomic_file.h"
#include "chart.h"
#include "chart_svg.h"
#include "markup.h"
#include "page_template.h"
#include "report_tables.h"
#include "run_facts.h"
#include "validation_section.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace wap::report {

namespace fs = std::filesystem;
using render::FigureSpec;
using render::Series;

namespace {

struct Row {
  std::string id, ss, forcing, status;
  double St_w, f_ratio, K, CT, theta0, lambda_E;
  int r;
  double initial_angle; // theta(0) of a perturbed member; 0 (or NaN: an older study) otherwise
};
int realization_of(const Row* r) {
  return r->r;
}
double ct_of(const Row* r) {
  return r->CT;
}
double theta0_of(const Row* r) {
  return r->theta0;
}

// The page's figure: the PNG, its caption, and links to the data and the vector versions
// (written beside the PNG by ChartWriter; `vector` false for a figure that has none).
std::string figure_html(const std::string& label, const std::string& png, const std::string& csv,
                        const std::string& caption, bool vector = true) {
  std::ostringstream h;
  h << "<figure id=\"" << label << "\"><img src=\"" << png << "\" alt=\"" << label << "\">"
    << "<figcaption><b>" << label << ".</b> " << caption;
  if (!csv.empty())
    h << " Data: <a href=\"" << csv << "\">" << csv << "</a>.";
  if (vector) {
    const std::string stem = png.substr(0, png.size() - 4);
    h << " Vector: <a href=\"" << stem << ".svg\">SVG</a>, <a href=\"" << stem << ".pdf\">PDF</a>.";
  }
  h << "</figcaption></figure>\n";
  return h.str();
}

// Where the report's output goes. ReportFiles writes the report directory; FigureCollector
// (for `wap figure`) keeps the charts by name and writes nothing.
class ReportSink {
public:
  virtual ~ReportSink() = default;
  // A chart, `png` its file name in the report.
  virtual void chart(const std::string& name, const FigureSpec& f, const std::string& png) = 0;
  // A raster figure (the vorticity snapshots) copied from `source` as `png`.
  virtual void raster(const std::string& name, const fs::path& source, const std::string& png) = 0;
  virtual void text(const fs::path& file, const std::string& content) = 0;
  virtual void copy(const fs::path& from, const fs::path& to) = 0;
  std::vector<std::string> notes; // for the report's warnings
};

// Every chart as a PNG for the page and as SVG and PDF (7 in wide) for papers. Without
// rsvg-convert the PDFs are left out and the report says so once.
class ReportFiles final : public ReportSink {
public:
  explicit ReportFiles(fs::path out) : out_(std::move(out)) { fs::create_directories(out_); }
  void chart(const std::string&, const FigureSpec& f, const std::string& png) override {
    render::render_figure(f, (out_ / png).string());
    const std::string stem = png.substr(0, png.size() - 4);
    render::write_figure_svg(f, {}, out_ / (stem + ".svg"));
    pdf(out_ / (stem + ".svg"), out_ / (stem + ".pdf"));
  }
  void raster(const std::string&, const fs::path& source, const std::string& png) override {
    copy(source, out_ / png);
    const std::string stem = png.substr(0, png.size() - 4);
    write_file_atomic(out_ / (stem + ".svg"), render::raster_svg(out_ / png, 504));
    pdf(out_ / (stem + ".svg"), out_ / (stem + ".pdf"));
  }
  void text(const fs::path& file, const std::string& content) override {
    write_file_atomic(file, content);
  }
  void copy(const fs::path& from, const fs::path& to) override {
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  }

private:
  void pdf(const fs::path& svg, const fs::path& pdf) {
    if (pdf_failed_)
      return;
    try {
      render::svg_to_pdf(svg, pdf);
    } catch (const std::exception& e) {
      pdf_failed_ = true;
      notes.push_back(std::string("no PDF figures: ") + e.what());
    }
  }
  fs::path out_;
  bool pdf_failed_ = false;
};

class FigureCollector final : public ReportSink {
public:
  void chart(const std::string& name, const FigureSpec& f, const std::string&) override {
    charts[name] = f;
  }
  void raster(const std::string& name, const fs::path& source, const std::string&) override {
    rasters[name] = source;
  }
  void text(const fs::path&, const std::string&) override {}
  void copy(const fs::path&, const fs::path&) override {}
  std::map<std::string, FigureSpec> charts;
  std::map<std::string, fs::path> rasters;
};

} // namespace

// The report's content, into `sink`; returns the page's path.
static fs::path build_report(const fs::path& dir, const ReportOptions& o, ReportSink& sink) {
  const Table summary = read_csv(dir / "summary.csv");
  if (summary.empty())
    throw std::runtime_error(dir.string() + " has no summary.csv: run `wap study run` first");
  const fs::path out = dir / "report";
  std::vector<Row> rows;
  for (const auto& r : summary)
    rows.push_back({r.at("case"), r.at("sea_state"), r.at("forcing"), r.at("status"),
                    num(r, "St_w"), num(r, "f_ratio"), num(r, "K"), num(r, "CT_mean"),
                    num(r, "theta0"), num(r, "lambda_E"), integer(r, "realization"),
                    num(r, "initial_angle")});
  std::vector<std::string> sea_states;
  for (const Row& r : rows)
    if (std::find(sea_states.begin(), sea_states.end(), r.ss) == sea_states.end())
      sea_states.push_back(r.ss);
  std::ostringstream body;
  std::vector<std::string> warnings;
  for (const Row& r : rows)
    if (r.status != "finished")
      warnings.push_back(r.id + ": " + r.status);

  // 0. Validation: first, so that a reader of every other figure knows its standing.
  std::string validation_html;
  {
    const StudyStanding standing = read_study_standing(dir);
    std::vector<StudyStanding> others;
    for (const fs::path& other : o.compare_studies)
      others.push_back(read_study_standing(other));
    const std::vector<ReferenceComparison> references = read_reference_comparisons(dir, warnings);
    const ValidationSection v = validation_section(standing, others, references);
    sink.chart("validation_stw_ct", v.figure, "validation_stw_ct.png");
    sink.text(out / "validation.csv", v.csv);
    validation_html = v.html_before_figure +
                      figure_html("validation_stw_ct", "validation_stw_ct.png", "validation.csv",
                                  "Peak mean C_T per sea state against St_w: this study (bars: "
                                  "its realizations' range)" +
                                      std::string(others.empty() ? "" : ", the studies compared") +
                                      " and the paper's peak values quoted in its text, with "
                                      "the grid of each.") +
                      v.html_after_figure;
  }

  // 1. Spectra.
  for (std::size_t k = 0; k < sea_states.size(); ++k) {
    const std::string& ss = sea_states[k];
    const fs::path csv = dir / "sea_states" / (ss + "_spectrum.csv");
    const Table t = read_csv(csv);
    if (t.empty())
      continue;
    FigureSpec f;
    f.title = ss + ": double JONSWAP spectrum";
    f.xlabel = "f C/U";
    f.ylabel = "S(f)";
    f.xrange = {0.0, 0.5};
    const char* cols[] = {"S_swell", "S_wind", "S_total"};
    for (int c = 0; c < 3; ++c) {
      Series s;
      s.label = c == 0 ? "swell" : c == 1 ? "wind-sea" : "total";
      s.style = Series::Style::line;
      s.color = render::palette(c);
      s.width = c == 2 ? 3.0 : 2.0;
      for (const auto& row : t)
        if (num(row, "f") <= 0.5) {
          s.x.push_back(num(row, "f"));
          s.y.push_back(num(row, cols[c]));
        }
      f.series.push_back(s);
    }
    const std::string png = "spectrum_" + ss + ".png";
    sink.chart("spectrum_" + ss, f, png);
    sink.copy(csv, out / (ss + "_spectrum.csv"));
    body << figure_html("ss_characterization (" + ss + ")", png, ss + "_spectrum.csv",
                        "Swell, wind-sea and total spectra of " + ss +
                            " (each JONSWAP normalised so that 4 sqrt(m0) = Hs).");
  }

  // 2. Heave and pitch of the realizations of one case.
  {
    std::string ss = o.signals_case.empty() ? sea_states.front() : o.signals_case;
    // The f_ratio closest to 6 (the paper's choice for SS1a) among the runs of that sea state.
    double best = NAN;
    for (const Row& r : rows)
      if (r.ss == ss && r.forcing == "bimodal" &&
          (std::isnan(best) || std::abs(r.f_ratio - 6) < std::abs(best - 6)))
        best = r.f_ratio;
    FigureSpec fh, ft;
    fh.title = ss + ", f_theta/f_eff = " + fmt(best) + ": heave";
    fh.xlabel = "t U/C";
    fh.ylabel = "h/C";
    ft.title = ss + ", f_theta/f_eff = " + fmt(best) + ": pitch";
    ft.xlabel = "t U/C";
    ft.ylabel = "theta (rad)";
    std::ostringstream csv;
    csv << "realization,t,h,theta\n";
    int n = 0;
    for (const Row& r : rows) {
      if (r.ss != ss || r.forcing != "bimodal" || r.f_ratio != best)
        continue;
      const Table ts = read_csv(dir / "runs" / r.id / "timeseries.csv");
      Series sh, st;
      sh.label = st.label = "R" + std::to_string(r.r) +
                            (std::isfinite(r.initial_angle) && r.initial_angle != 0
                                 ? " theta(0) " + fmt(r.initial_angle, 2)
                                 : "");
      sh.style = st.style = Series::Style::line;
      sh.color = st.color = render::palette(n++);
      const std::size_t stride = std::max<std::size_t>(1, ts.size() / 3000);
      for (std::size_t k = 0; k < ts.size(); k += stride) {
        sh.x.push_back(num(ts[k], "t"));
        sh.y.push_back(num(ts[k], "h"));
        st.x.push_back(num(ts[k], "t"));
        st.y.push_back(num(ts[k], "theta"));
        csv << r.r << "," << ts[k].at("t") << "," << ts[k].at("h") << "," << ts[k].at("theta")
            << "\n";
      }
      fh.series.push_back(sh);
      ft.series.push_back(st);
    }
    if (n > 0) {
      fh.height = ft.height = 420;
      sink.chart("signals_h", fh, "signals_h.png");
      sink.chart("signals_theta", ft, "signals_theta.png");
      sink.text(out / "signals.csv", csv.str());
      body << figure_html("signals_ss1a (" + ss + ")", "signals_h.png", "",
                          "Prescribed heave h(t) of the realizations run (" + std::to_string(n) +
                              "; the paper shows R1-R3), smooth ramp from rest at the start.")
           << figure_html("signals_ss1a (" + ss + ", pitch)", "signals_theta.png", "signals.csv",
                          "Flow-induced pitch theta(t) of the same runs.");
    }
  }

  // 3. Vorticity snapshots and the movie of the rendered run.
  for (const auto& e : fs::directory_iterator(dir / "runs")) {
    if (!e.is_directory() || !fs::exists(e.path() / "snapshots.png"))
      continue;
    const std::string id = e.path().filename().string();
    sink.raster("vorticity_ss1a_rep_" + id, e.path() / "snapshots.png", "snapshots_" + id + ".png");
    body << figure_html(
        "vorticity_ss1a_rep (" + id + ")", "snapshots_" + id + ".png", "",
        "Vorticity omega_z C/U in [-20, 20] at six instants t1-t6 evenly spread over "
        "the run " +
            id + " (blue clockwise, red counter-clockwise).");
    for (const char* m : {"movie.mp4", "movie.webm"})
      if (fs::exists(e.path() / m)) {
        const std::string name = "movie_" + id + fs::path(m).extension().string();
        sink.copy(e.path() / m, out / name);
        body << "<figure><video controls preload=\"metadata\" width=\"960\" src=\"" << name
             << "\"></video><figcaption><b>movie (" << id
             << ").</b> Wake evolution and foil motion, omega_z in [-20, "
                "20].</figcaption></figure>\n";
      }
  }

  // 4. Mean C_T against f_theta/f_eff per sea state: bars over realizations, mean markers.
  // Statistics are per complete period after the transient; a run shorter than that has
  // none, and the charts say so rather than come out blank.
  const std::string no_cycles =
      "no run has a complete averaging period (T = 37.5) after its transient";
  std::map<std::string, std::map<double, std::vector<const Row*>>> by;
  for (const Row& r : rows)
    if (r.forcing == "bimodal" && r.status == "finished" && std::isfinite(r.CT))
      by[r.ss][r.f_ratio].push_back(&r);
  // Per sea state, the tunings run over fewer realizations than its others (empty where all
  // cover as many): the thrust chart's caption and the design table both say so.
  std::map<std::string, std::string> fewer_by_sea_state;
  for (const auto& [ss, per] : by)
    fewer_by_sea_state[ss] = fewer_realizations(per, realization_of);
  {
    std::ostringstream csv;
    csv << "sea_state,f_ratio,CT_mean,CT_min,CT_max,theta0_mean,theta0_min,theta0_max,St_w,n,"
           "realizations\n";
    FigureSpec f;
    f.title = "Mean thrust against spring tuning";
    f.empty_note = no_cycles;
    f.xlabel = "f_theta / f_eff";
    f.ylabel = "mean C_T";
    int k = 0;
    std::string uneven; // tunings of fewer realizations than their sea state's others
    for (const auto& ss : sea_states) {
      Series s;
      s.label = ss;
      s.color = render::palette(k++);
      for (const auto& [fr, list] : by[ss]) {
        const double m = ensemble_mean(list, ct_of, realization_of);
        const double tm = ensemble_mean(list, theta0_of, realization_of);
        double lo = 1e300, hi = -1e300, tlo = 1e300, thi = -1e300;
        for (const Row* r : list) {
          lo = std::min(lo, r->CT);
          hi = std::max(hi, r->CT);
          tlo = std::min(tlo, r->theta0);
          thi = std::max(thi, r->theta0);
        }
        s.x.push_back(fr);
        s.y.push_back(m);
        s.lo.push_back(lo);
        s.hi.push_back(hi);
        csv << ss << "," << fr << "," << m << "," << lo << "," << hi << "," << tm << "," << tlo
            << "," << thi << "," << list.front()->St_w << "," << list.size() << ","
            << realization_count(list, realization_of) << "\n";
      }
      f.series.push_back(s);
      if (const std::string& fewer = fewer_by_sea_state[ss]; !fewer.empty())
        uneven += (uneven.empty() ? "" : "; ") + ss + " at f_theta/f_eff = " + fewer;
    }
    sink.chart("ct_vs_ftheta", f, "ct_vs_ftheta.png");
    sink.text(out / "ct_vs_ftheta.csv", csv.str());
    body << figure_html(
        "ss1_spectrum_Ct / ss2_spectrum_Ct / ss3_spectrum_Ct (b)", "ct_vs_ftheta.png",
        "ct_vs_ftheta.csv",
        "Cycle-averaged C_T against f_theta/f_eff for each sea state: markers at the "
        "mean over the realizations run (the members of a realization averaged first), bars "
        "spanning the min and max of all its runs." +
            (uneven.empty() ? std::string()
                            : " Markers over fewer realizations than the others of their sea "
                              "state, so not alike in noise: " +
                                  render::xml_escape(uneven) + "."));
  }

  // LEV-model curves (written by the study from solver/lev_model).
  const Table lev = read_csv(dir / "lev_model.csv");
  auto lev_series = [&](const char* col, const char* label, int color) {
    Series s;
    s.label = label;
    s.style = Series::Style::line;
    s.color = render::palette(color);
    for (const auto& r : lev) {
      s.x.push_back(num(r, "St_w"));
      s.y.push_back(num(r, col));
    }
    return s;
  };

  // 5 and 6. Peak C_T against St_w (bimodal, unimodal, LEV model, paper).
  {
    std::ostringstream csv;
    csv << "forcing,sea_state,St_w,CT_peak_mean,CT_peak_min,CT_peak_max,f_ratio_at_peak\n";
    auto peaks = [&](const std::string& forcing, Series& s) {
      std::map<std::string, std::map<double, std::vector<const Row*>>> m;
      for (const Row& r : rows)
        if (r.forcing == forcing && r.status == "finished" && std::isfinite(r.CT))
          m[r.ss][r.f_ratio].push_back(&r);
      for (const auto& [ss, per] : m) {
        const auto [it, best] = best_tuning(per, ct_of, realization_of);
        if (it == per.end())
          continue;
        const auto& [bf, list] = *it;
        const auto [lo_run, hi_run] = std::minmax_element(
            list.begin(), list.end(), [](const Row* a, const Row* b) { return a->CT < b->CT; });
        const double blo = (*lo_run)->CT, bhi = (*hi_run)->CT, bst = list.front()->St_w;
        s.x.push_back(bst);
        s.y.push_back(best);
        s.lo.push_back(blo);
        s.hi.push_back(bhi);
        csv << forcing << "," << ss << "," << bst << "," << best << "," << blo << "," << bhi << ","
            << bf << "\n";
      }
    };
    Series bi, uni;
    bi.label = "bimodal (this study)";
    bi.color = render::palette(0);
    bi.style = uni.style = Series::Style::points;
    uni.label = "unimodal (this study)";
    uni.color = render::palette(1);
    uni.marker = 4;
    peaks("bimodal", bi);
    peaks("unimodal", uni);
    const bool ran_unimodal =
        std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.forcing == "unimodal"; });
    FigureSpec f5;
    f5.title = "Peak thrust: bimodal against unimodal forcing";
    f5.empty_note = no_cycles;
    f5.xlabel = "St_w";
    f5.ylabel = "max over f_theta/f_eff of mean C_T";
    f5.series = {bi};
    if (!uni.x.empty())
      f5.series.push_back(uni);
    sink.chart("unimodal_vs_bimodal_f", f5, "unimodal_vs_bimodal.png");
    body << figure_html(
        "unimodal_vs_bimodal_f", "unimodal_vs_bimodal.png", "peaks.csv",
        !uni.x.empty() ? "Peak C_T against St_w, bimodal against unimodal (Bretschneider, same "
                         "energy, peak at f_eff) forcing; bars span the realizations."
        : ran_unimodal
            ? "Peak C_T against St_w for bimodal forcing. The unimodal cases of this study "
              "have no complete averaging period, so no peak C_T."
            : "Peak C_T against St_w for bimodal forcing. This study ran no unimodal "
              "cases (add \"unimodal\" to study.forcings for the comparison).");
    FigureSpec f6;
    f6.title = "Peak thrust against St_w";
    f6.empty_note = no_cycles;
    f6.xlabel = "St_w";
    f6.ylabel = "peak mean C_T";
    f6.xrange = {0.0, 0.5};
    f6.legend_left = true;
    f6.series = {lev_series("CT_opt", "LEV model (appendix form)", 2),
                 lev_series("CT_opt_ueff2", "LEV model x (1 + hdot^2/U^2)", 3), bi};
    Series paper;
    paper.label = "paper (from its text)";
    paper.style = Series::Style::points;
    paper.color = render::palette(6);
    paper.marker = 5;
    for (const PaperPeak& p : paper_peaks()) {
      paper.x.push_back(p.St_w);
      paper.y.push_back(p.CT);
    }
    f6.series.push_back(paper);
    sink.chart("stw_ct", f6, "stw_ct.png");
    sink.text(out / "peaks.csv", csv.str());
    body << figure_html(
        "stw_ct", "stw_ct.png", "peaks.csv",
        "Peak C_T against St_w: this study (blue, bars over realizations), the LEV "
        "model in its appendix form and weighted by the relative-velocity factor, and "
        "the paper's peak values quoted in its text (0.04, 0.17, 0.44, 1.86).");
  }

  // 7. theta0 against St_w, a bar per f_theta/f_eff, and the LEV optimum.
  {
    FigureSpec f;
    f.title = "Pitch amplitude against St_w";
    f.empty_note = no_cycles;
    f.xlabel = "St_w  (columns: sea states; colours: f_theta/f_eff)";
    f.ylabel = "theta0 (rad)";
    f.xrange = {0.0, 0.5};
    f.legend_left = true;
    std::set<double> ratios;
    for (const auto& [ss, per] : by)
      for (const auto& [fr, list] : per)
        ratios.insert(fr);
    int k = 0;
    for (double fr : ratios) {
      Series s;
      s.label = "f_theta/f_eff = " + fmt(fr);
      s.style = Series::Style::points;
      s.color = render::palette(k++);
      for (const auto& [ss, per] : by) {
        const auto it = per.find(fr);
        if (it == per.end())
          continue;
        const double m = ensemble_mean(it->second, theta0_of, realization_of);
        double lo = 1e300, hi = -1e300;
        for (const Row* r : it->second) {
          lo = std::min(lo, r->theta0);
          hi = std::max(hi, r->theta0);
        }
        s.x.push_back(it->second.front()->St_w + 0.004 * (k - 1));
        s.y.push_back(m);
        s.lo.push_back(lo);
        s.hi.push_back(hi);
      }
      f.series.push_back(s);
    }
    f.series.push_back(lev_series("theta0_opt", "LEV model theta0_opt", 9));
    sink.chart("stw_pitch_angle", f, "stw_pitch_angle.png");
    body << figure_html(
        "stw_pitch_angle", "stw_pitch_angle.png", "ct_vs_ftheta.csv",
        "Cycle-averaged pitch amplitude theta0 against St_w: per sea state (column) a "
        "marker per f_theta/f_eff (offset slightly for legibility) with bars over the "
        "realizations; the curve is the LEV model's theta0_opt = atan(pi St_w)/2.");
  }

  // 8. Design table.
  {
    const DesignScales& d = o.design;
    std::ostringstream t, csv;
    csv << "sea_state,St_w,f_ratio_opt,CT_peak,K_nondim,K_star_N_m_per_rad\n";
    t << "<h2 id=\"design\">Design table</h2><p>The optimal f_theta/f_eff per sea state (the "
         "tuning of highest mean C_T among those run) and the dimensional torsional stiffness "
         "K* = K rho U^2 C^2 b / 2 for chord C = "
      << d.chord_m << " m, speed U = " << d.speed_m_s << " m/s, span b = " << d.span_m
      << " m and water density rho = " << d.density_kg_m3
      << " kg/m^3 (options of <code>wap report</code>).</p><table><tr><th>sea "
         "state</th><th>St_w</th>"
         "<th>f_theta/f_eff (opt)</th><th>peak mean C_T</th><th>K</th><th>K* (N m/rad)</th></tr>\n";
    for (const auto& ss : sea_states) {
      const auto& per = by[ss];
      const auto [it, best] = best_tuning(per, ct_of, realization_of);
      if (it == per.end())
        continue;
      const double bf = it->first, bk = it->second.front()->K, st = it->second.front()->St_w;
      const double kstar =
          bk * d.density_kg_m3 * d.speed_m_s * d.speed_m_s * d.chord_m * d.chord_m * d.span_m / 2;
      t << "<tr><td>" << render::xml_escape(ss) << "</td><td>" << fmt(st) << "</td><td>" << fmt(bf)
        << "</td><td>" << fmt(best) << "</td><td>" << fmt(bk, 4) << "</td><td>" << fmt(kstar, 4)
        << "</td></tr>\n";
      csv << ss << "," << st << "," << bf << "," << best << "," << bk << "," << kstar << "\n";
    }
    t << "</table><p>Data: <a href=\"design.csv\">design.csv</a>.";
    for (const auto& ss : sea_states) {
      if (const std::string& fewer = fewer_by_sea_state[ss]; !fewer.empty())
        t << " " << render::xml_escape(ss) << "'s optimum is chosen among tunings of unequal "
          << "ensembles: f_theta/f_eff = " << render::xml_escape(fewer) << ".";
    }
    t << "</p>\n";
    sink.text(out / "design.csv", csv.str());
    body << t.str();
  }

  // 9. Run facts and warnings.
  std::ostringstream facts;
  facts << "<h2 id=\"facts\">Run facts</h2><table><tr><th>case</th><th>status</th><th>preset</th>"
           "<th>grid</th><th>dx</th><th>dt</th><th>steps</th><th>coupling (mean it.)</th>"
           "<th>cycles</th><th>mean C_T</th><th>theta0</th><th>wall (s)</th></tr>\n";
  bool any_ogrid = false;
  std::vector<std::string> resumed; // "case at step N", for the note under the table
  for (const Row& r : rows) {
    nlohmann::json m;
    std::ifstream in(dir / "runs" / r.id / "metrics.json");
    if (in)
      try {
        m = nlohmann::json::parse(in);
      } catch (...) {
      }
    auto g = [&](const char* k) { return m.contains(k) ? m[k].dump() : std::string("–"); };
    const long long resumed_at = resumed_at_step(m);
    const std::string grid = m.contains("nx") ? g("nx") + " x " + g("ny") : "–";
    const std::string it = m.contains("coupling")
                               ? m["coupling"]["scheme"].get<std::string>() + " (" +
                                     fmt(m["coupling"]["mean_iterations"].get<double>()) + ")"
                               : "–";
    facts << "<tr><td>" << render::xml_escape(r.id) << "</td><td>" << render::xml_escape(r.status)
          << "</td><td>" << (m.contains("preset") ? m["preset"].get<std::string>() : "–")
          << "</td><td>" << grid << "</td><td>" << spacing_cell(m) << "</td><td>"
          << (m.contains("dt") ? fmt(m["dt"].get<double>(), 3) : "–") << "</td><td>" << g("steps")
          << "</td><td>" << it << "</td><td>" << g("n_cycles") << "</td><td>" << fmt(r.CT)
          << "</td><td>" << fmt(r.theta0) << "</td><td>" << wall_time_cell(m, resumed_at)
          << "</td></tr>\n";
    any_ogrid = any_ogrid || is_ogrid(m);
    if (resumed_at > 0)
      resumed.push_back(render::xml_escape(r.id) + " at step " + std::to_string(resumed_at));
    if (m.contains("warnings"))
      for (const auto& w : m["warnings"])
        warnings.push_back(r.id + ": " + w.get<std::string>());
  }
  facts << "</table>\n";
  if (any_ogrid)
    facts << "<p>ξ: for a body-fitted O-grid run, dx is its first spacing across the wall in the "
             "elliptic coordinate (ogrid.wall_spacing), not a cell size.</p>\n";
  if (!resumed.empty()) {
    facts << "<p>†: resumed, so the wall time is that of its last part only (";
    for (std::size_t i = 0; i < resumed.size(); ++i)
      facts << (i ? "; " : "") << resumed[i];
    facts << ").</p>\n";
  }
  facts << "<p>wap " << render::xml_escape(o.version)
        << ". Each case's resolved recipe is runs/&lt;case&gt;/case.toml.</p>\n";
  warnings.insert(warnings.end(), sink.notes.begin(), sink.notes.end());
  if (!warnings.empty()) {
    facts << "<h3>Warnings</h3><ul>\n";
    for (const auto& w : warnings)
      facts << "<li>" << render::xml_escape(w) << "</li>\n";
    facts << "</ul>\n";
  }

  std::ostringstream content;
  content << "<p>" << rows.size() << (rows.size() == 1 ? " case (" : " cases (")
          << sea_states.size() << (sea_states.size() == 1 ? " sea state" : " sea states")
          << "). All quantities non-dimensional (C, U, C/U) unless stated. Figures "
             "are named by their label in the paper's source.</p>\n"
          << validation_html << body.str() << facts.str();
  const std::string html = report_page(render::xml_escape(dir.filename().string()), content.str());
  sink.text(out / "index.html", html);
  return out / "index.html";
}

fs::path write_report(const fs::path& dir, const ReportOptions& o) {
  ReportFiles files(dir / "report");
  return build_report(dir, o, files);
}

const std::vector<FigureKind>& figure_kinds() {
  static const std::vector<FigureKind> kinds = {
      {"ss_characterization", "the swell, wind-sea and total spectra of every sea state",
       "sea_states/<SS>_spectrum.csv (written by `wap study run`)"},
      {"signals_ss1a", "h(t) above theta(t) of the realizations of one sea state",
       "finished bimodal runs"},
      {"<ss>_spectrum_Ct", "a sea state's spectrum above its mean C_T against f_theta/f_eff",
       "the spectrum and runs with a complete averaging period"},
      {"ss1_spectrum_Ct", "SS1a-SS1c side by side: spectra above mean C_T",
       "two or more sea states named SS1<x>"},
      {"ct_vs_ftheta", "mean C_T against f_theta/f_eff, every sea state", "as <ss>_spectrum_Ct"},
      {"unimodal_vs_bimodal_f", "peak C_T against St_w, bimodal and unimodal forcing",
       "runs with a complete averaging period (and unimodal ones for the comparison)"},
      {"stw_ct", "peak C_T against St_w with the LEV model and the paper's values",
       "lev_model.csv; runs with a complete averaging period"},
      {"validation_stw_ct",
       "peak C_T against St_w: the study (and any --compare studies) against the paper, by grid",
       "runs with a complete averaging period"},
      {"stw_pitch_angle", "theta0 against St_w with the LEV model's theta0,opt",
       "lev_model.csv; runs with a complete averaging period"},
      {"vorticity_ss1a_rep", "the vorticity snapshot strip of the rendered run (a raster)",
       "`wap render RUN` first (runs/<case>/snapshots.png)"},
  };
  return kinds;
}

std::vector<StudyFigure> study_figures(const fs::path& dir, const ReportOptions& o) {
  FigureCollector got;
  build_report(dir, o, got);
  std::vector<StudyFigure> out;
  auto chart = [&](const std::string& key) -> const FigureSpec* {
    const auto it = got.charts.find(key);
    return it == got.charts.end() ? nullptr : &it->second;
  };
  std::vector<std::string> seas; // sea states with a spectrum, in name order
  for (const auto& [key, f] : got.charts)
    if (key.rfind("spectrum_", 0) == 0)
      seas.push_back(key.substr(9));
  if (!seas.empty()) {
    StudyFigure f{"ss_characterization", {}, std::min<int>(3, static_cast<int>(seas.size())), {}};
    for (const auto& ss : seas)
      f.panels.push_back(*chart("spectrum_" + ss));
    out.push_back(f);
  }
  if (chart("signals_h") && chart("signals_theta"))
    out.push_back({"signals_ss1a", {*chart("signals_h"), *chart("signals_theta")}, 1, {}});
  // A sea state's mean C_T alone: its series of the all-sea-states chart (same colour).
  auto ct_of = [&](const std::string& ss) {
    FigureSpec f = *chart("ct_vs_ftheta");
    std::vector<render::Series> keep;
    for (const auto& s : f.series)
      if (s.label == ss)
        keep.push_back(s);
    f.series = keep;
    f.title = ss + ": mean thrust against spring tuning";
    f.legend = false;
    return f;
  };
  std::vector<std::string> ss1;
  for (const auto& ss : seas) {
    std::string lower = ss;
    for (char& c : lower)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out.push_back({lower + "_spectrum_Ct", {*chart("spectrum_" + ss), ct_of(ss)}, 1, {}});
    if (lower.size() == 4 && lower.rfind("ss1", 0) == 0)
      ss1.push_back(ss);
  }
  if (ss1.size() >= 2) {
    StudyFigure f{"ss1_spectrum_Ct", {}, static_cast<int>(ss1.size()), {}};
    for (const auto& ss : ss1)
      f.panels.push_back(*chart("spectrum_" + ss));
    for (const auto& ss : ss1)
      f.panels.push_back(ct_of(ss));
    out.push_back(f);
  }
  for (const char* key :
       {"ct_vs_ftheta", "unimodal_vs_bimodal_f", "stw_ct", "stw_pitch_angle", "validation_stw_ct"})
    if (chart(key))
      out.push_back({key, {*chart(key)}, 1, {}});
  for (const auto& [key, png] : got.rasters) {
    if (std::none_of(out.begin(), out.end(),
                     [](const StudyFigure& f) { return f.name == "vorticity_ss1a_rep"; }))
      out.push_back({"vorticity_ss1a_rep", {}, 1, png});
    out.push_back({key, {}, 1, png});
  }
  return out;
}

void write_study_figure(const StudyFigure& f, const std::string& format,
                        const render::VectorSize& size, double dpi, const fs::path& out) {
  if (format != "svg" && format != "pdf" && format != "png")
    throw std::invalid_argument("unknown format '" + format + "' (svg, pdf or png)");
  const std::string svg = !f.raster.empty()      ? render::raster_svg(f.raster, size.width_pt)
                          : f.panels.size() == 1 ? render::figure_svg(f.panels.front(), size)
                                                 : render::panels_svg(f.panels, f.columns, size);
  if (format == "svg") {
    write_file_atomic(out, svg);
    return;
  }
  const fs::path tmp = out.string() + ".tmp.svg";
  write_file_atomic(tmp, svg);
  try {
    if (format == "pdf")
      render::svg_to_pdf(tmp, out);
    else
      render::svg_to_png(tmp, out, dpi);
  } catch (...) {
    fs::remove(tmp);
    throw;
  }
  fs::remove(tmp);
}

} // namespace wap::report
