// Phase 1 in the experiment's world (needs MuJoCo to compile worlds/facility.xml). Bounded by
// expansions, not wall time, so results do not depend on the machine.

#include <gtest/gtest.h>

#include <algorithm>

#include "planner/adaptive/adaptive_planner.h"
#include "sim/plan_query.h"
#include "tests/support/test_paths.h"

namespace hmp {
namespace {

using planner::PlanStatus;

class PlanFacility : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new sim::PlanningWorld(
        sim::LoadPlanningWorld(test::SourcePath("worlds/facility.xml"), test::SourcePath("")));
    planner_ = new planner::AdaptivePlanner(world_->world, world_->robot.get());
  }
  static void TearDownTestSuite() {
    delete planner_;
    delete world_;
  }
  static planner::PlanResult Run(double x, double y, double yaw, const std::string& goal) {
    planner::PlanQuery q;
    q.x = x, q.y = y, q.yaw = yaw, q.goal_name = goal;
    planner::PlannerOptions o;
    o.time_limit = 1e9;
    o.max_expansions = 400000;
    return planner_->Plan(q, o);
  }
  static sim::PlanningWorld* world_;
  static planner::AdaptivePlanner* planner_;
};
sim::PlanningWorld* PlanFacility::world_ = nullptr;
planner::AdaptivePlanner* PlanFacility::planner_ = nullptr;

TEST_F(PlanFacility, GroundStartReachesTopThroughStairsAndLadder) {
  const auto r = Run(5.5, -2.1, 0.0, "goal_top");
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_EQ(r.modes, (std::vector<std::string>{"biped", "ladder", "biped"}));
  bool on_tread = false, stair_segment = false;
  for (const auto& s : r.path.segments) {
    if (s.representation() != planner::Representation::kBiped) continue;
    if (!s.executable) stair_segment = true;
    for (const auto& w : s.As<planner::FootstepWaypoint>()) {
      for (const auto& f : {w.left, w.right}) {
        if (f.z > 0.1 && f.z < 0.9 && f.x > 6.0 && f.x < 7.5) on_tread = true;
      }
    }
  }
  EXPECT_TRUE(on_tread);
  EXPECT_TRUE(stair_segment);  // stair steps are marked not directly executable
  const auto& last = r.path.segments.back().As<planner::FootstepWaypoint>().back();
  EXPECT_NEAR(last.left.z, 2.8, 1e-6);
  EXPECT_TRUE(planner::ValidatePath(r.path).ok());
}

TEST_F(PlanFacility, StartInCrawlBandBeginsByCrawling) {
  const auto r = Run(4.5, 0.0, 0.0, "goal_mid");
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  ASSERT_GE(r.modes.size(), 3u);
  EXPECT_EQ(r.modes[0], "biped");  // the standing start (and its squared stance)
  EXPECT_EQ(r.modes[1], "crawl");
  EXPECT_LE(r.path.segments[0].size(), 2u);
  EXPECT_EQ(r.modes.back(), "biped");
}

TEST_F(PlanFacility, WestStartCrawlsTheBandThenClimbs) {
  const auto r = Run(0.5, 0.0, 0.0, "goal_top");
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_EQ(r.modes, (std::vector<std::string>{"biped", "crawl", "biped", "ladder", "biped"}));
}

TEST_F(PlanFacility, InvalidStartAndGoal) {
  auto r = Run(-3.0, 0.0, 0.0, "goal_mid");  // outside the building: off every support
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
  EXPECT_NE(r.message.find("start"), std::string::npos);
  r = Run(-1.1, 0.0, 0.0, "goal_mid");  // inside the west wall
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart) << r.message;
  r = Run(0.0, 0.0, 0.0, "goal_nowhere");
  EXPECT_EQ(r.status, PlanStatus::kInvalidGoal);
  EXPECT_NE(r.message.find("goal_top"), std::string::npos);  // names the goals that exist
  EXPECT_EQ(planner::ExitCode(r.status), 2);
}

}  // namespace
}  // namespace hmp
