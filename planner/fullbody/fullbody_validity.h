#pragma once
// Validity of full-body states and of the straight motions between them (paper, full-body
// representation): joint limits, collision of the real link geometry with the world and with
// itself (FCL), and static stability: the COM's ground projection inside the support polygon of
// the limbs in contact (soles on a face; hooks on a bar count as support points).
//
// Not thread-safe (owns FK and collision scratch); give each thread its own.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "planner/fullbody/whole_body_motion.h"
#include "planner/kinematics/collision_checker.h"
#include "planner/world/world_model.h"

namespace hmp::planner {

// Which limbs bear load on the world: sole flat on a face, or hook on a bar.
struct LimbContacts {
  std::array<bool, kNumLimbs> sole{};
  std::array<bool, kNumLimbs> hook{};
  static LimbContacts Feet() { return {{true, true, false, false}, {}}; }
  static LimbContacts AllFours() { return {{true, true, true, true}, {}}; }
  static LimbContacts SingleSupport(int stance_leg) {
    LimbContacts c;
    c.sole[stance_leg] = true;
    return c;
  }
  bool InContact(int limb) const { return sole[limb] || hook[limb]; }
  bool operator==(const LimbContacts& o) const { return sole == o.sole && hook == o.hook; }
  bool operator!=(const LimbContacts& o) const { return !(*this == o); }
  // The contacts a and b have in common: what a move from one to the other holds on the way.
  static LimbContacts Shared(const LimbContacts& a, const LimbContacts& b) {
    LimbContacts c;
    for (int l = 0; l < kNumLimbs; ++l) {
      c.sole[l] = a.sole[l] && b.sole[l];
      c.hook[l] = a.hook[l] && b.hook[l];
    }
    return c;
  }
};

struct ValidityOptions {
  // Contacts no deeper than this are not collisions (soles resting on their face).
  double penetration_tolerance = 0.004;  // m
  // The COM must lie this far inside the support polygon (quasi-static margin).
  double stability_margin = 0.02;  // m
  // Every link but the four end links (feet and hands, which touch the world on purpose) keeps
  // this far from the world: the executing robot lags and sways around its plan (measured: a
  // kneel's head went 4 cm further forward than planned).
  double body_clearance = 0.03;  // m
  // The end links keep this far from obstacles (class obstacle: walls, posts, boxes). They touch
  // supports, treads and bars on purpose, never an obstacle: planned with no such margin, a
  // hand swinging past a stair's rail post on the first tread touched it in physics (1-2 mm
  // planned clearance, 18 cm risers in a generated world, 2 of 2 seeds).
  double effector_clearance = 0.03;  // m
  // Straight motions are checked at this spacing of root travel / joint change.
  double motion_step = 0.03;  // m (root) and rad (largest joint change)
  // Links against each other (MuJoCo's model does not collide them: only this check does).
  bool check_self = true;
};

struct ValidityReport {
  bool ok = true;
  std::string message;  // what is wrong, naming the joint, the colliding pair or the COM margin
};

// The world's collision geometry as the collision checker sees it (planes as halfspaces);
// only the objects of class obstacle with `obstacles_only`.
std::vector<CollisionShape> CollisionShapesOf(const WorldModel& world, bool obstacles_only = false);

class FullBodyValidity {
 public:
  FullBodyValidity(const RobotModel& model, const WorldModel& world, ValidityOptions options = {});
  ~FullBodyValidity();

  ValidityReport Check(const BodyPose& pose, const LimbContacts& contacts) const;
  // Samples the straight motion (joints and root position linear, root orientation slerp) from
  // `from` to `to`, both ends excluded, with the given contacts held throughout.
  ValidityReport CheckMotion(const BodyPose& from, const BodyPose& to,
                             const LimbContacts& contacts) const;
  // Smallest distance (m) of a link other than the end links to the world; `closest` names it.
  double BodyClearance(const BodyPose& pose, std::string* closest = nullptr) const;
  // Smallest distance (m) of an end link (foot or hand) to an obstacle; +inf without obstacles.
  double EffectorClearance(const BodyPose& pose, std::string* closest = nullptr) const;
  // Signed distance (m) of the COM projection inside the support polygon (negative: outside).
  double StabilityMargin(const BodyPose& pose, const LimbContacts& contacts) const;

  const ValidityOptions& options() const { return options_; }

 private:
  // The same measures of the pose whose forward kinematics fk_ holds (Check computes it once).
  double BodyClearanceOfFk(std::string* closest) const;
  double EffectorClearanceOfFk(std::string* closest) const;
  double StabilityMarginOfFk(const LimbContacts& contacts) const;

  const RobotModel& model_;
  ValidityOptions options_;
  CollisionChecker checker_;
  // The world's obstacles alone, and every link but the end links (EffectorClearance).
  CollisionChecker obstacle_checker_;
  std::vector<int> non_end_links_;
  std::array<int, kNumLimbs> sole_plate_{};
  std::array<std::vector<int>, kNumLimbs> hook_geometries_{};
  mutable KinematicsData fk_;
  mutable std::unique_ptr<CollisionData> collision_data_;
  mutable std::unique_ptr<CollisionData> obstacle_data_;
};

}  // namespace hmp::planner
