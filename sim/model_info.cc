#include "sim/model_info.h"

#include <algorithm>
#include <cmath>

#include "sim/simulation.h"
#include "sim/world_info.h"

namespace hmp::sim {
namespace {

// Highest point of the robot's collision geometry in the current state.
double RobotTop(const Simulation& sim) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  double top = -1e9;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!sim.robot().is_robot_body[m->geom_bodyid[g]] || m->geom_contype[g] == 0) continue;
    const double* size = m->geom_size + 3 * g;
    const double* R = d->geom_xmat + 9 * g;  // row-major; column 2 is the local z axis
    double extent = 0;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        extent = std::abs(R[6]) * size[0] + std::abs(R[7]) * size[1] + std::abs(R[8]) * size[2];
        break;
      case mjGEOM_CAPSULE:
        extent = std::abs(R[8]) * size[1] + size[0];
        break;
      case mjGEOM_SPHERE:
        extent = size[0];
        break;
      default:
        extent = m->geom_rbound[g];
    }
    top = std::max(top, d->geom_xpos[3 * g + 2] + extent);
  }
  return top;
}

}  // namespace

nlohmann::json ModelInfo(const std::string& path) {
  Simulation sim = Simulation::FromFile(path);
  const mjModel* m = sim.model();
  nlohmann::json info;
  info["file"] = path;
  info["nq"] = m->nq;
  info["nv"] = m->nv;
  info["nu"] = m->nu;
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) {
    if (sim.robot().is_robot_body[b]) mass += m->body_mass[b];
  }
  info["mass"] = mass;
  std::vector<std::string> keys = sim.KeyframeNames();
  info["keyframes"] = keys;
  if (std::find(keys.begin(), keys.end(), "stand") != keys.end()) {
    sim.ResetToKeyframe("stand");
    info["standing_height"] = RobotTop(sim);
  }
  nlohmann::json limbs = nlohmann::json::array();
  for (int l = 0; l < kNumLimbs; ++l) {
    nlohmann::json joints = nlohmann::json::array();
    for (int j = 0; j < kJointsPerLimb; ++j) joints.push_back(LimbJointName(static_cast<Limb>(l), j));
    limbs.push_back({{"name", kLimbNames[l]},
                     {"joints", joints},
                     {"sole_site", SoleSiteName(static_cast<Limb>(l))},
                     {"hook_site", HookSiteName(static_cast<Limb>(l))}});
  }
  info["limbs"] = limbs;
  info["head_joints"] = {kHeadJointNames[0], kHeadJointNames[1]};
  const nlohmann::json world = WorldSemanticCounts(m);
  if (!world.empty()) info["world"] = world;
  return info;
}

}  // namespace hmp::sim
