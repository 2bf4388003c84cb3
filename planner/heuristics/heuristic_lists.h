#pragma once
// The paper's heuristic lists (Section "MR-MHA*", "Implementation Details") over the
// multi-representation graph, all in seconds-to-go and all read from grid Dijkstras that are
// computed once per goal (GoalHeuristicGrids) and shared:
//
//   anchor h0 (every representation): admissible, see AnchorHeuristic.
//   biped  h1: sum of both feet's grid costs (halved, to stay in seconds) on the nominal field
//          h2: the same with a penalty near the lateral edges of stair treads
//          h3: the same with a penalty for using a ladder
//   ladder h4: 0 (expands ladder states in order of g)
//   crawl  h5: grid cost of the COM (projected onto its support) on the nominal field
//
// The nominal field is a Dijkstra over two copies of the grid, standing and crawling, joined at
// every node by kneeling / standing up (12 s): standing edges cost walking (0.35 m/s) or stair
// (0.125 m/s) time and may not enter crawl-only zones, crawling edges cost crawl time (1.5 m/min)
// and may not take stairs, a ladder link costs its mount + rungs + dismount. Biped heuristics
// read the standing layer, the crawl heuristic the crawling one. Not admissible (nominal speeds,
// cells instead of footprints), which is why h0 exists.

#include <memory>
#include <tuple>
#include <vector>

#include "planner/heuristics/grid_dijkstra.h"
#include "planner/reps/hd_region.h"
#include "planner/reps/multi_rep_graph.h"
#include "planner/search/heuristic.h"
#include "planner/search/mr_mha_star.h"

namespace hmp::planner {

struct HeuristicOptions {
  double walk_speed = 0.35;       // m/s, nominal field
  double stair_speed = 0.125;     // m/s
  double stair_edge_factor = 3.0;  // h2: cost multiplier near tread ends
  double ladder_penalty = 60.0;   // s, h3: added to every ladder link
  // Anchor: the factor by which an 8-connected grid path may exceed the shortest continuous
  // path (worst case at 22.5 degrees: sqrt(4 - 2 sqrt 2) = 1.0824).
  double grid_stretch = 1.0824;
};

// World part: the layered grid (immutable, shared by every goal and thread).
std::shared_ptr<const LayeredGrid> MakeLayeredGrid(const Terrain& terrain,
                                                   const RobotGeometry& geometry,
                                                   const CostModel& costs,
                                                   const LayeredGridOptions& options = {});

// Ladders that high-dimensional regions (the plan/track iteration) close in one direction: up
// when every rung it can be left from at the top lies in a region barring the top dismount there,
// down when its lowest rung lies in one barring the bottom dismount. Per ladder of the grid; empty
// vectors close none. The grid's ladder link is then no way in that direction, so the fields (the
// anchor too: no edge of the graph leaves the ladder there) price it +inf, and a goal that only a
// closed ladder leads to is +inf from the start: phase 1 fails at once instead of searching the
// rest of the world until its time limit.
struct LadderBars {
  std::vector<bool> up, down;
  bool Closes(int ladder, bool going_up) const {
    const std::vector<bool>& v = going_up ? up : down;
    return ladder >= 0 && ladder < static_cast<int>(v.size()) && v[ladder];
  }
  bool operator<(const LadderBars& o) const { return std::tie(up, down) < std::tie(o.up, o.down); }
};
LadderBars BarLadders(const std::vector<Ladder>& ladders, const std::vector<HdRegion>& regions);

// Goal part: the four cost fields' Dijkstras from one goal region (immutable, shared).
struct GoalHeuristicGrids {
  std::shared_ptr<const LayeredGrid> grid;
  CostModel costs;
  HeuristicOptions options;
  GoalRegion goal;
  LadderBars ladder_bars;
  std::vector<int> goal_nodes;
  std::unique_ptr<GridDistances> anchor;      // lower-bound field
  std::unique_ptr<GridDistances> nominal;     // h1: standing layer of the nominal field
  std::unique_ptr<GridDistances> crawl;       // h5: crawling layer of the nominal field
  std::unique_ptr<GridDistances> stair_edge;  // h2
  std::unique_ptr<GridDistances> ladder;      // h3
  // Per node, the heading (rad) of the first grid edge of its cheapest path on the nominal
  // field (NaN at goal nodes and unreachable ones): where a robot there should be facing.
  std::vector<float> nominal_direction;

  // Anchor value at a reference point on a face: the lower-bound field's cost at its node,
  // minus the snapping slack of the start and goal cells, divided by the grid stretch; >= 0.
  double AnchorAt(const Eigen::Vector3d& p) const;
  double FieldAt(const GridDistances& field, const Eigen::Vector3d& p) const;
};

// Builds all four fields; empty goal_nodes (goal off every face) leaves every value +inf.
std::shared_ptr<const GoalHeuristicGrids> MakeGoalHeuristicGrids(
    std::shared_ptr<const LayeredGrid> grid, const CostModel& costs, const GoalRegion& goal,
    const HeuristicOptions& options = {}, const LadderBars& ladder_bars = {});

// h0. Biped and crawl states: AnchorAt(reference point). Ladder states: every path off a ladder
// leaves through its top or bottom stance (unless ladder_bars closes it), so min over those exits e
// of |ref - e| / max_speed + AnchorAt(e).
class AnchorHeuristic final : public Heuristic {
 public:
  AnchorHeuristic(const MultiRepGraph* graph, const GoalHeuristicGrids* grids)
      : graph_(graph), grids_(grids) {}
  double Value(StateId id) override;

 private:
  const MultiRepGraph* graph_;
  const GoalHeuristicGrids* grids_;
};

class BipedFeetHeuristic final : public Heuristic {
 public:
  BipedFeetHeuristic(const MultiRepGraph* graph, const GoalHeuristicGrids* grids,
                     const GridDistances* field)
      : graph_(graph), grids_(grids), field_(field) {}
  double Value(StateId id) override;

 private:
  const MultiRepGraph* graph_;
  const GoalHeuristicGrids* grids_;
  const GridDistances* field_;
};

// Our addition to the paper's list (h6): h1 plus the time to turn the feet towards the grid
// path's direction (15 degrees per two steps). Without it, turning in place is a plateau of h1
// that costs the search tens of thousands of expansions near walls and at the stairs.
class BipedHeadingHeuristic final : public Heuristic {
 public:
  BipedHeadingHeuristic(const MultiRepGraph* graph, const GoalHeuristicGrids* grids)
      : graph_(graph), grids_(grids) {}
  double Value(StateId id) override;

 private:
  const MultiRepGraph* graph_;
  const GoalHeuristicGrids* grids_;
};

class CrawlComHeuristic final : public Heuristic {
 public:
  CrawlComHeuristic(const MultiRepGraph* graph, const GoalHeuristicGrids* grids)
      : graph_(graph), grids_(grids) {}
  double Value(StateId id) override;

 private:
  const MultiRepGraph* graph_;
  const GoalHeuristicGrids* grids_;
};

// All heuristics of one query, owning them, and the MR-MHA* list that enables each for its
// representation.
struct HeuristicSet {
  std::unique_ptr<AnchorHeuristic> anchor;
  std::vector<std::unique_ptr<Heuristic>> owned;
  std::vector<InadmissibleHeuristic> inadmissible;
  std::vector<std::string> names;  // of the inadmissible queues, in order
};
HeuristicSet MakePaperHeuristics(const MultiRepGraph* graph, const GoalHeuristicGrids* grids);

}  // namespace hmp::planner
