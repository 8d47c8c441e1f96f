#include "forces.h"

#include <algorithm>
#include <cmath>

namespace wap {

Forces surface_forces(const FlowSolver& flow, const Shape& shape, const Pose& pose,
                      Vec2 moment_point, int panels) {
  const Grid& g = flow.grid();
  const double h = std::max(g.x.min_width(), g.y.min_width());
  if (panels <= 0) {
    // About two panels per grid spacing along the perimeter.
    const auto coarse = shape.outline(400);
    double perimeter = 0;
    for (std::size_t k = 0; k < coarse.size(); ++k) {
      const Vec2 d = coarse[(k + 1) % coarse.size()] - coarse[k];
      perimeter += std::hypot(d.x, d.y);
    }
    panels = std::clamp(static_cast<int>(2.0 * perimeter / h), 64, 20000);
  }
  const std::vector<Vec2> outline = shape.outline(panels);
  const double nu = flow.params().nu;
  const double d1 = 1.5 * h, d2 = 2.5 * h;
  Forces f;
  const std::size_t n = outline.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = pose.to_lab(outline[k]), b = pose.to_lab(outline[(k + 1) % n]);
    const Vec2 e = b - a;
    const double ds = std::hypot(e.x, e.y);
    if (ds <= 0.0)
      continue;
    const Vec2 mid = 0.5 * (a + b);
    Vec2 nrm{e.y / ds, -e.x / ds}; // outward for a counter-clockwise outline
    const Vec2 tan{-nrm.y, nrm.x};
    const Vec2 x1 = mid + d1 * nrm, x2 = mid + d2 * nrm;
    const double dpdn = -dot(pose.acceleration_at(mid), nrm);
    const double pw = flow.pressure_at(x1) - d1 * dpdn;
    const double u1 = dot(flow.velocity_at(x1) - pose.velocity_at(x1), tan);
    const double u2 = dot(flow.velocity_at(x2) - pose.velocity_at(x2), tan);
    const double dudn = (u1 * d2 * d2 - u2 * d1 * d1) / (d1 * d2 * (d2 - d1));
    const Vec2 fp = (-pw * ds) * nrm;
    const Vec2 fv = (nu * dudn * ds) * tan;
    f.pressure_force = f.pressure_force + fp;
    f.viscous_force = f.viscous_force + fv;
    f.moment += cross(mid - moment_point, fp + fv);
  }
  f.force = f.pressure_force + f.viscous_force;
  return f;
}

} // namespace wap
