// hmp execute end to end: fixtures succeed from the physics state on fixed seeds, bad paths are
// refused before anything moves (the hook latch: tests/sim/hook_latch_test.cc).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "controllers/stand_controller.h"
#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "sim/hook_latch.h"
#include "sim/sim_robot_interface.h"
#include "sim/world_loader.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

ExecuteOptions Options(const std::string& fixture) {
  ExecuteOptions o;
  o.path_file = test::SourcePath("tests/data/paths/" + fixture + ".json");
  const planner::HybridPath path = planner::LoadPathFile(o.path_file);
  o.world = test::SourcePath(path.metadata.world_file);
  o.source_dir = test::SourcePath("");
  return o;
}

void ExpectSucceedsOnSeeds(const std::string& fixture, bool pin = false) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ExecuteOptions o = Options(fixture);
    o.seed = seed;
    o.latch.hook_shape = !pin;
    const ExecuteResult r = RunExecute(o);
    EXPECT_TRUE(r.success) << fixture << " seed " << seed << ": " << r.reason << " " << r.message;
    EXPECT_FALSE(r.fallen) << r.fall_reason;
    EXPECT_GT(r.sim_time, 1.0);
    for (const auto& s : r.segments) {
      EXPECT_EQ(s.status, controllers::ControllerStatus::kSucceeded) << s.message;
    }
  }
}

TEST(ExecuteTest, StandCrawlStandSucceedsOnThreeSeeds) {
  ExpectSucceedsOnSeeds("stand_crawl_stand");
}

// The hands' touch-down in the kneel hands weight from the legs to the arms. When the legs-only
// feedback of the joint-trajectory controller switched off in one tick there, the body bounced on
// its hands: both soles lifted 7-10 mm and each slid 3.1-3.2 cm (seed 1); faded over 0.5 s, they
// stay down and slide under 1 cm.
TEST(ExecuteTest, KneelingDownTheFeetStayWhereTheyStand) {
  for (std::uint64_t seed : {1u, 2u}) {
    ExecuteOptions o = Options("stand_crawl_stand");
    o.seed = seed;
    const ExecuteResult r = RunExecute(o);
    ASSERT_TRUE(r.success) << "seed " << seed << ": " << r.reason << " " << r.message;
    for (Limb leg : {Limb::kLeftLeg, Limb::kRightLeg}) {
      EXPECT_LT(r.support_slip.limbs[LimbIndex(leg)].distance, 0.015)
          << "seed " << seed << " " << kLimbNames[LimbIndex(leg)];
    }
  }
}

TEST(ExecuteTest, StairsUpSucceedsOnThreeSeeds) { ExpectSucceedsOnSeeds("stairs_up"); }

// Floor -> mount -> climb -> over the top rung onto the platform, standing there holding the
// grab bar. On the declared pin latch: the ladder controller does not climb on hooks yet (it
// pushes latched hooks out of their opening; README, Reliability), so this keeps the rest of
// the climb from regressing until it does.
TEST(ExecuteTest, LadderClimbOnThePinSucceedsOnThreeSeeds) {
  ExpectSucceedsOnSeeds("ladder_climb", /*pin=*/true);
}

// The known gap, kept visible: on the hook latch the climb fails when a latched hook is pulled
// out of its opening, and nothing else (no fall before it, no other reason). When the ladder
// controller learns to load its hooks into them this test fails: then make the test above run
// on the hook and delete this one.
TEST(ExecuteTest, LadderClimbOnTheHookFailsOnlyByAHookPulledOut) {
  ExecuteOptions o = Options("ladder_climb");
  o.seed = 1;
  const ExecuteResult r = RunExecute(o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, controllers::reason::kLatchFailed) << r.message;
  bool pulled_out = false;
  for (const auto& e : r.latch_events) pulled_out |= e.event == "pulled_out";
  EXPECT_TRUE(pulled_out);
  EXPECT_EQ(r.latch_model, "hook");
}

// A refused path: rejected, nothing simulated.
void ExpectRejected(const planner::HybridPath& path, const std::string& needle) {
  ExecuteOptions o = Options("stand_crawl_stand");
  o.path = path;
  const ExecuteResult r = RunExecute(o);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.rejected) << r.reason << " " << r.message;
  EXPECT_EQ(r.sim_time, 0.0);
  EXPECT_NE(r.message.find(needle), std::string::npos) << r.message;
}

planner::HybridPath Fixture() {
  return planner::LoadPathFile(test::SourcePath("tests/data/paths/stand_crawl_stand.json"));
}

TEST(ExecuteTest, EmptyPathIsRejected) { ExpectRejected(planner::HybridPath{}, "empty path"); }

TEST(ExecuteTest, NanIsRejected) {
  planner::HybridPath p = Fixture();
  p.segments[0].As<planner::FullBodyWaypoint>()[3].joints[5] = std::nan("");
  ExpectRejected(p, "segments[0].waypoints[3]");
}

TEST(ExecuteTest, StepLongerThanReachableIsRejected) {
  planner::HybridPath p = Fixture();
  p.segments[0].As<planner::FullBodyWaypoint>()[2].root.x += 1.0;
  ExpectRejected(p, "more than the");
}

TEST(ExecuteTest, JointOutsideItsRangeIsRejected) {
  planner::HybridPath p = Fixture();
  p.segments[0].As<planner::FullBodyWaypoint>()[1].joints[3] = 3.0;  // left knee, range to 2.53
  ExpectRejected(p, "left_leg_knee");
}

TEST(ExecuteTest, UnknownWaypointTypeIsABadInputError) {
  const std::string file = test::OutputPath("unknown_type.json");
  std::ofstream(file) << R"({"format": "hmp.hybrid_path", "version": 1, "segments": [
      {"representation": "swim", "executable": true, "waypoints": [{}]}]})";
  ExecuteOptions o = Options("stand_crawl_stand");
  o.path_file = file;
  try {
    RunExecute(o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown representation"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hmp::sim
