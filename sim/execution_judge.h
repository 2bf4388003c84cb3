#pragma once
// The one judge of an execution's outcome, read from the physics state (DESIGN.md, "Honest
// physics"). `hmp execute` and `hmp bench-controllers` use it; falls are judged on every tick by
// sim/fall_detector, success once the meta-controller has finished the path:
//   1. the robot holds still: the torso moves less than `hold_drift` and turns less than
//      `hold_turn` over `hold_time`; a robot still settling gets `settle_time` more, then the run
//      fails as not settled;
//   2. it ends at the path's last waypoint: COM xy against the feet midpoint (walking) or the
//      crawl pose (crawling), torso position (full body), every hook site (ladder), each within
//      its tolerance;
//   3. a ladder path ends with exactly the latches its last grasp asks for;
//   4. when the path has a goal, the goal is known (named in the world, or a position the planner
//      recorded) and the robot reached it: COM xy within the goal radius plus `goal_tolerance`,
//      both leg soles on the goal's support. A path that names a goal the world does not have
//      never succeeds. A path with no goal at all (a controller fixture) is judged by 1-3.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "planner/path/hybrid_path.h"
#include "planner/world/world_model.h"
#include "sim/hook_latch.h"
#include "sim/simulation.h"

namespace hmp::sim {

struct JudgeOptions {
  double hold_time = 1.0;                 // s the final state is held before judging
  double hold_drift = 0.01;               // m, torso motion allowed over the hold
  double hold_turn = 0.035;               // rad (2 degrees), torso rotation allowed over the hold
  double settle_time = 4.0;               // s more for a robot still coming to rest
  double goal_tolerance = 0.05;           // m, walking and crawling waypoints, and goals
  double fullbody_goal_tolerance = 0.10;  // m, torso vs the last full-body root
  double ladder_goal_tolerance = 0.05;    // m, hook sites vs the last grasp's targets
  double goal_support_tolerance = 0.05;   // m, leg sole height above the goal's support
};

// Where a path wants to end: the planner records its goal region in the path's metadata
// (planner_info.goal: position, radius, z_tolerance); a path that only names a goal site uses
// the world's site and the planner's default radius (0.3 m).
struct PathGoal {
  std::string name;  // empty for a position goal
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.3;  // m, in xy
};

// The goal of a path in a world: nullopt when the path states none. Sets *unknown (and returns
// nullopt) when the path names a goal that the world does not have.
std::optional<PathGoal> GoalOfPath(const planner::HybridPath& path,
                                   const planner::WorldModel& world, std::string* unknown);

enum class HoldState { kHolding, kHeld, kNotSettled };

struct Verdict {
  bool success = false;
  std::string reason;   // controllers::reason::k* or "not_settled", "unknown_goal", "goal_missed"
  std::string message;  // names the measure, the value and the bound
  double error_to_last_waypoint = -1.0;  // m
  std::string error_measure;             // what was compared, e.g. "com_xy_to_feet_midpoint"
  std::optional<double> goal_distance;   // m, COM xy to the goal
  double hold_duration = 0.0;            // s from the end of the path to the verdict
  nlohmann::json ToJson() const;
};

class ExecutionJudge {
 public:
  // Keeps references: sim, world and path outlive the judge.
  ExecutionJudge(const Simulation& sim, const planner::WorldModel& world,
                 const planner::HybridPath& path, JudgeOptions options = {});

  // Call every control tick once the meta-controller finished the path.
  HoldState UpdateHold();
  // The verdict after the hold: criteria 2-4 above (a run that never finished, fell or timed out
  // is judged by its reason alone). `latch` may be null in a world without hooks.
  Verdict Judge(const HookLatch* latch) const;

 private:
  double ErrorToLastWaypoint(std::string* measure) const;
  double ToleranceOfLastWaypoint() const;
  bool LatchesAsAsked(const HookLatch* latch, std::string* why) const;
  bool SolesOnGoalSupport(const PathGoal& goal, std::string* why) const;
  Eigen::Vector2d ComXy() const;

  const Simulation& sim_;
  const planner::WorldModel& world_;
  const planner::HybridPath& path_;
  JudgeOptions options_;
  double finished_time_ = -1.0;  // s, first UpdateHold
  double window_start_ = -1.0;   // s, start of the current still window
  Eigen::Vector3d window_position_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond window_orientation_ = Eigen::Quaterniond::Identity();
  double hold_duration_ = 0.0;
};

}  // namespace hmp::sim
