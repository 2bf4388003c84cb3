#include "planner/search/mha_star.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tests/unit/search_test_util.h"

namespace hmp::planner {
namespace {

using search_test::GridOptions;
using search_test::kTolerance;
using search_test::MakeGridProblem;
using search_test::RecordingGraph;

// The MHA* tests use h1..h3 on one representation.
constexpr GridOptions kGrid{40, 1, 3};
constexpr GridOptions kLargeGrid{60, 1, 3};

TEST(MhaStarTest, CompleteAndWithinBoundOnRandomGrids) {
  struct Weights {
    double w1, w2;
  };
  int solvable = 0;
  int unsolvable = 0;
  search_test::ForEachOracleGrid([&](unsigned seed, double density) {
    auto problem = MakeGridProblem(seed, density, kGrid);
    for (const Weights weights : {Weights{1, 1}, Weights{2, 2}, Weights{1.5, 3}}) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " density " << density << " w1 "
                                        << weights.w1 << " w2 " << weights.w2);
      MhaStar search(problem->graph.get(), problem->anchor.get(), problem->Pointers(),
                     MhaStarConfig{weights.w1, weights.w2});
      search.Initialize(problem->start);
      const SearchResult result = search.Solve({});
      if (!search_test::ExpectAgreesWithOracle(*problem, result, weights.w1 * weights.w2)) {
        continue;
      }
      const double expected_bound =
          result.stats.terminating_queue == 0 ? weights.w1 : weights.w1 * weights.w2;
      EXPECT_EQ(result.stats.suboptimality_bound, expected_bound);
      std::int64_t per_queue = 0;
      for (const std::int64_t count : result.stats.expansions_per_queue) per_queue += count;
      EXPECT_EQ(per_queue, result.stats.expansions);
    }
    (problem->solvable() ? solvable : unsolvable)++;
  });
  EXPECT_GT(solvable, 20);
  EXPECT_GT(unsolvable, 5);
}

TEST(MhaStarTest, InadmissibleQueuesDoExpand) {
  auto problem = MakeGridProblem(4, 0.2, kLargeGrid);
  ASSERT_TRUE(problem->solvable());
  MhaStar search(problem->graph.get(), problem->anchor.get(), problem->Pointers(),
                 MhaStarConfig{2.0, 2.0});
  search.Initialize(problem->start);
  const SearchResult result = search.Solve({});
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result.stats.expansions_per_queue.size(), 4u);
  int active = 0;
  for (int i = 1; i < 4; ++i) active += result.stats.expansions_per_queue[i] > 0;
  EXPECT_GE(active, 2);
}

TEST(MhaStarTest, NoInadmissibleHeuristicsIsWeightedAStar) {
  auto problem = MakeGridProblem(2, 0.25, kGrid);
  ASSERT_TRUE(problem->solvable());
  MhaStar search(problem->graph.get(), problem->anchor.get(), {}, MhaStarConfig{1.0, 5.0});
  search.Initialize(problem->start);
  const SearchResult result = search.Solve({});
  ASSERT_TRUE(result.ok());
  EXPECT_NEAR(result.cost, problem->optimal, kTolerance);
  EXPECT_EQ(result.stats.terminating_queue, 0);
}

TEST(MhaStarTest, BudgetsAndStopFlag) {
  auto problem = MakeGridProblem(5, 0.2, kLargeGrid);
  ASSERT_TRUE(problem->solvable());
  MhaStar search(problem->graph.get(), problem->anchor.get(), problem->Pointers());

  search.Initialize(problem->start);
  SearchBudget expansions;
  expansions.max_expansions = 10;
  SearchResult result = search.Solve(expansions);
  EXPECT_EQ(result.status, SearchStatus::kExpansionLimit) << result.message;
  EXPECT_EQ(result.stats.expansions, 10);

  search.Initialize(problem->start);
  SearchBudget time;
  time.max_seconds = 0.0;
  EXPECT_EQ(search.Solve(time).status, SearchStatus::kTimeLimit);

  search_test::ExpectStopFlagPausesAndResumes(&search, problem->start);
}

TEST(MhaStarTest, RejectsBadInput) {
  auto problem = MakeGridProblem(0, 0.2, kGrid);
  EXPECT_THROW(MhaStar(problem->graph.get(), nullptr, {}), std::invalid_argument);
  EXPECT_THROW(MhaStar(problem->graph.get(), problem->anchor.get(), {nullptr}),
               std::invalid_argument);
  EXPECT_THROW(MhaStar(problem->graph.get(), problem->anchor.get(), {}, MhaStarConfig{2.0, 0.5}),
               std::invalid_argument);
  MhaStar search(problem->graph.get(), problem->anchor.get(), problem->Pointers());
  EXPECT_THROW(search.Solve({}), std::logic_error);
}

TEST(MhaStarTest, ResumedSearchEqualsUninterrupted) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto problem = MakeGridProblem(seed, 0.3, kGrid);
    MhaStar search(problem->graph.get(), problem->anchor.get(), problem->Pointers());
    search.Initialize(problem->start);
    const SearchResult whole = search.Solve({});
    // 5 is not a multiple of the 3 queues: the round robin must resume.
    search_test::ExpectSameRun(search_test::SolveInPieces(&search, problem->start, 5), whole);
  }
}

TEST(MhaStarTest, PartialPathEndsAtBestExpandedState) {
  auto problem = MakeGridProblem(11, 0.3, kLargeGrid);
  RecordingGraph graph(problem->graph.get());
  MhaStar search(&graph, problem->anchor.get(), problem->Pointers());
  search.Initialize(problem->start);
  SearchBudget budget;
  budget.max_expansions = 40;
  const SearchResult result = search.Solve(budget);
  ASSERT_EQ(result.status, SearchStatus::kExpansionLimit);
  search_test::ExpectPartialPathToBestExpanded(*problem, graph, result);
}

// Recorded from the stand-alone SMHA* implementation this class replaced (before it became MR-MHA*
// with every heuristic enabled everywhere): the same states must still be expanded.
TEST(MhaStarTest, MatchesRecordedRuns) {
  const search_test::RecordedRun recorded[] = {
      {3, 50, 88, 29.071067811865479, 3, {12, 5, 17, 16}},
      {13, 106, 190, 70.970562748477136, 2, {28, 12, 35, 31}},
      {25, 235, 270, 43.556349186104043, 2, {73, 8, 78, 76}},
  };
  for (const search_test::RecordedRun& golden : recorded) {
    SCOPED_TRACE(::testing::Message() << "seed " << golden.seed);
    auto problem = MakeGridProblem(golden.seed, 0.3, kLargeGrid);
    MhaStar search(problem->graph.get(), problem->anchor.get(), problem->Pointers());
    search.Initialize(problem->start);
    search_test::ExpectMatchesRecordedRun(search.Solve({}), golden);
  }
}

}  // namespace
}  // namespace hmp::planner
