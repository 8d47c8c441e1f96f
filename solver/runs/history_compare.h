#pragma once
// Force histories against a reference on the same motion: means, rms, amplitudes,
// correlation and the relative rms difference of C_T, C_L and C_M over a time window.
// The reference is interpolated linearly onto the run's output times (as the peers' own
// post-processing does), so both are compared where the run has samples.
#include <map>
#include <string>
#include <vector>

namespace wap {

// A CSV with a header row (lines starting '#' skipped): t and any of CT (or CD, taken as
// -CT), CL, CM (or CM_pivot, Cm_pivot), and a WAP run's theta, thetadot and hddot when it has
// them.
// Throws InputError naming the file and line.
struct History {
  std::vector<double> t;
  std::map<std::string, std::vector<double>>
      columns; // "CT", "CL", "CM", "theta", "thetadot", "hddot"
};
History read_history(const std::string& path);

// The largest and smallest value in the window and when they come, from a history's own
// samples (not interpolated): the timing of a peak is what a mean or an rms hides.
struct Extremes {
  double max = 0, t_max = 0;
  double min = 0, t_min = 0;
  bool found = false; // false when the history has no sample in the window
};

struct QuantityComparison {
  std::string name;
  Extremes extremes, extremes_ref;
  double mean = 0, mean_ref = 0;           // time averages (trapezoid)
  double rms = 0, rms_ref = 0;             // about zero
  double amplitude = 0, amplitude_ref = 0; // (max - min) / 2
  double correlation = 0;
  double rel_rms_diff = 0; // rms(run - ref) / rms(ref)
  double mean_error() const { return mean_ref != 0 ? mean / mean_ref - 1.0 : 0.0; }
  double amplitude_error() const {
    return amplitude_ref != 0 ? amplitude / amplitude_ref - 1.0 : 0.0;
  }
};

struct HistoryComparison {
  double t0 = 0, t1 = 0;
  std::size_t samples = 0;
  std::vector<QuantityComparison> quantities; // those both files have
};

// Over [t0, t1] (clipped to what both cover); throws InputError when fewer than 3 samples.
// The reference's extremes are read on its own samples in the window.
HistoryComparison compare_histories(const History& run, const History& ref, double t0, double t1);

// Where in a long window a run's difference from the reference lies: the window cut at
// `edges` into consecutive pieces, each with its own relative rms difference and its share of
// the whole window's squared difference (sum over the pieces: 1). Over a replay whose moment
// is large in some events and small in others, a piece's relative rms alone misleads: a piece
// where C_M crosses zero can be 60 % off and hold 1 % of the difference.
struct PieceShare {
  double t0 = 0, t1 = 0;
  std::size_t samples = 0;
  std::map<std::string, double> rel_rms_diff; // rms(run - ref) / rms(ref) over the piece
  std::map<std::string, double> share;        // the piece's sum of (run - ref)^2 over the whole's
  std::map<std::string, double> mean_error;   // mean(run) / mean(ref) - 1 over the piece
};
// Pieces [t0, e1), [e1, e2), ..., [ek, t1] of the window [t0, t1] that compare_histories used
// (`whole`); `edges` must increase and lie strictly inside it (InputError otherwise). The
// means are of the samples (the run's output times), the rms as in compare_histories.
std::vector<PieceShare> piece_shares(const History& run, const History& ref,
                                     const HistoryComparison& whole,
                                     const std::vector<double>& edges);

// The pitch equation I theta'' + c theta' + K theta = C_M checked on a run's own theta(t)
// (its columns theta and thetadot; theta'' by central differences of thetadot) against the
// moment of `moment`: the run itself (is it self-consistent?) or a reference on the same
// motion (would the reference's moment drive this theta(t)?). The reference is interpolated
// linearly onto the run's times, as in compare_histories.
struct PitchCoefficients {
  double I = 0, c = 0, K = 0;
  // a run made with pitch.moment_scale or pitch.static_moment (fsi/pitch.h): the hydrodynamic
  // moment its theta(t) needs is (I theta'' + c theta' + K theta + S h'' cos(theta)) / scale
  double moment_scale = 1.0, static_moment = 0.0;
};
struct PitchResidual {
  double t0 = 0, t1 = 0;
  std::size_t samples = 0;
  double rms_needed = 0;   // rms of I theta'' + c theta' + K theta: the moment theta(t) needs
  double rms_moment = 0;   // rms of the given C_M
  double rms_residual = 0; // rms of (I theta'' + c theta' + K theta - C_M)
  double relative() const { return rms_moment > 0 ? rms_residual / rms_moment : 0.0; }
};
// Over [t0, t1] clipped to what both cover; throws InputError when the run has no theta or
// thetadot, `moment` no CM, or fewer than 3 samples fall in the window.
PitchResidual pitch_residual(const History& run, const History& moment, const PitchCoefficients& p,
                             double t0, double t1);
// The hydrodynamic moment the run's theta(t) needs, (I theta'' + c theta' + K theta +
// S h'' cos(theta)) / scale, at the run's times (zero at the first and last sample); the
// run's hddot column is needed when S is not zero.
std::vector<double> pitch_moment_needed(const History& run, const PitchCoefficients& p);

} // namespace wap
