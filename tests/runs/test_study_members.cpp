// Perturbed members of a study (study.initial_angles): ids, the angle each case starts from,
// the summary's column, and the reader's errors.
#include "error.h"
#include "study.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

using namespace wap;
namespace fs = std::filesystem;

namespace {
const std::string seas = "[[sea_state]]\nname = 'SS3'\nhs_wind = 3.0\n";
std::string error_of(const std::string& study) {
  try {
    parse_study(study + seas, "members.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(StudyMembers, SuffixIsTheShortestTextOfTheAngle) {
  EXPECT_EQ(member_suffix(0.0), "");
  EXPECT_EQ(member_suffix(-0.0), "");
  EXPECT_EQ(member_suffix(1e-6), "_theta1e-6");
  EXPECT_EQ(member_suffix(-2e-6), "_theta-2e-6");
  EXPECT_EQ(member_suffix(2.5e-7), "_theta2.5e-7");
  EXPECT_EQ(member_suffix(1e-10), "_theta1e-10");
  EXPECT_EQ(member_suffix(0.001), "_theta0.001");
  EXPECT_EQ(member_suffix(0.1), "_theta0.1");
}

// Each (case, angle) is one run; the unperturbed member keeps the id it has without members,
// so adding members to a finished study reuses its runs.
TEST(StudyMembers, EachAngleIsOneCaseStartedThere) {
  const std::string study = "[study]\nf_ratios = [6.0]\nrealizations = [1, 2]\n"
                            "initial_angles = [0.0, 1e-6, -1e-6]\n";
  const std::vector<StudyCase> cases = expand(parse_study(study + seas, "members.toml"));
  ASSERT_EQ(cases.size(), 6u);
  const char* ids[] = {
      "SS3_bimodal_f6_R1", "SS3_bimodal_f6_R1_theta1e-6", "SS3_bimodal_f6_R1_theta-1e-6",
      "SS3_bimodal_f6_R2", "SS3_bimodal_f6_R2_theta1e-6", "SS3_bimodal_f6_R2_theta-1e-6"};
  const double angles[] = {0.0, 1e-6, -1e-6};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    EXPECT_EQ(cases[k].id, ids[k]);
    EXPECT_EQ(cases[k].config.name, ids[k]);
    EXPECT_EQ(cases[k].realization, k < 3 ? 1 : 2);
    EXPECT_EQ(cases[k].initial_angle, angles[k % 3]);
    ASSERT_TRUE(cases[k].config.wap.has_value());
    EXPECT_EQ(cases[k].config.wap->initial_angle, angles[k % 3]);
    EXPECT_EQ(cases[k].config.waves.realization, cases[k].realization); // same sea per member
  }
  const std::vector<StudyCase> plain =
      expand(parse_study("[study]\nf_ratios = [6.0]\n" + seas, "plain.toml"));
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].id, "SS3_bimodal_f6_R1");
  EXPECT_EQ(plain[0].config.wap->initial_angle, 0.0);
}

TEST(StudyMembers, SummaryNamesEachMembersAngle) {
  const fs::path d = fs::temp_directory_path() / "wap_study_members";
  fs::remove_all(d);
  fs::create_directories(d);
  const std::vector<StudyCase> cases = expand(parse_study(
      "[study]\nf_ratios = [6.0]\ninitial_angles = [0, 2e-6]\n" + seas, "members.toml"));
  EXPECT_EQ(write_summary(d, cases), 0);
  std::ifstream in(d / "summary.csv");
  std::string head, first, second;
  std::getline(in, head);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_NE(head.find(",realization,initial_angle,CT_mean,"), std::string::npos) << head;
  EXPECT_EQ(first.rfind("SS3_bimodal_f6_R1,", 0), 0u) << first;
  EXPECT_NE(first.find(",1,0,"), std::string::npos) << first;
  EXPECT_EQ(second.rfind("SS3_bimodal_f6_R1_theta2e-6,", 0), 0u) << second;
  EXPECT_NE(second.find(",1,2e-06,"), std::string::npos) << second;
  EXPECT_NE(second.find(",missing,"), std::string::npos) << second;
  fs::remove_all(d);
}

TEST(StudyMembers, BadAnglesNameTheKeyAndTheRange) {
  const std::string head = "[study]\nf_ratios = [6.0]\n";
  EXPECT_EQ(error_of(head + "initial_angles = [0, 1e-6]\n"), "");
  for (const char* bad : {"initial_angles = []\n", "initial_angles = 0.1\n",
                          "initial_angles = ['a']\n", "initial_angles = [2.0]\n",
                          "initial_angles = [1e-6, 1e-6]\n", "initial_angles = [nan]\n"}) {
    const std::string e = error_of(head + bad);
    EXPECT_NE(e.find("members.toml: study.initial_angles"), std::string::npos) << bad << e;
  }
  EXPECT_NE(error_of(head + "initial_angles = [-1.6]\n").find("[-1.5, 1.5]"), std::string::npos);
  EXPECT_NE(error_of(head + "initial_angles = [0.1, 0.1]\n").find("twice"), std::string::npos);
}
