#pragma once

// Fixtures shared by the tests of planner/search: random grid problems with a Dijkstra oracle
// and a family of heuristics, recording wrappers, and the checks every search must pass.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "planner/search/graph.h"
#include "planner/search/heuristic.h"
#include "planner/search/mr_mha_star.h"
#include "planner/search/random_grid_graph.h"
#include "planner/search/reference_dijkstra.h"
#include "planner/search/search_algorithm.h"

namespace hmp::planner::search_test {

constexpr double kTolerance = 1e-9;

// A heuristic that remembers the representations of the states it was evaluated on.
class RecordingHeuristic final : public Heuristic {
 public:
  RecordingHeuristic(const Graph* graph, std::function<double(StateId)> value)
      : graph_(graph), value_(std::move(value)) {}
  double Value(StateId id) override {
    representations.insert(graph_->Representation(id));
    return value_(id);
  }
  std::set<RepresentationId> representations;

 private:
  const Graph* graph_;
  std::function<double(StateId)> value_;
};

// Records the states whose successors were asked for, i.e. the expanded states.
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

struct GridOptions {
  int size = 40;
  int num_representations = 1;  // vertical bands
  int num_inadmissible = 4;     // the first 1..4 of h1..h4 below
};

// A random grid with start, goal region (radius seed % 2), the optimal cost by the Dijkstra
// oracle, an admissible Euclidean anchor and up to four inadmissible heuristics:
//   h1 = 3 * euclid (scaled), h2 = euclid * (1 + noise) (perturbed), h3 = 1.5 * manhattan,
//   h4 = 2 * euclid + 5 * noise.
struct GridProblem {
  std::unique_ptr<RandomGridGraph> graph;
  StateId start = kInvalidStateId;
  double optimal = 0.0;
  std::vector<double> noise;  // per cell, uniform in [0, 1)
  int goal_x = 0;
  int goal_y = 0;
  std::unique_ptr<RecordingHeuristic> anchor;
  std::vector<std::unique_ptr<RecordingHeuristic>> inadmissible;

  bool solvable() const { return !std::isinf(optimal); }

  // Per-representation lists: h1 {0}, h2 {1, 2}, h3 {2}, h4 {1}, ids beyond the graph's dropped
  // (an emptied list becomes {0}); with 4 bands band 3 has no inadmissible heuristic.
  std::vector<InadmissibleHeuristic> PerRepresentation() const {
    const int reps = graph->NumRepresentations();
    const std::vector<std::vector<RepresentationId>> enabled = {{0}, {1, 2}, {2}, {1}};
    std::vector<InadmissibleHeuristic> list;
    for (std::size_t i = 0; i < inadmissible.size(); ++i) {
      std::vector<RepresentationId> representations;
      for (const RepresentationId rep : enabled[i]) {
        if (rep < reps) representations.push_back(rep);
      }
      if (representations.empty()) representations.push_back(0);
      list.push_back({inadmissible[i].get(), representations});
    }
    return list;
  }
  // Every heuristic for every representation, by the empty list.
  std::vector<InadmissibleHeuristic> AllRepresentations() const {
    std::vector<InadmissibleHeuristic> list;
    for (const auto& h : inadmissible) list.push_back({h.get(), {}});
    return list;
  }
  std::vector<Heuristic*> Pointers() const {
    std::vector<Heuristic*> pointers;
    for (const auto& h : inadmissible) pointers.push_back(h.get());
    return pointers;
  }
};

inline std::unique_ptr<GridProblem> MakeGridProblem(unsigned seed, double density,
                                                    const GridOptions& grid = {}) {
  std::mt19937 rng(seed);
  RandomGridOptions options;
  options.width = options.height = grid.size;
  options.obstacle_density = density;
  options.num_representations = grid.num_representations;
  auto problem = std::make_unique<GridProblem>();
  problem->graph = std::make_unique<RandomGridGraph>(options, &rng);
  RandomGridGraph* graph = problem->graph.get();
  problem->start = graph->RandomFreeCell(&rng);
  const StateId goal = graph->RandomFreeCell(&rng);
  problem->goal_x = graph->X(goal);
  problem->goal_y = graph->Y(goal);
  graph->SetGoal(problem->goal_x, problem->goal_y, seed % 2);
  problem->optimal = ReferenceDijkstraCost(graph, problem->start);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  problem->noise.resize(static_cast<std::size_t>(grid.size) * grid.size);
  for (double& value : problem->noise) value = unit(rng);

  GridProblem* p = problem.get();
  auto euclid = [graph](StateId id) { return graph->EuclideanToGoal(id); };
  const std::vector<std::function<double(StateId)>> all = {
      [euclid](StateId id) { return 3.0 * euclid(id); },
      [euclid, p](StateId id) { return euclid(id) * (1.0 + p->noise[id]); },
      [graph, p](StateId id) {
        return 1.5 * (std::abs(graph->X(id) - p->goal_x) + std::abs(graph->Y(id) - p->goal_y));
      },
      [euclid, p](StateId id) { return 2.0 * euclid(id) + 5.0 * p->noise[id]; },
  };
  p->anchor = std::make_unique<RecordingHeuristic>(graph, euclid);
  for (int i = 0; i < grid.num_inadmissible; ++i) {
    p->inadmissible.push_back(std::make_unique<RecordingHeuristic>(graph, all.at(i)));
  }
  return problem;
}

// Calls run(seed, density) for the 90 grids of the completeness tests (30 seeds x 3 densities).
template <typename Run>
void ForEachOracleGrid(Run run) {
  for (unsigned seed = 0; seed < 30; ++seed) {
    for (const double density : {0.2, 0.35, 0.45}) run(seed, density);
  }
}

// Checks `result` against the oracle: kNoPathExists iff no path exists, else a start-to-goal
// chain of graph edges whose reported cost is exact and within `bound` times the optimum (and
// within the reported bound). Returns whether the result is a checked solution.
inline bool ExpectAgreesWithOracle(const GridProblem& problem, const SearchResult& result,
                                   double bound) {
  if (!problem.solvable()) {
    EXPECT_EQ(result.status, SearchStatus::kNoPathExists) << result.message;
    return false;
  }
  EXPECT_EQ(result.status, SearchStatus::kSuccess) << result.message;
  if (result.status != SearchStatus::kSuccess) return false;
  EXPECT_EQ(result.path.front(), problem.start);
  EXPECT_TRUE(problem.graph->IsGoal(result.path.back()));
  EXPECT_EQ(result.actions.size(), result.path.size() - 1);
  EXPECT_NEAR(problem.graph->PathCost(result.path), result.cost, kTolerance);
  EXPECT_GE(result.cost, problem.optimal - kTolerance);
  EXPECT_LE(result.cost, bound * problem.optimal + kTolerance);
  EXPECT_LE(result.cost, result.stats.suboptimality_bound * problem.optimal + kTolerance);
  return true;
}

// The partial path of a budget stop: from the start to the expanded state (as recorded by
// `graph`) with the lowest anchor (Euclidean) heuristic, with its exact cost.
inline void ExpectPartialPathToBestExpanded(const GridProblem& problem, const RecordingGraph& graph,
                                            const SearchResult& result) {
  double best_h = std::numeric_limits<double>::infinity();
  for (const StateId id : graph.expanded) {
    best_h = std::min(best_h, problem.graph->EuclideanToGoal(id));
  }
  ASSERT_FALSE(result.path.empty());
  EXPECT_EQ(result.path.front(), problem.start);
  EXPECT_EQ(problem.graph->EuclideanToGoal(result.path.back()), best_h);
  EXPECT_NE(std::find(graph.expanded.begin(), graph.expanded.end(), result.path.back()),
            graph.expanded.end());
  EXPECT_NEAR(problem.graph->PathCost(result.path), result.cost, kTolerance);
}

// Initializes `search` at `start` and solves with max_expansions = `step` per call until the
// status is not kExpansionLimit; returns the last result and counts the calls in *calls.
inline SearchResult SolveInPieces(SearchAlgorithm* search, StateId start, std::int64_t step,
                                  int* calls = nullptr) {
  search->Initialize(start);
  SearchBudget budget;
  budget.max_expansions = step;
  SearchResult piece;
  int count = 0;
  do {
    piece = search->Solve(budget);
    ++count;
  } while (piece.status == SearchStatus::kExpansionLimit);
  if (calls != nullptr) *calls = count;
  return piece;
}

// Two runs that expanded the same states in the same order and returned the same solution.
inline void ExpectSameRun(const SearchResult& a, const SearchResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.stats.expansions, b.stats.expansions);
  EXPECT_EQ(a.stats.expansions_per_queue, b.stats.expansions_per_queue);
  EXPECT_EQ(a.stats.expansions_per_representation, b.stats.expansions_per_representation);
  EXPECT_EQ(a.stats.queue_insertions, b.stats.queue_insertions);
  EXPECT_EQ(a.stats.generated, b.stats.generated);
  EXPECT_EQ(a.stats.terminating_queue, b.stats.terminating_queue);
  EXPECT_EQ(a.stats.suboptimality_bound, b.stats.suboptimality_bound);
}

// Initializes `search` at `start`; a raised stop flag stops it before any expansion, and the same
// search continues to success once the flag is lowered. Returns that result.
inline SearchResult ExpectStopFlagPausesAndResumes(SearchAlgorithm* search, StateId start) {
  search->Initialize(start);
  std::atomic<bool> stop{true};
  SearchBudget stopped;
  stopped.stop_flag = &stop;
  SearchResult result = search->Solve(stopped);
  EXPECT_EQ(result.status, SearchStatus::kStopped);
  EXPECT_EQ(result.stats.expansions, 0);
  stop = false;
  result = search->Solve(stopped);
  EXPECT_TRUE(result.ok()) << result.message;
  return result;
}

// A run recorded from an earlier implementation, to show that a refactoring expands the same.
struct RecordedRun {
  unsigned seed;
  std::int64_t expansions;
  std::int64_t generated;
  double cost;
  int terminating_queue;
  std::vector<std::int64_t> expansions_per_queue;
};

inline void ExpectMatchesRecordedRun(const SearchResult& result, const RecordedRun& recorded) {
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.stats.expansions, recorded.expansions);
  EXPECT_EQ(result.stats.generated, recorded.generated);
  EXPECT_EQ(result.cost, recorded.cost);
  EXPECT_EQ(result.stats.terminating_queue, recorded.terminating_queue);
  EXPECT_EQ(result.stats.expansions_per_queue, recorded.expansions_per_queue);
}

}  // namespace hmp::planner::search_test
