#include "planner/fullbody/kneeling.h"

#include <cmath>

namespace hmp::planner {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// Mean heading of two soles (circular mean).
double MeanHeading(const Isometry3d& a, const Isometry3d& b) {
  const double ya = HeadingOf(a.linear()), yb = HeadingOf(b.linear());
  return std::atan2(std::sin(ya) + std::sin(yb), std::cos(ya) + std::cos(yb));
}

// The keyframe `k` moved rigidly so that its two leg soles' midpoint lands on `mid`, turned to
// heading `yaw` about z.
Isometry3d PlaceKeyframe(WholeBody& body, const Keyframe& k, const Vector3d& mid, double yaw) {
  const auto soles = body.Soles(k.root, k.q);
  const Vector3d kf_mid = 0.5 * (soles[0].translation() + soles[1].translation());
  Isometry3d t = Isometry3d::Identity();
  t.translation() = mid;
  t.linear() = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
  Isometry3d to_origin = Isometry3d::Identity();
  to_origin.translation() = -kf_mid;
  return t * to_origin * k.root;
}

SoleTargets Legs(const Isometry3d& left, const Isometry3d& right) {
  return {{Limb::kLeftLeg, left}, {Limb::kRightLeg, right}};
}

}  // namespace

std::pair<Isometry3d, Isometry3d> StanceSoles(const Vector2d& mid, double yaw, double floor_z,
                                              double separation) {
  const Vector2d side = Eigen::Rotation2Dd(yaw) * Vector2d(0.0, 0.5 * separation);
  const Isometry3d l = PoseFromRpy(Vector3d(mid.x() + side.x(), mid.y() + side.y(), floor_z), 0, 0, yaw);
  const Isometry3d r = PoseFromRpy(Vector3d(mid.x() - side.x(), mid.y() - side.y(), floor_z), 0, 0, yaw);
  return {l, r};
}

std::optional<BodyPose> StandPostureAt(WholeBody& body, const Isometry3d& left,
                                       const Isometry3d& right, std::string* why) {
  const double yaw = MeanHeading(left, right);
  const Vector3d mid = 0.5 * (left.translation() + right.translation());
  Isometry3d root = PlaceKeyframe(body, body.stand(), mid, yaw);
  auto solve = [&](const Isometry3d& r) {
    return body.Solve(r, Legs(left, right), {}, body.stand().q, why);
  };
  // A staggered or uneven stance is out of the straight-kneed keyframe's reach: lower the root
  // until both legs reach (the walking controller crouches the same way).
  for (int tries = 0; tries <= 15; ++tries, root.translation().z() -= 0.01) {
    if (std::optional<BodyPose> pose = body.Balance(root, mid.head<2>(), solve)) return pose;
  }
  return std::nullopt;
}

std::optional<BodyMotion> KneelDown(WholeBody& body, const Isometry3d& left, const Isometry3d& right,
                                    const KneelParameters& p, std::string* why) {
  const double yaw = MeanHeading(left, right);
  const Vector3d mid = 0.5 * (left.translation() + right.translation());
  const double floor_z = mid.z();
  const Eigen::Matrix3d heading = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
  // The crawl posture with its hind soles' midpoint on the feet midpoint.
  const Isometry3d crawl_root = PlaceKeyframe(body, body.crawl(), mid, yaw);
  const auto crawl_soles = body.Soles(crawl_root, body.crawl().q);

  std::optional<BodyPose> stand = StandPostureAt(body, left, right, why);
  if (!stand) return std::nullopt;
  BodyMotion motion;
  BodyPose pose = *stand;
  const Vector2d com_target = mid.head<2>() + (heading * Vector3d(0.02, 0.0, 0.0)).head<2>();
  const double z0 = stand->root.translation().z();
  const double z1 = floor_z + p.touch_down_height;
  for (int k = 1; k <= p.squat_steps; ++k) {
    const double s = static_cast<double>(k) / p.squat_steps;
    const Isometry3d root = PoseFromRpy(
        Vector3d(pose.root.translation().x(), pose.root.translation().y(), z0 + (z1 - z0) * s), 0.0,
        p.touch_down_pitch * s, yaw);
    // The arms swing in joint space from standing to crawling; the legs hold the soles.
    JointVector seed = pose.q;
    const JointVector arms = body.stand().q + s * (body.crawl().q - body.stand().q);
    seed.segment<2 * kJointsPerLimb>(2 * kJointsPerLimb) = arms.segment<2 * kJointsPerLimb>(2 * kJointsPerLimb);
    auto solve = [&](const Isometry3d& r) { return body.Solve(r, Legs(left, right), {}, seed, why); };
    std::optional<BodyPose> balanced = body.Balance(root, com_target, solve);
    if (!balanced) return std::nullopt;
    pose = *balanced;
    LimbContacts contacts = LimbContacts::Feet();
    if (k == p.squat_steps) {
      // Hands straight down onto the floor, flat and turned as in the crawl posture.
      const auto soles = body.Soles(pose.root, pose.q);
      SoleTargets all = Legs(left, right);
      for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
        const int l = LimbIndex(arm);
        Isometry3d hand = crawl_soles[l];
        hand.translation() = Vector3d(soles[l].translation().x(), soles[l].translation().y(),
                                      crawl_soles[l].translation().z());
        all.push_back({arm, hand});
      }
      std::optional<JointVector> q = body.Solve(pose.root, all, {}, pose.q, why);
      if (!q) return std::nullopt;
      pose.q = *q;
      contacts = LimbContacts::AllFours();
    }
    motion.Add(pose, contacts, p.step_time);
  }
  // Phase B: all four soles fixed; the root moves to the crawl pose.
  const auto planted = body.Soles(pose.root, pose.q);
  const Isometry3d touch_root = pose.root;
  for (int k = 1; k <= p.settle_steps; ++k) {
    const double s = static_cast<double>(k) / p.settle_steps;
    Isometry3d r = Isometry3d::Identity();
    r.translation() = touch_root.translation() + s * (crawl_root.translation() - touch_root.translation());
    r.linear() = Eigen::Quaterniond(touch_root.linear())
                     .slerp(s, Eigen::Quaterniond(crawl_root.linear()))
                     .toRotationMatrix();
    SoleTargets all;
    for (int l = 0; l < kNumLimbs; ++l) all.push_back({static_cast<Limb>(l), planted[l]});
    std::optional<JointVector> q = body.Solve(r, all, {}, pose.q, why);
    if (!q) return std::nullopt;
    pose = {r, *q};
    motion.Add(pose, LimbContacts::AllFours(), p.step_time);
  }
  return motion;
}

std::optional<BodyMotion> StandUp(WholeBody& body, const Isometry3d& left, const Isometry3d& right,
                                  const KneelParameters& p, std::string* why) {
  std::optional<BodyMotion> down = KneelDown(body, left, right, p, why);
  if (!down) return std::nullopt;
  std::optional<BodyPose> stand = StandPostureAt(body, left, right, why);
  if (!stand) return std::nullopt;
  // Backwards: the poses before the last, then the stand posture; each move keeps the duration
  // of the forward move it undoes, with the contacts the two ends share.
  BodyMotion up;
  const int n = static_cast<int>(down->poses.size());
  for (int i = n - 2; i >= 0; --i) {
    up.Add(down->poses[i], down->contacts[i], *down->waypoints[i + 1].duration);
  }
  up.Add(*stand, LimbContacts::Feet(), *down->waypoints.front().duration);
  return up;
}

}  // namespace hmp::planner
