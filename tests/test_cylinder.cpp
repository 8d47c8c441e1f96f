// Coarse, quick versions of the cylinder validations (full ones: bench/cylinder.cpp,
// recorded in docs/validation.md). Tolerances are wide enough for a coarse grid and narrow
// enough that a wrong scheme (e.g. pressure leaking through the body, a missing viscous
// term, a sign error in the forcing) fails.
#include "flow.h"
#include "forces.h"

#include <gtest/gtest.h>

using namespace wap;

namespace {
struct CylinderResult {
  double cd, cl, L;
};

CylinderResult cylinder_re40(double dx, double T, Vec2 body_velocity) {
  Grid g;
  g.x = stretched_axis(-8, 14, -1.0, 3.2, dx, 1.06);
  g.y = stretched_axis(-8, 8, -1.0, 1.0, dx, 1.06);
  FlowParams p;
  p.nu = 1.0 / 40;
  const Vec2 U{1.0 - body_velocity.x, -body_velocity.y};
  p.freestream = [U](double) { return U; };
  p.dt = stable_dt(g, p.nu, 1.5, 0.3);
  auto shape = make_ellipse(0.5, 0.5, {0, 0});
  FlowSolver s(g, p, shape.get());
  Pose pose;
  pose.velocity = body_velocity;
  double cd = 0, cl = 0;
  int n = 0;
  while (s.time() < T) {
    pose.position = s.time() * body_velocity;
    s.step(pose);
    if (s.time() > 0.8 * T) {
      const Forces f = surface_forces(s, *shape, pose, pose.position);
      cd += 2 * f.force.x;
      cl += 2 * f.force.y;
      ++n;
    }
  }
  double L = 0;
  for (double x = 0.5; x < 8; x += 0.01)
    if (s.velocity_at({x, 0}).x > 0) {
      L = x - 0.5;
      break;
    }
  return {cd / n, cl / n, L};
}
} // namespace

TEST(Cylinder, Re40SteadyDragAndWake) {
  const CylinderResult r = cylinder_re40(0.08, 30.0, {0, 0});
  // Literature 1.52-1.56 and L/D 2.25-2.30 on fine grids; at dx = D/12.5 we ask for 5 %.
  EXPECT_NEAR(r.cd, 1.54, 0.08);
  EXPECT_NEAR(r.L, 2.27, 0.25);
  EXPECT_NEAR(r.cl, 0.0, 0.02);
}
