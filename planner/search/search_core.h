#pragma once

// The part every search here shares, so that each search's own file holds only its queues and
// its expansion rule: the node table and open lists, first-sight bookkeeping of states,
// expansion statistics, the resumable Solve() loop with its budget checks, and the result (the
// solution, or the partial path to the best state) with its final statistics.

#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/search/graph.h"
#include "planner/search/indexed_heap.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/search_checks.h"
#include "planner/search/search_node_table.h"

namespace hmp::planner::internal {

// How a Solve() call ended.
struct Termination {
  SearchStatus status = SearchStatus::kNoPathExists;
  std::string message;
  // The state the returned path ends at; kInvalidStateId for the best state so far.
  StateId end = kInvalidStateId;
  double bound = std::numeric_limits<double>::infinity();  // suboptimality bound, on kSuccess
  int queue = -1;                                          // terminating queue, on kSuccess
};

// Records `parent` --edge--> node as the node's best path so far, with cost-to-come `g`.
inline void SetParent(SearchNode* node, StateId parent, const Successor& edge, double g) {
  node->g = g;
  node->parent = parent;
  node->action = edge.action_id;
  node->edge_cost = edge.cost;
}

class SearchCore {
 public:
  // `name` prefixes error messages ("WeightedAStar::Solve: ..."). Nothing is dereferenced here,
  // so the owner can check its arguments afterwards.
  SearchCore(Graph* graph, const char* name) : graph_(graph), name_(name) {}
  SearchCore(const SearchCore&) = delete;
  SearchCore& operator=(const SearchCore&) = delete;

  // Creates the open lists, queue 0 first; call once, from the owner's constructor.
  void CreateQueues(int num_queues) {
    open_.reserve(num_queues);
    for (int i = 0; i < num_queues; ++i) open_.emplace_back(nodes_.slot_positions());
  }

  Graph* graph() const { return graph_; }
  SearchNodeTable& nodes() { return nodes_; }
  IndexedHeap& open(int queue) { return open_[queue]; }
  int num_queues() const { return static_cast<int>(open_.size()); }
  const SearchStats& stats() const { return stats_; }

  // Forgets the previous search and returns the node of `start` with g = 0, visited as below.
  // The caller queues it.
  template <typename AllocateSlots>
  SearchNode& Reset(StateId start, AllocateSlots&& allocate_slots) {
    for (IndexedHeap& open : open_) open.Clear();  // before the table drops its positions
    nodes_.Reset();
    stats_ = MakeStats(num_queues(), graph_->NumRepresentations());
    best_ = BestState{};
    final_result_.reset();
    start_ = start;
    SearchNode& node = Visit(start, allocate_slots);
    node.g = 0.0;
    return node;
  }

  // The node of `id`. On first sight fills in the representation and the goal flag, then
  // slot_begin = allocate_slots(id, representation), which allocates the state's slots and
  // stores their heuristic values. Invalidates references to other nodes.
  template <typename AllocateSlots>
  SearchNode& Visit(StateId id, AllocateSlots&& allocate_slots) {
    bool created = false;
    SearchNode& node = nodes_.Visit(id, &created);
    if (created) {
      const RepresentationId rep = CheckedRepresentation(*graph_, id);
      node.representation = static_cast<std::int16_t>(rep);
      node.is_goal = graph_->IsGoal(id);
      node.slot_begin = allocate_slots(id, rep);
      ++stats_.generated;
    }
    return node;
  }

  // Inserts `id` into `queue` (or lowers its key there) through `slot`, and counts it.
  void Queue(int queue, StateId id, const SearchNode& node, int slot, double key, double h) {
    open_[queue].InsertOrDecrease(id, slot, key, h);
    ++stats_.queue_insertions[queue][node.representation];
  }

  // Expands `id` for `queue`: sets `closed_flag`, counts the expansion, offers the state as the
  // partial-path target (by its slot-0 heuristic), then calls relax(successor, node, g) for every
  // successor over a finite, checked edge, with the successor's node visited as above and `g`
  // the expanded state's. The caller removes the state from its queues.
  template <typename AllocateSlots, typename Relax>
  void Expand(StateId id, int queue, std::uint8_t closed_flag, AllocateSlots&& allocate_slots,
              Relax&& relax) {
    SearchNode& node = nodes_[id];
    node.flags |= closed_flag;
    const double g = node.g;
    ++stats_.expansions;
    ++stats_.expansions_per_queue[queue];
    ++stats_.expansions_per_representation[node.representation];
    best_.Offer(id, nodes_.slot_h(node.slot_begin), g);

    successors_.clear();
    graph_->GetSuccessors(id, &successors_);
    for (const Successor& successor : successors_) {
      if (!CheckedEdge(id, successor)) continue;
      relax(successor, Visit(successor.id, allocate_slots), g);
    }
  }

  // The body of SearchAlgorithm::Solve(). Each pass calls test(), which returns a Termination
  // to end the search (kSuccess or kNoPathExists) or nullopt; then checks the budget; then
  // calls expand() for one expansion. Throws std::logic_error before any Reset().
  template <typename Test, typename ExpandOne>
  SearchResult Solve(const SearchBudget& budget, Test&& test, ExpandOne&& expand) {
    if (start_ == kInvalidStateId) {
      throw std::logic_error(std::string(name_) + "::Solve: call Initialize(start) first");
    }
    if (final_result_) return *final_result_;
    const BudgetMonitor monitor(budget, stats_.expansions);
    std::optional<Termination> done;
    while (!(done = test())) {
      if (const std::optional<SearchStatus> stop = monitor.Check(stats_.expansions)) {
        done = Termination{*stop, monitor.Describe(*stop, stats_.expansions)};
        break;
      }
      expand();
    }
    return Finish(std::move(*done), monitor.ElapsedSeconds());
  }

 private:
  // Builds the result (remembered if final), adding `seconds` to the statistics.
  SearchResult Finish(Termination termination, double seconds);

  Graph* graph_;  // not owned
  const char* name_;
  SearchNodeTable nodes_;
  std::vector<IndexedHeap> open_;      // [0] anchor; handles are slots of nodes_
  std::vector<Successor> successors_;  // reused across expansions
  SearchStats stats_;
  BestState best_;
  StateId start_ = kInvalidStateId;
  std::optional<SearchResult> final_result_;  // set once the search terminated
};

}  // namespace hmp::planner::internal
