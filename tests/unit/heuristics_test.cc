// The anchor heuristic never exceeds the exact cost to the goal, on small worlds where Dijkstra
// over the real multi-representation graph is affordable: for every state on an optimal path,
// h0(s) <= C* - g(s) (its exact cost-to-go).

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/heuristics/heuristic_lists.h"
#include "planner/search/weighted_a_star.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

struct Fixture {
  explicit Fixture(WorldModel world, const GoalRegion& g, const MultiRepGraphOptions& options = {})
      : w(std::move(world)), terrain(w), goal(g) {
    grid = MakeLayeredGrid(terrain, RobotGeometry{}, CostModel{});
    grids = MakeGoalHeuristicGrids(grid, CostModel{}, goal);
    graph = std::make_unique<MultiRepGraph>(terrain, RobotGeometry{}, CostModel{}, goal, options);
  }
  WorldModel w;
  Terrain terrain;
  GoalRegion goal;
  std::shared_ptr<const LayeredGrid> grid;
  std::shared_ptr<const GoalHeuristicGrids> grids;
  std::unique_ptr<MultiRepGraph> graph;
};

// Exhaustive Dijkstra beside a ladder's bars or a passage's walls cannot afford the short back
// and side steps (offered near solids, where they fill the lattice in the plane); the anchor's
// argument does not depend on the primitive set (every edge's cost floor and every state's
// standing box), and ThroughACrawlZone keeps them.
MultiRepGraphOptions PaperPrimitivesOnly() {
  MultiRepGraphOptions o;
  o.short_step_reach = -1.0;
  return o;
}

// Exact optimum from `start` by Dijkstra (weighted A* with h = 0), then the check along it.
void ExpectAnchorBelowExactCost(Fixture* f, StateId start, std::int64_t max_expansions,
                                int* checked_reps) {
  ZeroHeuristic zero;
  WeightedAStarConfig config;
  config.weight = 1.0;
  WeightedAStar dijkstra(f->graph.get(), &zero, config);
  dijkstra.Initialize(start);
  SearchBudget budget;
  budget.max_expansions = max_expansions;
  const SearchResult r = dijkstra.Solve(budget);
  ASSERT_TRUE(r.ok()) << r.message << " after " << r.stats.expansions << " expansions";
  AnchorHeuristic anchor(f->graph.get(), f->grids.get());
  double g = 0.0;
  std::vector<Successor> succ;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const double to_go = r.cost - g;
    EXPECT_LE(anchor.Value(r.path[i]), to_go + 1e-6)
        << "state " << i << " of " << r.path.size() << " rep "
        << ToString(f->graph->RepresentationOf(r.path[i]));
    checked_reps[static_cast<int>(f->graph->RepresentationOf(r.path[i]))]++;
    if (i + 1 < r.path.size()) {
      succ.clear();
      f->graph->GetSuccessors(r.path[i], &succ);
      double c = -1;
      for (const auto& s : succ) {
        if (s.id == r.path[i + 1] && (c < 0 || s.cost < c)) c = s.cost;
      }
      ASSERT_GT(c, 0.0);
      g += c;
    }
  }
}

TEST(AnchorHeuristic, NeverExceedsExactCostThroughACrawlZone) {
  WorldModel w = testing::FlatWorld(-1, 3, -1, 1);
  testing::AddCrawlZone(&w, 0.5, 1.3, -1.0, 1.0);
  GoalRegion goal;
  goal.position = {2.1, 0.0, 0.0};
  Fixture f(std::move(w), goal);
  std::string why;
  const StateId start = f.graph->AddStart(0.9, 0.0, 0.0, &why);  // standing in the zone
  ASSERT_NE(start, kInvalidStateId) << why;
  int reps[4] = {0, 0, 0, 0};
  ExpectAnchorBelowExactCost(&f, start, 400000, reps);
  EXPECT_GT(reps[static_cast<int>(Representation::kCrawl)], 3);
  EXPECT_GT(reps[static_cast<int>(Representation::kBiped)], 1);
}

TEST(AnchorHeuristic, NeverExceedsExactCostUpALadder) {
  WorldModel w = testing::FlatWorld(-2, 2, -2, 3);
  testing::AddPlatform(&w, "top", 0.0, 2.0, 1.5, 1.0, 1.5);
  testing::AddLadder(&w, -0.3, 0.3, 0.82, 0.3, 0.3, 5);
  GoalRegion goal;
  goal.position = {0.0, 1.4, 1.5};
  Fixture f(std::move(w), goal, PaperPrimitivesOnly());
  const StateId start = f.graph->AddLadder({0, 0});
  int reps[4] = {0, 0, 0, 0};
  ExpectAnchorBelowExactCost(&f, start, 200000, reps);
  EXPECT_GE(reps[static_cast<int>(Representation::kLadder)], 4);
  EXPECT_GE(reps[static_cast<int>(Representation::kBiped)], 1);
}

// A crawl passage under a 1 m ceiling between side walls, closed off by front walls that touch
// the side walls only along an edge and end at the floor's edge (as in worlds/crawl.xml). From a
// crawl pose under the ceiling: crawl out, stand up, walk to the goal.
TEST(AnchorHeuristic, NeverExceedsExactCostUnderACeiling) {
  WorldModel w = testing::FlatWorld(-1, 2.4, -1.2, 1.2);
  testing::AddCrawlZone(&w, 0.5, 1.5, -0.8, 0.8);
  testing::AddObstacle(&w, "side_left", 1.0, 0.9, 0.55, 0.5, 0.1, 0.55);
  testing::AddObstacle(&w, "side_right", 1.0, -0.9, 0.55, 0.5, 0.1, 0.55);
  testing::AddObstacle(&w, "ceiling", 1.0, 0.0, 1.05, 0.5, 1.0, 0.05);
  testing::AddObstacle(&w, "front_left", 0.4, 1.1, 1.0, 0.1, 0.1, 1.0);
  testing::AddObstacle(&w, "front_right", 0.4, -1.1, 1.0, 0.1, 0.1, 1.0);
  GoalRegion goal;
  goal.position = {1.9, 0.0, 0.0};
  Fixture f(std::move(w), goal, PaperPrimitivesOnly());
  const char* why = "";
  const auto c = f.graph->crawl_rep().MakeState(1.1, 0.0, 0.0, &why);
  ASSERT_TRUE(c.has_value()) << why;
  const StateId start = f.graph->AddCrawl(*c);
  int reps[4] = {0, 0, 0, 0};
  ExpectAnchorBelowExactCost(&f, start, 400000, reps);
  EXPECT_GT(reps[static_cast<int>(Representation::kCrawl)], 3);
  EXPECT_GE(reps[static_cast<int>(Representation::kBiped)], 1);
  // Informative: the crawl out from under the ceiling is charged at crawling speed.
  AnchorHeuristic anchor(f.graph.get(), f.grids.get());
  EXPECT_GT(anchor.Value(start), 5.0);
}

// Two walls that touch only along a vertical edge, each reaching the floor's edge, divide the
// floor: no way from one side to the other, so the anchor must be +inf there (a grid that keeps
// the cells along the walls' faces, or lets a diagonal edge pass the shared edge, leaks through),
// whatever the world's heading.
TEST(AnchorHeuristic, NoWayThroughWallsTouchingAlongAnEdge) {
  for (const double yaw : {0.0, 37.0, 128.0}) {
    const testing::Frame2 fr{0.3, -0.7, yaw * M_PI / 180.0};
    WorldModel w;
    Surface floor;
    floor.name = "floor";
    floor.area.center = fr.Point(0.0, 0.0);
    floor.area.half_extents = {2.0, 2.0};
    floor.area.yaw = fr.yaw;
    floor.shape.type = ShapeType::kPlane;
    floor.shape.position = {floor.area.center.x(), floor.area.center.y(), 0.0};
    floor.shape.rotation = Eigen::AngleAxisd(fr.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    floor.shape.size = {2.0, 2.0, 0.0};
    w.supports.push_back(floor);
    w.collision_geometry.push_back({"floor", SemanticClass::kSupport, floor.shape});
    for (const auto& [name, u, v] : {std::tuple<const char*, double, double>{"a", -0.1, 1.0},
                                     std::tuple<const char*, double, double>{"b", 0.1, -1.0}}) {
      const Shape s = testing::FrameBox(fr, u, v, 1.0, 0.1, 1.0, 1.0);
      w.obstacles.push_back({name, s});
      w.collision_geometry.push_back({name, SemanticClass::kObstacle, s});
    }
    const Terrain terrain(w);
    auto grid = MakeLayeredGrid(terrain, RobotGeometry{}, CostModel{});
    GoalRegion goal;
    const Eigen::Vector2d g = fr.Point(1.2, 0.0);
    goal.position = {g.x(), g.y(), 0.0};
    auto grids = MakeGoalHeuristicGrids(grid, CostModel{}, goal);
    const Eigen::Vector2d near_side = fr.Point(0.6, 0.3), far_side = fr.Point(-1.2, 0.0);
    EXPECT_TRUE(std::isfinite(grids->AnchorAt({near_side.x(), near_side.y(), 0.0})))
        << "yaw " << yaw;
    EXPECT_FALSE(std::isfinite(grids->AnchorAt({far_side.x(), far_side.y(), 0.0})))
        << "yaw " << yaw;
  }
}

// The plan/track iteration's regions close a ladder for the fields when they bar its every exit
// in one direction: a goal only that ladder leads up to is then +inf from the floor, and phase 1
// fails at once (it searched the rest of the world until its limit, 10 s on the facility), while
// the way down stays open. A region barring another kind, or missing the top rungs, closes
// nothing.
TEST(LadderBars, ARegionBarringTheTopDismountClosesTheLadderUpwardsOnly) {
  auto ladder_world = [] {
    WorldModel w = testing::FlatWorld(-2, 2, -2, 3);
    testing::AddPlatform(&w, "top", 0.0, 2.0, 1.5, 1.0, 1.5);
    testing::AddLadder(&w, -0.3, 0.3, 0.82, 0.3, 0.3, 5);
    return w;
  };
  GoalRegion top, floor;
  top.position = {0.0, 1.4, 1.5};
  floor.position = {0.0, -1.5, 0.0};
  Fixture f(ladder_world(), top);
  ASSERT_EQ(f.grid->ladders().size(), 1u);
  const Ladder& ladder = f.grid->ladders()[0];
  HdRegion region;
  region.center = ladder.rung_mid.back().head<2>();
  region.radius = 0.4;
  region.z_lo = ladder.rung_mid.back().z() - 0.7;
  region.z_hi = ladder.rung_mid.back().z() + 0.7;
  region.kinds =
      HdRegion::Bit(ActionKind::kDismountTop) | HdRegion::Bit(ActionKind::kDismountBottom);
  const LadderBars bars = BarLadders(f.grid->ladders(), {region});
  EXPECT_TRUE(bars.Closes(0, /*going_up=*/true));
  EXPECT_FALSE(bars.Closes(0, /*going_up=*/false));

  const Eigen::Vector3d on_floor = floor.position, on_top = top.position;
  EXPECT_TRUE(std::isfinite(f.grids->AnchorAt(on_floor)));
  const auto closed = MakeGoalHeuristicGrids(f.grid, CostModel{}, top, {}, bars);
  EXPECT_FALSE(std::isfinite(closed->AnchorAt(on_floor)));
  EXPECT_FALSE(std::isfinite(closed->FieldAt(*closed->nominal, on_floor)));
  const auto down = MakeGoalHeuristicGrids(f.grid, CostModel{}, floor, {}, bars);
  EXPECT_TRUE(std::isfinite(down->AnchorAt(on_top)));

  HdRegion other_kind = region;
  other_kind.kinds = HdRegion::Bit(ActionKind::kBipedStep);
  HdRegion below = region;
  below.z_hi = ladder.rung_mid.front().z() + 0.1;
  for (const HdRegion& r : {other_kind, below}) {
    const LadderBars none = BarLadders(f.grid->ladders(), {r});
    EXPECT_FALSE(none.Closes(0, true));
    EXPECT_FALSE(none.Closes(0, false));
  }

  // Phase 1 with the region: no path, and found at once, by the anchor at the start.
  const WorldModel world = ladder_world();
  PlanQuery query;
  query.x = 0.0;
  query.y = -1.5;
  query.goal_position = top.position;
  PlannerOptions options;
  options.phase = PlanPhase::kLow;
  options.max_expansions = 200000;
  options.time_limit = 1e9;
  ASSERT_TRUE(Plan(world, nullptr, query, options).ok());
  options.graph.hd_regions = {region};
  const PlanResult barred = Plan(world, nullptr, query, options);
  EXPECT_EQ(barred.status, PlanStatus::kNoPathExists) << barred.message;
  EXPECT_LE(barred.expansions, 1);
}

// A bar across a ladder's top exit at hip height (worlds/ladder.xml's grab bar): no stance fits
// there, so nothing leaves the ladder at the top. Phase 1 used to search the world for its whole
// time limit (80 s on ladder.xml); the fields now know the ladder leads nowhere, and the query
// fails at once, naming the ladder and its exit.
TEST(LadderExit, ABarAcrossTheTopExitLeavesTheLadderLeadingNowhere) {
  WorldModel world = testing::FlatWorld(-2, 2, -2, 3);
  testing::AddPlatform(&world, "top", 0.0, 2.0, 1.5, 1.0, 1.5);
  testing::AddLadder(&world, -0.3, 0.3, 0.82, 0.3, 0.3, 5);
  testing::AddHandrail(&world, "grab_bar", {-0.55, 1.27, 2.3}, {0.55, 1.27, 2.3});
  PlanQuery query;
  query.x = 0.0;
  query.y = -1.5;
  query.goal_position = {0.0, 2.4, 1.5};
  PlannerOptions options;
  options.phase = PlanPhase::kLow;
  options.max_expansions = 200000;
  options.time_limit = 1e9;
  const PlanResult r = Plan(world, nullptr, query, options);
  EXPECT_EQ(r.status, PlanStatus::kNoPathExists) << r.message;
  EXPECT_LE(r.expansions, 1);
  EXPECT_NE(r.message.find("ladder 0"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("leads nowhere: no stance fits on its top exit"), std::string::npos)
      << r.message;
}

TEST(HeuristicLists, EachRepresentationGetsThePapersList) {
  WorldModel w = testing::FlatWorld(-1, 3, -1, 1);
  GoalRegion goal;
  goal.position = {2.0, 0.0, 0.0};
  Fixture f(std::move(w), goal);
  HeuristicSet set = MakePaperHeuristics(f.graph.get(), f.grids.get());
  int biped = 0, crawl = 0, ladder = 0;
  for (const auto& h : set.inadmissible) {
    ASSERT_EQ(h.representations.size(), 1u);
    const auto r = static_cast<Representation>(h.representations[0]);
    biped += r == Representation::kBiped;
    crawl += r == Representation::kCrawl;
    ladder += r == Representation::kLadder;
  }
  EXPECT_EQ(biped, 4);  // the paper's three plus the heading term
  EXPECT_EQ(crawl, 1);
  EXPECT_EQ(ladder, 1);
  std::string why;
  const StateId s = f.graph->AddStart(0.0, 0.0, 0.0, &why);
  // Walking 2 m at most 0.45 m/s takes at least ~4 s; the anchor is below, the guides above.
  const double h0 = set.anchor->Value(s);
  EXPECT_GT(h0, 2.5);
  EXPECT_LE(h0, 2.0 / CostModel{}.max_speed);
  EXPECT_GE(set.inadmissible[0].heuristic->Value(s), h0);
}

}  // namespace
}  // namespace hmp::planner
