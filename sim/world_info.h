#pragma once
// Counts of a world's semantic geoms (geom_user[0] codes, worlds/README.md) and its goal sites.

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>

namespace hmp::sim {

// {"support": n, "stair": n, "rung": n, "handrail": n, "crawl_zone": n, "obstacle": n,
//  "goals": [...]}; empty if the model has no semantic geoms (a bare robot model).
nlohmann::json WorldSemanticCounts(const mjModel* m);

}  // namespace hmp::sim
