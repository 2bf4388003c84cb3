#pragma once
// The hand-over contract between consecutive segments of a hybrid path (issue: each segment's
// first state is the previous segment's last): checked before anything moves, so that a path
// whose segments do not meet is refused with a reason instead of falling (a ladder segment
// started from the floor was accepted and the robot fell at 3.5 s).
//
//   biped -> crawl, crawl -> biped, biped/crawl -> ladder, ladder -> crawl: refused; the robot
//     needs a full-body motion in between (kneel, stand up, mount; phase 2 makes them).
//   ladder -> biped: the last grasp hooks no foot (the robot already stands on the platform).
//   biped <-> fullbody: the full-body waypoint's soles (FK) are where the footsteps put them
//     (the walking controller's pivot foot; within `kFootTolerance`).
//   crawl <-> fullbody: the full-body waypoint is on all fours with its COM (FK) at the crawl
//     pose (within `kComTolerance`).
// Same-representation neighbours merge and need no check.

#include "controllers/segment_controller.h"
#include "planner/kinematics/robot_model.h"

namespace hmp::controllers {

inline constexpr double kFootTolerance = 0.10;  // m: what the walking controller re-anchors
inline constexpr double kComTolerance = 0.10;   // m: within the crawl controller's first cycle

// Succeeded() when `after` may follow `before`; Failed(invalid_segment, why) otherwise.
ControllerResult CheckHandOver(const planner::Segment& before, const planner::Segment& after,
                               const planner::RobotModel& model);

}  // namespace hmp::controllers
