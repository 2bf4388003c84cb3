#pragma once
// Draws a hybrid path into a rendered scene: decorations only, no physics.
//
// Footsteps are thin sole-sized plates (left foot blue, right foot red), crawl poses green arrows
// along the heading, ladder grasps spheres at the hook targets (yellow when the hook holds), full
// body waypoints cyan spheres at the root. A line through the path's reference points (feet
// mid-point, COM, hook centroid, root) shows the route; segments no controller can execute
// directly are drawn in orange.

#include <mujoco/mujoco.h>

#include "planner/path/hybrid_path.h"

namespace hmp::sim {

// Appends markers to `scene` (stops quietly when the scene is full). Returns how many were added.
int AddPathMarkers(const planner::HybridPath& path, mjvScene* scene);

// Robot ghosts: the robot's own geoms, translucent, posed at the first, middle and last waypoint
// of every full-body segment (at most `max_ghosts` in all, spread over the path), so a reviewer
// sees the kneel, the stair steps and the mount reach, not only their roots. `m` is the world
// the path is drawn in (it must include the robot). Returns how many ghosts were added.
int AddRobotGhosts(const mjModel* m, const planner::HybridPath& path, mjvScene* scene,
                   int max_ghosts = 12);

}  // namespace hmp::sim
