#pragma once
// Quasi-static full-body stepping (the stair steps of a multi-modal path, and any footstep the
// walking controller cannot take): per step, shift the COM over the stance sole, lift the swing
// foot, carry it over, set it down, so that the COM is over the stance sole whenever a foot is in
// the air. The arms hold their standing posture (or carry the hands in front of the chest:
// SteppingParameters::carry_arms); the torso faces the feet's mean heading, leaning
// forward by `lean`. Root height follows the feet: `height` above the stance sole, but never more
// than `max_height` above the lower sole (the lower leg's reach). Any heading, any face height.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "planner/fullbody/kneeling.h"

namespace hmp::planner {

struct SteppingParameters {
  double height = 0.84;      // m, torso frame above the stance sole
  double max_height = 0.90;  // m, torso frame above the lower sole at most
  double clearance = 0.06;   // m, swing sole above the higher of its two faces
  double lean = 0.25;        // rad, torso pitch
  double inward = 0.02;      // m, single-support COM target: from the stance sole towards the other
  double shift_time = 4.0, lift_time = 1.0, carry_time = 1.4, lower_time = 1.0;
  double settle_time = 1.5;
  // Arm posture while stepping, from the standing one: shoulder pitch backwards and roll outwards
  // (rad), so that a thigh lifted onto a high tread clears the hanging hand.
  double arm_back = 0.0;
  double arm_out = 0.0;
  // Instead, the hands carried in front of the chest (hook site in the torso frame: forward, to
  // the side, up; the dismount's carrying posture): clear of the thighs a high step lifts, and
  // inside the shoulders, clear of handrails and posts beside the stairs. 0.45 m forward keeps the
  // plates 4 cm ahead of the torso shell.
  bool carry_arms = false;
  double carry_forward = 0.45, carry_side = 0.17, carry_up = 0.30;
  // Settle() ends in the stand posture (what the walking controller starts from best: walking
  // on from the leaned settle pose, an arm touched the stairs' handrail). Off, it ends leaned with
  // the COM between the feet (the stairs_up fixture: the joint-trajectory controller alone holds
  // that pose still sooner; in the stand posture 3 of 6 seeds still moved 5 s after the end).
  bool end_standing = true;
  // The swing foot is carried in straight pieces of at most this length (m; 0: one piece): the
  // joint-space interpolation between far-apart waypoints lets the foot sag below the straight
  // line (the knee straightens half way), which the validity check sees. Every piece is its own
  // minimum-jerk move, so the foot pauses between them.
  double carry_piece = 0.12;
};

class QuasiStaticStepper {
 public:
  // Starts from `start` (the robot standing with its soles at `left` / `right`).
  QuasiStaticStepper(WholeBody& body, const BodyPose& start, const Eigen::Isometry3d& left,
                     const Eigen::Isometry3d& right, SteppingParameters p);

  // Moves leg 0 (left) or 1 (right) so that its sole lands at `target` (flat). False, with the
  // reason, when a pose has no whole-body IK solution.
  bool Step(int leg, const Eigen::Isometry3d& target);
  // Both feet down: the COM to the middle of the feet, then (end_standing) the stand posture.
  bool Settle();

  const BodyMotion& motion() const { return motion_; }
  const std::string& failure() const { return failure_; }

 private:
  void CarryArms();
  // The hands' distances from the middle on the way into the carrying posture (the last one is
  // carry_side).
  std::vector<double> CarrySides() const;
  // The arms of `pose` in the carrying posture with the hands `side` from the middle; false (and
  // no_carry_) without an IK solution.
  bool CarryPosture(double side, BodyPose* pose);
  // One waypoint holding `contacts` once reached (the swing foot has landed after "lower").
  bool Pose(int stance, const Eigen::Isometry3d& swing, const LimbContacts& contacts,
            double duration, const char* what);

  WholeBody& body_;
  SteppingParameters p_;
  std::array<Eigen::Isometry3d, 2> feet_;
  BodyPose pose_;
  BodyMotion motion_;
  std::string failure_;
  std::string no_carry_;  // why the carrying posture has no IK solution (carry_arms)
};

}  // namespace hmp::planner
