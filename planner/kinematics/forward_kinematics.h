#pragma once
// Forward kinematics of the whole robot (floating torso + 30 joints) and of one limb.
// Frames: world z up; the torso frame is the floating base (the MJCF free joint's frame, at hip
// level). All lengths in metres, angles in radians, quaternions unit (w, x, y, z).

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "planner/kinematics/robot_model.h"
#include "planner/path/robot_layout.h"

namespace hmp::planner {

// The 30 actuated joints in robot_layout.h order: 28 limb joints (limb-major), then the head.
using JointVector = Eigen::Matrix<double, kNumActuatedJoints, 1>;
// The 7 joints of one limb, root to tip.
using LimbJoints = Eigen::Matrix<double, kJointsPerLimb, 1>;

// The 7 joints of `limb` inside a 30-joint vector (read and write views).
inline auto LimbSegment(JointVector& q, Limb limb) {
  return q.segment<kJointsPerLimb>(LimbIndex(limb) * kJointsPerLimb);
}
inline auto LimbSegment(const JointVector& q, Limb limb) {
  return q.segment<kJointsPerLimb>(LimbIndex(limb) * kJointsPerLimb);
}

// Root pose from position and (normalised here) orientation.
Eigen::Isometry3d MakePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation);

// Caller-owned scratch and result of ForwardKinematics (the Data half of Model/Data). Sized once
// for a model; ForwardKinematics then allocates nothing.
class KinematicsData {
 public:
  explicit KinematicsData(const RobotModel& model);

  // World pose of every link, indexed as RobotModel::links().
  std::vector<Eigen::Isometry3d> link_pose;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // whole-body centre of mass, world frame
  double mass = 0.0;                              // total mass (kg)

  const Eigen::Isometry3d& SolePose(Limb limb) const {
    return link_pose[sole_link_[LimbIndex(limb)]];
  }
  const Eigen::Isometry3d& HookPose(Limb limb) const {
    return link_pose[hook_link_[LimbIndex(limb)]];
  }
  const Eigen::Isometry3d& RootPose() const { return link_pose[0]; }

 private:
  std::array<int, kNumLimbs> sole_link_{};
  std::array<int, kNumLimbs> hook_link_{};
};

// World transforms of all links (incl. the sole/hook frames), whole-body COM and mass.
// `data` must have been constructed for `model`.
void ForwardKinematics(const RobotModel& model, const Eigen::Isometry3d& root_pose,
                       const JointVector& q, KinematicsData* data);
void ForwardKinematics(const RobotModel& model, const Eigen::Vector3d& root_position,
                       const Eigen::Quaterniond& root_orientation, const JointVector& q,
                       KinematicsData* data);

// The limb's frames in the torso frame for its 7 joint values: the sole frame, the hook frame,
// and the last link (ankle/wrist centre, oriented like the sole).
Eigen::Isometry3d LimbFk(const RobotModel& model, Limb limb, const LimbJoints& q);
Eigen::Isometry3d LimbHookFk(const RobotModel& model, Limb limb, const LimbJoints& q);
Eigen::Isometry3d LimbTipFk(const RobotModel& model, Limb limb, const LimbJoints& q);

// Joint frames of one limb in the torso frame: frames[j] is the frame of the child link of limb
// joint j (at q), whose axis RobotModel::links()[...].axis is expressed in it.
void LimbFrames(const RobotModel& model, Limb limb, const LimbJoints& q,
                std::array<Eigen::Isometry3d, kJointsPerLimb>* frames);

// Joint values of the MJCF keyframes, for tests and nominal poses: legs bent / arms hanging
// ("stand") and on all fours ("crawl"), with the root poses from models/mhi_humanoid.xml.
struct Keyframe {
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  JointVector q = JointVector::Zero();
};
Keyframe StandKeyframe();
Keyframe CrawlKeyframe();

}  // namespace hmp::planner
