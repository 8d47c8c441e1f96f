#include "history_compare.h"

#include "error.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace wap {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ','))
    out.push_back(cell);
  return out;
}

// Linear interpolation of (x, y) at q (x increasing); clamps at the ends.
double interp(const std::vector<double>& x, const std::vector<double>& y, double q) {
  if (q <= x.front())
    return y.front();
  if (q >= x.back())
    return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), q);
  const std::size_t k = static_cast<std::size_t>(it - x.begin());
  const double f = (q - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + f * (y[k] - y[k - 1]);
}

// The extremes of y over t in [t0, t1], on the history's own samples; the first of equal ones.
Extremes extremes_in(const std::vector<double>& t, const std::vector<double>& y, double t0,
                     double t1) {
  Extremes e;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0 || t[k] > t1)
      continue;
    if (!e.found || y[k] > e.max) {
      e.max = y[k];
      e.t_max = t[k];
    }
    if (!e.found || y[k] < e.min) {
      e.min = y[k];
      e.t_min = t[k];
    }
    e.found = true;
  }
  return e;
}
} // namespace

History read_history(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open " + path);
  std::string line;
  int lineno = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#')
      continue;
    header = split(line);
    break;
  }
  if (header.empty() || header[0] != "t")
    throw InputError(path + ":" + std::to_string(lineno) +
                     ": expected a header row starting with 't' (columns t, CT or CD, CL, CM)");
  // Column index -> (name, sign).
  std::vector<std::pair<std::string, double>> use(header.size(), {"", 0.0});
  for (std::size_t k = 1; k < header.size(); ++k) {
    const std::string& h = header[k];
    if (h == "CT" || h == "CL" || h == "CM")
      use[k] = {h, 1.0};
    else if (h == "CD")
      use[k] = {"CT", -1.0};
    else if (h == "CM_pivot" || h == "Cm_pivot")
      use[k] = {"CM", 1.0};
    else if (h == "theta" || h == "thetadot" || h == "hddot")
      use[k] = {h, 1.0};
  }
  History hist;
  for (const auto& [name, sign] : use)
    if (!name.empty())
      hist.columns[name];
  if (!hist.columns.count("CT") && !hist.columns.count("CL") && !hist.columns.count("CM"))
    throw InputError(path + ":" + std::to_string(lineno) + ": no CT, CD, CL or CM column");
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#')
      continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      throw InputError(path + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) +
                       " columns, the header has " + std::to_string(header.size()));
    std::vector<double> v(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      char* end = nullptr;
      v[k] = std::strtod(cells[k].c_str(), &end);
      if (end == cells[k].c_str() || !std::isfinite(v[k]))
        throw InputError(path + ":" + std::to_string(lineno) + ": column '" + header[k] +
                         "' is not a finite number");
    }
    if (!hist.t.empty() && !(v[0] > hist.t.back()))
      throw InputError(path + ":" + std::to_string(lineno) + ": times must increase");
    hist.t.push_back(v[0]);
    for (std::size_t k = 1; k < v.size(); ++k)
      if (!use[k].first.empty())
        hist.columns[use[k].first].push_back(use[k].second * v[k]);
  }
  if (hist.t.size() < 2)
    throw InputError(path + ": fewer than two rows");
  return hist;
}

HistoryComparison compare_histories(const History& run, const History& ref, double t0, double t1) {
  HistoryComparison out;
  out.t0 = std::max({t0, run.t.front(), ref.t.front()});
  out.t1 = std::min({t1, run.t.back(), ref.t.back()});
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < run.t.size(); ++k)
    if (run.t[k] >= out.t0 && run.t[k] <= out.t1)
      idx.push_back(k);
  if (idx.size() < 3)
    throw InputError("fewer than 3 samples of the run in the window [" + std::to_string(out.t0) +
                     ", " + std::to_string(out.t1) + "] that both histories cover");
  out.samples = idx.size();
  for (const char* name : {"CT", "CL", "CM"}) {
    const auto a = run.columns.find(name), b = ref.columns.find(name);
    if (a == run.columns.end() || b == ref.columns.end())
      continue;
    std::vector<double> x, y, t;
    for (std::size_t k : idx) {
      t.push_back(run.t[k]);
      x.push_back(a->second[k]);
      y.push_back(interp(ref.t, b->second, run.t[k]));
    }
    QuantityComparison q;
    q.name = name;
    const std::size_t n = t.size();
    double sx = 0, sy = 0, span = t.back() - t.front();
    for (std::size_t k = 1; k < n; ++k) {
      const double w = 0.5 * (t[k] - t[k - 1]);
      sx += w * (x[k] + x[k - 1]);
      sy += w * (y[k] + y[k - 1]);
    }
    q.mean = sx / span;
    q.mean_ref = sy / span;
    double xx = 0, yy = 0, dd = 0, cx = 0, cy = 0, cxy = 0;
    const double mx = q.mean, my = q.mean_ref;
    for (std::size_t k = 0; k < n; ++k) {
      xx += x[k] * x[k];
      yy += y[k] * y[k];
      dd += (x[k] - y[k]) * (x[k] - y[k]);
      cx += (x[k] - mx) * (x[k] - mx);
      cy += (y[k] - my) * (y[k] - my);
      cxy += (x[k] - mx) * (y[k] - my);
    }
    q.rms = std::sqrt(xx / n);
    q.rms_ref = std::sqrt(yy / n);
    q.rel_rms_diff = yy > 0 ? std::sqrt(dd / yy) : 0.0;
    q.correlation = cx > 0 && cy > 0 ? cxy / std::sqrt(cx * cy) : 0.0;
    // the run's extremes are over the same samples as x; the reference's amplitude stays on
    // its values interpolated at the run's times, its extremes on its own samples
    q.extremes = extremes_in(run.t, a->second, out.t0, out.t1);
    q.extremes_ref = extremes_in(ref.t, b->second, out.t0, out.t1);
    const auto [ylo, yhi] = std::minmax_element(y.begin(), y.end());
    q.amplitude = 0.5 * (q.extremes.max - q.extremes.min);
    q.amplitude_ref = 0.5 * (*yhi - *ylo);
    out.quantities.push_back(q);
  }
  return out;
}

std::vector<PieceShare> piece_shares(const History& run, const History& ref,
                                     const HistoryComparison& whole,
                                     const std::vector<double>& edges) {
  std::vector<double> cuts{whole.t0};
  for (double e : edges) {
    if (!(e > cuts.back() && e < whole.t1))
      throw InputError("window edge " + std::to_string(e) +
                       ": edges must increase and lie inside (" + std::to_string(whole.t0) + ", " +
                       std::to_string(whole.t1) + ")");
    cuts.push_back(e);
  }
  cuts.push_back(whole.t1);
  std::vector<PieceShare> out(cuts.size() - 1);
  for (std::size_t p = 0; p < out.size(); ++p) {
    out[p].t0 = cuts[p];
    out[p].t1 = cuts[p + 1];
  }
  for (const QuantityComparison& q : whole.quantities) {
    const std::vector<double>& x = run.columns.at(q.name);
    const std::vector<double>& y = ref.columns.at(q.name);
    std::vector<double> dd(out.size(), 0.0), yy(out.size(), 0.0), sx(out.size(), 0.0),
        sy(out.size(), 0.0);
    std::vector<std::size_t> n(out.size(), 0);
    double total = 0;
    std::size_t p = 0;
    for (std::size_t k = 0; k < run.t.size(); ++k) {
      const double t = run.t[k];
      if (t < whole.t0 || t > whole.t1)
        continue;
      while (p + 1 < out.size() && t >= out[p].t1)
        ++p;
      const double r = interp(ref.t, y, t), d = x[k] - r;
      dd[p] += d * d;
      yy[p] += r * r;
      sx[p] += x[k];
      sy[p] += r;
      ++n[p];
      total += d * d;
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].samples = n[i];
      out[i].rel_rms_diff[q.name] = yy[i] > 0 ? std::sqrt(dd[i] / yy[i]) : 0.0;
      out[i].share[q.name] = total > 0 ? dd[i] / total : 0.0;
      out[i].mean_error[q.name] = sy[i] != 0 ? sx[i] / sy[i] - 1.0 : 0.0;
    }
  }
  return out;
}

std::vector<double> pitch_moment_needed(const History& run, const PitchCoefficients& p) {
  const auto th = run.columns.find("theta"), om = run.columns.find("thetadot");
  if (th == run.columns.end() || om == run.columns.end())
    throw InputError("the run's history has no theta and thetadot columns (a WAP run's "
                     "timeseries.csv has them)");
  const std::vector<double>&t = run.t, &theta = th->second, &rate = om->second;
  const auto hd = run.columns.find("hddot");
  if (p.static_moment != 0.0 && hd == run.columns.end())
    throw InputError("a static moment needs the run's hddot column");
  std::vector<double> need(t.size(), 0.0);
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    // theta'' at t_k from thetadot by the three-point derivative on uneven spacing
    const double a = t[k] - t[k - 1], b = t[k + 1] - t[k];
    const double acc = (-b / (a * (a + b))) * rate[k - 1] + ((b - a) / (a * b)) * rate[k] +
                       (a / (b * (a + b))) * rate[k + 1];
    need[k] = p.I * acc + p.c * rate[k] + p.K * theta[k];
    if (p.static_moment != 0.0)
      need[k] += p.static_moment * hd->second[k] * std::cos(theta[k]);
    need[k] /= p.moment_scale;
  }
  return need;
}

PitchResidual pitch_residual(const History& run, const History& moment, const PitchCoefficients& p,
                             double t0, double t1) {
  const auto cm = moment.columns.find("CM");
  if (cm == moment.columns.end())
    throw InputError("the moment's history has no CM column");
  const std::vector<double> need = pitch_moment_needed(run, p);
  PitchResidual out;
  // the first and last samples have no central difference
  out.t0 = std::max({t0, run.t[1], moment.t.front()});
  out.t1 = std::min({t1, run.t[run.t.size() - 2], moment.t.back()});
  double nn = 0, mm = 0, rr = 0;
  for (std::size_t k = 1; k + 1 < run.t.size(); ++k) {
    if (run.t[k] < out.t0 || run.t[k] > out.t1)
      continue;
    const double m = interp(moment.t, cm->second, run.t[k]);
    nn += need[k] * need[k];
    mm += m * m;
    rr += (need[k] - m) * (need[k] - m);
    ++out.samples;
  }
  if (out.samples < 3)
    throw InputError("fewer than 3 samples of the run in the window [" + std::to_string(out.t0) +
                     ", " + std::to_string(out.t1) + "] that both histories cover");
  const double n = static_cast<double>(out.samples);
  out.rms_needed = std::sqrt(nn / n);
  out.rms_moment = std::sqrt(mm / n);
  out.rms_residual = std::sqrt(rr / n);
  return out;
}

} // namespace wap
