#pragma once
// Builds the planner's WorldModel from a compiled MuJoCo world (worlds/*.xml). Semantics come from
// geom_user[0], written by the worlds' default classes (worlds/common/world_common.xml):
// support=1 stair=2 rung=3 handrail=4 crawl_zone=5 obstacle=6. Goals are sites named "goal_*".

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "planner/path/robot_layout.h"
#include "planner/world/world_model.h"

namespace hmp::sim {

// Thrown for a world the planner cannot use; the message names the geom or site and the fix.
class WorldLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WorldLoadOptions {
  // Goal sites that must exist (e.g. {"goal_mid", "goal_top"}); missing ones throw.
  std::vector<std::string> required_goals;
  // Geoms of the body tree rooted at this body's root are the robot's and are skipped, whatever
  // their user code. A world without this body (a bare world) is fine.
  std::string robot_root_body = kRootBodyName;
};

// Reads every world geom's semantic code, type, world pose and size (poses from forward
// kinematics at qpos0 on a scratch mjData, so geoms on static child bodies are placed too).
// Rules, each violation a WorldLoadError naming the geom:
//   support: box upright about z, or upward plane; stair: upright box; rung, handrail: cylinder or
//   capsule; crawl_zone: upright box, contype = conaffinity = 0; obstacle: box, cylinder, capsule,
//   sphere. Unknown codes throw. A non-robot geom with code 0 is ignored if it cannot collide
//   (decoration) and throws if it can (the planner would not see it: give it class obstacle).
// Needs model->nuser_geom >= 1 (worlds set <size nuser_geom="1"/>).
planner::WorldModel LoadWorldModel(const mjModel* model, const WorldLoadOptions& options = {});

}  // namespace hmp::sim
