// Validation program: flow past a circular cylinder (D = 1) at Re = 40 or 100.
// Usage: wap_cylinder RE DX T_END [DOMAIN_SCALE [POISSON_TOL]] -> prints CD, CL, St, L/D.
// POISSON_TOL 0 uses the direct (CHOLMOD) pressure solve, otherwise multigrid to that
// tolerance (default: the solver's default).
#include "flow.h"
#include "forces.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace wap;

int main(int argc, char** argv) {
  const double Re = argc > 1 ? std::atof(argv[1]) : 40.0;
  const double dx = argc > 2 ? std::atof(argv[2]) : 0.04;
  const double T = argc > 3 ? std::atof(argv[3]) : 60.0;
  const double scale = argc > 4 ? std::atof(argv[4]) : 1.0;
  Grid g;
  g.x = stretched_axis(-10 * scale, 20 * scale, -1.0, 3.5, dx, 1.05);
  g.y = stretched_axis(-10 * scale, 10 * scale, -1.0, 1.0, dx, 1.05);
  FlowParams p;
  p.nu = 1.0 / Re;
  p.dt = stable_dt(g, p.nu, 1.5, 0.3);
  p.max_cfl = 1.0;
  if (argc > 5) {
    const double tol = std::atof(argv[5]);
    p.poisson.method = tol > 0 ? PoissonMethod::multigrid : PoissonMethod::direct;
    if (tol > 0)
      p.poisson.tolerance = tol;
  }
  auto shape = make_ellipse(0.5, 0.5, {0, 0});
  FlowSolver s(g, p, shape.get());
  std::printf("grid %d x %d = %lld cells, dt = %g, factor %.2f s\n", g.nx(), g.ny(), g.cells(),
              p.dt, s.poisson_factor_seconds());
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> t, cd, cl;
  while (s.time() < T) {
    s.step(Pose{});
    const Forces f = surface_forces(s, *shape, Pose{}, {0, 0});
    t.push_back(s.time());
    cd.push_back(2 * f.force.x);
    cl.push_back(2 * f.force.y);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Statistics over the last third.
  const std::size_t a = t.size() * 2 / 3;
  double mcd = 0, clmax = -1e9, clmin = 1e9;
  for (std::size_t k = a; k < t.size(); ++k) {
    mcd += cd[k];
    clmax = std::max(clmax, cl[k]);
    clmin = std::min(clmin, cl[k]);
  }
  mcd /= static_cast<double>(t.size() - a);
  // Shedding frequency from upward zero crossings of CL - mean.
  const double clm = 0.5 * (clmax + clmin);
  std::vector<double> cross;
  for (std::size_t k = a + 1; k < t.size(); ++k)
    if (cl[k - 1] < clm && cl[k] >= clm)
      cross.push_back(t[k - 1] + (clm - cl[k - 1]) / (cl[k] - cl[k - 1]) * (t[k] - t[k - 1]));
  const double St = cross.size() > 2 ? (cross.size() - 1) / (cross.back() - cross.front()) : 0.0;
  // Recirculation length: where u on the wake axis turns positive behind the cylinder.
  double L = 0;
  for (double x = 0.5; x < 10; x += 0.2 * dx) {
    if (s.velocity_at({x, 0}).x > 0) {
      L = x - 0.5;
      break;
    }
  }
  std::printf("Re %g dx %g: CD %.4f  CL amp %.4f  St %.4f  L/D %.3f  (steps %lld, wall %.1f s, "
              "%.0f ns/cell-step)\n",
              Re, dx, mcd, 0.5 * (clmax - clmin), St, L, s.steps(), wall,
              1e9 * wall / (double(s.steps()) * g.cells()));
  return 0;
}
