#include "run_facts.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace wap::report;

// A run from rest shows its wall time alone; a resumed one is marked, and the table's note says
// where its last part began, because its metrics hold that part's clock only (f8 R2 of the SS2
// tuning study: 421.6 s for the last 361 813 of 865 813 steps).
TEST(RunFacts, AResumedRunsWallTimeIsMarkedWithWhereItsLastPartBegan) {
  const auto from_rest = nlohmann::json::parse(
      R"({"performance": {"wall_s": 1207.4, "steps_at_start": 0}, "steps": 788167})");
  EXPECT_EQ(wall_time_cell(from_rest, resumed_at_step(from_rest)), "1207");
  EXPECT_EQ(resumed_at_step(from_rest), 0);
  const auto resumed = nlohmann::json::parse(
      R"({"performance": {"wall_s": 421.581, "steps_at_start": 504000}, "steps": 865813})");
  EXPECT_EQ(wall_time_cell(resumed, resumed_at_step(resumed)), "421.6 †");
  EXPECT_EQ(resumed_at_step(resumed), 504000);
  // metrics written before the key existed: an O-grid run's timed_steps are this session's
  // steps, a Cartesian run's are fluid solves (no reading)
  const auto old_ogrid = nlohmann::json::parse(
      R"({"solver": "ogrid", "steps": 865813,
          "performance": {"wall_s": 421.581, "timed_steps": 361813}})");
  EXPECT_EQ(resumed_at_step(old_ogrid), 504000);
  EXPECT_EQ(wall_time_cell(old_ogrid, resumed_at_step(old_ogrid)), "421.6 †");
  const auto old_cartesian = nlohmann::json::parse(
      R"({"solver": "cartesian", "steps": 1000,
          "performance": {"wall_s": 50.0, "timed_steps": 400}})");
  EXPECT_EQ(resumed_at_step(old_cartesian), 0);
  EXPECT_EQ(wall_time_cell(old_cartesian, resumed_at_step(old_cartesian)), "50");
  // and a run with no performance block
  const auto bare = nlohmann::json::parse(R"({"steps": 10})");
  EXPECT_EQ(wall_time_cell(bare, resumed_at_step(bare)), "–");
  EXPECT_EQ(resumed_at_step(bare), 0);
}

TEST(RunFacts, TheOGridsSpacingIsMarkedAsItsWallSpacingInXi) {
  EXPECT_EQ(spacing_cell(nlohmann::json::parse(R"({"solver": "ogrid", "dx": 0.001})")), "ξ 0.001");
  EXPECT_EQ(spacing_cell(nlohmann::json::parse(R"({"solver": "cartesian", "dx": 0.0125})")),
            "0.0125");
  EXPECT_EQ(spacing_cell(nlohmann::json::parse(R"({"dx": 0.025})")), "0.025");
  EXPECT_EQ(spacing_cell(nlohmann::json::parse(R"({"solver": "ogrid"})")), "–");
}
