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

}  // namespace hmp::sim
