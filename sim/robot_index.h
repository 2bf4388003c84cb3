#pragma once
// Where the MHI humanoid's pieces live inside a compiled mjModel (a world that includes it).

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "planner/path/robot_layout.h"

namespace hmp::sim {

struct RobotIndex {
  int root_body = -1;      // "torso"
  int root_qpos_adr = -1;  // free joint: 3 position + 4 quaternion (w x y z)
  int root_dof_adr = -1;   // free joint: 3 linear (world) + 3 angular (body frame)
  // Per actuated joint, in robot_layout.h order (28 limb joints, then head).
  std::array<int, kNumActuatedJoints> joint{};
  std::array<int, kNumActuatedJoints> qpos_adr{};
  std::array<int, kNumActuatedJoints> dof_adr{};
  std::array<int, kNumActuatedJoints> actuator{};
  std::array<int, kNumLimbs> sole_site{};
  std::array<int, kNumLimbs> hook_site{};
  std::array<int, kNumLimbs> effector_body{};  // the limb's last link: sole plate and hook
  std::vector<bool> is_robot_body;             // by body id: inside the robot's subtree
};

// Resolves every name of robot_layout.h; throws InputError naming what is missing.
RobotIndex BuildRobotIndex(const mjModel* m);

// Which limb's end effector a body is, or -1.
int EffectorLimbOfBody(const RobotIndex& index, int body);

}  // namespace hmp::sim
