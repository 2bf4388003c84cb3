#pragma once
// Judges from the physics state whether the robot has fallen. A fall is any of:
// - the torso came down: its height above the lowest sole is below `min_torso_clearance`;
// - the torso tipped: its orientation is more than `max_tilt` from the mode's reference;
// - a robot body other than an end effector (sole plate or hook link) touches the world.

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "sim/simulation.h"

namespace hmp::sim {

struct FallCriteria {
  double min_torso_clearance = 0.45;  // m, torso frame above the lowest sole site
  double max_tilt = 0.7;              // rad (40 degrees) from the reference orientation
  Eigen::Quaterniond reference = Eigen::Quaterniond::Identity();  // upright standing
  bool only_effectors_touch = true;
};

// Criteria for a mode, taken from the keyframe the robot starts in: `stand` gives upright
// walking bounds, `crawl` the all-fours bounds (lower torso, torso pitched 90 degrees).
FallCriteria FallCriteriaForKeyframe(const Simulation& sim);

struct FallReport {
  bool fallen = false;
  std::string reason;  // "torso_low", "torso_tilt", "body_contact:<body>/<world geom>"
  std::string detail;  // for a message: where the contact was
};

FallReport CheckFall(const Simulation& sim, const FallCriteria& criteria);

// The fall of a robot body other than an end effector touching the world: which body, which
// world geom (rung, stile, edge) and where.
FallReport BodyContactFall(const Simulation& sim, const RobotContact& contact);

// Tilt of the torso against a reference orientation, rad (rotation angle of the difference).
double TiltFromReference(const Eigen::Quaterniond& orientation,
                         const Eigen::Quaterniond& reference);

}  // namespace hmp::sim
