#pragma once
// Collision checking of the robot's links (the URDF collision primitives; capsules reassembled)
// against a world of primitive shapes and against themselves, with FCL.
//
// Model/Data split: a CollisionChecker (robot geometry, world broadphase, pair lists) is immutable
// after construction and may be shared by const reference across threads; each thread owns a
// CollisionData (the robot's FCL objects at the query's pose).
//
// Self-collision allowed-pairs policy. A pair of links is never checked when:
//   * they are the same link (e.g. a foot's sole plate and its hook), or
//   * one is the nearest collision-bearing ancestor of the other, i.e. they meet at one joint
//     centre with only geometry-free links in between. For this robot that is exactly 13 pairs:
//       torso - each limb's upper link (<limb>_hip_pitch_link / _shoulder_pitch_link; the thigh
//               capsule's end sphere reaches into the torso box when the hip swings),
//       upper - lower link of each limb (knee/elbow),
//       lower - end link of each limb (<limb>_ankle_yaw_link / _wrist_yaw_link: ankle/wrist),
//       torso - head_pitch_link (neck).
//   * or the caller lists them in `allowed_self_pairs` (link names; replaces the default list,
//     so pass DefaultAllowedSelfPairs(model) plus extras to extend it).
// Everything else is checked: a limb against the torso beyond its own upper link (knee to chest),
// limb against limb (crossing legs), hand against thigh, arm against head.
// MuJoCo itself (contype 2 / conaffinity 1) never collides robot geoms with each other, so this
// checker is the only guard against self-intersecting plans.
//
// World contacts: chosen links or geometries may be allowed to touch the world (soles on the
// floor, a hook on its rung), and contacts no deeper than a penetration tolerance are allowed.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "planner/kinematics/collision_shape.h"
#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/robot_model.h"

namespace fcl {
template <typename S>
class CollisionObject;
template <typename S>
class BroadPhaseCollisionManager;
}  // namespace fcl

namespace hmp::planner {

using LinkPair = std::pair<std::string, std::string>;

// The default allowed self-collision pairs described above, as link names.
std::vector<LinkPair> DefaultAllowedSelfPairs(const RobotModel& model);

struct CollisionQuery {
  bool check_world = true;
  bool check_self = true;
  // Links (RobotModel link indices) whose contacts with the world are ignored, e.g. the feet.
  std::vector<int> allowed_world_links;
  // Single geometries (RobotModel::geometries() indices) allowed to touch the world, e.g. only
  // the sole plates, so that a foot's hook still counts.
  std::vector<int> allowed_world_geometries;
  // Contacts with penetration depth <= this (m) are allowed (world and self).
  double penetration_tolerance = 0.0;
  bool find_all = false;  // false: stop at the first collision
};

struct CollisionContact {
  int geometry = -1;          // robot geometry index
  int other_geometry = -1;    // robot geometry index for self-collision, else -1
  int world_shape = -1;       // index into the checker's world shapes, else -1
  std::string first, second;  // readable names: robot geometry (link) and world shape / geometry
  double depth = 0.0;         // penetration depth (m), >= 0
};

struct CollisionReport {
  bool in_collision = false;
  std::vector<CollisionContact> contacts;
  std::string Describe() const;  // "geomA (linkA) vs geomB; ..." or "collision-free"
};

class CollisionChecker;

// Per-thread scratch: the robot's FCL objects and the query's allowed-geometry flags.
class CollisionData {
 public:
  explicit CollisionData(const CollisionChecker& checker);
  ~CollisionData();
  CollisionData(CollisionData&&) noexcept;
  CollisionData& operator=(CollisionData&&) noexcept;

 private:
  friend class CollisionChecker;
  std::vector<std::unique_ptr<fcl::CollisionObject<double>>> objects_;
  std::vector<char> world_allowed_;
};

class CollisionChecker {
 public:
  // `world`: obstacles in world coordinates. Throws std::invalid_argument for a link name in
  // `allowed_self_pairs` that the model does not have, or a non-positive shape size.
  CollisionChecker(const RobotModel& model, std::vector<CollisionShape> world);
  CollisionChecker(const RobotModel& model, std::vector<CollisionShape> world,
                   const std::vector<LinkPair>& allowed_self_pairs);
  ~CollisionChecker();

  // True if the configuration in `fk` (from ForwardKinematics) is free of disallowed contacts.
  // `report` (optional) says which pairs collided.
  bool IsCollisionFree(const KinematicsData& fk, const CollisionQuery& query, CollisionData* data,
                       CollisionReport* report = nullptr) const;

  // Smallest distance (m) between a non-allowed robot geometry and the world; <= 0 when some
  // geometry touches or penetrates. +inf for an empty world. `closest` (optional) names the pair.
  double WorldDistance(const KinematicsData& fk, const CollisionQuery& query, CollisionData* data,
                       CollisionContact* closest = nullptr) const;

  // Robot geometry pairs (indices) that self-collision checks, after the allowed-pairs policy.
  const std::vector<std::pair<int, int>>& self_pairs() const { return self_pairs_; }
  const std::vector<CollisionShape>& world() const { return world_; }
  const RobotModel& model() const { return model_; }
  // Convenience: the link carrying each limb's sole plate and hook, and a geometry by name.
  int LimbEndLink(Limb limb) const { return model_.limb(limb).links.back(); }
  int GeometryIndex(const std::string& name) const;  // -1 if absent

 private:
  friend class CollisionData;
  struct WorldObjects;
  void UpdateRobot(const KinematicsData& fk, const CollisionQuery& query, CollisionData* d) const;
  bool CheckWorld(const CollisionQuery& query, CollisionData* d, CollisionReport* report) const;
  bool CheckSelf(const CollisionQuery& query, CollisionData* d, CollisionReport* report) const;

  const RobotModel& model_;
  std::vector<CollisionShape> world_;
  std::unique_ptr<WorldObjects> world_objects_;
  std::vector<std::pair<int, int>> self_pairs_;
};

}  // namespace hmp::planner
