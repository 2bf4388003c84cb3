// The experience graph end to end: a stair flight demonstrated on worlds/stairs.xml (planned,
// tracked by the stepping generator and executed in physics: tests/data/demos/stairs_landing.json,
// README "Experience graphs") reused on the facility's stairs, 6 m away: the full-body search
// alone (the stepping generator off) tracks the facility from (0, 0) to goal_mid through the
// graph, and the path executes in physics. About 30 s of wall time.

#include <gtest/gtest.h>

#include <memory>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "sim/plan_query.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

TEST(ExperienceGraphSlow, AStairFlightDemonstratedElsewhereTracksAndExecutesTheFacility) {
  const PlanningWorld stairs =
      LoadPlanningWorld(test::SourcePath("worlds/stairs.xml"), test::SourcePath(""));
  auto graph = std::make_shared<planner::ExperienceGraph>();
  ASSERT_GT(graph->AddDemonstration(
                planner::LoadPathFile(test::SourcePath("tests/data/demos/stairs_landing.json")),
                stairs.world, *stairs.robot, "stairs_landing.json"),
            4);
  const PlanningWorld facility =
      LoadPlanningWorld(test::SourcePath("worlds/facility.xml"), test::SourcePath(""));
  planner::PlanQuery query;
  query.goal_name = "goal_mid";
  planner::PlannerOptions po;
  po.phase = planner::PlanPhase::kFull;
  po.tracking.fullbody_search = true;
  po.tracking.stepping_generator = false;
  po.tracking.experience = graph;
  const planner::PlanResult plan = planner::Plan(facility.world, facility.robot.get(), query, po);
  ASSERT_TRUE(plan.ok()) << plan.message;
  ASSERT_TRUE(plan.tracking.has_value());
  EXPECT_GE(plan.tracking->fullbody_searches, 6) << "one per stair step";
  EXPECT_GT(plan.tracking->experience_edges, 10);

  ExecuteOptions o;
  o.path = plan.path;
  o.world = test::SourcePath("worlds/facility.xml");
  o.source_dir = test::SourcePath("");
  o.seed = 1;
  const ExecuteResult r = RunExecute(o);
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  EXPECT_FALSE(r.fallen) << r.fall_reason;
}

}  // namespace
}  // namespace hmp::sim
