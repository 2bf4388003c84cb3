#pragma once
// High-dimensional regions (paper, "Planning with Adaptive Dimensionality"; the plan/track
// iteration of Gochev et al.'s sbpl_adaptive): where tracking (phase 2) found no executable
// full-body motion for what phase 1 planned, the next phase-1 search may not take edges of those
// kinds out of any state whose reference point lies in the region.
//
// sbpl_adaptive plans inside such regions in the full-dimensional space. Our phase 1 has no
// full-body representation (phase 2's full-body search works one footstep at a time inside the
// tunnel), so phase 1 plans round a region instead: the same transition elsewhere (another
// stair flight, another place to kneel), or a way that needs none; where there is no way round,
// the query fails with tracking's reason. A region is a vertical cylinder: the horizontal
// distance from its centre and a height band.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/reps/rep_types.h"

namespace hmp::planner {

struct HdRegion {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;            // m, horizontal
  double z_lo = 0.0, z_hi = 0.0;  // m
  std::uint32_t kinds = 0;        // bit k set: ActionKind k is not taken out of the region
  std::string reason;             // what tracking could not do there

  static constexpr std::uint32_t Bit(ActionKind k) { return 1u << static_cast<int>(k); }
  bool Covers(const Eigen::Vector3d& p, ActionKind k) const {
    return (kinds & Bit(k)) != 0 && p.z() >= z_lo && p.z() <= z_hi &&
           (p.head<2>() - center).norm() <= radius;
  }
  // {"center": [x, y], "radius", "z": [lo, hi], "kinds": [names], "reason"}.
  nlohmann::json ToJson() const {
    nlohmann::json names = nlohmann::json::array();
    for (int k = 0; k < static_cast<int>(ActionKind::kNumKinds); ++k) {
      if ((kinds & (1u << k)) != 0) names.push_back(ToString(static_cast<ActionKind>(k)));
    }
    return {{"center", {center.x(), center.y()}},
            {"radius", radius},
            {"z", {z_lo, z_hi}},
            {"kinds", names},
            {"reason", reason}};
  }
};

inline nlohmann::json HdRegionsJson(const std::vector<HdRegion>& regions) {
  nlohmann::json out = nlohmann::json::array();
  for (const HdRegion& r : regions) out.push_back(r.ToJson());
  return out;
}

}  // namespace hmp::planner
