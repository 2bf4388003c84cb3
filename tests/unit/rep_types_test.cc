#include "planner/reps/rep_types.h"

#include <gtest/gtest.h>

#include <string>

#include "planner/kinematics/robot_model.h"

namespace hmp::planner {
namespace {

// The walking body and the foot's hook come from the robot's collision geometry (the stand keyframe),
// and the defaults (used without a robot model) agree with them.
TEST(RobotGeometry, WalkingBodyAndToeFromTheRobot) {
  const RobotModel robot =
      RobotModel::LoadUrdf(std::string(HMP_SOURCE_DIR) + "/models/mhi_humanoid.urdf");
  const RobotGeometry g = RobotGeometry::FromRobot(robot);
  const double m = g.walk_body_margin;
  // About the COM, torso heading frame: the arms' plates 0.199 m behind, the torso shell
  // 0.135 m ahead, the arms' plates 0.335 m to either side (models/mhi_humanoid.xml).
  EXPECT_NEAR(g.walk_body_min.x(), -0.199 - m, 0.003);
  EXPECT_NEAR(g.walk_body_max.x(), 0.135 + m, 0.003);
  EXPECT_NEAR(g.walk_body_min.y(), -0.335 - m, 0.003);
  EXPECT_NEAR(g.walk_body_max.y(), 0.335 + m, 0.003);
  // The foot's hook tip 0.193 m ahead of the sole centre (+2 mm).
  EXPECT_NEAR(g.hook_ahead, 0.195, 0.003);
  const RobotGeometry d;
  EXPECT_LT((g.walk_body_min - d.walk_body_min).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_LT((g.walk_body_max - d.walk_body_max).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_NEAR(g.hook_ahead, d.hook_ahead, 0.003);
}

}  // namespace
}  // namespace hmp::planner
