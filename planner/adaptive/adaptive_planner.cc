#include "planner/adaptive/adaptive_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <initializer_list>
#include <sstream>
#include <type_traits>
#include <variant>

#include "planner/kinematics/robot_model.h"
#include "planner/search/mr_mha_star.h"

namespace hmp::planner {
namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess:
      return "success";
    case PlanStatus::kNoPathExists:
      return "no_path_exists";
    case PlanStatus::kTimeLimit:
      return "time_limit";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidGoal:
      return "invalid_goal";
    case PlanStatus::kInvalidWorld:
      return "invalid_world";
    case PlanStatus::kInvalidOptions:
      return "invalid_options";
    case PlanStatus::kTrackingFailed:
      return "tracking_failed";
  }
  return "unknown";
}

const char* ToString(PlanPhase phase) { return phase == PlanPhase::kLow ? "low" : "full"; }

int ExitCode(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess:
      return 0;
    case PlanStatus::kNoPathExists:
    case PlanStatus::kTimeLimit:
    case PlanStatus::kTrackingFailed:
      return 1;
    default:
      return 2;
  }
}

namespace {

// Checks what enters the planner before anything is discretised: converting a NaN or a huge
// number to a lattice cell is undefined behaviour. Positions must lie in the world's bounds
// (grown by 1 m); a start or goal outside them cannot be on a support anyway.
bool CheckQuery(const WorldModel& world, const PlanQuery& q, const PlannerOptions& o,
                PlanResult* result) {
  auto refuse = [result](PlanStatus status, const std::string& message) {
    result->status = status;
    result->message = message;
    return false;
  };
  if (!std::isfinite(o.time_limit) || o.time_limit < 0.0) {
    return refuse(PlanStatus::kInvalidOptions,
                  "time limit " + std::to_string(o.time_limit) + " s: must be a number >= 0");
  }
  if (o.max_expansions && *o.max_expansions < 0) {
    return refuse(PlanStatus::kInvalidOptions, "expansion budget must be >= 0");
  }
  if (o.max_iterations < 1 || !std::isfinite(o.hd_region_margin) || o.hd_region_margin < 0.0 ||
      !(o.replan_time_limit >= 0.0)) {
    return refuse(PlanStatus::kInvalidOptions,
                  "plan/track iterations must be >= 1, the region margin and the replan time "
                  "limit numbers >= 0");
  }
  if (!(o.w1 >= 1.0 && o.w2 >= 1.0 && std::isfinite(o.w1) && std::isfinite(o.w2))) {
    return refuse(PlanStatus::kInvalidOptions, "heuristic weights w1, w2 must be finite and >= 1");
  }
  Eigen::AlignedBox3d bounds = world.Bounds();
  bounds.extend(bounds.min() - Eigen::Vector3d::Ones())
      .extend(bounds.max() + Eigen::Vector3d::Ones());
  std::ostringstream where;
  where << "the world's bounds grown by 1 m, x in [" << bounds.min().x() << ", " << bounds.max().x()
        << "], y in [" << bounds.min().y() << ", " << bounds.max().y() << "]";
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.yaw) ||
      std::abs(q.yaw) > 1e3 || !bounds.contains(Eigen::Vector3d(q.x, q.y, bounds.center().z()))) {
    std::ostringstream m;
    m << "start (" << q.x << ", " << q.y << ", yaw " << q.yaw
      << "): must be finite, yaw within +-1000 rad, and inside " << where.str();
    return refuse(PlanStatus::kInvalidStart, m.str());
  }
  if (q.start_soles) {
    for (const FootPose& f : *q.start_soles) {
      if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.yaw) ||
          std::abs(f.yaw) > 1e3 ||
          !bounds.contains(Eigen::Vector3d(f.x, f.y, bounds.center().z()))) {
        std::ostringstream m;
        m << "start sole (" << f.x << ", " << f.y << ", yaw " << f.yaw
          << "): must be finite, yaw within +-1000 rad, and inside " << where.str();
        return refuse(PlanStatus::kInvalidStart, m.str());
      }
    }
  }
  if (q.goal_name.empty() && (!q.goal_position.allFinite() || !bounds.contains(q.goal_position))) {
    std::ostringstream m;
    m << "goal (" << q.goal_position.transpose() << "): must be finite and inside " << where.str()
      << " (z too)";
    return refuse(PlanStatus::kInvalidGoal, m.str());
  }
  return true;
}

}  // namespace

AdaptivePlanner::AdaptivePlanner(const WorldModel& world, const RobotModel* robot, CostModel costs)
    : world_(world),
      robot_(robot),
      terrain_(world),
      geometry_(robot != nullptr ? RobotGeometry::FromRobot(*robot) : RobotGeometry{}),
      costs_(costs),
      grid_(MakeLayeredGrid(terrain_, geometry_, costs_)) {}

std::shared_ptr<const GoalHeuristicGrids> AdaptivePlanner::GoalGrids(
    const GoalRegion& goal, double* seconds, const std::vector<HdRegion>& regions) const {
  const auto start = std::chrono::steady_clock::now();
  const std::array<double, 4> where = {goal.position.x(), goal.position.y(), goal.position.z(),
                                       goal.radius};
  const LadderBars bars = BarLadders(grid_->ladders(), regions);
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = goal_grids_[{where, bars}];
  if (!slot) slot = MakeGoalHeuristicGrids(grid_, costs_, goal, {}, bars);
  if (seconds != nullptr) *seconds = Seconds(start);
  return slot;
}

namespace {

// Why the anchor is +inf at the start: no way to the goal on the heuristics' grid. Names the
// ladders that lead nowhere there, which a user can fix in the world.
std::string NoWayMessage(const GoalHeuristicGrids& grids) {
  std::ostringstream m;
  m << "no way from the start to the goal on the heuristics' grid (walls, crawl-only zones, "
       "stairs and ladders)";
  const std::vector<Ladder>& ladders = grids.grid->ladders();
  for (std::size_t l = 0; l < ladders.size(); ++l) {
    const Ladder& ladder = ladders[l];
    const Eigen::Vector3d top = ladder.rung_mid.back();
    auto name = [&]() -> std::ostream& {
      return m << "; ladder " << l << " (top rung at " << top.x() << ", " << top.y() << ", "
               << top.z() << ")";
    };
    if (ladder.blocked_top_height) {
      name() << " leads nowhere: no stance fits on its top exit at (" << ladder.top_stance.x()
             << ", " << ladder.top_stance.y() << ", " << *ladder.blocked_top_height << ")";
    }
    if (grids.ladder_bars.Closes(static_cast<int>(l), /*going_up=*/true)) {
      name() << " is closed upwards by the high-dimensional regions";
    }
  }
  return m.str();
}

// The region round phase-1 segment i of `path` (and the stance it starts from) that tracking could
// not make executable, barring the kinds of edge that made it.
HdRegion RegionAround(const HybridPath& path, int i, double margin, const std::string& reason) {
  std::vector<Eigen::Vector3d> points;
  auto add = [&points](const Segment& s, bool last_only) {
    std::visit(
        [&](const auto& list) {
          using W = typename std::decay_t<decltype(list)>::value_type;
          for (std::size_t k = last_only && !list.empty() ? list.size() - 1 : 0; k < list.size();
               ++k) {
            const W& w = list[k];
            if constexpr (std::is_same_v<W, FootstepWaypoint>) {
              points.emplace_back(0.5 * (w.left.x + w.right.x), 0.5 * (w.left.y + w.right.y),
                                  0.5 * (w.left.z + w.right.z));
            } else if constexpr (std::is_same_v<W, CrawlPose>) {
              points.emplace_back(w.x, w.y, w.z);
            } else if constexpr (std::is_same_v<W, LadderGrasp>) {
              points.push_back(0.5 * (w.targets[0].position + w.targets[1].position));
            } else {
              points.push_back(w.root.Position());
            }
          }
        },
        s.waypoints);
  };
  const Segment& s = path.segments[i];
  if (i > 0) add(path.segments[i - 1], /*last_only=*/true);
  add(s, false);
  HdRegion r;
  r.reason = reason;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p / static_cast<double>(points.size());
  r.center = mean.head<2>();
  r.z_lo = r.z_hi = mean.z();
  for (const auto& p : points) {
    r.radius = std::max(r.radius, (p.head<2>() - r.center).norm());
    r.z_lo = std::min(r.z_lo, p.z());
    r.z_hi = std::max(r.z_hi, p.z());
  }
  r.radius += margin;
  r.z_lo -= 2.0 * margin;  // a crawl pose's z is its COM's, the graph's reference its support's
  r.z_hi += 2.0 * margin;
  const Representation previous =
      i > 0 ? path.segments[i - 1].representation() : s.representation();
  using K = ActionKind;
  auto bits = [](std::initializer_list<K> ks) {
    std::uint32_t b = 0;
    for (K k : ks) b |= HdRegion::Bit(k);
    return b;
  };
  switch (s.representation()) {
    case Representation::kBiped:
      r.kinds = previous == Representation::kCrawl    ? bits({K::kStandUp})
                : previous == Representation::kLadder ? bits({K::kDismountTop, K::kDismountBottom})
                : s.executable                        ? bits({K::kBipedStep, K::kBipedTurn})
                               : bits({K::kBipedStairStep, K::kBipedBarStep});
      break;
    case Representation::kCrawl:
      r.kinds = bits({K::kKneel, K::kSquareUp});
      break;
    case Representation::kLadder:  // the mount and the climb are tracked as one motion
      r.kinds =
          bits({K::kMount, K::kLadderStance, K::kCrawlLadderStance, K::kLadderUp, K::kLadderDown});
      break;
    default:
      break;
  }
  return r;
}

}  // namespace

PlanResult AdaptivePlanner::Plan(const PlanQuery& query, const PlannerOptions& options) const {
  {
    PlanResult refused;  // before the budgets below are taken apart
    if (!CheckQuery(world_, query, options, &refused)) return refused;
  }
  PlannerOptions o = options;
  std::vector<HdRegion> regions = options.graph.hd_regions;
  double phase1_time = 0.0, cpu_time = 0.0, tracking_time = 0.0;
  std::optional<PlanResult> failed;  // the last iteration whose tracking failed
  for (int iteration = 1;; ++iteration) {
    o.graph.hd_regions = regions;
    o.time_limit = std::max(0.0, options.time_limit - phase1_time);
    if (iteration > 1) o.time_limit = std::min(o.time_limit, options.replan_time_limit);
    o.tracking.time_limit = std::max(0.0, options.tracking.time_limit - tracking_time);
    PlanResult r = PlanOnce(query, o);
    phase1_time += r.planning_time;
    cpu_time += r.cpu_time;
    if (r.tracking) tracking_time += r.tracking->time;
    const bool stopped = options.stop_flag != nullptr && options.stop_flag->load();
    const bool no_way_round = failed && !stopped && r.status != PlanStatus::kSuccess &&
                              r.status != PlanStatus::kTrackingFailed;
    if (no_way_round) {  // the query fails as tracking did, and says so
      const std::string phase1 = ToString(r.status);
      r = std::move(*failed);
      r.message += "; then phase 1 found no path round the " + std::to_string(regions.size()) +
                   " high-dimensional region(s) (" + phase1 + ")";
    }
    r.iterations = iteration;
    r.hd_regions = regions;
    r.planning_time = phase1_time;
    r.cpu_time = cpu_time;
    if (r.tracking) r.tracking->time = tracking_time;
    // Done unless tracking failed at a segment, for a reason no region has yet been made for.
    if (no_way_round || r.status != PlanStatus::kTrackingFailed || !r.tracking ||
        iteration >= options.max_iterations || r.tracking->failed_segment < 0 ||
        r.tracking->failed_segment >= static_cast<int>(r.path.segments.size()) ||
        (!regions.empty() && regions.back().reason == r.tracking->message)) {
      return r;
    }
    regions.push_back(RegionAround(r.path, r.tracking->failed_segment, options.hd_region_margin,
                                   r.tracking->message));
    failed = r;
  }
}

PlanResult AdaptivePlanner::PlanOnce(const PlanQuery& query, const PlannerOptions& options) const {
  const auto start_time = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();
  PlanResult result;
  if (!CheckQuery(world_, query, options, &result)) return result;
  if (world_.supports.empty() && world_.stair_treads.empty()) {
    result.status = PlanStatus::kInvalidWorld;
    result.message = "the world has no support surface (no geom of class support or stair)";
    return result;
  }
  GoalRegion goal;
  goal.radius = options.goal_radius;
  if (!query.goal_name.empty()) {
    const auto it = world_.goals.find(query.goal_name);
    if (it == world_.goals.end()) {
      std::string known;
      for (const auto& [name, unused] : world_.goals) known += (known.empty() ? "" : ", ") + name;
      result.status = PlanStatus::kInvalidGoal;
      result.message = "unknown goal '" + query.goal_name +
                       "'; the world has: " + (known.empty() ? "(none)" : known);
      return result;
    }
    goal.position = it->second;
  } else {
    goal.position = query.goal_position;
  }
  const auto grids = GoalGrids(goal, &result.heuristic_time, options.graph.hd_regions);
  if (grids->goal_nodes.empty()) {
    std::ostringstream m;
    m << "goal (" << goal.position.transpose() << ") is not on a walkable surface";
    result.status = PlanStatus::kInvalidGoal;
    result.message = m.str();
    return result;
  }

  MultiRepGraph graph(terrain_, geometry_, costs_, goal, options.graph);
  std::string why;
  const StateId start = query.start_soles
                            ? graph.AddStart((*query.start_soles)[0], (*query.start_soles)[1], &why)
                            : graph.AddStart(query.x, query.y, query.yaw, &why);
  if (start == kInvalidStateId) {
    std::ostringstream m;
    m << "start (" << query.x << ", " << query.y << ", yaw " << query.yaw << "): " << why;
    result.status = PlanStatus::kInvalidStart;
    result.message = m.str();
    return result;
  }

  HeuristicSet heuristics = MakePaperHeuristics(&graph, grids.get());
  MrMhaStarConfig config;
  config.w1 = options.w1;
  config.w2 = options.w2;
  MrMhaStar search(&graph, heuristics.anchor.get(), heuristics.inadmissible, config);
  search.Initialize(start);
  SearchBudget budget;
  budget.max_seconds = std::max(0.0, options.time_limit - Seconds(start_time));
  budget.max_expansions = options.max_expansions;
  budget.stop_flag = options.stop_flag;
  const SearchResult found = search.Solve(budget);

  const SearchStats& stats = found.stats;
  result.expansions = stats.expansions;
  for (int r = 0; r < 3 && r < static_cast<int>(stats.expansions_per_representation.size()); ++r) {
    result.expansions_per_representation[r] = stats.expansions_per_representation[r];
  }
  result.expansions_per_queue = stats.expansions_per_queue;
  result.queue_names = {"anchor"};
  for (const auto& n : heuristics.names) result.queue_names.push_back(n);
  result.generated = stats.generated;
  result.message = found.message;
  if (found.status == SearchStatus::kNoPathExists &&
      !std::isfinite(heuristics.anchor->Value(start))) {
    result.message = NoWayMessage(*grids);
  }
  switch (found.status) {
    case SearchStatus::kSuccess:
      result.status = PlanStatus::kSuccess;
      break;
    case SearchStatus::kNoPathExists:
      result.status = PlanStatus::kNoPathExists;
      break;
    default:
      result.status = PlanStatus::kTimeLimit;
      break;
  }
  if (found.ok()) {
    result.cost = found.cost;
    result.suboptimality_bound = stats.suboptimality_bound;
    result.path = graph.ToHybridPath(found.path, found.actions);
    result.path.metadata.goal_name = query.goal_name;
    for (StateId id : found.path) {
      const std::string mode = planner::ToString(graph.RepresentationOf(id));
      if (result.modes.empty() || result.modes.back() != mode) result.modes.push_back(mode);
    }
    result.path.metadata.planner_info = {
        {"planner", "mr_mha_star phase 1"},
        {"w1", options.w1},
        {"w2", options.w2},
        {"cost_s", found.cost},
        {"expansions", stats.expansions},
        {"suboptimality_bound", stats.suboptimality_bound},
        // The goal region the path was planned to, for judging an execution against it.
        {"goal",
         {{"position", {goal.position.x(), goal.position.y(), goal.position.z()}},
          {"radius", goal.radius},
          {"z_tolerance", goal.z_tolerance}}}};
  }
  result.planning_time = Seconds(start_time);
  result.cpu_time = ThreadCpuSeconds() - cpu_start;
  if (result.ok() && options.phase == PlanPhase::kFull) Track(options.tracking, &result);
  return result;
}

void AdaptivePlanner::Track(const TrackingOptions& options, PlanResult* result) const {
  if (robot_ == nullptr) {
    result->status = PlanStatus::kTrackingFailed;
    result->message = "tracking needs the robot model (the planner was built without one)";
    return;
  }
  TrackingResult tracked = TrackPath(result->path, world_, *robot_, options);
  if (tracked.ok()) {
    tracked.path.metadata.planner_info["planner"] = "mr_mha_star phase 1 + tracking";
    nlohmann::json stats = TrackingStatsJson(tracked);
    stats.erase("status");  // success: the path exists
    stats.erase("message");
    tracked.path.metadata.planner_info["tracking"] = stats;
    result->path = tracked.path;
    result->modes = result->path.Modes();
  } else {
    result->status = PlanStatus::kTrackingFailed;
    result->message = std::string("tracking ") + ToString(tracked.status) + ": " + tracked.message;
  }
  tracked.path = {};
  result->tracking = std::move(tracked);
}

PlanResult Plan(const WorldModel& world, const RobotModel* robot, const PlanQuery& query,
                const PlannerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  AdaptivePlanner planner(world, robot);
  PlanResult result = planner.Plan(query, options);
  // The one-shot call also paid for the world's grid.
  result.planning_time = Seconds(start);
  return result;
}

}  // namespace hmp::planner
