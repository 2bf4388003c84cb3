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
  std::array<ImuLegOdometry::EffectorSense, kNumLimbs> limbs;
  for (int l = 0; l < kNumLimbs; ++l) {
    limbs[l].pose.translation() = Eigen::Vector3d(0, 0, -0.9);
    limbs[l].contact_point = Eigen::Vector3d(0, 0, -0.95);
    limbs[l].load = l < 2 ? 700.0 : 0.0;
  }
  for (int i = 0; i < 2500; ++i) est.Update(truth, limbs, 0.002);  // 5 s, gain 1/s
  EXPECT_LT(est.estimate().orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.002);
}

// A foot that rolls onto its toe pivots about the point where it came into stance: the
// estimate holds that point, not the foot's origin (which rises and moves forward with the roll).
TEST(StateEstimatorTest, AFootRollingOntoItsToeDoesNotMoveTheEstimate) {
  EstimatorOptions e;
  e.kind = EstimatorKind::kImu;
  e.noise_scale = 0.0;
  ImuLegOdometry est(e, 1);
  est.Reset(Eigen::Vector3d(1, 2, 0.9), Eigen::Quaterniond::Identity());
  ImuTruth truth;
  truth.specific_force = Eigen::Vector3d(0, 0, 9.81);
  const Eigen::Vector3d toe(0.12, 0.0, -0.08);  // in the foot's frame
  std::array<ImuLegOdometry::EffectorSense, kNumLimbs> limbs;
  for (int i = 0; i <= 200; ++i) {
    // The left foot turns 0.3 rad about its toe; it is the only stance limb.
    const double pitch = 0.3 * i / 200.0;
    Eigen::Isometry3d foot = Eigen::Isometry3d::Identity();
    foot.translation() = Eigen::Vector3d(0.0, 0.1, -0.85);
    foot.translate(toe);
    foot.rotate(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
    foot.translate(-toe);
    limbs[0].pose = foot;
    limbs[0].contact_point = foot * toe;
    limbs[0].load = 1400.0;
    // The right foot swings forward 0.3 m, touching the floor lightly (below the stance force).
    limbs[1].pose.translation() = Eigen::Vector3d(0.3 * i / 200.0, -0.1, -0.85);
    limbs[1].contact_point = limbs[1].pose.translation() - Eigen::Vector3d(0, 0, 0.08);
    limbs[1].load = 20.0;
    est.Update(truth, limbs, 0.002);
  }
  EXPECT_LT((est.estimate().position - Eigen::Vector3d(1, 2, 0.9)).norm(), 1e-9);
}

// A fixture path on worlds/flat.xml, seed 1, on the IMU estimator.
ExecuteOptions OnTheImuEstimator(const std::string& path) {
  ExecuteOptions o;
  o.path_file = test::SourcePath("tests/data/paths/" + path);
  o.world = test::SourcePath("worlds/flat.xml");
  o.source_dir = test::SourcePath("");
  o.seed = 1;
  o.estimator.kind = EstimatorKind::kImu;
  return o;
}

// Kneel, crawl and stand up on the estimate (README Reliability has the bench figures).
TEST(StateEstimatorTest, ExecuteDeclaresTheEstimatorAndRunsOnIt) {
  const ExecuteResult r = RunExecute(OnTheImuEstimator("stand_crawl_stand.json"));
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  const nlohmann::json j = r.ToJson()["estimator"];
  EXPECT_EQ(j["kind"], "imu");
  EXPECT_EQ(j["sensor_noise"], 1.0);
  EXPECT_GT(j["max_orientation_error"].get<double>(), 0.0);
  EXPECT_LT(j["max_position_error"].get<double>(), 0.2);
}

// Walking 3 m on the noiseless estimate: the leg odometry holds each stance foot's contact
// point. While it held the foot's origin (which moves as the foot rolls) the estimate drifted
// 0.135 m and the robot fell at 20 s.
TEST(StateEstimatorTest, WalksThreeMetresOnTheNoiselessEstimate) {
  ExecuteOptions o = OnTheImuEstimator("walk_3m.json");
  o.estimator.noise_scale = 0.0;
  const ExecuteResult r = RunExecute(o);
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  EXPECT_LT(r.ToJson()["estimator"]["max_position_error"].get<double>(), 0.03);
}

// Crawling 2 m on the estimate. The leg odometry cannot see a support that slides while loaded;
// the crawl's soles did, a few mm backwards every stance (on an edge or a corner as the body
// rolled on stiff ankles, shaken by the body ringing on its limbs, pushed by the closed chain),
// and on seed 1 the estimate ended 0.16 m ahead of the truth, each leg having slid 0.16-0.18 m
// in all. With flat soles, damped limbs and the chain's internal force relaxed (CrawlConfig):
// 0.095 m and 0.09-0.10 m. Still more than the 5 cm the crawl's goal asks (README, "Hook latch,
// disturbances, state estimation").
TEST(StateEstimatorTest, CrawlsTwoMetresWithLessDriftAndLessLegSlide) {
  const ExecuteResult r = RunExecute(OnTheImuEstimator("crawl_2m.json"));
  const nlohmann::json j = r.ToJson();
  EXPECT_FALSE(r.fallen);
  EXPECT_LT(j["estimator"]["max_position_error"].get<double>(), 0.12);
  for (const char* leg : {"left_leg", "right_leg"}) {
    EXPECT_LT(j["support_slip"]["limbs"][leg]["total"].get<double>(), 0.12) << leg;
  }
}

}  // namespace
}  // namespace hmp::sim
