#pragma once
// The CSV and number readers the report's sections share (a study's summary.csv, its sea
// states' spectra): forgiving by design, a missing file is an empty table, a missing or
// malformed cell NaN, since the report shows what a study has and says what it lacks.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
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

// The tuning of highest ensemble-mean C_T: in `per` (f_theta/f_eff -> that tuning's runs), the
// entry whose runs' mean of `ct(run)` is largest (the first of equals; non-finite means are
// passed over), with that mean; end() when there is none. The report's figure of peaks, its design
// table and its validation section all ask this one question, so they answer it here, the same way.
template <class PerTuning, class CT>
auto best_tuning(const PerTuning& per, CT ct)
    -> std::pair<typename PerTuning::const_iterator, double> {
  auto best = per.end();
  double best_mean = NAN;
  for (auto it = per.begin(); it != per.end(); ++it) {
    double mean = 0;
    for (const auto& run : it->second)
      mean += ct(run) / static_cast<double>(it->second.size());
    if (!std::isfinite(mean))
      continue;
    if (best == per.end() || mean > best_mean) {
      best = it;
      best_mean = mean;
    }
  }
  return {best, best_mean};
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
