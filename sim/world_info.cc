#include "sim/world_info.h"

#include <array>
#include <string>

namespace hmp::sim {

nlohmann::json WorldSemanticCounts(const mjModel* m) {
  static constexpr std::array<const char*, 7> kNames = {
      "", "support", "stair", "rung", "handrail", "crawl_zone", "obstacle"};
  std::array<int, 7> counts{};
  int semantic = 0;
  if (m->nuser_geom >= 1) {
    for (int g = 0; g < m->ngeom; ++g) {
      const int code = static_cast<int>(m->geom_user[g * m->nuser_geom]);
      if (code >= 1 && code < static_cast<int>(kNames.size())) {
        ++counts[code];
        ++semantic;
      }
    }
  }
  nlohmann::json goals = nlohmann::json::array();
  for (int s = 0; s < m->nsite; ++s) {
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    if (name != nullptr && std::string(name).rfind("goal", 0) == 0) goals.push_back(name);
  }
  if (semantic == 0 && goals.empty()) return nlohmann::json::object();
  nlohmann::json out;
  for (size_t c = 1; c < kNames.size(); ++c) out[kNames[c]] = counts[c];
  out["goals"] = goals;
  return out;
}

}  // namespace hmp::sim
