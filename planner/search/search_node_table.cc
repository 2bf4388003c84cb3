#include "planner/search/search_node_table.h"

#include <algorithm>

namespace hmp::planner::internal {

void SearchNodeTable::Reset() {
  ++generation_;
  if (generation_ == 0) {
    // Wrapped around after 2^32 searches: stale entries could look current, so wipe them.
    for (SearchNode& node : nodes_) node.generation = 0;
    generation_ = 1;
  }
  slot_h_.clear();
  slot_positions_.clear();
}

SearchNode& SearchNodeTable::Visit(StateId id, bool* created) {
  if (id >= static_cast<StateId>(nodes_.size())) {
    // Geometric growth; new entries get generation 0, which is never current.
    nodes_.resize(std::max<std::size_t>(static_cast<std::size_t>(id) + 1, 2 * nodes_.size()),
                  SearchNode{});
  }
  SearchNode& node = nodes_[id];
  *created = node.generation != generation_;
  if (*created) {
    node = SearchNode{std::numeric_limits<double>::infinity(),
                      0.0,
                      kInvalidStateId,
                      -1,
                      -1,
                      generation_,
                      0,
                      0,
                      false};
  }
  return node;
}

void SearchNodeTable::ExtractPath(StateId end, SearchResult* result) const {
  result->path.clear();
  result->actions.clear();
  result->cost = 0.0;
  for (StateId id = end; id != kInvalidStateId; id = nodes_[id].parent) {
    result->path.push_back(id);
    if (nodes_[id].parent != kInvalidStateId) {
      result->actions.push_back(nodes_[id].action);
    }
  }
  std::reverse(result->path.begin(), result->path.end());
  std::reverse(result->actions.begin(), result->actions.end());
  // Summed from the start, in the order g was accumulated.
  for (std::size_t k = 1; k < result->path.size(); ++k) {
    result->cost += nodes_[result->path[k]].edge_cost;
  }
}

SearchStats MakeStats(int num_queues, int num_representations) {
  SearchStats stats;
  stats.expansions_per_representation.assign(num_representations, 0);
  stats.expansions_per_queue.assign(num_queues, 0);
  stats.queue_insertions.assign(num_queues, std::vector<std::int64_t>(num_representations, 0));
  return stats;
}

}  // namespace hmp::planner::internal
