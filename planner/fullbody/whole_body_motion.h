#pragma once
// Whole-body motion for the full-body representation (paper, Section "Low-Dimensional
// Representations", full-body part): the robot's kinematics and nominal postures (the stand and
// crawl keyframes the controllers use), whole-body IK for a root pose and end-effector targets,
// and COM balancing of the root over a support point, the core of every quasi-static motion the
// planner generates (kneeling, standing up, stair steps) and of the fixture tools.
//
// Not thread-safe: a WholeBody owns FK scratch; give each thread its own.

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/inverse_kinematics.h"
#include "planner/kinematics/robot_model.h"
#include "planner/path/hybrid_path.h"

namespace hmp::planner {

// R = Rz(yaw) Ry(pitch) Rx(roll), as RootPose.
Eigen::Isometry3d PoseFromRpy(const Eigen::Vector3d& p, double roll, double pitch, double yaw);
RootPose ToRootPose(const Eigen::Isometry3d& pose);
// A footstep's sole frame: at the foot's position, turned by its heading, flat.
Eigen::Isometry3d SolePose(const FootPose& foot);
Eigen::Isometry3d ToIsometry(const RootPose& pose);
// Heading about world z of a frame's x axis (soles) projected on the ground.
double HeadingOf(const Eigen::Matrix3d& rotation);

FullBodyWaypoint MakeWaypoint(const Eigen::Isometry3d& root, const JointVector& q,
                              std::optional<double> duration = std::nullopt);
JointVector JointsOf(const FullBodyWaypoint& w, const JointVector& head_from);

using SoleTargets = std::vector<std::pair<Limb, Eigen::Isometry3d>>;
using HookTargets = std::vector<std::pair<Limb, Eigen::Vector3d>>;

// A whole-body pose: root and joints.
struct BodyPose {
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  JointVector q = JointVector::Zero();
};

class WholeBody {
 public:
  explicit WholeBody(const RobotModel& model);

  const RobotModel& model() const { return model_; }
  const Keyframe& stand() const { return stand_; }
  const Keyframe& crawl() const { return crawl_; }

  std::array<Eigen::Isometry3d, kNumLimbs> Soles(const Eigen::Isometry3d& root,
                                                 const JointVector& q);
  Eigen::Vector3d Com(const Eigen::Isometry3d& root, const JointVector& q);

  // Whole-body IK: full sole poses and hook positions in the world; untargeted joints keep the
  // seed. nullopt with `why` naming the limb and the IK status when a target is out of reach.
  std::optional<JointVector> Solve(const Eigen::Isometry3d& root, const SoleTargets& soles,
                                   const HookTargets& hooks, const JointVector& seed,
                                   std::string* why = nullptr) const;

  // Moves the root horizontally until the COM's ground projection is `com_xy`, re-solving the
  // posture with `solve(root)` each step (a fixed point that converges in a few steps: the COM
  // moves almost rigidly with the root). nullopt when `solve` fails on the way.
  using PostureSolver = std::function<std::optional<JointVector>(const Eigen::Isometry3d&)>;
  std::optional<BodyPose> Balance(Eigen::Isometry3d root, const Eigen::Vector2d& com_xy,
                                  const PostureSolver& solve);

 private:
  const RobotModel& model_;
  KinematicsData fk_;
  Keyframe stand_, crawl_;
};

}  // namespace hmp::planner
