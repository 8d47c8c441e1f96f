#include "case_config.h"
#include "error.h"
#include "metrics.h"
#include "study.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

using namespace wap;

namespace {
struct Series {
  std::vector<double> t, CT, theta;
};
// CT = c0 + k + sin, theta = A_k sin(...) with known per-cycle answers.
Series synthetic(double T, int cycles, double transient, double dt) {
  Series s;
  for (double t = 0.0; t <= transient + cycles * T + 1e-9; t += dt) {
    const int k = t < transient ? -1 : static_cast<int>((t - transient) / T);
    s.t.push_back(t);
    s.CT.push_back(0.3 + 0.1 * std::max(k, 0) + std::sin(2 * M_PI * 3 * t / T));
    const double amp = t < transient ? 5.0 : 0.2 + 0.05 * k;
    s.theta.push_back(0.01 + amp * std::sin(2 * M_PI * 7 * (t - transient) / T + 0.3));
  }
  return s;
}
} // namespace

TEST(Metrics, CycleMeansAndPitchAmplitudes) {
  const double T = 37.5;
  const Series s = synthetic(T, 3, 10.0, 0.005);
  const CycleMetrics m = cycle_metrics(s.t, s.CT, s.theta, 10.0, T);
  ASSERT_EQ(m.n_cycles(), 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(m.CT_mean[k], 0.3 + 0.1 * k, 2e-3) << k;
    EXPECT_NEAR(m.theta0[k], 0.2 + 0.05 * k, 1e-4) << k;
  }
  EXPECT_NEAR(m.CT_mean_all, 0.4, 2e-3);
  EXPECT_NEAR(m.theta0_all, 0.25, 1e-4);
}

TEST(Metrics, TransientIsExcludedAndPartialCyclesDropped) {
  const double T = 10.0;
  const Series s = synthetic(T, 2, 5.0, 0.01);
  // A last partial cycle must not count: cut the series at 2.5 cycles after the transient.
  std::vector<double> t, c, th;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] <= 5.0 + 1.5 * T) {
      t.push_back(s.t[i]);
      c.push_back(s.CT[i]);
      th.push_back(s.theta[i]);
    }
  const CycleMetrics m = cycle_metrics(t, c, th, 5.0, T);
  ASSERT_EQ(m.n_cycles(), 1);
  EXPECT_LT(m.theta0[0], 1.0); // the transient's large amplitude stays out
}

TEST(Metrics, TimeAverageOfLinearSignalIsExact) {
  const std::vector<double> t{0, 0.5, 2.0, 3.0}, y{0, 0.5, 2.0, 3.0};
  EXPECT_NEAR(time_average(t, y, 0.25, 2.75), 1.5, 1e-15);
}

TEST(Metrics, EnsembleStatistics) {
  const std::vector<double> v{0.4, 0.5, 0.45};
  const EnsembleStats e = ensemble(v);
  EXPECT_NEAR(e.mean, 0.45, 1e-15);
  EXPECT_EQ(e.min, 0.4);
  EXPECT_EQ(e.max, 0.5);
  EXPECT_EQ(e.n, 3);
  EXPECT_THROW(ensemble(std::vector<double>{}), InputError);
}

TEST(Metrics, RejectsBadSeries) {
  const std::vector<double> t{0, 1, 1}, y{0, 0, 0};
  EXPECT_THROW(cycle_metrics(t, y, y, 0, 1), InputError);
  const std::vector<double> t2{0, 1, 2};
  EXPECT_THROW(cycle_metrics(t2, y, y, 0, 0), InputError);
}

// Every study file shipped expands into cases; the O-grid optima study is what its comment
// says: SS1a, SS2, SS3 x f 5, 6 x R1-R3 on the O-grid at 256 round.
TEST(ShippedStudies, ExpandIntoTheirCases) {
  const std::filesystem::path root = std::filesystem::path(WAP_SOURCE_DIR) / "cases";
  int studies = 0;
  for (const auto& e : std::filesystem::directory_iterator(root)) {
    if (e.path().extension() != ".toml")
      continue;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    if (text.find("[study]") == std::string::npos)
      continue;
    ++studies;
    EXPECT_FALSE(expand(load_study(e.path())).empty()) << e.path();
  }
  EXPECT_GE(studies, 3);
  const std::vector<StudyCase> optima = expand(load_study(root / "optima_ogrid.toml"));
  ASSERT_EQ(optima.size(), 18u);
  for (const StudyCase& c : optima) {
    ASSERT_TRUE(c.config.wap.has_value()) << c.id;
    EXPECT_EQ(c.config.wap->solver, "ogrid") << c.id;
    EXPECT_EQ(c.config.wap->around, 256) << c.id;
    EXPECT_TRUE(c.f_ratio == 5.0 || c.f_ratio == 6.0) << c.id;
  }
}

// The SS2 tuning curve shares its f5 points with the optima study: the same resolved cases, so
// that a run of one can stand in the other (docs/validation.md, fourteenth session).
TEST(ShippedStudies, TuningCurveSharesTheOptimaCases) {
  const std::filesystem::path root = std::filesystem::path(WAP_SOURCE_DIR) / "cases";
  const std::vector<StudyCase> curve = expand(load_study(root / "ss2_tuning_ogrid.toml"));
  const std::vector<StudyCase> optima = expand(load_study(root / "optima_ogrid.toml"));
  ASSERT_EQ(curve.size(), 18u);
  int shared = 0;
  for (const StudyCase& c : curve) {
    EXPECT_GE(c.f_ratio, 3.0) << c.id;
    EXPECT_LE(c.f_ratio, 8.0) << c.id;
    for (const StudyCase& o : optima) {
      if (o.id != c.id)
        continue;
      ++shared;
      std::ostringstream a, b;
      a << to_toml(c.config);
      b << to_toml(o.config);
      EXPECT_EQ(a.str(), b.str()) << c.id;
    }
  }
  EXPECT_EQ(shared, 6); // f5 and f6, R1-R3
}
