#include "sim/robot_index.h"

#include "sim/mujoco_model.h"

namespace hmp::sim {
namespace {

int RequireId(const mjModel* m, int type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw InputError(std::string("model has no ") + what + " named '" + name +
                     "': is models/mhi_humanoid.xml included?");
  }
  return id;
}

std::string ActuatedJointName(int i) {
  return i < kNumLimbJoints ? LimbJointName(i) : kHeadJointNames[i - kNumLimbJoints];
}

}  // namespace

RobotIndex BuildRobotIndex(const mjModel* m) {
  RobotIndex index;
  index.root_body = RequireId(m, mjOBJ_BODY, kRootBodyName, "body");
  const int root_joint = RequireId(m, mjOBJ_JOINT, kRootJointName, "joint");
  if (m->jnt_type[root_joint] != mjJNT_FREE) {
    throw InputError(std::string("joint '") + kRootJointName + "' must be a free joint");
  }
  index.root_qpos_adr = m->jnt_qposadr[root_joint];
  index.root_dof_adr = m->jnt_dofadr[root_joint];
  for (int i = 0; i < kNumActuatedJoints; ++i) {
    const std::string name = ActuatedJointName(i);
    const int j = RequireId(m, mjOBJ_JOINT, name, "joint");
    index.joint[i] = j;
    index.qpos_adr[i] = m->jnt_qposadr[j];
    index.dof_adr[i] = m->jnt_dofadr[j];
    index.actuator[i] = RequireId(m, mjOBJ_ACTUATOR, name, "actuator");
  }
  for (int l = 0; l < kNumLimbs; ++l) {
    const Limb limb = static_cast<Limb>(l);
    index.sole_site[l] = RequireId(m, mjOBJ_SITE, SoleSiteName(limb), "site");
    index.hook_site[l] = RequireId(m, mjOBJ_SITE, HookSiteName(limb), "site");
    index.effector_body[l] = m->site_bodyid[index.sole_site[l]];
  }
  index.is_robot_body.assign(m->nbody, false);
  for (int b = 0; b < m->nbody; ++b) {
    for (int p = b; p > 0; p = m->body_parentid[p]) {
      if (p == index.root_body) {
        index.is_robot_body[b] = true;
        break;
      }
    }
  }
  return index;
}

int EffectorLimbOfBody(const RobotIndex& index, int body) {
  for (int l = 0; l < kNumLimbs; ++l) {
    if (index.effector_body[l] == body) return l;
  }
  return -1;
}

}  // namespace hmp::sim
