#include "sim/world_info.h"

#include <string>

#include "planner/world/world_model.h"

namespace hmp::sim {

nlohmann::json WorldSemanticCounts(const mjModel* m) {
  using planner::SemanticClass;
  nlohmann::json out;
  for (SemanticClass c : {SemanticClass::kSupport, SemanticClass::kStair, SemanticClass::kRung,
                          SemanticClass::kHandrail, SemanticClass::kCrawlZone,
                          SemanticClass::kObstacle}) {
    out[planner::SemanticClassName(c)] = 0;
  }
  int semantic = 0;
  for (int g = 0; m->nuser_geom >= 1 && g < m->ngeom; ++g) {
    const auto c =
        planner::SemanticClassFromCode(static_cast<int>(m->geom_user[g * m->nuser_geom]));
    if (!c) continue;
    out[planner::SemanticClassName(*c)] = out[planner::SemanticClassName(*c)].get<int>() + 1;
    ++semantic;
  }
  nlohmann::json goals = nlohmann::json::array();
  for (int s = 0; s < m->nsite; ++s) {
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    if (name != nullptr && std::string(name).rfind("goal", 0) == 0) goals.push_back(name);
  }
  if (semantic == 0 && goals.empty()) return nlohmann::json::object();
  out["goals"] = goals;
  return out;
}

}  // namespace hmp::sim
