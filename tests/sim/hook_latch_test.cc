// The hook latch (sim/hook_latch.h): a hook, not a pin. It latches only within 2 cm of a bar and
// below its approach speed, holds load only into the hook (released when pulled out of its
// opening or above its rating) and slides along the bar beyond friction.

#include "sim/hook_latch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "controllers/stand_controller.h"
#include "sim/sim_robot_interface.h"
#include "sim/world_loader.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

// --- hook latch --------------------------------------------------------------------------------

// A flat world with one rung (no contact: it tests the latch, not the hook's geometry) whose axis
// passes `offset` metres above the left arm's hook site in the standing keyframe, along world x
// (in the hook's plane) or, `across`, along world y (through the hook, as a held rung lies).
std::string WriteRungWorld(double offset, bool across = false) {
  namespace fs = std::filesystem;
  Simulation probe = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  probe.ResetToKeyframe("stand");
  const int site = probe.robot().hook_site[LimbIndex(Limb::kLeftArm)];
  const double* p = probe.data()->site_xpos + 3 * site;
  const fs::path file = test::OutputPath("latch_world_" + std::to_string(offset) +
                                         (across ? "_across" : "") + ".xml");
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
      << p[0] - (across ? 0 : 0.3) << " " << p[1] - (across ? 0.3 : 0) << " " << p[2] + offset
      << " " << p[0] + (across ? 0 : 0.3) << " " << p[1] + (across ? 0.3 : 0) << " "
      << p[2] + offset << "\"/>\n"
      << "  </worldbody>\n</mujoco>\n";
  return file.string();
}

struct LatchRig {
  explicit LatchRig(double offset, HookLatchConfig config = {}, bool across = false,
                    double shoulder_speed = 0.0)
      : sim(LoadModel(WriteRungWorld(offset, across))) {
    sim.ResetToKeyframe("stand");
    // At reset only: the left shoulder pitch already swinging (a hook arriving fast).
    sim.data()->qvel[sim.robot().dof_adr[2 * kJointsPerLimb + 2]] = shoulder_speed;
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

// The mechanism itself (request, hold, release on request, the log) on the declared pin: the
// test rung has no contacts, and a hook whose load turns out of it would yield (tested below).
TEST(HookLatchTest, LatchesWithinTwoCentimetresAndHolds) {
  HookLatchConfig pin;
  pin.hook_shape = false;
  LatchRig rig(0.015, pin);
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
  // the hook, which must let go and log it (pull-out off: this tests the rating alone).
  HookLatchConfig config;
  config.rated_load = 150.0;
  config.pull_out_deadband = 1e9;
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

Eigen::Matrix3d EffectorRotation(const Simulation& sim, Limb limb) {
  const int body = sim.robot().effector_body[LimbIndex(limb)];
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(sim.data()->xmat + 9 * body);
}

// The hook's contact normals in the end-effector frame, as the model has them: the bar's
// underside above the hook site (towards the limb, +z) and the tip's inner side beyond it (+x).
const Eigen::Vector3d kBarDir = Eigen::Vector3d::UnitZ();
const Eigen::Vector3d kTipDir = Eigen::Vector3d::UnitX();

TEST(HookLatchTest, HoldsLoadOnlyIntoTheHook) {
  LatchRig rig(0.015);
  ASSERT_EQ(rig.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kLatched);
  const Eigen::Matrix3d r = EffectorRotation(rig.sim, Limb::kLeftArm);
  const Limb arm = Limb::kLeftArm;
  // The bar pushing the hook's bar or tip away from itself: the hook carries it.
  EXPECT_TRUE(rig.latch->HoldsInto(arm, r * kBarDir * 1000));
  EXPECT_TRUE(rig.latch->HoldsInto(arm, r * kTipDir * 1000));
  EXPECT_TRUE(rig.latch->HoldsInto(arm, r * (kBarDir + kTipDir) * 1000));
  // Pulled towards the opening (the bar would have to pull the hook back): no hook holds that.
  EXPECT_FALSE(rig.latch->HoldsInto(arm, -r * kBarDir * 1000));
  EXPECT_FALSE(rig.latch->HoldsInto(arm, -r * kTipDir * 1000));
  EXPECT_FALSE(rig.latch->HoldsInto(arm, -r * (kBarDir + kTipDir) * 300));
  // Within friction (mu 0.5, 26.6 deg) beyond the tip's direction: still held; beyond it: not.
  const Eigen::Vector3d n = kBarDir.cross(kTipDir).normalized();
  const Eigen::Vector3d away = n.cross(kTipDir);  // in the plane, away from the bar
  EXPECT_TRUE(rig.latch->HoldsInto(arm, r * (kTipDir + 0.4 * away) * 1000));
  EXPECT_FALSE(rig.latch->HoldsInto(arm, r * (kTipDir + 0.7 * away) * 1000));
  // Below the dead band the direction is noise: held.
  EXPECT_TRUE(rig.latch->HoldsInto(arm, -r * kBarDir * 20));
}

TEST(HookLatchTest, PulledOutOfItsOpeningReleases) {
  // Rung in the hook (across it, 1.5 cm above the hook site, at the bar). Bending the elbow
  // lifts the hook: the latch would have to pull it back down through the opening. A pin holds
  // that; a hook lets go.
  LatchRig rig(0.015, {}, /*across=*/true);
  ASSERT_EQ(rig.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kLatched);
  controllers::StandController stand;
  controllers::JointVector nominal = rig.robot->State().q;
  nominal[2 * kJointsPerLimb + 3] += 0.6;  // left elbow
  stand.SetNominal(nominal);
  rig.Run(1.0, stand);
  EXPECT_FALSE(rig.latch->latched(Limb::kLeftArm));
  ASSERT_GE(rig.latch->events().size(), 2u);
  EXPECT_EQ(rig.latch->events().back().event, "pulled_out");
  EXPECT_LT(rig.latch->events().back().force, rig.latch->config().rated_load);
}

TEST(HookLatchTest, RefusesToLatchAboveItsApproachSpeed) {
  // The arm swinging at 1 rad/s at the shoulder: the hook, 0.9 m out, moves at about 0.9 m/s,
  // within the 2 cm radius (the rung is at the hook site) but far above 0.1 m/s.
  LatchRig fast(0.0, {}, /*across=*/true, /*shoulder_speed=*/1.0);
  EXPECT_GT(fast.latch->HookSpeed(Limb::kLeftArm), 0.5);
  EXPECT_EQ(fast.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kTooFast);
  EXPECT_FALSE(fast.latch->latched(Limb::kLeftArm));
  ASSERT_EQ(fast.latch->events().size(), 1u);
  EXPECT_EQ(fast.latch->events()[0].event, "refused_speed");
  EXPECT_GT(fast.latch->events()[0].speed, fast.latch->config().max_approach_speed);
  // At rest the same hook on the same rung latches.
  LatchRig still(0.0, {}, /*across=*/true);
  EXPECT_LT(still.latch->HookSpeed(Limb::kLeftArm), still.latch->config().max_approach_speed);
  EXPECT_EQ(still.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kLatched);
}

// Swings the latched left arm out sideways (shoulder roll) along a rung that runs through the
// hook; returns how far the hook site moved along the rung (m).
double SlideAlongRung(HookLatchConfig config, LatchRig** out_rig = nullptr) {
  static std::unique_ptr<LatchRig> keep;
  keep = std::make_unique<LatchRig>(0.0, config, /*across=*/true);
  LatchRig& rig = *keep;
  EXPECT_EQ(rig.robot->RequestLatch(Limb::kLeftArm), controllers::LatchResult::kLatched);
  const int site = rig.sim.robot().hook_site[LimbIndex(Limb::kLeftArm)];
  const double y0 = rig.sim.data()->site_xpos[3 * site + 1];
  controllers::StandController stand;
  controllers::JointVector nominal = rig.robot->State().q;
  nominal[2 * kJointsPerLimb + 1] += 0.1;  // left shoulder roll: out to the left (+y)
  stand.SetNominal(nominal);
  rig.Run(1.0, stand);
  if (out_rig != nullptr) *out_rig = &rig;
  return rig.sim.data()->site_xpos[3 * site + 1] - y0;
}

TEST(HookLatchTest, SlidesAlongTheBarBeyondFriction) {
  LatchRig* rig = nullptr;
  const double slid = SlideAlongRung({}, &rig);
  EXPECT_GT(std::abs(slid), 0.02) << "a hook slides along its bar";
  EXPECT_TRUE(rig->latch->latched(Limb::kLeftArm)) << "sliding is not letting go";
  // It gave way along the bar by slipping (axial load beyond friction) or yielding (the load
  // turned out of the hook): either is logged.
  bool gave_way = false;
  for (const LatchEvent& e : rig->latch->events()) gave_way |= e.event == "slip" || e.event == "yield";
  EXPECT_TRUE(gave_way);
  // The same motion with friction that never gives (a pin): the hook stays put along the bar.
  HookLatchConfig pin;
  pin.friction = 1e9;
  pin.pull_out_deadband = 1e9;
  EXPECT_LT(std::abs(SlideAlongRung(pin)), 0.01);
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
