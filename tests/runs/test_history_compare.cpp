#include "error.h"
#include "history_compare.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>

using namespace wap;

namespace {
// theta = A sin(w t) on uneven steps, and the moment that drives it exactly.
History harmonic_pitch(const PitchCoefficients& p, double A, double w) {
  History h;
  for (double t = 0.0, dt = 1e-3; t < 20.0; t += dt, dt = t < 10 ? 1e-3 : 2e-3) {
    h.t.push_back(t);
    h.columns["theta"].push_back(A * std::sin(w * t));
    h.columns["thetadot"].push_back(A * w * std::cos(w * t));
    h.columns["CM"].push_back((p.K - p.I * w * w) * A * std::sin(w * t) +
                              p.c * A * w * std::cos(w * t));
  }
  return h;
}
} // namespace

TEST(PitchResidual, ExactMomentLeavesOnlyTheDifferenceError) {
  const PitchCoefficients p{0.28, 0.05, 3.0};
  const double A = 0.3, w = 2 * std::numbers::pi * 0.4;
  const History run = harmonic_pitch(p, A, w);
  const PitchResidual r = pitch_residual(run, run, p, 2.0, 18.0);
  EXPECT_GT(r.samples, 10000u);
  // about the continuous rms (the window is not a whole number of periods)
  const double rms = std::hypot(p.K - p.I * w * w, p.c * w) * A / std::sqrt(2.0);
  EXPECT_NEAR(r.rms_moment / rms, 1.0, 0.02);
  EXPECT_NEAR(r.rms_needed, r.rms_moment, 1e-5);
  EXPECT_LT(r.relative(), 2e-5); // theta'' from thetadot: second order in the steps
}

TEST(PitchResidual, AReferenceMomentTenPercentStrongerIsOffByItsShare) {
  const PitchCoefficients p{0.28, 0.0, 3.0};
  const double w = 2 * std::numbers::pi * 0.3;
  const History run = harmonic_pitch(p, 0.2, w);
  History ref;
  for (double t = 0.0; t <= 20.0; t += 0.01) { // coarser, as a reference file is
    ref.t.push_back(t);
    ref.columns["CM"].push_back(1.1 * (p.K - p.I * w * w) * 0.2 * std::sin(w * t));
  }
  const PitchResidual r = pitch_residual(run, ref, p, 0.0, 1e9);
  EXPECT_NEAR(r.relative(), 0.1 / 1.1, 1e-3);
  EXPECT_NEAR(r.rms_residual / r.rms_needed, 0.1, 1e-3);
  EXPECT_GT(r.t0, 0.0); // the first sample has no central difference
}

TEST(PitchResidual, NeedsThetaAndAMoment) {
  History forces;
  forces.t = {0, 1, 2, 3};
  forces.columns["CM"] = {0, 1, 0, -1};
  EXPECT_THROW(pitch_residual(forces, forces, {}, 0, 3), InputError);
  History run = harmonic_pitch({0.28, 0, 3}, 0.1, 1.0);
  History no_cm;
  no_cm.t = {0, 1};
  no_cm.columns["CL"] = {0, 0};
  EXPECT_THROW(pitch_residual(run, no_cm, {}, 0, 3), InputError);
  EXPECT_THROW(pitch_residual(run, run, {}, 50, 60), InputError); // no overlap
}

TEST(ReadHistory, KeepsThetaColumnsOfAWapTimeseries) {
  const auto path = std::filesystem::temp_directory_path() / "wap_history_theta.csv";
  {
    std::ofstream f(path);
    f << "t,h,hdot,hddot,theta,thetadot,CT,CL,CM,cfl,iterations\n"
         "0.1,0,0,0,0.01,0.2,0.1,0.5,0.02,0.3,1\n"
         "0.2,0,0,0,0.03,0.25,0.2,0.6,0.03,0.3,1\n";
  }
  const History h = read_history(path.string());
  ASSERT_EQ(h.columns.count("theta"), 1u);
  EXPECT_DOUBLE_EQ(h.columns.at("thetadot")[1], 0.25);
  EXPECT_DOUBLE_EQ(h.columns.at("CM")[0], 0.02);
  EXPECT_EQ(h.columns.count("h"), 0u);
  std::filesystem::remove(path);
}

// A run made with a scaled moment and a static moment: its theta(t) needs the hydrodynamic
// moment (I theta'' + K theta + S h'' cos theta) / scale, and only that leaves no residual.
TEST(PitchResidual, ReadingsOfTheModelAreUndone) {
  const PitchCoefficients p{0.28, 0.0, 3.0, 0.5, 0.2};
  const double A = 0.25, w = 2 * std::numbers::pi * 0.3, wh = 2 * std::numbers::pi * 0.1;
  History run;
  for (double t = 0.0; t < 20.0; t += 1e-3) {
    const double th = A * std::sin(w * t), hdd = -0.8 * wh * wh * std::sin(wh * t);
    run.t.push_back(t);
    run.columns["theta"].push_back(th);
    run.columns["thetadot"].push_back(A * w * std::cos(w * t));
    run.columns["hddot"].push_back(hdd);
    // I theta'' + K theta = scale C_M - S h'' cos(theta)
    run.columns["CM"].push_back(((p.K - p.I * w * w) * th + p.static_moment * hdd * std::cos(th)) /
                                p.moment_scale);
  }
  EXPECT_LT(pitch_residual(run, run, p, 1.0, 19.0).relative(), 1e-4);
  const PitchCoefficients plain{0.28, 0.0, 3.0};
  EXPECT_GT(pitch_residual(run, run, plain, 1.0, 19.0).relative(), 0.3);
  History no_hddot = run;
  no_hddot.columns.erase("hddot");
  EXPECT_THROW(pitch_moment_needed(no_hddot, p), InputError);
}

TEST(CompareHistories, ExtremesGiveTheTimingOfEachHistorysPeaks) {
  // the run lags the reference by 0.1 and is 10 % stronger; the reference is sampled coarser
  const double w = 2 * std::numbers::pi * 0.4, lag = 0.1;
  History run, ref;
  for (int k = 0; k <= 5000; ++k) {
    const double t = 1e-3 * k;
    run.t.push_back(t);
    run.columns["CM"].push_back(1.1 * std::sin(w * (t - lag)));
  }
  for (int k = 0; k <= 500; ++k) {
    const double t = 1e-2 * k;
    ref.t.push_back(t);
    ref.columns["CM"].push_back(std::sin(w * t));
  }
  const HistoryComparison c = compare_histories(run, ref, 0.5, 3.0);
  ASSERT_EQ(c.quantities.size(), 1u);
  const QuantityComparison& q = c.quantities[0];
  ASSERT_TRUE(q.extremes.found && q.extremes_ref.found);
  // sin peaks at t = 0.625 (+ lag) and has its trough at 1.875 (+ lag), both inside the window
  EXPECT_NEAR(q.extremes.t_max, 0.625 + lag, 1e-3);
  EXPECT_NEAR(q.extremes_ref.t_max, 0.625, 1e-2);
  EXPECT_NEAR(q.extremes.t_min - q.extremes_ref.t_min, lag, 1e-2);
  EXPECT_NEAR(q.extremes.max, 1.1, 1e-5);
  EXPECT_NEAR(q.extremes_ref.min, -1.0, 1e-3);
  // a reference with no sample in a short window has no extremes there
  History sparse;
  sparse.t = {0.0, 1.0};
  sparse.columns["CM"] = {0.0, 1.0};
  const HistoryComparison s = compare_histories(run, sparse, 0.2, 0.8);
  EXPECT_TRUE(s.quantities[0].extremes.found);
  EXPECT_FALSE(s.quantities[0].extremes_ref.found);
}

TEST(PieceShares, TheDifferenceIsWhereTheRunDeparts) {
  // reference CM = 1 on [0, 10]; the run matches it on [0, 4) and [6, 10] and is 1.5 on
  // [4, 6): every squared difference lies in the middle piece, whose run is 50 % off
  History run, ref;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    run.t.push_back(t);
    run.columns["CM"].push_back(t >= 4.0 - 1e-9 && t < 6.0 - 1e-9 ? 1.5 : 1.0);
  }
  ref.t = {0.0, 10.0};
  ref.columns["CM"] = {1.0, 1.0};
  const HistoryComparison whole = compare_histories(run, ref, 0.0, 10.0);
  const std::vector<PieceShare> p = piece_shares(run, ref, whole, {4.0, 6.0});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].samples + p[1].samples + p[2].samples, whole.samples); // no sample twice
  EXPECT_EQ(p[1].samples, 200u);
  EXPECT_NEAR(p[0].share.at("CM"), 0.0, 1e-12);
  EXPECT_NEAR(p[1].share.at("CM"), 1.0, 1e-12);
  EXPECT_NEAR(p[2].share.at("CM"), 0.0, 1e-12);
  EXPECT_NEAR(p[1].rel_rms_diff.at("CM"), 0.5, 1e-12);
  EXPECT_NEAR(p[1].mean_error.at("CM"), 0.5, 1e-12);
  // the whole window's relative rms is the pieces' shares recombined: sqrt(200 * 0.25 / 1001)
  EXPECT_NEAR(whole.quantities[0].rel_rms_diff, std::sqrt(200 * 0.25 / 1001.0), 1e-12);
  EXPECT_THROW(piece_shares(run, ref, whole, {6.0, 4.0}), InputError);
  EXPECT_THROW(piece_shares(run, ref, whole, {10.0}), InputError);
}
