#pragma once
// Planning with adaptive dimensionality, phase 1 (paper, Sections "Planning with Adaptive
// Dimensionality" and "MR-MHA*"): MR-MHA* over the multi-representation graph (biped, crawl,
// ladder and their transitions) with the paper's heuristic lists, returning the adaptively-
// dimensional path as a HybridPath; with PlanPhase::kFull, phase 2 (tracking.h) then makes every
// segment executable. Where tracking fails, the plan/track iteration (sbpl_adaptive's) adds a
// high-dimensional region round the phase-1 segment it failed at (planner/reps/hd_region.h) and
// plans again, up to max_iterations, phase 1 and tracking each within their own total budget
// (time_limit, tracking.time_limit, over all iterations). AdaptivePlanner keeps the world-level
// data (terrain, heuristic grids per goal) that both phases share.
//
// Threading: an AdaptivePlanner is immutable apart from its goal-grid cache (mutex-guarded), so
// many threads may call Plan() on one instance at once; each call owns its graph and search.

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "planner/adaptive/tracking.h"
#include "planner/heuristics/heuristic_lists.h"
#include "planner/path/hybrid_path.h"
#include "planner/reps/multi_rep_graph.h"
#include "planner/search/search_algorithm.h"
#include "planner/world/world_model.h"

namespace hmp::planner {

class RobotModel;

enum class PlanStatus {
  kSuccess,
  kNoPathExists,
  kTimeLimit,  // also an expansion budget or the stop flag: no plan yet, more budget may help
  kInvalidStart,
  kInvalidGoal,
  kInvalidWorld,
  kInvalidOptions,  // a budget or weight that is negative, not a number, or out of range
  kTrackingFailed,  // phase 1 found a path, phase 2 could not make it executable
};
const char* ToString(PlanStatus status);  // "success", "no_path_exists", ...
// CLI exit code convention: 0 success, 1 no plan (no path, time limit), 2 bad input.
int ExitCode(PlanStatus status);

struct PlanQuery {
  // Standing start: feet midpoint (x, y) on the support there, heading yaw (rad).
  double x = 0.0, y = 0.0, yaw = 0.0;
  // Optional: the start's soles themselves (left, right; x, y and yaw of each sole site, z is the
  // support's), for a stance that is not the squared one x, y, yaw describe. A replan from where
  // a walk stopped needs it: the robot stands staggered there, and the squared stance about its
  // feet midpoint put both planned soles 0.10-0.14 m from the measured ones, beyond what the
  // walking controller re-anchors. x, y, yaw stay the stance's midpoint and heading (messages).
  std::optional<std::array<FootPose, 2>> start_soles;
  // Goal: a goal site of the world (e.g. "goal_top") or, if goal_name is empty, a position.
  std::string goal_name;
  Eigen::Vector3d goal_position = Eigen::Vector3d::Zero();
};

// kLow: phase 1 only (the adaptively-dimensional path); kFull: phase 1, then tracking (phase 2)
// into a path whose every segment is executable.
enum class PlanPhase { kLow, kFull };
const char* ToString(PlanPhase phase);  // "low", "full"

struct PlannerOptions {
  PlanPhase phase = PlanPhase::kLow;
  TrackingOptions tracking;  // phase 2 (needs the robot model)
  double w1 = 5.0;
  double w2 = 10.0;
  double time_limit = 80.0;                 // s, wall clock of the search
  std::optional<std::int64_t> max_expansions;  // deterministic budget (tests)
  const std::atomic<bool>* stop_flag = nullptr;
  double goal_radius = 0.3;
  MultiRepGraphOptions graph;
  // The plan/track iteration (kFull): at most this many phase-1 searches; each tracking failure
  // adds a region round the failed segment's waypoints, this much wider than they spread.
  int max_iterations = 4;
  double hd_region_margin = 0.3;  // m
  // s, each phase-1 search after the first at most (and within what time_limit leaves). Where no
  // way round a region exists, phase 1 searches until its budget ends: facility goal_top, whose
  // dismount does not track, used all 80 s (the heuristics do not know the regions); the
  // bar-gap world's way round took 3 s (265k expansions, 0.1 s through the gap).
  double replan_time_limit = 10.0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kInvalidWorld;
  std::string message;
  HybridPath path;
  double cost = 0.0;                // s, sum of edge costs
  std::vector<std::string> modes;   // representations in path order, repeats merged
  std::int64_t expansions = 0;
  std::array<std::int64_t, 3> expansions_per_representation{};  // biped, crawl, ladder
  std::vector<std::int64_t> expansions_per_queue;               // anchor, then `queue_names`
  std::vector<std::string> queue_names;
  std::int64_t generated = 0;
  double planning_time = 0.0;  // s: graph + search (+ heuristic grids when built by this call)
  double heuristic_time = 0.0;  // s spent computing goal grids in this call (0 when cached)
  // CPU time of the calling thread over the same span: what one core spends, whatever the
  // machine's load (wall time on a shared machine includes waiting for a core).
  double cpu_time = 0.0;
  double suboptimality_bound = 0.0;
  // Phase 2, when asked for (PlanPhase::kFull): its outcome; `path` is then the tracked path.
  std::optional<TrackingResult> tracking;
  // The plan/track iteration: phase-1 searches run and the regions they planned round (with the
  // tracking failure that made each). planning_time, cpu_time and tracking->time sum them all.
  int iterations = 1;
  std::vector<HdRegion> hd_regions;
  bool ok() const { return status == PlanStatus::kSuccess; }
};

class AdaptivePlanner {
 public:
  // `robot` (optional) measures the crawl and stance geometry by FK; without it the defaults of
  // RobotGeometry (the robot spec) are used. The world must outlive the planner.
  AdaptivePlanner(const WorldModel& world, const RobotModel* robot, CostModel costs = {});

  PlanResult Plan(const PlanQuery& query, const PlannerOptions& options = {}) const;

  // The goal's shared heuristic grids (computed on first use; thread-safe), with the ladders
  // `regions` close priced as closed (LadderBars).
  std::shared_ptr<const GoalHeuristicGrids> GoalGrids(
      const GoalRegion& goal, double* seconds = nullptr,
      const std::vector<HdRegion>& regions = {}) const;

  const Terrain& terrain() const { return terrain_; }
  const RobotGeometry& geometry() const { return geometry_; }
  const CostModel& costs() const { return costs_; }

 private:
  // One phase-1 search (round options.graph.hd_regions), then tracking when asked for.
  PlanResult PlanOnce(const PlanQuery& query, const PlannerOptions& options) const;
  // Phase 2 on a phase-1 result: replaces its path by the tracked one, or fails it.
  void Track(const TrackingOptions& options, PlanResult* result) const;

  const WorldModel& world_;
  const RobotModel* robot_;
  Terrain terrain_;
  RobotGeometry geometry_;
  CostModel costs_;
  std::shared_ptr<const LayeredGrid> grid_;
  mutable std::mutex mutex_;
  mutable std::map<std::pair<std::array<double, 4>, LadderBars>,
                   std::shared_ptr<const GoalHeuristicGrids>>
      goal_grids_;
};

// One-shot convenience: builds an AdaptivePlanner and plans one query.
PlanResult Plan(const WorldModel& world, const RobotModel* robot, const PlanQuery& query,
                const PlannerOptions& options = {});

}  // namespace hmp::planner
