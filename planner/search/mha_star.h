#pragma once

// Shared Multi-Heuristic A* (SMHA*, Aine et al., "Multi-Heuristic A*", IJRR 2016): one anchor
// search with a consistent heuristic h0 and n inadmissible searches that share g values and
// back pointers. Every queue orders by key(s, i) = g(s) + w1 * h_i(s); the inadmissible queues
// are served round robin while their minimum key is within w2 of the anchor's, otherwise the
// anchor expands. A state is expanded at most once by the anchor and at most once by all
// inadmissible searches together. The solution costs at most w1 * w2 times the optimum (w1 when
// the anchor's termination test fired), which is the bound reported in the statistics.
//
// The paper calls this variant simply MHA*. MrMhaStar generalizes it to several
// representations; with one representation the two expand the same states in the same order.

#include <optional>
#include <string>
#include <vector>

#include "planner/search/graph.h"
#include "planner/search/heuristic.h"
#include "planner/search/indexed_heap.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/search_node_table.h"

namespace hmp::planner {

struct MhaStarConfig {
  double w1 = 2.0;  // >= 1, inflates every heuristic in the keys
  double w2 = 2.0;  // >= 1, how far an inadmissible queue may run ahead of the anchor
};

class MhaStar final : public SearchAlgorithm {
 public:
  // Pointers are not owned and must outlive the search; `anchor` must be consistent for the
  // bound to hold. `inadmissible` may be empty (then this is weighted A* with w1). Throws
  // std::invalid_argument for null pointers or weights below 1.
  MhaStar(Graph* graph, Heuristic* anchor, std::vector<Heuristic*> inadmissible,
          MhaStarConfig config = {});

  void Initialize(StateId start) override;
  SearchResult Solve(const SearchBudget& budget) override;
  const SearchStats& stats() const override { return stats_; }

  int num_queues() const { return static_cast<int>(heuristics_.size()); }

 private:
  void VisitNew(StateId id, internal::SearchNode* node);
  void Expand(StateId id, int queue);
  SearchResult MakeResult(SearchStatus status, std::string message, StateId end, double bound,
                          int queue);

  Graph* graph_;
  std::vector<Heuristic*> heuristics_;  // [0] anchor, [i] inadmissible i
  MhaStarConfig config_;

  internal::SearchNodeTable nodes_;  // n + 1 slots per state, slot i for queue i
  std::vector<IndexedHeap> open_;    // [0] anchor
  std::vector<Successor> successors_;
  SearchStats stats_;
  internal::BestState best_;
  StateId start_ = kInvalidStateId;
  StateId goal_ = kInvalidStateId;  // goal state with the lowest g generated so far
  int next_queue_ = 1;              // round-robin position, kept across Solve() calls
  std::optional<SearchResult> final_result_;
};

}  // namespace hmp::planner
