#pragma once
// Inverse kinematics of one 7-DoF limb, and the planner's whole-body ("full-body IK motions for
// the root") helper built from it.
//
// Design. Every limb is S-R-S: three intersecting hip axes (yaw z, roll x, pitch y), a knee
// (pitch y) and three intersecting ankle axes (pitch y, roll x, yaw z) — checked when the
// RobotModel loads. So a full sole (or hook) pose target is solved in closed form:
//   1. ankle centre a = target position - R_target * frame offset; d = a - hip centre;
//   2. knee angle from |d| by the law of cosines (both signs tried: the knee range reaches -5 deg);
//   3. the hip rotation must turn the thigh-shank vector onto d; the remaining freedom is the
//      swivel angle phi about d: R_hip = Rot(d, phi) * R0. For a given phi the hip angles are the
//      Z-X-Y Euler angles of R_hip and the ankle angles the Y-X-Z Euler angles of
//      (R_hip Ry(knee))^T R_target — exact, so the pose residual is rounding only (~1e-15);
//   4. phi is either given (IkOptions::swivel) or chosen: the in-limit phi whose joints are nearest
//      the seed (its own swivel if in limits, else the best of a 72-sample sweep; then golden
//      section around it).
// Targets that constrain fewer than 6 DoF (hook position only; sole position + yaw only) leave
// 3-4 redundant DoF and are solved by damped least squares (Levenberg-Marquardt with adaptive
// damping), joints clamped to their limits with limit-blocked joints removed from the step,
// from the seed and then from a few fixed nominal seeds (deterministic).
// Sole position + yaw first tries the exact solver with the seed's sole tilt (then flat), and
// after a failed DLS sweeps the tilt on a 20-degree grid with the exact solver.
// Every solver returns a status (never a bare bool), a message, the best joints found (always
// within limits) and their residual; kOutOfReach when the target is farther than the limb can
// reach (the joints then point the limb at it), kJointLimits when reachable by the geometry but
// not within the joint ranges, kNoConvergence when DLS stalls.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"

namespace hmp::planner {

enum class IkStatus { kSuccess, kOutOfReach, kJointLimits, kNoConvergence };
const char* ToString(IkStatus status);

struct IkOptions {
  double position_tolerance = 1e-9;     // m, success threshold
  double orientation_tolerance = 1e-9;  // rad (full pose or yaw)
  // Analytic solver: fixed swivel angle (rad) about the hip-ankle line; unset = nearest the seed.
  // phi = 0 is the minimal rotation taking the (zero-yaw, zero-roll) limb onto the target line.
  std::optional<double> swivel;
  int swivel_samples = 72;
  // DLS solver.
  int max_iterations = 100;  // per start
  int max_restarts = 4;      // extra starts from fixed nominal seeds after the caller's seed
};

struct IkResult {
  IkStatus status = IkStatus::kNoConvergence;
  std::string message;
  LimbJoints q = LimbJoints::Zero();  // best joints found, always within the joint limits
  double position_error = 0.0;        // m, at q
  double orientation_error = 0.0;     // rad at q: angle for pose targets, |yaw error| for yaw
  int iterations = 0;                 // DLS iterations (0 for the analytic solver)
  bool ok() const { return status == IkStatus::kSuccess; }
};

// Which limb frame a target refers to (the `<limb>_sole` / `<limb>_hook` frames).
enum class EndFrame { kSole, kHook };

// Full pose of the sole (or hook) frame in the torso frame. Analytic.
IkResult SolveLimbPose(const RobotModel& model, Limb limb, const Eigen::Isometry3d& target,
                       const LimbJoints& seed, const IkOptions& options = {},
                       EndFrame frame = EndFrame::kSole);

// Position only of the hook frame (or sole frame) in the torso frame. DLS.
IkResult SolveLimbPosition(const RobotModel& model, Limb limb, const Eigen::Vector3d& target,
                           const LimbJoints& seed, const IkOptions& options = {},
                           EndFrame frame = EndFrame::kHook);

// Sole position plus yaw only (roll and pitch free), in the torso frame. The yaw is the heading
// of the sole's x axis about the z axis of `yaw_frame` (its rotation in the torso frame; identity
// = torso z, the whole-body helper passes the world's). DLS.
IkResult SolveSolePositionYaw(const RobotModel& model, Limb limb, const Eigen::Vector3d& target,
                              double yaw, const LimbJoints& seed, const IkOptions& options = {},
                              const Eigen::Matrix3d& yaw_frame = Eigen::Matrix3d::Identity());

// One limb's target for the whole-body helper, in the WORLD frame.
struct LimbTarget {
  enum class Kind { kSolePose, kHookPosition, kSolePositionYaw };
  Limb limb = Limb::kLeftLeg;
  Kind kind = Kind::kSolePose;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // position used by all kinds
  double yaw = 0.0;  // kSolePositionYaw: heading about world z (rad)
};

struct WholeBodyIkResult {
  IkStatus status = IkStatus::kSuccess;  // the worst limb's status (kSuccess if all succeed)
  std::string message;
  JointVector q = JointVector::Zero();  // seed with the targeted limbs replaced
  std::vector<IkResult> limbs;          // one per target, same order
  bool ok() const { return status == IkStatus::kSuccess; }
};

// Moves the root to `root_pose` and keeps the targeted end effectors where they are asked to be:
// no joints lie between the root and the limb bases, so each limb is solved in isolation in the
// torso frame (paper, full-body representation). Untargeted joints keep their seed values.
WholeBodyIkResult SolveWholeBodyIk(const RobotModel& model, const Eigen::Isometry3d& root_pose,
                                   const std::vector<LimbTarget>& targets, const JointVector& seed,
                                   const IkOptions& options = {});

// Rotation angle between two orientations (rad).
double RotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace hmp::planner
