#pragma once
// The report's validation section: how far a reader can trust the study's figures.
//  1. the solver and grid the study's runs used (from each run's metrics.json);
//  2. the study's peak thrust per sea state against the paper's peak values, and its pitch
//     amplitude there against the LEV model's optimum;
//  3. comparisons of runs with a body-fitted reference on the same motion, as
//     `wap compare RUN REF --json-file STUDY/validation/NAME.json [--pitch]` writes them (the
//     replay of one of the study's passive runs, the validation cases at its grid);
//  4. the paper's C_T-vs-St_w plot with the study's points and those of other studies of the
//     same cases on other grids (`wap report --compare DIR`): the convergence behind a point.
#include "chart.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace wap::report {

// The paper's peak mean C_T per sea state, as quoted in its text (SS1a, SS1c, SS2, SS3).
struct PaperPeak {
  double St_w, CT;
};
const std::vector<PaperPeak>& paper_peaks();
// The paper's value for a sea state of this St_w (within 0.005), NaN if it quotes none.
double paper_peak_ct(double St_w);

// "O-grid 256 round x 253 across, upwind3 flux" or "Cartesian dx 0.025 (147 x 243), quick"
// from a run's metrics.json; "" when it names no solver.
std::string grid_description(const nlohmann::json& metrics);

// One sea state's best tuning in a study: the f_theta/f_eff of highest ensemble-mean C_T.
struct StudyPeak {
  std::string sea_state;
  double St_w = NAN, f_ratio = NAN;
  double CT = NAN, CT_min = NAN, CT_max = NAN;             // over its realizations
  double theta0 = NAN, theta0_min = NAN, theta0_max = NAN; // at that tuning
  double lev_theta0_opt = NAN;
  int realizations = 0; // distinct realizations at that tuning
  int runs = 0;         // its runs: more than realizations where members were run
  // The sea state's tunings that cover fewer realizations than the best-covered one
  // (fewer_realizations); empty where all cover as many, so the peak compares like with like.
  std::string fewer;
};
// The perturbed members of one realization at one tuning (`wap study`'s initial_angles): how
// far a run's one-period mean moves when only its initial state does. A grid change of one
// run smaller than this spread cannot be read.
struct MemberSpread {
  std::string sea_state;
  double f_ratio = NAN;
  int realization = 0, members = 0;
  double CT_mean = NAN, CT_min = NAN, CT_max = NAN, CT_std = NAN; // std: sample, n - 1
  double theta0_mean = NAN, theta0_min = NAN, theta0_max = NAN;
};
struct StudyStanding {
  std::filesystem::path dir;
  std::vector<MemberSpread> members; // every realization run as more than one member
  std::vector<std::string> grids;    // distinct grid descriptions of its finished runs
  int runs = 0;                      // finished bimodal runs
  std::vector<StudyPeak> peaks;      // one per sea state with a finished bimodal run
  std::string label() const;         // its grid, or "several grids"
};
// From DIR/summary.csv and DIR/runs/*/metrics.json; throws std::runtime_error when DIR has
// no summary.csv.
StudyStanding read_study_standing(const std::filesystem::path& dir);

// One `wap compare --json-file` result.
struct ReferenceComparison {
  std::string name, run, reference, grid; // name: the file's stem
  double t0 = NAN, t1 = NAN;
  struct Quantity {
    bool present = false;
    double mean_error = NAN, amplitude_error = NAN, rel_rms_diff = NAN, correlation = NAN;
  };
  Quantity CT, CL, CM;
  double pitch_with_reference = NAN, pitch_with_run = NAN; // residual / the moment's rms
};
// Every DIR/validation/*.json, by name; a file that is not such a result becomes a note.
std::vector<ReferenceComparison> read_reference_comparisons(const std::filesystem::path& dir,
                                                            std::vector<std::string>& notes);

struct ValidationSection {
  std::string html_before_figure, html_after_figure;
  std::string csv;           // the standing against the paper, per study and sea state
  render::FigureSpec figure; // the paper's C_T against St_w with the studies' peaks
};
ValidationSection validation_section(const StudyStanding& study,
                                     const std::vector<StudyStanding>& others,
                                     const std::vector<ReferenceComparison>& references);

} // namespace wap::report
