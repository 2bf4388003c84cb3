#pragma once
// The one judge of falls, from the physics state. `hmp sim`, `hmp execute` and every benchmark
// use it; controllers report their own failures (a waypoint out of reach, a latch that did not
// hold) but never judge falls. A fall is any of:
// - the torso came down: its height above the lowest sole is below `min_torso_clearance`;
// - the torso tipped: the posture's up axis turned more than `max_tilt` away from world up.
//   Posture-relative: the reference orientation says which torso axis points up in the mode
//   (torso z standing, torso -x on all fours), so a heading change is never tilt;
// - a robot body other than an end effector (sole plate or hook link) touches the world.

#include <Eigen/Geometry>
#include <string>

#include "planner/path/hybrid_path.h"
#include "sim/simulation.h"

namespace hmp::sim {

struct FallCriteria {
  double min_torso_clearance = 0.45;  // m, torso frame above the lowest sole
  double max_tilt = 0.7;              // rad (40 degrees) from the reference posture
  Eigen::Quaterniond reference = Eigen::Quaterniond::Identity();  // upright standing
  bool only_effectors_touch = true;
};

// Bounds of a mode about a reference posture: walking 0.45 m clearance, crawling and the ladder
// 0.30 m, full-body motion (kneeling, stepping up stairs) 0.20 m; 40 degrees of tilt in all.
FallCriteria FallCriteriaFor(planner::Representation mode, const Eigen::Quaterniond& reference);

// The posture a mode is judged against when the path states none: upright for walking and the
// ladder, the torso lying forward (pitched +90 degrees, heading free) for crawling.
Eigen::Quaterniond ModeReference(planner::Representation mode);

// Criteria for the keyframe the robot starts in (`hmp sim`): the torso's start orientation as
// the reference, with the crawl bounds when it starts on all fours.
FallCriteria FallCriteriaForKeyframe(const Simulation& sim);

struct FallReport {
  bool fallen = false;
  std::string reason;  // "torso_low", "torso_tilt", "body_contact:<body>/<world geom>"
  std::string detail;  // for a message: the measured value or where the contact was
};

FallReport CheckFall(const Simulation& sim, const FallCriteria& criteria);

// The fall of a robot body other than an end effector touching the world: which body, which
// world geom (rung, stile, edge) and where.
FallReport BodyContactFall(const Simulation& sim, const RobotContact& contact);

// Tilt of the torso against a reference posture, rad: the angle between world up and where the
// torso axis that points up in the reference points now. Heading does not count.
double TiltFromReference(const Eigen::Quaterniond& orientation,
                         const Eigen::Quaterniond& reference);

// Height of the torso frame above the lowest sole site, m.
double TorsoClearance(const Simulation& sim);

}  // namespace hmp::sim
