// `wap sample`'s core: an O-grid run's flow at lab points from its checkpoint. The velocity is
// the body's own on the wall (no slip: this checks the rotation back to the lab frame, with the
// body turning), the free stream far away, flagged inside the body and beyond the far field;
// the points file is read by its header, and bad files are refused with the file and line.
#include "case_config.h"
#include "error.h"
#include "flow_samples.h"
#include "run.h"
#include "run_test_cases.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <string>
#include <vector>

using namespace wap;
namespace fs = std::filesystem;

namespace {
fs::path sampled_run() {
  const fs::path d = wap::test::scratch_dir("wap_flow_samples");
  CaseConfig c = parse_case(wap::test::kOGridCase, "samples.toml");
  c.flow->fields_every = 0.0;
  EXPECT_EQ(run_prescribed(c, d / "run"), 0);
  return d;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}
} // namespace

TEST(FlowSamples, WallFarFieldInsideAndBeyond) {
  const fs::path d = sampled_run();
  // The body at t_end, from a first sample (any point): the pose the run's flow holds.
  const RunSamples probe = sample_run(d / "run", {{0.0, 0.0}});
  const Pose& q = probe.pose;
  ASSERT_GT(std::abs(q.omega), 0.05) << "the test needs the body turning at t_end";
  // Points 1e-7 C off the wall along its normal (ellipse 0.5 x 0.06, centre 0.25 behind the
  // pivot at 0.25: kOGridCase), every 30 degrees of the elliptic angle.
  std::vector<Vec2> wall;
  for (int k = 0; k < 12; ++k) {
    const double e = k * std::numbers::pi / 6, a = 0.5 + 1e-7, b = 0.06 + 1e-7;
    wall.push_back(q.to_lab({0.25 + a * std::cos(e), b * std::sin(e)}));
  }
  const RunSamples s = sample_run(d / "run", wall);
  EXPECT_DOUBLE_EQ(s.time, probe.time);
  for (const FlowSample& p : s.samples) {
    ASSERT_TRUE(p.in_flow) << p.point.x << ", " << p.point.y;
    const Vec2 rigid = q.velocity_at(p.point);
    EXPECT_NEAR(p.velocity.x, rigid.x, 2e-3) << p.point.x << ", " << p.point.y;
    EXPECT_NEAR(p.velocity.y, rigid.y, 2e-3) << p.point.x << ", " << p.point.y;
  }
  // The same places given in the body frame: the same samples.
  std::vector<Vec2> body_points;
  for (const Vec2& p : wall)
    body_points.push_back(q.to_body(p));
  const RunSamples b = sample_run(d / "run", body_points, PointFrame::body);
  for (std::size_t k = 0; k < wall.size(); ++k) {
    EXPECT_NEAR(b.samples[k].velocity.x, s.samples[k].velocity.x, 1e-9);
    EXPECT_NEAR(b.samples[k].velocity.y, s.samples[k].velocity.y, 1e-9);
    EXPECT_NEAR(b.samples[k].vorticity, s.samples[k].vorticity, 1e-6);
  }
  // Far upstream (the far field at 8 C): the free stream, (1, 0).
  const Vec2 centre = q.to_lab({0.25, 0.0});
  const RunSamples far = sample_run(d / "run", {{-6.0, 0.5}, centre, {40.0, 0.0}});
  EXPECT_TRUE(far.samples[0].in_flow);
  EXPECT_NEAR(far.samples[0].velocity.x, 1.0, 0.02);
  EXPECT_NEAR(far.samples[0].velocity.y, 0.0, 0.02);
  // Inside the body: flagged, the body's velocity; beyond the far field: the free stream.
  EXPECT_FALSE(far.samples[1].in_flow);
  EXPECT_NEAR(far.samples[1].velocity.x, q.velocity_at(centre).x, 1e-12);
  EXPECT_NEAR(far.samples[1].velocity.y, q.velocity_at(centre).y, 1e-12);
  EXPECT_FALSE(far.samples[2].in_flow);
  EXPECT_EQ(far.samples[2].velocity.x, 1.0);
  EXPECT_EQ(far.samples[2].vorticity, 0.0);
  fs::remove_all(d);
}

TEST(FlowSamples, PointsFileByHeaderAndClearErrors) {
  const fs::path d = wap::test::scratch_dir("wap_flow_points");
  fs::create_directories(d);
  write(d / "ok.csv", "# cell centres\nid,y,x\n0,0.5,1.5\n1,-2,3e-1\n");
  const std::vector<Vec2> p = read_points_csv(d / "ok.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].x, 1.5);
  EXPECT_EQ(p[0].y, 0.5);
  EXPECT_EQ(p[1].x, 0.3);
  auto message = [&](const std::string& name, const std::string& text) {
    if (!text.empty())
      write(d / name, text);
    try {
      read_points_csv(d / name);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message("nox.csv", "a,y\n1,2\n").find("nox.csv:1: the header must name columns x and y"),
      std::string::npos);
  EXPECT_NE(message("nan.csv", "x,y\n1,2\n1,abc\n").find("nan.csv:3: x and y must be finite"),
            std::string::npos);
  EXPECT_NE(message("short.csv", "x,y\n1\n").find("short.csv:2:"), std::string::npos);
  EXPECT_NE(message("empty.csv", "# nothing\nx,y\n").find("empty.csv: no points"),
            std::string::npos);
  EXPECT_NE(message("missing.csv", "").find("missing.csv: cannot be read"), std::string::npos);
  fs::remove_all(d);
}
