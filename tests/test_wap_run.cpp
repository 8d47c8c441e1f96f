#include "wap_run.h"

#include "error.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace wap;
namespace fs = std::filesystem;

namespace {
const char* kShortCase = R"(
name = "ss2_short"
[sea_state]
hs_wind = 1.5
[waves]
realization = 2
[pitch]
f_ratio = 5.0
[coupling]
scheme = "iterative"
[simulation]
preset = "coarse"
dx = 0.05
ramp_time = 0.5
t_end = 1.5
checkpoint_every = 40
)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json results(const fs::path& dir) {
  nlohmann::json m = nlohmann::json::parse(slurp(dir / "metrics.json"));
  m.erase("performance"); // wall time differs between sessions, by nature
  return m;
}
} // namespace

TEST(WapRun, ResumeAfterAStopIsByteIdentical) {
  const CaseConfig c = parse_case(kShortCase, "short.toml");
  const fs::path base = fs::temp_directory_path() / ("wap_resume_" + std::to_string(::getpid()));
  fs::remove_all(base);
  ASSERT_EQ(run_wap(c, base / "whole", {}), 0);

  RunControl stop;
  int polls = 0;
  stop.stop_requested = [&] { return ++polls == 101; }; // stops between checkpoints
  ASSERT_EQ(run_wap(c, base / "split", stop), 4);
  EXPECT_TRUE(fs::exists(base / "split/checkpoint/state.bin"));
  EXPECT_FALSE(fs::exists(base / "split/metrics.json"));
  RunControl resume;
  resume.resume = true;
  ASSERT_EQ(run_wap(c, base / "split", resume), 0);

  EXPECT_EQ(slurp(base / "whole/timeseries.csv"), slurp(base / "split/timeseries.csv"));
  EXPECT_EQ(results(base / "whole"), results(base / "split"));
  EXPECT_EQ(slurp(base / "whole/case.toml"), slurp(base / "split/case.toml"));
  const nlohmann::json m = results(base / "whole");
  EXPECT_EQ(m["status"], "finished");
  EXPECT_GT(m["steps"].get<int>(), 100);
  fs::remove_all(base);
}

TEST(WapRun, ResumeRefusesADifferentCase) {
  const CaseConfig c = parse_case(kShortCase, "short.toml");
  const fs::path dir = fs::temp_directory_path() / ("wap_refuse_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunControl stop;
  stop.stop_requested = [] { return true; };
  ASSERT_EQ(run_wap(c, dir, stop), 4);
  CaseConfig other = c;
  other.wap->f_ratio = 6.0;
  RunControl resume;
  resume.resume = true;
  EXPECT_THROW(run_wap(other, dir, resume), InputError);
  fs::remove_all(dir);
}
