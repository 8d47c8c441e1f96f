#include "flow_samples.h"

#include "atomic_file.h"
#include "error.h"
#include "run.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace wap {

namespace {
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream row(line);
  for (std::string cell; std::getline(row, cell, ',');) {
    const auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  return cells;
}

bool parse_number(const std::string& s, double& x) {
  try {
    std::size_t used = 0;
    x = std::stod(s, &used);
    return used == s.size() && std::isfinite(x);
  } catch (const std::exception&) {
    return false;
  }
}
} // namespace

std::vector<Vec2> read_points_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in)
    throw InputError(file.string() + ": cannot be read (a CSV of points with columns x and y)");
  std::string line;
  int line_no = 0;
  int ix = -1, iy = -1;
  std::vector<Vec2> points;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    const std::vector<std::string> cells = split_csv(line);
    if (ix < 0) {
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (cells[k] == "x")
          ix = static_cast<int>(k);
        if (cells[k] == "y")
          iy = static_cast<int>(k);
      }
      if (ix < 0 || iy < 0)
        throw InputError(file.string() + ":" + std::to_string(line_no) +
                         ": the header must name columns x and y (got '" + line + "')");
      continue;
    }
    Vec2 p;
    if (static_cast<int>(cells.size()) <= std::max(ix, iy) || !parse_number(cells[ix], p.x) ||
        !parse_number(cells[iy], p.y))
      throw InputError(file.string() + ":" + std::to_string(line_no) +
                       ": x and y must be finite numbers (got '" + line + "')");
    points.push_back(p);
  }
  if (points.empty())
    throw InputError(file.string() + ": no points (a header naming x and y, then one row per "
                                     "point)");
  return points;
}

RunSamples sample_run(const std::filesystem::path& run_dir, const std::vector<Vec2>& points,
                      PointFrame frame) {
  const std::unique_ptr<FoilFlow> flow = load_ogrid_run_flow("wap sample", run_dir);
  const OGridFlow& f = *flow->body_fitted();
  RunSamples r;
  r.time = f.time();
  r.pose = f.pose();
  const Placement place(r.pose);
  const Vec2 free_stream = f.params().freestream(r.time);
  r.samples.reserve(points.size());
  for (const Vec2& p : points) {
    FlowSample s;
    s.point = p;
    const Vec2 lab = frame == PointFrame::body ? place.to_lab(p) : p;
    if (!ogrid_lab_sample(f, place, lab, s.velocity, s.vorticity)) {
      const Vec2 X = place.to_body(lab);
      s.in_flow = false;
      s.vorticity = 0.0;
      const bool beyond =
          std::hypot(X.x - f.grid().spec().centre.x, X.y) > 0.5 * f.grid().spec().far_field;
      s.velocity = beyond ? free_stream : r.pose.velocity_at(lab);
    }
    r.samples.push_back(s);
  }
  return r;
}

void write_samples_csv(const std::filesystem::path& file, const std::string& run_name,
                       const RunSamples& s, PointFrame frame) {
  std::ostringstream out;
  out.precision(17);
  out << "# wap sample of " << run_name << " at t = " << s.time << "; pivot at ("
      << s.pose.position.x << ", " << s.pose.position.y << "), angle " << s.pose.angle
      << " rad; points in the " << (frame == PointFrame::body ? "body" : "lab")
      << " frame; velocity lab-frame, absolute\n";
  out << "x,y,u,v,omega,in_flow\n";
  for (const FlowSample& p : s.samples)
    out << p.point.x << ',' << p.point.y << ',' << p.velocity.x << ',' << p.velocity.y << ','
        << p.vorticity << ',' << (p.in_flow ? 1 : 0) << '\n';
  write_file_atomic(file, out.str());
}

} // namespace wap
