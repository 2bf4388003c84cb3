#pragma once

// Weighted A*: OPEN ordered by f = g + w * h, no re-expansions. With a consistent h the solution
// costs at most w times the optimum (Likhachev et al., ARA*), which is the bound reported.

#include <optional>
#include <string>
#include <vector>

#include "planner/search/graph.h"
#include "planner/search/heuristic.h"
#include "planner/search/indexed_heap.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/search_core.h"
#include "planner/search/search_node_table.h"

namespace hmp::planner {

struct WeightedAStarConfig {
  double weight = 1.0;  // w >= 1; 1 is A*, and with ZeroHeuristic Dijkstra
};

class WeightedAStar final : public SearchAlgorithm {
 public:
  // `graph` and `heuristic` are not owned and must outlive the search. Throws
  // std::invalid_argument for null pointers or weight < 1.
  WeightedAStar(Graph* graph, Heuristic* heuristic, WeightedAStarConfig config = {});

  void Initialize(StateId start) override;
  SearchResult Solve(const SearchBudget& budget) override;
  const SearchStats& stats() const override { return core_.stats(); }

 private:
  // Allocates the one slot of a state seen for the first time and stores its h; returns it.
  int AllocateSlots(StateId id, RepresentationId representation);
  void Expand(StateId id);

  Heuristic* heuristic_;
  WeightedAStarConfig config_;
  internal::SearchCore core_;  // one queue
};

}  // namespace hmp::planner
