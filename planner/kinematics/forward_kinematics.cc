#include "planner/kinematics/forward_kinematics.h"

#include <cmath>

namespace hmp::planner {
namespace {

// Joint transform of link i at joint value q (identity rotation for fixed joints).
inline Eigen::Isometry3d JointTransform(const LinkInfo& link, double q) {
  if (link.joint_type == JointType::kFixed) return link.joint_origin;
  Eigen::Isometry3d t = link.joint_origin;
  t.linear() = t.linear() * Eigen::AngleAxisd(q, link.axis).toRotationMatrix();
  return t;
}

}  // namespace

Eigen::Isometry3d MakePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = orientation.normalized().toRotationMatrix();
  t.translation() = position;
  return t;
}

KinematicsData::KinematicsData(const RobotModel& model)
    : link_pose(model.num_links(), Eigen::Isometry3d::Identity()) {
  for (int l = 0; l < kNumLimbs; ++l) {
    sole_link_[l] = model.limb(static_cast<Limb>(l)).sole_link;
    hook_link_[l] = model.limb(static_cast<Limb>(l)).hook_link;
  }
}

void ForwardKinematics(const RobotModel& model, const Eigen::Isometry3d& root_pose,
                       const JointVector& q, KinematicsData* data) {
  const std::vector<LinkInfo>& links = model.links();
  data->link_pose[0] = root_pose;
  Eigen::Vector3d weighted = root_pose * links[0].com * links[0].mass;
  double mass = links[0].mass;
  for (int i = 1; i < model.num_links(); ++i) {
    const LinkInfo& link = links[i];
    const double qi = link.actuated_index >= 0 ? q[link.actuated_index] : 0.0;
    data->link_pose[i] = data->link_pose[link.parent] * JointTransform(link, qi);
    if (link.mass > 0.0) {
      weighted += link.mass * (data->link_pose[i] * link.com);
      mass += link.mass;
    }
  }
  data->mass = mass;
  data->com = weighted / mass;
}

void ForwardKinematics(const RobotModel& model, const Eigen::Vector3d& root_position,
                       const Eigen::Quaterniond& root_orientation, const JointVector& q,
                       KinematicsData* data) {
  ForwardKinematics(model, MakePose(root_position, root_orientation), q, data);
}

void LimbFrames(const RobotModel& model, Limb limb, const LimbJoints& q,
                std::array<Eigen::Isometry3d, kJointsPerLimb>* frames) {
  const LimbChain& chain = model.limb(limb);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int j = 0; j < kJointsPerLimb; ++j) {
    t = t * JointTransform(model.links()[chain.links[j]], q[j]);
    (*frames)[j] = t;
  }
}

Eigen::Isometry3d LimbTipFk(const RobotModel& model, Limb limb, const LimbJoints& q) {
  std::array<Eigen::Isometry3d, kJointsPerLimb> frames;
  LimbFrames(model, limb, q, &frames);
  return frames.back();
}

Eigen::Isometry3d LimbFk(const RobotModel& model, Limb limb, const LimbJoints& q) {
  Eigen::Isometry3d t = LimbTipFk(model, limb, q);
  t.translation() += t.linear() * model.limb(limb).sole_offset;
  return t;
}

Eigen::Isometry3d LimbHookFk(const RobotModel& model, Limb limb, const LimbJoints& q) {
  Eigen::Isometry3d t = LimbTipFk(model, limb, q);
  t.translation() += t.linear() * model.limb(limb).hook_offset;
  return t;
}

// Mirrors stand_pose()/crawl_pose() of tools/model/gen_mhi_humanoid.py; the sim agreement test
// checks these against the MJCF keyframes.
Keyframe StandKeyframe() {
  constexpr double kKnee = 0.30, kUpper = 0.40, kAnkleToSole = 0.08, kHipDrop = 0.06;
  Keyframe k;
  for (Limb limb : {Limb::kLeftLeg, Limb::kRightLeg}) {
    LimbSegment(k.q, limb) << 0, 0, -kKnee / 2, kKnee, -kKnee / 2, 0, 0;
  }
  for (Limb limb : {Limb::kLeftArm, Limb::kRightArm}) {
    LimbSegment(k.q, limb) << 0, 0, 0.05, 0.15, 0, 0, 0;
  }
  k.root.translation() =
      Eigen::Vector3d(0, 0, 2 * kUpper * std::cos(kKnee / 2) + kAnkleToSole + kHipDrop);
  return k;
}

Keyframe CrawlKeyframe() {
  constexpr double kHeight = 0.66, kUpper = 0.40, kAnkleToSole = 0.08;
  const double a = std::acos((kHeight - kAnkleToSole) / (2 * kUpper));
  Keyframe k;
  for (int l = 0; l < kNumLimbs; ++l) {
    LimbSegment(k.q, static_cast<Limb>(l)) << 0, 0, -M_PI / 2 - a, 2 * a, -a, 0, 0;
  }
  k.q[kNumLimbJoints + 1] = -0.6;  // head pitch
  k.root = MakePose(Eigen::Vector3d(0, 0, kHeight),
                    Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY())));
  return k;
}

}  // namespace hmp::planner
