#include "sim/fall_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace hmp::sim {

using planner::Representation;

double TiltFromReference(const Eigen::Quaterniond& orientation,
                         const Eigen::Quaterniond& reference) {
  const Eigen::Vector3d up_now = orientation * (reference.conjugate() * Eigen::Vector3d::UnitZ());
  return std::acos(std::clamp(up_now.z(), -1.0, 1.0));
}

FallCriteria FallCriteriaFor(Representation mode, const Eigen::Quaterniond& reference) {
  FallCriteria criteria;
  criteria.reference = reference;
  switch (mode) {
    case Representation::kBiped:
      criteria.min_torso_clearance = 0.45;
      break;
    case Representation::kCrawl:
    case Representation::kLadder:
      criteria.min_torso_clearance = 0.30;
      break;
    case Representation::kFullBody:
      criteria.min_torso_clearance = 0.20;
      break;
  }
  return criteria;
}

Eigen::Quaterniond ModeReference(Representation mode) {
  if (mode == Representation::kCrawl) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()));
  }
  return Eigen::Quaterniond::Identity();
}

FallCriteria FallCriteriaForKeyframe(const Simulation& sim) {
  // Lying forward on all fours, the torso's z axis is near horizontal.
  const Representation mode =
      sim.TorsoTilt() > 0.8 ? Representation::kCrawl : Representation::kBiped;
  return FallCriteriaFor(mode, sim.TorsoOrientation());
}

double TorsoClearance(const Simulation& sim) {
  // Measured from the lowest sole, not from the contacts: on a ladder the latched hooks carry the
  // robot without touching their rungs, and the contacts left may all be above the torso.
  double lowest_sole = std::numeric_limits<double>::infinity();
  const mjData* d = sim.data();
  for (int l = 0; l < kNumLimbs; ++l) {
    lowest_sole = std::min(lowest_sole, d->site_xpos[3 * sim.robot().sole_site[l] + 2]);
  }
  return sim.TorsoPosition().z() - lowest_sole;
}

FallReport CheckFall(const Simulation& sim, const FallCriteria& criteria) {
  char detail[96];
  const double clearance = TorsoClearance(sim);
  if (clearance < criteria.min_torso_clearance) {
    std::snprintf(detail, sizeof(detail), ": torso %.3f m above its support, bound %.2f m",
                  clearance, criteria.min_torso_clearance);
    return {true, "torso_low", detail};
  }
  const double tilt = TiltFromReference(sim.TorsoOrientation(), criteria.reference);
  if (tilt > criteria.max_tilt) {
    std::snprintf(detail, sizeof(detail), ": %.3f rad from the mode's posture, bound %.2f rad",
                  tilt, criteria.max_tilt);
    return {true, "torso_tilt", detail};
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
