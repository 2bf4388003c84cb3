#pragma once

// Per-search bookkeeping of the states a search has touched: g, back pointer, closed flags, and a
// block of "slots" (one per queue the state can be in) holding that queue's cached heuristic
// value and the state's position in that queue's heap. Indexed directly by StateId, so a lookup
// is one array access. Reset() is O(1) (a generation counter marks stale entries), which keeps
// repeated short searches (interleaved planning, adaptive iterations) cheap on large id spaces.

#include <cstdint>
#include <limits>
#include <vector>

#include "planner/search/graph.h"
#include "planner/search/indexed_heap.h"
#include "planner/search/search_algorithm.h"

namespace hmp::planner::internal {

struct SearchNode {
  double g;
  double edge_cost;  // cost of the edge parent -> this, so the path cost is exact
  StateId parent;
  int action;
  int slot_begin;
  std::uint32_t generation;
  std::int16_t representation;
  std::uint8_t flags;
  bool is_goal;
};

constexpr std::uint8_t kClosedAnchor = 1;        // weighted A*: closed
constexpr std::uint8_t kClosedInadmissible = 2;  // expanded by some inadmissible queue

class SearchNodeTable {
 public:
  void Reset();

  bool Contains(StateId id) const {
    return id >= 0 && id < static_cast<StateId>(nodes_.size()) &&
           nodes_[id].generation == generation_;
  }

  // Requires Contains(id). References are invalidated by Visit() of a new id.
  SearchNode& operator[](StateId id) { return nodes_[id]; }
  const SearchNode& operator[](StateId id) const { return nodes_[id]; }

  // Returns the node of `id`, creating it (g = inf, no parent, no flags, no slots) if this
  // search has not seen it; *created tells which.
  SearchNode& Visit(StateId id, bool* created);

  // Appends `count` slots with h = 0 and not queued; returns the index of the first.
  int AllocateSlots(int count) {
    const int begin = static_cast<int>(slot_h_.size());
    slot_h_.resize(begin + count, 0.0);
    slot_positions_.resize(begin + count, IndexedHeap::kNotInHeap);
    return begin;
  }
  double& slot_h(int slot) { return slot_h_[slot]; }
  std::vector<int>* slot_positions() { return &slot_positions_; }

  // Follows back pointers from `end` and writes the path start..end, its actions and the exact
  // sum of its edge costs into `result`.
  void ExtractPath(StateId end, SearchResult* result) const;

 private:
  std::vector<SearchNode> nodes_;
  std::uint32_t generation_ = 1;
  std::vector<double> slot_h_;
  std::vector<int> slot_positions_;
};

// The partial-solution target: lowest anchor heuristic among expanded states, ties by lower g.
struct BestState {
  StateId id = kInvalidStateId;
  double h = std::numeric_limits<double>::infinity();
  double g = std::numeric_limits<double>::infinity();

  void Offer(StateId candidate, double candidate_h, double candidate_g) {
    if (id == kInvalidStateId || candidate_h < h || (candidate_h == h && candidate_g < g)) {
      id = candidate;
      h = candidate_h;
      g = candidate_g;
    }
  }
};

// Statistics arrays sized for `num_queues` queues and `num_representations` representations.
SearchStats MakeStats(int num_queues, int num_representations);

}  // namespace hmp::planner::internal
