#include "field_output.h"

#include "atomic_file.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wap {

namespace fs = std::filesystem;

FieldSnapshot take_snapshot(const FlowSolver& flow, const Shape* shape, const Pose& pose,
                            const CropBox& crop) {
  const Grid& g = flow.grid();
  const int nx = g.nx();
  // The grid points (cell corners) inside the crop box (at least two each way).
  auto range = [](const std::vector<double>& xf, double lo, double hi, int& i0, int& i1) {
    const int n = static_cast<int>(xf.size()) - 1;
    i0 = 0;
    while (i0 < n - 1 && xf[i0] < lo)
      ++i0;
    i1 = n;
    while (i1 > i0 + 1 && xf[i1] > hi)
      --i1;
  };
  int i0, i1, j0, j1;
  range(g.x.xf, crop.x0, crop.x1, i0, i1);
  range(g.y.xf, crop.y0, crop.y1, j0, j1);
  FieldSnapshot s;
  s.t = flow.time();
  s.x.assign(g.x.xf.begin() + i0, g.x.xf.begin() + i1 + 1);
  s.y.assign(g.y.xf.begin() + j0, g.y.xf.begin() + j1 + 1);
  std::vector<float> w, u, v, p;
  flow.vorticity_at_corners(w);
  flow.velocity_pressure_at_corners(u, v, p);
  const Placement place(pose);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const std::size_t k = i + static_cast<std::size_t>(j) * (nx + 1);
      s.vorticity.push_back(w[k]);
      s.u.push_back(u[k]);
      s.v.push_back(v[k]);
      s.p.push_back(p[k]);
      const bool in = shape && shape->inside(place.to_body({g.x.xf[i], g.y.xf[j]}));
      s.mask.push_back(in ? 1.0f : 0.0f);
    }
  if (shape)
    for (const Vec2& b : shape->outline(256))
      s.outline.push_back(pose.to_lab(b));
  return s;
}

void shift_to_lab_frame(FieldSnapshot& s, double h, double hdot, double hddot) {
  const std::size_t nx = s.x.size();
  for (std::size_t j = 0; j < s.y.size(); ++j) {
    // The grid's pressure carries +hddot y of the frame's acceleration (validation.md).
    for (std::size_t i = 0; i < nx && !s.p.empty(); ++i)
      s.p[i + j * nx] -= static_cast<float>(hddot * s.y[j]);
    for (std::size_t i = 0; i < nx; ++i)
      s.v[i + j * nx] += static_cast<float>(hdot);
  }
  for (double& y : s.y)
    y += h;
  for (Vec2& b : s.outline)
    b.y += h;
  s.frame_shift_y += h;
  s.lab_frame = true;
}

std::vector<float> q_criterion(const FieldSnapshot& s) {
  const std::size_t nx = s.x.size(), ny = s.y.size();
  std::vector<float> q(nx * ny, 0.0f);
  if (nx < 2 || ny < 2 || s.u.size() != nx * ny || s.v.size() != nx * ny)
    return q;
  // d/dx of f at point (i, j): central on the non-uniform spacing, one-sided at the ends.
  auto diff = [](const std::vector<double>& c, std::size_t n, std::size_t m, auto value) {
    const std::size_t a = m == 0 ? 0 : m - 1, b = m + 1 == n ? m : m + 1;
    return (value(b) - value(a)) / (c[b] - c[a]);
  };
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = i + j * nx;
      if (!s.mask.empty() && s.mask[k] != 0.0f)
        continue;
      auto at_x = [&](const std::vector<float>& f) {
        return diff(s.x, nx, i, [&](std::size_t m) { return double(f[m + j * nx]); });
      };
      auto at_y = [&](const std::vector<float>& f) {
        return diff(s.y, ny, j, [&](std::size_t m) { return double(f[i + m * nx]); });
      };
      const double ux = at_x(s.u), uy = at_y(s.u), vx = at_x(s.v), vy = at_y(s.v);
      q[k] = static_cast<float>(-0.5 * (ux * ux + vy * vy) - uy * vx);
    }
  return q;
}

namespace {
struct Appended {
  std::string data;
  std::size_t add(const void* p, std::size_t bytes) {
    const std::size_t offset = data.size();
    const std::uint64_t n = bytes;
    data.append(reinterpret_cast<const char*>(&n), sizeof n);
    data.append(static_cast<const char*>(p), bytes);
    return offset;
  }
};

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.12g", x);
  return b;
}
} // namespace

void write_snapshot(const fs::path& dir, int index, const FieldSnapshot& s) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d", index);
  fs::create_directories(dir / "fields");
  fs::create_directories(dir / "body");
  const std::size_t points = s.x.size() * s.y.size();
  for (const std::vector<float>* f : {&s.vorticity, &s.u, &s.v, &s.mask})
    if (f->size() != points)
      throw std::logic_error("write_snapshot: an array does not match the grid");
  const int nx = static_cast<int>(s.x.size()) - 1, ny = static_cast<int>(s.y.size()) - 1;
  std::vector<float> velocity(3 * points);
  for (std::size_t k = 0; k < points; ++k) {
    velocity[3 * k] = s.u[k];
    velocity[3 * k + 1] = s.v[k];
    velocity[3 * k + 2] = 0.0f;
  }
  const std::vector<float> q = q_criterion(s);
  Appended a;
  std::ostringstream x;
  const std::string ext = "0 " + std::to_string(nx) + " 0 " + std::to_string(ny) + " 0 0";
  auto field = [&](const char* nm, const std::string& value) {
    x << "      <DataArray type=\"Float64\" Name=\"" << nm
      << "\" NumberOfTuples=\"1\" format=\"ascii\">" << value << "</DataArray>\n";
  };
  x << "<?xml version=\"1.0\"?>\n"
    << "<!-- wap flow field. lab_frame = 1: coordinates, velocity and pressure in the lab "
       "(inertial) frame; 0: in the solver's heave-following frame. frame_shift_y: added to "
       "the solver's y. Units: chord C, speed U, time C/U, pressure rho U^2. -->\n"
    << "<VTKFile type=\"RectilinearGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n"
    << "  <RectilinearGrid WholeExtent=\"" << ext << "\">\n    <FieldData>\n";
  field("TimeValue", number(s.t));
  field("lab_frame", s.lab_frame ? "1" : "0");
  field("frame_shift_y", number(s.frame_shift_y));
  x << "    </FieldData>\n"
    << "    <Piece Extent=\"" << ext << "\">\n"
    << "      <PointData Scalars=\"vorticity\" Vectors=\"velocity\">\n";
  auto arr = [&](const char* nm, const std::vector<float>& f, int components) {
    x << "        <DataArray type=\"Float32\" Name=\"" << nm << "\" NumberOfComponents=\""
      << components << "\" format=\"appended\" offset=\"" << a.add(f.data(), f.size() * 4)
      << "\"/>\n";
  };
  arr("velocity", velocity, 3);
  arr("vorticity", s.vorticity, 1);
  if (s.p.size() == points)
    arr("p", s.p, 1);
  arr("Q", q, 1);
  arr("body_mask", s.mask, 1);
  x << "      </PointData>\n      <Coordinates>\n";
  auto coord = [&](const char* nm, const double* p, std::size_t n) {
    x << "        <DataArray type=\"Float64\" Name=\"" << nm << "\" format=\"appended\" offset=\""
      << a.add(p, n * 8) << "\"/>\n";
  };
  const double z = 0.0;
  coord("x", s.x.data(), s.x.size());
  coord("y", s.y.data(), s.y.size());
  coord("z", &z, 1);
  x << "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n"
    << "  <AppendedData encoding=\"raw\">\n_" << a.data << "\n  </AppendedData>\n</VTKFile>\n";
  write_file_atomic(dir / "fields" / (std::string(name) + ".vtr"), x.str());

  std::ostringstream b;
  const std::size_t n = s.outline.size();
  b << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
       "byte_order=\"LittleEndian\">\n  <PolyData>\n    <FieldData>\n";
  for (auto [nm, val] : {std::pair<const char*, double>{"TimeValue", s.t},
                         {"h", s.h},
                         {"theta", s.theta},
                         {"CT", s.CT},
                         {"CD", s.CD},
                         {"CL", s.CL},
                         {"CM", s.CM},
                         {"lab_frame", s.lab_frame ? 1.0 : 0.0},
                         {"frame_shift_y", s.frame_shift_y}})
    b << "      <DataArray type=\"Float64\" Name=\"" << nm
      << "\" NumberOfTuples=\"1\" format=\"ascii\">" << number(val) << "</DataArray>\n";
  b << "    </FieldData>\n    <Piece NumberOfPoints=\"" << n << "\" NumberOfPolys=\"" << (n ? 1 : 0)
    << "\">\n      <Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (const Vec2& p : s.outline)
    b << number(p.x) << " " << number(p.y) << " 0\n";
  b << "      </DataArray></Points>\n      <Polys>\n        <DataArray type=\"Int64\" "
       "Name=\"connectivity\" format=\"ascii\">";
  for (std::size_t k = 0; k < n; ++k)
    b << k << (k + 1 < n ? " " : "");
  b << "</DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" << n
    << "</DataArray>\n      </Polys>\n";
  if (n > 0 && s.wall_pressure.size() == n && s.wall_vorticity.size() == n &&
      s.wall_arc.size() == n) {
    b << "      <PointData Scalars=\"p\">\n";
    for (auto [nm, values] :
         {std::pair<const char*, const std::vector<float>*>{"p", &s.wall_pressure},
          {"vorticity", &s.wall_vorticity},
          {"arc", &s.wall_arc}}) {
      b << "        <DataArray type=\"Float32\" Name=\"" << nm << "\" format=\"ascii\">";
      for (std::size_t k = 0; k < n; ++k)
        b << number((*values)[k]) << (k + 1 < n ? " " : "");
      b << "</DataArray>\n";
    }
    b << "      </PointData>\n";
  }
  b << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_file_atomic(dir / "body" / (std::string(name) + ".vtp"), b.str());
}

void write_pvd(const fs::path& file, const std::vector<std::pair<double, std::string>>& entries) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n";
  for (const auto& [t, f] : entries)
    s << "    <DataSet timestep=\"" << number(t) << "\" part=\"0\" file=\"" << f << "\"/>\n";
  s << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(file, s.str());
}

FieldSeries::FieldSeries(fs::path dir, std::size_t keep) : dir_(std::move(dir)) {
  if (keep == 0)
    return;
  fields_ = read_pvd(dir_ / "fields.pvd");
  bodies_ = read_pvd(dir_ / "body.pvd");
  fields_.resize(std::min(fields_.size(), keep));
  bodies_.resize(std::min(bodies_.size(), keep));
}

void FieldSeries::add(int index, const FieldSnapshot& s) {
  write_snapshot(dir_, index, s);
  char name[32];
  std::snprintf(name, sizeof name, "%06d", index);
  fields_.emplace_back(s.t, std::string("fields/") + name + ".vtr");
  bodies_.emplace_back(s.t, std::string("body/") + name + ".vtp");
  write_pvd(dir_ / "fields.pvd", fields_);
  write_pvd(dir_ / "body.pvd", bodies_);
}

} // namespace wap
