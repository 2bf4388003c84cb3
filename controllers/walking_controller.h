#pragma once
// Walking: executes executable biped segments (FootstepWaypoint lists) on even terrain.
//
// Choice of gait: quasi-static weight shifting, not ZMP preview control. The robot is 150 kg on
// position servos (kp 600-2500 N m/rad) with 0.24 x 0.13 m soles: its joints sag by several
// hundredths of a radian under load and it has no torque control, so the fast COM motions that a
// ZMP preview controller relies on (the ZMP leaving the COM's ground projection by centimetres)
// would be tracked poorly and leave little margin on a 13 cm wide sole. Quasi-statically the COM
// is moved over the pivot (stance) foot while both feet hold, the other foot then swings slowly
// (lift ~5 cm, land flat) while the COM stays over the stance sole, so the robot is statically
// stable at every instant and a pause anywhere is safe. It is slower (about 3.9 s per step); the
// paper's steps of 2-24 cm and turns in place need no more.
//
// Start: the plan is in world coordinates, the robot never stands exactly where it was planned
// from (the planner puts the feet mid-point at the start position, the stand keyframe has its
// soles 3 cm ahead of the torso, seeded starts are shifted and turned). Accept re-anchors: the
// footsteps are carried by the rigid floor motion that maps waypoint 0's pivot sole onto the
// measured one, faded out over the first waypoints (WalkingConfig::reanchor_fade_waypoints), so
// the robot starts from where it stands and rejoins the planned footsteps and goal; beyond
// max_reanchor_shift / max_reanchor_yaw the segment is refused.
//
// Per waypoint (pivot foot stays, the other foot moves to its pose):
//   shift  COM from where it is to over the pivot sole (slightly inward), both feet down;
//   hold   a short pause so the servos settle before unloading the swing leg;
//   swing  the active foot lifts, moves and yaws to its target and lands flat; the torso yaw
//          turns to the mean heading of the two feet (by the shortest way, continuous across
//          the +-pi seam of the headings);
//   land   a short pause with both feet down.
// After the last waypoint the COM moves so that the torso frame is over the mid-point of the
// feet, and the controller holds until it has settled, then judges success from the measured
// COM position (within goal_tolerance of the mid-point of the last waypoint's feet).
//
// Closed loop every tick, from the measured state only (RobotState): the measured COM (URDF FK of
// the measured torso pose and joints) is driven to the planned COM by a PID correction of the
// commanded torso position (the D term damps the body's sway on the servos), and the measured
// torso height above the stance soles by a PI; torso tilt feeds ankle (stance legs) and hip
// corrections as in the stand controller; the planned weight share of each sole (all of it on
// the stance sole in single support, acting at the COM's ground projection) gives a static
// servo-sag feedforward, q_cmd = q + s tau/kp with tau = -J^T F and s = feedforward_scale < 1
// (over-compensation tips the stance; 0.8 walks at servo gains 0.85-1.15x the model's); leg joint
// velocities add damping through the servos. Leg joints come from the analytic per-limb IK of
// planner/kinematics (swivel 0) for the commanded torso pose and the world poses of both soles;
// landed soles are re-anchored to where they measurably are; arms and head hold the posture the
// segment started in. With 20 cm steps, 3 m take 60 s (3 m/min).
//
// Contacts: only the two sole plates touch the world (the tests check it every tick).
//
// Construct with WalkingController(WalkingConfig, const planner::RobotModel&); the model must
// outlive the controller.

#include <array>
#include <deque>
#include <string>
#include <vector>

#include "controllers/quasi_static_gait.h"
#include "controllers/segment_controller.h"
#include "controllers/servo_model.h"
#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"

namespace hmp::controllers {

struct WalkingConfig {
  // Posture.
  double torso_height = 0.86;  // m, torso frame above the soles while walking (stand is 0.931)
  double lift_height = 0.05;   // m, swing foot clearance
  // Timing (s).
  double lower_time = 1.5;          // from the start posture down to torso_height
  double shift_time = 1.5;          // COM onto the pivot foot
  double hold_time = 0.3;           // settle before lift-off
  double swing_time = 1.4;          // lift, move, land
  double land_time = 0.3;           // both feet down before the next weight shift
  double final_time = 1.2;          // COM back between the feet
  double final_hold_time = 1.5;     // settle before judging success
  double com_inward_offset = 0.02;  // m, COM target in single support, towards the other foot
  // Balance feedback.
  double com_kp = 0.3;               // m of torso correction per m of COM error
  double com_ki = 1.0;               // 1/s, integral of the same
  double com_kd = 0.3;               // s, m of torso correction per m/s of COM velocity error
  double max_com_correction = 0.06;  // m, clamp on the torso correction
  double ankle_kp = 0.8;             // rad of ankle correction per rad of torso tilt
  double ankle_kd = 0.08;            // rad per rad/s
  double hip_kp = 0.4;
  double hip_kd = 0.04;
  double max_tilt_correction = 0.2;  // rad
  // s: in single support, the COM's velocity error (measured minus planned) times this, over the
  // COM's height, as an equivalent lean added to the tilt the ankles correct: it moves the centre
  // of pressure under the stance sole as soon as a push sets the body moving (the torso feedback
  // above moves the body, slower). 20 seeds each, walk_3m / walk_turn_90: under 150 N pushes of
  // 0.2 s 7/20 / 16/20 without (0), 10/20 / 17/20 with 0.3; under 100 N 20/20 / 20/20 without,
  // 19/20 / 20/20 with; no push 20/20 either way; walk_3m on --estimator imu 18/20 either way.
  // Velocity only: with the COM's position error as well (as the joint-trajectory controller
  // does) the IMU estimate's drift reached the ankles (imu walk_3m 15/20). Not in
  // double support: there it rolled both soles onto an edge during the weight shifts and the
  // sway grew (walk_3m, 100 N: 18/20).
  double ankle_com_damping = 0.3;
  // Push recovery (capture point xi = c + c'/omega, omega = sqrt(g / COM height), from the
  // measured COM). A declared 150 N, 0.2 s push on the 150 kg robot moves xi by ~6 cm, about the
  // 6.5 cm half-width of a sole. Without recovery (walk_3m / walk_turn_90, push150, seeds 1-40:
  // 19/40 / 30/40) every fall was sideways, over a sole's outer edge, 2-6 s after the push:
  // (a) the COM integral wound up on the push's centimetres of error and drove the rebound over
  // the other sole; (b) in single support xi went past the stance sole towards the swinging foot,
  // which landed up to 1 s later; (c) outward pushes late in the weight shift, which only the
  // ankle can stop (the other foot is on the wrong side). Responses, bounded and logged at info:
  //   (a) the COM integral integrates only errors below com_integral_band (it is there for the
  //       servo sag's static error);
  //   (b) xi beyond the stance sole less recovery_cp_margin, towards the swing side, ahead or
  //       behind: the swing foot lands within recovery_swing_time, its target moved towards xi
  //       along the stance sole's axes by at most max_step_adjustment and within the step limits
  //       below; a foot not yet under way (travel < 20%) with nothing ahead to catch goes back
  //       down where it lifted and the step is taken again (once per step). The later waypoints
  //       are unchanged: the foot rejoins its planned footprints on its next step, so the walk
  //       leaves its plan by at most max_step_adjustment, for one step;
  //   (c) com_inward_offset 0.02 (was 0.01): the single-support COM keeps more of the sole's
  //       outer half; the inner half is what (b) defends.
  // Measured with recovery_cp_margin 0.02, push150, seeds 1-40: 38/40 / 40/40; without (a) 30/40 /
  // 34/40, without (b) 23/40 / 39/40; (c) at 0.01 30/40 / 37/40, 0.015 33/40 / 38/40, 0.025 31/40 /
  // 40/40 (a narrow optimum: the outcome of a push is sensitive to the sway it meets). false: the
  // controller as it was, bit for bit (equal trajectory hashes).
  bool push_recovery = true;
  double sole_half_length = 0.12;     // m, the sole plate (0.24 x 0.13, models/mhi_humanoid.urdf)
  double sole_half_width = 0.065;     // m
  double com_integral_band = 0.01;    // m
  // m: 0, xi past the sole's edge itself. At 0.02 the undisturbed sway of planned walks crossed
  // it (Table I goal_mid sample: early landings without a push on most paths, and two walks on
  // the mid platform fell after a retaken step); at 0, none do, and push150 seeds 1-40 gave
  // 39/40 / 40/40 (38/40 / 40/40 at 0.02).
  double recovery_cp_margin = 0.0;
  double recovery_swing_time = 0.45;  // s
  double max_step_adjustment = 0.10;  // m
  bool sag_feedforward = true;       // static load compensation from the planned load share
  std::array<double, 7> servo_kp = kModelServoKp;  // N m/rad; a file sets servo.kp
  double max_feedforward = 0.25;  // rad, clamp per joint
  // Fraction of the modelled sag that is fed forward. Over-compensating destabilises the stance
  // (measured: +10% servo-gain error falls, -10% walks), so stay below 1 for gain uncertainty.
  double feedforward_scale = 0.8;
  double joint_damping_time = 0.01;  // s, leg joint velocity feedback (damping = kp * this)
  // Reachability (Accept/Append refuse with waypoint_unreachable beyond these).
  double nominal_width = 0.22;        // m, sole-to-sole distance of the stance posture
  double max_step_length = 0.30;      // m, active foot from its nominal spot beside the pivot
  double min_foot_separation = 0.14;  // m, lateral, in the pivot's frame (soles must not touch)
  double max_foot_separation = 0.40;  // m, lateral
  double max_relative_yaw = 0.5236;   // rad (30 deg), active foot heading vs the pivot's
  double max_swing_yaw = 1.0472;      // rad (60 deg), heading change of the swinging foot
  double max_step_height = 0.03;      // m, |z| difference (even terrain only)
  double pivot_tolerance = 0.05;      // m, pivot foot vs where that foot is
  double pivot_yaw_tolerance = 0.15;  // rad (lattice bins of 5 deg plus start perturbations)
  // Re-anchoring (Accept): the footsteps are carried by the rigid floor motion that maps waypoint
  // 0's pivot sole onto where that sole measurably stands, faded out linearly over this many
  // waypoints so that the robot rejoins the planned footsteps and goal. Beyond these bounds the
  // robot is not where the plan starts and the segment is refused (replan from where it stands).
  double max_reanchor_shift = 0.10;  // m
  double max_reanchor_yaw = 0.1745;  // rad (10 deg)
  int reanchor_fade_waypoints = 6;   // three steps of each foot
  // Final stance: the walk ends on its last planned stance in the world, not only relative to
  // the feet, because what follows (a full-body reach to a ladder's rungs) is planned from there.
  // Once the last waypoint has landed, each foot further than these from its planned final pose
  // steps onto it (worst first), in up to max_final_corrections rounds, aimed off by that foot's
  // last landing error (measured: steps landed 1.8 cm long, every time, on the same stance).
  // Not after the path's last segment (SegmentController::SetLastSegment): the goal needs only
  // goal_tolerance, and each round is two more weight shifts (measured: facility start 10 to
  // goal_mid, seed 2, fell in its second round on the mid platform, the COM swaying 5 cm past
  // its stance sole while the feet were 7 mm off).
  double final_correction_distance = 0.015;  // m
  double final_correction_yaw = 0.035;       // rad (2 deg)
  int max_final_corrections = 2;
  // Judging.
  double goal_tolerance = 0.05;  // m, COM xy to the mid-point of the last waypoint's feet
  double timeout_factor = 1.5;   // allowed time = factor * planned time + timeout_margin
  double timeout_margin = 10.0;  // s

  // The `walking` section of a config file (controllers/config_schema.h, LoadConfigFile):
  // missing keys keep their defaults; throws ConfigError naming the file and every bad key.
  static WalkingConfig FromYamlFile(const std::string& path);
};

class WalkingController : public SegmentController {
 public:
  WalkingController(WalkingConfig config, const planner::RobotModel& model);

  const char* Name() const override { return "walking"; }
  planner::Representation Handles() const override { return planner::Representation::kBiped; }
  ControllerResult Accept(const planner::Segment& segment, const RobotState& state) override;
  ControllerResult Append(const planner::Segment& more) override;
  // The final correction steps are for the segment that follows: none after the last.
  void SetLastSegment(bool last) override;
  int final_corrections() const { return final_corrections_; }  // rounds since Accept/Append
  ControllerResult Tick(RobotInterface& robot) override;

  // Torso xy target of the segment: the mid-point of the last waypoint's soles (world, m).
  Eigen::Vector2d GoalFeetMidpoint() const;
  const WalkingConfig& config() const { return config_; }
  // Diagnostics of the last tick (world frame, m): planned and measured COM.
  Eigen::Vector2d DesiredCom() const { return com_desired_; }
  Eigen::Vector3d MeasuredCom() const { return com_measured_; }
  int PhaseIndex() const { return static_cast<int>(phase_); }
  int recoveries() const { return recoveries_; }  // push recovery actions since Accept

 private:
  enum class Phase { kIdle, kLower, kShift, kHold, kSwing, kLand, kFinal, kFinalHold, kDone };
  struct Foot {  // a sole pose in the world: position and heading, sole flat
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double yaw = 0.0;
  };

  // The waypoints of `planned` re-anchored on the measured `feet` (see WalkingConfig); refuses
  // (fills the failure, returns false) beyond the re-anchoring bounds.
  bool Reanchor(const std::vector<planner::FootstepWaypoint>& planned,
                const std::array<Foot, 2>& feet, std::vector<planner::FootstepWaypoint>* list,
                ControllerResult* failure) const;
  // Checks one waypoint against the previous feet; fills the failure and returns false.
  bool CheckWaypoint(const planner::FootstepWaypoint& w, const Foot& left, const Foot& right,
                     int index, ControllerResult* failure) const;
  // Checks a list of waypoints from the feet *left, *right, which end as the list leaves them.
  bool CheckWaypoints(const std::vector<planner::FootstepWaypoint>& list, Foot* left, Foot* right,
                      ControllerResult* failure) const;
  void StartPhase(Phase phase, double now);
  double PhaseDuration(Phase phase) const;
  void AdvancePhases(double now);
  void Measure(const RobotState& s);
  JointVector ComputeCommand(const RobotState& s, double dt);
  double PlannedTime() const;
  // Push recovery (see WalkingConfig::push_recovery): the swing's early landing and step
  // adjustment.
  void MaybeAdjustStep(const RobotState& s);
  // Queues steps that put feet that ended off the last waypoint's stance back onto it (see
  // WalkingConfig::final_correction_distance); false if none is needed or allowed.
  bool QueueFinalCorrection();

  WalkingConfig config_;
  const planner::RobotModel& model_;
  planner::KinematicsData kin_;

  std::deque<planner::FootstepWaypoint> queue_;  // waypoints not yet started
  planner::FootstepWaypoint last_;               // last waypoint accepted (for Append/goal)
  Foot last_left_, last_right_;                  // feet after the last accepted waypoint
  bool has_waypoints_ = false;
  int final_corrections_ = 0;  // correction rounds queued since the last Accept/Append
  bool last_segment_ = false;  // nothing follows (SetLastSegment)
  // Each foot's last landing: where it measurably landed minus where it was sent (x, y, yaw).
  std::array<Eigen::Vector3d, 2> landing_error_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  Phase phase_ = Phase::kIdle;
  double phase_start_ = 0.0;
  gait::TickClock clock_;
  double allowed_time_ = 0.0;

  JointVector nominal_ = JointVector::Zero();  // arms/head posture, leg IK seeds
  std::array<Foot, 2> feet_;                   // commanded sole poses (left, right)
  int swing_ = -1;                             // 0 left, 1 right, -1 none
  int landed_ = -1;                            // foot that landed, until re-anchored
  Foot swing_from_, swing_to_;
  Eigen::Vector2d com_from_ = Eigen::Vector2d::Zero(), com_to_ = Eigen::Vector2d::Zero();
  double yaw_from_ = 0.0, yaw_to_ = 0.0;
  double height_from_ = 0.0, height_to_ = 0.0;
  Eigen::Vector2d com_offset_ = Eigen::Vector2d::Zero();  // COM - torso, torso heading frame
  Eigen::Vector2d com_integral_ = Eigen::Vector2d::Zero();
  double height_integral_ = 0.0;
  Eigen::Vector2d com_desired_ = Eigen::Vector2d::Zero();

  // Push recovery (WalkingConfig::push_recovery).
  Eigen::Vector2d com_velocity_ = Eigen::Vector2d::Zero();   // m/s, filtered, measured COM
  Eigen::Vector2d capture_point_ = Eigen::Vector2d::Zero();  // m, world
  bool com_velocity_valid_ = false;
  bool recovering_ = false;  // the swing foot is landing early (step adjustment)
  double recovery_start_ = 0.0;
  double recovery_duration_ = 0.0;
  Foot recovery_from_;  // commanded swing sole when the recovery started (z with its lift)
  double recovery_yaw_from_ = 0.0;
  int recoveries_ = 0;                  // recovery actions since Accept (diagnostics, tests)
  bool aborted_ = false;                // the recovery puts the foot back where it lifted
  bool aborted_before_ = false;         // the last swing was put back down (at most once per step)
  planner::FootstepWaypoint swinging_;  // the waypoint being stepped (re-queued on abort)
  Eigen::Vector2d com_previous_ = Eigen::Vector2d::Zero();

  // Measured this tick.
  Eigen::Vector3d com_measured_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Isometry3d, 2> sole_measured_;
};

}  // namespace hmp::controllers
