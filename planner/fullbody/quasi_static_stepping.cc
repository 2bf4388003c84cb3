#include "planner/fullbody/quasi_static_stepping.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "planner/kinematics/inverse_kinematics.h"

namespace hmp::planner {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// Both shoulders pitched forward (the way between hanging and carrying arms).
void SwingArmsForward(BodyPose* pose) {
  constexpr double kSwingForward = 0.6;  // rad
  for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
    pose->q[LimbIndex(arm) * kJointsPerLimb + 2] -= kSwingForward;
  }
}

}  // namespace

QuasiStaticStepper::QuasiStaticStepper(WholeBody& body, const BodyPose& start,
                                       const Isometry3d& left, const Isometry3d& right,
                                       SteppingParameters p)
    : body_(body), p_(p), feet_{left, right}, pose_(start) {
  // Shoulder joints: roll is limb joint 1, pitch joint 2 (robot_layout.h); a hanging arm rolls
  // outwards with +roll on the left and -roll on the right, and swings back with +pitch.
  for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
    const int base = LimbIndex(arm) * kJointsPerLimb;
    pose_.q[base + 1] += arm == Limb::kLeftArm ? p_.arm_out : -p_.arm_out;
    pose_.q[base + 2] += p_.arm_back;
  }
  if (p_.carry_arms) CarryArms();
}

// The arms swung forward first (straight into the carrying posture, a hanging arm's plate crossed
// the thigh beside it; rolled out, it met a stair post), then into the carrying posture; the body
// stands still meanwhile.
void QuasiStaticStepper::CarryArms() {
  SwingArmsForward(&pose_);
  motion_.Add(pose_, LimbContacts::Feet(), p_.shift_time);
  for (double side : CarrySides()) {
    if (!CarryPosture(side, &pose_)) return;
    motion_.Add(pose_, LimbContacts::Feet(), p_.shift_time);
  }
}

// Hands carried closer together than kWideCarry go there from kWideCarry, and come back out the
// same way: moved straight in or out, the plates met half way (hands 0.08 m from the middle).
std::vector<double> QuasiStaticStepper::CarrySides() const {
  constexpr double kWideCarry = 0.12;  // m
  if (p_.carry_side < kWideCarry) return {kWideCarry, p_.carry_side};
  return {p_.carry_side};
}

bool QuasiStaticStepper::CarryPosture(double side, BodyPose* pose) {
  for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
    const double s = arm == Limb::kLeftArm ? 1.0 : -1.0;
    Isometry3d hook = Isometry3d::Identity();  // level, facing forward
    hook.translation() = Vector3d(p_.carry_forward, s * side, p_.carry_up);
    const IkResult ik =
        SolveLimbPose(body_.model(), arm, hook, LimbSegment(pose->q, arm), {}, EndFrame::kHook);
    if (!ik.ok()) {
      no_carry_ = "carrying posture: " + ik.message;
      return false;
    }
    LimbSegment(pose->q, arm) = ik.q;
  }
  return true;
}

bool QuasiStaticStepper::Step(int leg, const Isometry3d& target) {
  if (!no_carry_.empty()) {
    failure_ = no_carry_;
    return false;
  }
  const int stance = 1 - leg;
  const Isometry3d from = feet_[leg];
  const double top = std::max(from.translation().z(), target.translation().z()) + p_.clearance;
  Isometry3d lifted = from, over = target;
  lifted.translation().z() = top;
  over.translation().z() = top;
  const LimbContacts both = LimbContacts::Feet(), single = LimbContacts::SingleSupport(stance);
  if (!Pose(stance, from, both, p_.shift_time, "shift") ||
      !Pose(stance, lifted, single, p_.lift_time, "lift")) {
    return false;
  }
  const double carry = (over.translation() - lifted.translation()).norm();
  const int pieces =
      p_.carry_piece > 0.0 ? std::max(1, static_cast<int>(std::ceil(carry / p_.carry_piece))) : 1;
  for (int k = 1; k <= pieces; ++k) {
    Isometry3d via = k == pieces ? over : lifted;
    const double s = static_cast<double>(k) / pieces;
    via.translation() = lifted.translation() + s * (over.translation() - lifted.translation());
    if (!Pose(stance, via, single, p_.carry_time / pieces, "carry")) return false;
  }
  return Pose(stance, target, both, p_.lower_time, "lower");
}

bool QuasiStaticStepper::Settle() {
  if (!Pose(-1, feet_[0], LimbContacts::Feet(), p_.settle_time, "settle")) return false;
  if (!p_.end_standing) return true;
  std::optional<BodyPose> stand = StandPostureAt(body_, feet_[0], feet_[1], &failure_);
  if (!stand) {
    failure_ = "stand posture: " + failure_;
    return false;
  }
  // Down the way the arms came up (swung forward, then hanging) and as slowly: lowered in 1.5 s,
  // the arms lagged their servos and an elbow swung 15 cm further out than planned, onto the
  // stair handrail's top end beside the landing (Table I start 1).
  const double arms_time = p_.carry_arms ? p_.shift_time : p_.settle_time;
  if (p_.carry_arms) {
    const std::vector<double> sides = CarrySides();
    for (std::size_t k = sides.size() - 1; k-- > 0;) {  // back out, the last side first
      if (!CarryPosture(sides[k], &pose_)) {
        failure_ = no_carry_;
        return false;
      }
      motion_.Add(pose_, LimbContacts::Feet(), arms_time);
    }
    pose_ = *stand;
    SwingArmsForward(&pose_);
    motion_.Add(pose_, LimbContacts::Feet(), arms_time);
  }
  pose_ = *stand;
  motion_.Add(pose_, LimbContacts::Feet(), arms_time);
  return true;
}

// One waypoint: the swing foot (the one not `stance`; none when stance < 0) at `swing`, the COM
// over the stance sole (or the middle of both).
bool QuasiStaticStepper::Pose(int stance, const Isometry3d& swing, const LimbContacts& contacts,
                              double duration, const char* what) {
  const int leg = stance < 0 ? -1 : 1 - stance;
  std::array<Isometry3d, 2> feet = feet_;
  if (leg >= 0) feet[leg] = swing;
  Vector2d com;
  if (stance < 0) {
    com = 0.5 * (feet[0].translation() + feet[1].translation()).head<2>();
  } else {
    // Over the stance sole, `inward` towards the other foot (the sole's own lateral axis).
    const Vector3d lateral = feet_[stance].linear().col(1);
    const double towards = stance == 0 ? -1.0 : 1.0;  // the left sole's other foot is to its right
    com = feet_[stance].translation().head<2>() + towards * p_.inward * lateral.head<2>().normalized();
  }
  const double low = std::min(feet[0].translation().z(), feet[1].translation().z());
  const double high = std::max(feet[0].translation().z(), feet[1].translation().z());
  // The stance leg carries the body: its own height decides when a foot is in the air.
  const double ref = leg >= 0 ? feet_[stance].translation().z() : high;
  double z = std::min(ref + p_.height, low + p_.max_height);
  if (leg >= 0 && swing.translation().z() > ref) z = std::min(z, ref + p_.max_height);
  const double ya = HeadingOf(feet[0].linear()), yb = HeadingOf(feet[1].linear());
  const double yaw = std::atan2(std::sin(ya) + std::sin(yb), std::cos(ya) + std::cos(yb));
  Isometry3d root = PoseFromRpy(
      Vector3d(pose_.root.translation().x(), pose_.root.translation().y(), z), 0.0, p_.lean, yaw);
  const std::string label = std::string(what) + " (waypoint " + std::to_string(motion_.poses.size()) + ")";
  auto solve = [&](const Isometry3d& r) {
    // The legs seeded from the stand posture, not the last pose: the IK takes the swivel (the
    // knee's turn about the hip-ankle line) nearest its seed, and waypoint after waypoint the
    // bent swing leg twisted 0.35-0.5 rad (hip yaw against ankle yaw) until the thighs met
    // (stairs with 0.35 m treads). From the stand posture the knees point where the feet do.
    JointVector seed = pose_.q;
    seed.head<2 * kJointsPerLimb>() = body_.stand().q.head<2 * kJointsPerLimb>();
    return body_.Solve(r, {{Limb::kLeftLeg, feet[0]}, {Limb::kRightLeg, feet[1]}}, {}, seed,
                       &failure_);
  };
  // Lower the root until both legs reach (the balance moves the root over the stance foot, so the
  // trailing leg's horizontal reach is only known after balancing).
  std::optional<BodyPose> balanced;
  for (int tries = 0; tries <= 20 && !balanced; ++tries) {
    balanced = body_.Balance(root, com, solve);
    root.translation().z() -= 0.02;
  }
  if (!balanced) {
    failure_ = label + ": " + failure_;
    return false;
  }
  if ((balanced->root.translation() - pose_.root.translation()).norm() > 0.3) {
    // A long root move (e.g. onto a landing): an intermediate whole-body pose halfway, the swing
    // foot halfway along its move too.
    Isometry3d mid = balanced->root;
    mid.translation() = 0.5 * (balanced->root.translation() + pose_.root.translation());
    std::array<Isometry3d, 2> mid_feet = feet;
    if (leg >= 0) {
      mid_feet[leg].translation() = 0.5 * (feet[leg].translation() + feet_[leg].translation());
      mid_feet[leg].translation().z() =
          std::max(feet[leg].translation().z(), feet_[leg].translation().z());
    }
    std::optional<JointVector> qm = body_.Solve(
        mid, {{Limb::kLeftLeg, mid_feet[0]}, {Limb::kRightLeg, mid_feet[1]}}, {}, pose_.q, &failure_);
    if (!qm) {
      failure_ = label + " (halfway): " + failure_;
      return false;
    }
    motion_.Add({mid, *qm}, contacts, 0.5 * duration);
    duration *= 0.5;
  }
  pose_ = *balanced;
  feet_ = feet;
  motion_.Add(pose_, contacts, duration);
  return true;
}

}  // namespace hmp::planner
