// The walking controller executes the walking fixtures in MuJoCo, judged from physics: never
// fallen (sim/fall_detector.h every tick), only the sole plates touch the world, the torso ends
// within 5 cm of the mid-point of the last waypoint's soles. Bad segments are refused before
// anything moves. Bounded by simulated time.

#include "controllers/walking_controller.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"
#include "planner/path/path_json.h"
#include "planner/reps/biped_representation.h"
#include "planner/reps/terrain.h"
#include "sim/fall_detector.h"
#include "sim/sim_robot_interface.h"
#include "sim/simulation.h"
#include "sim/world_loader.h"
#include "tests/support/test_paths.h"

namespace hmp {
namespace {

using controllers::ControllerStatus;
using controllers::WalkingConfig;
using controllers::WalkingController;
using planner::FootstepWaypoint;

constexpr double kControlPeriod = 0.002;  // s, as in `hmp execute`
constexpr double kGoalTolerance = 0.05;   // m

// Declared initial-state perturbation of a seeded run: the root is shifted by up to 1.5 cm in x
// and y and turned by up to 2 degrees about z, once, after the keyframe reset and before the
// first physics step (seed 0 is the unperturbed keyframe). Nothing touches qpos afterwards.
void PerturbInitialRoot(sim::Simulation* sim, unsigned seed) {
  if (seed == 0) return;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shift(-0.015, 0.015), turn(-0.035, 0.035);
  const double dx = shift(rng);
  const double dy = shift(rng);
  const double dyaw = turn(rng);
  sim->OffsetRootAtStart(dx, dy, dyaw);
}

struct WalkRun {
  controllers::ControllerResult result;
  bool fallen = false;
  std::string fall_reason;
  std::string foreign_contact;  // first robot geom other than a sole plate touching the world
  Eigen::Vector3d torso = Eigen::Vector3d::Zero();
  double torso_yaw = 0.0;
  double sim_time = 0.0;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  int final_corrections = 0;  // rounds of final correction steps
};

const planner::RobotModel& Model() {
  static const planner::RobotModel model =
      planner::RobotModel::LoadUrdf(test::SourcePath("models/mhi_humanoid.urdf"));
  return model;
}

WalkingConfig Config() {
  return WalkingConfig::FromYamlFile(test::SourcePath("controllers/config/walking.yaml"));
}

WalkRun RunWalk(const planner::HybridPath& path, unsigned seed, double max_sim_time,
                bool last_segment = false) {
  sim::Simulation sim = sim::Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("stand");
  const sim::FallCriteria criteria = sim::FallCriteriaForKeyframe(sim);
  PerturbInitialRoot(&sim, seed);
  sim::SimRobotInterface robot(&sim, kControlPeriod);
  WalkingController controller(Config(), Model());
  WalkRun run;
  robot.Refresh();
  run.result = controller.Accept(path.segments.at(0), robot.State());
  if (last_segment) controller.SetLastSegment(true);
  run.goal = controller.GoalFeetMidpoint();
  while (run.result.status == ControllerStatus::kRunning && sim.time() < max_sim_time) {
    robot.Refresh();
    run.result = controller.Tick(robot);
    if (run.result.status != ControllerStatus::kRunning) break;
    const sim::StepReport report = sim.Step(robot.StepsPerTick());
    EXPECT_TRUE(report.ok()) << report.message;
    if (!report.ok()) break;
    const sim::FallReport fall = sim::CheckFall(sim, criteria);
    if (fall.fallen) {
      run.fallen = true;
      run.fall_reason = fall.reason + " at t=" + std::to_string(sim.time());
      break;
    }
    for (const sim::RobotContact& c : sim.RobotContacts()) {
      const char* name = mj_id2name(sim.model(), mjOBJ_GEOM, c.robot_geom);
      const std::string geom = name ? name : "#" + std::to_string(c.robot_geom);
      if (geom.find("sole_plate") == std::string::npos && run.foreign_contact.empty()) {
        run.foreign_contact = geom + " at t=" + std::to_string(sim.time());
      }
    }
  }
  run.final_corrections = controller.final_corrections();
  run.torso = sim.TorsoPosition();
  const Eigen::Matrix3d r = sim.TorsoOrientation().toRotationMatrix();
  run.torso_yaw = std::atan2(r(1, 0), r(0, 0));
  run.sim_time = sim.time();
  return run;
}

WalkRun RunWalk(const std::string& fixture, unsigned seed, double max_sim_time,
                bool last_segment = false) {
  return RunWalk(planner::LoadPathFile(test::SourcePath("tests/data/paths/" + fixture)), seed,
                 max_sim_time, last_segment);
}

void ExpectSuccess(const WalkRun& run) {
  EXPECT_EQ(run.result.status, ControllerStatus::kSucceeded)
      << run.result.reason << ": " << run.result.message << " (t=" << run.sim_time << ")";
  EXPECT_FALSE(run.fallen) << run.fall_reason;
  EXPECT_TRUE(run.foreign_contact.empty()) << "touched the world: " << run.foreign_contact;
  const double error = (run.torso.head<2>() - run.goal).norm();
  EXPECT_LT(error, kGoalTolerance) << "torso at " << run.torso.transpose();
  ::testing::Test::RecordProperty("final_error_m", std::to_string(error));
  ::testing::Test::RecordProperty("sim_time_s", std::to_string(run.sim_time));
}

class WalkFixtureTest : public ::testing::TestWithParam<unsigned> {};

TEST_P(WalkFixtureTest, Walk3mReachesTheEndUpright) {
  const WalkRun run = RunWalk("walk_3m.json", GetParam(), 90.0);
  ExpectSuccess(run);
  EXPECT_GT(run.torso.x(), 2.9);  // really walked the 3 m (from the origin)
}

TEST_P(WalkFixtureTest, WalkTurn90TurnsAndSteps) {
  const WalkRun run = RunWalk("walk_turn_90.json", GetParam(), 60.0);
  ExpectSuccess(run);
  EXPECT_NEAR(run.torso_yaw, M_PI / 2, 0.15) << "torso heading after the turn";
}

// The final correction steps put the feet where the next segment starts from: told that nothing
// follows, the walk makes none and still ends at its goal; not told, it corrects feet that landed
// off its last stance (measured: at least one round on walk_turn_90, every seed).
TEST_P(WalkFixtureTest, NoFinalCorrectionsWhenNothingFollows) {
  const WalkRun corrected = RunWalk("walk_turn_90.json", GetParam(), 60.0);
  ExpectSuccess(corrected);
  EXPECT_GE(corrected.final_corrections, 1);
  const WalkRun last = RunWalk("walk_turn_90.json", GetParam(), 60.0, /*last_segment=*/true);
  ExpectSuccess(last);
  EXPECT_EQ(last.final_corrections, 0);
  EXPECT_LT(last.sim_time, corrected.sim_time);
}

INSTANTIATE_TEST_SUITE_P(Seeds, WalkFixtureTest, ::testing::Values(0u, 1u, 2u));

// Every step the planner's bipedal representation can produce on even ground: its 15 primitives
// (13 forward from 2 to 24 cm, 2 turning) applied in turn, alternating feet, from the stand
// keyframe's soles on flat.xml's world model, as the planner would chain them.
TEST(WalkPrimitivesTest, ExecutesEveryBipedPrimitive) {
  sim::Simulation sim = sim::Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  const planner::WorldModel world = sim::LoadWorldModel(sim.model());
  const planner::Terrain terrain(world);
  planner::BipedRepresentation biped(terrain, planner::RobotGeometry{}, planner::CostModel{});
  planner::KinematicsData fk(Model());
  const planner::Keyframe key = planner::StandKeyframe();
  planner::ForwardKinematics(Model(), key.root, key.q, &fk);
  auto sole = [&](Limb leg) {
    const Eigen::Isometry3d& p = fk.SolePose(leg);
    return planner::FootPose{p.translation().x(), p.translation().y(), p.translation().z(),
                             std::atan2(p.linear()(1, 0), p.linear()(0, 0))};
  };
  auto state =
      biped.MakeState(sole(Limb::kLeftLeg), sole(Limb::kRightLeg), planner::Foot::kLeft, true);
  ASSERT_TRUE(state);
  std::vector<FootstepWaypoint> steps;
  int moving = planner::kLeft;
  for (const planner::BipedPrimitive& primitive : planner::BipedRepresentation::Primitives()) {
    planner::ActionKind kind;
    double cost;
    state = biped.Apply(*state, moving, primitive, &kind, &cost);
    ASSERT_TRUE(state) << "primitive " << primitive.forward << " m, " << primitive.yaw << " rad";
    ASSERT_TRUE(planner::IsExecutable(kind));
    FootstepWaypoint w;
    w.left = biped.Pose(*state, planner::kLeft);
    w.right = biped.Pose(*state, planner::kRight);
    w.pivot = state->pivot == planner::kLeft ? planner::Foot::kLeft : planner::Foot::kRight;
    steps.push_back(w);
    moving = 1 - moving;
  }
  planner::HybridPath path;
  path.AppendWaypoints(steps, true);
  const WalkRun run = RunWalk(path, 1u, 120.0);
  ExpectSuccess(run);
  EXPECT_GT(run.goal.x(), 0.5);  // the primitives really carried the robot forward
}

// ---- Refusals: before anything moves ------------------------------------------------------

class WalkRejectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_ = std::make_unique<sim::Simulation>(
        sim::Simulation::FromFile(test::SourcePath("worlds/flat.xml")));
    sim_->ResetToKeyframe("stand");
    robot_ = std::make_unique<sim::SimRobotInterface>(sim_.get(), kControlPeriod);
    robot_->Refresh();
    path_ = planner::LoadPathFile(test::SourcePath("tests/data/paths/walk_3m.json"));
  }

  std::vector<FootstepWaypoint> Steps() const { return path_.segments[0].As<FootstepWaypoint>(); }

  // Refused with `reason`, and a Tick afterwards commands nothing.
  void ExpectRefused(const planner::Segment& segment, const char* reason) {
    WalkingController controller(Config(), Model());
    const auto result = controller.Accept(segment, robot_->State());
    EXPECT_EQ(result.status, ControllerStatus::kFailed);
    EXPECT_EQ(result.reason, reason) << result.message;
    EXPECT_FALSE(result.message.empty());
    std::vector<double> ctrl(sim_->data()->ctrl, sim_->data()->ctrl + sim_->model()->nu);
    EXPECT_EQ(controller.Tick(*robot_).status, ControllerStatus::kFailed);
    for (int i = 0; i < sim_->model()->nu; ++i) EXPECT_EQ(sim_->data()->ctrl[i], ctrl[i]);
  }

  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<sim::SimRobotInterface> robot_;
  planner::HybridPath path_;
};

TEST_F(WalkRejectTest, RefusesEmptyNanAndWrongType) {
  ExpectRefused(planner::Segment(std::vector<FootstepWaypoint>{}, true),
                controllers::reason::kInvalidSegment);
  auto steps = Steps();
  steps[3].right.x = std::numeric_limits<double>::quiet_NaN();
  ExpectRefused(planner::Segment(steps, true), controllers::reason::kInvalidSegment);
  ExpectRefused(planner::Segment(std::vector<planner::CrawlPose>{{0.1, 0, 0.5, 0}}, true),
                controllers::reason::kInvalidSegment);
  ExpectRefused(planner::Segment(Steps(), false), controllers::reason::kInvalidSegment);
}

TEST_F(WalkRejectTest, RefusesUnreachableSteps) {
  auto steps = Steps();
  steps.resize(1);
  steps[0].right.x += 0.25;  // 45 cm ahead of the pivot
  ExpectRefused(planner::Segment(steps, true), controllers::reason::kWaypointUnreachable);
  steps = Steps();
  steps.resize(1);
  steps[0].right.yaw = 40.0 * M_PI / 180.0;  // more than 30 degrees from the pivot's heading
  ExpectRefused(planner::Segment(steps, true), controllers::reason::kWaypointUnreachable);
  steps = Steps();
  steps.resize(1);
  steps[0].left.x += 0.2;  // the pivot foot would have to move too
  ExpectRefused(planner::Segment(steps, true), controllers::reason::kWaypointUnreachable);
  steps = Steps();
  steps[0].right.z += 0.15;  // a stair step: not for the walking controller
  ExpectRefused(planner::Segment(steps, true), controllers::reason::kWaypointUnreachable);
}

// The whole path moved rigidly on the floor (as a start perturbation or a planner's start
// convention moves it): re-anchored on the measured soles within 10 cm / 10 degrees, refused
// beyond with a message naming the re-anchoring.
std::vector<FootstepWaypoint> Moved(std::vector<FootstepWaypoint> steps, double dx, double dy,
                                    double dyaw) {
  const double c = std::cos(dyaw), s = std::sin(dyaw);
  for (FootstepWaypoint& w : steps) {
    for (planner::FootPose* f : {&w.left, &w.right}) {
      const double x = f->x, y = f->y;
      f->x = c * x - s * y + dx;
      f->y = s * x + c * y + dy;
      f->yaw += dyaw;
    }
  }
  return steps;
}

TEST_F(WalkRejectTest, ReanchorsAMovedPathWithinBoundsAndRefusesBeyond) {
  for (const double dyaw : {0.15, -0.15}) {
    WalkingController controller(Config(), Model());
    const auto result = controller.Accept(planner::Segment(Moved(Steps(), 0.06, -0.05, dyaw), true),
                                          robot_->State());
    EXPECT_EQ(result.status, ControllerStatus::kRunning) << result.message;
  }
  WalkingController controller(Config(), Model());
  const auto far =
      controller.Accept(planner::Segment(Moved(Steps(), 0.12, 0.0, 0.0), true), robot_->State());
  EXPECT_EQ(far.reason, controllers::reason::kWaypointUnreachable);
  EXPECT_NE(far.message.find("re-anchoring allows"), std::string::npos) << far.message;
  const auto turned =
      controller.Accept(planner::Segment(Moved(Steps(), 0.0, 0.0, 0.25), true), robot_->State());
  EXPECT_EQ(turned.reason, controllers::reason::kWaypointUnreachable);
  EXPECT_NE(turned.message.find("re-anchoring allows"), std::string::npos) << turned.message;
}

TEST_F(WalkRejectTest, AppendChecksAgainstTheLastWaypoint) {
  WalkingController controller(Config(), Model());
  auto steps = Steps();
  ASSERT_EQ(controller
                .Accept(planner::Segment(
                            std::vector<FootstepWaypoint>(steps.begin(), steps.begin() + 2), true),
                        robot_->State())
                .status,
            ControllerStatus::kRunning);
  auto far = std::vector<FootstepWaypoint>{steps[5]};  // skips three steps
  EXPECT_EQ(controller.Append(planner::Segment(far, true)).reason,
            controllers::reason::kWaypointUnreachable);
  auto next = std::vector<FootstepWaypoint>(steps.begin() + 2, steps.begin() + 4);
  EXPECT_EQ(controller.Append(planner::Segment(next, true)).status, ControllerStatus::kRunning);
  EXPECT_NEAR(controller.GoalFeetMidpoint().x(), 0.5 * (steps[3].left.x + steps[3].right.x), 1e-12);
}

}  // namespace
}  // namespace hmp
