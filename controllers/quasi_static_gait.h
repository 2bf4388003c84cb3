#pragma once
// What the two quasi-static gaits (walking_controller, crawl_controller) share: the analytic
// per-limb IK of a commanded torso and sole pose, the measured COM and soles (URDF FK of the
// measured state), the clamped PI(D) balance correction, the servo-sag feedforward, the swing
// profile of a sole and the segment checks of Accept (config files: controllers/config_schema.h).
// Each controller keeps only its own gait logic (phases, targets, reachability).
//
// Frames: world z up; "torso frame" is the floating base as in planner/kinematics. Lengths in m,
// angles in rad, forces in N, servo gains in N m/rad.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <string>

#include "controllers/segment_controller.h"
#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"

namespace hmp::controllers::gait {

// ---- Angles and profiles ----

// a wrapped to (-pi, pi].
double WrapAngle(double a);

// Minimum-jerk blend 0..1 over u (clamped to [0, 1]): zero velocity and acceleration at both ends.
double Blend(double u);

// Rotation about the world z axis by yaw.
Eigen::Matrix3d Rz(double yaw);
Eigen::Matrix2d Rot2(double yaw);

// Heading of a frame's x axis projected on the floor (a flat sole's or an upright torso's).
double HeadingOf(const Eigen::Matrix3d& r);

// Torso lean in its own heading frame: forward lean positive pitch, lean to the right (top
// towards -y) positive roll (the stand controller's convention).
void TorsoLean(const Eigen::Quaterniond& q, double* pitch, double* roll);

// A flat sole pose: position and heading.
Eigen::Isometry3d FlatPose(const Eigen::Vector3d& p, double yaw);

// Swing of a sole over the phase u in [0, 1]: the fraction of the horizontal travel (and turn)
// done, and the fraction of the lift height (up in the first quarter, down in the last).
struct SwingProfile {
  double travel = 0.0;
  double lift = 0.0;
};
SwingProfile SwingAt(double u);

// ---- Re-anchoring a plan on the measured start ----

// A rigid motion of the floor plane that carries a plan's start pose onto the measured one,
// p -> centre + s shift + R(s yaw) (p - centre), applied in a fraction s in [0, 1] (0: the
// identity, 1: the whole motion). A plan is in world coordinates, but the robot never starts
// exactly where it was planned from (perturbed start, servo sag, an earlier segment's error); the
// controllers map the plan's start onto the measured one and fade the correction out over the
// first waypoints so that the robot rejoins the planned (collision-checked) poses and goal.
struct PlanarAnchor {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, world: the planned start point
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();   // m: measured - planned start point
  double yaw = 0.0;                                  // rad, measured - planned heading, wrapped

  // The anchor that maps the planned pose (point, heading) onto the measured one.
  static PlanarAnchor Between(const Eigen::Vector2d& planned, double planned_yaw,
                              const Eigen::Vector2d& measured, double measured_yaw);
  Eigen::Vector2d Apply(const Eigen::Vector2d& p, double s = 1.0) const;
  double ApplyYaw(double heading, double s = 1.0) const { return heading + s * yaw; }
  // True when |shift| <= max_shift and |yaw| <= max_yaw; otherwise fills *why with both figures
  // and the bounds.
  bool Within(double max_shift, double max_yaw, std::string* why) const;
};

// Fraction of the anchor applied to what waypoint `index` of `count` moves: 1 at waypoint 0,
// falling linearly to 0 at waypoint min(fade_waypoints, count - 2) (at least 1) and after, so that
// on paths long enough both feet (or all limbs) of the last two waypoints are where planned.
double AnchorFade(int index, int count, int fade_waypoints);

// ---- Measured state and limb commands ----

// Runs the URDF FK of the measured torso pose and joints into `kin` (whole-body COM kin->com,
// sole poses kin->SolePose).
void MeasureBody(const planner::RobotModel& model, const RobotState& s,
                 planner::KinematicsData* kin);

// Leg joints for the sole pose `sole_in_torso` by the analytic IK with the swivel fixed at 0 (the
// limb plane closest to the unrotated limb's): it reproduces the keyframes exactly, is continuous
// in the target and costs ~2 us instead of ~20 us for the nearest-to-seed search. Writes the
// limb's joints into `command` and into `seeds` (next tick's seed).
void CommandLimbPose(const planner::RobotModel& model, Limb limb,
                     const Eigen::Isometry3d& sole_in_torso, JointVector* seeds,
                     JointVector* command);

// Clamped PI correction with an extra (e.g. derivative) term: the integral accumulates
// ki dt error and is clamped to +-limit, the result kp error + extra + integral is clamped to
// +-limit. Works on doubles and fixed-size Eigen vectors.
inline double ClampAbs(double v, double limit) { return std::clamp(v, -limit, limit); }
template <typename V>
V ClampAbs(const V& v, double limit) {
  return v.cwiseMax(-limit).cwiseMin(limit);
}
template <typename V>
V ClampedPi(const V& error, const V& extra, double kp, double ki, double dt, double limit,
            V* integral) {
  *integral = ClampAbs(V(*integral + ki * dt * error), limit);
  return ClampAbs(V(kp * error + extra + *integral), limit);
}

// Position servos and how much of their static sag to feed forward.
struct ServoSag {
  std::array<double, kJointsPerLimb> kp{};  // N m/rad per limb joint
  double max_feedforward = 0.25;            // rad, clamp per joint
  double scale = 1.0;                       // fraction of the modelled sag fed forward
};

// Static servo-sag feedforward of one supporting limb: a position servo needs an offset tau/kp
// to hold a load, tau = -J^T F, with F = `load` N straight up (world) acting at `load_point`
// (torso frame, a point fixed to the sole; null: the sole frame's origin) and J the analytic
// position Jacobian of that point at the limb's current command (one LimbFrames pass). Adds
// clamp(scale * tau / kp, +-max_feedforward) to the limb's joints in `command`.
void AddSagFeedforward(const planner::RobotModel& model, Limb limb,
                       const Eigen::Matrix3d& torso_rotation, double load,
                       const Eigen::Vector3d* load_point, const ServoSag& servo,
                       JointVector* command);

// ---- Clock ----

// Segment clock: starts on the first tick, gives each tick's dt (the control period on a repeated
// time stamp).
struct TickClock {
  bool started = false;
  double segment_start = 0.0;
  double last_time = 0.0;
  // Returns true on the tick that started the clock.
  bool Start(double now);
  double Dt(double now, double control_period);
};

// ---- Accept/Append checks ----

// "waypoint <index>", the prefix of waypoint-level failures.
std::string Where(int index);

// Refuses (kInvalidSegment) a segment that does not hold W (`wrong_kind` is followed by the
// segment's representation), is not executable (`not_executable`), is empty, or a robot state
// that is not finite. Returns Running when the segment can be checked further.
template <typename W>
ControllerResult CheckSegment(const planner::Segment& segment, const RobotState& state,
                              const std::string& wrong_kind, const std::string& not_executable) {
  if (!segment.Holds<W>()) {
    return ControllerResult::Failed(reason::kInvalidSegment,
                                    wrong_kind + planner::ToString(segment.representation()));
  }
  if (!segment.executable) return ControllerResult::Failed(reason::kInvalidSegment, not_executable);
  if (segment.As<W>().empty()) {
    return ControllerResult::Failed(reason::kInvalidSegment, "empty segment");
  }
  if (!state.q.allFinite() || !state.torso_position.allFinite()) {
    return ControllerResult::Failed(reason::kInvalidSegment, "robot state is not finite");
  }
  return ControllerResult::Running();
}

// Judges the final hold: Succeeded once held >= hold_time with error <= tolerance (or `done`),
// Failed(kTrackingError, "<what> settled <error> m from <where>") 3 s later, else Running.
ControllerResult JudgeFinalHold(bool done, double held, double error, double hold_time,
                                double tolerance, const std::string& what,
                                const std::string& where);

}  // namespace hmp::controllers::gait
