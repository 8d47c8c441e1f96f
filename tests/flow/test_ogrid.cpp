// The body-fitted O-grid solver: the streamfunction solve, potential-flow added mass, symmetry,
// bit-exact restarts, and a coarse version of the prescribed heaving and pitching foil against
// the OpenFOAM reference (cases/validation/reference).
#include "case_config.h"
#include "foil_flow.h"
#include "history_compare.h"
#include "ogrid_flow.h"
#include "pvd.h"
#include "run.h"
#include "vortex.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <set>
#include <unistd.h>

using namespace wap;

namespace {
constexpr double pi = std::numbers::pi;

OGridSpec coarse_spec() {
  OGridSpec s;
  s.around = 96;
  s.wall_spacing = 5e-3;
  s.growth = 1.08;
  s.far_field = 10.0;
  return s;
}

// The prescribed case of cases/validation/heave_pitch_foil.toml.
Pose heave_pitch(double t) {
  const double w = 2 * pi * 0.2, A = 0.5, th = 0.35, ph = -pi / 2;
  Pose q;
  q.position = {0, A * std::sin(w * t)};
  q.velocity = {0, A * w * std::cos(w * t)};
  q.acceleration = {0, -A * w * w * std::sin(w * t)};
  q.angle = th * std::sin(w * t + ph);
  q.omega = th * w * std::cos(w * t + ph);
  q.alpha = -th * w * w * std::sin(w * t + ph);
  return q;
}

// The measured agreement, in the test log (docs/validation.md quotes these).
void print_comparison(const QuantityComparison& q) {
  std::printf("%s: mean %.4f (ref %.4f), rms %.4f (ref %.4f), amplitude %.4f (ref %.4f), "
              "corr %.3f, rel.rms %.3f\n",
              q.name.c_str(), q.mean, q.mean_ref, q.rms, q.rms_ref, q.amplitude, q.amplitude_ref,
              q.correlation, q.rel_rms_diff);
}

std::string validation_dir() {
  return std::string(WAP_SOURCE_DIR) + "/cases/validation/";
}

// A shipped validation case (cases/validation/NAME.toml) run through run.cpp's O-grid path on
// the coarse grid `grid`, into a temporary directory that the caller removes (the replay's test
// reads its field files afterwards).
struct CoarseCaseRun {
  CaseConfig config;
  std::filesystem::path dir;
  History history;
  int status = -1; // run_prescribed's; stays -1 when the case is not an O-grid flow
};
CoarseCaseRun run_coarsened_case(const std::string& name, const OGridSpec& grid,
                                 void (*adjust)(CaseConfig&)) {
  CoarseCaseRun r;
  r.config = load_case(validation_dir() + name + ".toml");
  if (!r.config.flow || r.config.flow->solver != "ogrid")
    return r;
  r.config.flow->ogrid.around = grid.around;
  r.config.flow->ogrid.wall_spacing = grid.wall_spacing;
  r.config.flow->ogrid.growth = grid.growth;
  r.config.flow->ogrid.far_field = grid.far_field;
  adjust(r.config);
  r.dir =
      std::filesystem::temp_directory_path() / ("wap_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(r.dir);
  r.status = run_prescribed(r.config, r.dir, {});
  if (r.status == 0)
    r.history = read_history((r.dir / "timeseries.csv").string());
  return r;
}
// Calls f(k, X, area) for every interior node within `radius` of `c` (lab frame, body at rest).
template <class F> void for_nodes_near(const OGrid& g, Vec2 c, double radius, F&& f) {
  for (int j = 1; j < g.m(); ++j)
    for (int i = 0; i < g.n(); ++i) {
      const int k = i + g.n() * j;
      const Vec2 X = g.position(k);
      if (std::hypot(X.x - c.x, X.y - c.y) <= radius)
        f(k, X, g.h2(k) * g.dxi_dj(j) * g.d_eta());
    }
}
} // namespace

TEST(OGrid, GeometryPutsTheWallOnTheEllipse) {
  const OGridSpec s = coarse_spec();
  const OGrid g(s);
  for (int i = 0; i < g.n(); ++i) {
    const Vec2 p = g.position(i) - s.centre;
    EXPECT_NEAR(p.x * p.x / (s.a * s.a) + p.y * p.y / (s.b * s.b), 1.0, 1e-12);
    // outward normal is the ellipse's gradient direction
    const Vec2 n = g.e_xi(i);
    const Vec2 grad{p.x / (s.a * s.a), p.y / (s.b * s.b)};
    EXPECT_NEAR(cross(n, grad), 0.0, 1e-9 * std::hypot(grad.x, grad.y));
    EXPECT_GT(dot(n, grad), 0.0);
  }
  // first cells: b * wall_spacing at the nose, a * wall_spacing at mid-chord
  EXPECT_NEAR(std::sqrt(g.h2(0)) * (g.xi(1) - g.xi(0)), s.b * s.wall_spacing, 1e-12);
  EXPECT_NEAR(std::sqrt(g.h2(g.n() / 4)) * (g.xi(1) - g.xi(0)), s.a * s.wall_spacing, 1e-12);
  const Vec2 far = g.position(g.n() * g.m()) - s.centre;
  EXPECT_NEAR(far.x, s.far_field, 1e-9);
}

// Beyond outer_from the spacing across grows again by outer_growth: fewer lines, the same
// lines inside outer_from, the far field still reached, and spacings that never shrink.
TEST(OGrid, OuterGrowthCoarsensOnlyBeyondOuterFrom) {
  OGridSpec square = coarse_spec(), stretched = coarse_spec();
  stretched.outer_growth = 1.06;
  const OGrid a(square), b(stretched);
  EXPECT_LT(b.m(), a.m() - 10);
  const double xi_outer = std::acosh(stretched.outer_from / a.focal());
  for (int j = 0; j <= b.m() && b.xi(j) <= xi_outer; ++j)
    EXPECT_DOUBLE_EQ(b.xi(j), a.xi(j));
  for (int j = 2; j < b.m(); ++j)
    EXPECT_GE(b.xi(j) - b.xi(j - 1), (b.xi(j - 1) - b.xi(j - 2)) * (1 - 1e-12));
  EXPECT_NEAR((b.position(b.n() * b.m()) - stretched.centre).x, stretched.far_field, 1e-9);
  stretched.outer_growth = 0.9;
  EXPECT_THROW(OGrid{stretched}, std::invalid_argument);
}

TEST(OGrid, StreamfunctionSolveInvertsItsOperator) {
  const OGrid g(coarse_spec());
  OGridPoisson poisson(g);
  const int n = g.n(), m = g.m();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> psi(g.nodes()), work(g.nodes());
  for (double& v : psi)
    v = u(rng);
  // work = the discrete operator applied to psi on the interior, psi's boundary rows kept
  const double ide2 = 1.0 / (g.d_eta() * g.d_eta());
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = i + n * j;
      if (j == 0 || j == m) {
        work[k] = psi[k];
        continue;
      }
      const int ip = (i + 1) % n, im = (i + n - 1) % n;
      work[k] = g.lower(j) * psi[k - n] + g.diag(j) * psi[k] + g.upper(j) * psi[k + n] +
                (psi[ip + n * j] - 2 * psi[k] + psi[im + n * j]) * ide2;
    }
  poisson.solve(work);
  double err = 0;
  for (int k = 0; k < g.nodes(); ++k)
    err = std::max(err, std::abs(work[k] - psi[k]));
  EXPECT_LT(err, 1e-9);
}

// A right-hand side near the wall only: the tail profile gives the full solve's spectrum.
TEST(OGrid, LocalSolutionMatchesTheFullSolve) {
  const OGrid g(coarse_spec());
  OGridPoisson poisson(g);
  const int n = g.n(), m = g.m();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int rows : {2, 5, m}) {
    std::vector<double> in(g.nodes(), 0.0);
    for (int k = 0; k < n * rows; ++k)
      in[k] = u(rng);
    OGridPoisson::Spectrum full, total;
    poisson.solve_spectrum(in.data(), rows, full);
    total.assign(full.size(), std::complex<double>(0.5, -0.25)); // added to, not overwritten
    poisson.add_local_solution(in.data(), poisson.local_tail(rows), total);
    double err = 0, scale = 0;
    for (std::size_t q = 0; q < full.size(); ++q) {
      err = std::max(err, std::abs(total[q] - std::complex<double>(0.5, -0.25) - full[q]));
      scale = std::max(scale, std::abs(full[q]));
    }
    EXPECT_LT(err, 1e-12 * scale) << rows << " rows";
  }
}

// An ellipse accelerated from rest across its chord feels -m_a a with m_a = pi a^2 (potential
// flow) once the wall's vortex sheet has formed; rotated about the pivot, the moment is
// -(pi/8 (a^2 - b^2)^2 + pi a^2 d^2) alpha and the force -pi a^2 d alpha.
TEST(OGridFlow, AcceleratedEllipseFeelsThePotentialFlowAddedMass) {
  const OGridSpec s = coarse_spec();
  const double a = s.a, b = s.b, d = s.centre.x;
  for (int mode = 0; mode < 2; ++mode) {
    OGridFlowParams p;
    p.nu = 1e-4;
    p.freestream = [](double) { return Vec2{0, 0}; };
    p.dt = 2e-4;
    p.max_cfl = 5;
    auto pose = [mode](double t) {
      Pose q;
      if (mode == 0) {
        q.position = {0, 0.5 * t * t};
        q.velocity = {0, t};
        q.acceleration = {0, 1};
      } else {
        q.angle = 0.5 * t * t;
        q.omega = t;
        q.alpha = 1;
      }
      return q;
    };
    OGridFlow f(s, p, pose(0));
    while (f.time() < 0.04 - 1e-12)
      f.step(pose(f.time() + p.dt));
    const Forces F = f.forces();
    if (mode == 0) {
      EXPECT_NEAR(F.force.y, -pi * a * a, 0.02 * pi * a * a);
      EXPECT_NEAR(F.force.x, 0.0, 1e-10);
    } else {
      const double I_added = pi / 8 * std::pow(a * a - b * b, 2) + pi * a * a * d * d;
      EXPECT_NEAR(F.moment, -I_added, 0.03 * I_added);
      EXPECT_NEAR(F.force.y, -pi * a * a * d, 0.03 * pi * a * a * d);
    }
  }
}

// Both advection schemes (third- and second-order upwinding).
TEST(OGridFlow, SymmetricFoilHasNoLiftAndADrag) {
  double drag[3] = {0, 0, 0}; // upwind2, upwind3, koren3
  for (int order : {3, 2, kOGridKoren}) {
    OGridFlowParams p;
    p.nu = 1e-3;
    p.advection_across = p.advection_along = order;
    p.dt = ogrid_stable_dt(OGrid(coarse_spec()), p.nu, 2.0, 0.2);
    OGridFlow f(coarse_spec(), p, Pose{});
    while (f.time() < 0.5)
      f.step(Pose{});
    const Forces F = f.forces();
    EXPECT_NEAR(F.force.y, 0.0, 1e-9);
    EXPECT_NEAR(F.moment, 0.0, 1e-9);
    // Re = 1000 at t = 0.5: a positive drag, friction a part of it
    EXPECT_GT(F.force.x, 0.0);
    EXPECT_GT(F.viscous_force.x, 0.0);
    EXPECT_LT(F.force.x, 0.2);
    drag[order == kOGridKoren ? 2 : order - 2] = F.force.x;
  }
  // An attached, steady-ish boundary layer: the scheme hardly matters.
  std::printf("drag at t = 0.5: upwind3 %.6f, upwind2 %.6f, koren3 %.6f\n", drag[1], drag[0],
              drag[2]);
  EXPECT_NEAR(drag[0], drag[1], 0.05 * drag[1]);
  EXPECT_NEAR(drag[2], drag[1], 0.05 * drag[1]);
  OGridFlowParams bad;
  bad.advection_along = 1;
  EXPECT_THROW(OGridFlow(coarse_spec(), bad, Pose{}), std::invalid_argument);
  bad.advection_along = 3;
  bad.advection_across = 5;
  EXPECT_THROW(OGridFlow(coarse_spec(), bad, Pose{}), std::invalid_argument);
  bad.advection_across = kOGridKoren; // limits face values: the flux form only
  bad.advection_form = OGridAdvectionForm::advective;
  EXPECT_THROW(OGridFlow(coarse_spec(), bad, Pose{}), std::invalid_argument);
}

// The stated stability limits against the amplification factor of AB2 on the two stencils'
// symbols (the stencils as ogrid_flow.cpp writes them), over every wavenumber pair and split
// of the CFL number between the two directions: stable just below, unstable just above.
TEST(OGridFlow, AdamsBashforthLimitsOfTheUpwindSchemes) {
  using C = std::complex<double>;
  auto symbol = [](int order, double k) {
    const C e1 = std::exp(C(0, -k)), e2 = std::exp(C(0, -2 * k)), f1 = std::exp(C(0, k));
    if (order == 1)
      return 1.0 - e1;
    return order == 3 ? (e2 - 6.0 * e1 + 3.0 + 2.0 * f1) / 6.0 : 0.5 * (3.0 - 4.0 * e1 + e2);
  };
  auto worst_growth = [&](int across, int along, double cfl) {
    double g = 0.0;
    for (int a = 0; a <= 48; ++a)
      for (int b = 0; b <= 48; ++b)
        for (int s = 0; s <= 10; ++s) {
          const double k1 = std::numbers::pi * a / 48, k2 = std::numbers::pi * b / 48;
          const double f = s / 10.0;
          const C z = -cfl * (f * symbol(across, k1) + (1 - f) * symbol(along, k2));
          // g^2 - (1 + 3/2 z) g + z/2 = 0
          const C B = -(1.0 + 1.5 * z), D = std::sqrt(B * B - 2.0 * z);
          g = std::max({g, std::abs((-B + D) / 2.0), std::abs((-B - D) / 2.0)});
        }
    return g;
  };
  for (int order : {2, 3}) {
    const double lim = ogrid_ab2_cfl_limit(order);
    EXPECT_LE(worst_growth(order, order, 0.99 * lim), 1.0 + 1e-9) << "order " << order;
    EXPECT_GT(worst_growth(order, order, 1.05 * lim), 1.0 + 1e-4) << "order " << order;
  }
  // koren3 is third-order upwinding where omega is smooth and first-order at extrema: its
  // limit holds for both (first order alone: 0.5).
  {
    const double lim = ogrid_ab2_cfl_limit(kOGridKoren);
    EXPECT_LE(worst_growth(1, 1, 0.99 * lim), 1.0 + 1e-9);
    EXPECT_GT(worst_growth(1, 1, 1.05 * lim), 1.0 + 1e-4);
    EXPECT_LE(worst_growth(3, 3, 0.99 * lim), 1.0 + 1e-9);
  }
  // A different order in each direction: the lower of the two limits.
  for (auto [across, along] : {std::pair{2, 3}, std::pair{3, 2}}) {
    OGridFlowParams p;
    p.advection_across = across;
    p.advection_along = along;
    const double lim = ogrid_ab2_cfl_limit(p);
    EXPECT_EQ(lim, ogrid_ab2_cfl_limit(2));
    EXPECT_LE(worst_growth(across, along, 0.99 * lim), 1.0 + 1e-9) << across << "/" << along;
    EXPECT_GT(worst_growth(across, along, 1.05 * lim), 1.0 + 1e-4) << across << "/" << along;
  }
}

// A step whose CFL number would pass the scheme's limit is cut into substeps that stay inside
// it: second-order upwinding with a step set for CFL 0.4 (the shipped cases' setting). The count
// is set by the rate at the step's start, so a later substep can pass the target (0.7 of the
// limit) by the rate's growth inside the step, a few per cent in this impulsive start.
TEST(OGridFlow, SubstepsStayInsideTheSchemesStabilityLimit) {
  for (auto [across, along] : {std::pair{2, 2}, std::pair{3, 3}, std::pair{2, 3}}) {
    OGridFlowParams p;
    p.nu = 1e-4;
    p.advection_across = across;
    p.advection_along = along;
    p.dt = ogrid_stable_dt(OGrid(coarse_spec()), p.nu, 1.0, 0.4);
    OGridFlow f(coarse_spec(), p, heave_pitch(0));
    double worst = 0.0;
    for (int k = 0; k < 60; ++k)
      worst = std::max(worst, f.step(heave_pitch(f.time() + p.dt)).cfl);
    const double lim = ogrid_ab2_cfl_limit(p);
    EXPECT_LE(worst, 1.05 * 0.7 * lim) << across << "/" << along;
    EXPECT_GT(worst, 0.3 * lim) << across << "/" << along; // substeps were needed
  }
}

TEST(OGridFlow, SavedStateContinuesBitForBit) {
  OGridFlowParams p;
  p.nu = 1e-4;
  p.dt = ogrid_stable_dt(OGrid(coarse_spec()), p.nu, 3.0, 0.2);
  OGridFlow a(coarse_spec(), p, heave_pitch(0));
  for (int k = 0; k < 50; ++k)
    a.step(heave_pitch(a.time() + p.dt));
  std::vector<double> state;
  a.save(state);
  OGridFlow b(coarse_spec(), p, heave_pitch(0));
  b.load(state);
  for (int k = 0; k < 30; ++k) {
    a.step(heave_pitch(a.time() + p.dt));
    b.step(heave_pitch(b.time() + p.dt));
  }
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.vorticity(), b.vorticity());
  EXPECT_EQ(a.forces().moment, b.forces().moment);
  // set_pose again with the same pose changes nothing (coupling sub-iterations)
  const double m = a.forces().moment;
  a.set_pose(a.pose());
  EXPECT_EQ(a.forces().moment, m);
}

// A step takes the fewest substeps that keep its CFL number at the target, any whole number
// of them: on a step long enough to need several, counts that are not powers of two occur,
// and no substep passes the target by more than the rate's change inside the step.
TEST(OGridFlow, SubstepCountIsTheFewestWholeNumber) {
  OGridFlowParams p;
  p.nu = 1e-4;
  p.dt = ogrid_stable_dt(OGrid(coarse_spec()), p.nu, 3.0, 2.0);
  OGridFlow f(coarse_spec(), p, heave_pitch(0));
  std::set<int> counts;
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    const StepStats st = f.step(heave_pitch(f.time() + p.dt));
    counts.insert(st.substeps);
    worst = std::max(worst, st.cfl);
  }
  EXPECT_TRUE(std::any_of(counts.begin(), counts.end(), [](int c) { return (c & (c - 1)) != 0; }))
      << "counts seen: " << counts.size();
  const double target = std::min(p.target_cfl, 0.7 * ogrid_ab2_cfl_limit(p));
  EXPECT_LE(worst, 1.02 * target);
  EXPECT_GT(worst, 0.8 * target);
}

// A state saved before the substep count could be any whole number held the power-of-two
// level; it resumes on the same wall operator as the count it stands for, bit for bit.
TEST(OGridFlow, LegacySubstepLevelInSavedStateResumesTheSame) {
  OGridFlowParams p;
  p.nu = 1e-4;
  p.dt = ogrid_stable_dt(OGrid(coarse_spec()), p.nu, 3.0, 2.0);
  OGridFlow a(coarse_spec(), p, heave_pitch(0));
  int last = 0;
  for (int k = 0; k < 200 && last != 4; ++k)
    last = a.step(heave_pitch(a.time() + p.dt)).substeps;
  ASSERT_EQ(last, 4) << "no step of four substeps to save after";
  std::vector<double> state, legacy;
  a.save(state);
  legacy = state;
  ASSERT_EQ(legacy.back(), -4.0);
  legacy.back() = 2.0; // level 2: four substeps
  OGridFlow b(coarse_spec(), p, heave_pitch(0)), c(coarse_spec(), p, heave_pitch(0));
  b.load(state);
  c.load(legacy);
  b.set_pose(b.pose());
  c.set_pose(c.pose());
  EXPECT_EQ(b.forces().moment, c.forces().moment);
  EXPECT_EQ(b.vorticity(), c.vorticity());
  legacy.back() = 6.0; // beyond the old levels (at most 5)
  EXPECT_THROW(c.load(legacy), std::invalid_argument);
  legacy.back() = -2.5;
  EXPECT_THROW(c.load(legacy), std::invalid_argument);
}

// A coarse version (128 cells round, far field 10 C) of the prescribed case against the
// body-fitted OpenFOAM reference over the second period (t in [5, 10]).
TEST(OGridFlow, CoarseHeavingPitchingFoilFollowsTheReference) {
  OGridFlowParams p;
  p.nu = 1e-4;
  p.dt = ogrid_stable_dt(OGrid(coarse_spec()), p.nu, 3.0, 0.2);
  OGridSpec spec = coarse_spec();
  spec.around = 128;
  spec.wall_spacing = 2e-3;
  spec.growth = 1.05;
  p.dt = ogrid_stable_dt(OGrid(spec), p.nu, 3.0, 0.2);
  OGridFlow f(spec, p, heave_pitch(0));
  History run;
  for (const char* q : {"CT", "CL", "CM"})
    run.columns[q];
  while (f.time() < 10.0) {
    f.step(heave_pitch(f.time() + p.dt));
    if (f.steps() % 10 == 0) {
      const Forces F = f.forces();
      run.t.push_back(f.time());
      run.columns["CT"].push_back(-2 * F.force.x);
      run.columns["CL"].push_back(2 * F.force.y);
      run.columns["CM"].push_back(2 * F.moment);
    }
  }
  const History ref = read_history(std::string(WAP_SOURCE_DIR) +
                                   "/cases/validation/reference/heave_pitch_foil_openfoam_g2.csv");
  const HistoryComparison c = compare_histories(run, ref, 5.0, 10.0);
  ASSERT_EQ(c.quantities.size(), 3u);
  for (const QuantityComparison& q : c.quantities) {
    print_comparison(q);
    SCOPED_TRACE(q.name);
    // flux form: correlation 0.994-0.999, amplitudes within 3 % with koren3 (the default) and
    // upwind3 alike (the advective form, before the eleventh session: 0.93-0.98 and up to 13 %)
    EXPECT_GT(q.correlation, 0.99);
    EXPECT_LT(std::abs(q.amplitude_error()), 0.05);
    EXPECT_LT(q.rel_rms_diff, 0.12);
  }
  // C_T: koren3 +0.8 %, upwind3 -0.7 %; the advective form +8 %
  EXPECT_LT(std::abs(c.quantities[0].mean_error()), 0.03);
}

// Field snapshots of an O-grid flow: the lab-frame velocity far from the body is the free
// stream, the body's cells are masked, and the vorticity is finite.
TEST(OGridFlow, SnapshotSamplesTheLabFrameFlow) {
  OGridFlowParams p;
  p.nu = 1e-3;
  p.dt = ogrid_stable_dt(OGrid(coarse_spec()), p.nu, 2.0, 0.2);
  Pose pose;
  pose.position = {0.0, 0.3};
  pose.angle = 0.2;
  OGridFlow f(coarse_spec(), p, pose);
  for (int k = 0; k < 20; ++k)
    f.step(pose);
  const auto shape = make_ellipse(0.5, 0.04, {0.4, 0.0});
  const FieldSnapshot s = ogrid_snapshot(f, pose, {-1.0, 3.0, -1.5, 1.5}, 0.02);
  ASSERT_EQ(s.x.size(), 201u);
  ASSERT_EQ(s.y.size(), 151u);
  ASSERT_EQ(s.u.size(), 201u * 151u);
  ASSERT_EQ(s.mask.size(), 201u * 151u);
  EXPECT_TRUE(s.p.empty()); // no pressure field on the O-grid
  int masked = 0;
  for (std::size_t c = 0; c < s.mask.size(); ++c) {
    const double xc = s.x[c % 201], yc = s.y[c / 201];
    const bool inside = shape->inside(Placement(pose).to_body({xc, yc}));
    EXPECT_EQ(s.mask[c] == 1.0f, inside) << xc << " " << yc;
    masked += inside;
  }
  EXPECT_GT(masked, 20);
  // a corner of the box, 1.5 C from the foil: close to the free stream
  EXPECT_NEAR(s.u[0], 1.0, 0.1);
  EXPECT_NEAR(s.v[0], 0.0, 0.1);
  for (float w : s.vorticity)
    ASSERT_TRUE(std::isfinite(w));
  // the outline is the wall's nodes (on the ellipse), with the wall's data at each
  const std::size_t n = static_cast<std::size_t>(f.grid().n());
  EXPECT_EQ(s.outline.size(), n);
  EXPECT_EQ(s.wall_pressure.size(), n);
  EXPECT_EQ(s.wall_vorticity.size(), n);
  EXPECT_EQ(s.wall_arc.size(), n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 X = Placement(pose).to_body(s.outline[k]);
    EXPECT_NEAR(std::pow((X.x - 0.4) / 0.5, 2) + std::pow(X.y / 0.04, 2), 1.0, 1e-9) << k;
  }
}

// The wall profile is what forces() integrates. Accelerated from rest across its chord, an
// ellipse x = a cos(eta), y = b sin(eta) has the surface potential -V a sin(eta) (the added
// mass pi a^2 follows from it), so before the wake forms the wall pressure is
// p = -d(phi)/dt = a dV/dt sin(eta), already with a zero mean (at t = 0.04, as the added-mass
// test above: the wall's vortex sheet has formed, and V = 0.04 is still small).
TEST(OGridFlow, WallProfileIsThePressureTheForcesIntegrate) {
  const OGridSpec spec = coarse_spec();
  const double a = spec.a, b = spec.b;
  double perimeter = 0.0; // of a fine polygon
  for (int k = 0; k < 100000; ++k) {
    const double e0 = 2 * pi * k / 100000, e1 = 2 * pi * (k + 1) / 100000;
    perimeter += std::hypot(a * (std::cos(e1) - std::cos(e0)), b * (std::sin(e1) - std::sin(e0)));
  }
  OGridFlowParams p;
  p.nu = 1e-4;
  p.freestream = [](double) { return Vec2{0, 0}; };
  p.dt = 2e-4;
  p.max_cfl = 5;
  const auto accelerated = [](double t) {
    Pose q;
    q.position = {0, 0.5 * t * t};
    q.velocity = {0, t};
    q.acceleration = {0, 1};
    return q;
  };
  OGridFlow f(spec, p, accelerated(0));
  while (f.time() < 0.04 - 1e-12)
    f.step(accelerated(f.time() + p.dt));
  const auto wall = f.wall_profile();
  const int n = f.grid().n();
  ASSERT_EQ(static_cast<int>(wall.size()), n);
  // node k at eta = 2 pi k / n: node 0 the trailing edge, n / 2 the nose
  EXPECT_NEAR(wall[0].position.x, spec.centre.x + a, 1e-9);
  EXPECT_NEAR(wall[n / 2].position.x, spec.centre.x - a, 1e-9);
  // (away from the two tips, where the flow round the edge is already fast: |u|^2 / 2 is
  // 0.07 there at t = 0.04, where it is 1e-3 elsewhere)
  double worst = 0.0;
  for (int k = 0; k < n; ++k)
    if (std::abs(std::sin(2 * pi * k / n)) >= 0.5)
      worst = std::max(worst, std::abs(wall[k].pressure - a * std::sin(2 * pi * k / n)));
  EXPECT_LT(worst, 0.03 * a);
  EXPECT_EQ(wall[n / 4].vorticity, f.vorticity()[n / 4]);
  // The arc goes round the ellipse.
  EXPECT_NEAR(wall[n - 1].arc + (wall[1].arc - wall[0].arc), perimeter, 1e-6 * perimeter);
  // Heaving and pitching, with the flow: the pressure's mean is zero, and the profile's
  // pressure over the ellipse's own normals and the arc's spacing is forces()'s pressure force.
  OGridFlowParams q;
  q.nu = 1e-4;
  q.dt = ogrid_stable_dt(OGrid(spec), q.nu, 2.0, 0.2);
  OGridFlow g(spec, q, heave_pitch(0));
  while (g.time() < 0.3)
    g.step(heave_pitch(g.time() + q.dt));
  const auto w = g.wall_profile();
  Vec2 force;
  double mean = 0.0, largest = 0.0;
  for (int k = 0; k < n; ++k) {
    const double next = k + 1 == n ? perimeter : w[k + 1].arc;
    const double prev = k == 0 ? w[n - 1].arc - perimeter : w[k - 1].arc;
    const double ds = 0.5 * (next - prev);
    const Vec2 X = w[k].position;
    const Vec2 normal{(X.x - spec.centre.x) / (a * a), (X.y - spec.centre.y) / (b * b)};
    force = force + (-w[k].pressure * ds / std::hypot(normal.x, normal.y)) * normal;
    mean += w[k].pressure * ds / perimeter;
    largest = std::max(largest, std::abs(w[k].pressure));
  }
  EXPECT_NEAR(mean, 0.0, 2e-3 * largest);
  const Vec2 lab = Placement(g.pose()).rotate(force), F = g.forces().pressure_force;
  const double scale = std::hypot(F.x, F.y);
  EXPECT_GT(scale, 0.1);
  EXPECT_NEAR(lab.x, F.x, 0.01 * scale);
  EXPECT_NEAR(lab.y, F.y, 0.01 * scale);
}

// The shipped replay case as a generic run (motion table, run.cpp's O-grid path, wap
// compare's reading), coarsened to 96 cells round, against the OpenFOAM replay over the
// first, gentle heave (t in [1, 3.5]; the strong motions after t = 4 need 256 cells round and
// more, docs/validation.md).
TEST(OGridFlow, CoarseReplayOfThePassiveRunFollowsTheReference) {
  OGridSpec grid = coarse_spec();
  grid.around = 96;
  const CoarseCaseRun r =
      run_coarsened_case("replay_ss2_r1_f5", grid, [](CaseConfig& c) { c.flow->t_end = 3.5; });
  ASSERT_EQ(r.status, 0);
  const CaseConfig& c = r.config;
  const std::filesystem::path& out = r.dir;
  const History& run = r.history;
  const History ref = read_history(validation_dir() + "reference/replay_ss2_r1_f5_openfoam_g1.csv");
  const HistoryComparison cmp = compare_histories(run, ref, 1.0, 3.5);
  ASSERT_EQ(cmp.quantities.size(), 3u);
  for (const QuantityComparison& q : cmp.quantities) {
    print_comparison(q);
    SCOPED_TRACE(q.name);
    // On this coarse grid (96 round) the histories are 13 / 10 / 14 % rms from the reference's
    // for C_T / C_L / C_M with koren3 (the default), correlation 0.986 / 0.999 / 0.995
    // (upwind3: 20 / 15 / 19 %, 0.97 / 0.996 / 0.988); the advective form (before the eleventh
    // session) left C_M 46 % off. docs/validation.md has the grid study.
    EXPECT_GT(q.correlation, 0.96);
    EXPECT_LT(std::abs(q.rms / q.rms_ref - 1.0), 0.2);
    EXPECT_LT(q.rel_rms_diff, 0.3);
  }
  // A generic run writes fields by default, the case file's t_end / 50 apart (49.9 / 50 =
  // 0.998, resolved when the file was read) from t = 0: here t = 0, 1, 2, 3.
  EXPECT_DOUBLE_EQ(c.flow->fields_every, 0.998);
  const auto fields = read_pvd(out / "fields.pvd");
  ASSERT_EQ(fields.size(), 4u);
  EXPECT_DOUBLE_EQ(fields.front().first, 0.0);
  EXPECT_NEAR(fields.back().first, 3 * 0.998, 0.01);
  EXPECT_EQ(read_pvd(out / "body.pvd").size(), 4u);
  std::filesystem::remove_all(out);
}

// The time of the largest value of `column` in [t0, t1].
double time_of_peak(const History& h, const std::string& column, double t0, double t1) {
  const std::vector<double>& v = h.columns.at(column);
  double best = -1e300, at = 0.0;
  for (std::size_t k = 0; k < h.t.size(); ++k)
    if (h.t[k] >= t0 && h.t[k] <= t1 && v[k] > best) {
      best = v[k];
      at = h.t[k];
    }
  return at;
}

// The shipped vortex-along-the-wall case (a vortex 0.045 C under the fixed foil, drawing a
// secondary layer off the wall, passing the trailing edge at t ~ 0.94), coarsened to 160 round,
// against the OpenFOAM reference that starts from the same analytic flow. At 512 round (the
// case as shipped) wap is 2.3 / 5.8 % rms from it in C_L / C_M, and 512 -> 768 round changes
// C_M by 3.6 %: both solvers converge together on this flow (docs/validation.md, "Twenty-ninth
// session"). Here, at 160 round: 11 % / 31 % rms, correlation 0.95 / 0.90, and the moment's
// peak 0.05 late (0.984 against 0.935; 256 / 384 / 512 / 768 round: 0.953 / 0.939 / 0.935 /
// 0.931).
TEST(OGridFlow, CoarseVortexAlongTheWallFollowsTheReference) {
  OGridSpec grid;
  grid.around = 160;
  grid.wall_spacing = 2e-3;
  grid.growth = 1.06;
  grid.far_field = 10.0;
  const CoarseCaseRun r =
      run_coarsened_case("vortex_wall", grid, [](CaseConfig& c) { c.flow->fields_every = 0.0; });
  ASSERT_EQ(r.status, 0);
  const std::filesystem::path& out = r.dir;
  const History& run = r.history;
  const History ref = read_history(validation_dir() + "reference/vortex_wall_openfoam_768x119.csv");
  const HistoryComparison cmp = compare_histories(run, ref, 0.1, 1.6);
  ASSERT_EQ(cmp.quantities.size(), 3u);
  for (const QuantityComparison& q : cmp.quantities) {
    print_comparison(q);
    SCOPED_TRACE(q.name);
    EXPECT_GT(q.correlation, q.name == "CM" ? 0.85 : 0.93);
    EXPECT_LT(q.rel_rms_diff, q.name == "CM" ? 0.4 : 0.15);
    EXPECT_LT(std::abs(q.amplitude_error()), 0.06);
  }
  // The vortex reaches the trailing edge when it does in the reference.
  const double peak = time_of_peak(run, "CM", 0.7, 1.2),
               peak_ref = time_of_peak(ref, "CM", 0.7, 1.2);
  std::printf("C_M peak at t = %.3f (reference %.3f)\n", peak, peak_ref);
  EXPECT_NEAR(peak_ref, 0.94, 0.02);
  EXPECT_NEAR(peak, peak_ref, 0.06);
  std::filesystem::remove_all(out);
}

// A Lamb-Oseen vortex added to the initial flow is carried by the free stream: a vortex 1 C
// above the foil (which hardly deflects it) travels 1 C in a time unit, keeps its height and
// its circulation (cases/validation/vortex_foil.toml is the close pass).
// Both forms of the advective term with upwind3, and the flux form with koren3 (the default).
TEST(OGridFlow, AddedVortexIsCarriedByTheStream) {
  const std::pair<OGridAdvectionForm, int> schemes[] = {{OGridAdvectionForm::advective, 3},
                                                        {OGridAdvectionForm::flux, 3},
                                                        {OGridAdvectionForm::flux, kOGridKoren}};
  for (const auto& [form, order] : schemes) {
    OGridSpec s = coarse_spec();
    s.around = 128;
    OGridFlowParams p;
    p.nu = 1e-4;
    p.advection_form = form;
    p.advection_across = p.advection_along = order;
    p.dt = ogrid_stable_dt(OGrid(s), p.nu, 2.0, 0.4);
    OGridFlow f(s, p, Pose{});
    const LambOseen v{{-1.0, 1.0}, -0.5, 0.2};
    f.add_vorticity([&](Vec2 x) { return v.vorticity(x); });
    const OGrid& g = f.grid();
    // The centroid and circulation of the vorticity within 0.6 of `c` (the vortex, not the wall).
    auto measure = [&](Vec2 c, Vec2& centroid, double& circulation) {
      double W = 0, sx = 0, sy = 0;
      circulation = 0;
      for_nodes_near(g, c, 0.6, [&](int k, Vec2 X, double area) {
        const double w = f.vorticity()[k] * area;
        circulation += w;
        W += w;
        sx += w * X.x;
        sy += w * X.y;
      });
      centroid = {sx / W, sy / W};
    };
    Vec2 c0, c1;
    double g0 = 0, g1 = 0;
    measure(v.centre, c0, g0);
    EXPECT_NEAR(c0.x, -1.0, 0.01);
    EXPECT_NEAR(g0, -0.5, 0.01);
    while (f.time() < 1.0 - 1e-9)
      f.step(Pose{});
    measure(c0 + Vec2{1.0, 0.0}, c1, g1);
    std::printf("%s: vortex after t = %.3f: moved (%.4f, %.4f), circulation %.4f (was %.4f)\n",
                ogrid_advection_name(p).c_str(), f.time(), c1.x - c0.x, c1.y - c0.y, g1, g0);
    EXPECT_NEAR(c1.x - c0.x, 1.0, 0.05);
    EXPECT_NEAR(c1.y - c0.y, 0.0, 0.03);
    EXPECT_NEAR(g1, g0, 0.02 * std::abs(g0));
  }
}

// A patch of uniform vorticity with a sharp edge carried by the stream: third-order upwinding
// rings at the edge (vorticity of the wrong sign beside the patch, and above its level inside),
// the limited scheme makes no new extremum (to the small excess that Adams-Bashforth 2, which
// is not a monotone time scheme, allows) and still carries the patch as far.
TEST(OGridFlow, LimitedSchemeMakesNoNewExtremaAtASharpEdge) {
  struct Result {
    double lo, hi, centroid_x;
  };
  auto run = [](int scheme) {
    OGridSpec s = coarse_spec();
    s.around = 128;
    OGridFlowParams p;
    p.nu = 1e-6;
    p.advection_across = p.advection_along = scheme;
    p.dt = ogrid_stable_dt(OGrid(s), p.nu, 2.0, 0.4);
    OGridFlow f(s, p, Pose{});
    const Vec2 c0{-1.6, 1.0};
    f.add_vorticity([&](Vec2 x) { return std::hypot(x.x - c0.x, x.y - c0.y) < 0.3 ? 1.0 : 0.0; });
    while (f.time() < 0.6 - 1e-9)
      f.step(Pose{});
    // within 0.6 of where the stream has taken the patch: away from the wall's vorticity
    const OGrid& g = f.grid();
    const Vec2 c{c0.x + f.time(), c0.y};
    Result r{0.0, 0.0, 0.0};
    double W = 0.0;
    for_nodes_near(g, c, 0.6, [&](int k, Vec2 X, double area) {
      const double w = f.vorticity()[k];
      r.lo = std::min(r.lo, w);
      r.hi = std::max(r.hi, w);
      W += w * area;
      r.centroid_x += w * area * X.x;
    });
    r.centroid_x /= W;
    std::printf("%s: omega in [%.4f, %.4f] near the patch, centroid x %.4f\n",
                ogrid_upwind_name(scheme).c_str(), r.lo, r.hi, r.centroid_x);
    return r;
  };
  const Result third = run(3), limited = run(kOGridKoren);
  EXPECT_LT(third.lo, -0.02); // the ringing the limiter is there for
  EXPECT_GT(limited.lo, -0.005);
  EXPECT_LT(limited.hi, 1.005);
  EXPECT_LT(limited.hi, third.hi);
  EXPECT_NEAR(limited.centroid_x, third.centroid_x, 0.01);
}

TEST(LambOseen, VelocityHasTheVortexCirculationAndVorticity) {
  const LambOseen v{{0.3, -0.2}, 1.5, 0.1};
  // circulation on circles: Gamma (1 - exp(-r^2 / r0^2))
  for (double r : {0.05, 0.1, 0.5}) {
    double circ = 0;
    const int n = 400;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * pi * k / n;
      const Vec2 x = v.centre + Vec2{r * std::cos(a), r * std::sin(a)};
      const Vec2 t{-std::sin(a), std::cos(a)};
      circ += dot(v.velocity(x), t) * r * 2 * pi / n;
    }
    EXPECT_NEAR(circ, 1.5 * (1 - std::exp(-r * r / 0.01)), 1e-9);
  }
  // the curl of the velocity is the vorticity (central differences)
  const double e = 1e-5;
  for (Vec2 x : {Vec2{0.3, -0.2}, Vec2{0.35, -0.15}, Vec2{0.2, -0.1}}) {
    const double curl = (v.velocity(x + Vec2{e, 0}).y - v.velocity(x - Vec2{e, 0}).y) / (2 * e) -
                        (v.velocity(x + Vec2{0, e}).x - v.velocity(x - Vec2{0, e}).x) / (2 * e);
    EXPECT_NEAR(curl, v.vorticity(x), 1e-5 * v.vorticity(v.centre));
  }
}
