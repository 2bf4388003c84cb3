#pragma once
// Mounting and dismounting a ladder, and the climb between, as the ladder controller executes
// them (controllers/ladder_controller.h), generated from the world's features: the rungs the
// phase-1 ladder segment hooks, the upright handrails beside them (stiles), the horizontal
// handrails over the platform the ladder leads to (grab bars or grab rails), and that platform's
// face. Nothing here knows a world's names, coordinates or rung indices; any heading works.
//
//   Mount (standing at the ladder's foot -> hands hooked on the hand rung): a full-body motion
//     that reaches both hooks to their pre-seat points (above and behind the hand rung's targets,
//     where the ladder controller's seat starts), the COM kept over the feet; then a first
//     ladder grasp that seats and latches the hands with the feet still standing. The seat itself
//     is the controller's (it moves each hook from where it measures it and re-seats a miss).
//   Climb: the phase-1 grasps with hook targets the controller reaches: the rung each limb hooks
//     is kept, its place along the rung is the controller's (hands near the middle, where the
//     body does not swing about one hand), the hook's orientation is searched (tilt about the bar,
//     then a turn, then a roll about the hook's own axis) so that the analytic limb IK reaches it
//     from the torso pose the controller keeps, and a torso pose is stated where that rule does
//     not reach. Rolls are tried only where no unrolled orientation gives a valid grasp (a side
//     rail along the climb, reached forward: a turn there brings the plate across the bar).
//   Dismount (top of the phase-1 climb -> standing on the platform): up to the rung level with
//     the platform (hands up the stiles, feet wide), hands onto holds over the platform found on
//     the world's handrails, torso up and forward over the top rung, the feet flat onto the
//     platform at the next biped segment's first stance, the torso over them, the hands released
//     into a carrying posture (in front of the chest, inside the shoulders and above the holds:
//     the walking controller keeps the arms where it finds them, and walks out between the
//     rails). Every grasp states its torso pose: the nearest to a nominal one from which every
//     limb reaches its old and its new target with a margin (the torso does not stop exactly
//     where it is sent), high enough over the feet for the fall check.
//
// Every generated pose is checked with FullBodyValidity: joint limits, collision of the real
// link geometry and the 3 cm body clearance; static stability for the full-body waypoints and the
// free-standing end (hooked poses hang from the ladder and have no support polygon). Each limb
// that moves between grasps is checked clear of the world along the way the ladder controller
// takes its hook (planner/kinematics/hook_way.h).
//
// Not thread-safe (owns kinematics and collision scratch).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/fullbody/fullbody_validity.h"
#include "planner/fullbody/kneeling.h"
#include "planner/fullbody/whole_body_motion.h"
#include "planner/kinematics/hook_way.h"
#include "planner/path/hybrid_path.h"
#include "planner/world/world_model.h"

namespace hmp::planner {

struct LadderMountingOptions {
  // The ladder controller's settings the grasps are made for (LadderConfig's defaults in
  // controllers/ladder_controller.h; the planner may not include controllers/). Change both.
  double torso_back = 0.6;      // m, torso behind the mean hook target (the controller's rule)
  double torso_up = -0.15;      // m, torso above the mean hook target
  HookWayParams hook_way;       // the controller's clearance, standoff and across rise
  double way_step = 0.03;       // m, the hook's way checked at points this far apart
  double max_limb_step = 0.75;  // m, one limb's target change between grasps
  // Where on a rung (from the ladder's middle along it): measured with the fixture
  // (tools/fixtures/make_ladder_climb_fixture.cc, 20/20): hands at 0.2 let the body swing about
  // the one holding hand.
  double hand_spread = 0.12;
  double foot_spread = 0.11;
  // Feet wide while the hands hold the stiles: a hand letting go turns the body about the other
  // hand, and the feet's spread resists it.
  double stile_foot_spread = 0.22;
  double stile_torso_back = 0.45;  // m, torso behind the ladder while the hands are on stiles
  double hands_above_feet = 1.2;   // m, at most, hands on stiles (arms not stretched straight)
  double stile_top_margin = 0.1;   // m, hands this far below a stile's upper end at most
  // Mount reach: full-body waypoints and their durations.
  int reach_steps = 3;
  double reach_time = 2.0;        // s per waypoint
  double mount_com_ahead = 0.02;  // m, COM target ahead of the feet midpoint while reaching
  // Torso poses: reach margin (m, the torso moved this much along the ladder's normal and twice
  // upwards must still reach), torso frame at least this far above the lower foot (the fall
  // detector's ladder clearance is 0.30 m), and the search grid.
  double torso_margin = 0.04;
  // rad, the torso also turned this much about the vertical must still reach (measured on the
  // facility dismount: 4.5 degrees about the holding hand while the other reached for a rail)
  double torso_yaw_margin = 0.08;
  double torso_over_feet = 0.35;
  double torso_search = 0.2;  // m, half range in the normal and vertical directions
  double torso_grid = 0.025;  // m
  // Dismount: holds over the platform on horizontal handrails, from the top rung's middle:
  // height above the platform, distance behind the rung line, offset to the hand's side.
  double hold_min_height = 0.55, hold_max_height = 1.25;
  double hold_min_behind = 0.1, hold_max_behind = 0.8;
  double first_hold_max_behind = 0.45;  // m, the first holds, reached from behind the ladder
  double stand_hold_ahead = 0.2;        // m, the last holds ahead of the standing torso
  double hold_max_side = 0.6;
  double hold_end_margin = 0.05;  // m, from a bar's ends (not on a corner)
  int max_hold_choices = 6;       // hold pairs tried, best first
  // Torso poses of the dismount, relative to the top rung's middle (behind = towards the
  // platform) and the feet's height there; then over the platform, then the stand posture.
  double top_torso_behind = -0.4, top_torso_up = 0.4;
  double rise_torso_up = 0.75;
  double over_torso_behind = 0.22, over_torso_up = 0.8;
  // Carrying posture after letting go (hook site in the torso frame: forward, to the side, up).
  double carry_forward = 0.38, carry_side = 0.17, carry_up = 0.30;
  // Validity of hanging poses (no static stability: the ladder holds the body).
  double body_clearance = 0.03;  // m
  // Body clearance of the mount's reach, which the joint-trajectory controller executes from
  // wherever the walk left the robot: measured on facility goal_top, the walk ended 1-3.5 cm off
  // its last stance and turned 3 degrees (4 cm at an elbow 0.8 m out), and the torso leaned 2 cm
  // further than planned under the reaching arms. With 3 cm an elbow touched the rung below the
  // hand rung.
  double reach_clearance = 0.03;  // m
};

// A ladder motion: full-body waypoints before the grasps (the mount's reach; empty otherwise),
// then the ladder grasps, each with what it does.
struct LadderMotion {
  BodyMotion reach;
  std::vector<LadderGrasp> grasps;
  std::vector<std::string> labels;  // one per grasp
};

class LadderMounting {
 public:
  // The ladder's horizontal frame.
  struct Frame {
    Eigen::Vector3d forward = Eigen::Vector3d::UnitX();  // from the climber into the ladder
    Eigen::Vector3d left = Eigen::Vector3d::UnitY();     // the climber's left
  };

  LadderMounting(const RobotModel& robot, const WorldModel& world,
                 LadderMountingOptions options = {});
  ~LadderMounting();

  // From standing with the soles at `left` / `right` (flat, world) at the ladder's foot to the
  // hands hooked on the rung that `first` (the phase-1 segment's first grasp) gives them, the
  // feet still standing. nullopt with `why` when no valid motion is found.
  std::optional<LadderMotion> Mount(const Eigen::Isometry3d& left, const Eigen::Isometry3d& right,
                                    const LadderGrasp& first, std::string* why = nullptr);

  // The phase-1 grasps made executable (see above), from `from` (the grasp the robot holds, e.g.
  // the mount's last one).
  std::optional<LadderMotion> Climb(const LadderGrasp& from, const std::vector<LadderGrasp>& phase1,
                                    std::string* why = nullptr);

  // From `from` (the robot on the ladder, its top part) to standing with the soles at `left` /
  // `right` on the platform behind the ladder, hands free.
  std::optional<LadderMotion> Dismount(const LadderGrasp& from, const Eigen::Isometry3d& left,
                                       const Eigen::Isometry3d& right, std::string* why = nullptr);

  // The torso pose the ladder controller keeps for a grasp (its rule, or the stated torso).
  Eigen::Isometry3d TorsoPoseFor(const LadderGrasp& grasp) const;
  // Whether every limb's IK reaches its hook target of `grasp` from `torso`.
  bool Reaches(const LadderGrasp& grasp, const Eigen::Isometry3d& torso) const;
  // The whole-body pose of `grasp` held from `torso` (each limb's IK as the controller solves
  // it); nullopt when a limb does not reach.
  std::optional<BodyPose> PoseFor(const LadderGrasp& grasp, const Eigen::Isometry3d& torso) const;
  // Validity of that pose (hanging: no stability unless no hook holds).
  ValidityReport Check(const LadderGrasp& grasp, const Eigen::Isometry3d& torso) const;
  // `self`: the links against each other too (not along a hook's way: see HookWayValid).
  ValidityReport CheckPose(const BodyPose& pose, const std::array<bool, kNumLimbs>& hooked,
                           bool self = true) const;
  // One limb's joints for a hook target from the torso, as the ladder controller solves them
  // (legs with the knee ahead where that reaches; a clamped solution at a joint limit taken);
  // nullopt when the target is out of reach (the controller then keeps the limb where it was).
  std::optional<LimbJoints> SolveHook(int limb, const Eigen::Isometry3d& torso,
                                      const Eigen::Isometry3d& target,
                                      const LimbJoints& seed) const;

  const LadderMountingOptions& options() const { return options_; }

 private:
  class Builder;
  // One limb's IK for a hook target in the torso frame, as the ladder controller solves it.
  IkResult SolveAsController(int limb, const Eigen::Isometry3d& local,
                             const LimbJoints& seed) const;
  std::optional<LadderMotion> MountOnto(const Eigen::Isometry3d& left,
                                        const Eigen::Isometry3d& right, const BodyPose& stand,
                                        const Frame& frame, const Bar& hand_rung,
                                        const Bar& foot_rung, double spread, double lean,
                                        std::string* why);
  const RobotModel& robot_;
  const WorldModel& world_;
  LadderMountingOptions options_;
  mutable WholeBody body_;
  std::unique_ptr<FullBodyValidity> standing_, reaching_, hanging_, hook_way_;
};

}  // namespace hmp::planner
