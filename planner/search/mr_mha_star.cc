#include "planner/search/mr_mha_star.h"

#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "planner/search/search_checks.h"

namespace hmp::planner {

using internal::kClosedAnchor;
using internal::kClosedInadmissible;
using internal::SearchNode;

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

MrMhaStar::MrMhaStar(Graph* graph, Heuristic* anchor,
                     std::vector<InadmissibleHeuristic> inadmissible, MrMhaStarConfig config)
    : graph_(graph), config_(config) {
  if (graph_ == nullptr || anchor == nullptr) {
    throw std::invalid_argument("MrMhaStar: graph and anchor heuristic must not be null");
  }
  if (!(config_.w1 >= 1.0) || !(config_.w2 >= 1.0)) {
    throw std::invalid_argument(
        "MrMhaStar: w1 and w2 must be >= 1, got w1 = " + std::to_string(config_.w1) +
        ", w2 = " + std::to_string(config_.w2));
  }
  const int num_reps = graph_->NumRepresentations();
  if (num_reps < 1) throw std::invalid_argument("MrMhaStar: graph has no representation");

  // InitializeHeuristicList (Algorithm lines 1-6).
  heuristics_.push_back(anchor);
  lists_.assign(num_reps, {});
  for (std::size_t k = 0; k < inadmissible.size(); ++k) {
    const InadmissibleHeuristic& entry = inadmissible[k];
    const int queue = static_cast<int>(k) + 1;
    if (entry.heuristic == nullptr) {
      throw std::invalid_argument("MrMhaStar: inadmissible heuristic " + std::to_string(k) +
                                  " is null");
    }
    heuristics_.push_back(entry.heuristic);
    std::vector<bool> enabled(num_reps, entry.representations.empty());
    for (const RepresentationId rep : entry.representations) {
      if (rep < 0 || rep >= num_reps) {
        throw std::invalid_argument("MrMhaStar: inadmissible heuristic " + std::to_string(k) +
                                    " is enabled for representation " + std::to_string(rep) +
                                    ", outside [0, " + std::to_string(num_reps) + ")");
      }
      enabled[rep] = true;
    }
    for (int rep = 0; rep < num_reps; ++rep) {
      if (enabled[rep]) lists_[rep].push_back(queue);
    }
  }
  open_.reserve(heuristics_.size());
  for (std::size_t i = 0; i < heuristics_.size(); ++i) open_.emplace_back(nodes_.slot_positions());
}

void MrMhaStar::VisitNew(StateId id, SearchNode* node) {
  const RepresentationId rep = internal::CheckedRepresentation(*graph_, id);
  node->representation = static_cast<std::int16_t>(rep);
  node->is_goal = graph_->IsGoal(id);
  const std::vector<int>& list = lists_[rep];
  node->slot_begin = nodes_.AllocateSlots(1 + static_cast<int>(list.size()));
  nodes_.slot_h(node->slot_begin) = heuristics_[0]->Value(id);
  for (std::size_t j = 0; j < list.size(); ++j) {
    nodes_.slot_h(node->slot_begin + 1 + static_cast<int>(j)) = heuristics_[list[j]]->Value(id);
  }
  ++stats_.generated;
}

void MrMhaStar::Initialize(StateId start) {
  for (IndexedHeap& open : open_) open.Clear();
  nodes_.Reset();
  stats_ = internal::MakeStats(num_queues(), graph_->NumRepresentations());
  best_ = internal::BestState{};
  final_result_.reset();
  start_ = start;
  goal_ = kInvalidStateId;
  next_queue_ = 1;

  // Lines 23-29: the start enters the anchor and the queues of its own representation.
  bool created = false;
  SearchNode& node = nodes_.Visit(start, &created);
  VisitNew(start, &node);
  node.g = 0.0;
  if (node.is_goal) goal_ = start;
  const double h0 = nodes_.slot_h(node.slot_begin);
  open_[0].InsertOrDecrease(start, node.slot_begin, config_.w1 * h0, h0);
  ++stats_.queue_insertions[0][node.representation];
  const std::vector<int>& list = lists_[node.representation];
  for (std::size_t j = 0; j < list.size(); ++j) {
    const int slot = node.slot_begin + 1 + static_cast<int>(j);
    const double h = nodes_.slot_h(slot);
    open_[list[j]].InsertOrDecrease(start, slot, config_.w1 * h, h);
    ++stats_.queue_insertions[list[j]][node.representation];
  }
}

void MrMhaStar::Expand(StateId id, int queue) {
  SearchNode& node = nodes_[id];
  const std::vector<int>& own_list = lists_[node.representation];
  // Line 10: out of every queue of the state's heuristic list.
  open_[0].Remove(node.slot_begin);
  for (std::size_t j = 0; j < own_list.size(); ++j) {
    open_[own_list[j]].Remove(node.slot_begin + 1 + static_cast<int>(j));
  }
  node.flags |= queue == 0 ? kClosedAnchor : kClosedInadmissible;
  const double g = node.g;
  ++stats_.expansions;
  ++stats_.expansions_per_queue[queue];
  ++stats_.expansions_per_representation[node.representation];
  best_.Offer(id, nodes_.slot_h(node.slot_begin), g);

  successors_.clear();
  graph_->GetSuccessors(id, &successors_);
  for (const Successor& successor : successors_) {
    if (!internal::CheckedEdge(id, successor)) continue;
    // Lines 12-13: a state never visited starts with g = inf, bp = null.
    bool created = false;
    SearchNode& next = nodes_.Visit(successor.id, &created);  // may invalidate `node`
    if (created) VisitNew(successor.id, &next);
    // Lines 14-15, with the typo corrected.
    const double new_g = g + successor.cost;
    if (!(new_g < next.g)) continue;
    next.g = new_g;
    next.parent = id;
    next.action = successor.action_id;
    next.edge_cost = successor.cost;
    if (next.is_goal && (goal_ == kInvalidStateId || new_g < nodes_[goal_].g)) {
      goal_ = successor.id;
    }
    // Lines 16-17.
    if (next.flags & kClosedAnchor) continue;
    const double h0 = nodes_.slot_h(next.slot_begin);
    if (h0 == kInfinity) continue;  // dead end by the anchor: never worth queueing
    const double key0 = new_g + config_.w1 * h0;
    open_[0].InsertOrDecrease(successor.id, next.slot_begin, key0, h0);
    ++stats_.queue_insertions[0][next.representation];
    // Lines 18-21: only the queues of the successor's own representation.
    if (next.flags & kClosedInadmissible) continue;
    const std::vector<int>& list = lists_[next.representation];
    for (std::size_t j = 0; j < list.size(); ++j) {
      const int slot = next.slot_begin + 1 + static_cast<int>(j);
      const double h = nodes_.slot_h(slot);
      const double key = new_g + config_.w1 * h;
      if (key <= config_.w2 * key0) {
        open_[list[j]].InsertOrDecrease(successor.id, slot, key, h);
        ++stats_.queue_insertions[list[j]][next.representation];
      }
    }
  }
}

SearchResult MrMhaStar::MakeResult(SearchStatus status, std::string message, StateId end,
                                   double bound, int queue) {
  SearchResult result;
  result.status = status;
  result.message = std::move(message);
  nodes_.ExtractPath(end, &result);
  if (status == SearchStatus::kSuccess) {
    stats_.solution_cost = result.cost;
    stats_.suboptimality_bound = bound;
    stats_.terminating_queue = queue;
  }
  result.stats = stats_;
  return result;
}

SearchResult MrMhaStar::Solve(const SearchBudget& budget) {
  if (start_ == kInvalidStateId) {
    throw std::logic_error("MrMhaStar::Solve: call Initialize(start) first");
  }
  if (final_result_) return *final_result_;
  const internal::BudgetMonitor monitor(budget, stats_.expansions);
  const int n = num_queues() - 1;

  SearchStatus status;
  std::string message;
  StateId end = kInvalidStateId;
  double bound = kInfinity;
  int terminating_queue = -1;
  // Lines 30-41, one expansion per pass; next_queue_ is the for loop's i.
  while (true) {
    const double goal_g = goal_ == kInvalidStateId ? kInfinity : nodes_[goal_].g;
    if (open_[0].empty()) {
      if (goal_ != kInvalidStateId) {
        status = SearchStatus::kSuccess;
        end = goal_;
        bound = config_.w1 * config_.w2;
        terminating_queue = 0;
        message = "anchor open list exhausted with goal state " + std::to_string(goal_) +
                  " found, cost " + std::to_string(goal_g);
      } else {
        status = SearchStatus::kNoPathExists;
        message = "anchor open list exhausted after " + std::to_string(stats_.expansions) +
                  " expansions without reaching a goal";
      }
      break;
    }
    const int i = next_queue_;
    // Line 32 (an empty OPEN_i has MinKey +inf and fails it).
    const int queue =
        n > 0 && !open_[i].empty() && open_[i].MinKey() <= config_.w2 * open_[0].MinKey() ? i : 0;
    // Lines 33-34 / 38-39.
    if (goal_ != kInvalidStateId && goal_g <= open_[queue].MinKey()) {
      status = SearchStatus::kSuccess;
      end = goal_;
      bound = queue == 0 ? config_.w1 : config_.w1 * config_.w2;
      terminating_queue = queue;
      std::ostringstream out;
      out << "goal state " << goal_ << " reached with cost " << goal_g << " after "
          << stats_.expansions << " expansions; termination test of queue " << queue << " (bound "
          << bound << ")";
      message = out.str();
      break;
    }
    if (const std::optional<SearchStatus> stop = monitor.Check(stats_.expansions)) {
      status = *stop;
      message = monitor.Describe(status, stats_.expansions);
      break;
    }
    // Lines 35-36 / 40-41.
    Expand(open_[queue].Top().state, queue);
    next_queue_ = n > 0 ? i % n + 1 : 1;
  }
  if (end == kInvalidStateId) end = best_.id != kInvalidStateId ? best_.id : start_;
  stats_.seconds += monitor.ElapsedSeconds();
  SearchResult result = MakeResult(status, std::move(message), end, bound, terminating_queue);
  if (!IsResumable(status)) final_result_ = result;
  return result;
}

}  // namespace hmp::planner
