// The anchor heuristic never exceeds the exact cost to the goal, on small worlds where Dijkstra
// over the real multi-representation graph is affordable: for every state on an optimal path,
// h0(s) <= C* - g(s) (its exact cost-to-go).

#include <gtest/gtest.h>

#include "planner/heuristics/heuristic_lists.h"
#include "planner/search/weighted_a_star.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

struct Fixture {
  explicit Fixture(WorldModel world, const GoalRegion& g) : w(std::move(world)), terrain(w), goal(g) {
    grid = MakeLayeredGrid(terrain, RobotGeometry{}, CostModel{});
    grids = MakeGoalHeuristicGrids(grid, CostModel{}, goal);
    graph = std::make_unique<MultiRepGraph>(terrain, RobotGeometry{}, CostModel{}, goal);
  }
  WorldModel w;
  Terrain terrain;
  GoalRegion goal;
  std::shared_ptr<const LayeredGrid> grid;
  std::shared_ptr<const GoalHeuristicGrids> grids;
  std::unique_ptr<MultiRepGraph> graph;
};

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
  ASSERT_TRUE(r.ok()) << r.message;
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
  Fixture f(std::move(w), goal);
  const StateId start = f.graph->AddLadder({0, 0});
  int reps[4] = {0, 0, 0, 0};
  ExpectAnchorBelowExactCost(&f, start, 200000, reps);
  EXPECT_GE(reps[static_cast<int>(Representation::kLadder)], 4);
  EXPECT_GE(reps[static_cast<int>(Representation::kBiped)], 1);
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
