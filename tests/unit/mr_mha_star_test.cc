#include "planner/search/mr_mha_star.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <vector>

#include "planner/search/mha_star.h"
#include "planner/search/random_grid_graph.h"
#include "planner/search/reference_dijkstra.h"

namespace hmp::planner {
namespace {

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

// A random grid split into `num_reps` vertical bands (one representation each), with an
// admissible Euclidean anchor and four inadmissible heuristics:
//   h1 = 3 * euclid (scaled), h2 = euclid * (1 + noise) (perturbed), h3 = 1.5 * manhattan,
//   h4 = 2 * euclid + noise.
struct Problem {
  std::unique_ptr<RandomGridGraph> graph;
  StateId start = kInvalidStateId;
  double optimal = 0.0;
  std::vector<double> noise;
  int goal_x = 0;
  int goal_y = 0;
  std::unique_ptr<RecordingHeuristic> anchor;
  std::vector<std::unique_ptr<RecordingHeuristic>> inadmissible;

  // Each heuristic's representations; with 4 bands band 3 has no inadmissible heuristic.
  std::vector<InadmissibleHeuristic> PerRepresentation() const {
    const int reps = graph->NumRepresentations();
    std::vector<std::vector<RepresentationId>> enabled = {{0}, {1, 2}, {2}, {1}};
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

std::unique_ptr<Problem> MakeProblem(unsigned seed, double density, int num_reps, int size = 40) {
  std::mt19937 rng(seed);
  RandomGridOptions options;
  options.width = options.height = size;
  options.obstacle_density = density;
  options.num_representations = num_reps;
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
  auto euclid = [graph](StateId id) { return graph->EuclideanToGoal(id); };
  p->anchor = std::make_unique<RecordingHeuristic>(graph, euclid);
  p->inadmissible.push_back(std::make_unique<RecordingHeuristic>(
      graph, [euclid](StateId id) { return 3.0 * euclid(id); }));
  p->inadmissible.push_back(std::make_unique<RecordingHeuristic>(
      graph, [euclid, p](StateId id) { return euclid(id) * (1.0 + p->noise[id]); }));
  p->inadmissible.push_back(std::make_unique<RecordingHeuristic>(graph, [graph, p](StateId id) {
    return 1.5 * (std::abs(graph->X(id) - p->goal_x) + std::abs(graph->Y(id) - p->goal_y));
  }));
  p->inadmissible.push_back(std::make_unique<RecordingHeuristic>(
      graph, [euclid, p](StateId id) { return 2.0 * euclid(id) + 5.0 * p->noise[id]; }));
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
  for (unsigned seed = 0; seed < 30; ++seed) {
    for (const double density : {0.2, 0.35, 0.45}) {
      for (const int reps : {3, 4}) {
        auto problem = MakeProblem(seed, density, reps);
        RandomGridGraph& graph = *problem->graph;
        for (const auto& [w1, w2] : {std::pair{1.0, 1.0}, {2.0, 2.0}, {1.5, 3.0}}) {
          SCOPED_TRACE(::testing::Message() << "seed " << seed << " density " << density << " reps "
                                            << reps << " w1 " << w1 << " w2 " << w2);
          MrMhaStar search(&graph, problem->anchor.get(), problem->PerRepresentation(),
                           MrMhaStarConfig{w1, w2});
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
          EXPECT_LE(result.cost, w1 * w2 * problem->optimal + kTolerance);
          EXPECT_LE(result.cost, result.stats.suboptimality_bound * problem->optimal + kTolerance);
          EXPECT_EQ(result.stats.suboptimality_bound,
                    result.stats.terminating_queue == 0 ? w1 : w1 * w2);
          std::int64_t per_rep = 0;
          for (const std::int64_t count : result.stats.expansions_per_representation) {
            per_rep += count;
          }
          EXPECT_EQ(per_rep, result.stats.expansions);
        }
        (std::isinf(problem->optimal) ? unsolvable : solvable)++;
      }
    }
  }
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

void ExpectSameRun(const SearchResult& a, const SearchResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.stats.expansions, b.stats.expansions);
  EXPECT_EQ(a.stats.expansions_per_queue, b.stats.expansions_per_queue);
  EXPECT_EQ(a.stats.queue_insertions, b.stats.queue_insertions);
  EXPECT_EQ(a.stats.generated, b.stats.generated);
  EXPECT_EQ(a.stats.terminating_queue, b.stats.terminating_queue);
  EXPECT_EQ(a.stats.suboptimality_bound, b.stats.suboptimality_bound);
}

// "MR-MHA* simplifies to vanilla MHA* for planning with a single representation."
TEST(MrMhaStarTest, SingleRepresentationReducesToMhaStar) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    for (const double density : {0.2, 0.4}) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " density " << density);
      auto problem = MakeProblem(seed, density, 1);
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

// Same with several representations when every heuristic is enabled for every one.
TEST(MrMhaStarTest, AllHeuristicsEverywhereReducesToMhaStar) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto problem = MakeProblem(seed, 0.3, 3);
    MrMhaStar mr(problem->graph.get(), problem->anchor.get(), problem->AllRepresentations());
    MhaStar mha(problem->graph.get(), problem->anchor.get(), problem->Pointers());
    mr.Initialize(problem->start);
    mha.Initialize(problem->start);
    ExpectSameRun(mr.Solve({}), mha.Solve({}));
  }
}

TEST(MrMhaStarTest, ResumedSearchEqualsUninterrupted) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    auto problem = MakeProblem(seed, 0.3, 3);
    MrMhaStar search(problem->graph.get(), problem->anchor.get(), problem->PerRepresentation());
    search.Initialize(problem->start);
    const SearchResult whole = search.Solve({});
    for (const std::int64_t step : {1, 3, 7}) {
      search.Initialize(problem->start);
      SearchBudget budget;
      budget.max_expansions = step;
      SearchResult piece;
      do {
        piece = search.Solve(budget);
      } while (piece.status == SearchStatus::kExpansionLimit);
      ExpectSameRun(piece, whole);
    }
  }
}

TEST(MrMhaStarTest, BudgetsAndStopFlag) {
  auto problem = MakeProblem(5, 0.2, 3, 60);
  ASSERT_FALSE(std::isinf(problem->optimal));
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
  double best_h = std::numeric_limits<double>::infinity();
  for (const StateId id : graph.expanded) {
    best_h = std::min(best_h, problem->graph->EuclideanToGoal(id));
  }
  EXPECT_EQ(result.path.front(), problem->start);
  EXPECT_EQ(problem->graph->EuclideanToGoal(result.path.back()), best_h);
  EXPECT_NEAR(problem->graph->PathCost(result.path), result.cost, kTolerance);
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
