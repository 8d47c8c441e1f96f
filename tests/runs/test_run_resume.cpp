// Prescribed-motion runs (run_prescribed) stop on request with a checkpoint and resume from it
// to the same bytes as a run that was never stopped, on both solvers.
#include "case_config.h"
#include "error.h"
#include "file_text.h"
#include "run.h"
#include "run_test_cases.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace wap;
using wap::test::kOGridCase;
using wap::test::scratch_dir;
using wap::test::slurp;
namespace fs = std::filesystem;

namespace {

// The Cartesian grid with a control volume, whose dM/dt needs the box's momentum at the
// steps before the checkpoint.
const char* kCartesianCase = R"(
name = "resume_cartesian"
[flow]
re = 200
[domain]
x_min = -3.0
x_max = 6.0
y_min = -3.0
y_max = 3.0
[grid]
dx = 0.08
stretch = 1.1
box_x_min = -1.0
box_x_max = 2.0
box_y_min = -1.0
box_y_max = 1.0
[body]
shape = "ellipse"
thickness = 0.2
[motion]
kind = "harmonic"
y_amp = 0.2
y_freq = 0.5
[time]
t_end = 1.0
cfl = 0.4
[output]
every = 2
average_from = 0.2
checkpoint_every = 7
fields_every = 0.25
[control_volume]
x_min = -0.8
x_max = 1.8
y_min = -0.8
y_max = 0.8
)";

nlohmann::json results(const fs::path& dir) {
  nlohmann::json m = nlohmann::json::parse(slurp(dir / "metrics.json"));
  for (const char* timing :
       {"wall_s", "timed_steps", "ns_per_cell_step", "threads", "substeps_per_step"})
    m.erase(timing); // this session's work, by nature different
  m["pressure"].erase("iterations_per_step");
  return m;
}

void expect_resume_is_byte_identical(const char* text, int stop_at_poll) {
  const CaseConfig c = parse_case(text, "resume.toml");
  const fs::path base = scratch_dir("wap_prescribed_resume");
  ASSERT_EQ(run_prescribed(c, base / "whole"), 0);

  PrescribedControl stop;
  int polls = 0;
  stop.stop_requested = [&] { return ++polls == stop_at_poll; }; // between checkpoints
  ASSERT_EQ(run_prescribed(c, base / "split", stop), 4);
  EXPECT_TRUE(fs::exists(base / "split/checkpoint/state.bin"));
  EXPECT_FALSE(fs::exists(base / "split/metrics.json")); // a stopped run does not look finished
  PrescribedControl resume;
  resume.resume = true;
  ASSERT_EQ(run_prescribed(c, base / "split", resume), 0);

  for (const char* file : {"timeseries.csv", "case.toml", "fields.pvd", "body.pvd"})
    EXPECT_EQ(slurp(base / "whole" / file), slurp(base / "split" / file)) << file;
  int fields = 0;
  for (const auto& e : fs::directory_iterator(base / "whole/fields")) {
    EXPECT_EQ(slurp(e.path()), slurp(base / "split/fields" / e.path().filename()))
        << e.path().filename();
    ++fields;
  }
  EXPECT_GE(fields, 4);
  const nlohmann::json m = results(base / "whole");
  EXPECT_EQ(m, results(base / "split"));
  EXPECT_EQ(m["status"], "finished");
  EXPECT_GT(m["steps"].get<int>(), 2 * stop_at_poll);
  // The resumed session times only its own steps.
  const nlohmann::json split = nlohmann::json::parse(slurp(base / "split/metrics.json"));
  EXPECT_EQ(split["timed_steps"].get<int>(), m["steps"].get<int>() - (stop_at_poll - 1));
  fs::remove_all(base);
}
} // namespace

TEST(PrescribedRun, OGridResumeAfterAStopIsByteIdentical) {
  expect_resume_is_byte_identical(kOGridCase, 101);
}

TEST(PrescribedRun, CartesianResumeWithAControlVolumeIsByteIdentical) {
  expect_resume_is_byte_identical(kCartesianCase, 20);
}

TEST(PrescribedRun, ResumeRefusesADifferentCaseOrAMissingCheckpoint) {
  const CaseConfig c = parse_case(kOGridCase, "resume.toml");
  const fs::path dir = scratch_dir("wap_prescribed_refuse");
  PrescribedControl stop;
  stop.stop_requested = [] { return true; };
  ASSERT_EQ(run_prescribed(c, dir, stop), 4);
  CaseConfig other = c;
  other.flow->y_amp = 0.4;
  PrescribedControl resume;
  resume.resume = true;
  EXPECT_THROW(run_prescribed(other, dir, resume), InputError);
  fs::remove(dir / "checkpoint/state.bin");
  try {
    run_prescribed(c, dir, resume);
    ADD_FAILURE() << "resumed without a checkpoint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("state.bin does not exist"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

// metrics.json's substeps_per_step says what a step cost: the O-grid splits a step where its
// CFL number would pass its target, so a step twice as long is split about twice as often; the
// Cartesian solver never splits.
TEST(PrescribedRun, MetricsCountTheOGridsSubsteps) {
  const fs::path dir = scratch_dir("wap_prescribed_substeps");
  auto substeps = [&](const char* text, double dt, const std::string& name) {
    CaseConfig c = parse_case(text, "substeps.toml");
    c.flow->dt = dt;
    c.flow->fields_every = 0.0;
    EXPECT_EQ(run_prescribed(c, dir / name), 0);
    return nlohmann::json::parse(slurp(dir / name / "metrics.json"))["substeps_per_step"]
        .get<double>();
  };
  const double one = substeps(kOGridCase, 2e-3, "ogrid_dt"),
               two = substeps(kOGridCase, 4e-3, "ogrid_2dt");
  EXPECT_GT(one, 1.5);
  EXPECT_GT(two / one, 1.6);
  EXPECT_LT(two / one, 2.4);
  EXPECT_EQ(substeps(kCartesianCase, 0.0, "cartesian"), 1.0);
  fs::remove_all(dir);
}
