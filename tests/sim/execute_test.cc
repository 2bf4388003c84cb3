// hmp execute end to end: fixtures succeed from the physics state on fixed seeds, bad paths are
// refused before anything moves, and the hook latch obeys its 2 cm radius and rated load.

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

void ExpectSucceedsOnSeeds(const std::string& fixture) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ExecuteOptions o = Options(fixture);
    o.seed = seed;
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

TEST(ExecuteTest, StairsUpSucceedsOnThreeSeeds) { ExpectSucceedsOnSeeds("stairs_up"); }

// Floor -> mount -> climb -> over the top rung onto the platform, standing there holding the
// grab bar.
TEST(ExecuteTest, LadderClimbSucceedsOnThreeSeeds) { ExpectSucceedsOnSeeds("ladder_climb"); }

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

// --- hook latch --------------------------------------------------------------------------------

// A flat world with one rung (no contact: it tests the latch, not the hook's geometry) whose axis
// passes `offset` metres above the left arm's hook site in the standing keyframe.
std::string WriteRungWorld(double offset) {
  namespace fs = std::filesystem;
  Simulation probe = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  probe.ResetToKeyframe("stand");
  const int site = probe.robot().hook_site[LimbIndex(Limb::kLeftArm)];
  const double* p = probe.data()->site_xpos + 3 * site;
  const fs::path file = test::OutputPath("latch_world_" + std::to_string(offset) + ".xml");
  const fs::path dir = fs::absolute(file).parent_path();
  auto rel = [&](const std::string& f) {
    return fs::relative(fs::absolute(test::SourcePath(f)), dir).string();
  };
  std::ofstream out(file);
  out << "<mujoco model=\"latch_test\">\n"
      << "  <include file=\"" << rel("worlds/common/world_common.xml") << "\"/>\n"
      << "  <include file=\"" << rel("models/mhi_humanoid.xml") << "\"/>\n"
      << "  <worldbody>\n"
      << "    <geom name=\"floor\" class=\"support\" type=\"plane\" size=\"5 5 0.1\"/>\n"
      << "    <geom name=\"test_rung\" class=\"rung\" contype=\"0\" conaffinity=\"0\" fromto=\""
      << p[0] - 0.3 << " " << p[1] << " " << p[2] + offset << " " << p[0] + 0.3 << " " << p[1]
      << " " << p[2] + offset << "\"/>\n"
      << "  </worldbody>\n</mujoco>\n";
  return file.string();
}

struct LatchRig {
  explicit LatchRig(double offset, HookLatchConfig config = {})
      : sim(LoadModel(WriteRungWorld(offset))) {
    sim.ResetToKeyframe("stand");
    mj_forward(sim.model(), sim.data());
    const planner::WorldModel world = LoadWorldModel(sim.model());
    latch = std::make_unique<HookLatch>(&sim, world.rungs, config);
    robot = std::make_unique<SimRobotInterface>(&sim, 0.002);
    robot->AttachLatch(latch.get());
    robot->Refresh();
  }
  void Run(double seconds, controllers::StandController& stand) {
    const int ticks = static_cast<int>(seconds / robot->ControlPeriod());
    for (int i = 0; i < ticks; ++i) {
      robot->Refresh();
      stand.Tick(*robot);
      ASSERT_TRUE(sim.Step(robot->StepsPerTick()).ok());
      latch->CheckLoads();
    }
  }
  Simulation sim;
  std::unique_ptr<HookLatch> latch;
  std::unique_ptr<SimRobotInterface> robot;
};

TEST(HookLatchTest, LatchesWithinTwoCentimetresAndHolds) {
  LatchRig rig(0.015);
  ASSERT_TRUE(rig.latch->available());
  EXPECT_EQ(rig.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kLatched);
  EXPECT_EQ(rig.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kAlreadyLatched);
  controllers::StandController stand;
  rig.Run(1.0, stand);
  EXPECT_TRUE(rig.latch->latched(Limb::kLeftArm));
  EXPECT_TRUE(rig.robot->State().latched[LimbIndex(Limb::kLeftArm)]);
  EXPECT_GT(rig.latch->Force(Limb::kLeftArm), 0.0);
  EXPECT_LT(rig.latch->max_force(), rig.latch->config().rated_load);
  rig.robot->RequestRelease(Limb::kLeftArm);
  EXPECT_FALSE(rig.latch->latched(Limb::kLeftArm));
  ASSERT_EQ(rig.latch->events().size(), 2u);
  EXPECT_EQ(rig.latch->events()[0].event, "latch");
  EXPECT_EQ(rig.latch->events()[0].bar, "test_rung");
  EXPECT_NEAR(rig.latch->events()[0].distance, 0.015, 1e-6);
  EXPECT_EQ(rig.latch->events()[1].event, "release");
  EXPECT_EQ(rig.latch->events()[1].limb, "left_arm");
}

TEST(HookLatchTest, RefusesFartherThanTwoCentimetres) {
  LatchRig rig(0.025);
  EXPECT_EQ(rig.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kTooFar);
  EXPECT_FALSE(rig.latch->latched(Limb::kLeftArm));
  EXPECT_EQ(rig.sim.model()
                ->eq_active[mj_name2id(rig.sim.model(), mjOBJ_EQUALITY, "left_arm_hook_latch")],
            0);
  ASSERT_EQ(rig.latch->events().size(), 1u);
  EXPECT_EQ(rig.latch->events()[0].event, "refused");
  EXPECT_NEAR(rig.latch->events()[0].distance, 0.025, 1e-6);
}

TEST(HookLatchTest, OverloadReleases) {
  // A rated load below what the arm's servos can pull: swinging the latched arm away overloads
  // the hook, which must let go and log it.
  HookLatchConfig config;
  config.rated_load = 150.0;
  LatchRig rig(0.015, config);
  ASSERT_EQ(rig.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kLatched);
  controllers::StandController stand;
  controllers::JointVector nominal = rig.robot->State().q;
  nominal[2 * kJointsPerLimb + 2] -= 0.8;  // left shoulder pitch: swing the arm forward
  stand.SetNominal(nominal);
  rig.Run(1.0, stand);
  EXPECT_FALSE(rig.latch->latched(Limb::kLeftArm));
  ASSERT_GE(rig.latch->events().size(), 2u);
  const LatchEvent& e = rig.latch->events().back();
  EXPECT_EQ(e.event, "overload");
  EXPECT_GT(e.force, config.rated_load);
}

TEST(HookLatchTest, EveryWorldHasTheFourLatchesInactiveAtLoad) {
  Simulation sim(LoadModel(test::SourcePath("worlds/ladder.xml")));
  for (int l = 0; l < kNumLimbs; ++l) {
    const int eq =
        mj_name2id(sim.model(), mjOBJ_EQUALITY, HookLatchName(static_cast<Limb>(l)).c_str());
    ASSERT_GE(eq, 0);
    EXPECT_EQ(sim.model()->eq_active[eq], 0);
  }
}

}  // namespace
}  // namespace hmp::sim
