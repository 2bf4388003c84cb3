#include "planner/heuristics/heuristic_lists.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

#include "planner/reps/transitions.h"

namespace hmp::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rungs climbed between the foot of a ladder and the first rung it can be left from at the top.
int RungsToTop(const Ladder& ladder) {
  for (int k = 0; k < ladder.num_rungs(); ++k) {
    if (ladder.CanDismountTop(k)) return k;
  }
  return ladder.num_rungs();
}

// Dijkstra from the goal over two copies of the grid: standing (walking) and crawling, joined
// at every node by kneeling / standing up. Walking may not enter crawl-only zones, crawling may
// not take stairs. Returns {standing values, crawling values}. `walk` prices a standing edge.
std::pair<std::vector<float>, std::vector<float>> TwoLayerDijkstra(
    const LayeredGrid& grid, const std::vector<int>& goal_nodes, const CostModel& c,
    const GridEdgeCost& walk) {
  const int n = grid.num_nodes();
  std::vector<double> d(2 * static_cast<std::size_t>(n), kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (int g : goal_nodes) {
    d[g] = 0.0;  // the goal is reached standing
    open.push({0.0, g});
  }
  const double switch_cost = 0.5 * (c.kneel_time + c.stand_time);
  auto relax = [&](int to, double value) {
    if (value < d[to]) {
      d[to] = value;
      open.push({value, to});
    }
  };
  while (!open.empty()) {
    const auto [dist, v] = open.top();
    open.pop();
    if (dist > d[v]) continue;
    const bool crawling = v >= n;
    const int node = crawling ? v - n : v;
    const std::uint8_t f = grid.flags(node);
    if (!(f & LayeredGrid::kStair)) relax(crawling ? node : node + n, dist + switch_cost);
    for (const LayeredGrid::Edge* e = grid.EdgesBegin(node); e != grid.EdgesEnd(node); ++e) {
      const std::uint8_t g = grid.flags(e->to);
      double cost = kInf;
      if (crawling) {
        if (e->ladder < 0 && !((f | g) & (LayeredGrid::kStair | LayeredGrid::kCrawlMarginal)) &&
            std::abs(grid.NodePosition(node).z() - grid.NodePosition(e->to).z()) < 0.01) {
          cost = e->length / c.max_crawl_speed;
        }
      } else if (!((f | g) & LayeredGrid::kNearZone)) {
        cost = walk(grid, node, *e);
      }
      if (std::isfinite(cost)) relax(crawling ? e->to + n : e->to, dist + cost);
    }
  }
  std::pair<std::vector<float>, std::vector<float>> out;
  out.first.resize(n);
  out.second.resize(n);
  for (int i = 0; i < n; ++i) {
    out.first[i] = static_cast<float>(d[i]);
    out.second[i] = static_cast<float>(d[i + n]);
  }
  return out;
}

// Whether the robot may use edge e of `from` the way the goal Dijkstras price it: from e.to to
// `from` (the node nearer the goal).
bool LinkOpen(const LayeredGrid& gr, int from, const LayeredGrid::Edge& e, const LadderBars& bars) {
  if (e.ladder < 0) return true;
  const bool up = gr.NodePosition(from).z() > gr.NodePosition(e.to).z();
  return !bars.Closes(e.ladder, up);
}

}  // namespace

LadderBars BarLadders(const std::vector<Ladder>& ladders, const std::vector<HdRegion>& regions) {
  LadderBars bars;
  bars.up.assign(ladders.size(), false);
  bars.down.assign(ladders.size(), false);
  auto covered = [&regions](const Eigen::Vector3d& p, ActionKind kind) {
    return std::any_of(regions.begin(), regions.end(),
                       [&](const HdRegion& r) { return r.Covers(p, kind); });
  };
  for (std::size_t l = 0; l < ladders.size(); ++l) {
    const Ladder& ladder = ladders[l];
    bool any_top = false, all_top = true;
    for (int k = 0; k < ladder.num_rungs(); ++k) {
      if (!ladder.CanDismountTop(k)) continue;
      any_top = true;
      all_top = all_top && covered(ladder.rung_mid[k], ActionKind::kDismountTop);
    }
    bars.up[l] = any_top && all_top;
    bars.down[l] =
        ladder.num_rungs() > 0 && covered(ladder.rung_mid[0], ActionKind::kDismountBottom);
  }
  return bars;
}

std::shared_ptr<const LayeredGrid> MakeLayeredGrid(const Terrain& terrain,
                                                   const RobotGeometry& geometry,
                                                   const CostModel& costs,
                                                   const LayeredGridOptions& options) {
  LayeredGridOptions o = options;
  o.sole_inradius = std::min(geometry.sole_half.x(), geometry.sole_half.y());
  o.biped_reach = 0.5 * kMaxFeetSeparation;
  o.kneel_reach = (0.5 * (geometry.crawl_sole[0] + geometry.crawl_sole[1])).norm();
  // Clearance of the reference polyline (LayeredGridOptions::reference_clearance): r = the
  // smallest disc around the reference point inside a body box (standing box around the feet
  // midpoint, crawling box around the COM), d = the farthest an edge of the graph moves the
  // reference point: a footstep (the moving foot stays within kMaxFeetSeparation of the staying
  // one before and after, so the midpoint moves <= kMaxFeetSeparation), a ladder stance
  // (Transitions::kStanceReach), kneeling / standing up (kneel_reach), a crawl move (0.1 m).
  const double r = std::min({geometry.stand_body_half.minCoeff(), -geometry.crawl_box_min.x(),
                             -geometry.crawl_box_min.y(), geometry.crawl_box_max.x(),
                             geometry.crawl_box_max.y()});
  const double d = std::max({kMaxFeetSeparation, Transitions::kStanceReach, o.kneel_reach, 0.1});
  o.reference_clearance = std::sqrt(std::max(0.0, r * r - 0.25 * d * d));
  // The height band inside both bodies on any face: standing from stand_body_bottom above the
  // lower foot to stand_body_top above the higher (feet within a riser of the face), crawling
  // from crawl_box_bottom to crawl_box_top above its support.
  const double lo =
      std::max(geometry.stand_body_bottom + kMaxStepHeight, geometry.crawl_box_bottom);
  const double hi = std::min(geometry.stand_body_top - kMaxStepHeight, geometry.crawl_box_top);
  o.body_probe = 0.5 * (lo + hi);
  o.body_window = std::max(0.0, 0.5 * (hi - lo));
  if (hi <= lo) o.reference_clearance = 0.0;
  std::vector<Ladder> ladders = FindLadders(terrain, geometry);
  // Where no stance fits on a ladder's top exit (a bar across it), no edge of the graph leaves
  // the ladder there (Transitions::DismountTop) and none enters it from the top (mounts are at
  // the foot): the ladder leads nowhere for the fields. Without this a goal up there was
  // reachable for every heuristic and phase 1 searched the world until its time limit.
  BipedRepresentation biped(terrain, geometry, costs);
  for (Ladder& ladder : ladders) {
    if (ladder.top_height &&
        !SquaredStance(&biped, ladder.top_stance, ladder.heading(), /*allow_zone=*/false)) {
      ladder.blocked_top_height = ladder.top_height;
      ladder.top_height.reset();
    }
  }
  return std::make_shared<const LayeredGrid>(terrain, ladders, costs, o);
}

std::shared_ptr<const GoalHeuristicGrids> MakeGoalHeuristicGrids(
    std::shared_ptr<const LayeredGrid> grid, const CostModel& costs, const GoalRegion& goal,
    const HeuristicOptions& options, const LadderBars& ladder_bars) {
  auto g = std::make_shared<GoalHeuristicGrids>();
  g->grid = grid;
  g->costs = costs;
  g->options = options;
  g->goal = goal;
  g->ladder_bars = ladder_bars;
  g->goal_nodes = grid->NodesNear(goal.position, goal.radius);
  const CostModel c = costs;
  const HeuristicOptions o = options;

  auto anchor = [c, ladder_bars](const LayeredGrid& gr, int from, const LayeredGrid::Edge& e) {
    if (!LinkOpen(gr, from, e, ladder_bars)) return kInf;
    if (e.ladder >= 0) {
      // Every way through a ladder mounts, climbs the rungs to the top exit and dismounts, and
      // each of those edges costs at least its nominal time.
      const double climb =
          c.mount_time + RungsToTop(gr.ladders()[e.ladder]) * c.rung_time + c.dismount_time;
      return std::max(climb, e.length / c.max_speed);
    }
    // Only crawl poses can be where no feet midpoint can be: the slow speed of the cost field.
    const bool slow = (gr.flags(from) & LayeredGrid::kNoBiped) &&
                      (gr.flags(e.to) & LayeredGrid::kNoBiped) && e.ladder < 0;
    return e.length / (slow ? gr.no_biped_speed() : c.max_speed);
  };
  // Standing edges of the guiding fields: walking 0.35 m/s, stairs 0.125 m/s, ladder links
  // their climb; crawl-only zones are reached only through the crawling layer.
  auto nominal = [c, o, ladder_bars](const LayeredGrid& gr, int from, const LayeredGrid::Edge& e) {
    if (!LinkOpen(gr, from, e, ladder_bars)) return kInf;
    if (e.ladder >= 0) {
      return c.mount_time + RungsToTop(gr.ladders()[e.ladder]) * c.rung_time + c.dismount_time;
    }
    const std::uint8_t a = gr.flags(from), b = gr.flags(e.to);
    if ((a | b) & LayeredGrid::kMarginal) return kInf;
    const double speed = ((a | b) & LayeredGrid::kStair) ? o.stair_speed : o.walk_speed;
    return e.length / speed;
  };
  g->anchor = std::make_unique<GridDistances>(*grid, g->goal_nodes, anchor);
  auto two = TwoLayerDijkstra(*grid, g->goal_nodes, c, nominal);
  g->nominal = std::make_unique<GridDistances>(std::move(two.first));
  g->crawl = std::make_unique<GridDistances>(std::move(two.second));
  // Direction of descent of the standing field.
  g->nominal_direction.assign(grid->num_nodes(), std::numeric_limits<float>::quiet_NaN());
  for (int n = 0; n < grid->num_nodes(); ++n) {
    const double here = g->nominal->at(n);
    if (!std::isfinite(here) || here <= 0.0) continue;
    int best = -1;
    double best_value = here;
    for (const LayeredGrid::Edge* e = grid->EdgesBegin(n); e != grid->EdgesEnd(n); ++e) {
      if (e->ladder >= 0) continue;
      const double v = g->nominal->at(e->to) + nominal(*grid, n, *e);
      if (v <= best_value + 1e-6 && (best < 0 || v < best_value)) {
        best_value = v;
        best = e->to;
      }
    }
    if (best < 0) continue;
    const Eigen::Vector3d d = grid->NodePosition(best) - grid->NodePosition(n);
    g->nominal_direction[n] = static_cast<float>(std::atan2(d.y(), d.x()));
  }
  g->stair_edge = std::make_unique<GridDistances>(
      TwoLayerDijkstra(*grid, g->goal_nodes, c,
                       [nominal, o](const LayeredGrid& gr, int from, const LayeredGrid::Edge& e) {
                         const bool edge = e.ladder < 0 && ((gr.flags(from) | gr.flags(e.to)) &
                                                            LayeredGrid::kStairEdge);
                         return nominal(gr, from, e) * (edge ? o.stair_edge_factor : 1.0);
                       })
          .first);
  g->ladder = std::make_unique<GridDistances>(
      TwoLayerDijkstra(*grid, g->goal_nodes, c,
                       [nominal, o](const LayeredGrid& gr, int from, const LayeredGrid::Edge& e) {
                         return nominal(gr, from, e) + (e.ladder >= 0 ? o.ladder_penalty : 0.0);
                       })
          .first);
  return g;
}

double GoalHeuristicGrids::AnchorAt(const Eigen::Vector3d& p) const {
  const int n = grid->NodeAt(p);
  if (n < 0) return 0.0;  // off the grid: no claim (0 is always admissible)
  const double d = anchor->at(n);
  if (!std::isfinite(d)) return kInf;
  const double diag = std::sqrt(2.0) * grid->cell();
  const double v_start =
      (grid->flags(n) & LayeredGrid::kNoBiped) ? grid->no_biped_speed() : costs.max_speed;
  // Snapping: the point is this far from its node (the grid bounds paths from node centres),
  // and the goal region's boundary at most one cell from the nearest goal node.
  const double snap = (grid->NodePosition(n) - p).head<2>().norm();
  const double slack = snap / v_start + diag / costs.max_speed;
  return std::max(0.0, (d - slack) / options.grid_stretch);
}

double GoalHeuristicGrids::FieldAt(const GridDistances& field, const Eigen::Vector3d& p) const {
  return field.at(grid->NodeAt(p));
}

double AnchorHeuristic::Value(StateId id) {
  const Eigen::Vector3d ref = graph_->Reference(id);
  if (graph_->RepresentationOf(id) != Representation::kLadder) return grids_->AnchorAt(ref);
  const Ladder& ladder = graph_->ladder_rep().ladders()[graph_->ladder(id).ladder];
  const int l = graph_->ladder(id).ladder;
  double best = kInf;
  if (ladder.top_height && !grids_->ladder_bars.Closes(l, /*going_up=*/true)) {
    const Eigen::Vector3d e(ladder.top_stance.x(), ladder.top_stance.y(), *ladder.top_height);
    best = std::min(best, (ref - e).norm() / grids_->costs.max_speed + grids_->AnchorAt(e));
  }
  if (ladder.base_height && !grids_->ladder_bars.Closes(l, /*going_up=*/false)) {
    const Eigen::Vector3d e(ladder.base_stance.x(), ladder.base_stance.y(), *ladder.base_height);
    best = std::min(best, (ref - e).norm() / grids_->costs.max_speed + grids_->AnchorAt(e));
  }
  return best;
}

double BipedFeetHeuristic::Value(StateId id) {
  if (graph_->RepresentationOf(id) != Representation::kBiped) return kInf;
  const BipedState& s = graph_->biped(id);
  return 0.5 * (grids_->FieldAt(*field_, s.Foot(kLeft)) + grids_->FieldAt(*field_, s.Foot(kRight)));
}

double BipedHeadingHeuristic::Value(StateId id) {
  if (graph_->RepresentationOf(id) != Representation::kBiped) return kInf;
  const BipedState& s = graph_->biped(id);
  const double feet = 0.5 * (grids_->FieldAt(*grids_->nominal, s.Foot(kLeft)) +
                             grids_->FieldAt(*grids_->nominal, s.Foot(kRight)));
  if (!std::isfinite(feet)) return feet;
  const int n = grids_->grid->NodeAt(s.Reference());
  if (n < 0) return feet;
  const double direction = grids_->nominal_direction[n];
  if (std::isnan(direction)) return feet;
  const double yaw = std::atan2(std::sin(FromYawBin(s.yaw[0])) + std::sin(FromYawBin(s.yaw[1])),
                                std::cos(FromYawBin(s.yaw[0])) + std::cos(FromYawBin(s.yaw[1])));
  const double error = std::abs(std::remainder(yaw - direction, 2.0 * M_PI));
  // Grid directions come in 45 degree steps: ignore errors below half of that.
  const double turn = std::max(0.0, error - M_PI / 8);
  constexpr double kTurnPerTwoSteps = 15.0 * M_PI / 180.0;
  return feet + turn / kTurnPerTwoSteps * 2.0 * grids_->costs.step_time;
}

double CrawlComHeuristic::Value(StateId id) {
  if (graph_->RepresentationOf(id) != Representation::kCrawl) return kInf;
  return grids_->FieldAt(*grids_->crawl, graph_->Reference(id));
}

HeuristicSet MakePaperHeuristics(const MultiRepGraph* graph, const GoalHeuristicGrids* grids) {
  HeuristicSet set;
  set.anchor = std::make_unique<AnchorHeuristic>(graph, grids);
  const RepresentationId biped = static_cast<int>(Representation::kBiped);
  const RepresentationId crawl = static_cast<int>(Representation::kCrawl);
  const RepresentationId ladder = static_cast<int>(Representation::kLadder);
  auto add = [&set](std::unique_ptr<Heuristic> h, RepresentationId rep, const char* name) {
    set.inadmissible.push_back({h.get(), {rep}});
    set.owned.push_back(std::move(h));
    set.names.push_back(name);
  };
  add(std::make_unique<BipedFeetHeuristic>(graph, grids, grids->nominal.get()), biped,
      "biped_feet");
  add(std::make_unique<BipedFeetHeuristic>(graph, grids, grids->stair_edge.get()), biped,
      "biped_feet_stair_edge");
  add(std::make_unique<BipedFeetHeuristic>(graph, grids, grids->ladder.get()), biped,
      "biped_feet_ladder_penalty");
  add(std::make_unique<BipedHeadingHeuristic>(graph, grids), biped, "biped_feet_heading");
  add(std::make_unique<ZeroHeuristic>(), ladder, "ladder_zero");
  add(std::make_unique<CrawlComHeuristic>(graph, grids), crawl, "crawl_com");
  return set;
}

}  // namespace hmp::planner
