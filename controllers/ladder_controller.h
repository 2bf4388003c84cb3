#pragma once
// Ladder climbing: executes LadderGrasp lists (one hook target per limb + which hooks hold).
//
// Between consecutive grasps the limbs whose targets change move one at a time, arms before legs
// going up, legs before arms going down (the limbs that stay keep three points of contact):
//   release  the limb's hook (if latched) and wait `release_time`;
//   lift     the hook goes `clearance` out of the bar towards its top bar (up for rungs and rails,
//            sideways for an upright stile hooked on its side), then `standoff` back against the
//            way it faces, clear of the bar (not a foot stepping on past its rung onto a support:
//            it only lifts);
//   move     up first, across (`across_rise` higher on long moves: a foot over the top rung onto
//            the platform, a hand from a stile to the grab bar; these go sideways along the rungs
//            first, then forward, crossing the ladder's plane inside the stiles), down to
//            before-above the target;
//   seat     forward over the target, then onto it;
//   latch    request the latch; a hook that does not latch within `latch_timeout` (at once if
//            it sits on top of its bar while the body stands: pressing there pushed the standing
//            body over backwards) is lifted out and seated again, moved by its measured miss, up
//            to `latch_retries` times, then the segment fails `latch_failed`. Targets with
//            hooked = false (a foot set flat on the platform) need no latch.
// A hook already within `reach_tolerance` of its target only latches. A latched limb then holds
// where it latched (its measured hook pose), moved by the hook-load feedback when `hold_gain` is
// on (see LadderConfig, "Hook loads"); with `unload_time` a limb's load goes over to the others
// before it lets go (unload), and with `rehook_angle` a hook asked to turn where it is re-hooks.
// Before each limb move the torso is driven (at `torso_speed`, at least `torso_time`) to the
// grasp's `torso` if it states one, else to the pose that keeps every limb in reach: the mean of
// the four hook targets plus `torso_back` (away from the ladder) and `torso_up`, upright, facing
// the ladder; it stays where it is until two hooks hold it. A grasp that changes only the torso
// is a torso move. The torso is not actuated: its pose comes from the limbs, so each tick every
// limb's joints are the analytic IK (planner/kinematics) of its hook target relative to a torso
// pose, legs with the knee ahead (swivel 0) where that is within the joint limits, otherwise
// (and arms) the swivel nearest the last command; the holding limbs carry the torso there.
// Feedback: the holding limbs are commanded to the desired torso plus a PI correction of the
// measured torso pose error minus damping (one correction for all closed chains); the moving
// limb reaches from the measured torso while the ladder holds the torso (from the torso pose at
// the move's start while the robot stands), and hands over to the commanded torso over
// `handover_time` once it arrives; a hook that was holding and is no longer latched (overload)
// fails the segment with latch_failed.
//
// Removed knobs (off by default, measured no better, yet they ran code every tick): `arm_shift`
// (torso sideways before an arm lets go: no better with 0.05-0.15 m), `integral_gain` (joint
// integrators of the holding limbs: they wind up against each other in the closed chains of the
// latched limbs, a 2.5 kN hook overload at 2/s; the torso PI below replaces them) and `hook_gain`
// (task-space integral of the moving hook's error: 2/6 climbs with 3/s against 3/6 without).
//
// Success: every target of the last grasp reached (hook site within `reach_tolerance`, by FK of
// the measured state; a latched hook by its error across its bar, along which it may have slid)
// and latched where `hooked` says so.

#include <optional>
#include <string>
#include <vector>

#include "controllers/segment_controller.h"
#include "controllers/servo_model.h"
#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/hook_way.h"
#include "planner/kinematics/inverse_kinematics.h"
#include "planner/kinematics/robot_model.h"

namespace hmp::controllers {

struct LadderConfig {
  double release_time = 0.3;   // s after a release before the limb moves
  double lift_time = 0.8;      // s
  double move_time = 1.5;      // s
  double seat_time = 0.8;      // s
  double settle_time = 0.5;    // s after seating before latching
  double latch_timeout = 1.5;  // s of latch retries
  double torso_time = 1.5;     // s for a torso shift between limb moves (at least)
  double torso_speed = 0.15;   // m/s, longer torso shifts (stepping off) take longer
  // s: a limb that has just arrived (latched) goes over from reaching from the measured torso to
  // holding the commanded one over this time. At once, its joints jumped by the torso feedback's
  // offset (up to 25 cm with the body hanging off one hand), and a latch overloaded.
  double handover_time = 0.5;
  // m, a hook moving mainly sideways (more than 0.2 m, less than 0.2 m up or down: stile to
  // rail, foot onto the platform) goes this much higher than its ends on the way: over bar ends
  // and the top rung.
  double across_rise = 0.06;
  double clearance = 0.06;        // m, hook above the bar while moving
  double standoff = 0.08;         // m, hook away from the ladder while moving
  double torso_back = 0.6;        // m, torso frame behind the mean hook target (knees clear)
  double torso_up = -0.15;        // m, torso frame above the mean hook target
  double reach_tolerance = 0.03;  // m, hook site to target at the end
  double max_limb_step = 0.75;    // m, one limb's target change between grasps (reach check)
  // m, clamp of the move by the measured miss with which a hook that did not latch is seated
  // again (latch_retries).
  double max_hook_correction = 0.06;
  // Torso feedback through the holding limbs (once two hooks hold): the torso pose they are
  // commanded to is the desired one plus `torso_gain` times the measured pose error plus its
  // integral (`torso_integral_gain`, clamped to `max_torso_correction` m / rad) minus
  // `torso_damping` times the measured torso velocity. One correction of the one torso pose, so
  // the closed chains of the latched limbs agree and do not wind up against each other (as joint
  // integrators do); it stiffens the torso against the servos' sag and sway when a limb lets go.
  // Measured on 20 seeds: 20/20 climbs with 1, 1/s, 0.2 s; without, the torso swung 20 cm
  // sideways when a hand let go and hooks overloaded.
  double torso_gain = 1.0;           // m/m and rad/rad
  double torso_integral_gain = 1.0;  // 1/s
  double torso_damping = 0.2;        // s
  double max_torso_correction = 0.1;
  // A hook that does not latch after seating is lifted out, moved by its measured error and
  // seated again, up to this many times, before the segment fails with latch_failed.
  double latch_retries = 2;
  // Hook loads (README, "Hook latch"). A hook holds only the loads that press the bar into it:
  // in its plane, between the contact normals of its tip (+x of the hook frame) and its top bar
  // (+z), widened by friction; along the bar, friction. Each tick the controller estimates the
  // load on every support (EstimateLoad: latched hooks, soles standing on a support) and
  // redistributes the loads among them (the same net force and moment on the body, so only the
  // internal forces of the closed chains change) so that each hook's load lies inside its sector
  // widened by `hold_friction_angle` (rad, less than the hook's own atan(0.5)), at least
  // `hold_load` along the sector's middle, along the bar at most `hold_axial` times the load
  // across it. The hook's hold target then moves, by `hold_gain` m per N s of the load's error
  // and at most `max_hold_offset` from where it latched, until its limb pulls the hook onto the
  // bar with that load. Before a limb lets go, its load is brought to zero over `unload_time`
  // (the others take it over inside their sectors), so that releasing it jolts nothing.
  double hold_load = 100.0;          // N
  double hold_friction_angle = 0.2;  // rad
  double hold_axial = 0.3;
  double hold_gain = 0.0;            // m/(N s); 0: hooks held where they latched
  double max_hold_offset = 0.1;      // m
  double unload_time = 0.0;          // s; 0: a limb lets go at once
  double sole_friction = 0.4;        // a standing sole's load: horizontal / vertical at most
  // rad: a hooked limb whose target turns by more than this at the same place is re-hooked
  // (0: never).
  double rehook_angle = 0.0;
  std::array<double, 7> servo_kp = kModelServoKp;  // N m/rad; a file sets servo.kp

  // The `ladder` section of a config file (controllers/config_schema.h, LoadConfigFile).
  static LadderConfig FromYamlFile(const std::string& path);
};

class LadderController : public SegmentController {
 public:
  // `model` must outlive the controller.
  LadderController(LadderConfig config, const planner::RobotModel& model, JointLimits limits)
      : config_(config), model_(model), limits_(limits), fk_(model) {}

  const char* Name() const override { return "ladder"; }
  planner::Representation Handles() const override { return planner::Representation::kLadder; }

  // State-independent checks: finite, unit quaternions, each limb's step between consecutive
  // grasps within `max_limb_step`, each grasp reachable by IK from its torso pose.
  ControllerResult Validate(const planner::Segment& segment) const;
  ControllerResult Accept(const planner::Segment& segment, const RobotState& state) override;
  ControllerResult Append(const planner::Segment& more) override;
  ControllerResult Tick(RobotInterface& robot) override;

  // The torso pose the controller keeps for a grasp's targets.
  Eigen::Isometry3d TorsoPoseFor(const planner::LadderGrasp& grasp) const;

  // The load the bar puts on the hook of `limb` (N, world frame), estimated from the servos: a
  // position servo's torque is kp (q_cmd - q) (the last command, clamped to the joint limits and
  // the servo's effort), and in static balance with the weight of the limb's links and the force
  // F on its hook site, J^T F = -(tau_servo + tau_gravity) (least squares over the 7 joints).
  // `point`: where the load acts, in the limb's last link frame (the hook site or the sole).
  Eigen::Vector3d EstimateLoad(Limb limb, const RobotState& s, const Eigen::Vector3d& point) const;
  Eigen::Vector3d EstimateHookLoad(Limb limb, const RobotState& s) const {
    return EstimateLoad(limb, s, model_.limb(limb).hook_offset);
  }

 private:
  enum class Phase { kTorso, kUnload, kRelease, kLift, kMove, kSeat, kSettle, kLatch, kDone };
  struct Move {
    int waypoint = 0;
    Limb limb = Limb::kLeftArm;
    bool torso_only = false;  // a grasp that only moves the torso (its own `torso`)
  };
  // The limb moving now, -1 while none is (torso moves, done).
  int MovingLimb() const;
  // Two or more hooks latched: the ladder holds the torso.
  bool TorsoHeld(const RobotState& s) const;
  // The torso pose to reach before the next limb move (or to hold when all are done).
  Eigen::Isometry3d TorsoGoal(const Eigen::Isometry3d& now) const;
  void StartTorsoMove(const RobotState& s, double now);
  // The front move is done: the next one, or the next grasp's.
  void FinishMove();
  void PlanMoves(int waypoint);
  void StartPhase(Phase phase, double now);
  Eigen::Isometry3d TorsoTarget(const planner::LadderGrasp& grasp,
                                const Eigen::Isometry3d& now) const;
  Eigen::Vector3d HookTargetNow(double now) const;
  planner::HookWayParams WayParams() const;  // the hook way's clearances from the config
  Eigen::Vector3d MoveTarget() const;
  // The torso pose the holding limbs are commanded to: `desired` plus the torso feedback.
  Eigen::Isometry3d TorsoCommand(const Eigen::Isometry3d& desired, const RobotState& s, double dt);
  // A hook that failed to latch: re-seat it (true) or give up (false).
  bool RetrySeat(const RobotState& s, double now);
  // Debug log line (phase, torso, hooks), for --log-level debug.
  void LogTick(const RobotState& s, const Eigen::Isometry3d& torso) const;
  ControllerResult CheckGrasp(const planner::LadderGrasp& g, const std::string& where) const;

  LadderConfig config_;
  const planner::RobotModel& model_;
  JointLimits limits_;
  mutable planner::KinematicsData fk_;

  std::vector<planner::LadderGrasp> grasps_;
  int waypoint_ = 0;              // the grasp being executed
  std::vector<Move> moves_;       // pending limb moves of this grasp
  planner::LadderGrasp current_;  // targets held now (updated as limbs arrive)
  planner::LadderGrasp planned_;  // nominal targets of the grasp reached last (decides moves)
  Phase phase_ = Phase::kTorso;
  double phase_start_ = 0.0;
  bool started_ = false;
  Eigen::Vector3d move_from_ = Eigen::Vector3d::Zero();  // hook position when the move began
  Eigen::Isometry3d torso_from_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d torso_to_ = Eigen::Isometry3d::Identity();
  double torso_duration_ = 0.0;
  int handover_limb_ = -1;  // the limb that arrived last, handing over (see handover_time)
  double handover_start_ = 0.0;
  std::array<int, kNumLimbs> ik_status_{};  // last IK status per limb (debug log)
  JointVector q_cmd_ = JointVector::Zero();
  Eigen::Vector3d seat_offset_ = Eigen::Vector3d::Zero();  // retry: measured miss, added
  int retries_ = 0;
  Eigen::Matrix<double, 6, 1> torso_integral_ = Eigen::Matrix<double, 6, 1>::Zero();
  std::string last_error_;
  std::array<Eigen::Vector3d, kNumLimbs> est_load_{};      // N, world (UpdateHoldOffsets)
  std::array<Eigen::Vector3d, kNumLimbs> desired_load_{};  // N, world
  // World offsets of the holding hooks' targets from where they latched (hold_gain).
  std::array<Eigen::Vector3d, kNumLimbs> hold_offset_{};
  Eigen::Vector3d unload_from_ = Eigen::Vector3d::Zero();  // the unloading limb's load at start
  // The load nearest `load` (N, hook frame: x tip, z top bar, y along the bar) that the hook
  // holds with margin (hold_friction_angle, hold_load, hold_axial).
  Eigen::Vector3d HookSectorLoad(const Eigen::Vector3d& load) const;
  // Estimates the supports' loads, redistributes them and moves the hold targets (hold_gain).
  void UpdateHoldOffsets(const RobotState& s, double dt);
  // The limb bringing its load to zero before it lets go (Phase::kUnload), -1 if none.
  int UnloadingLimb() const;
};

}  // namespace hmp::controllers
