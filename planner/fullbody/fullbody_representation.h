#pragma once
// The full-body representation (paper, Section "Low-Dimensional Representations", full-body
// part): the 6 root variables and the 28 limb joints, plus which limbs bear load (sole on a
// face, hook on a bar). States are continuous; the lattice (1 cm for the root position, 5
// degrees for the root's angles and every joint) only names them, so that two states in one
// cell are one search state and a sole kept on its face by IK stays exactly there.
//
// The paper's four primitive types, each checked with FullBodyValidity (joint limits, FCL
// collision of the link geometry with the world and itself, 3 cm body clearance, static
// stability over the contacts) at the new state and along the straight move to it:
//   - joint: one joint of a free limb +-5 degrees;
//   - effector: a free limb's sole frame +-2.5 cm in world x, y or z, through its IK;
//   - root: the root +-5 cm in world x, y or z, or turned about world z by +-11.25, 22.5 or 45
//     degrees, the limbs in contact re-solved by IK so that their soles stay where they are;
//   - adaptive motion primitives, computed on the fly for a limb that has a target (a sole pose
//     on a face the caller chose from the supports near the path): the body shifted over the
//     other supports, free arms into the controllers' postures (hanging, or carried in front of
//     the chest), the limb released and lifted off its face, carried over the target (at
//     the lowest of a few heights whose way is clear: straight up to it first where that is
//     higher than where the sole is), set down onto it and loaded.
// Each state is kept inside a tunnel around the phase-1 path (planner/fullbody/tunnel.h): its
// projection (the COM on the ground) within the tunnel's radius.
//
// Not thread-safe (owns kinematics and validity scratch).

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/fullbody/fullbody_validity.h"
#include "planner/fullbody/tunnel.h"
#include "planner/fullbody/whole_body_motion.h"
#include "planner/search/graph.h"

namespace hmp::planner {

struct FullBodyState {
  BodyPose pose;
  LimbContacts contacts;
};

// kExperience and kSnap: the moves along and onto an experience graph (planner/egraph).
enum class FullBodyPrimitive : std::int8_t {
  kJoint,
  kEffector,
  kRoot,
  kAdaptive,
  kExperience,
  kSnap
};
const char* ToString(FullBodyPrimitive p);

struct FullBodyOptions {
  double cell = 0.01;                     // m, root position lattice
  double angle_bin = 5.0 * M_PI / 180.0;  // rad, root angles and joints
  double joint_step = 5.0 * M_PI / 180.0;
  double effector_step = 0.025;  // m
  double root_step = 0.05;       // m
  std::vector<double> root_turns = {11.25 * M_PI / 180.0, 22.5 * M_PI / 180.0, M_PI / 4.0};
  double lift = 0.06;  // m, an adaptive primitive lifts a sole this far off its face
  // Time costs (s): the joint-trajectory controller's pace, not its limits.
  double joint_speed = 0.5;     // rad/s
  double effector_speed = 0.1;  // m/s
  double root_speed = 0.05;     // m/s
  double turn_speed = 0.2;      // rad/s
  double contact_time = 0.5;    // s, to load or unload a limb
  // Which primitive types are offered (tests turn them off to see each alone).
  bool joints = true, effectors = true, roots = true, adaptive = true;
};

// Where the caller wants a limb: its sole frame at `sole` (world), loaded.
struct SoleTarget {
  Limb limb = Limb::kLeftLeg;
  Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
};

// One outgoing move: the state it reaches and what it is.
struct FullBodyMove {
  FullBodyState to;
  // Poses the move passes through on its way to `to` (an adaptive carry's rise), each a
  // waypoint of its own, held with the contacts both ends share.
  std::vector<BodyPose> via;
  FullBodyPrimitive primitive = FullBodyPrimitive::kJoint;
  double cost = 0.0;  // s
  std::string label;  // e.g. "right_leg joint 3 +5 deg", "root x -5 cm"
  // Time of each leg (via poses, then `to`) when the move knows it (a demonstration's); empty:
  // the cost split evenly.
  std::vector<double> durations;
};

class FullBodyRepresentation {
 public:
  FullBodyRepresentation(const RobotModel& robot, const WorldModel& world,
                         ValidityOptions validity = {}, FullBodyOptions options = {});

  // The limbs' targets for the adaptive primitives (none: no adaptive primitives).
  void SetTargets(std::vector<SoleTarget> targets) { targets_ = std::move(targets); }
  void SetTunnel(std::optional<Tunnel> tunnel) { tunnel_ = std::move(tunnel); }
  const std::vector<SoleTarget>& targets() const { return targets_; }

  // Every valid move of the given primitive types from `s` (why_not, when given, collects the
  // reason of each refused one: tests and debugging).
  std::vector<FullBodyMove> Moves(const FullBodyState& s,
                                  std::vector<std::string>* why_not = nullptr);
  // Whether `s` is a valid state: FullBodyValidity's check and inside the tunnel.
  ValidityReport Check(const FullBodyState& s) const;

  // A move to `to`'s root and joints (and contacts), with every limb in contact at both ends kept
  // on `from`'s hold by IK, checked as every other move (at `to`, at each via pose, along the
  // way); nullopt (why, when given: the reason) if a held limb does not reach or it is invalid.
  // The via poses must already hold the shared contacts (HoldShared).
  std::optional<FullBodyMove> Reach(const FullBodyState& from, FullBodyState to,
                                    FullBodyPrimitive p, double cost, std::string label,
                                    std::string* why = nullptr, std::vector<BodyPose> via = {});
  // The limbs in contact in both `from` and `to` re-solved onto from's holds from to's root;
  // false if one does not reach.
  bool HoldShared(const FullBodyState& from, FullBodyState* to) const;
  // Seconds for the joint-trajectory controller to go from a to b at the representation's
  // speeds: the slowest of the root's travel, its turn and the joints.
  double MoveTime(const BodyPose& a, const BodyPose& b) const;

  // The lattice cell naming a state.
  struct Key {
    std::array<std::int32_t, 6 + kNumLimbs * kJointsPerLimb> cells{};
    std::uint8_t soles = 0, hooks = 0;
    bool operator==(const Key& o) const {
      return cells == o.cells && soles == o.soles && hooks == o.hooks;
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  Key KeyOf(const FullBodyState& s) const;

  // Projections to the low-dimensional representations, by forward kinematics: the leg soles
  // (biped), the COM and the torso's heading (crawl, and the tunnel's measure).
  std::array<Eigen::Isometry3d, 2> BipedProjection(const FullBodyState& s);
  Eigen::Vector3d Com(const FullBodyState& s);

  // Seconds still needed at least: every target's sole distance at the effector speed, plus
  // lifting or loading where its contact state must change.
  double Heuristic(const FullBodyState& s);
  // How far (m) the COM must still move before `limb` can lift: before it can, the other
  // contacts must carry the body, the COM that far inside their support.
  double LiftShortfall(const FullBodyState& s, int limb) const;
  // Every target reached and loaded.
  bool AtTargets(const FullBodyState& s, double tolerance = 0.005);  // m, as the primitives

  const FullBodyOptions& options() const { return options_; }
  WholeBody& body() { return body_; }

 private:
  // Tries one candidate; appends it when valid (and inside the tunnel), else records why.
  // Returns whether it was valid.
  bool Offer(const FullBodyState& from, FullBodyState to, FullBodyPrimitive p, double cost,
             std::string label, std::vector<FullBodyMove>* out, std::vector<std::string>* why,
             std::vector<BodyPose> via = {});
  void JointMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                  std::vector<std::string>* why);
  void EffectorMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                     std::vector<std::string>* why);
  void RootMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                 std::vector<std::string>* why);
  void AdaptiveMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                     std::vector<std::string>* why);
  // Free arms into the controllers' own postures (the inverse projection's nominal set): hanging
  // as standing, or carried in front of the chest. Offered whenever targets are set.
  void ArmPostureMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                       std::vector<std::string>* why);
  IkResult SolvePosition(Limb limb, const Eigen::Vector3d& hook_local, const LimbJoints& seed) const;
  // `arms` (free) into the carrying posture: the pose with them swung forward on the way, the
  // pose with them carried, and the time it takes.
  struct ArmsMove {
    BodyPose swung, carried;
    double time = 0.0;
  };
  std::optional<ArmsMove> CarryArms(const FullBodyState& s, const std::vector<Limb>& arms) const;
  // The adaptive carry of a free limb to over its target: at the lowest of kCarryHeights
  // heights (from the higher of where it is and the lift above the target, a lift apart) whose
  // way is valid, straight up first where needed.
  static constexpr int kCarryHeights = 5;
  void CarryOver(const FullBodyState& s, const SoleTarget& t, std::vector<FullBodyMove>* out,
                 std::vector<std::string>* why);
  // The adaptive primitive that makes a loaded limb free to lift: the root moved (the limbs in
  // contact held) until the COM is over the middle of the other supports.
  void BalanceOver(const FullBodyState& s, int limb, std::vector<FullBodyMove>* out,
                   std::vector<std::string>* why);
  // The first valid way of bringing the COM to com_goal (the limbs in contact held): the arms as
  // they are or carried, the root at its height, a step up or down, leaned forward or not.
  void BalanceTo(const FullBodyState& s, const Eigen::Vector2d& com_goal, const std::string& label,
                 std::vector<FullBodyMove>* out, std::vector<std::string>* why);
  // The limbs in contact re-solved onto their soles (hooks) from a new root; false if one
  // does not reach.
  bool HoldContacts(const FullBodyState& from, FullBodyState* to) const;
  bool Hold(const FullBodyState& from, const LimbContacts& held, FullBodyState* to) const;
  // One limb's joints putting its sole frame at `sole` (world) from the state's root.
  std::optional<LimbJoints> SolveSole(const FullBodyState& s, Limb limb,
                                      const Eigen::Isometry3d& sole) const;
  Eigen::Isometry3d SoleOf(const FullBodyState& s, Limb limb);

  const RobotModel& robot_;
  FullBodyOptions options_;
  FullBodyValidity validity_;
  WholeBody body_;
  mutable KinematicsData fk_;
  std::vector<SoleTarget> targets_;
  std::optional<Tunnel> tunnel_;
};

}  // namespace hmp::planner
