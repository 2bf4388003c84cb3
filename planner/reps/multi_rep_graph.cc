#include "planner/reps/multi_rep_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hmp::planner {

MultiRepGraph::MultiRepGraph(const Terrain& terrain, const RobotGeometry& geometry,
                             const CostModel& costs, const GoalRegion& goal,
                             const MultiRepGraphOptions& options)
    : terrain_(terrain),
      costs_(costs),
      goal_(goal),
      options_(options),
      biped_(terrain, geometry, costs),
      crawl_(terrain, geometry, costs),
      ladder_(terrain, geometry, costs),
      transitions_(&biped_, &crawl_, &ladder_, costs) {
  entries_.reserve(1 << 16);
  cache_.reserve(1 << 18);
}

StateId MultiRepGraph::AddBiped(const BipedState& s) {
  bool inserted = false;
  const std::size_t index = biped_index_.FindOrInsert(s, &biped_states_, &inserted);
  if (inserted) {
    biped_ids_.push_back(static_cast<StateId>(entries_.size()));
    entries_.push_back({static_cast<std::int8_t>(Representation::kBiped),
                        static_cast<std::int32_t>(index)});
    cache_begin_.push_back(-1);
    cache_count_.push_back(0);
  }
  return biped_ids_[index];
}

StateId MultiRepGraph::AddCrawl(const CrawlState& s) {
  auto [it, inserted] = crawl_ids_.try_emplace(s, static_cast<StateId>(entries_.size()));
  if (inserted) {
    entries_.push_back({static_cast<std::int8_t>(Representation::kCrawl),
                        static_cast<std::int32_t>(crawl_states_.size())});
    crawl_states_.push_back(s);
    cache_begin_.push_back(-1);
    cache_count_.push_back(0);
  }
  return it->second;
}

StateId MultiRepGraph::AddLadder(const LadderState& s) {
  auto [it, inserted] = ladder_ids_.try_emplace(s, static_cast<StateId>(entries_.size()));
  if (inserted) {
    entries_.push_back({static_cast<std::int8_t>(Representation::kLadder),
                        static_cast<std::int32_t>(ladder_states_.size())});
    ladder_states_.push_back(s);
    cache_begin_.push_back(-1);
    cache_count_.push_back(0);
  }
  return it->second;
}

StateId MultiRepGraph::AddStart(double x, double y, double yaw, std::string* why) {
  const double sep = biped_.geometry().foot_separation;
  const Eigen::Vector2d mid(x, y);
  const Eigen::Vector2d left = mid + Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0, 0.5 * sep);
  const Eigen::Vector2d right = mid - Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0, 0.5 * sep);
  return AddStart(FootPose{left.x(), left.y(), 0.0, yaw}, FootPose{right.x(), right.y(), 0.0, yaw},
                  why);
}

StateId MultiRepGraph::AddStart(const FootPose& left, const FootPose& right, std::string* why) {
  const char* reason = nullptr;
  auto s = biped_.MakeState(left, right, Foot::kLeft, /*free_pivot=*/true, &reason);
  if (s && biped_.IsValid(*s, /*allow_crawl_zone=*/true, &reason)) {
    if (!biped_.IsValid(*s)) start_spot_ = s->Reference().head<2>();  // standing in a zone
    return AddBiped(*s);
  }
  if (why != nullptr) *why = reason != nullptr ? reason : "invalid stance";
  return kInvalidStateId;
}

Eigen::Vector3d MultiRepGraph::Reference(StateId id) const {
  switch (RepresentationOf(id)) {
    case Representation::kBiped: return biped(id).Reference();
    case Representation::kCrawl: return crawl_.Reference(crawl(id));
    case Representation::kLadder: return ladder_.Reference(ladder(id));
    default: return Eigen::Vector3d::Zero();
  }
}

bool MultiRepGraph::IsGoal(StateId id) const {
  if (RepresentationOf(id) != Representation::kBiped) return false;
  const BipedState& s = biped(id);
  if (s.special != BipedSpecial::kNone) return false;
  for (int f = 0; f < 2; ++f) {
    if (std::abs(FromCell(s.z[f]) - goal_.position.z()) > goal_.z_tolerance) return false;
  }
  return (s.Reference().head<2>() - goal_.position.head<2>()).norm() <= goal_.radius;
}

bool MultiRepGraph::NearCrawlZone(const Eigen::Vector3d& p) const {
  return terrain_.world().InCrawlZone(p.x(), p.y(), options_.kneel_zone_distance);
}

bool MultiRepGraph::MayKneelAt(const BipedState& s) const {
  const Eigen::Vector3d ref = s.Reference();
  if (NearCrawlZone(ref)) return true;
  if (!terrain_.world().InCrawlZone(ref.x(), ref.y(), options_.blocked_kneel_zone_distance)) {
    return false;
  }
  const double yaw = FromYawBin(s.yaw[kLeft]);
  const Eigen::Vector2d ahead =
      ref.head<2>() + options_.kneel_zone_distance * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  return !transitions_.KneelSweepFree(ahead, yaw, ref.z());
}

void MultiRepGraph::GetSuccessors(StateId id, std::vector<Successor>* successors) {
  if (cache_begin_[id] < 0) {
    const std::size_t begin = cache_.size();
    Generate(id, &cache_);
    cache_begin_[id] = static_cast<std::int32_t>(begin);
    cache_count_[id] = static_cast<std::int32_t>(cache_.size() - begin);
  }
  const Successor* first = cache_.data() + cache_begin_[id];
  successors->insert(successors->end(), first, first + cache_count_[id]);
}

void MultiRepGraph::Generate(StateId id, std::vector<Successor>* out) {
  const std::size_t begin = out->size();  // `out` holds other states' successors before that
  // Copies: adding states may reallocate the state vectors.
  switch (RepresentationOf(id)) {
    case Representation::kBiped: BipedSuccessors(BipedState(biped(id)), out); break;
    case Representation::kCrawl: CrawlSuccessors(CrawlState(crawl(id)), out); break;
    case Representation::kLadder: LadderSuccessors(LadderState(ladder(id)), out); break;
    default: break;
  }
  if (options_.hd_regions.empty()) return;
  const Eigen::Vector3d from = Reference(id);
  out->erase(std::remove_if(out->begin() + static_cast<std::ptrdiff_t>(begin), out->end(),
                            [&](const Successor& s) {
                              const auto kind = static_cast<ActionKind>(s.action_id);
                              for (const HdRegion& r : options_.hd_regions) {
                                if (r.Covers(from, kind)) return true;
                              }
                              return false;
                            }),
             out->end());
}

void MultiRepGraph::BipedSuccessors(const BipedState& s, std::vector<Successor>* out) {
  double cost = 0.0;
  ActionKind kind;
  auto add = [out](StateId to, double c, ActionKind k) {
    out->push_back({to, c, static_cast<int>(k)});
  };
  if (s.special == BipedSpecial::kSquared) {
    if (auto c = transitions_.Kneel(s, &cost)) add(AddCrawl(*c), cost, ActionKind::kKneel);
    return;
  }
  if (s.special == BipedSpecial::kLadderStance) {
    const LadderState l = transitions_.Mount(s.ladder, s.Reference(), &cost);
    if (ladder_.IsValid(l)) add(AddLadder(l), cost, ActionKind::kMount);
    return;
  }
  // Footsteps. The pivot foot stayed on the last step, so it moves now (either, when free).
  const int movers[2] = {s.pivot, 1 - s.pivot};
  const int num_movers = s.free_pivot ? 2 : 1;
  // The paper's primitives, then, on level ground beside a solid or bar (the walking body's next
  // weight shift, grown by short_step_reach, meets one), the short back and side steps that stay
  // level.
  const auto& primitives = BipedRepresentation::Primitives();
  const int paper = BipedRepresentation::kNumPaperPrimitives;
  const bool short_steps = options_.short_step_reach >= 0.0 && biped_.LevelOffStairs(s) &&
                           biped_.NearSolid(s, options_.short_step_reach);
  const int num_primitives = short_steps ? static_cast<int>(primitives.size()) : paper;
  for (int m = 0; m < num_movers; ++m) {
    for (int i = 0; i < num_primitives; ++i) {
      if (auto n = biped_.Apply(s, movers[m], primitives[i], &kind, &cost)) {
        if (i >= paper && kind == ActionKind::kBipedStairStep) continue;
        add(AddBiped(*n), cost, kind);
      }
    }
  }
  if (start_spot_) StartSpotTurns(s, out);
  // Down to crawling near crawl-only zones (or when standing in one, e.g. the start).
  if (s.z[0] == s.z[1] && MayKneelAt(s)) {
    if (biped_.IsSquared(s)) {
      BipedState squared = s;
      squared.special = BipedSpecial::kSquared;
      squared.free_pivot = false;
      // Already squared: the special state is the same stance; reaching it costs nothing real,
      // but edges must cost > 0, so it costs one control tick.
      add(AddBiped(squared), 1e-3, ActionKind::kSquareUp);
    } else {
      // The foot that just moved stays; the other comes beside it.
      const int stay = 1 - s.pivot;
      if (auto n = biped_.SquaredNextTo(s, stay, &cost)) add(AddBiped(*n), cost, ActionKind::kSquareUp);
    }
  }
  for (int l = 0; l < static_cast<int>(ladder_.ladders().size()); ++l) {
    if (auto n = transitions_.LadderStance(s, l, &cost)) {
      add(AddBiped(*n), cost, ActionKind::kLadderStance);
    }
  }
}

void MultiRepGraph::StartSpotTurns(const BipedState& s, std::vector<Successor>* out) {
  // The feet midpoint stays this close to the start's: the standing body then sweeps no more
  // than the footprint it already has there, grown by the walking margin (RobotGeometry).
  constexpr double kSpotRadius = 0.1;
  constexpr int kTurnBins = 3;  // 15 degrees per step, the paper's turning step
  if (s.special != BipedSpecial::kNone || s.z[0] != s.z[1]) return;
  auto on_spot = [this](const BipedState& n) {
    return (n.Reference().head<2>() - *start_spot_).norm() <= kSpotRadius;
  };
  if (!on_spot(s)) return;
  // Only until it can kneel: a stance that kneels turns no further (without this the spot's
  // stances multiplied the states of starts that kneel where they stand, up to 100 times).
  if (biped_.IsSquared(s)) {
    BipedState squared = s;
    squared.special = BipedSpecial::kSquared;
    double unused = 0.0;
    if (transitions_.Kneel(squared, &unused)) return;
  }
  auto add = [&](const std::optional<BipedState>& n, ActionKind kind, double cost) {
    if (n && on_spot(*n)) out->push_back({AddBiped(*n), cost, static_cast<int>(kind)});
  };
  ActionKind kind;
  double cost = 0.0;
  // The biped's own steps (a step in from a wall before the weight goes onto that sole, ...).
  const int movers[2] = {s.pivot, 1 - s.pivot};
  for (int m = 0; m < (s.free_pivot ? 2 : 1); ++m) {
    for (const BipedPrimitive& p : BipedRepresentation::Primitives()) {
      auto n = biped_.Apply(s, movers[m], p, &kind, &cost, /*allow_crawl_zone=*/true);
      if (n && kind != ActionKind::kBipedStairStep) add(n, kind, cost);
    }
  }
  // And a turn about the feet midpoint: a foot level with the other, or one turning step ahead
  // of it either way (the paper's turning step moves the midpoint 2 cm ahead each time).
  const Eigen::Vector2d mid = s.Reference().head<2>();
  const double half_separation = 0.5 * biped_.geometry().foot_separation;
  for (int moving = 0; moving < 2; ++moving) {
    const double side = moving == kLeft ? 1.0 : -1.0;
    for (int k = -1; k <= 1; ++k) {
      const double yaw = FromYawBin(WrapYawBin(s.yaw[1 - moving] + k * kTurnBins));
      const Eigen::Vector2d at =
          mid + Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0.0, side * half_separation);
      auto n = biped_.StepOnSpot(s, moving, FootPose{at.x(), at.y(), 0.0, yaw}, &kind, &cost);
      add(n, kind, cost);
    }
  }
}

void MultiRepGraph::CrawlSuccessors(const CrawlState& s, std::vector<Successor>* out) {
  double cost = 0.0;
  ActionKind kind;
  auto add = [out](StateId to, double c, ActionKind k) {
    out->push_back({to, c, static_cast<int>(k)});
  };
  if (s.special == CrawlSpecial::kLadderStance) {
    const LadderState l = transitions_.Mount(s.ladder, crawl_.Reference(s), &cost);
    if (ladder_.IsValid(l)) add(AddLadder(l), cost, ActionKind::kMount);
    return;
  }
  for (const CrawlPrimitive& p : CrawlRepresentation::Primitives()) {
    if (auto n = crawl_.Apply(s, p, &kind, &cost)) add(AddCrawl(*n), cost, kind);
  }
  if (auto b = transitions_.StandUp(s, &cost)) add(AddBiped(*b), cost, ActionKind::kStandUp);
  for (int l = 0; l < static_cast<int>(ladder_.ladders().size()); ++l) {
    if (auto n = transitions_.CrawlLadderStance(s, l, &cost)) {
      add(AddCrawl(*n), cost, ActionKind::kCrawlLadderStance);
    }
  }
}

void MultiRepGraph::LadderSuccessors(const LadderState& s, std::vector<Successor>* out) {
  double cost = 0.0;
  ActionKind kind;
  for (int direction : {1, -1}) {
    if (auto n = ladder_.Apply(s, direction, &kind, &cost)) {
      out->push_back({AddLadder(*n), cost, static_cast<int>(kind)});
    }
  }
  if (auto b = transitions_.DismountTop(s, &cost)) {
    out->push_back({AddBiped(*b), cost, static_cast<int>(ActionKind::kDismountTop)});
  }
  if (auto b = transitions_.DismountBottom(s, &cost)) {
    out->push_back({AddBiped(*b), cost, static_cast<int>(ActionKind::kDismountBottom)});
  }
}

HybridPath MultiRepGraph::ToHybridPath(const std::vector<StateId>& path,
                                       const std::vector<int>& actions) const {
  HybridPath out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const StateId id = path[i];
    bool executable = true;
    if (i > 0) {
      executable = IsExecutable(static_cast<ActionKind>(actions[i - 1]));
    } else if (path.size() > 1 && RepresentationOf(path[1]) == RepresentationOf(id)) {
      executable = IsExecutable(static_cast<ActionKind>(actions[0]));
    }
    switch (RepresentationOf(id)) {
      case Representation::kBiped: {
        FootstepWaypoint w = biped_.Waypoint(biped(id));
        // A free-pivot stance (the start, after standing up or dismounting) names as its pivot the
        // foot that stays in the step that follows: the walking controller executes waypoint 0
        // as a step too (the weight over its pivot sole, the other foot set down where it is), and
        // that step's sweep (COM from the midpoint to the staying sole) is what the planner
        // checked; over the other sole the body may meet a wall the first step steps away from.
        if (biped(id).free_pivot && i + 1 < path.size() &&
            RepresentationOf(path[i + 1]) == Representation::kBiped &&
            biped(path[i + 1]).special == BipedSpecial::kNone) {
          w.pivot = biped_.Waypoint(biped(path[i + 1])).pivot;
        }
        out.AppendWaypoints(std::vector<FootstepWaypoint>{w}, executable);
        break;
      }
      case Representation::kCrawl:
        out.AppendWaypoints(std::vector<CrawlPose>{crawl_.Waypoint(crawl(id))}, executable);
        break;
      case Representation::kLadder:
        out.AppendWaypoints(std::vector<LadderGrasp>{ladder_.Waypoint(ladder(id))}, executable);
        break;
      default: break;
    }
  }
  return out;
}

}  // namespace hmp::planner
