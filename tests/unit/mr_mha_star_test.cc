#include "planner/search/mr_mha_star.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "planner/search/heuristic.h"
#include "planner/search/mha_star.h"
#include "tests/unit/search_test_util.h"

namespace hmp::planner {
namespace {

using search_test::ExpectSameRun;
using search_test::GridProblem;
using search_test::MakeGridProblem;
using search_test::RecordingGraph;

// The MR-MHA* tests use h1..h4 on `num_reps` vertical bands.
std::unique_ptr<GridProblem> MakeProblem(unsigned seed, double density, int num_reps,
                                         int size = 40) {
  return MakeGridProblem(seed, density, {size, num_reps, 4});
}

TEST(MrMhaStarTest, HeuristicListFollowsEnabledRepresentations) {
  auto problem = MakeProblem(0, 0.2, 4);
  MrMhaStar search(problem->graph.get(), problem->anchor.get(), problem->PerRepresentation());
  EXPECT_EQ(search.num_queues(), 5);
  EXPECT_EQ(search.heuristic_list(0), (std::vector<int>{1}));
  EXPECT_EQ(search.heuristic_list(1), (std::vector<int>{2, 4}));
  EXPECT_EQ(search.heuristic_list(2), (std::vector<int>{2, 3}));
  EXPECT_TRUE(search.heuristic_list(3).empty());
}

TEST(MrMhaStarTest, CompleteAndWithinBoundOnMultiRepresentationGrids) {
  int solvable = 0;
  int unsolvable = 0;
  search_test::ForEachOracleGrid([&](unsigned seed, double density) {
    for (const int reps : {3, 4}) {
      auto problem = MakeProblem(seed, density, reps);
      for (const auto& [w1, w2] : {std::pair{1.0, 1.0}, {2.0, 2.0}, {1.5, 3.0}}) {
        SCOPED_TRACE(::testing::Message() << "seed " << seed << " density " << density << " reps "
                                          << reps << " w1 " << w1 << " w2 " << w2);
        MrMhaStar search(problem->graph.get(), problem->anchor.get(), problem->PerRepresentation(),
                         MrMhaStarConfig{w1, w2});
        search.Initialize(problem->start);
        const SearchResult result = search.Solve({});
        if (!search_test::ExpectAgreesWithOracle(*problem, result, w1 * w2)) continue;
        EXPECT_EQ(result.stats.suboptimality_bound,
                  result.stats.terminating_queue == 0 ? w1 : w1 * w2);
        std::int64_t per_rep = 0;
        for (const std::int64_t count : result.stats.expansions_per_representation) {
          per_rep += count;
        }
        EXPECT_EQ(per_rep, result.stats.expansions);
      }
      (problem->solvable() ? solvable : unsolvable)++;
    }
  });
  EXPECT_GT(solvable, 40);
  EXPECT_GT(unsolvable, 10);
}

// The paper's line 19: successors enter only the inadmissible queues of their own
// representation. Checked twice: by the per-queue, per-representation insertion counts, and
// by which representations each heuristic was ever evaluated on.
TEST(MrMhaStarTest, NeverQueuesStatesInOtherRepresentationsQueues) {
  std::vector<std::int64_t> total_insertions(5, 0);
  std::set<RepresentationId> anchor_representations;
  for (unsigned seed = 0; seed < 20; ++seed) {
    auto problem = MakeProblem(seed, 0.2, 4, 60);
    const std::vector<InadmissibleHeuristic> list = problem->PerRepresentation();
    MrMhaStar search(problem->graph.get(), problem->anchor.get(), list);
    search.Initialize(problem->start);
    const SearchResult result = search.Solve({});
    const SearchStats& stats = result.stats;
    ASSERT_EQ(stats.queue_insertions.size(), 5u);
    for (int queue = 1; queue < 5; ++queue) {
      const std::vector<RepresentationId>& enabled = list[queue - 1].representations;
      for (RepresentationId rep = 0; rep < 4; ++rep) {
        const bool is_enabled = std::count(enabled.begin(), enabled.end(), rep) > 0;
        if (!is_enabled) {
          EXPECT_EQ(stats.queue_insertions[queue][rep], 0)
              << "seed " << seed << " queue " << queue << " representation " << rep;
        }
        total_insertions[queue] += stats.queue_insertions[queue][rep];
      }
      for (const RepresentationId rep : problem->inadmissible[queue - 1]->representations) {
        EXPECT_TRUE(std::count(enabled.begin(), enabled.end(), rep) > 0)
            << "heuristic " << queue << " evaluated on representation " << rep;
      }
    }
    anchor_representations.insert(problem->anchor->representations.begin(),
                                  problem->anchor->representations.end());
  }
  // The anchor serves every representation.
  EXPECT_EQ(anchor_representations.size(), 4u);
  // Not vacuous: every inadmissible queue was used.
  for (int queue = 1; queue < 5; ++queue) EXPECT_GT(total_insertions[queue], 0) << queue;
}

// "MR-MHA* simplifies to vanilla MHA* for planning with a single representation." MhaStar is
// MR-MHA* with every heuristic enabled everywhere by empty lists; these runs spell the lists out
// (per representation, in scrambled order, with repeats), so they check that explicit lists build
// the same heuristic lists and the same search.
TEST(MrMhaStarTest, SingleRepresentationReducesToMhaStar) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    for (const double density : {0.2, 0.4}) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " density " << density);
      auto problem = MakeProblem(seed, density, 1);
      // With one band every per-representation list is {0}.
      MrMhaStar mr(problem->graph.get(), problem->anchor.get(), problem->PerRepresentation(),
                   MrMhaStarConfig{2.0, 3.0});
      MhaStar mha(problem->graph.get(), problem->anchor.get(), problem->Pointers(),
                  MhaStarConfig{2.0, 3.0});
      mr.Initialize(problem->start);
      mha.Initialize(problem->start);
      ExpectSameRun(mr.Solve({}), mha.Solve({}));
    }
  }
}

TEST(MrMhaStarTest, EveryListHoldingEveryHeuristicReducesToMhaStar) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto problem = MakeProblem(seed, 0.3, 3);
    std::vector<InadmissibleHeuristic> everywhere;
    for (const auto& h : problem->inadmissible) everywhere.push_back({h.get(), {2, 0, 1, 0}});
    MrMhaStar mr(problem->graph.get(), problem->anchor.get(), everywhere);
    for (RepresentationId rep = 0; rep < 3; ++rep) {
      EXPECT_EQ(mr.heuristic_list(rep), (std::vector<int>{1, 2, 3, 4}));
    }
    MhaStar mha(problem->graph.get(), problem->anchor.get(), problem->Pointers());
    mr.Initialize(problem->start);
    mha.Initialize(problem->start);
    const SearchResult mha_result = mha.Solve({});
    ExpectSameRun(mr.Solve({}), mha_result);
    // And the lists matter: dropping heuristics for some representations changes the run.
    MrMhaStar partial(problem->graph.get(), problem->anchor.get(), problem->PerRepresentation());
    partial.Initialize(problem->start);
    if (mha_result.stats.expansions > 20) {
      EXPECT_NE(partial.Solve({}).stats.queue_insertions, mha_result.stats.queue_insertions);
    }
  }
}

// Recorded from the implementation before SearchCore was factored out of it.
TEST(MrMhaStarTest, MatchesRecordedRuns) {
  const search_test::RecordedRun recorded[] = {
      {3, 42, 70, 28.242640687119287, 0, {23, 0, 11, 0, 8}},
      {13, 110, 195, 70.970562748477136, 3, {51, 0, 28, 20, 11}},
      {25, 236, 268, 42.727922061357859, 0, {80, 0, 59, 43, 54}},
  };
  for (const search_test::RecordedRun& golden : recorded) {
    SCOPED_TRACE(::testing::Message() << "seed " << golden.seed);
    auto problem = MakeProblem(golden.seed, 0.3, 3, 60);
    MrMhaStar search(problem->graph.get(), problem->anchor.get(), problem->PerRepresentation());
    search.Initialize(problem->start);
    search_test::ExpectMatchesRecordedRun(search.Solve({}), golden);
  }
}

TEST(MrMhaStarTest, ResumedSearchEqualsUninterrupted) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto problem = MakeProblem(seed, 0.3, 3);
    MrMhaStar search(problem->graph.get(), problem->anchor.get(), problem->PerRepresentation());
    search.Initialize(problem->start);
    const SearchResult whole = search.Solve({});
    for (const std::int64_t step : {1, 3, 7}) {
      ExpectSameRun(search_test::SolveInPieces(&search, problem->start, step), whole);
    }
  }
}

TEST(MrMhaStarTest, BudgetsAndStopFlag) {
  auto problem = MakeProblem(5, 0.2, 3, 60);
  ASSERT_TRUE(problem->solvable());
  MrMhaStar search(problem->graph.get(), problem->anchor.get(), problem->PerRepresentation());

  search.Initialize(problem->start);
  SearchBudget expansions;
  expansions.max_expansions = 10;
  SearchResult result = search.Solve(expansions);
  EXPECT_EQ(result.status, SearchStatus::kExpansionLimit) << result.message;
  EXPECT_EQ(result.stats.expansions, 10);
  EXPECT_EQ(result.path.front(), problem->start);

  search.Initialize(problem->start);
  SearchBudget time;
  time.max_seconds = 0.0;
  result = search.Solve(time);
  EXPECT_EQ(result.status, SearchStatus::kTimeLimit);
  EXPECT_STREQ(ToString(result.status), "time limit");

  search.Initialize(problem->start);
  std::atomic<bool> stop{false};
  int evaluations = 0;
  FunctionHeuristic stopping([&](StateId id) {
    if (++evaluations == 20) stop = true;
    return problem->graph->EuclideanToGoal(id);
  });
  MrMhaStar stoppable(problem->graph.get(), &stopping, problem->PerRepresentation());
  stoppable.Initialize(problem->start);
  SearchBudget stopped;
  stopped.stop_flag = &stop;
  result = stoppable.Solve(stopped);
  EXPECT_EQ(result.status, SearchStatus::kStopped);
  EXPECT_GT(result.stats.expansions, 0);
  stop = false;
  result = stoppable.Solve(stopped);
  EXPECT_TRUE(result.ok()) << result.message;
  // A finished search repeats its result.
  EXPECT_EQ(stoppable.Solve({}).path, result.path);
}

TEST(MrMhaStarTest, PartialPathEndsAtBestExpandedState) {
  auto problem = MakeProblem(11, 0.3, 3, 60);
  RecordingGraph graph(problem->graph.get());
  MrMhaStar search(&graph, problem->anchor.get(), problem->PerRepresentation());
  search.Initialize(problem->start);
  SearchBudget budget;
  budget.max_expansions = 40;
  const SearchResult result = search.Solve(budget);
  ASSERT_EQ(result.status, SearchStatus::kExpansionLimit);
  search_test::ExpectPartialPathToBestExpanded(*problem, graph, result);
}

TEST(MrMhaStarTest, RejectsBadConfiguration) {
  auto problem = MakeProblem(0, 0.2, 3);
  EXPECT_THROW(MrMhaStar(problem->graph.get(), problem->anchor.get(),
                         {{problem->inadmissible[0].get(), {3}}}),
               std::invalid_argument);
  EXPECT_THROW(MrMhaStar(problem->graph.get(), problem->anchor.get(), {{nullptr, {}}}),
               std::invalid_argument);
  EXPECT_THROW(MrMhaStar(problem->graph.get(), problem->anchor.get(), {}, MrMhaStarConfig{0.9, 1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace hmp::planner
