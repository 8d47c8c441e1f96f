// A prescribed O-grid run started from another run's flow (time.start_from): on the same grid
// it continues the source's history, on a finer grid it follows the finer grid's own run from
// rest, it resumes byte for byte, and a source that does not fit is refused with a message.
#include "case_config.h"
#include "error.h"
#include "file_text.h"
#include "run.h"
#include "run_test_cases.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace wap;
using wap::test::kOGridCase;
using wap::test::scratch_dir;
using wap::test::slurp;
namespace fs = std::filesystem;

namespace {

// t -> (CL, CM) of a run's timeseries.csv, t rounded to 1e-9 (rows of two runs on one step).
std::map<long long, std::pair<double, double>> history(const fs::path& run) {
  std::istringstream in(slurp(run / "timeseries.csv"));
  std::string line;
  std::getline(in, line);
  std::map<long long, std::pair<double, double>> h;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      v.push_back(std::stod(cell));
    h[std::llround(v[0] * 1e9)] = {v[8], v[9]};
  }
  return h;
}

// Relative rms difference of CL and of CM between two runs on the times both have in [a, b].
std::pair<double, double> rel_rms(const fs::path& run, const fs::path& ref, double a, double b) {
  const auto h = history(run), r = history(ref);
  double dl = 0, dm = 0, sl = 0, sm = 0;
  int n = 0;
  for (const auto& [t, v] : h) {
    const auto it = r.find(t);
    if (it == r.end() || t < a * 1e9 || t > b * 1e9)
      continue;
    dl += std::pow(v.first - it->second.first, 2);
    dm += std::pow(v.second - it->second.second, 2);
    sl += std::pow(it->second.first, 2);
    sm += std::pow(it->second.second, 2);
    ++n;
  }
  EXPECT_GT(n, 20) << run << " and " << ref << " share too few rows in [" << a << ", " << b << "]";
  return {std::sqrt(dl / sl), std::sqrt(dm / sm)};
}

// The resume tests' O-grid case, a row every step, no field files.
CaseConfig base_case(double t_end) {
  CaseConfig c = parse_case(kOGridCase, "start_from.toml");
  c.flow->t_end = t_end;
  c.flow->every = 1;
  c.flow->checkpoint_every = 50;
  c.flow->fields_every = 0.0;
  return c;
}
} // namespace

TEST(StartFrom, OnTheSameGridItContinuesTheSourcesHistory) {
  const fs::path d = scratch_dir("wap_start_same");
  ASSERT_EQ(run_prescribed(base_case(0.3), d / "source"), 0);
  ASSERT_EQ(run_prescribed(base_case(0.6), d / "whole"), 0);
  CaseConfig c = base_case(0.6);
  c.flow->start_from = (d / "source").string();
  ASSERT_EQ(run_prescribed(c, d / "mapped"), 0);
  EXPECT_NE(slurp(d / "mapped/log.txt").find("started from"), std::string::npos);
  // Its first row is one step after the source's last; only the first (Euler) step differs
  // from the uninterrupted run's AB2 step.
  const auto [cl, cm] = rel_rms(d / "mapped", d / "whole", 0.3, 0.6);
  EXPECT_LT(cl, 1e-3);
  EXPECT_LT(cm, 1e-3);
  const nlohmann::json m = nlohmann::json::parse(slurp(d / "mapped/metrics.json"));
  EXPECT_EQ(m["status"], "finished");
  EXPECT_NEAR(m["t_end"].get<double>(), 0.6, m["dt"].get<double>());
  EXPECT_LT(m["steps"].get<int>(),
            nlohmann::json::parse(slurp(d / "whole/metrics.json"))["steps"].get<int>() / 2 + 2);
  fs::remove_all(d);
}

// The mapped run on a finer grid against that grid's own run from rest: the vorticity the
// coarse grid made in its first half is close enough that the forces agree within a few per
// cent at once, against the coarse grid's own difference from the fine one.
TEST(StartFrom, OnAFinerGridItFollowsThatGridsOwnRun) {
  const fs::path d = scratch_dir("wap_start_finer");
  ASSERT_EQ(run_prescribed(base_case(0.6), d / "coarse"), 0);
  CaseConfig source = base_case(0.3);
  ASSERT_EQ(run_prescribed(source, d / "source"), 0);
  auto finer = [](double t_end) {
    CaseConfig c = base_case(t_end);
    c.flow->ogrid.around = 96;
    c.flow->ogrid.wall_spacing = 2e-3;
    c.flow->ogrid.growth = 1.05;
    return c;
  };
  ASSERT_EQ(run_prescribed(finer(0.6), d / "fine"), 0);
  CaseConfig c = finer(0.6);
  c.flow->start_from = (d / "source").string();
  ASSERT_EQ(run_prescribed(c, d / "mapped"), 0);
  const auto [cl, cm] = rel_rms(d / "mapped", d / "fine", 0.4, 0.6);
  const auto [cl_coarse, cm_coarse] = rel_rms(d / "coarse", d / "fine", 0.4, 0.6);
  EXPECT_LT(cl, 0.02);
  EXPECT_LT(cm, 0.02);
  EXPECT_LT(cl, 0.5 * cl_coarse);
  EXPECT_LT(cm, 0.5 * cm_coarse);
  fs::remove_all(d);
}

TEST(StartFrom, AStartedRunResumesByteForByte) {
  const fs::path d = scratch_dir("wap_start_resume");
  ASSERT_EQ(run_prescribed(base_case(0.3), d / "source"), 0);
  CaseConfig c = base_case(0.6);
  c.flow->start_from = (d / "source").string();
  ASSERT_EQ(run_prescribed(c, d / "whole"), 0);
  PrescribedControl stop;
  int polls = 0;
  stop.stop_requested = [&] { return ++polls == 120; };
  ASSERT_EQ(run_prescribed(c, d / "split", stop), 4);
  PrescribedControl resume;
  resume.resume = true;
  ASSERT_EQ(run_prescribed(c, d / "split", resume), 0);
  EXPECT_EQ(slurp(d / "whole/timeseries.csv"), slurp(d / "split/timeseries.csv"));
  EXPECT_EQ(slurp(d / "whole/case.toml"), slurp(d / "split/case.toml"));
  fs::remove_all(d);
}

TEST(StartFrom, ASourceThatDoesNotFitIsRefusedWithTheReason) {
  const fs::path d = scratch_dir("wap_start_refuse");
  ASSERT_EQ(run_prescribed(base_case(0.3), d / "source"), 0);
  auto refused = [&](CaseConfig c, const std::string& why) {
    if (c.flow->start_from.empty())
      c.flow->start_from = (d / "source").string();
    try {
      run_prescribed(c, d / "target");
      ADD_FAILURE() << "started although " << why;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("time.start_from"), std::string::npos) << msg;
      EXPECT_NE(msg.find(why), std::string::npos) << msg;
    }
    EXPECT_FALSE(fs::exists(d / "target/metrics.json"));
  };
  CaseConfig missing = base_case(0.6);
  missing.flow->start_from = (d / "nowhere").string();
  refused(missing, "not a run directory with a checkpoint");
  CaseConfig thicker = base_case(0.6);
  thicker.flow->thickness = 0.1;
  refused(thicker, "another ellipse");
  CaseConfig moved = base_case(0.6);
  moved.flow->y_amp = 0.31;
  refused(moved, "a different motion");
  refused(base_case(0.3), "not before time.t_end");
  fs::remove_all(d);
}
