// The ladder_climb fixture on ladder.xml: the mount (floor -> hooks on rung 5) and the climb to
// feet on rung 4 / hands on rung 7 execute; a ladder grasp's optional torso survives the JSON.
// The whole fixture (with the dismount) is tests/sim/execute_test.cc's, disabled until it runs.

#include <gtest/gtest.h>

#include <filesystem>

#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

// The fixture up to the end of the climb: its full-body approach and mount, then the first
// `climb_grasps` ladder grasps (the generator records how many).
planner::HybridPath MountAndClimb() {
  planner::HybridPath path =
      planner::LoadPathFile(test::SourcePath("tests/data/paths/ladder_climb.json"));
  const size_t climb = path.metadata.planner_info.at("climb_grasps").get<size_t>();
  auto& grasps = std::get<std::vector<planner::LadderGrasp>>(path.segments.back().waypoints);
  grasps.resize(climb);
  return path;
}

TEST(LadderClimbTest, MountAndClimbReachTheTopRungOnTwoSeeds) {
  for (std::uint64_t seed : {1u, 2u}) {
    ExecuteOptions o;
    o.path = MountAndClimb();
    o.world = test::SourcePath("worlds/ladder.xml");
    o.source_dir = test::SourcePath("");
    o.seed = seed;
    // The declared pin: the ladder controller does not climb on hooks yet (execute_test.cc).
    o.latch.hook_shape = false;
    const ExecuteResult r = RunExecute(o);
    EXPECT_FALSE(r.fallen) << "seed " << seed << ": " << r.fall_reason;
    ASSERT_EQ(r.segments.size(), 2u) << "seed " << seed << ": " << r.message;
    for (const auto& s : r.segments) {
      EXPECT_EQ(s.status, controllers::ControllerStatus::kSucceeded)
          << "seed " << seed << " " << s.representation << ": " << s.message;
    }
    // Hooks at the last climb grasp's targets (the platform goal is the dismount's).
    EXPECT_LT(r.error_to_last_waypoint, 0.05) << "seed " << seed;
  }
}

TEST(LadderClimbTest, GraspTorsoRoundTripsThroughJson) {
  planner::HybridPath path =
      planner::LoadPathFile(test::SourcePath("tests/data/paths/ladder_climb.json"));
  const auto& grasps = path.segments.back().As<planner::LadderGrasp>();
  ASSERT_TRUE(grasps.back().torso.has_value()) << "the dismount grasps state their torso";
  const std::string file =
      (std::filesystem::temp_directory_path() / "hmp_ladder_torso_test.json").string();
  planner::SavePathFile(file, path);
  const planner::HybridPath back = planner::LoadPathFile(file);
  const auto& again = back.segments.back().As<planner::LadderGrasp>();
  ASSERT_EQ(again.size(), grasps.size());
  for (size_t i = 0; i < grasps.size(); ++i) {
    EXPECT_EQ(again[i].torso.has_value(), grasps[i].torso.has_value()) << i;
    if (grasps[i].torso) {
      EXPECT_DOUBLE_EQ(again[i].torso->z, grasps[i].torso->z) << i;
    }
  }
  EXPECT_FALSE(grasps.front().torso.has_value()) << "the climb keeps the controller's rule";
}

}  // namespace
}  // namespace hmp::sim
