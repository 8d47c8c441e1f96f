#include "report_tables.h"
#include "validation_section.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

using namespace wap::report;
namespace fs = std::filesystem;

namespace {
void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}
// A study of SS2 at f 3 and 5, two realizations each, on one O-grid; a failed case.
fs::path fake_study(const std::string& name, int around, double scale) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  std::string csv = "case,sea_state,forcing,lambda_E,St_w,f_eff,f_ratio,K,realization,CT_mean,"
                    "theta0,n_cycles,status,reason\n";
  const struct {
    const char* id;
    double f, ct, th;
    int r;
  } runs[] = {{"SS2_bimodal_f3_R1", 3, 0.20, 0.50, 1},
              {"SS2_bimodal_f3_R2", 3, 0.22, 0.52, 2},
              {"SS2_bimodal_f5_R1", 5, 0.30, 0.36, 1},
              {"SS2_bimodal_f5_R2", 5, 0.26, 0.34, 2}};
  for (const auto& r : runs) {
    csv += std::string(r.id) + ",SS2,bimodal,1,0.2279,0.105," + std::to_string(r.f) + ",3," +
           std::to_string(r.r) + "," + std::to_string(scale * r.ct) + "," + std::to_string(r.th) +
           ",1,finished,\n";
    write(d / "runs" / r.id / "metrics.json", nlohmann::json{{"solver", "ogrid"},
                                                             {"nx", around},
                                                             {"ny", 253},
                                                             {"convection", "upwind3 flux"},
                                                             {"lev_theta0_opt", 0.311}}
                                                  .dump());
  }
  csv += "SS2_bimodal_f8_R1,SS2,bimodal,1,0.2279,0.105,8,3,1,,,0,failed,exit 1\n";
  write(d / "summary.csv", csv);
  return d;
}
} // namespace

TEST(ValidationSection, PeaksPerSeaStateAgainstThePaper) {
  const fs::path d = fake_study("wap_validation_study", 256, 1.0);
  const StudyStanding s = read_study_standing(d);
  EXPECT_EQ(s.runs, 4); // the failed case is not counted
  ASSERT_EQ(s.grids.size(), 1u);
  EXPECT_EQ(s.grids[0], "O-grid 256 round x 253 across, upwind3 flux");
  ASSERT_EQ(s.peaks.size(), 1u);
  const StudyPeak& p = s.peaks[0];
  EXPECT_DOUBLE_EQ(p.f_ratio, 5.0); // mean 0.28 against 0.21 at f 3
  EXPECT_NEAR(p.CT, 0.28, 1e-6);
  EXPECT_NEAR(p.CT_min, 0.26, 1e-6);
  EXPECT_NEAR(p.CT_max, 0.30, 1e-6);
  EXPECT_NEAR(p.theta0, 0.35, 1e-6);
  EXPECT_EQ(p.realizations, 2);
  EXPECT_TRUE(p.fewer.empty()) << p.fewer; // both tunings cover R1 and R2
  EXPECT_DOUBLE_EQ(paper_peak_ct(p.St_w), 0.44);
  EXPECT_TRUE(std::isnan(paper_peak_ct(0.3)));

  const fs::path coarse = fake_study("wap_validation_study_coarse", 192, 0.9);
  const ValidationSection v = validation_section(s, {read_study_standing(coarse)}, {});
  EXPECT_NE(v.html_before_figure.find("0.64"), std::string::npos) << "ratio 0.28 / 0.44";
  EXPECT_NE(v.html_before_figure.find("O-grid 192 round"), std::string::npos);
  EXPECT_NE(v.html_after_figure.find("--json-file"), std::string::npos) << "how to add one";
  // the solver's standing is said for the solver this study used, and only for it
  EXPECT_NE(v.html_before_figure.find("O-grid is the solver checked"), std::string::npos);
  EXPECT_EQ(v.html_before_figure.find("Cartesian immersed boundary"), std::string::npos);
  ASSERT_EQ(v.figure.series.size(), 3u); // the paper, the compared study, this study
  EXPECT_EQ(v.figure.series.back().label, "O-grid 256 round x 253 across, upwind3 flux");
  EXPECT_NEAR(v.figure.series[1].y[0], 0.9 * 0.28, 1e-6);
  EXPECT_NE(v.csv.find("SS2,0.2279,5,0.28"), std::string::npos) << v.csv;
  EXPECT_EQ(v.html_before_figure.find("unlike ensembles"), std::string::npos);
  fs::remove_all(d);
  fs::remove_all(coarse);
}

TEST(ValidationSection, ReadsCompareResultsAndNotesTheRest) {
  const fs::path d = fake_study("wap_validation_refs", 256, 1.0);
  nlohmann::json j = {{"run", "runs/SS2_bimodal_f5_R1/timeseries.csv"},
                      {"reference", "replay_g1.csv"},
                      {"run_grid", "O-grid 256 round x 253 across, upwind3 flux"},
                      {"window", {10.0, 75.0}},
                      {"CT", {{"mean_error", 0.043}, {"rel_rms_diff", 0.17}}},
                      {"CM", {{"amplitude_error", -0.02}, {"rel_rms_diff", 0.38}}},
                      {"pitch",
                       {{"with_run_moment", {{"relative", 0.023}}},
                        {"with_reference_moment", {{"relative", 0.081}}}}}};
  write(d / "validation" / "replay.json", j.dump());
  write(d / "validation" / "junk.json", "{\"not\": 1}");
  write(d / "validation" / "notes.txt", "ignored");
  std::vector<std::string> notes;
  const auto refs = read_reference_comparisons(d, notes);
  ASSERT_EQ(refs.size(), 1u);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("junk.json"), std::string::npos);
  EXPECT_EQ(refs[0].name, "replay");
  EXPECT_TRUE(refs[0].CT.present);
  EXPECT_FALSE(refs[0].CL.present);
  EXPECT_DOUBLE_EQ(refs[0].pitch_with_reference, 0.081);
  const ValidationSection v = validation_section(read_study_standing(d), {}, refs);
  for (const char* want : {"+4.3 %", "-2.0 %", "0.38", "2.3 % / 8.1 %", "[10, 75]"})
    EXPECT_NE(v.html_after_figure.find(want), std::string::npos) << want;
  fs::remove_all(d);
}

TEST(ValidationSection, ANonStudyIsAnError) {
  EXPECT_THROW(read_study_standing(fs::temp_directory_path() / "wap_no_such_study"),
               std::runtime_error);
}

namespace {
struct TestRun {
  double ct;
  int realization;
};
double ct_of(const TestRun& r) {
  return r.ct;
}
int realization_of(const TestRun& r) {
  return r.realization;
}
} // namespace

TEST(BestTuning, HighestEnsembleMeanFirstOfEqualsAndNoNaN) {
  const std::map<double, std::vector<TestRun>> per = {{3, {{0.20, 1}, {0.22, 2}}},
                                                      {4, {{0.30, 1}, {NAN, 2}}},
                                                      {5, {{0.25, 1}, {0.27, 2}}},
                                                      {6, {{0.27, 1}, {0.25, 2}}},
                                                      {7, {{0.1, 1}}}};
  const auto [it, mean] = best_tuning(per, ct_of, realization_of);
  ASSERT_NE(it, per.end());
  EXPECT_EQ(it->first, 5.0); // 5 and 6 both average 0.26; the NaN tuning 4 is passed over
  EXPECT_NEAR(mean, 0.26, 1e-15);
  const std::map<double, std::vector<TestRun>> none = {{3, {{NAN, 1}}}};
  EXPECT_EQ(best_tuning(none, ct_of, realization_of).first, none.end());
}

// Three members of R1 and one run of R2: the ensemble mean is that of the two realizations,
// (1.2 + 0.6) / 2, not the runs' 1.05; so the tuning whose realizations both give 0.95 wins.
TEST(BestTuning, MembersOfARealizationAreAveragedBeforeTheRealizations) {
  const std::vector<TestRun> a = {{1.0, 1}, {1.2, 1}, {1.4, 1}, {0.6, 2}};
  EXPECT_NEAR(ensemble_mean(a, ct_of, realization_of), 0.9, 1e-15);
  EXPECT_TRUE(std::isnan(ensemble_mean(std::vector<TestRun>{}, ct_of, realization_of)));
  const std::map<double, std::vector<TestRun>> per = {{5, a}, {6, {{0.95, 1}, {0.95, 2}}}};
  const auto [it, mean] = best_tuning(per, ct_of, realization_of);
  ASSERT_NE(it, per.end());
  EXPECT_EQ(it->first, 6.0);
  EXPECT_NEAR(mean, 0.95, 1e-15);
}

// Tunings that cover fewer realizations than the best-covered one are named, with how many of
// how many; members of one realization count once, and a NaN run still names its realization.
TEST(BestTuning, TuningsOfFewerRealizationsAreNamed) {
  const std::map<double, std::vector<TestRun>> per = {{3, {{0.20, 1}}},
                                                      {4, {{0.3, 1}, {0.31, 1}, {0.25, 2}}},
                                                      {5, {{0.25, 1}, {0.27, 2}, {0.26, 3}}},
                                                      {6, {{0.27, 1}, {0.25, 3}}}};
  EXPECT_EQ(realization_count(per.at(4), realization_of), 2);
  EXPECT_EQ(fewer_realizations(per, realization_of),
            "3 (1 of 3 realizations), 4 (2 of 3), 6 (2 of 3)");
  const std::map<double, std::vector<TestRun>> even = {{3, {{0.2, 1}, {0.3, 2}}},
                                                       {5, {{0.2, 2}, {NAN, 1}}}};
  EXPECT_EQ(fewer_realizations(even, realization_of), "");
}

// A study whose f 3 lost its R2: the peak table's page says the peak search compares a
// one-realization mean with a two-realization one.
TEST(ValidationSection, APeakAmongUnevenTuningsIsFlagged) {
  const fs::path d = fake_study("wap_validation_uneven", 256, 1.0);
  std::ifstream in(d / "summary.csv");
  std::string line, csv;
  while (std::getline(in, line))
    if (line.rfind("SS2_bimodal_f3_R2,", 0) != 0)
      csv += line + "\n";
  in.close();
  write(d / "summary.csv", csv);
  const StudyStanding s = read_study_standing(d);
  ASSERT_EQ(s.peaks.size(), 1u);
  EXPECT_EQ(s.peaks[0].fewer, "3 (1 of 2 realizations)");
  const ValidationSection v = validation_section(s, {}, {});
  EXPECT_NE(v.html_before_figure.find("unlike ensembles: O-grid 256 round x 253 across, "
                                      "upwind3 flux, SS2: f_theta/f_eff = 3 (1 of 2 "
                                      "realizations)."),
            std::string::npos)
      << v.html_before_figure;
  fs::remove_all(d);
}

// SS3 f6: R1 run as three members (initial angles 0, 1e-6, -1e-6), R2 once. The peak is the
// mean of the realizations, R1's members averaged first; the members' spread gets a row.
TEST(ValidationSection, PerturbedMembersAreAveragedAndTheirSpreadShown) {
  const fs::path d = fs::temp_directory_path() / "wap_validation_members";
  fs::remove_all(d);
  std::string csv = "case,sea_state,forcing,lambda_E,St_w,f_eff,f_ratio,K,realization,"
                    "initial_angle,CT_mean,theta0,n_cycles,status,reason\n";
  const struct {
    const char* id;
    double angle, ct, th;
    int r;
  } runs[] = {{"SS3_bimodal_f6_R1", 0, 0.96, 0.62, 1},
              {"SS3_bimodal_f6_R1_theta1e-6", 1e-6, 1.08, 0.71, 1},
              {"SS3_bimodal_f6_R1_theta-1e-6", -1e-6, 1.02, 0.65, 1},
              {"SS3_bimodal_f6_R2", 0, 0.90, 0.60, 2}};
  for (const auto& r : runs) {
    std::ostringstream row;
    row << r.id << ",SS3,bimodal,0.25,0.437,0.146,6,1," << r.r << "," << r.angle << "," << r.ct
        << "," << r.th << ",1,finished,\n";
    csv += row.str();
    write(d / "runs" / r.id / "metrics.json",
          nlohmann::json{{"solver", "ogrid"}, {"nx", 256}, {"ny", 253}}.dump());
  }
  write(d / "summary.csv", csv);
  const StudyStanding s = read_study_standing(d);
  ASSERT_EQ(s.peaks.size(), 1u);
  EXPECT_EQ(s.peaks[0].realizations, 2);
  EXPECT_EQ(s.peaks[0].runs, 4);
  EXPECT_NEAR(s.peaks[0].CT, (1.02 + 0.90) / 2, 1e-12);     // not the runs' mean, 0.99
  EXPECT_NEAR(s.peaks[0].theta0, (0.66 + 0.60) / 2, 1e-12); // R1's members: 0.66
  EXPECT_DOUBLE_EQ(s.peaks[0].CT_min, 0.90);
  EXPECT_DOUBLE_EQ(s.peaks[0].CT_max, 1.08);
  ASSERT_EQ(s.members.size(), 1u); // R2 has one member: no spread
  const MemberSpread& m = s.members[0];
  EXPECT_EQ(m.realization, 1);
  EXPECT_EQ(m.members, 3);
  EXPECT_NEAR(m.CT_mean, 1.02, 1e-12);
  EXPECT_NEAR(m.CT_std, 0.06, 1e-12); // deviations -0.06, +0.06, 0: sqrt(0.0072 / 2)
  EXPECT_DOUBLE_EQ(m.theta0_min, 0.62);
  EXPECT_DOUBLE_EQ(m.theta0_max, 0.71);
  const ValidationSection v = validation_section(s, {}, {});
  for (const char* want : {"Perturbed members", "2 R, 4 runs", "5.9 %", "<td>R1</td><td>3</td>"})
    EXPECT_NE(v.html_before_figure.find(want), std::string::npos) << want;
  fs::remove_all(d);
}

// A realization cell that is missing or malformed reads as the fallback, never as a cast of
// NaN or of a huge double to int (undefined).
TEST(ReportTables, IntegerCellsFallBackWhenMalformed) {
  const std::map<std::string, std::string> row = {
      {"realization", "3"}, {"empty", ""}, {"text", "R2"}, {"huge", "1e300"}};
  EXPECT_EQ(integer(row, "realization"), 3);
  EXPECT_EQ(integer(row, "empty"), 0);
  EXPECT_EQ(integer(row, "text"), 0);
  EXPECT_EQ(integer(row, "huge", -1), -1);
  EXPECT_EQ(integer(row, "absent", 7), 7);
}
