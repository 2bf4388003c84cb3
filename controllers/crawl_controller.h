#pragma once
// Crawling: executes executable crawl segments (CrawlPose: COM x, y, z and body heading) on all
// four limbs, from the `crawl` posture (torso pitched 90 degrees forward, soles flat).
//
// Gait: a statically stable creep. To go from one pose to the next the controller moves one
// limb at a time; before each limb lifts, the body shifts so that the COM sits at the centroid
// of the support triangle of the other three soles (margin ~6 cm from its edges for this robot),
// the limb then lifts (~6 cm), moves to its spot for the next pose and lands flat; after all four
// limbs the body shifts (and turns) onto the new pose. At every instant the COM is inside the
// support polygon of the soles on the ground, so a pause anywhere is safe. Between consecutive
// cycles the body goes straight from the last support triangle to the next one; only after the
// last cycle does it move onto the pose itself. About 8 s per 10 cm (0.7 m/min).
// Steps the planner makes (10 cm forward/back, 45 degree turns in place) are split into creep
// cycles of at most max_cycle_translation and max_cycle_yaw (11 cm, 22.5 degrees) each.
// The body stays at the posture's height (torso frame ~0.66 m, top of the back ~0.8 m), below
// the 1.0 m ceiling of worlds/crawl.xml.
//
// Contacts: only the four sole plates are meant to touch the world while crawling (the hooks are
// 3 cm past the toe and stay clear with the soles flat); the tests check that from physics.
//
// Closed loop every tick on the measured state: PI on the measured COM (URDF FK of the measured
// torso pose and joints) in x, y and z moves the commanded body, PI on the measured heading turns
// it; a landed sole is re-anchored where it really is; a swinging sole is oriented from the
// measured torso so that it lands flat (its hook has 7 mm of clearance below a flat sole); a
// supporting sole's ankle pitch and roll (a hand's wrist pitch) follow their measured angles so
// that it lies flat, extra joint damping keeps the body from ringing on its limbs, and each
// supporting sole's commanded position gives way to the chain's internal horizontal force. Off by
// default, as options (CrawlConfig): a counter-rotation of the commanded body by the measured
// tilt and a servo-sag feedforward (tau/kp) from each supporting limb's planned weight share,
// both of which made the supports slide. Limb joints: analytic per-limb IK of planner/kinematics.
//
// Construct with CrawlController(CrawlConfig, const planner::RobotModel&); the model must outlive
// the controller.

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

struct CrawlConfig {
  double lift_height = 0.06;            // m, swing sole clearance
  double shift_time = 0.9;              // s, COM into the next support triangle
  double swing_time = 1.0;              // s, one limb up, across and down
  double land_time = 0.15;              // s, all four down before the next shift
  double body_time = 1.2;               // s, body onto the last pose after its four limbs
  double final_hold_time = 1.0;         // s, settle before judging success
  // m per creep cycle: the planner's 10 cm moves, which off the world's axes land on the 1 cm
  // lattice up to 0.7 cm longer (with 0.10 every move of a crawl at 75 degrees took two cycles:
  // 558 s instead of 290 s, beyond the run's time budget).
  double max_cycle_translation = 0.11;
  double max_cycle_yaw = 0.3927;        // rad per creep cycle (22.5 deg)
  // Feedback on what the path plans, the COM (PI) and the heading (PI); none on the body's tilt
  // and no sag feedforward by default. The tilt counter-rotation and the feedforward move the
  // commanded limbs off where they hold the body (by the tilt, by the planned weight shares,
  // which are not the real ones), and with four soles on the ground as a closed chain the
  // difference is taken up by the soles, which slid: crawl_2m, 10 seeds, the worst limb slid
  // 0.52 m over the 2 m with both and no heading feedback, 0.2 m now (README, "Supports that
  // slide"). Without heading feedback the turns the supports slip through are lost: the planned
  // facility crawl ended 0.11 rad short of its heading (its stand-up then missed).
  double com_kp = 0.3;
  double com_ki = 1.0;                // 1/s
  double max_com_correction = 0.05;   // m
  double tilt_kp = 0.0;               // rad of commanded body counter-rotation per rad of tilt
  double max_tilt_correction = 0.15;  // rad
  // PI on the measured heading against the planned one, turning the commanded body.
  double heading_kp = 0.5;                // rad/rad
  double heading_ki = 0.5;                // 1/s
  double max_heading_correction = 0.15;  // rad
  // Supports that slide less (README, "Supports that slide"). Measured on crawl_2m: the soles
  // rested on an edge or corner for a third to a half of each stance (stiff ankles follow the
  // body's roll and pitch), the body rang on its limbs at ~2.2 Hz (+-100 N at the soles between
  // shifts), and the arms pushed apart. So: a supporting sole's ankle pitch/roll targets follow
  // the measured angles at this rate (the ankle's torque to zero, the sole flat on its four
  // corners); joint damping kd = kp * joint_damping_time on the velocity error (the servos
  // have no velocity gain); each supporting sole's commanded position follows the part of its
  // horizontal force that the others do not share by load (the closed chain's internal force).
  // The hands keep a stiff wrist roll by default: free, it let them roll outwards and slide
  // apart (crawl_2m, 10 seeds: the worst limb's total slide 0.30 m against 0.21 m before).
  double ankle_admittance_rate = 10.0;  // 1/s
  bool wrist_roll_admittance = false;   // the hands' wrist roll too (legs: pitch and roll)
  double joint_damping_time = 0.05;     // s
  double max_damping_offset = 0.03;     // rad
  double force_relax_rate = 5e-4;       // m/(N s)
  bool sag_feedforward = false;
  std::array<double, 7> servo_kp = kModelServoKp;  // N m/rad; a file sets servo.kp
  double max_feedforward = 0.25;                                               // rad
  // Reachability (Accept/Append refuse with waypoint_unreachable beyond these).
  double max_translation = 0.15;    // m between consecutive poses
  double max_yaw = 0.87;            // rad between poses (45 deg plus a 5 deg margin)
  double max_height_change = 0.05;  // m of COM height between poses
  double start_tolerance = 0.08;    // m, robot COM to where the first pose starts from
  // Judging.
  double goal_tolerance = 0.05;  // m, measured COM xy to the last pose
  double timeout_factor = 1.5;
  double timeout_margin = 10.0;  // s

  // The `crawl` section of a config file (controllers/config_schema.h, LoadConfigFile):
  // missing keys keep their defaults; throws ConfigError naming the file and every bad key.
  static CrawlConfig FromYamlFile(const std::string& path);
};

class CrawlController : public SegmentController {
 public:
  CrawlController(CrawlConfig config, const planner::RobotModel& model);

  const char* Name() const override { return "crawl"; }
  planner::Representation Handles() const override { return planner::Representation::kCrawl; }
  ControllerResult Accept(const planner::Segment& segment, const RobotState& state) override;
  ControllerResult Append(const planner::Segment& more) override;
  ControllerResult Tick(RobotInterface& robot) override;

  const CrawlConfig& config() const { return config_; }
  Eigen::Vector3d MeasuredCom() const { return com_measured_; }
  Eigen::Vector3d DesiredCom() const { return com_desired_; }
  int PhaseIndex() const { return static_cast<int>(phase_); }

 private:
  enum class Phase { kIdle, kStart, kShift, kSwing, kLand, kBody, kFinalHold, kDone };
  struct Pose {  // COM and heading
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    double yaw = 0.0;
  };

  bool CheckPose(const planner::CrawlPose& p, const Pose& before, int index,
                 ControllerResult* failure) const;
  // Checks a list of poses from `before`.
  bool CheckPoses(const std::vector<planner::CrawlPose>& list, Pose before,
                  ControllerResult* failure) const;
  void QueuePose(const planner::CrawlPose& p, const Pose& before);
  // Queues the creep cycles of a list of poses from `before`; returns the last pose.
  Pose QueuePoses(const std::vector<planner::CrawlPose>& list, Pose before);
  void BeginCycle(double now);
  void BeginShift(double now);
  void AdvancePhases(double now);
  double PhaseDuration(Phase phase) const;
  void Measure(const RobotState& s);
  void RelaxInternalForces(const RobotState& s, double dt);
  Eigen::Vector3d SoleSpot(const Pose& pose, int limb) const;  // nominal sole for a body pose
  // `measured` is the torso orientation, `tilt` its rotation from the crawl orientation.
  JointVector ComputeCommand(const RobotState& s, const Eigen::Matrix3d& measured,
                             const Eigen::AngleAxisd& tilt, double dt);

  CrawlConfig config_;
  const planner::RobotModel& model_;
  planner::KinematicsData kin_;

  std::deque<Pose> cycles_;  // creep cycles still to do (sub-poses)
  Pose last_;                // last accepted pose (for Append and the goal)
  bool has_waypoints_ = false;

  Phase phase_ = Phase::kIdle;
  double phase_start_ = 0.0, allowed_time_ = 0.0;
  gait::TickClock clock_;

  JointVector nominal_ = JointVector::Zero();       // head posture, IK seeds
  std::array<Eigen::Vector3d, kNumLimbs> offsets_;  // sole - COM in the body heading frame
  std::array<Eigen::Vector3d, kNumLimbs> feet_;     // commanded sole positions (world)
  std::array<double, kNumLimbs> foot_yaw_{};
  Eigen::Vector3d torso_offset_ = Eigen::Vector3d::Zero();  // torso - COM, body heading frame
  Pose body_;  // commanded body pose (COM, heading) at the end of the current motion
  Pose body_from_;
  Pose target_;               // pose of the current creep cycle
  double pending_yaw_ = 0.0;  // heading the body turns to during the next weight shift
  std::array<int, kNumLimbs> order_{};
  int limb_step_ = 0;  // index into order_ of the limb being moved
  int swing_ = -1;
  Eigen::Vector3d swing_from_ = Eigen::Vector3d::Zero(), swing_to_ = Eigen::Vector3d::Zero();
  double swing_yaw_from_ = 0.0, swing_yaw_to_ = 0.0;

  JointVector last_command_ = JointVector::Zero();
  JointVector ankle_offset_ = JointVector::Zero();
  bool has_last_command_ = false;
  Eigen::Vector3d com_desired_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_integral_ = Eigen::Vector3d::Zero();
  double heading_integral_ = 0.0;
  Eigen::Vector3d com_measured_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kNumLimbs> sole_measured_;
};

}  // namespace hmp::controllers
