#pragma once
// Kneeling down onto all fours and standing up again (the stand <-> crawl transitions of the
// paper's multi-modal paths), generated for wherever the robot stands: any position, heading and
// floor height. Quasi-static and in two phases:
//   A. squat and pitch forward with the COM kept over the feet, the arms swinging from their
//      standing to their crawling posture; the last pose puts the hands flat on the floor below
//      where they are;
//   B. all four soles fixed, the root moves to the crawl posture placed so that its hind soles are
//      where the feet are (as the planner's kneel transition assumes, planner/reps/transitions.h).
// Standing up is the same motion backwards, ending in the stand posture. Every pose is a whole-
// body IK solution; validity (collision, stability) is the caller's (the tracker's) business.

#include <optional>
#include <string>
#include <vector>

#include "planner/fullbody/fullbody_validity.h"
#include "planner/fullbody/whole_body_motion.h"

namespace hmp::planner {

struct KneelParameters {
  double touch_down_pitch = 1.05;   // rad, torso pitch when the hands touch down
  double touch_down_height = 0.55;  // m, torso frame above the floor at touch-down
  int squat_steps = 6;              // waypoints of phase A
  int settle_steps = 4;             // waypoints of phase B
  double step_time = 1.5;           // s per waypoint
};

// A generated full-body motion: waypoints (with durations), the contacts each waypoint holds, and
// the whole-body pose it ends in.
struct BodyMotion {
  std::vector<FullBodyWaypoint> waypoints;
  std::vector<LimbContacts> contacts;  // one per waypoint
  std::vector<BodyPose> poses;         // one per waypoint (root and joints)
  void Add(const BodyPose& pose, const LimbContacts& c, double duration) {
    waypoints.push_back(MakeWaypoint(pose.root, pose.q, duration));
    contacts.push_back(c);
    poses.push_back(pose);
  }
};

// The stand posture (keyframe joints) with its soles on `left` / `right`'s face, facing their mean
// heading, the COM over the feet midpoint.
std::optional<BodyPose> StandPostureAt(WholeBody& body, const Eigen::Isometry3d& left,
                                       const Eigen::Isometry3d& right, std::string* why = nullptr);

// Kneels down from standing with the soles at `left` / `right` (flat, world frame).
std::optional<BodyMotion> KneelDown(WholeBody& body, const Eigen::Isometry3d& left,
                                    const Eigen::Isometry3d& right, const KneelParameters& p,
                                    std::string* why = nullptr);

// Stands up from the crawl posture whose hind soles stand on `left` / `right`: KneelDown's motion
// backwards, from its last pose (the robot already on all fours) to the stand posture.
std::optional<BodyMotion> StandUp(WholeBody& body, const Eigen::Isometry3d& left,
                                  const Eigen::Isometry3d& right, const KneelParameters& p,
                                  std::string* why = nullptr);

// The flat sole poses (left, right) of a squared stance: feet midpoint `feet_mid`, heading yaw,
// on a face at floor_z, sole centres `separation` apart.
std::pair<Eigen::Isometry3d, Eigen::Isometry3d> StanceSoles(const Eigen::Vector2d& feet_mid,
                                                            double yaw, double floor_z,
                                                            double separation);

}  // namespace hmp::planner
