#include "study.h"

#include "atomic_file.h"
#include "error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

namespace wap {

namespace fs = std::filesystem;

namespace {
template <class T>
std::vector<T> read_list(const toml::table& t, const std::string& key, std::vector<T> fallback,
                         const std::string& where) {
  const toml::node* n = t.get(key);
  if (!n)
    return fallback;
  const toml::array* a = n->as_array();
  if (!a || a->empty())
    throw InputError(where + "." + key + " must be a non-empty array");
  std::vector<T> out;
  for (const auto& e : *a) {
    if constexpr (std::is_same_v<T, std::string>) {
      auto v = e.value_exact<std::string>();
      if (!v)
        throw InputError(where + "." + key + " must hold strings");
      out.push_back(*v);
    } else if constexpr (std::is_same_v<T, int>) {
      auto v = e.value_exact<int64_t>();
      if (!v || *v < 1 || *v > 1000000)
        throw InputError(where + "." + key + " must hold integers in [1, 1e6]");
      out.push_back(static_cast<int>(*v));
    } else {
      auto d = e.value_exact<double>();
      auto i = e.value_exact<int64_t>();
      if (!d && !i)
        throw InputError(where + "." + key + " must hold numbers");
      const double v = d ? *d : static_cast<double>(*i);
      if (!(v > 0.0 && v <= 1000.0))
        throw InputError(where + "." + key + " = " + std::to_string(v) +
                         " is out of range (0, 1000]");
      out.push_back(v);
    }
  }
  if (out.size() > 10000)
    throw InputError(where + "." + key + " has more than 10000 entries");
  return out;
}

// study.initial_angles: numbers (rad) within the case file's pitch.initial_angle range, each
// once (two equal angles would be one case twice).
std::vector<double> read_angles(const toml::table& t, const std::string& where) {
  const std::string key = where + ".initial_angles";
  const toml::node* n = t.get("initial_angles");
  if (!n)
    return {0.0};
  const toml::array* a = n->as_array();
  if (!a || a->empty())
    throw InputError(key + " must be a non-empty array of angles in rad");
  if (a->size() > 1000)
    throw InputError(key + " has more than 1000 entries");
  std::vector<double> out;
  for (const auto& e : *a) {
    auto d = e.value_exact<double>();
    auto i = e.value_exact<int64_t>();
    if (!d && !i)
      throw InputError(key + " must hold numbers (rad)");
    const double v = d ? *d : static_cast<double>(*i);
    if (!(v >= -1.5 && v <= 1.5))
      throw InputError(key + " = " + std::to_string(v) + " is out of range [-1.5, 1.5] rad");
    if (std::find(out.begin(), out.end(), v) != out.end())
      throw InputError(key + " holds " + std::to_string(v) + " twice");
    out.push_back(v);
  }
  return out;
}

std::string ratio_text(double r) {
  std::ostringstream s;
  s << r;
  return s.str();
}
} // namespace

StudyConfig parse_study(std::string_view text, const std::string& origin) {
  toml::table root = parse_toml(text, origin);
  StudyConfig s;
  TableReader top(&root, origin, "");
  s.name = top.text("name", s.name);
  const toml::table* st = top.subtable("study");
  TableReader study(st, origin, "study");
  const std::string where = origin + ": study";
  if (st) {
    s.f_ratios = read_list<double>(*st, "f_ratios", s.f_ratios, where);
    s.realizations = read_list<int>(*st, "realizations", s.realizations, where);
    s.forcings = read_list<std::string>(*st, "forcings", s.forcings, where);
    s.initial_angles = read_angles(*st, where);
  }
  for (const char* k : {"f_ratios", "realizations", "forcings", "initial_angles"})
    study.mark_known(k);
  for (const auto& f : s.forcings)
    if (f != "bimodal" && f != "sinusoid" && f != "unimodal")
      throw InputError(where + ".forcings: '" + f +
                       "' is not allowed (bimodal, sinusoid, unimodal)");
  // The shared run settings, checked as in a case file.
  WapConfig& w = s.run;
  w.preset = study.text("preset", w.preset, {"coarse", "medium", "paper"});
  w.re = study.number("re", w.re, {1.0, 1e7});
  w.dx = study.number("dx", w.dx, {0.0, 0.5});
  w.solver = study.text("solver", w.solver, {"cartesian", "ogrid"});
  w.around = static_cast<int>(study.integer("around", w.around, 0, 8192));
  if (w.around % 2 != 0)
    throw InputError(study.where("around") + " must be even (a real FFT round the foil)");
  w.wall_spacing = study.number("wall_spacing", w.wall_spacing, {0.0, 0.2});
  w.growth = read_ogrid_growth(study, "growth", w.growth);
  w.outer_growth = read_ogrid_growth(study, "outer_growth", w.outer_growth);
  w.advection_across = study.text("advection_across", w.advection_across, ogrid_upwind_names());
  w.advection_along = study.text("advection_along", w.advection_along, ogrid_upwind_names());
  w.advection_form = study.text("advection_form", w.advection_form, ogrid_form_names());
  if (const auto why =
          ogrid_scheme_conflict(w.advection_across, w.advection_along, w.advection_form);
      !why.empty())
    throw InputError(study.where("advection_form") + why);
  w.transient_periods = study.number("transient_periods", w.transient_periods, {0.0, 1000.0});
  w.averaging_periods =
      static_cast<int>(study.integer("averaging_periods", w.averaging_periods, 1, 1000));
  w.t_end = study.number("t_end", w.t_end, {0.0, 1e7});
  w.fields_every = study.number("fields_every", w.fields_every, {0.0, 1e6});
  w.scheme = study.text("coupling", w.scheme, {"explicit", "iterative"});
  w.inertia = study.number("inertia", w.inertia, {1e-4, 1e6});
  w.ramp_time = study.number("ramp_time", w.ramp_time, {0.0, 1e4});
  s.render_case = study.text("render_case", s.render_case);
  const auto seed = study.integer("seed", 2026, 0, std::numeric_limits<long long>::max());
  study.finish();
  top.mark_known("sea_state");
  top.finish();
  const toml::node* ssn = root.get("sea_state");
  if (!ssn || !ssn->as_array() || ssn->as_array()->empty())
    throw InputError(origin + ": the study needs at least one [[sea_state]] table");
  int k = 0;
  for (const auto& e : *ssn->as_array()) {
    const toml::table* t = e.as_table();
    if (!t)
      throw InputError(origin + ": sea_state entries must be tables ([[sea_state]])");
    const std::string prefix = "sea_state[" + std::to_string(k++) + "]";
    toml::table copy = *t;
    std::string nm = "SS" + std::to_string(k);
    if (auto n = copy.get("name")) {
      auto v = n->value_exact<std::string>();
      if (!v || v->empty() || v->find_first_of("/\\ ") != std::string::npos)
        throw InputError(origin + ": " + prefix + ".name must be a short name without spaces or /");
      nm = *v;
      copy.erase("name");
    }
    TableReader rs(&copy, origin, prefix), rw(nullptr, origin, "waves");
    WaveConfig wc = read_wave_config(rs, rw);
    wc.seed = static_cast<std::uint64_t>(seed);
    if (wc.forcing == "measured")
      for (const auto& f : s.forcings)
        if (f == "sinusoid")
          throw InputError(origin + ": " + prefix +
                           " is a measured sea: study.forcings may "
                           "hold 'bimodal' (the sea as measured) and "
                           "'unimodal', not 'sinusoid'");
    s.sea_states.emplace_back(nm, wc);
  }
  return s;
}

StudyConfig load_study(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string() + ": cannot open the study file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_study(s.str(), path.string());
}

std::string member_suffix(double angle) {
  if (angle == 0.0)
    return "";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, angle);
  std::string t(buf, ec == std::errc() ? end : buf);
  // 1e-06 -> 1e-6: the exponent's leading zeros carry nothing
  if (const auto e = t.find('e'); e != std::string::npos) {
    std::size_t d = e + 1;
    if (d < t.size() && (t[d] == '-' || t[d] == '+'))
      ++d;
    while (d + 1 < t.size() && t[d] == '0')
      t.erase(d, 1);
  }
  return "_theta" + t;
}

std::vector<StudyCase> expand(const StudyConfig& s) {
  std::vector<StudyCase> out;
  for (const auto& [ss, wc] : s.sea_states)
    for (const auto& forcing : s.forcings)
      for (double f : s.f_ratios)
        for (int r : s.realizations)
          for (double angle : s.initial_angles) {
            StudyCase c;
            c.sea_state = ss;
            // a measured sea is run as measured where the study says "bimodal" (the sea itself)
            c.forcing = wc.forcing == "measured" && forcing == "bimodal" ? "measured" : forcing;
            c.f_ratio = f;
            c.realization = r;
            c.initial_angle = angle;
            c.id = ss + "_" + c.forcing + "_f" + ratio_text(f) + "_R" + std::to_string(r) +
                   member_suffix(angle);
            c.config.name = c.id;
            c.config.waves = wc;
            c.config.waves.realization = r;
            if (forcing == "sinusoid") {
              c.config.waves.forcing = "sinusoid";
              c.config.waves.match = "st_w";
            } else if (forcing == "unimodal") {
              // Raut et al.'s comparison: one Bretschneider spectrum with the bimodal state's
              // energy, its peak at the bimodal f_eff.
              const WaveForcing bf = make_wave_forcing(wc);
              c.config.waves.forcing = "unimodal";
              c.config.waves.shape = "bretschneider";
              c.config.waves.hs = 4.0 * std::sqrt(bf.E_total);
              c.config.waves.fp = bf.f_eff;
            }
            c.config.wap = s.run;
            c.config.wap->f_ratio = f;
            c.config.wap->initial_angle = angle;
            out.push_back(std::move(c));
          }
  return out;
}

int write_summary(const fs::path& dir, const std::vector<StudyCase>& cases,
                  const std::vector<std::string>& failures) {
  std::ostringstream s;
  s << std::setprecision(8)
    << "case,sea_state,forcing,lambda_E,St_w,f_eff,f_ratio,K,realization,initial_angle,CT_mean,"
       "theta0,n_cycles,status,reason\n";
  int finished = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const StudyCase& c = cases[k];
    const fs::path m = dir / "runs" / c.id / "metrics.json";
    std::string status = "missing", reason = k < failures.size() ? failures[k] : "";
    nlohmann::json j;
    if (fs::exists(m)) {
      try {
        std::ifstream in(m);
        j = nlohmann::json::parse(in);
        status = j.value("status", "unknown");
        if (j.contains("message"))
          reason = j["message"].get<std::string>();
      } catch (const std::exception& e) {
        status = "failed";
        reason = std::string("unreadable metrics.json: ") + e.what();
      }
    } else if (!reason.empty()) {
      status = "failed";
    }
    if (status == "finished")
      ++finished;
    auto num = [&](const char* key) {
      std::ostringstream v;
      v << std::setprecision(8);
      if (j.contains(key) && j[key].is_number())
        v << j[key].get<double>();
      return v.str();
    };
    for (char& ch : reason)
      if (ch == ',' || ch == '\n' || ch == '"')
        ch = ';';
    s << c.id << "," << c.sea_state << "," << c.forcing << "," << num("lambda_E") << ","
      << num("St_w") << "," << num("f_eff") << "," << c.f_ratio << "," << num("K") << ","
      << c.realization << "," << c.initial_angle << "," << num("CT_mean") << "," << num("theta0")
      << "," << num("n_cycles") << "," << status << "," << reason << "\n";
  }
  write_file_atomic(dir / "summary.csv", s.str());
  return finished;
}

} // namespace wap
