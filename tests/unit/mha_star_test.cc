#include "planner/search/mha_star.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "planner/search/random_grid_graph.h"
#include "planner/search/reference_dijkstra.h"

namespace hmp::planner {
namespace {

constexpr double kTolerance = 1e-9;

// A random grid problem with an admissible Euclidean anchor and three inadmissible heuristics:
// scaled, randomly perturbed per cell, and a scaled Manhattan distance.
struct Problem {
  std::unique_ptr<RandomGridGraph> graph;
  StateId start = kInvalidStateId;
  double optimal = 0.0;
  std::vector<double> noise;
  std::unique_ptr<FunctionHeuristic> anchor;
  std::vector<std::unique_ptr<FunctionHeuristic>> inadmissible;
  int goal_x = 0;
  int goal_y = 0;

  std::vector<Heuristic*> InadmissiblePointers() const {
    std::vector<Heuristic*> pointers;
    for (const auto& h : inadmissible) pointers.push_back(h.get());
    return pointers;
  }
};

std::unique_ptr<Problem> MakeProblem(unsigned seed, double density, int size = 40) {
  std::mt19937 rng(seed);
  RandomGridOptions options;
  options.width = options.height = size;
  options.obstacle_density = density;
  auto problem = std::make_unique<Problem>();
  problem->graph = std::make_unique<RandomGridGraph>(options, &rng);
  RandomGridGraph* graph = problem->graph.get();
  problem->start = graph->RandomFreeCell(&rng);
  const StateId goal = graph->RandomFreeCell(&rng);
  problem->goal_x = graph->X(goal);
  problem->goal_y = graph->Y(goal);
  graph->SetGoal(problem->goal_x, problem->goal_y, seed % 2);
  problem->optimal = ReferenceDijkstraCost(graph, problem->start);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  problem->noise.resize(static_cast<std::size_t>(size) * size);
  for (double& value : problem->noise) value = unit(rng);

  Problem* p = problem.get();
  p->anchor = std::make_unique<FunctionHeuristic>(
      [graph](StateId id) { return graph->EuclideanToGoal(id); });
  p->inadmissible.push_back(std::make_unique<FunctionHeuristic>(
      [graph](StateId id) { return 3.0 * graph->EuclideanToGoal(id); }));
  p->inadmissible.push_back(std::make_unique<FunctionHeuristic>(
      [graph, p](StateId id) { return graph->EuclideanToGoal(id) * (1.0 + p->noise[id]); }));
  p->inadmissible.push_back(std::make_unique<FunctionHeuristic>([graph, p](StateId id) {
    return 1.5 * (std::abs(graph->X(id) - p->goal_x) + std::abs(graph->Y(id) - p->goal_y));
  }));
  return problem;
}

class RecordingGraph final : public Graph {
 public:
  explicit RecordingGraph(Graph* inner) : inner_(inner) {}
  int NumRepresentations() const override { return inner_->NumRepresentations(); }
  RepresentationId Representation(StateId id) const override { return inner_->Representation(id); }
  void GetSuccessors(StateId id, std::vector<Successor>* successors) override {
    expanded.push_back(id);
    inner_->GetSuccessors(id, successors);
  }
  bool IsGoal(StateId id) const override { return inner_->IsGoal(id); }
  std::vector<StateId> expanded;

 private:
  Graph* inner_;
};

TEST(MhaStarTest, CompleteAndWithinBoundOnRandomGrids) {
  struct Weights {
    double w1, w2;
  };
  int solvable = 0;
  int unsolvable = 0;
  for (unsigned seed = 0; seed < 30; ++seed) {
    for (const double density : {0.2, 0.35, 0.45}) {
      auto problem = MakeProblem(seed, density);
      RandomGridGraph& graph = *problem->graph;
      for (const Weights weights : {Weights{1, 1}, Weights{2, 2}, Weights{1.5, 3}}) {
        SCOPED_TRACE(::testing::Message() << "seed " << seed << " density " << density << " w1 "
                                          << weights.w1 << " w2 " << weights.w2);
        MhaStar search(&graph, problem->anchor.get(), problem->InadmissiblePointers(),
                       MhaStarConfig{weights.w1, weights.w2});
        search.Initialize(problem->start);
        const SearchResult result = search.Solve({});
        if (std::isinf(problem->optimal)) {
          EXPECT_EQ(result.status, SearchStatus::kNoPathExists) << result.message;
          continue;
        }
        ASSERT_EQ(result.status, SearchStatus::kSuccess) << result.message;
        EXPECT_EQ(result.path.front(), problem->start);
        EXPECT_TRUE(graph.IsGoal(result.path.back()));
        EXPECT_NEAR(graph.PathCost(result.path), result.cost, kTolerance);
        EXPECT_LE(result.cost, weights.w1 * weights.w2 * problem->optimal + kTolerance);
        EXPECT_LE(result.cost, result.stats.suboptimality_bound * problem->optimal + kTolerance);
        const double expected_bound =
            result.stats.terminating_queue == 0 ? weights.w1 : weights.w1 * weights.w2;
        EXPECT_EQ(result.stats.suboptimality_bound, expected_bound);
        std::int64_t per_queue = 0;
        for (const std::int64_t count : result.stats.expansions_per_queue) per_queue += count;
        EXPECT_EQ(per_queue, result.stats.expansions);
      }
      (std::isinf(problem->optimal) ? unsolvable : solvable)++;
    }
  }
  EXPECT_GT(solvable, 20);
  EXPECT_GT(unsolvable, 5);
}

TEST(MhaStarTest, InadmissibleQueuesDoExpand) {
  auto problem = MakeProblem(4, 0.2, 60);
  ASSERT_FALSE(std::isinf(problem->optimal));
  MhaStar search(problem->graph.get(), problem->anchor.get(), problem->InadmissiblePointers(),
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
  auto problem = MakeProblem(2, 0.25);
  ASSERT_FALSE(std::isinf(problem->optimal));
  MhaStar search(problem->graph.get(), problem->anchor.get(), {}, MhaStarConfig{1.0, 5.0});
  search.Initialize(problem->start);
  const SearchResult result = search.Solve({});
  ASSERT_TRUE(result.ok());
  EXPECT_NEAR(result.cost, problem->optimal, kTolerance);
  EXPECT_EQ(result.stats.terminating_queue, 0);
}

TEST(MhaStarTest, BudgetsAndStopFlag) {
  auto problem = MakeProblem(5, 0.2, 60);
  ASSERT_FALSE(std::isinf(problem->optimal));
  MhaStar search(problem->graph.get(), problem->anchor.get(), problem->InadmissiblePointers());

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

  search.Initialize(problem->start);
  std::atomic<bool> stop{true};
  SearchBudget stopped;
  stopped.stop_flag = &stop;
  result = search.Solve(stopped);
  EXPECT_EQ(result.status, SearchStatus::kStopped);
  EXPECT_EQ(result.stats.expansions, 0);
  stop = false;
  EXPECT_TRUE(search.Solve(stopped).ok());
}

TEST(MhaStarTest, ResumedSearchEqualsUninterrupted) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto problem = MakeProblem(seed, 0.3);
    MhaStar search(problem->graph.get(), problem->anchor.get(), problem->InadmissiblePointers());
    search.Initialize(problem->start);
    const SearchResult whole = search.Solve({});

    search.Initialize(problem->start);
    SearchBudget budget;
    budget.max_expansions = 5;  // not a multiple of the 3 queues: the round robin must resume
    SearchResult piece;
    do {
      piece = search.Solve(budget);
    } while (piece.status == SearchStatus::kExpansionLimit);
    EXPECT_EQ(piece.status, whole.status);
    EXPECT_EQ(piece.path, whole.path);
    EXPECT_EQ(piece.cost, whole.cost);
    EXPECT_EQ(piece.stats.expansions, whole.stats.expansions);
    EXPECT_EQ(piece.stats.expansions_per_queue, whole.stats.expansions_per_queue);
  }
}

TEST(MhaStarTest, PartialPathEndsAtBestExpandedState) {
  auto problem = MakeProblem(11, 0.3, 60);
  RecordingGraph graph(problem->graph.get());
  MhaStar search(&graph, problem->anchor.get(), problem->InadmissiblePointers());
  search.Initialize(problem->start);
  SearchBudget budget;
  budget.max_expansions = 40;
  const SearchResult result = search.Solve(budget);
  ASSERT_EQ(result.status, SearchStatus::kExpansionLimit);
  double best_h = std::numeric_limits<double>::infinity();
  for (const StateId id : graph.expanded) {
    best_h = std::min(best_h, problem->graph->EuclideanToGoal(id));
  }
  EXPECT_EQ(result.path.front(), problem->start);
  EXPECT_EQ(problem->graph->EuclideanToGoal(result.path.back()), best_h);
  EXPECT_NEAR(problem->graph->PathCost(result.path), result.cost, kTolerance);
}

}  // namespace
}  // namespace hmp::planner
