#include "planner/reps/rep_types.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "planner/fullbody/kneeling.h"
#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"

namespace hmp::planner {
namespace {

// Points whose coordinate-wise extremes bound a collision primitive posed by `pose` (box corners;
// sphere, cylinder and capsule centres or axis ends plus and minus the radius along each axis:
// exact for boxes, spheres and capsules, conservative for cylinders).
std::vector<Eigen::Vector3d> ExtremePoints(const CollisionGeometry& g,
                                           const Eigen::Isometry3d& pose) {
  std::vector<Eigen::Vector3d> out;
  if (g.type == GeometryType::kBox) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d c(((i & 1) ? 0.5 : -0.5) * g.size.x(),
                              ((i & 2) ? 0.5 : -0.5) * g.size.y(),
                              ((i & 4) ? 0.5 : -0.5) * g.size.z());
      out.push_back(pose * c);
    }
    return out;
  }
  const double r = g.size.x();
  std::vector<Eigen::Vector3d> centres;
  if (g.type == GeometryType::kSphere) {
    centres.push_back(pose.translation());
  } else {
    centres.push_back(pose * Eigen::Vector3d(0, 0, 0.5 * g.size.y()));
    centres.push_back(pose * Eigen::Vector3d(0, 0, -0.5 * g.size.y()));
  }
  for (const Eigen::Vector3d& c : centres) {
    for (int k = 0; k < 3; ++k) {
      out.push_back(c + r * Eigen::Vector3d::Unit(k));
      out.push_back(c - r * Eigen::Vector3d::Unit(k));
    }
  }
  return out;
}

}  // namespace

const char* ToString(ActionKind kind) {
  switch (kind) {
    case ActionKind::kBipedStep: return "biped_step";
    case ActionKind::kBipedTurn: return "biped_turn";
    case ActionKind::kBipedStairStep: return "biped_stair_step";
    case ActionKind::kSquareUp: return "square_up";
    case ActionKind::kLadderStance: return "ladder_stance";
    case ActionKind::kKneel: return "kneel";
    case ActionKind::kCrawlForward: return "crawl_forward";
    case ActionKind::kCrawlBackward: return "crawl_backward";
    case ActionKind::kCrawlTurn: return "crawl_turn";
    case ActionKind::kCrawlLadderStance: return "crawl_ladder_stance";
    case ActionKind::kStandUp: return "stand_up";
    case ActionKind::kLadderUp: return "ladder_up";
    case ActionKind::kLadderDown: return "ladder_down";
    case ActionKind::kMount: return "mount";
    case ActionKind::kDismountTop: return "dismount_top";
    case ActionKind::kDismountBottom: return "dismount_bottom";
    case ActionKind::kBipedBarStep: return "biped_bar_step";
    case ActionKind::kNumKinds: break;
  }
  return "unknown";
}

namespace {

// The nominal kneel at the origin facing +x, floor z = 0: per 0.25 m height band, the horizontal
// bounds of every collision geometry over the motion's waypoints and the midpoints between them.
std::vector<RobotGeometry::SweepBand> KneelSweep(const RobotModel& robot, double separation) {
  WholeBody body(robot);
  const Eigen::Vector2d side(0.0, 0.5 * separation);
  const Eigen::Isometry3d left = PoseFromRpy(Eigen::Vector3d(0.0, side.y(), 0.0), 0, 0, 0);
  const Eigen::Isometry3d right = PoseFromRpy(Eigen::Vector3d(0.0, -side.y(), 0.0), 0, 0, 0);
  const std::optional<BodyMotion> kneel = KneelDown(body, left, right, KneelParameters{});
  if (!kneel) return {};
  constexpr double kBand = 0.25;
  std::vector<RobotGeometry::SweepBand> bands;
  KinematicsData fk(robot);
  auto add = [&](const Eigen::Isometry3d& root, const JointVector& q) {
    ForwardKinematics(robot, root, q, &fk);
    for (const CollisionGeometry& g : robot.geometries()) {
      // The geometry's axis-aligned bounds, in every band they reach (a bounding sphere made a
      // hand's sole plate 0.14 m wide each way, and the sweep 5 cm wider than the robot).
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
      for (const Eigen::Vector3d& p : ExtremePoints(g, fk.link_pose[g.link] * g.pose)) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      for (int b = std::max(0, static_cast<int>(lo.z() / kBand));
           b <= static_cast<int>(hi.z() / kBand); ++b) {
        while (static_cast<int>(bands.size()) <= b) {
          RobotGeometry::SweepBand band;
          band.z_lo = kBand * bands.size();
          band.z_hi = band.z_lo + kBand;
          band.lo = Eigen::Vector2d::Constant(1e9);
          band.hi = -band.lo;
          bands.push_back(band);
        }
        bands[b].lo = bands[b].lo.cwiseMin(lo.head<2>());
        bands[b].hi = bands[b].hi.cwiseMax(hi.head<2>());
      }
    }
  };
  std::optional<BodyPose> stand = StandPostureAt(body, left, right);
  BodyPose before = stand ? *stand : kneel->poses.front();
  for (const BodyPose& p : kneel->poses) {
    Eigen::Isometry3d mid = p.root;
    mid.translation() = 0.5 * (p.root.translation() + before.root.translation());
    mid.linear() = Eigen::Quaterniond(before.root.linear())
                       .slerp(0.5, Eigen::Quaterniond(p.root.linear()))
                       .toRotationMatrix();
    add(mid, 0.5 * (p.q + before.q));
    add(p.root, p.q);
    before = p;
  }
  // The lowest band starts above the soles and hands on the floor: they stand there on purpose.
  if (!bands.empty()) bands.front().z_lo = 0.1;
  std::vector<RobotGeometry::SweepBand> used;
  for (const auto& b : bands) {
    if (b.lo.x() < b.hi.x()) used.push_back(b);
  }
  return used;
}

}  // namespace

RobotGeometry RobotGeometry::FromRobot(const RobotModel& robot) {
  RobotGeometry g;
  KinematicsData data(robot);
  // The walking body (see the header): the stand keyframe's upper body about its COM, torso
  // heading frame (the keyframe faces +x), every collision primitive's extremes; and how far the
  // foot's hook (the left leg's geometry near the sole's centre line) reaches ahead of the sole.
  const Keyframe stand = StandKeyframe();
  ForwardKinematics(robot, stand.root, stand.q, &data);
  {
    std::vector<bool> is_leg(robot.num_links(), false);
    for (Limb leg : {Limb::kLeftLeg, Limb::kRightLeg}) {
      for (int l = 0; l < robot.num_links(); ++l) {
        // A link belongs to a leg if its chain passes the leg's first joint.
        for (int k = l; k >= 0; k = robot.links()[k].parent) {
          if (k == robot.limb(leg).links[0]) is_leg[l] = true;
        }
      }
    }
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
    double toe = 0.0;
    const Eigen::Isometry3d sole_inv = data.SolePose(Limb::kLeftLeg).inverse();
    for (const CollisionGeometry& geom : robot.geometries()) {
      const Eigen::Isometry3d pose = data.link_pose[geom.link] * geom.pose;
      if (is_leg[geom.link]) {
        for (const Eigen::Vector3d& p : ExtremePoints(geom, sole_inv * pose)) {
          if (std::abs(p.y()) < 0.1 && p.z() < 0.2) toe = std::max(toe, p.x());
        }
        continue;
      }
      for (const Eigen::Vector3d& p : ExtremePoints(geom, pose)) {
        lo = lo.cwiseMin((p - data.com).head<2>());
        hi = hi.cwiseMax((p - data.com).head<2>());
      }
    }
    g.walk_body_min = lo - Eigen::Vector2d::Constant(g.walk_body_margin);
    g.walk_body_max = hi + Eigen::Vector2d::Constant(g.walk_body_margin);
    g.hook_ahead = toe + 0.002;
  }
  const Keyframe crawl = CrawlKeyframe();
  ForwardKinematics(robot, crawl.root, crawl.q, &data);
  // The crawl keyframe faces +x with the soles on z = 0 (the support).
  const Eigen::Vector3d com = data.com;
  g.crawl_com_height = com.z();
  for (int l = 0; l < kNumLimbs; ++l) {
    const Eigen::Vector3d sole = data.SolePose(static_cast<Limb>(l)).translation();
    g.crawl_sole[l] = (sole - com).head<2>();
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
  double top = 0.0;
  for (const auto& pose : data.link_pose) {
    const Eigen::Vector2d p = (pose.translation() - com).head<2>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    top = std::max(top, pose.translation().z());
  }
  // Link origins are joint centres; the geometry around them reaches ~0.1 m further (sole
  // plates 0.12 forward of the ankle, capsule radii 0.06, the head box and torso shell), and the
  // creep gait carries each limb and the body beyond the keyframe's pose. sim/clearance_monitor
  // measured the crawling sweep about the COM (`clearance.sweep.crawling`, crawl_2m and
  // stand_crawl_stand): arms 0.61 m ahead and 0.45 m to either side, legs 0.54 m behind, that is
  // 0.17, 0.19 and 0.22 m beyond these link origins; the margins below add 3 cm to those. On
  // planned paths (Table I goal_mid runs, which turn while crawling) the left arm swings out
  // further, 0.54 m to the left of the COM (0.46 m to the right), and the COM drifts off the
  // planned path: a start 0.5 m from a wall on its right crawled with its shoulder 3 mm from the
  // wall, 0.497 m right of the plan. The box is checked about the planned COM, so the side
  // margins hold those: 0.30 m on the left, 0.26 m on the right.
  const Eigen::Vector2d behind_and_right(0.25, 0.26), ahead_and_left(0.20, 0.30);
  g.crawl_box_min = lo - behind_and_right;
  g.crawl_box_max = hi + ahead_and_left;
  g.crawl_box_top = std::max(top + 0.15, 0.8);
  g.kneel_sweep = KneelSweep(robot, g.foot_separation);
  return g;
}

}  // namespace hmp::planner
