#include "pitch.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace wap;

TEST(Pitch, SpringInVacuumMatchesTheAnalyticOscillator) {
  // Fluid moment off: theta = theta0 cos(w t), w = sqrt(K / I).
  PitchParams p;
  p.I = 0.28;
  p.K = p.I * std::pow(2 * M_PI * 0.5, 2);
  const double w = std::sqrt(p.K / p.I);
  double errs[2];
  int k = 0;
  for (double dt : {0.01, 0.005}) {
    PitchState s;
    s.theta = 0.3;
    s.alpha = -p.K * s.theta / p.I;
    double e = 0;
    const int n = static_cast<int>(std::lround(10.0 / dt));
    for (int i = 1; i <= n; ++i) {
      s = pitch_step(p, s, dt, 0.0);
      e = std::max(e, std::abs(s.theta - 0.3 * std::cos(w * i * dt)));
    }
    errs[k++] = e;
  }
  EXPECT_LT(errs[1], 1e-3);
  EXPECT_NEAR(std::log2(errs[0] / errs[1]), 2.0, 0.1); // second order
}

TEST(Pitch, EnergyIsConservedWithoutDampingAndDecaysWithIt) {
  PitchParams p;
  p.K = 3.0;
  PitchState s{0.2, 0.0, -3.0 * 0.2 / 0.28};
  const double e0 = 0.5 * p.K * 0.04;
  for (int i = 0; i < 100000; ++i)
    s = pitch_step(p, s, 0.01, 0.0);
  EXPECT_NEAR(0.5 * p.I * s.omega * s.omega + 0.5 * p.K * s.theta * s.theta, e0, 1e-10);
  p.damping = 0.1;
  for (int i = 0; i < 10000; ++i)
    s = pitch_step(p, s, 0.01, 0.0);
  EXPECT_LT(0.5 * p.I * s.omega * s.omega + 0.5 * p.K * s.theta * s.theta, 0.1 * e0);
}

TEST(Pitch, StaticMomentGivesSpringDeflection) {
  PitchParams p;
  p.K = 2.0;
  p.damping = 1.0;
  PitchState s;
  for (int i = 0; i < 20000; ++i)
    s = pitch_step(p, s, 0.01, 0.5);
  EXPECT_NEAR(s.theta, 0.25, 1e-6);
}

TEST(Pitch, LimiterHoldsTheAngle) {
  PitchParams p;
  p.K = 0.1;
  p.theta_max = 0.2;
  PitchState s;
  for (int i = 0; i < 1000; ++i) {
    s = pitch_step(p, s, 0.01, 1.0);
    EXPECT_LE(std::abs(s.theta), 0.2 + 1e-15);
  }
  EXPECT_DOUBLE_EQ(s.theta, 0.2);
}

// The readings of the model (issue 14): a scaled moment and a static imbalance's heave term.
TEST(Pitch, DrivingMomentReadings) {
  PitchParams p;
  EXPECT_DOUBLE_EQ(driving_moment(p, 0.4, 2.0, 0.3), 0.4); // the paper's model: C_M itself
  p.moment_scale = 0.5;
  p.static_moment = 0.1;
  EXPECT_DOUBLE_EQ(driving_moment(p, 0.4, 2.0, 0.3), 0.2 - 0.2 * std::cos(0.3));
  const PitchState s{0.1, 0.5, -2.0};
  EXPECT_DOUBLE_EQ(predicted_angle(s, 0.1), 0.1 + 0.05 - 0.005);
}
