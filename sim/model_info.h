#pragma once
// `hmp info`: what a model or world contains, as JSON.

#include <nlohmann/json.hpp>
#include <string>

namespace hmp::sim {

// nq, nv, nu, mass (kg), standing_height (m, top of the robot in keyframe `stand`), limbs with
// their joint names, keyframes; for a world also its semantic counts. Throws InputError.
nlohmann::json ModelInfo(const std::string& path);

}  // namespace hmp::sim
