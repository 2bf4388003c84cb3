#pragma once
// Closest approach of the robot to the world during a run: the measure behind the planner's
// clearance margins (a path the planner calls valid must execute without touching anything).
// Distances between the MJCF's own collision geoms, computed with FCL (GJK) from the physics
// state after each step; MuJoCo's contact margins are no distance measure (its box-box collider
// reports separated boxes within the margin as deeply penetrating). Read-only: the physics is
// the same with or without the monitor.
//
// Two approaches, each with the pair and the time it happened:
//   - obstacle: any robot geom (effectors included: a swinging foot near a wall counts) to a
//     world geom of class obstacle (walls, pillars, ceilings, boxes);
//   - body: a robot geom other than an end effector's to any world geom (the fall judge's contact
//     rule as a distance: a knee above a tread, an elbow near a stile).
// And the robot's sweep in the frame of the mode it is in: walking, origin the midpoint of the leg
// soles and x the mean heading of the two soles; crawling, origin the COM and x where the torso
// lies (its z axis). How far its collision geoms reached forward, back and to either side over
// the run, for the legs, the arms and the trunk (torso and head) apart: what the planner's body
// boxes must contain.

#include <mujoco/mujoco.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/path/hybrid_path.h"
#include "sim/robot_index.h"

namespace hmp::sim {

struct Approach {
  double distance = 1e9;  // m; <= 0 touching or penetrating; 1e9: nothing within range
  double time = -1.0;     // s
  std::string robot_body;
  std::string world_geom;
  bool found() const { return time >= 0; }
  nlohmann::json ToJson() const;
};

// Extent of collision geoms in a mode's frame, m (the run's extremes; -1e9 before a sample).
struct Extent {
  double forward = -1e9, back = -1e9, left = -1e9, right = -1e9;
  bool sampled() const { return forward > -1e8; }
  nlohmann::json ToJson() const;
};
struct SweepExtent {
  Extent walking_legs, walking_arms, walking_trunk, crawling_legs, crawling_arms, crawling_trunk;
  nlohmann::json ToJson() const;
};

class ClearanceMonitor {
 public:
  // Pairs farther apart than `range` (bounding spheres) are not measured.
  ClearanceMonitor(const mjModel* model, const RobotIndex& index, double range = 0.3);
  ~ClearanceMonitor();

  // Measures the state of `data` after a step; the sweep only in biped and crawl mode.
  void Sample(const mjData* data, planner::Representation mode);

  const Approach& obstacle() const { return obstacle_; }
  const Approach& body() const { return body_; }
  const SweepExtent& sweep() const { return sweep_; }

 private:
  struct Shapes;
  void SampleSweep(const mjData* d, planner::Representation mode);

  const mjModel* model_;
  const RobotIndex& index_;
  double range_;
  std::unique_ptr<Shapes> shapes_;
  enum class Part { kTrunk, kLeg, kArm };
  std::vector<Part> part_;  // by body id
  Approach obstacle_;
  Approach body_;
  SweepExtent sweep_;
};

}  // namespace hmp::sim
