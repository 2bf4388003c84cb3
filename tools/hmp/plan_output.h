#pragma once
// JSON form of a plan result (phase 1, and phase 2 when it ran), shared by `hmp plan` and `hmp bench plan`.

#include <nlohmann/json.hpp>

#include "planner/adaptive/adaptive_planner.h"

namespace hmp::cli {

inline nlohmann::json PlanResultJson(const planner::PlanResult& r) {
  nlohmann::json j;
  j["status"] = planner::ToString(r.status);
  j["message"] = r.message;
  j["cost"] = r.ok() ? nlohmann::json(r.cost) : nlohmann::json(nullptr);
  j["modes"] = r.modes;
  j["planning_time"] = r.planning_time;
  j["cpu_time"] = r.cpu_time;
  j["expansions"] = r.expansions;
  j["expansions_per_representation"] = {{"biped", r.expansions_per_representation[0]},
                                        {"crawl", r.expansions_per_representation[1]},
                                        {"ladder", r.expansions_per_representation[2]}};
  nlohmann::json queues = nlohmann::json::object();
  for (size_t i = 0; i < r.queue_names.size() && i < r.expansions_per_queue.size(); ++i) {
    queues[r.queue_names[i]] = r.expansions_per_queue[i];
  }
  j["expansions_per_queue"] = queues;
  j["generated"] = r.generated;
  if (r.tracking) {
    j["track_time"] = r.tracking->time;
    j["tracking"] = planner::TrackingStatsJson(*r.tracking);
    j["iterations"] = r.iterations;
    j["hd_regions"] = planner::HdRegionsJson(r.hd_regions);
  }
  if (r.ok()) {
    j["suboptimality_bound"] = r.suboptimality_bound;
    nlohmann::json segments = nlohmann::json::array();
    for (const auto& s : r.path.segments) {
      segments.push_back({{"representation", planner::ToString(s.representation())},
                          {"executable", s.executable},
                          {"waypoints", s.size()}});
    }
    j["segments"] = segments;
  }
  return j;
}

}  // namespace hmp::cli
