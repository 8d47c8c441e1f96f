#include "flow.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>

using namespace wap;

namespace {
// Taylor-Green vortex on the periodic box [0, 2 pi]^2: an exact solution of Navier-Stokes.
Vec2 taylor_green(double x, double y, double t, double nu) {
  const double d = std::exp(-2.0 * nu * t);
  return {-std::cos(x) * std::sin(y) * d, std::sin(x) * std::cos(y) * d};
}

std::unique_ptr<FlowSolver> make_tgv(int n, double dt, double nu,
                                     Convection c = Convection::central) {
  Grid g;
  g.x = uniform_axis(0.0, 2 * M_PI, n);
  g.y = uniform_axis(0.0, 2 * M_PI, n);
  g.periodic_x = g.periodic_y = true;
  FlowParams p;
  p.nu = nu;
  p.dt = dt;
  p.convection = c;
  p.freestream = [](double) { return Vec2{0.0, 0.0}; };
  auto s = std::make_unique<FlowSolver>(g, p, nullptr);
  s->set_velocity([&](double x, double y) { return taylor_green(x, y, 0.0, nu); });
  return s;
}

double run_error(FlowSolver& s, double T, double nu, const FlowSolver* ref = nullptr) {
  const long steps = std::lround(T / s.params().dt);
  for (long k = 0; k < steps; ++k)
    s.step(Pose{});
  double e = 0.0;
  const Grid& g = s.grid();
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const double exact =
          ref ? ref->u()(i, j) : taylor_green(g.x.xf[i], g.y.xc[j], s.time(), nu).x;
      e = std::max(e, std::abs(s.u()(i, j) - exact));
    }
  return e;
}
} // namespace

TEST(TaylorGreen, SecondOrderInSpace) {
  const double nu = 0.05, T = 1.0;
  double e[3];
  int k = 0;
  for (int n : {16, 32, 64}) {
    const double dt = T / std::ceil(T / (0.25 * (2 * M_PI / n)));
    auto s = make_tgv(n, dt, nu);
    e[k++] = run_error(*s, T, nu);
  }
  const double order1 = std::log2(e[0] / e[1]), order2 = std::log2(e[1] / e[2]);
  RecordProperty("order_16_32", std::to_string(order1));
  RecordProperty("order_32_64", std::to_string(order2));
  EXPECT_GE(order1, 1.8) << e[0] << " " << e[1];
  EXPECT_GE(order2, 1.8) << e[1] << " " << e[2];
  EXPECT_LT(e[2], 5e-3);
}

TEST(TaylorGreen, SecondOrderInTime) {
  // Same grid for every dt, compared with a run at dt/8: the spatial error cancels.
  const double nu = 0.05, T = 1.0;
  const int n = 32;
  auto ref = make_tgv(n, 0.0125 / 8, nu);
  run_error(*ref, T, nu);
  double e[3];
  int k = 0;
  for (double dt : {0.05, 0.025, 0.0125}) {
    auto s = make_tgv(n, dt, nu);
    e[k++] = run_error(*s, T, nu, ref.get());
  }
  EXPECT_GE(std::log2(e[0] / e[1]), 1.8) << e[0] << " " << e[1];
  EXPECT_GE(std::log2(e[1] / e[2]), 1.8) << e[1] << " " << e[2];
}

TEST(TaylorGreen, ProjectionLeavesNoDivergence) {
  auto s = make_tgv(32, 0.05, 0.01, Convection::quick);
  StepStats st;
  for (int k = 0; k < 10; ++k)
    st = s->step(Pose{});
  EXPECT_LT(st.max_divergence, 1e-9);
}
