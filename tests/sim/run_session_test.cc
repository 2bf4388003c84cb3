// `hmp run` in one process (sim/run_session.h): sequential and interleaved planning and execution
// on the flat world, replanning after a segment that fails with the robot standing, a fallen
// robot that is never replanned, and bad queries. Unpaced (pace 0): the physics waits for the
// planner instead of running against the wall clock, so every run here is bounded by planner
// expansions and simulated time and its trajectory does not depend on the machine's speed.

#include "sim/run_session.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "planner/adaptive/adaptive_planner.h"
#include "sim/plan_query.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

RunOptions FlatRun(bool interleave) {
  RunOptions o;
  o.world = test::SourcePath("worlds/flat.xml");
  o.source_dir = test::SourcePath("");
  o.query.goal_name = "goal_ahead";
  o.planner.max_expansions = 400000;
  o.planner.time_limit = 1e9;  // bounded by expansions
  o.interleave = interleave;
  o.pace = 0.0;
  return o;
}

TEST(RunSession, SequentialFlatPlansAndExecutes) {
  const RunResult r = RunPlanAndExecute(FlatRun(false));
  ASSERT_TRUE(r.execution.has_value()) << r.reason << ": " << r.message;
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.mode, "sequential");
  EXPECT_GT(r.planner_time, 0.0);
  // The robot moves only after the whole path was planned and tracked.
  EXPECT_GE(r.time_to_first_motion, r.planner_time);
  EXPECT_GE(r.total_time, r.time_to_first_motion);
  EXPECT_TRUE(r.replans.empty());
  EXPECT_FALSE(r.execution->fallen);
}

TEST(RunSession, InterleavedFlatHasTheSameOutcomeAndTrajectory) {
  const RunResult seq = RunPlanAndExecute(FlatRun(false));
  const RunResult inter = RunPlanAndExecute(FlatRun(true));
  ASSERT_TRUE(seq.execution && inter.execution);
  EXPECT_EQ(inter.mode, "interleaved");
  EXPECT_EQ(inter.success, seq.success) << inter.reason << ": " << inter.message;
  EXPECT_TRUE(inter.success);
  // Unpaced, the physics never runs ahead of the planner: the same path executes the same way.
  EXPECT_EQ(inter.execution->trajectory_hash, seq.execution->trajectory_hash);
  ASSERT_FALSE(inter.handover_times.empty());
  // The robot starts once the first tracked prefix is there, not after the whole plan. (Which of
  // the two wall-clock figures is smaller is measured in the README, not asserted here: on the
  // flat world the whole track is one walking segment, and the clock is shared with other work.)
  EXPECT_GE(inter.time_to_first_motion, inter.handover_times.front());
  EXPECT_LE(inter.handover_times.front(), inter.planner_time + 1e-9);
}

TEST(RunSession, FallenRobotIsAFailureNeverReplanned) {
  RunOptions o = FlatRun(false);
  o.replan = 3;
  Push push;
  push.time = 10.0;
  push.force = Eigen::Vector3d(0, 1000, 0);
  push.duration = 0.3;
  o.execute.pushes = {push};
  const RunResult r = RunPlanAndExecute(o);
  ASSERT_TRUE(r.execution.has_value());
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.execution->fallen);
  EXPECT_EQ(r.reason, "fell");
  EXPECT_TRUE(r.replans.empty());
}

TEST(RunSession, UnknownGoalIsBadInput) {
  RunOptions o = FlatRun(true);
  o.query.goal_name = "goal_nowhere";
  const RunResult r = RunPlanAndExecute(o);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.reason, "invalid_goal");
  EXPECT_NE(r.message.find("goal_nowhere"), std::string::npos) << r.message;
  EXPECT_FALSE(r.execution.has_value());  // nothing moved
}

TEST(RunSession, StartInCollisionIsBadInput) {
  for (const bool interleave : {false, true}) {
    RunOptions o = FlatRun(interleave);
    o.world = test::SourcePath("worlds/crawl.xml");
    o.query.goal_name = "goal_exit";
    o.query.x = 2.25;  // inside the passage's left wall
    o.query.y = 0.9;
    const RunResult r = RunPlanAndExecute(o);
    EXPECT_EQ(r.exit_code, 2) << r.message;
    EXPECT_EQ(r.reason, "invalid_start");
    EXPECT_FALSE(r.execution.has_value());
  }
}

// A feed that first hands the robot a deliberately wrong continuation of its walk (the rest of
// the footsteps moved 0.15 m sideways, beyond the walking controller's 0.10 m re-anchoring bound),
// once the robot has run out of path; then, when the harness reports the refused segment, plans
// for real from the stance it measured.
class PerturbedContinuation : public PathFeed {
 public:
  PerturbedContinuation(const PlanningWorld& world, planner::PlanQuery query,
                        planner::Segment wrong)
      : world_(world), query_(std::move(query)), wrong_(std::move(wrong)) {}

  FeedUpdate Poll() override {
    FeedUpdate u;
    if (waited_ && wrong_) {
      u.pieces.push_back(*wrong_);
      wrong_.reset();
    }
    if (replanned_) {
      u.replacement = std::move(*replanned_);
      replanned_.reset();
    }
    u.more_coming = wrong_.has_value();
    return u;
  }
  void Wait(double) override { waited_ = true; }
  bool Replan(const ReplanRequest& request) override {
    requests.push_back(request);
    if (requests.size() > 1) return false;
    planner::PlanQuery q = query_;
    q.x = request.x;
    q.y = request.y;
    q.yaw = request.yaw;
    q.start_soles = request.soles;
    planner::PlannerOptions options;
    options.phase = planner::PlanPhase::kFull;
    options.max_expansions = 400000;
    options.time_limit = 1e9;
    const planner::PlanResult plan = planner::Plan(world_.world, world_.robot.get(), q, options);
    if (!plan.ok()) return false;
    replanned_ = plan.path;
    return true;
  }

  std::vector<ReplanRequest> requests;

 private:
  const PlanningWorld& world_;
  planner::PlanQuery query_;
  std::optional<planner::Segment> wrong_;
  bool waited_ = false;
  std::optional<planner::HybridPath> replanned_;
};

TEST(RunSession, SegmentRefusedWhileStandingIsReplannedFromTheMeasuredStance) {
  const PlanningWorld world =
      LoadPlanningWorld(test::SourcePath("worlds/flat.xml"), test::SourcePath(""));
  planner::PlanQuery query;
  query.goal_name = "goal_ahead";
  planner::PlannerOptions options;
  options.phase = planner::PlanPhase::kFull;
  options.max_expansions = 400000;
  options.time_limit = 1e9;
  const planner::PlanResult plan = planner::Plan(world.world, world.robot.get(), query, options);
  ASSERT_TRUE(plan.ok()) << plan.message;
  ASSERT_EQ(plan.path.segments.size(), 1u);
  const auto& steps = plan.path.segments[0].As<planner::FootstepWaypoint>();
  ASSERT_GT(steps.size(), 8u);
  const std::size_t cut = 5;
  planner::HybridPath first = plan.path;
  first.segments[0] = planner::Segment(
      std::vector<planner::FootstepWaypoint>(steps.begin(), steps.begin() + cut), true);
  std::vector<planner::FootstepWaypoint> rest(steps.begin() + cut, steps.end());
  for (planner::FootstepWaypoint& w : rest) {
    w.left.y += 0.15;
    w.right.y += 0.15;
  }
  PerturbedContinuation feed(world, query, planner::Segment(rest, true));

  ExecuteOptions o;
  o.world = test::SourcePath("worlds/flat.xml");
  o.source_dir = test::SourcePath("");
  o.path = first;
  o.feed = &feed;
  const ExecuteResult r = RunExecute(o);
  ASSERT_EQ(feed.requests.size(), 1u) << r.reason << ": " << r.message;
  EXPECT_EQ(feed.requests[0].representation, "biped");
  EXPECT_EQ(feed.requests[0].reason, "waypoint_unreachable") << feed.requests[0].message;
  // The replan starts where the robot measurably stands: at the end of the first five steps.
  const planner::FootstepWaypoint& end = steps[cut - 1];
  const double mid_x = 0.5 * (end.left.x + end.right.x), mid_y = 0.5 * (end.left.y + end.right.y);
  EXPECT_NEAR(feed.requests[0].x, mid_x, 0.05);
  EXPECT_NEAR(feed.requests[0].y, mid_y, 0.05);
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  EXPECT_FALSE(r.fallen);
  EXPECT_GT(r.idle_wall_time, 0.0);  // it waited for the continuation
  EXPECT_EQ(r.pieces_appended, 1);
  // Reports of the first path (the walk and the refused piece), then of the replanned one.
  ASSERT_GE(r.segments.size(), 3u);
  EXPECT_EQ(r.segments[1].reason, "waypoint_unreachable");
  EXPECT_EQ(r.segments.back().status, controllers::ControllerStatus::kSucceeded);
}

}  // namespace
}  // namespace hmp::sim
