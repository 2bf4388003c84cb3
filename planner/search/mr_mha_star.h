#pragma once

// MR-MHA* (MultiRep-MultiHeuristic A*), the paper's Section "MR-MHA*", Algorithm "MR-MHA*":
// shared MHA* over a graph whose states belong to different representations (biped, crawl,
// ladder, ...), each with its own subset of the inadmissible heuristics.
//
// Map to the paper's Algorithm (lines numbered as the paper cites them, "end" lines not counted):
//   1-6   InitializeHeuristicList   -> constructor: lists_[d] = queues i >= 1 whose heuristic is
//                                      enabled for representation d; the anchor h0 (queue 0)
//                                      is in every list.
//   7-8   key(s, i) = g + w1 * h_i  -> Expand() and Initialize(); h_i cached per state.
//   10    remove s from OPEN_i for all i in heuristic_list[s->dim]
//                                   -> Expand(), the loop over the state's slots.
//   11-15 relax each successor      -> Expand(). The paper's line 15 reads g(s) = g(s') + c;
//                                      implemented is the intended g(s') = g(s) + c, bp(s') = s.
//   16-17 not closed in anchor -> insert/update OPEN_0 with key(s', 0)
//   18-21 not closed in any inadmissible search -> for i in heuristic_list[s'->dim] (line 19:
//                                      only the queues of the successor's OWN representation)
//                                      insert/update OPEN_i if key(s', i) <= w2 * key(s', 0).
//   23-29 start: g = 0, into OPEN_0 and the queues of its representation -> Initialize().
//   30-41 while OPEN_0 not empty, for i = 1..n round robin: OPEN_i if its MinKey() <=
//         w2 * OPEN_0.MinKey() (termination test g(goal) <= OPEN_i.MinKey()), else the anchor
//         (termination test g(goal) <= OPEN_0.MinKey()) -> Solve(). The round-robin position
//         survives a budget stop, so Solve() resumes on the same i.
//
// Differences the paper leaves open, decided here:
//   - The goal is a predicate (Graph::IsGoal). g(goal) is the lowest g of any generated goal
//     state, checked whenever a successor's g improves.
//   - An empty OPEN_i fails the MinKey test (its MinKey is +inf), so the anchor expands.
//   - With no inadmissible heuristic at all the loop expands from the anchor only (weighted A*).
//   - States with h0 = +inf are never queued. If OPEN_0 empties after a goal was generated the
//     search succeeds with bound w1 * w2.
//   - Bound reported: w1 if the anchor's termination test fired, else w1 * w2 (as SMHA*).
// With one representation (or every heuristic enabled for every representation) this is SMHA*
// and expands the same states in the same order as MhaStar, which is implemented that way.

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

struct MrMhaStarConfig {
  double w1 = 2.0;  // >= 1, inflates every heuristic in the keys
  double w2 = 2.0;  // >= 1, how far an inadmissible queue may run ahead of the anchor
};

// One inadmissible heuristic h_i and the representations it is enabled for.
struct InadmissibleHeuristic {
  Heuristic* heuristic = nullptr;  // not owned
  // Representation ids in [0, NumRepresentations()); empty means enabled for all.
  std::vector<RepresentationId> representations;
};

class MrMhaStar final : public SearchAlgorithm {
 public:
  // Queue i (1-based) belongs to inadmissible[i - 1]. Pointers are not owned and must outlive
  // the search; `anchor` must be consistent for the bound to hold. Throws std::invalid_argument
  // for null pointers, weights below 1 or representation ids outside the graph's range.
  MrMhaStar(Graph* graph, Heuristic* anchor, std::vector<InadmissibleHeuristic> inadmissible,
            MrMhaStarConfig config = {});

  void Initialize(StateId start) override;
  SearchResult Solve(const SearchBudget& budget) override;
  const SearchStats& stats() const override { return core_.stats(); }

  int num_queues() const { return static_cast<int>(heuristics_.size()); }
  // heuristic_list[d].inadm of the paper: the inadmissible queues enabled for `representation`.
  const std::vector<int>& heuristic_list(RepresentationId representation) const {
    return lists_[representation];
  }

 private:
  // Allocates the slots of a state seen for the first time and stores their heuristic values;
  // returns the first.
  int AllocateSlots(StateId id, RepresentationId representation);
  void Expand(StateId id, int queue);

  std::vector<Heuristic*> heuristics_;   // [0] anchor h0, [i] inadmissible h_i
  std::vector<std::vector<int>> lists_;  // [representation] -> queues i >= 1, ascending
  MrMhaStarConfig config_;

  // Slots per state: 1 + lists_[rep].size(); slot 0 is the anchor, slot 1 + j is queue
  // lists_[rep][j]. States hold no slot for the queues of other representations.
  internal::SearchCore core_;
  StateId goal_ = kInvalidStateId;  // generated goal state with the lowest g
  int next_queue_ = 1;              // round-robin i, kept across Solve() calls
};

}  // namespace hmp::planner
