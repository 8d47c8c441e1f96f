#include "validation_section.h"

#include "markup.h"
#include "report_tables.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace wap::report {

namespace fs = std::filesystem;

namespace {
std::string percent(double x) {
  if (!std::isfinite(x))
    return "–";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << (x >= 0 ? "+" : "") << 100 * x << " %";
  return s.str();
}
std::string share(double x) { // a fraction as "12.3 %"
  return std::isfinite(x) ? percent(x).substr(1) : "–";
}
std::string esc(const std::string& s) {
  return render::xml_escape(s);
}
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in)
    return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}
double number(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}
} // namespace

const std::vector<PaperPeak>& paper_peaks() {
  static const std::vector<PaperPeak> p = {
      {0.103, 0.04}, {0.16, 0.17}, {0.228, 0.44}, {0.437, 1.86}};
  return p;
}

double paper_peak_ct(double St_w) {
  for (const PaperPeak& p : paper_peaks())
    if (std::abs(p.St_w - St_w) <= 0.005)
      return p.CT;
  return NAN;
}

std::string grid_description(const nlohmann::json& m) {
  if (!m.is_object() || !m.contains("solver") || !m["solver"].is_string())
    return "";
  auto integer = [&](const char* k) {
    return m.contains(k) && m[k].is_number() ? std::to_string(m[k].get<long long>()) : "?";
  };
  const std::string scheme = m.contains("convection") && m["convection"].is_string()
                                 ? m["convection"].get<std::string>()
                                 : "";
  std::string d;
  if (m["solver"] == "ogrid")
    d = "O-grid " + integer("nx") + " round x " + integer("ny") + " across";
  else
    d = "Cartesian dx " + fmt(number(m, "dx"), 4) + " (" + integer("nx") + " x " + integer("ny") +
        ")";
  if (!scheme.empty())
    d += ", " + scheme;
  return d;
}

std::string StudyStanding::label() const {
  if (grids.empty())
    return dir.filename().string();
  return grids.size() == 1 ? grids.front() : "several grids (" + std::to_string(grids.size()) + ")";
}

StudyStanding read_study_standing(const fs::path& dir) {
  const Table summary = read_csv(dir / "summary.csv");
  if (summary.empty())
    throw std::runtime_error(dir.string() + " has no summary.csv: run `wap study run` first");
  StudyStanding s;
  s.dir = dir;
  struct Run {
    double CT, theta0, St_w, lev;
    int realization;
  };
  std::map<std::string, std::map<double, std::vector<Run>>> by; // sea state, f_ratio
  for (const auto& r : summary) {
    if (r.count("forcing") == 0 || r.at("forcing") != "bimodal" || r.count("status") == 0 ||
        r.at("status") != "finished" || !std::isfinite(num(r, "CT_mean")))
      continue;
    const nlohmann::json m = read_json(dir / "runs" / r.at("case") / "metrics.json");
    const std::string g = grid_description(m);
    if (!g.empty() && std::find(s.grids.begin(), s.grids.end(), g) == s.grids.end())
      s.grids.push_back(g);
    ++s.runs;
    by[r.at("sea_state")][num(r, "f_ratio")].push_back({num(r, "CT_mean"), num(r, "theta0"),
                                                        num(r, "St_w"), number(m, "lev_theta0_opt"),
                                                        integer(r, "realization")});
  }
  for (const auto& [ss, per] : by)
    for (const auto& [fr, list] : per) {
      std::map<int, std::vector<const Run*>> of;
      for (const Run& r : list)
        of[r.realization].push_back(&r);
      for (const auto& [real, runs] : of) {
        if (runs.size() < 2)
          continue;
        MemberSpread m;
        m.sea_state = ss;
        m.f_ratio = fr;
        m.realization = real;
        m.members = static_cast<int>(runs.size());
        double sum = 0, sq = 0, tsum = 0;
        m.CT_min = m.theta0_min = INFINITY;
        m.CT_max = m.theta0_max = -INFINITY;
        for (const Run* r : runs) {
          sum += r->CT;
          tsum += r->theta0;
          m.CT_min = std::min(m.CT_min, r->CT);
          m.CT_max = std::max(m.CT_max, r->CT);
          m.theta0_min = std::min(m.theta0_min, r->theta0);
          m.theta0_max = std::max(m.theta0_max, r->theta0);
        }
        const double n = static_cast<double>(runs.size());
        m.CT_mean = sum / n;
        m.theta0_mean = tsum / n;
        for (const Run* r : runs)
          sq += (r->CT - m.CT_mean) * (r->CT - m.CT_mean);
        m.CT_std = std::sqrt(sq / (n - 1));
        s.members.push_back(m);
      }
    }
  for (const auto& [ss, per] : by) {
    StudyPeak best;
    best.sea_state = ss;
    const auto realization = [](const Run& r) { return r.realization; };
    const auto [it, ct] = best_tuning(
        per, [](const Run& r) { return r.CT; }, realization);
    if (it != per.end()) {
      const auto& [fr, list] = *it;
      best.f_ratio = fr;
      best.CT = ct;
      best.theta0 = ensemble_mean(
          list, [](const Run& r) { return r.theta0; }, realization);
      best.St_w = list.front().St_w;
      best.lev_theta0_opt = list.front().lev;
      best.realizations = realization_count(list, realization);
      best.fewer = fewer_realizations(per, realization);
      best.runs = static_cast<int>(list.size());
      auto [lo, hi] = std::minmax_element(list.begin(), list.end(),
                                          [](const Run& a, const Run& b) { return a.CT < b.CT; });
      best.CT_min = lo->CT;
      best.CT_max = hi->CT;
      auto [tlo, thi] = std::minmax_element(
          list.begin(), list.end(), [](const Run& a, const Run& b) { return a.theta0 < b.theta0; });
      best.theta0_min = tlo->theta0;
      best.theta0_max = thi->theta0;
    }
    s.peaks.push_back(best);
  }
  std::sort(s.peaks.begin(), s.peaks.end(),
            [](const StudyPeak& a, const StudyPeak& b) { return a.St_w < b.St_w; });
  return s;
}

std::vector<ReferenceComparison> read_reference_comparisons(const fs::path& dir,
                                                            std::vector<std::string>& notes) {
  std::vector<ReferenceComparison> out;
  const fs::path folder = dir / "validation";
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().extension() == ".json")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    const nlohmann::json j = read_json(f);
    if (!j.is_object() || !j.contains("reference") || !j.contains("window") ||
        !j["window"].is_array() || j["window"].size() != 2) {
      notes.push_back("validation/" + f.filename().string() +
                      ": not a `wap compare --json-file` result, left out");
      continue;
    }
    ReferenceComparison c;
    c.name = f.stem().string();
    c.run = j.value("run", "");
    c.reference = j.value("reference", "");
    c.grid = j.value("run_grid", "");
    c.t0 = j["window"][0].is_number() ? j["window"][0].get<double>() : NAN;
    c.t1 = j["window"][1].is_number() ? j["window"][1].get<double>() : NAN;
    auto quantity = [&](const char* k, ReferenceComparison::Quantity& q) {
      if (!j.contains(k) || !j[k].is_object())
        return;
      q.present = true;
      q.mean_error = number(j[k], "mean_error");
      q.amplitude_error = number(j[k], "amplitude_error");
      q.rel_rms_diff = number(j[k], "rel_rms_diff");
      q.correlation = number(j[k], "correlation");
    };
    quantity("CT", c.CT);
    quantity("CL", c.CL);
    quantity("CM", c.CM);
    if (j.contains("pitch") && j["pitch"].is_object()) {
      const auto& p = j["pitch"];
      if (p.contains("with_reference_moment"))
        c.pitch_with_reference = number(p["with_reference_moment"], "relative");
      if (p.contains("with_run_moment"))
        c.pitch_with_run = number(p["with_run_moment"], "relative");
    }
    out.push_back(c);
  }
  return out;
}

ValidationSection validation_section(const StudyStanding& study,
                                     const std::vector<StudyStanding>& others,
                                     const std::vector<ReferenceComparison>& references) {
  ValidationSection v;
  std::ostringstream h, csv;
  csv << "study,grid,sea_state,St_w,f_ratio_at_peak,CT_peak,CT_min,CT_max,CT_paper,CT_ratio,"
         "theta0,theta0_min,theta0_max,lev_theta0_opt,realizations,runs\n";
  h << "<h2 id=\"validation\">Validation: how far to trust these numbers</h2>\n";
  // 1. grid
  h << "<p>This study's " << study.runs << " finished bimodal run" << (study.runs == 1 ? "" : "s")
    << " used: ";
  if (study.grids.empty())
    h << "(their metrics name no solver)";
  for (std::size_t k = 0; k < study.grids.size(); ++k)
    h << (k ? "; " : "") << "<b>" << esc(study.grids[k]) << "</b>";
  h << ".";
  // What the project measured for each solver this study used (docs/validation.md): a
  // pointer for the reader, not a number computed from this study.
  auto used = [&](const char* solver) {
    return std::any_of(study.grids.begin(), study.grids.end(),
                       [&](const std::string& g) { return g.rfind(solver, 0) == 0; });
  };
  if (used("O-grid"))
    h << " The body-fitted O-grid is the solver checked against the body-fitted reference on "
         "the moving foil: on the same motions its mean thrust is within a few per cent of the "
         "reference's, its moment history not yet within 15 % (docs/validation.md, issue 13).";
  if (used("Cartesian"))
    h << " The Cartesian immersed boundary's thrust was measured 20-60 % below the reference "
         "on the same motions at its presets (docs/validation.md): read its numbers as a lower "
         "bound.";
  h << "</p>\n";
  // 2. against the paper
  auto rows = [&](const StudyStanding& s, std::ostringstream& t) {
    for (const StudyPeak& p : s.peaks) {
      const double paper = paper_peak_ct(p.St_w);
      t << "<tr><td>" << esc(s.label()) << "</td><td>" << esc(p.sea_state) << "</td><td>"
        << fmt(p.St_w) << "</td><td>" << fmt(p.f_ratio) << "</td><td>" << fmt(p.CT) << " ("
        << fmt(p.CT_min) << " – " << fmt(p.CT_max) << ", " << p.realizations << " R"
        << (p.runs > p.realizations ? ", " + std::to_string(p.runs) + " runs" : "") << ")</td><td>"
        << fmt(paper) << "</td><td>" << fmt(p.CT / paper, 2) << "</td><td>" << fmt(p.theta0) << " ("
        << fmt(p.theta0_min) << " – " << fmt(p.theta0_max) << ")</td><td>" << fmt(p.lev_theta0_opt)
        << "</td></tr>\n";
      csv << s.dir.filename().string() << ",\"" << s.label() << "\"," << p.sea_state << ","
          << p.St_w << "," << p.f_ratio << "," << p.CT << "," << p.CT_min << "," << p.CT_max << ","
          << paper << "," << p.CT / paper << "," << p.theta0 << "," << p.theta0_min << ","
          << p.theta0_max << "," << p.lev_theta0_opt << "," << p.realizations << "," << p.runs
          << "\n";
    }
  };
  // this study first, then each --compare'd one: the order of every table's rows
  auto each_study = [&](const auto& visit) {
    visit(study);
    for (const StudyStanding& o : others)
      visit(o);
  };
  std::ostringstream table;
  each_study([&](const StudyStanding& s) { rows(s, table); });
  h << "<h3>Against the paper</h3><p>Per sea state, the tuning of highest ensemble-mean C_T "
       "among those run (the perturbed members of a realization, where there are any, averaged "
       "before the realizations), the range of its runs, the paper's peak value quoted in its "
       "text, "
       "and the pitch amplitude there against the LEV model's optimum theta0,opt."
    << (others.empty() ? ""
                       : " Rows of other studies (<code>--compare</code>) show how the answer "
                         "moves with the grid.")
    << "</p>\n<table><tr><th>grid</th><th>sea state</th><th>St_w</th><th>f_theta/f_eff at "
       "peak</th><th>peak mean C_T (min – max)</th><th>paper</th><th>ratio</th><th>theta0 "
       "(rad)</th><th>LEV theta0,opt</th></tr>\n"
    << table.str() << "</table>\n";
  std::ostringstream uneven;
  auto uneven_notes = [&](const StudyStanding& s) {
    for (const StudyPeak& p : s.peaks)
      if (!p.fewer.empty())
        uneven << (uneven.str().empty() ? "" : "; ") << esc(s.label()) << ", " << esc(p.sea_state)
               << ": f_theta/f_eff = " << esc(p.fewer);
  };
  each_study(uneven_notes);
  if (!uneven.str().empty())
    h << "<p>Tunings that cover fewer realizations than the others of their sea "
         "state, so that the peak search compares means over unlike ensembles: "
      << uneven.str() << ".</p>\n";
  // 2b. perturbed members
  std::ostringstream members;
  auto member_rows = [&](const StudyStanding& s) {
    for (const MemberSpread& m : s.members)
      members << "<tr><td>" << esc(s.label()) << "</td><td>" << esc(m.sea_state) << "</td><td>"
              << fmt(m.f_ratio) << "</td><td>R" << m.realization << "</td><td>" << m.members
              << "</td><td>" << fmt(m.CT_mean) << " (" << fmt(m.CT_min) << " – " << fmt(m.CT_max)
              << ")</td><td>" << share(m.CT_std / std::abs(m.CT_mean)) << "</td><td>"
              << fmt(m.theta0_mean) << " (" << fmt(m.theta0_min) << " – " << fmt(m.theta0_max)
              << ")</td></tr>\n";
  };
  each_study(member_rows);
  if (!members.str().empty())
    h << "<h3>Perturbed members</h3><p>Realizations run several times from initial angles "
         "theta(0) that differ by a few microradians (<code>initial_angles</code> of the "
         "study file). Where the members' one-period means spread, that spread, not one run, "
         "is what a grid change has to be read against.</p>\n<table><tr><th>grid</th><th>sea "
         "state</th><th>f_theta/f_eff</th><th>realization</th><th>members</th><th>mean C_T "
         "(min – max)</th><th>std / mean</th><th>theta0 (min – max)</th></tr>\n"
      << members.str() << "</table>\n";
  v.html_before_figure = h.str();
  // 3. against the reference
  std::ostringstream r;
  r << "<h3>Against a body-fitted reference on the same motion</h3>\n";
  if (references.empty()) {
    r << "<p>This study holds no comparison with the body-fitted reference. Replay one of its "
         "passive runs there (../shared/peers/replay) and run <code>wap compare RUN REF.csv "
         "--pitch --json-file STUDY/validation/NAME.json</code>; every such file appears "
         "here.</p>\n";
  } else {
    r << "<p>Errors are run against reference: mean C_T, amplitudes of C_L and C_M, and "
         "rms(run − ref)/rms(ref) of the histories. The pitch columns give the residual of "
         "I theta'' + c theta' + K theta = C_M on the run's own theta(t), as a fraction of "
         "the moment's rms, with the run's moment and with the reference's: when the second "
         "is small the reference confirms the passive response itself.</p>\n"
      << "<table><tr><th>comparison</th><th>grid</th><th>window</th><th>mean C_T</th>"
         "<th>C_L amp.</th><th>C_M amp.</th><th>rms diff C_T / C_L / C_M</th><th>corr "
         "C_M</th><th>pitch residual (run / reference C_M)</th></tr>\n";
    for (const ReferenceComparison& c : references) {
      r << "<tr><td title=\"" << esc(c.run) << " against " << esc(c.reference) << "\">"
        << esc(c.name) << "</td><td>" << esc(c.grid.empty() ? "–" : c.grid) << "</td><td>["
        << fmt(c.t0, 4) << ", " << fmt(c.t1, 4) << "]</td><td>" << percent(c.CT.mean_error)
        << "</td><td>" << percent(c.CL.amplitude_error) << "</td><td>"
        << percent(c.CM.amplitude_error) << "</td><td>" << fmt(c.CT.rel_rms_diff, 2) << " / "
        << fmt(c.CL.rel_rms_diff, 2) << " / " << fmt(c.CM.rel_rms_diff, 2) << "</td><td>"
        << fmt(c.CM.correlation, 3) << "</td><td>";
      if (std::isfinite(c.pitch_with_reference))
        r << share(c.pitch_with_run) << " / " << share(c.pitch_with_reference);
      else
        r << "–";
      r << "</td></tr>\n";
    }
    r << "</table>\n";
  }
  v.html_after_figure = r.str();
  // 4. the figure
  render::FigureSpec& f = v.figure;
  f.title = "Peak thrust against St_w: this study and the paper";
  f.xlabel = "St_w";
  f.ylabel = "peak mean C_T";
  f.xrange = {0.0, 0.5};
  f.legend_left = true;
  f.empty_note = "no sea state has a finished bimodal run with a complete averaging period";
  render::Series paper;
  paper.label = "paper (from its text)";
  paper.style = render::Series::Style::points;
  paper.color = render::palette(6);
  paper.marker = 5;
  for (const PaperPeak& p : paper_peaks()) {
    paper.x.push_back(p.St_w);
    paper.y.push_back(p.CT);
  }
  auto points = [](const StudyStanding& s, int colour, int marker) {
    render::Series p;
    p.label = s.label();
    p.style = render::Series::Style::points;
    p.color = render::palette(colour);
    p.marker = marker;
    for (const StudyPeak& k : s.peaks) {
      p.x.push_back(k.St_w);
      p.y.push_back(k.CT);
      p.lo.push_back(k.CT_min);
      p.hi.push_back(k.CT_max);
    }
    return p;
  };
  if (!study.peaks.empty() ||
      std::any_of(others.begin(), others.end(), [](const auto& o) { return !o.peaks.empty(); })) {
    f.series.push_back(paper);
    int k = 1;
    for (const StudyStanding& o : others) {
      f.series.push_back(points(o, k, k % 3 == 1 ? 4 : k % 3 == 2 ? 1 : 2));
      ++k;
    }
    f.series.push_back(points(study, 0, 3));
  }
  v.csv = csv.str();
  return v;
}

} // namespace wap::report
