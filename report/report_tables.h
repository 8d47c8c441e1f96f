#pragma once
// The CSV and number readers the report's sections share (a study's summary.csv, its sea
// states' spectra): forgiving by design, a missing file is an empty table, a missing or
// malformed cell NaN, since the report shows what a study has and says what it lacks.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace wap::report {

using Table = std::vector<std::map<std::string, std::string>>;

inline Table read_csv(const std::filesystem::path& p) {
  Table t;
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line))
    return t;
  std::vector<std::string> head;
  {
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');)
      head.push_back(c);
  }
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream s(line);
    std::string c;
    for (std::size_t k = 0; k < head.size() && std::getline(s, c, ','); ++k)
      row[head[k]] = c;
    t.push_back(row);
  }
  return t;
}

inline double num(const std::map<std::string, std::string>& r, const std::string& k) {
  const auto it = r.find(k);
  if (it == r.end() || it->second.empty())
    return NAN;
  try {
    return std::stod(it->second);
  } catch (...) {
    return NAN;
  }
}

// An integer cell (a realization number): `fallback` where the cell is missing, malformed or
// out of int's range, since casting such a double to int is undefined.
inline int integer(const std::map<std::string, std::string>& r, const std::string& k,
                   int fallback = 0) {
  const double x = num(r, k);
  return std::isfinite(x) && std::abs(x) < 1e9 ? static_cast<int>(x) : fallback;
}

// The ensemble mean of `value(run)` over `runs`, realization by realization: the runs of one
// realization (its perturbed members, `wap study`'s initial_angles) are averaged first, then the
// realizations, so that a realization run as five members weighs as much as one run once. NaN
// for no runs.
template <class Runs, class Value, class Realization>
double ensemble_mean(const Runs& runs, Value value, Realization realization) {
  std::map<int, std::pair<double, int>> per; // realization -> (sum, count)
  for (const auto& run : runs) {
    auto& [sum, n] = per[realization(run)];
    sum += value(run);
    ++n;
  }
  if (per.empty())
    return NAN;
  double mean = 0;
  for (const auto& [r, sn] : per)
    mean += sn.first / sn.second / static_cast<double>(per.size());
  return mean;
}

// The tuning of highest ensemble-mean C_T: in `per` (f_theta/f_eff -> that tuning's runs), the
// entry whose ensemble mean of `ct(run)` (ensemble_mean, by `realization(run)`) is largest (the
// first of equals; non-finite means are passed over), with that mean; end() when there is none.
// The report's figure of peaks, its design table and its validation section all ask this one
// question, so they answer it here, the same way.
template <class PerTuning, class CT, class Realization>
auto best_tuning(const PerTuning& per, CT ct, Realization realization)
    -> std::pair<typename PerTuning::const_iterator, double> {
  auto best = per.end();
  double best_mean = NAN;
  for (auto it = per.begin(); it != per.end(); ++it) {
    const double mean = ensemble_mean(it->second, ct, realization);
    if (!std::isfinite(mean))
      continue;
    if (best == per.end() || mean > best_mean) {
      best = it;
      best_mean = mean;
    }
  }
  return {best, best_mean};
}

// How many distinct realizations `runs` cover (perturbed members of one count once).
template <class Runs, class Realization>
int realization_count(const Runs& runs, Realization realization) {
  std::set<int> seen;
  for (const auto& run : runs)
    seen.insert(realization(run));
  return static_cast<int>(seen.size());
}

// The tunings of `per` (f_theta/f_eff -> its runs) that cover fewer realizations than the
// best-covered one, as text for a caption: "3 (1 of 3 realizations), 8 (2 of 3)"; empty where
// every tuning covers as many. A mean over fewer realizations is a noisier number (SS2's three
// spread by ±5 %), so a curve or a peak search across such tunings compares unlike means and
// has to say so.
template <class PerTuning, class Realization>
std::string fewer_realizations(const PerTuning& per, Realization realization) {
  int most = 0;
  for (const auto& [f, runs] : per)
    most = std::max(most, realization_count(runs, realization));
  std::ostringstream s;
  bool first = true;
  for (const auto& [f, runs] : per) {
    const int n = realization_count(runs, realization);
    if (n == most)
      continue;
    s << (first ? "" : ", ") << f << " (" << n << " of " << most
      << (first ? " realizations)" : ")");
    first = false;
  }
  return s.str();
}

// A number for a table or caption at `prec` significant digits; "–" for NaN.
inline std::string fmt(double x, int prec = 3) {
  if (!std::isfinite(x))
    return "–";
  std::ostringstream s;
  s.precision(prec);
  s << x;
  return s.str();
}

} // namespace wap::report
