// LadderController::EstimateHookLoad: the load on a hook read from the servos' position errors.

#include <gtest/gtest.h>

#include <string>

#include "controllers/ladder_controller.h"
#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"
#include "planner/path/hybrid_path.h"

namespace hmp::controllers {
namespace {

// The hook site's position Jacobian (torso frame) by central differences of the limb's FK: an
// independent check of the estimator's analytic one.
Eigen::Matrix<double, 3, kJointsPerLimb> HookJacobian(const planner::RobotModel& model, Limb limb,
                                                      const planner::LimbJoints& q) {
  Eigen::Matrix<double, 3, kJointsPerLimb> j;
  const double h = 1e-6;
  for (int k = 0; k < kJointsPerLimb; ++k) {
    planner::LimbJoints a = q, b = q;
    a[k] += h;
    b[k] -= h;
    j.col(k) = (planner::LimbHookFk(model, limb, a).translation() -
                planner::LimbHookFk(model, limb, b).translation()) /
               (2 * h);
  }
  return j;
}

// A servo error that a force F on the hook explains (tau = kp (q_cmd - q) = -J^T F on top of
// what the limb's weight needs) reads back as F, for an arm and a leg in the stand posture.
TEST(LadderControllerTest, ServoErrorOfAKnownHookForceReadsBackAsThatForce) {
  const planner::RobotModel model =
      planner::RobotModel::LoadUrdf(std::string(HMP_SOURCE_DIR) + "/models/mhi_humanoid.urdf");
  LadderController ladder(LadderConfig{}, model, JointLimits{});
  const planner::Keyframe stand = planner::StandKeyframe();
  RobotState base;
  base.q = stand.q;
  base.torso_position = stand.root.translation();
  base.torso_orientation = Eigen::Quaterniond(stand.root.linear());
  // One grasp where the hooks are, the torso where it is: the controller then commands the
  // measured joints (no servo error yet).
  planner::KinematicsData fk(model);
  planner::ForwardKinematics(model, stand.root, stand.q, &fk);
  planner::LadderGrasp grasp;
  for (int l = 0; l < kNumLimbs; ++l) {
    grasp.targets[l].position = fk.HookPose(static_cast<Limb>(l)).translation();
    grasp.targets[l].orientation = Eigen::Quaterniond(fk.HookPose(static_cast<Limb>(l)).linear());
  }
  planner::RootPose torso;
  torso.x = base.torso_position.x();
  torso.y = base.torso_position.y();
  torso.z = base.torso_position.z();
  grasp.torso = torso;
  planner::HybridPath path;
  path.AppendWaypoints(std::vector<planner::LadderGrasp>{grasp}, true);
  ASSERT_EQ(ladder.Accept(path.segments.back(), base).status, ControllerStatus::kRunning);
  for (Limb limb : {Limb::kLeftArm, Limb::kRightLeg}) {
    const Eigen::Vector3d weight_only = ladder.EstimateHookLoad(limb, base);
    const Eigen::Vector3d force(120.0, -40.0, 250.0);  // N, world = torso frame (level)
    const auto j = HookJacobian(model, limb, planner::LimbSegment(base.q, limb));
    RobotState loaded = base;
    auto q = planner::LimbSegment(loaded.q, limb);
    const Eigen::Matrix<double, kJointsPerLimb, 1> tau = -j.transpose() * force;
    for (int k = 0; k < kJointsPerLimb; ++k) q[k] -= tau[k] / kModelServoKp[k];
    const Eigen::Vector3d read = ladder.EstimateHookLoad(limb, loaded) - weight_only;
    // The posture moved by the servo error (up to 0.04 rad): the limb's weight and the Jacobian
    // change a little with it.
    EXPECT_LT((read - force).norm(), 0.08 * force.norm())
        << kLimbNames[LimbIndex(limb)] << ": read " << read.transpose();
  }
}

}  // namespace
}  // namespace hmp::controllers
