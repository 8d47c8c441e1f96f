#include "motion_path.h"

#include "error.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace wap {

MotionPath MotionPath::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open the motion file");
  std::vector<double> t, x, y, a;
  std::string line;
  int lineno = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++lineno;
    std::replace(line.begin(), line.end(), ',', ' ');
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
      continue;
    std::istringstream s(line);
    double v[4];
    bool ok = true;
    for (double& c : v)
      ok = ok && static_cast<bool>(s >> c) && std::isfinite(c);
    if (!ok) {
      if (header_allowed && std::isalpha(static_cast<unsigned char>(line[first]))) {
        header_allowed = false;
        continue;
      }
      throw InputError(path + ":" + std::to_string(lineno) +
                       ": expected four numbers 't x y angle' (angle in radians)");
    }
    header_allowed = false;
    if (!t.empty() && !(v[0] > t.back()))
      throw InputError(path + ":" + std::to_string(lineno) + ": t = " + std::to_string(v[0]) +
                       " must be greater than the previous row's " + std::to_string(t.back()));
    t.push_back(v[0]);
    x.push_back(v[1]);
    y.push_back(v[2]);
    a.push_back(v[3]);
  }
  if (t.size() < 4)
    throw InputError(path + ": a motion file needs at least 4 rows, it has " +
                     std::to_string(t.size()));
  return MotionPath(std::move(t), std::move(x), std::move(y), std::move(a));
}

MotionPath::MotionPath(std::vector<double> t, std::vector<double> x, std::vector<double> y,
                       std::vector<double> angle)
    : t_(std::move(t)) {
  x_ = natural(t_, x);
  y_ = natural(t_, y);
  a_ = natural(t_, angle);
}

// Second derivatives of the natural cubic spline (zero at both ends): the tridiagonal
// system h_{k-1} m_{k-1} + 2 (h_{k-1} + h_k) m_k + h_k m_{k+1} = 6 (slope_k - slope_{k-1}).
MotionPath::Spline MotionPath::natural(const std::vector<double>& t, const std::vector<double>& v) {
  const std::size_t n = t.size();
  Spline s;
  s.v = v;
  s.m.assign(n, 0.0);
  if (n < 3)
    return s; // a straight line
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
    const double rhs = 6.0 * ((v[k + 1] - v[k]) / h1 - (v[k] - v[k - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - h0 * c[k - 1];
    c[k] = h1 / diag;
    d[k] = (rhs - h0 * d[k - 1]) / diag;
  }
  for (std::size_t k = n - 2; k > 0; --k)
    s.m[k] = d[k] - c[k] * s.m[k + 1];
  return s;
}

void MotionPath::eval(const Spline& s, std::size_t k, double t, double& f, double& df,
                      double& ddf) const {
  const double h = t_[k + 1] - t_[k];
  const double A = (t_[k + 1] - t) / h, B = (t - t_[k]) / h;
  const double m0 = s.m[k], m1 = s.m[k + 1];
  f = A * s.v[k] + B * s.v[k + 1] + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6.0;
  df = (s.v[k + 1] - s.v[k]) / h + ((1.0 - 3.0 * A * A) * m0 + (3.0 * B * B - 1.0) * m1) * h / 6.0;
  ddf = A * m0 + B * m1;
}

Pose MotionPath::at(double t) const {
  Pose p;
  const bool before = t <= t_.front(), after = t >= t_.back();
  const double tc = std::clamp(t, t_.front(), t_.back());
  const std::size_t k =
      std::min<std::size_t>(
          static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), tc) - t_.begin()),
          t_.size() - 1) -
      1;
  eval(x_, k, tc, p.position.x, p.velocity.x, p.acceleration.x);
  eval(y_, k, tc, p.position.y, p.velocity.y, p.acceleration.y);
  eval(a_, k, tc, p.angle, p.omega, p.alpha);
  if (before || after) { // held at rest at the end pose
    p.velocity = {0.0, 0.0};
    p.acceleration = {0.0, 0.0};
    p.omega = p.alpha = 0.0;
  }
  return p;
}

} // namespace wap
