// Planner-made walks, not only fixtures: the phase-1 planner (the call behind `hmp plan`) plans
// flat walks to goals in every direction on worlds/flat.xml, turn-arounds included (the robot
// starts facing +x, so (-1, 0) turns through the +-pi seam), and `hmp execute`'s RunExecute runs
// each in physics, judged from the physics state. Two run from perturbed starts (seeded), which
// the walking controller re-anchors on. Bounded by planner expansions and simulated time.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "planner/adaptive/adaptive_planner.h"
#include "sim/execute_run.h"
#include "sim/plan_query.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

constexpr std::int64_t kMaxExpansions = 200000;  // deterministic budget; these take < 5000

struct PlannedWalk {
  double x = 0.0, y = 0.0;  // goal (m), start at the origin facing +x
  std::optional<std::uint64_t> seed;
};

std::ostream& operator<<(std::ostream& out, const PlannedWalk& w) {
  out << "goal (" << w.x << ", " << w.y << ")";
  if (w.seed) out << " seed " << *w.seed;
  return out;
}

const PlanningWorld& FlatWorld() {
  static const PlanningWorld world =
      LoadPlanningWorld(test::SourcePath("worlds/flat.xml"), test::SourcePath(""));
  return world;
}

class PlannedWalkTest : public ::testing::TestWithParam<PlannedWalk> {};

TEST_P(PlannedWalkTest, PlansAndExecutes) {
  const PlannedWalk& walk = GetParam();
  planner::PlanQuery query;
  query.goal_position = Eigen::Vector3d(walk.x, walk.y, 0.0);
  planner::PlannerOptions options;
  options.max_expansions = kMaxExpansions;
  options.time_limit = 1e9;  // bounded by expansions, not wall time
  const planner::PlanResult plan =
      planner::Plan(FlatWorld().world, FlatWorld().robot.get(), query, options);
  ASSERT_TRUE(plan.ok()) << planner::ToString(plan.status) << ": " << plan.message;
  ASSERT_EQ(plan.modes, std::vector<std::string>{"biped"});

  ExecuteOptions o;
  o.world = test::SourcePath("worlds/flat.xml");
  o.path = plan.path;
  o.path->metadata.world_file = "worlds/flat.xml";
  o.source_dir = test::SourcePath("");
  o.seed = walk.seed;
  const ExecuteResult r = RunExecute(o);
  EXPECT_FALSE(r.rejected) << r.reason << ": " << r.message;
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message << " (t=" << r.sim_time << " s)";
  EXPECT_FALSE(r.fallen) << r.fall_reason;
  EXPECT_LE(r.error_to_last_waypoint, o.judge.goal_tolerance);
  // The feet end on the planned last stance in the world (what a full-body motion after the walk
  // is planned from), not only the COM between them: the walking controller's final correction
  // steps (1.5 cm / 2 deg), with room for one landing's error.
  const planner::FootstepWaypoint& last =
      plan.path.segments.back().As<planner::FootstepWaypoint>().back();
  for (int side = 0; side < 2; ++side) {
    const planner::FootPose& planned = side == 0 ? last.left : last.right;
    const Eigen::Vector4d& got = r.final_soles[side];
    EXPECT_LT(std::hypot(got.x() - planned.x, got.y() - planned.y), 0.025) << "sole " << side;
    EXPECT_LT(std::abs(std::remainder(got.w() - planned.yaw, 2 * M_PI)), 0.06) << "sole " << side;
  }
  ::testing::Test::RecordProperty("sim_time_s", std::to_string(r.sim_time));
  ::testing::Test::RecordProperty("error_m", std::to_string(r.error_to_last_waypoint));
}

INSTANTIATE_TEST_SUITE_P(
    FlatGoals, PlannedWalkTest,
    ::testing::Values(PlannedWalk{2.0, 2.0, std::nullopt}, PlannedWalk{3.0, -2.0, std::nullopt},
                      PlannedWalk{-1.0, 0.0, std::nullopt}, PlannedWalk{-2.0, 1.0, std::nullopt},
                      PlannedWalk{-3.0, -3.0, std::nullopt}, PlannedWalk{0.0, -2.0, std::nullopt},
                      // Perturbed starts (x, y +-2 cm, yaw +-3 deg, friction,
                      // gains) that put waypoint 0 more than 5 cm from the
                      // measured pivot sole: refused before re-anchoring.
                      PlannedWalk{-1.0, 0.0, 32u}, PlannedWalk{-2.0, 1.0, 47u}));

// Plans `file` (a world of tests/data/worlds) from the origin to its goal_ahead, bounded by
// expansions, not wall time, and executes the plan in physics when there is one.
struct PlannedRun {
  planner::PlanResult plan;
  ExecuteResult run;
};
PlannedRun PlanAndExecute(const std::string& file, planner::PlannerOptions options) {
  const PlanningWorld world = LoadPlanningWorld(test::SourcePath(file), test::SourcePath(""));
  planner::PlanQuery query;
  query.goal_name = "goal_ahead";
  options.max_expansions = 2000000;
  options.time_limit = options.replan_time_limit = options.tracking.time_limit = 1e9;
  PlannedRun out;
  out.plan = planner::Plan(world.world, world.robot.get(), query, options);
  if (!out.plan.ok()) return out;
  ExecuteOptions o;
  o.world = test::SourcePath(file);
  o.path = out.plan.path;
  o.path->metadata.world_file = file;
  o.source_dir = test::SourcePath("");
  out.run = RunExecute(o);
  return out;
}

// A world not in worlds/ (tests/data/worlds/low_post.xml): a post 0.30 m high on the straight
// line to the goal, under the planner's standing body box. The planned walk used to straddle it
// and a knee hit it (fell, body contact with the post, at 32 s); the legs' check keeps the walk
// round it, and in physics no body comes within 3 cm of it.
TEST(PlannedWalkTest, GoesRoundALowPostWithoutTouchingIt) {
  const PlannedRun p = PlanAndExecute("tests/data/worlds/low_post.xml", {});
  ASSERT_TRUE(p.plan.ok()) << planner::ToString(p.plan.status) << ": " << p.plan.message;
  const ExecuteResult& r = p.run;
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message << " (t=" << r.sim_time << " s)";
  ASSERT_TRUE(r.clearance_obstacle.found());
  EXPECT_EQ(r.clearance_obstacle.world_geom, "post");
  EXPECT_GT(r.clearance_obstacle.distance, 0.03) << r.clearance_obstacle.robot_body;
}

// The plan/track iteration in physics (tests/data/worlds/rail_gap.xml, not in worlds/): two
// handrails at shoulder height 0.54 m apart on the way to the goal. Tracking refuses the first
// phase-1 path (facing the goal, the torso shell meets a rail), the second turns sideways and
// side-steps through; that path executes with every body 3 cm or more from the rails.
TEST(PlannedWalkTest, TurnsSidewaysThroughARailGap) {
  planner::PlannerOptions options;
  options.phase = planner::PlanPhase::kFull;
  const PlannedRun p = PlanAndExecute("tests/data/worlds/rail_gap.xml", options);
  ASSERT_TRUE(p.plan.ok()) << planner::ToString(p.plan.status) << ": " << p.plan.message;
  EXPECT_EQ(p.plan.iterations, 2);
  const ExecuteResult& r = p.run;
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message << " (t=" << r.sim_time << " s)";
  EXPECT_GT(r.clearance_body.distance, 0.03)
      << r.clearance_body.robot_body << " / " << r.clearance_body.world_geom;
}

// Stairs the planner was not tuned on (tests/data/worlds, from tools/worlds/make_stairs_world.py),
// planned with both phases and executed in physics, every body 3 cm or more from the world.
void ExpectStairsPlannedAndExecuted(const std::string& file, int full_body_segments) {
  planner::PlannerOptions options;
  options.phase = planner::PlanPhase::kFull;
  const PlannedRun p = PlanAndExecute(file, options);
  ASSERT_TRUE(p.plan.ok()) << planner::ToString(p.plan.status) << ": " << p.plan.message;
  EXPECT_EQ(std::count(p.plan.modes.begin(), p.plan.modes.end(), "fullbody"), full_body_segments);
  const ExecuteResult& r = p.run;
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message << " (t=" << r.sim_time << " s)";
  EXPECT_GT(r.clearance_body.distance, 0.03)
      << r.clearance_body.robot_body << " / " << r.clearance_body.world_geom;
  // Hands and feet too keep off the obstacles (the rails' posts): planned without the end links'
  // obstacle clearance, a hand swung past a post on the first tread touched it.
  EXPECT_GT(r.clearance_obstacle.distance, 0.03)
      << r.clearance_obstacle.robot_body << " / " << r.clearance_obstacle.world_geom;
}

// Five risers of 0.15 m, treads of 0.35 m: phase 1 steps both feet onto every tread. The stepping
// generator seeded each waypoint's leg IK from the last one, and the bent swing leg twisted
// (hip yaw -0.35..-0.5 rad against the ankle's yaw) until the thighs met on every parameter set:
// tracking_failed. Seeded from the stand posture the knees point where the feet do.
TEST(PlannedWalkTest, ClimbsStairsWithLongTreads) {
  ExpectStairsPlannedAndExecuted("tests/data/worlds/stairs_long_treads.xml", 1);
}

// Building stairs: five risers of 0.18 m on 0.28 m treads, shorter than the foot with its hook
// needs (0.285 m with the nominal heel overhang): no foothold on any tread until the heel could
// overhang a short tread by what it lacks (4.5 cm here).
TEST(PlannedWalkTest, ClimbsStairsWithShortTreads) {
  ExpectStairsPlannedAndExecuted("tests/data/worlds/stairs_short_treads.xml", 1);
}

// Up five risers of 0.15 m, across a landing, down five to the floor beyond, no way round. Going
// down, a foot set with its heel at the riser it came down from put the shin 0.8 cm from that
// riser as the body moved over it (tracking keeps 3 cm): every parameter set failed. Footholds
// keep the lower leg 5 cm clear of a riser behind the heel now.
TEST(PlannedWalkTest, ClimbsUpAndDownAFlight) {
  ExpectStairsPlannedAndExecuted("tests/data/worlds/stairs_up_and_down.xml", 2);
}

}  // namespace
}  // namespace hmp::sim
