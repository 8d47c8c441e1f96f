#include "foil_flow.h"

#include <cmath>
#include <stdexcept>

namespace wap {

namespace {

class CartesianFlow final : public FoilFlow {
public:
  CartesianFlow(Grid grid, FlowParams params, const Shape* shape, bool redoable)
      : flow_(std::move(grid), std::move(params), shape), redoable_(redoable) {
    if (shape)
      forces_of_.emplace(*shape, flow_.grid(), flow_.params().nu);
  }
  StepStats step(const Pose& pose) override {
    if (redoable_)
      flow_.save(before_);
    return flow_.step(pose);
  }
  void redo(const Pose& pose) override {
    if (!redoable_)
      throw std::logic_error("CartesianFlow::redo without a snapshot");
    flow_.load(before_);
    flow_.step(pose);
  }
  Forces forces(const Pose& pose) const override {
    return forces_of_ ? (*forces_of_)(flow_, pose, pose.position) : Forces{};
  }
  double time() const override { return flow_.time(); }
  long long steps() const override { return flow_.steps(); }
  long long cells() const override { return flow_.grid().cells(); }
  FieldSnapshot snapshot(const Shape* shape, const Pose& pose, const CropBox& crop) const override {
    return take_snapshot(flow_, shape, pose, crop);
  }
  void save(std::vector<double>& out) const override { flow_.save(out); }
  void load(const std::vector<double>& in) override { flow_.load(in); }
  long long pressure_iterations() const override { return flow_.poisson().total_iterations(); }
  FlowSolver* cartesian() override { return &flow_; }

private:
  FlowSolver flow_;
  std::optional<SurfaceForces> forces_of_;
  bool redoable_;
  std::vector<double> before_;
};

class BodyFittedFlow final : public FoilFlow {
public:
  BodyFittedFlow(const OGridSpec& spec, OGridFlowParams params, const Pose& initial,
                 double sample_dx)
      : flow_(spec, std::move(params), initial), sample_dx_(sample_dx) {}
  StepStats step(const Pose& pose) override { return flow_.step(pose); }
  void redo(const Pose& pose) override { flow_.set_pose(pose); }
  Forces forces(const Pose&) const override { return flow_.forces(); }
  double time() const override { return flow_.time(); }
  long long steps() const override { return flow_.steps(); }
  long long cells() const override { return flow_.grid().nodes(); }
  // (the shape is not needed: the O-grid's wall nodes are the outline)
  FieldSnapshot snapshot(const Shape*, const Pose& pose, const CropBox& crop) const override {
    return ogrid_snapshot(flow_, pose, crop, sample_dx_);
  }
  void save(std::vector<double>& out) const override { flow_.save(out); }
  void load(const std::vector<double>& in) override { flow_.load(in); }
  long long pressure_iterations() const override { return 0; }
  OGridFlow* body_fitted() override { return &flow_; }

private:
  OGridFlow flow_;
  double sample_dx_;
};

} // namespace

std::unique_ptr<FoilFlow> make_cartesian_flow(Grid grid, FlowParams params, const Shape* shape,
                                              bool redoable) {
  return std::make_unique<CartesianFlow>(std::move(grid), std::move(params), shape, redoable);
}

std::unique_ptr<FoilFlow> make_ogrid_flow(const OGridSpec& spec, OGridFlowParams params,
                                          const Pose& initial, double sample_dx) {
  return std::make_unique<BodyFittedFlow>(spec, std::move(params), initial, sample_dx);
}

bool ogrid_lab_sample(const OGridFlow& flow, const Placement& place, Vec2 lab, Vec2& u, double& w) {
  const Vec2 X = place.to_body(lab);
  Vec2 rel;
  if (!flow.sample(X, rel, w))
    return false;
  // Relative velocity back to the lab: u = R (w + Omega z x X) + V_pivot.
  const Pose& q = flow.pose();
  const Vec2 body{rel.x - q.omega * X.y, rel.y + q.omega * X.x};
  u = place.rotate(body) + q.velocity;
  return true;
}

FieldSnapshot ogrid_snapshot(const OGridFlow& flow, const Pose& pose, const CropBox& crop,
                             double dx) {
  FieldSnapshot s;
  s.t = flow.time();
  // The crop box, clipped to the far field, on a uniform grid.
  const double R = flow.grid().spec().far_field;
  const double x0 = std::max(crop.x0, pose.position.x - R),
               x1 = std::min(crop.x1, pose.position.x + R);
  const double y0 = std::max(crop.y0, pose.position.y - R),
               y1 = std::min(crop.y1, pose.position.y + R);
  const int nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / dx)));
  const int ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / dx)));
  for (int i = 0; i <= nx; ++i)
    s.x.push_back(x0 + (x1 - x0) * i / nx);
  for (int j = 0; j <= ny; ++j)
    s.y.push_back(y0 + (y1 - y0) * j / ny);
  const Placement place(pose);
  auto lab_sample = [&](double x, double y, Vec2& u, double& w) {
    if (ogrid_lab_sample(flow, place, {x, y}, u, w))
      return true;
    u = {0.0, 0.0};
    w = 0.0;
    return false;
  };
  // No pressure field: the vorticity-streamfunction solver has the pressure on the wall only.
  const std::size_t points = s.x.size() * s.y.size();
  s.vorticity.reserve(points);
  s.u.reserve(points);
  s.v.reserve(points);
  s.mask.reserve(points);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      Vec2 u;
      double w;
      const bool fluid = lab_sample(s.x[i], s.y[j], u, w);
      s.vorticity.push_back(static_cast<float>(w));
      s.u.push_back(static_cast<float>(u.x));
      s.v.push_back(static_cast<float>(u.y));
      s.mask.push_back(fluid ? 0.0f : 1.0f);
    }
  // The outline is the wall's nodes, with the wall's pressure and vorticity at each (the
  // surface distributions a reader compares with a reference or plots as C_p).
  for (const OGridFlow::WallPoint& wp : flow.wall_profile()) {
    s.outline.push_back(pose.to_lab(wp.position));
    s.wall_pressure.push_back(static_cast<float>(wp.pressure));
    s.wall_vorticity.push_back(static_cast<float>(wp.vorticity));
    s.wall_arc.push_back(static_cast<float>(wp.arc));
  }
  return s;
}

} // namespace wap
