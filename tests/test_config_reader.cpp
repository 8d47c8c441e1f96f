#include "case_config.h"
#include "config_reader.h"
#include "error.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace wap;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_case(text, "x.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ConfigReader, SuggestsTheNearestKey) {
  const std::string e = error_of("[sea_state]\nhs_wnd = 0.5\n");
  EXPECT_NE(e.find("x.toml:2: sea_state.hs_wnd is not a known key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'hs_wind'"), std::string::npos) << e;
}

TEST(ConfigReader, NamesFileLineKeyAndRange) {
  const std::string e = error_of("name = 'a'\n[sea_state]\n\nhs_wind = -0.5\n");
  EXPECT_NE(e.find("x.toml:4: sea_state.hs_wind = -0.5 is out of range [0, inf)"),
            std::string::npos)
      << e;
  EXPECT_NE(error_of("[sea_state]\ngamma_wind = 0.5\n").find("[1, inf)"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nfp_wind = 0\n").find("(0, inf)"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nhs_wind = 'big'\n").find("must be a number"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nhs_wind = nan\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nhs_wind = inf\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("[waves]\nrealization = 0\n").find("waves.realization"), std::string::npos);
  EXPECT_NE(error_of("[sea_state]\nforcing = 'tri'\n").find("allowed: bimodal"), std::string::npos);
}

TEST(ConfigReader, ReportsTomlSyntaxErrorsWithPosition) {
  const std::string e = error_of("[sea_state\nhs = 1\n");
  EXPECT_EQ(e.rfind("x.toml:1:", 0), 0u) << e;
}

TEST(ConfigReader, ResolvedCaseRoundTrips) {
  CaseConfig c = parse_case("name = 'SS2'\n[sea_state]\nhs_wind = 1.5\n", "x.toml");
  std::ostringstream s;
  s << to_toml(c);
  const CaseConfig d = parse_case(s.str(), "resolved.toml");
  EXPECT_EQ(d.name, "SS2");
  EXPECT_EQ(d.waves.hs_wind, 1.5);
  EXPECT_EQ(d.waves.df, c.waves.df);
  EXPECT_EQ(d.waves.seed, c.waves.seed);
}

TEST(ConfigReader, ShippedSeaStateCasesLoad) {
  const std::filesystem::path dir = std::filesystem::path(WAP_SOURCE_DIR) / "cases";
  for (const char* name : {"ss1a", "ss1b", "ss1c", "ss2", "ss3"}) {
    const CaseConfig c = load_case(dir / (std::string(name) + ".toml"));
    EXPECT_EQ(c.waves.forcing, "bimodal") << name;
    EXPECT_EQ(c.waves.hs_swell, 1.5) << name;
  }
}

TEST(ConfigReader, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(nearest_key("gama_wind", {"gamma_wind", "hs_wind"}), "gamma_wind");
  EXPECT_EQ(nearest_key("zzzzzzzz", {"hs"}), "");
}

TEST(ConfigReader, MotionTableIsReadAgainstTheCaseFolder) {
  const auto dir = std::filesystem::temp_directory_path() / "wap_motion_case";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "path.txt");
    for (int k = 0; k <= 10; ++k)
      f << k << " 0 " << 0.1 * k << " 0\n";
  }
  const std::string flow = "[flow]\nre = 100\n[body]\nshape = 'circle'\n[motion]\nkind = 'table'\n";
  const CaseConfig c =
      parse_case(flow + "file = 'path.txt'\n[time]\nt_end = 10.0\n", (dir / "c.toml").string());
  ASSERT_TRUE(c.flow && c.flow->path);
  EXPECT_NEAR(prescribed_pose(*c.flow, 2.5).position.y, 0.25, 1e-12);
  EXPECT_EQ(c.flow->motion_file, (dir / "path.txt").string()); // resolved, absolute
  std::string e;
  try {
    parse_case(flow + "file = 'path.txt'\n[time]\nt_end = 12.0\n", (dir / "c.toml").string());
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("time.t_end = 12"), std::string::npos) << e;
  EXPECT_NE(e.find("beyond the motion file's last time 10"), std::string::npos) << e;
  EXPECT_NE(error_of(flow).find("motion.file is needed"), std::string::npos) << error_of(flow);
}
