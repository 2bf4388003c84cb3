#pragma once
// Loading what the phase-1 planner needs from disk: the world MJCF (compiled by MuJoCo, read by
// the world loader) and the robot's URDF twin. Kept in sim/ because only MuJoCo can compile the
// world; the planner itself never sees MuJoCo.

#include <memory>
#include <string>

#include "planner/kinematics/robot_model.h"
#include "planner/world/world_model.h"

namespace hmp::sim {

struct PlanningWorld {
  std::string world_file;
  planner::WorldModel world;
  std::unique_ptr<planner::RobotModel> robot;  // null if the URDF could not be found
};

// Throws InputError (unreadable file, MuJoCo rejects it) or WorldLoadError (semantics). The URDF
// defaults to <source_dir>/models/mhi_humanoid.urdf; if absent the planner uses the spec's
// geometry.
PlanningWorld LoadPlanningWorld(const std::string& world_file, const std::string& source_dir = ".");

}  // namespace hmp::sim
