#pragma once
// `hmp run`: plan, track and execute in one process (issue 10, items 2 and 3).
//
// Sequential: the whole query is planned and tracked (what `hmp plan` does), then executed (what
// `hmp execute` does). Interleaved: the planner runs in its own thread (planner/interleave) and
// the physics starts with the first tracked prefix; later pieces are appended to the running
// meta-controller as they come. The physics runs in the calling thread; it alone touches MuJoCo.
//
// Replanning (`replan` > 0): when a walking segment fails in physics and the robot still stands
// (the fall check runs on every tick: a fallen robot is a failure, never replanned), the planner
// plans again from the measured stance (feet midpoint and heading) to the same goal, in a thread,
// while the robot stands; the new path replaces what was left. Every replan, and every failure
// that could not be replanned, is reported with its reason. Replans from other modes (crawl,
// ladder, full-body) are refused: the planner's start is a standing start.
//
// Timing (all wall clock, from the call): planner_time (phase 1 + tracking, summed over the
// plan and its replans), time_to_first_motion (to the first control tick), robot_idle_time (the
// robot had no path: waiting for interleaved pieces or a replan, after its first motion),
// total_time. Paced runs (`pace` > 0) step the physics `pace` times as fast as the wall clock,
// the planner at its own speed; unpaced runs (pace 0, for tests) let the physics wait for the
// planner instead, so their trajectory does not depend on the planner's speed.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/adaptive/adaptive_planner.h"
#include "sim/execute_run.h"

namespace hmp::sim {

struct RunOptions {
  std::string world;  // MJCF world
  std::string source_dir = ".";
  planner::PlanQuery query;
  planner::PlannerOptions planner;  // budgets and weights; phase 2 always runs
  bool interleave = false;
  double lookahead = 0.0;  // s of tracking per handover (planner/interleave/interleave.h)
  double pace = 1.0;       // physics this many times faster than the wall clock; 0: unpaced
  int replan = 0;          // at most this many replans after failures
  // seed, pushes, recording, perturbation, budgets; its path, feed, pace and clock are set here.
  ExecuteOptions execute;
};

// One replan, or one failure that was not replanned (started = false, `refused` says why).
struct ReplanRecord {
  double time = 0.0;                   // s of simulated time of the failure
  std::string representation;          // of the failed segment
  std::string reason, message;         // the failure
  double x = 0.0, y = 0.0, yaw = 0.0;  // measured start of the new plan
  bool started = false;
  std::string refused;      // why no replan was started
  std::string plan_status;  // the replan's outcome, once known
  std::string plan_message;
  double planner_time = 0.0;  // s
  nlohmann::json ToJson() const;
};

struct RunResult {
  bool success = false;
  int exit_code = 1;  // 0 success, 1 no plan or execution failed, 2 bad input
  std::string reason, message;
  std::string mode = "sequential";  // or "interleaved"
  planner::PlanStatus plan_status = planner::PlanStatus::kSuccess;
  std::string plan_message;
  double planner_time = 0.0;           // s
  double phase1_time = 0.0;            // s, of the first plan
  double tracking_time = 0.0;          // s, of the first plan
  std::vector<double> handover_times;  // s from the call, first plan (interleaved)
  double time_to_first_motion = -1.0;  // s; -1: the robot never moved
  double robot_idle_time = 0.0;        // s
  double total_time = 0.0;             // s
  double pace = 1.0;
  std::vector<ReplanRecord> replans;
  std::optional<ExecuteResult> execution;
  nlohmann::json ToJson() const;
};

// Throws InputError for files that cannot be loaded (as `hmp plan` and `hmp execute` do); a query
// the planner refuses is a result with exit_code 2.
RunResult RunPlanAndExecute(const RunOptions& options);

}  // namespace hmp::sim
