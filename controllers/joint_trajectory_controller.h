#pragma once
// Executes full-body waypoints (root pose + 28 limb joints): stair stepping and the mode
// transitions (stand <-> crawl, floor <-> ladder, ladder <-> platform) run on it.
//
// Time parameterisation: between consecutive waypoints every joint follows the same minimum-jerk
// profile s(t) = 10 t^3 - 15 t^4 + 6 t^5, whose peak velocity is 1.875 dq / T; T is the
// waypoint's duration if given (refused when it would exceed `velocity_fraction` of a joint's
// velocity limit) and otherwise the shortest T within that fraction, at least `min_duration`.
//
// Tracking: the joint servos get the reference plus a correction of the measured tracking error
// (the position servos sag under gravity by effort/kp, several degrees at the hips under full
// load): proportional (`error_gain`) plus optional integral, clamped to `max_correction`.
//
// The root is not actuated: physics puts it where the limbs and contacts take it. The controller
// checks it, never commands it: it fails with `tracking_error` when the measured torso strays
// more than `abort_root_distance` from the interpolated waypoint root, and succeeds once the last
// waypoint's joints are within `joint_tolerance` and the measured torso within
// `root_position_tolerance` / `root_orientation_tolerance` of its root pose, at rest.
//
// Push recovery (`push_recovery`, needs the robot model, legs-only support): the trajectory runs
// on its own clock, the plan time, which normally advances with the simulation. When the
// measured capture error (COM against the planned COM, ahead by the velocity error times
// `balance_com_lead`) passes `recovery_trigger` while one leg supports and the other is between
// two planned double-support waypoints, the plan time runs at `recovery_rate` (forwards or
// backwards) to whichever of the two puts the swing sole nearer the measured capture point: the
// swing leg sets its sole down where the plan had it before lift-off or will have it after the
// landing, along the planned motion, and stops there once that sole is down. The plan time also
// stops at a waypoint where a sole is about to lift off while the body is not calm (COM within
// `resume_error` of the plan and its velocity within `calm_speed`, for `resume_hold`). A stopped
// plan time runs on after `resume_hold` of calm, or after `max_pause`. Without a push the body is
// calm at every lift-off and nothing changes. The root check and the final check above use the plan
// time (the settle timeout counts from when the plan time reached the end); so does the harness's
// tilt reference (SegmentTime).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/segment_controller.h"
#include "controllers/servo_model.h"
#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"

namespace hmp::controllers {

struct JointTrajectoryConfig {
  double velocity_fraction = 0.5;  // of each joint's velocity limit, at the profile's peak
  double min_duration = 0.4;       // s, per waypoint when none is given
  // Tracking-error correction, proportional: stiffens the servos by 1 + error_gain against their
  // gravity sag. (An integral term was removed: off by default, on a standing robot it wound up
  // against the slow whole-body rocking mode about the toes; the stand -> crawl transition fell
  // with 2/s and tracked with 0.)
  // 2.0 (servos three times stiffer against slow errors): stair stepping needs it, the front
  // knee lifting the body onto the next tread sags 0.2 rad at 0.5 (stairs_up: 20/20 seeds at
  // 2.0, 1/6 at 1.0-1.5, 0/4 at 0.5); stand <-> crawl tracks with either.
  double error_gain = 2.0;       // rad of correction per rad of tracking error
  double max_correction = 0.15;  // rad, clamp on each joint's correction
  // Balance feedback while only the legs support the robot (as the stand controller does): the
  // torso's tilt against the planned root orientation, and its rate, drive ankle and hip pitch and
  // roll corrections of the legs in contact. Damps the whole-body rocking about the soles that a
  // pure joint-space trajectory leaves undamped.
  double balance_ankle_kp = 0.8;   // rad per rad of tilt error
  double balance_ankle_kd = 0.08;  // rad per rad/s
  double balance_hip_kp = 0.4;
  double balance_hip_kd = 0.04;
  double max_balance_correction = 0.2;  // rad
  // COM feedback in the same legs-only support (needs the robot model): the measured COM (URDF FK
  // of the measured torso pose and joints) against the planned one (FK of the interpolated
  // waypoint), as an equivalent lean of com_gain * error / height added to the tilt error. It
  // catches the sideways drift that servo sag gives a body shifted over one foot, which the
  // tilt alone does not see (the legs sag as a parallelogram, the torso stays upright).
  double balance_com_gain = 1.0;
  // s: the COM error is taken ahead by its velocity error (the torso's velocity against the
  // planned COM's) times this: the divergent component of motion, with 1/omega = sqrt(height / g)
  // = 0.3 s for the COM 0.9 m up, so that a push is answered while the COM is still near the
  // plan. stairs_up under 100 N pushes of 0.2 s (20 seeds): 7/20 with 0 (the position error
  // alone), 13/20 with 0.15, 18/20 with 0.3 and with 0.45; without pushes 20/20 with 0.3.
  double balance_com_lead = 0.3;
  // Servo-sag feedforward for the legs while only they support the robot (needs the robot
  // model): a position servo needs tau/kp of offset to hold a static load; tau = -J^T F with F the
  // share of the weight each supporting sole carries (the planned COM between the planned soles,
  // all of it on a single support). Model-based, not the measured contact force, which rings.
  bool sag_feedforward = true;
  // s: the legs-only terms (balance feedback, sag feedforward) fade in and out over this time as
  // the arms leave or touch the world, instead of switching in one tick. Switched, the hands'
  // touch-down of the kneel dropped up to 0.25 rad of feedforward from the legs at once: the
  // body bounced on its hands, both soles lifted 7-10 mm and slid 3 cm (stand_crawl_stand,
  // every seed).
  double support_fade_time = 0.5;
  std::array<double, 7> servo_kp = kModelServoKp;  // N m/rad; a file sets servo.kp
  double max_feedforward = 0.25;                                               // rad per joint
  // Swing-sole placement in the world (needs the robot model): while one leg supports and the
  // other is in the air, the swing leg's joints are re-solved (limb IK) so that its sole reaches
  // the planned sole pose in the world from the *measured* torso pose, instead of the planned
  // torso-relative pose. Without it a torso lagging the plan by 2-3 cm (hip sag under a leaning
  // body) sets the foot down that far short, which on 30 cm stair treads leaves the heel over the
  // edge. After touch-down the correction fades out over `swing_release_time` so that the closed
  // chain of both legs is not jolted.
  bool swing_placement = true;
  double max_swing_correction = 0.3;         // rad per joint
  double swing_release_time = 0.5;           // s
  double joint_tolerance = 0.05;             // rad, final joints (max over limb joints)
  double root_position_tolerance = 0.10;     // m, final torso position vs last root
  double root_orientation_tolerance = 0.20;  // rad, final torso orientation vs last root
  double settle_velocity = 0.2;              // rad/s (joints) and m/s (torso): "at rest"
  double settle_timeout = 4.0;               // s after the last waypoint's time before failing
  double abort_root_distance = 0.35;  // m, measured torso vs interpolated root: tracking error
  double max_root_step = 0.45;        // m, root translation between consecutive waypoints
  double limit_margin = 1e-3;         // rad, joint targets may exceed the range by this much
  // Push recovery (above).
  // Off by default: on planned Table I paths (no push) the 5 cm trigger fired in the undisturbed
  // single support of the stair steps, and three of 20 sample queries fell, a knee on a step
  // edge as the retraced foot lifted again (README, "Joint-trajectory push recovery").
  bool push_recovery = false;
  double recovery_trigger = 0.05;  // m, capture error in single support
  double recovery_rate = 2.0;      // plan s per s towards the double-support waypoint
  // Calm: the COM within resume_error of the plan and its velocity within calm_speed. The plan
  // time runs again (and a sole lifts off) only after resume_hold of calm.
  double resume_error = 0.04;  // m
  double calm_speed = 0.05;    // m/s
  double resume_hold = 0.5;    // s
  double max_pause = 3.0;      // s, the plan time runs again after this whatever the error

  // The `joint_trajectory` section of a config file (controllers/config_schema.h, LoadConfigFile):
  // missing keys keep their defaults; throws ConfigError naming the file and every bad key.
  static JointTrajectoryConfig FromYamlFile(const std::string& path);
};

class JointTrajectoryController : public SegmentController {
 public:
  // `model` (optional, must outlive the controller) enables the COM feedback.
  JointTrajectoryController(JointTrajectoryConfig config, JointLimits limits,
                            const planner::RobotModel* model = nullptr)
      : config_(config), limits_(limits), model_(model) {
    if (model_ != nullptr) fk_ = std::make_unique<planner::KinematicsData>(*model_);
  }

  const char* Name() const override { return "joint_trajectory"; }
  planner::Representation Handles() const override { return planner::Representation::kFullBody; }

  // State-independent checks (finite, joint limits, root steps, durations within the velocity
  // limits); what the meta-controller runs before anything moves.
  ControllerResult Validate(const planner::Segment& segment) const;

  ControllerResult Accept(const planner::Segment& segment, const RobotState& state) override;
  ControllerResult Append(const planner::Segment& more) override;
  ControllerResult Tick(RobotInterface& robot) override;

  // Reference joints (30, head held) and root pose at time t since Accept.
  JointVector ReferenceAt(double t) const;
  // Planned root (interpolated waypoint roots) at time t since the segment's first tick; what the
  // harness judges tilt against during transitions.
  Eigen::Vector3d PlannedRootPosition(double t) const { return RootPositionAt(t); }
  Eigen::Quaterniond PlannedRootOrientation(double t) const;
  // The plan time at the last tick (the push recovery may hold or reverse it), for the two above.
  double SegmentTime(double /*now*/) const { return started_ ? plan_time_ : 0.0; }
  const std::vector<double>& knot_times() const { return knot_times_; }
  // Plan time (s since Accept on the trajectory's own clock) and simulated time since the first
  // tick: equal unless the push recovery stopped, slowed or reversed the plan.
  double plan_time() const { return plan_time_; }
  int recoveries() const { return recoveries_; }
  double last_joint_error() const { return last_joint_error_; }
  double last_root_error() const { return last_root_error_; }

 private:
  struct Knot {
    JointVector q;
    Eigen::Vector3d root_position;
    Eigen::Quaterniond root_orientation;
  };
  ControllerResult CheckWaypoint(const planner::FullBodyWaypoint& w, const std::string& where,
                                 const planner::FullBodyWaypoint* previous) const;
  double DurationFor(const JointVector& from, const JointVector& to,
                     const std::optional<double>& given) const;
  // The planned body at one tick (torso pose, COM, sole positions; world frame): one full-body FK
  // shared by the balance correction and the sag feedforward.
  struct PlannedBody {
    Eigen::Isometry3d torso;
    Eigen::Vector3d com;
    Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();  // from the previous tick's plan
    std::array<Eigen::Isometry3d, 2> sole_pose;  // left, right leg
  };
  PlannedBody PlanBody(double t, const JointVector& q_ref) const;
  // `planned` is null when the COM feedback is off (no model, zero gain) or the arms support;
  // the caller weighs the result by legs_only_weight_.
  JointVector BalanceCorrection(const RobotState& s, double t, const PlannedBody* planned) const;
  // `planned` is null when no feedforward is due (off, no model, no leg supporting).
  JointVector SagFeedforward(const RobotState& s, const PlannedBody* planned,
                             const JointVector& q_ref) const;
  // The swing leg's joint correction (zero unless exactly one leg is down); fades the last one
  // out after touch-down.
  JointVector SwingPlacement(const RobotState& s, const PlannedBody* planned,
                             const JointVector& q_ref, double dt);
  void AddWaypoints(const std::vector<planner::FullBodyWaypoint>& waypoints);
  // Planned sole positions of the knots from `from` on, and which knots stand on both soles.
  void PlanSupports(size_t from);
  // Advances plan_time_ by one tick of `dt` simulated seconds (push recovery above).
  void AdvancePlanTime(const RobotState& s, double dt);
  Eigen::Vector3d RootPositionAt(double t) const;

  JointTrajectoryConfig config_;
  JointLimits limits_;
  const planner::RobotModel* model_ = nullptr;
  mutable std::unique_ptr<planner::KinematicsData> fk_;
  std::vector<Knot> knots_;         // knots_[0] is the state at Accept
  std::vector<double> knot_times_;  // s since Accept
  double start_time_ = 0.0;
  bool started_ = false;
  JointVector swing_correction_ = JointVector::Zero();
  // Weight of the legs-only terms: 1 while the arms are free, 0 while one supports, ramped
  // between over support_fade_time.
  double legs_only_weight_ = 1.0;
  double last_joint_error_ = 0.0;
  double last_root_error_ = 0.0;
  double next_log_time_ = 0.0;                       // s since Accept, of the next debug line
  std::optional<Eigen::Vector3d> last_planned_com_;  // the previous tick's planned COM
  // Push recovery.
  enum class Clock { kRunning, kRecovering, kPaused };
  std::vector<std::array<Eigen::Vector3d, 2>> knot_soles_;  // planned sole positions per knot
  std::vector<bool> knot_double_;   // both soles still in the interval before or after the knot
  std::vector<bool> knot_liftoff_;  // double support before, a sole moving after
  double plan_time_ = 0.0;
  double plan_offset_ = 0.0;        // simulated time since the first tick minus plan_time_
  double end_reached_time_ = -1.0;  // simulated s since the first tick when the plan ended
  Clock clock_ = Clock::kRunning;
  double recovery_target_ = 0.0;  // plan time of the double-support knot recovered to
  double pause_start_ = 0.0;      // s since the first tick
  double calm_since_ = 0.0;       // s since the first tick: capture error below resume_error
  int recoveries_ = 0;
  int recovery_swing_ = 0;  // 0 left, 1 right leg: the swing leg when the recovery began
  // The last tick's capture error (world frame, horizontal) and its validity.
  Eigen::Vector3d capture_error_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d capture_point_ = Eigen::Vector3d::Zero();
  bool capture_valid_ = false;
  double com_error_ = 0.0;       // m, horizontal, measured COM vs planned
  double velocity_error_ = 0.0;  // m/s, horizontal, torso vs planned COM
};

}  // namespace hmp::controllers
