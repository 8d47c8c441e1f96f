#pragma once
// A parametric study: sea states x forcings x f_theta/f_eff x realizations x initial angles,
// each one WAP run. The study file (TOML) holds [study] and one [[sea_state]] table per sea
// state. The initial angles make perturbed members of one realization: where a passive run's
// outcome is sensitive to its initial state (docs/validation.md, SS3), a single run per grid
// cannot show convergence, a distribution of members can.
#include "case_config.h"

#include <filesystem>
#include <string>
#include <vector>

namespace wap {

struct StudyConfig {
  std::string name = "study";
  std::vector<double> f_ratios{5.0};
  std::vector<int> realizations{1};
  std::vector<std::string> forcings{"bimodal"}; // bimodal | sinusoid (same St_w) | unimodal
  std::vector<double> initial_angles{0.0};      // theta(0) of each member, rad
  std::vector<std::pair<std::string, WaveConfig>> sea_states;
  WapConfig run;           // preset, periods, ... shared by every case
  std::string render_case; // id of a case to render into a movie ("" = none)
};

StudyConfig load_study(const std::filesystem::path& path);
StudyConfig parse_study(std::string_view text, const std::string& origin);

struct StudyCase {
  std::string id; // e.g. SS2_bimodal_f5_R1
  std::string sea_state, forcing;
  double f_ratio = 0;
  int realization = 1;
  double initial_angle = 0; // theta(0), rad: 0 for the unperturbed member
  CaseConfig config;
};
std::vector<StudyCase> expand(const StudyConfig& s);

// The id suffix of a member started at theta(0) = `angle`: "" for 0 (so that a study's
// unperturbed cases keep their ids when members are added), else "_theta" and the shortest
// text that reads back as the same double, exponent without its leading zeros ("_theta1e-6",
// "_theta-2.5e-7", "_theta0.001").
std::string member_suffix(double angle);

// One row per case from DIR/runs/<id>/metrics.json (status "missing" when absent), written
// atomically to DIR/summary.csv. Returns the number of finished cases.
int write_summary(const std::filesystem::path& dir, const std::vector<StudyCase>& cases,
                  const std::vector<std::string>& failures = {});

} // namespace wap
