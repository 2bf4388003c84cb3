// The IMU + leg odometry estimator (sim/state_estimator.h): exact without noise while the robot
// stands, bounded with it, seeded, its tilt observable (it corrects a wrong start), and a
// kneel-crawl-stand path executes on it.

#include "sim/state_estimator.h"

#include <gtest/gtest.h>

#include "controllers/stand_controller.h"
#include "sim/execute_run.h"
#include "sim/sim_robot_interface.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

struct Standing {
  explicit Standing(double noise, std::uint64_t seed = 1)
      : sim(Simulation::FromFile(test::SourcePath("worlds/flat.xml"))) {
    sim.ResetToKeyframe("stand");
    robot = std::make_unique<SimRobotInterface>(&sim, 0.002);
    EstimatorOptions e;
    e.kind = EstimatorKind::kImu;
    e.noise_scale = noise;
    robot->SetEstimator(e, seed);
  }
  void Run(double seconds) {
    controllers::StandController stand;
    for (int i = 0; i < static_cast<int>(seconds / 0.002); ++i) {
      robot->Refresh();
      stand.Tick(*robot);
      ASSERT_TRUE(sim.Step(robot->StepsPerTick()).ok());
    }
    robot->Refresh();
  }
  Simulation sim;
  std::unique_ptr<SimRobotInterface> robot;
};

TEST(StateEstimatorTest, WithoutNoiseLegOdometryFollowsTheStandingRobot) {
  Standing s(0.0);
  s.Run(3.0);
  EXPECT_EQ(s.robot->estimator(), EstimatorKind::kImu);
  EXPECT_LT((s.robot->State().torso_position - s.sim.TorsoPosition()).norm(), 0.005);
  EXPECT_LT(s.robot->State().torso_orientation.angularDistance(s.sim.TorsoOrientation()), 0.005);
  EXPECT_LT(s.robot->max_position_error(), 0.01);
}

TEST(StateEstimatorTest, WithNoiseTheErrorIsBoundedAndSeeded) {
  Standing a(1.0, 1), b(1.0, 1), c(1.0, 2);
  a.Run(3.0);
  b.Run(3.0);
  c.Run(3.0);
  EXPECT_EQ(a.robot->State().torso_position, b.robot->State().torso_position);
  EXPECT_NE(a.robot->State().torso_position, c.robot->State().torso_position);
  EXPECT_LT(a.robot->max_orientation_error(), 0.02);
  EXPECT_LT(a.robot->max_position_error(), 0.03);
  // Not the truth: noise and bias are there.
  EXPECT_GT(a.robot->max_orientation_error(), 0.0);
  EXPECT_NE(a.robot->State().torso_angular_velocity,
            Eigen::Vector3d(a.sim.data()->qvel + a.sim.robot().root_dof_adr + 3));
}

TEST(StateEstimatorTest, TiltIsCorrectedByTheAccelerometer) {
  EstimatorOptions e;
  e.kind = EstimatorKind::kImu;
  e.noise_scale = 0.0;
  e.tilt_gain = 1.0;  // 1/s: 5 time constants in 5 s
  ImuLegOdometry est(e, 1);
  // Truth: upright and still. The estimate starts 0.1 rad rolled.
  est.Reset(Eigen::Vector3d::Zero(),
            Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())));
  ImuTruth truth;
  truth.specific_force = Eigen::Vector3d(0, 0, 9.81);
  std::array<Eigen::Vector3d, kNumLimbs> feet;
  feet.fill(Eigen::Vector3d(0, 0, -0.9));
  std::array<bool, kNumLimbs> stance{true, true, false, false};
  for (int i = 0; i < 2500; ++i) est.Update(truth, feet, stance, 0.002);  // 5 s, gain 1/s
  EXPECT_LT(est.estimate().orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.002);
}

// Kneel, crawl and stand up on the estimate (bench, 20 seeds: stand_crawl_stand 19/20, stairs_up
// 20/20 on it; walk_3m falls and crawl_2m misses its goal on it, README Reliability).
TEST(StateEstimatorTest, ExecuteDeclaresTheEstimatorAndRunsOnIt) {
  ExecuteOptions o;
  o.path_file = test::SourcePath("tests/data/paths/stand_crawl_stand.json");
  o.world = test::SourcePath("worlds/flat.xml");
  o.source_dir = test::SourcePath("");
  o.seed = 1;
  o.estimator.kind = EstimatorKind::kImu;
  const ExecuteResult r = RunExecute(o);
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  const nlohmann::json j = r.ToJson()["estimator"];
  EXPECT_EQ(j["kind"], "imu");
  EXPECT_EQ(j["sensor_noise"], 1.0);
  EXPECT_GT(j["max_orientation_error"].get<double>(), 0.0);
  EXPECT_LT(j["max_position_error"].get<double>(), 0.2);
}

}  // namespace
}  // namespace hmp::sim
