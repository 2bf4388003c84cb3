// The fall and success judge (sim/fall_detector.h, sim/execution_judge.h) on real executions:
// a pushed robot falls and fails, a path stopped short or aimed at a goal it does not reach
// fails, an unknown goal never succeeds, a crawl turned in place is no fall, and a collapsing
// robot is not "held still".

#include "sim/execution_judge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/path/path_json.h"
#include "planner/reps/crawl_representation.h"
#include "sim/disturbance.h"
#include "sim/execute_run.h"
#include "sim/fall_detector.h"
#include "sim/world_loader.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

planner::HybridPath Fixture(const std::string& name) {
  return planner::LoadPathFile(test::SourcePath("tests/data/paths/" + name + ".json"));
}

ExecuteOptions OptionsFor(const planner::HybridPath& path, const std::string& world) {
  ExecuteOptions o;
  o.path = path;
  o.world = test::SourcePath(world);
  o.source_dir = test::SourcePath("");
  return o;
}

TEST(ExecutionJudgeTest, NominalWalkSucceedsAfterHoldingStill) {
  const ExecuteResult r = RunExecute(OptionsFor(Fixture("walk_3m"), "worlds/flat.xml"));
  EXPECT_TRUE(r.success) << r.reason << " " << r.message;
  EXPECT_GE(r.hold_duration, 1.0);
  EXPECT_FALSE(r.goal_distance.has_value());  // a fixture has no goal
}

TEST(ExecutionJudgeTest, PushedRobotFallsAndFails) {
  ExecuteOptions o = OptionsFor(Fixture("walk_3m"), "worlds/flat.xml");
  o.pushes.push_back(ParsePush("10:0,1000,0:0.3"));  // 300 Ns sideways, mid-walk
  const ExecuteResult r = RunExecute(o);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.fallen);
  EXPECT_EQ(r.reason, controllers::reason::kFell) << r.message;
  EXPECT_GT(r.fall_time, 10.0);
  EXPECT_LT(r.fall_time, 20.0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_EQ(r.ToJson()["pushes"][0]["force"][1], 1000.0);
}

// The last controller keeps balancing while the judge waits for the robot to hold still: a push
// just after the walk ended is absorbed. (With the servo commands frozen at the path's end, as
// before, the body swayed on for the whole settle time: `not_settled`, under 100 N pushes of
// 0.2 s on 5 of 20 walk_3m seeds.)
TEST(ExecutionJudgeTest, PushJustAfterThePathEndedIsAbsorbedByTheLastController) {
  const ExecuteResult nominal = RunExecute(OptionsFor(Fixture("walk_3m"), "worlds/flat.xml"));
  ASSERT_TRUE(nominal.success) << nominal.message;
  ASSERT_FALSE(nominal.segments.empty());
  const double end = nominal.segments.back().end_time;
  ExecuteOptions o = OptionsFor(Fixture("walk_3m"), "worlds/flat.xml");
  o.pushes.push_back(ParsePush(std::to_string(end + 0.3) + ":-150,0,0:0.2"));  // 30 Ns backwards
  const ExecuteResult r = RunExecute(o);
  EXPECT_TRUE(r.success) << r.reason << " " << r.message;
  EXPECT_FALSE(r.fallen);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_GT(r.sim_time, end + 0.5);  // judged after the push
}

TEST(ExecutionJudgeTest, PathStoppedShortByItsBudgetFails) {
  ExecuteOptions o = OptionsFor(Fixture("walk_3m"), "worlds/flat.xml");
  o.max_sim_time = 20.0;  // the walk needs about 60 s
  const ExecuteResult r = RunExecute(o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, controllers::reason::kTimeout) << r.message;
  EXPECT_GT(r.error_to_last_waypoint, 0.5);
}

TEST(ExecutionJudgeTest, PathEndingShortOfItsGoalFails) {
  planner::HybridPath path = Fixture("walk_3m");
  const auto& last = path.segments.back().As<planner::FootstepWaypoint>().back();
  const double end_x = 0.5 * (last.left.x + last.right.x);
  // The planner's record of a goal 1 m beyond where the path ends.
  path.metadata.planner_info["goal"] = {{"position", {end_x + 1.0, 0.0, 0.0}}, {"radius", 0.3}};
  const ExecuteResult r = RunExecute(OptionsFor(path, "worlds/flat.xml"));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "goal_missed") << r.message;
  ASSERT_TRUE(r.goal_distance.has_value());
  EXPECT_NEAR(*r.goal_distance, 1.0, 0.06);
}

TEST(ExecutionJudgeTest, PathReachingItsRecordedGoalSucceeds) {
  planner::HybridPath path = Fixture("walk_3m");
  const auto& last = path.segments.back().As<planner::FootstepWaypoint>().back();
  path.metadata.planner_info["goal"] = {
      {"position", {0.5 * (last.left.x + last.right.x) + 0.2, 0.0, 0.0}}, {"radius", 0.3}};
  const ExecuteResult r = RunExecute(OptionsFor(path, "worlds/flat.xml"));
  EXPECT_TRUE(r.success) << r.reason << " " << r.message;
  ASSERT_TRUE(r.goal_distance.has_value());
  EXPECT_NEAR(*r.goal_distance, 0.2, 0.05);
}

TEST(ExecutionJudgeTest, UnknownGoalNeverSucceeds) {
  planner::HybridPath path = Fixture("walk_3m");
  path.metadata.goal_name = "no_such_goal";
  const ExecuteResult r = RunExecute(OptionsFor(path, "worlds/flat.xml"));
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.fallen);
  EXPECT_EQ(r.reason, "unknown_goal");
  EXPECT_NE(r.message.find("no_such_goal"), std::string::npos) << r.message;
}

// Crawl poses turning in place from the crawl keyframe's pose, 45 degrees a pose.
planner::HybridPath CrawlTurn(double total) {
  planner::HybridPath path = Fixture("crawl_2m");
  const planner::CrawlPose start = path.segments[0].As<planner::CrawlPose>()[0];
  std::vector<planner::CrawlPose> poses;
  const int n = static_cast<int>(std::lround(total / (kPi / 4)));
  for (int k = 0; k <= n; ++k) {
    planner::CrawlPose p = start;
    p.yaw = k * total / n;
    poses.push_back(p);
  }
  path.segments = {planner::Segment(poses, true)};
  return path;
}

class CrawlTurnTest : public ::testing::TestWithParam<double> {};

TEST_P(CrawlTurnTest, HeadingIsNoTilt) {
  const ExecuteResult r = RunExecute(OptionsFor(CrawlTurn(GetParam()), "worlds/flat.xml"));
  EXPECT_TRUE(r.success) << r.reason << " " << r.message;
  EXPECT_FALSE(r.fallen) << r.fall_reason;
  // On all fours the torso's z axis points where the robot heads (its rpy yaw is degenerate).
  planner::RootPose torso;
  torso.roll = r.final_torso_rpy.x();
  torso.pitch = r.final_torso_rpy.y();
  torso.yaw = r.final_torso_rpy.z();
  const Eigen::Vector3d forward = torso.Orientation() * Eigen::Vector3d::UnitZ();
  // Within 3 degrees of the turn (the crawl controller's heading feedback; without it a half
  // turn ended 6 degrees short).
  EXPECT_NEAR(std::remainder(std::atan2(forward.y(), forward.x()) - GetParam(), 2 * kPi), 0.0,
              0.05);
}

INSTANTIATE_TEST_SUITE_P(QuarterAndHalfTurn, CrawlTurnTest, ::testing::Values(kPi / 2, kPi));

// Any sequence of the planner's crawl primitives (10 cm forward or back, 45 degrees either way)
// executes: 14 drawn with a seeded generator from the crawl keyframe's pose on flat ground.
class CrawlSequenceTest : public ::testing::TestWithParam<unsigned> {};

TEST_P(CrawlSequenceTest, RandomPrimitiveSequenceExecutes) {
  planner::HybridPath path = Fixture("crawl_2m");
  planner::CrawlPose pose = path.segments[0].As<planner::CrawlPose>()[0];
  std::vector<planner::CrawlPose> poses = {pose};
  const auto& primitives = planner::CrawlRepresentation::Primitives();
  std::mt19937 rng(GetParam());
  std::uniform_int_distribution<std::size_t> pick(0, primitives.size() - 1);
  for (int i = 0; i < 14; ++i) {
    const planner::CrawlPrimitive& p = primitives[pick(rng)];
    pose.yaw += p.turn_bins * 5.0 * kPi / 180.0;
    pose.x += p.forward * std::cos(pose.yaw);
    pose.y += p.forward * std::sin(pose.yaw);
    poses.push_back(pose);
  }
  path.segments = {planner::Segment(poses, true)};
  const ExecuteResult r = RunExecute(OptionsFor(path, "worlds/flat.xml"));
  EXPECT_TRUE(r.success) << r.reason << " " << r.message;
  EXPECT_FALSE(r.fallen) << r.fall_reason;
}

INSTANTIATE_TEST_SUITE_P(Seeds, CrawlSequenceTest, ::testing::Values(1u, 2u));

TEST(FallDetectorTest, TiltIgnoresHeadingInEveryPosture) {
  const Eigen::Quaterniond crawl = ModeReference(planner::Representation::kCrawl);
  for (double yaw : {0.0, 0.8, kPi / 2, kPi, -2.5}) {
    const Eigen::Quaterniond heading(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    EXPECT_NEAR(TiltFromReference(heading * crawl, crawl), 0.0, 1e-6) << yaw;
    EXPECT_NEAR(TiltFromReference(heading, Eigen::Quaterniond::Identity()), 0.0, 1e-6) << yaw;
    const Eigen::Quaterniond tipped =
        heading * Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(TiltFromReference(tipped, Eigen::Quaterniond::Identity()), 0.5, 1e-6) << yaw;
  }
}

// An unpowered robot collapses: while it moves, the judge must not call it held; once it is
// judged held, the torso really stayed within the drift bound over the hold time.
TEST(ExecutionJudgeTest, CollapsingRobotIsNotHeldStill) {
  Simulation sim = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("stand");
  for (int i = 0; i < sim.model()->nu; ++i) sim.mutable_model()->actuator_gainprm[mjNGAIN * i] = 0;
  for (int i = 0; i < sim.model()->nu; ++i)
    sim.mutable_model()->actuator_biasprm[mjNBIAS * i + 1] = 0;
  const planner::WorldModel world = LoadWorldModel(sim.model());
  const planner::HybridPath path = Fixture("walk_3m");
  JudgeOptions options;
  ExecutionJudge judge(sim, world, path, options);
  std::vector<std::pair<double, Eigen::Vector3d>> trace;
  HoldState state = HoldState::kHolding;
  while (state == HoldState::kHolding) {
    state = judge.UpdateHold();
    trace.emplace_back(sim.time(), sim.TorsoPosition());
    ASSERT_TRUE(sim.Step(1).ok());
  }
  const double start_height = trace.front().second.z();
  EXPECT_LT(trace.back().second.z(), start_height - 0.3);  // it really collapsed
  if (state == HoldState::kHeld) {
    const double end = trace.back().first;
    for (const auto& [t, p] : trace) {
      if (t >= end - options.hold_time) {
        EXPECT_LE((p - trace.back().second).norm(), 2 * options.hold_drift) << t;
      }
    }
  }
}

TEST(PushTest, ParsesAndRefusesWithTheAcceptedForm) {
  const Push p = ParsePush("12.5:100,-20,0:0.2");
  EXPECT_DOUBLE_EQ(p.time, 12.5);
  EXPECT_DOUBLE_EQ(p.force.y(), -20.0);
  EXPECT_DOUBLE_EQ(p.duration, 0.2);
  for (const char* bad : {"", "1:2:3", "1:1,2,3:0", "-1:1,2,3:0.2", "1:1e9,0,0:0.2",
                          "1:nan,0,0:0.2", "1:1,2,3:0.2x", "inf:1,2,3:0.2"}) {
    try {
      ParsePush(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("T:FX,FY,FZ:D"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hmp::sim
