#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/search/random_grid_graph.h"
#include "planner/search/weighted_a_star.h"
#include "tests/unit/search_test_util.h"

namespace hmp::planner {
namespace {

using search_test::kTolerance;
using search_test::RecordingGraph;

// The grid, start and oracle cost of the shared fixture; the tests bring their own heuristics.
std::unique_ptr<search_test::GridProblem> MakeProblem(unsigned seed, double density,
                                                      int size = 40) {
  return search_test::MakeGridProblem(seed, density, {size, 1, 0});
}

TEST(WeightedAStarTest, CompleteAndWithinBoundOnRandomGrids) {
  int solvable = 0;
  int unsolvable = 0;
  search_test::ForEachOracleGrid([&](unsigned seed, double density) {
    auto problem = MakeProblem(seed, density);
    RandomGridGraph& graph = *problem->graph;
    FunctionHeuristic h([&graph](StateId id) { return graph.EuclideanToGoal(id); });
    for (const double w : {1.0, 1.5, 3.0}) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " density " << density << " w " << w);
      WeightedAStar search(&graph, &h, WeightedAStarConfig{w});
      search.Initialize(problem->start);
      const SearchResult result = search.Solve({});
      if (!search_test::ExpectAgreesWithOracle(*problem, result, w)) {
        if (!problem->solvable()) {
          EXPECT_TRUE(std::isinf(result.stats.suboptimality_bound));
        }
        continue;
      }
      if (w == 1.0) {
        EXPECT_NEAR(result.cost, problem->optimal, kTolerance);
      }
      EXPECT_EQ(result.stats.suboptimality_bound, w);
      EXPECT_EQ(result.stats.solution_cost, result.cost);
      EXPECT_EQ(result.stats.expansions_per_queue[0], result.stats.expansions);
      EXPECT_GT(result.stats.generated, 0);
    }
    (problem->solvable() ? solvable : unsolvable)++;
  });
  // The fixture must exercise both outcomes.
  EXPECT_GT(solvable, 20);
  EXPECT_GT(unsolvable, 5);
}

TEST(WeightedAStarTest, ZeroHeuristicIsDijkstra) {
  auto problem = MakeProblem(3, 0.25);
  ASSERT_TRUE(problem->solvable());
  ZeroHeuristic zero;
  WeightedAStar search(problem->graph.get(), &zero, WeightedAStarConfig{4.0});
  search.Initialize(problem->start);
  const SearchResult result = search.Solve({});
  ASSERT_TRUE(result.ok());
  EXPECT_NEAR(result.cost, problem->optimal, kTolerance);
}

TEST(WeightedAStarTest, StartIsGoal) {
  auto problem = MakeProblem(1, 0.2);
  RandomGridGraph& graph = *problem->graph;
  graph.SetGoal(graph.X(problem->start), graph.Y(problem->start), 0);
  ZeroHeuristic zero;
  WeightedAStar search(&graph, &zero);
  search.Initialize(problem->start);
  const SearchResult result = search.Solve({});
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.path, std::vector<StateId>{problem->start});
  EXPECT_EQ(result.cost, 0.0);
  EXPECT_EQ(result.stats.expansions, 0);
}

TEST(WeightedAStarTest, EnclosedGoalHasNoPath) {
  std::mt19937 rng(0);
  RandomGridOptions options;
  options.width = options.height = 20;
  options.obstacle_density = 0.0;
  RandomGridGraph graph(options, &rng);
  for (int x = 8; x <= 12; ++x) {
    for (int y = 8; y <= 12; ++y) graph.SetFree(x, y, x == 10 && y == 10);
  }
  graph.SetGoal(10, 10, 0);
  FunctionHeuristic h([&graph](StateId id) { return graph.EuclideanToGoal(id); });
  WeightedAStar search(&graph, &h, WeightedAStarConfig{2.0});
  search.Initialize(graph.Id(0, 0));
  const SearchResult result = search.Solve({});
  EXPECT_EQ(result.status, SearchStatus::kNoPathExists);
  EXPECT_EQ(result.stats.expansions, 400 - 25);
  // The partial path ends next to the wall, where h is lowest.
  EXPECT_EQ(graph.EuclideanToGoal(result.path.back()), std::hypot(3.0, 0.0));
  EXPECT_NEAR(graph.PathCost(result.path), result.cost, kTolerance);
  // Terminal results repeat.
  EXPECT_EQ(search.Solve({}).status, SearchStatus::kNoPathExists);
}

TEST(WeightedAStarTest, BudgetsStopWithTheirStatus) {
  auto problem = MakeProblem(5, 0.2, 60);
  RandomGridGraph& graph = *problem->graph;
  ASSERT_TRUE(problem->solvable());
  ZeroHeuristic zero;  // Dijkstra: many expansions
  WeightedAStar search(&graph, &zero);

  search.Initialize(problem->start);
  SearchBudget expansions;
  expansions.max_expansions = 10;
  SearchResult result = search.Solve(expansions);
  EXPECT_EQ(result.status, SearchStatus::kExpansionLimit);
  EXPECT_EQ(result.stats.expansions, 10);
  EXPECT_NE(result.message.find("expansion limit"), std::string::npos) << result.message;
  EXPECT_TRUE(IsResumable(result.status));

  search.Initialize(problem->start);
  SearchBudget time;
  time.max_seconds = 0.0;
  result = search.Solve(time);
  EXPECT_EQ(result.status, SearchStatus::kTimeLimit);
  EXPECT_EQ(result.stats.expansions, 0);
  EXPECT_EQ(result.path, std::vector<StateId>{problem->start});

  result = search_test::ExpectStopFlagPausesAndResumes(&search, problem->start);
  EXPECT_NEAR(result.cost, problem->optimal, kTolerance);
}

// A stop flag raised while the search runs (here from inside the heuristic, deterministically
// after a number of evaluations) stops it at the next expansion.
TEST(WeightedAStarTest, StopFlagRaisedDuringSearch) {
  auto problem = MakeProblem(5, 0.2, 60);
  RandomGridGraph& graph = *problem->graph;
  std::atomic<bool> stop{false};
  int evaluations = 0;
  FunctionHeuristic h([&](StateId id) {
    if (++evaluations == 100) stop = true;
    return 0.0;
  });
  WeightedAStar search(&graph, &h);
  search.Initialize(problem->start);
  SearchBudget budget;
  budget.stop_flag = &stop;
  const SearchResult result = search.Solve(budget);
  EXPECT_EQ(result.status, SearchStatus::kStopped);
  EXPECT_GT(result.stats.expansions, 0);
  EXPECT_LT(result.stats.expansions, 100);
}

TEST(WeightedAStarTest, ResumedSearchEqualsUninterrupted) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto problem = MakeProblem(seed, 0.3);
    RandomGridGraph& graph = *problem->graph;
    FunctionHeuristic h([&graph](StateId id) { return graph.EuclideanToGoal(id); });
    WeightedAStar search(&graph, &h, WeightedAStarConfig{2.0});
    search.Initialize(problem->start);
    const SearchResult whole = search.Solve({});

    int calls = 0;
    const SearchResult piece = search_test::SolveInPieces(&search, problem->start, 7, &calls);
    search_test::ExpectSameRun(piece, whole);
    EXPECT_GE(calls, whole.stats.expansions / 7);
  }
}

TEST(WeightedAStarTest, PartialPathEndsAtBestExpandedState) {
  auto problem = MakeProblem(11, 0.3, 60);
  RecordingGraph graph(problem->graph.get());
  RandomGridGraph& grid = *problem->graph;
  FunctionHeuristic h([&grid](StateId id) { return grid.EuclideanToGoal(id); });
  WeightedAStar search(&graph, &h, WeightedAStarConfig{1.0});
  search.Initialize(problem->start);
  SearchBudget budget;
  budget.max_expansions = 50;
  const SearchResult result = search.Solve(budget);
  ASSERT_EQ(result.status, SearchStatus::kExpansionLimit);
  ASSERT_EQ(graph.expanded.size(), 50u);
  search_test::ExpectPartialPathToBestExpanded(*problem, graph, result);
}

TEST(WeightedAStarTest, RejectsBadInput) {
  auto problem = MakeProblem(0, 0.2);
  ZeroHeuristic zero;
  EXPECT_THROW(WeightedAStar(problem->graph.get(), &zero, WeightedAStarConfig{0.5}),
               std::invalid_argument);
  EXPECT_THROW(WeightedAStar(nullptr, &zero), std::invalid_argument);
  WeightedAStar search(problem->graph.get(), &zero);
  EXPECT_THROW(search.Solve({}), std::logic_error);
}

class ZeroCostGraph final : public Graph {
 public:
  int NumRepresentations() const override { return 1; }
  RepresentationId Representation(StateId) const override { return 0; }
  void GetSuccessors(StateId id, std::vector<Successor>* successors) override {
    successors->push_back(Successor{id + 1, 0.0, 0});
  }
  bool IsGoal(StateId id) const override { return id == 5; }
};

TEST(WeightedAStarTest, ZeroCostEdgeThrowsWithMessage) {
  ZeroCostGraph graph;
  ZeroHeuristic zero;
  WeightedAStar search(&graph, &zero);
  search.Initialize(0);
  try {
    search.Solve({});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("0 -> 1"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace hmp::planner
