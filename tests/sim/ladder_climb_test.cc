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

// The mount and climb on the hook latch. A hook holds only loads between its tip's and its top
// bar's normals; the body hangs behind the ladder, so the feet push towards it, which a level
// foot hook holds only by friction (README, Reliability). Here the climb's foot hooks sit toe up
// by 0.5 rad (what the fixture generator's --foot-tilt -0.5 writes), and the controller keeps
// each hook's load inside it (controllers/config/ladder_hook.yaml). Measured 20 of seeds 0-19
// (the generator's toe-up climb; 19 before ladder_hook.yaml's hold_axial 0.3).
TEST(LadderClimbTest, MountAndClimbOnTheHookLatchWithToeUpFeet) {
  for (std::uint64_t seed : {1u, 2u}) {
    planner::HybridPath path = MountAndClimb();
    auto& grasps = std::get<std::vector<planner::LadderGrasp>>(path.segments.back().waypoints);
    const Eigen::Quaterniond toe_up(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()));
    for (auto& g : grasps) {
      for (Limb leg : {Limb::kLeftLeg, Limb::kRightLeg}) {
        if (g.hooked[LimbIndex(leg)]) g.targets[LimbIndex(leg)].orientation = toe_up;
      }
    }
    ExecuteOptions o;
    o.path = path;
    o.world = test::SourcePath("worlds/ladder.xml");
    o.source_dir = test::SourcePath("");
    o.controller_config = test::SourcePath("controllers/config/ladder_hook.yaml");
    o.seed = seed;
    ASSERT_TRUE(o.latch.hook_shape);
    const ExecuteResult r = RunExecute(o);
    EXPECT_TRUE(r.success) << "seed " << seed << ": " << r.reason << " " << r.message;
    EXPECT_FALSE(r.fallen) << "seed " << seed << ": " << r.fall_reason;
    EXPECT_EQ(r.latch_model, "hook");
    bool pulled_out = false;
    for (const auto& e : r.latch_events) pulled_out |= e.event == "pulled_out";
    EXPECT_FALSE(pulled_out) << "seed " << seed;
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
