#include "planner/fullbody/whole_body_motion.h"

#include <algorithm>
#include <cmath>

namespace hmp::planner {

using Eigen::Isometry3d;
using Eigen::Vector3d;

Isometry3d PoseFromRpy(const Vector3d& p, double roll, double pitch, double yaw) {
  Isometry3d t = Isometry3d::Identity();
  t.translation() = p;
  t.linear() = (Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

RootPose ToRootPose(const Isometry3d& t) {
  const Eigen::Matrix3d r = t.linear();
  RootPose p;
  p.x = t.translation().x();
  p.y = t.translation().y();
  p.z = t.translation().z();
  const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
  p.pitch = std::atan2(-r(2, 0), cos_pitch);
  if (cos_pitch < 1e-9) {
    // Pitched +-90 degrees (the crawl posture's torso lies flat): roll and yaw turn about the
    // same axis and the usual formulas read rounding noise; roll = 0 and all of the turn in yaw
    // recomposes R exactly (r01 = -sin(yaw) and r11 = cos(yaw) there). Reading the noise put
    // kneels at 120 and 240 degrees 0.22-0.29 m off their crawl pose.
    p.roll = 0.0;
    p.yaw = std::atan2(-r(0, 1), r(1, 1));
    return p;
  }
  p.roll = std::atan2(r(2, 1), r(2, 2));
  p.yaw = std::atan2(r(1, 0), r(0, 0));
  return p;
}

Isometry3d ToIsometry(const RootPose& p) {
  return PoseFromRpy(p.Position(), p.roll, p.pitch, p.yaw);
}

Isometry3d SolePose(const FootPose& f) {
  return PoseFromRpy(Vector3d(f.x, f.y, f.z), 0, 0, f.yaw);
}

double HeadingOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

FullBodyWaypoint MakeWaypoint(const Isometry3d& root, const JointVector& q,
                              std::optional<double> duration) {
  FullBodyWaypoint w;
  w.root = ToRootPose(root);
  for (int i = 0; i < kNumLimbJoints; ++i) w.joints[i] = q[i];
  w.duration = duration;
  return w;
}

JointVector JointsOf(const FullBodyWaypoint& w, const JointVector& head_from) {
  JointVector q = head_from;
  for (int i = 0; i < kNumLimbJoints; ++i) q[i] = w.joints[i];
  return q;
}

WholeBody::WholeBody(const RobotModel& model)
    : model_(model), fk_(model), stand_(StandKeyframe()), crawl_(CrawlKeyframe()) {}

std::array<Isometry3d, kNumLimbs> WholeBody::Soles(const Isometry3d& root, const JointVector& q) {
  ForwardKinematics(model_, root, q, &fk_);
  std::array<Isometry3d, kNumLimbs> s;
  for (int l = 0; l < kNumLimbs; ++l) s[l] = fk_.SolePose(static_cast<Limb>(l));
  return s;
}

Vector3d WholeBody::Com(const Isometry3d& root, const JointVector& q) {
  ForwardKinematics(model_, root, q, &fk_);
  return fk_.com;
}

std::optional<JointVector> WholeBody::Solve(const Isometry3d& root, const SoleTargets& soles,
                                            const HookTargets& hooks, const JointVector& seed,
                                            std::string* why) const {
  std::vector<LimbTarget> targets;
  for (const auto& [limb, pose] : soles) {
    LimbTarget t;
    t.limb = limb;
    t.kind = LimbTarget::Kind::kSolePose;
    t.pose = pose;
    targets.push_back(t);
  }
  for (const auto& [limb, p] : hooks) {
    LimbTarget t;
    t.limb = limb;
    t.kind = LimbTarget::Kind::kHookPosition;
    t.pose.translation() = p;
    targets.push_back(t);
  }
  IkOptions options;
  options.position_tolerance = 1e-6;
  options.orientation_tolerance = 1e-6;
  const WholeBodyIkResult ik = SolveWholeBodyIk(model_, root, targets, seed, options);
  if (!ik.ok()) {
    if (why != nullptr) *why = "IK: " + ik.message;
    return std::nullopt;
  }
  return ik.q;
}

std::optional<BodyPose> WholeBody::Balance(Isometry3d root, const Eigen::Vector2d& com_xy,
                                           const PostureSolver& solve) {
  std::optional<JointVector> q = solve(root);
  if (!q) return std::nullopt;
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d err = com_xy - Com(root, *q).head<2>();
    if (err.norm() < 1e-4) break;
    root.translation().head<2>() += err;
    q = solve(root);
    if (!q) return std::nullopt;
  }
  return BodyPose{root, *q};
}

}  // namespace hmp::planner
