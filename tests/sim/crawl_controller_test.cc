// The crawl controller executes crawl_2m.json through the passage of worlds/crawl.xml and a
// 45 degree turn in place plus a step back, judged from physics: never fallen
// (sim/fall_detector.h every tick), only the sole plates touch the world (so nothing touches the
// ceiling), the top of the body stays below 0.95 m, the measured COM ends within 5 cm of the last
// pose. Bad segments are refused before anything moves. Bounded by simulated time.

#include "controllers/crawl_controller.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"
#include "planner/path/path_json.h"
#include "sim/fall_detector.h"
#include "sim/sim_robot_interface.h"
#include "sim/simulation.h"
#include "tests/support/test_paths.h"

namespace hmp {
namespace {

using controllers::ControllerStatus;
using controllers::CrawlConfig;
using controllers::CrawlController;
using planner::CrawlPose;

constexpr double kControlPeriod = 0.002;    // s, as in `hmp execute`
constexpr double kGoalTolerance = 0.05;     // m
constexpr double kCeilingClearance = 0.95;  // m, top of the body under crawl.xml's 1.0 m ceiling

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

const planner::RobotModel& Model() {
  static const planner::RobotModel model =
      planner::RobotModel::LoadUrdf(test::SourcePath("models/mhi_humanoid.urdf"));
  return model;
}

CrawlConfig Config() {
  return CrawlConfig::FromYamlFile(test::SourcePath("controllers/config/crawl.yaml"));
}

// Highest point of the robot's collision geoms (boxes, capsules, spheres), world z.
double BodyTop(const sim::Simulation& sim) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  double top = -std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 || !sim.robot().is_robot_body[m->geom_bodyid[g]]) continue;
    const double* r = d->geom_xmat + 9 * g;  // row-major: r[6..8] is the world-z row
    const double* size = m->geom_size + 3 * g;
    double extent = 0.0;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        extent = std::abs(r[6]) * size[0] + std::abs(r[7]) * size[1] + std::abs(r[8]) * size[2];
        break;
      case mjGEOM_CAPSULE:
        extent = std::abs(r[8]) * size[1] + size[0];
        break;
      default:
        extent = m->geom_rbound[g];
        break;
    }
    top = std::max(top, d->geom_xpos[3 * g + 2] + extent);
  }
  return top;
}

struct CrawlRun {
  controllers::ControllerResult result;
  bool fallen = false;
  std::string fall_reason;
  std::string foreign_contact;
  double body_top = 0.0;
  double sim_time = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // measured at the end (FK of the physics state)
};

CrawlRun RunCrawl(const std::string& world, const planner::Segment& segment, unsigned seed,
                  double max_sim_time) {
  sim::Simulation sim = sim::Simulation::FromFile(test::SourcePath(world));
  sim.ResetToKeyframe("crawl");
  const sim::FallCriteria criteria = sim::FallCriteriaForKeyframe(sim);
  PerturbInitialRoot(&sim, seed);
  sim::SimRobotInterface robot(&sim, kControlPeriod);
  CrawlController controller(Config(), Model());
  CrawlRun run;
  robot.Refresh();
  run.result = controller.Accept(segment, robot.State());
  run.body_top = BodyTop(sim);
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
    run.body_top = std::max(run.body_top, BodyTop(sim));
  }
  run.sim_time = sim.time();
  robot.Refresh();
  planner::KinematicsData data(Model());
  planner::ForwardKinematics(Model(), robot.State().torso_position, robot.State().torso_orientation,
                             robot.State().q, &data);
  run.com = data.com;
  return run;
}

void ExpectSuccess(const CrawlRun& run, const CrawlPose& last) {
  EXPECT_EQ(run.result.status, ControllerStatus::kSucceeded)
      << run.result.reason << ": " << run.result.message << " (t=" << run.sim_time << ")";
  EXPECT_FALSE(run.fallen) << run.fall_reason;
  EXPECT_TRUE(run.foreign_contact.empty()) << "touched the world: " << run.foreign_contact;
  EXPECT_LT(run.body_top, kCeilingClearance);
  const double error = std::hypot(run.com.x() - last.x, run.com.y() - last.y);
  EXPECT_LT(error, kGoalTolerance) << "COM at " << run.com.transpose();
  ::testing::Test::RecordProperty("final_error_m", std::to_string(error));
  ::testing::Test::RecordProperty("sim_time_s", std::to_string(run.sim_time));
}

// COM and heading of the crawl keyframe at the origin, from the URDF kinematics.
CrawlPose KeyframePose() {
  const planner::Keyframe key = planner::CrawlKeyframe();
  planner::KinematicsData data(Model());
  planner::ForwardKinematics(Model(), key.root, key.q, &data);
  const Eigen::Vector3d forward = key.root.linear().col(2);
  return {data.com.x(), data.com.y(), data.com.z(), std::atan2(forward.y(), forward.x())};
}

class CrawlFixtureTest : public ::testing::TestWithParam<unsigned> {};

TEST_P(CrawlFixtureTest, Crawl2mThroughThePassage) {
  const planner::HybridPath path =
      planner::LoadPathFile(test::SourcePath("tests/data/paths/crawl_2m.json"));
  const auto& poses = path.segments.at(0).As<CrawlPose>();
  const CrawlRun run = RunCrawl("worlds/crawl.xml", path.segments.at(0), GetParam(), 260.0);
  ExpectSuccess(run, poses.back());
  EXPECT_GT(run.com.x(), 2.2);  // under the ceiling, which spans x in [1.0, 3.5]
}

TEST_P(CrawlFixtureTest, TurnsInPlaceAndStepsBack) {
  const CrawlPose start = KeyframePose();
  const double yaw = start.yaw + M_PI / 4;
  const std::vector<CrawlPose> poses = {
      {start.x, start.y, start.z, yaw},
      {start.x - 0.10 * std::cos(yaw), start.y - 0.10 * std::sin(yaw), start.z, yaw}};
  const CrawlRun run = RunCrawl("worlds/flat.xml", planner::Segment(poses, true), GetParam(), 60.0);
  ExpectSuccess(run, poses.back());
}

INSTANTIATE_TEST_SUITE_P(Seeds, CrawlFixtureTest, ::testing::Values(0u, 1u, 2u));

// ---- Refusals: before anything moves ------------------------------------------------------

TEST(CrawlRejectTest, RefusesBadSegmentsBeforeMoving) {
  sim::Simulation sim = sim::Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("crawl");
  sim::SimRobotInterface robot(&sim, kControlPeriod);
  robot.Refresh();
  const CrawlPose start = KeyframePose();
  auto expect_refused = [&](const planner::Segment& segment, const char* reason) {
    CrawlController controller(Config(), Model());
    const auto result = controller.Accept(segment, robot.State());
    EXPECT_EQ(result.status, ControllerStatus::kFailed);
    EXPECT_EQ(result.reason, reason) << result.message;
    EXPECT_FALSE(result.message.empty());
    std::vector<double> ctrl(sim.data()->ctrl, sim.data()->ctrl + sim.model()->nu);
    EXPECT_EQ(controller.Tick(robot).status, ControllerStatus::kFailed);
    for (int i = 0; i < sim.model()->nu; ++i) EXPECT_EQ(sim.data()->ctrl[i], ctrl[i]);
  };
  using controllers::reason::kInvalidSegment;
  using controllers::reason::kWaypointUnreachable;
  expect_refused(planner::Segment(std::vector<CrawlPose>{}, true), kInvalidSegment);
  CrawlPose nan = start;
  nan.y = std::numeric_limits<double>::quiet_NaN();
  expect_refused(planner::Segment(std::vector<CrawlPose>{nan}, true), kInvalidSegment);
  expect_refused(planner::Segment(std::vector<planner::FootstepWaypoint>{{}}, true),
                 kInvalidSegment);
  CrawlPose far = start;
  far.x += 0.30;
  expect_refused(planner::Segment(std::vector<CrawlPose>{far}, true), kWaypointUnreachable);
  CrawlPose spin = start;
  spin.yaw += M_PI / 2;
  expect_refused(planner::Segment(std::vector<CrawlPose>{spin}, true), kWaypointUnreachable);
  CrawlPose up = start;
  up.z += 0.4;  // standing up is a full-body transition
  expect_refused(planner::Segment(std::vector<CrawlPose>{up}, true), kWaypointUnreachable);
}

TEST(CrawlRejectTest, RefusesToCrawlFromStanding) {
  sim::Simulation sim = sim::Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("stand");
  sim::SimRobotInterface robot(&sim, kControlPeriod);
  robot.Refresh();
  CrawlController controller(Config(), Model());
  const CrawlPose start = KeyframePose();
  const auto result =
      controller.Accept(planner::Segment(std::vector<CrawlPose>{start}, true), robot.State());
  EXPECT_EQ(result.reason, controllers::reason::kInvalidSegment) << result.message;
}

}  // namespace
}  // namespace hmp
