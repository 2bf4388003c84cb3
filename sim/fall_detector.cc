#include "sim/fall_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace hmp::sim {

double TiltFromReference(const Eigen::Quaterniond& orientation,
                         const Eigen::Quaterniond& reference) {
  // Heading does not count as tilt: compare where the reference's up axis went.
  const Eigen::Vector3d up_now = orientation * (reference.conjugate() * Eigen::Vector3d::UnitZ());
  return std::acos(std::clamp(up_now.z(), -1.0, 1.0));
}

FallCriteria FallCriteriaForKeyframe(const Simulation& sim) {
  FallCriteria criteria;
  criteria.reference = sim.TorsoOrientation();
  const double tilt = sim.TorsoTilt();
  if (tilt > 0.8) {  // on all fours: torso frame about 0.6 m up, lying along the floor
    criteria.min_torso_clearance = 0.35;
  }
  return criteria;
}

FallReport CheckFall(const Simulation& sim, const FallCriteria& criteria) {
  const mjData* d = sim.data();
  const RobotIndex& index = sim.robot();
  double lowest_sole = std::numeric_limits<double>::infinity();
  for (int l = 0; l < kNumLimbs; ++l) lowest_sole = std::min(lowest_sole, d->site_xpos[3 * index.sole_site[l] + 2]);
  if (sim.TorsoPosition().z() - lowest_sole < criteria.min_torso_clearance) {
    return {true, "torso_low", ""};
  }
  if (TiltFromReference(sim.TorsoOrientation(), criteria.reference) > criteria.max_tilt) {
    return {true, "torso_tilt", ""};
  }
  if (criteria.only_effectors_touch) {
    for (const RobotContact& c : sim.RobotContacts()) {
      if (c.effector_limb < 0) return BodyContactFall(sim, c);
    }
  }
  return {};
}

FallReport BodyContactFall(const Simulation& sim, const RobotContact& contact) {
  const char* body = mj_id2name(sim.model(), mjOBJ_BODY, contact.robot_body);
  const char* geom =
      contact.world_geom >= 0 ? mj_id2name(sim.model(), mjOBJ_GEOM, contact.world_geom) : nullptr;
  FallReport report;
  report.fallen = true;
  report.reason = std::string("body_contact:") + (body ? body : "?") + "/" + (geom ? geom : "?");
  const double* frame = sim.data()->xpos + 3 * contact.robot_body;
  char where[120];
  std::snprintf(where, sizeof(where), " at (%.3f %.3f %.3f), body frame at (%.3f %.3f %.3f)",
                contact.position.x(), contact.position.y(), contact.position.z(), frame[0],
                frame[1], frame[2]);
  report.detail = where;
  return report;
}

}  // namespace hmp::sim
