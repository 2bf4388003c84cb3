#include "sim/execution_judge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "controllers/segment_controller.h"

namespace hmp::sim {
namespace {

using planner::Representation;
namespace reason = controllers::reason;

Eigen::Vector3d SitePosition(const mjData* d, int site) {
  return {d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]};
}

std::string Metres(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f m", value);
  return text;
}

}  // namespace

nlohmann::json Verdict::ToJson() const {
  nlohmann::json j = {{"success", success},
                      {"reason", reason},
                      {"message", message},
                      {"error_to_last_waypoint", error_to_last_waypoint},
                      {"error_measure", error_measure},
                      {"hold_duration", hold_duration}};
  j["goal_distance"] = goal_distance ? nlohmann::json(*goal_distance) : nlohmann::json(nullptr);
  return j;
}

std::optional<PathGoal> GoalOfPath(const planner::HybridPath& path,
                                   const planner::WorldModel& world, std::string* unknown) {
  PathGoal goal;
  goal.name = path.metadata.goal_name;
  const nlohmann::json& info = path.metadata.planner_info;
  const bool recorded = info.is_object() && info.contains("goal") && info["goal"].is_object() &&
                        info["goal"].contains("position");
  if (!goal.name.empty()) {
    const auto it = world.goals.find(goal.name);
    if (it == world.goals.end()) {
      *unknown = goal.name;
      return std::nullopt;
    }
    goal.position = it->second;
  } else if (!recorded) {
    return std::nullopt;
  }
  if (recorded) {
    const nlohmann::json& g = info["goal"];
    const auto& p = g["position"];
    if (goal.name.empty() && p.is_array() && p.size() == 3) {
      goal.position = {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    }
    if (g.contains("radius") && g["radius"].is_number()) goal.radius = g["radius"].get<double>();
  }
  return goal;
}

ExecutionJudge::ExecutionJudge(const Simulation& sim, const planner::WorldModel& world,
                               const planner::HybridPath& path, JudgeOptions options)
    : sim_(sim), world_(world), path_(path), options_(options) {}

HoldState ExecutionJudge::UpdateHold() {
  const double now = sim_.time();
  const Eigen::Vector3d position = sim_.TorsoPosition();
  const Eigen::Quaterniond orientation = sim_.TorsoOrientation();
  if (finished_time_ < 0) finished_time_ = now;
  const bool moved = window_start_ < 0 ||
                     (position - window_position_).norm() > options_.hold_drift ||
                     orientation.angularDistance(window_orientation_) > options_.hold_turn;
  if (moved) {  // (re)start the still window here
    window_start_ = now;
    window_position_ = position;
    window_orientation_ = orientation;
  }
  hold_duration_ = now - finished_time_;
  if (now - window_start_ >= options_.hold_time) return HoldState::kHeld;
  if (hold_duration_ >= options_.hold_time + options_.settle_time) return HoldState::kNotSettled;
  return HoldState::kHolding;
}

Eigen::Vector2d ExecutionJudge::ComXy() const {
  const int root = sim_.robot().root_body;
  return {sim_.data()->subtree_com[3 * root], sim_.data()->subtree_com[3 * root + 1]};
}

double ExecutionJudge::ErrorToLastWaypoint(std::string* measure) const {
  const planner::Segment& last = path_.segments.back();
  const mjData* d = sim_.data();
  switch (last.representation()) {
    case Representation::kBiped: {
      const auto& w = last.As<planner::FootstepWaypoint>().back();
      *measure = "com_xy_to_feet_midpoint";
      return (ComXy() - 0.5 * Eigen::Vector2d(w.left.x + w.right.x, w.left.y + w.right.y)).norm();
    }
    case Representation::kCrawl: {
      const auto& w = last.As<planner::CrawlPose>().back();
      *measure = "com_xy";
      return (ComXy() - Eigen::Vector2d(w.x, w.y)).norm();
    }
    case Representation::kLadder: {
      const auto& w = last.As<planner::LadderGrasp>().back();
      *measure = "max_hook_site_error";
      double e = 0.0;
      for (int l = 0; l < kNumLimbs; ++l) {
        e = std::max(e,
                     (SitePosition(d, sim_.robot().hook_site[l]) - w.targets[l].position).norm());
      }
      return e;
    }
    case Representation::kFullBody: {
      const auto& w = last.As<planner::FullBodyWaypoint>().back();
      *measure = "torso_position";
      return (sim_.TorsoPosition() - w.root.Position()).norm();
    }
  }
  return -1.0;
}

double ExecutionJudge::ToleranceOfLastWaypoint() const {
  switch (path_.segments.back().representation()) {
    case Representation::kBiped:
    case Representation::kCrawl:
      return options_.goal_tolerance;
    case Representation::kLadder:
      return options_.ladder_goal_tolerance;
    case Representation::kFullBody:
      return options_.fullbody_goal_tolerance;
  }
  return options_.goal_tolerance;
}

bool ExecutionJudge::LatchesAsAsked(const HookLatch* latch, std::string* why) const {
  const planner::Segment& last = path_.segments.back();
  if (last.representation() != Representation::kLadder) return true;
  const planner::LadderGrasp& grasp = last.As<planner::LadderGrasp>().back();
  for (int l = 0; l < kNumLimbs; ++l) {
    const Limb limb = static_cast<Limb>(l);
    const bool latched = latch != nullptr && latch->latched(limb);
    if (latched != grasp.hooked[l]) {
      *why = std::string(kLimbNames[l]) + " hook is " + (latched ? "latched" : "not latched") +
             " but the last grasp asks for it " + (grasp.hooked[l] ? "to hold" : "to be free");
      return false;
    }
  }
  return true;
}

bool ExecutionJudge::SolesOnGoalSupport(const PathGoal& goal, std::string* why) const {
  for (Limb leg : {Limb::kLeftLeg, Limb::kRightLeg}) {
    const Eigen::Vector3d p = SitePosition(sim_.data(), sim_.robot().sole_site[LimbIndex(leg)]);
    const auto support = world_.SupportHeightAt(p.x(), p.y(), 0.0, p.z() + 0.1);
    const double tol = options_.goal_support_tolerance;
    if (!support || std::abs(*support - goal.position.z()) > tol || p.z() - *support > tol) {
      *why = std::string(kLimbNames[LimbIndex(leg)]) + " sole at z=" + Metres(p.z()) +
             " is not on the goal's support (goal z=" + Metres(goal.position.z()) + ")";
      return false;
    }
  }
  return true;
}

Verdict ExecutionJudge::Judge(const HookLatch* latch) const {
  Verdict v;
  v.hold_duration = hold_duration_;
  v.error_to_last_waypoint = ErrorToLastWaypoint(&v.error_measure);
  const double tolerance = ToleranceOfLastWaypoint();
  std::string unknown;
  const std::optional<PathGoal> goal = GoalOfPath(path_, world_, &unknown);
  if (goal) v.goal_distance = (ComXy() - goal->position.head<2>()).norm();
  std::string why;
  if (!unknown.empty()) {
    v.reason = "unknown_goal";
    v.message = "the path's goal '" + unknown + "' is not a goal of this world";
  } else if (v.error_to_last_waypoint > tolerance) {
    v.reason = reason::kTrackingError;
    v.message =
        v.error_measure + " error " + Metres(v.error_to_last_waypoint) + " > " + Metres(tolerance);
  } else if (!LatchesAsAsked(latch, &why)) {
    v.reason = reason::kLatchFailed;
    v.message = why;
  } else if (goal && *v.goal_distance > goal->radius + options_.goal_tolerance) {
    v.reason = "goal_missed";
    v.message = "COM " + Metres(*v.goal_distance) + " from goal " +
                (goal->name.empty() ? std::string("position") : goal->name) + " (radius " +
                Metres(goal->radius) + " + " + Metres(options_.goal_tolerance) + ")";
  } else if (goal && !SolesOnGoalSupport(*goal, &why)) {
    v.reason = "goal_missed";
    v.message = why;
  } else {
    v.success = true;
  }
  return v;
}

}  // namespace hmp::sim
