#include "planner/search/mha_star.h"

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

MhaStar::MhaStar(Graph* graph, Heuristic* anchor, std::vector<Heuristic*> inadmissible,
                 MhaStarConfig config)
    : graph_(graph), config_(config) {
  if (graph_ == nullptr || anchor == nullptr) {
    throw std::invalid_argument("MhaStar: graph and anchor heuristic must not be null");
  }
  if (!(config_.w1 >= 1.0) || !(config_.w2 >= 1.0)) {
    throw std::invalid_argument(
        "MhaStar: w1 and w2 must be >= 1, got w1 = " + std::to_string(config_.w1) +
        ", w2 = " + std::to_string(config_.w2));
  }
  heuristics_.push_back(anchor);
  for (std::size_t i = 0; i < inadmissible.size(); ++i) {
    if (inadmissible[i] == nullptr) {
      throw std::invalid_argument("MhaStar: inadmissible heuristic " + std::to_string(i) +
                                  " is null");
    }
    heuristics_.push_back(inadmissible[i]);
  }
  open_.reserve(heuristics_.size());
  for (std::size_t i = 0; i < heuristics_.size(); ++i) open_.emplace_back(nodes_.slot_positions());
}

void MhaStar::VisitNew(StateId id, SearchNode* node) {
  node->representation = static_cast<std::int16_t>(internal::CheckedRepresentation(*graph_, id));
  node->is_goal = graph_->IsGoal(id);
  node->slot_begin = nodes_.AllocateSlots(num_queues());
  for (int i = 0; i < num_queues(); ++i) {
    nodes_.slot_h(node->slot_begin + i) = heuristics_[i]->Value(id);
  }
  ++stats_.generated;
}

void MhaStar::Initialize(StateId start) {
  for (IndexedHeap& open : open_) open.Clear();
  nodes_.Reset();
  stats_ = internal::MakeStats(num_queues(), graph_->NumRepresentations());
  best_ = internal::BestState{};
  final_result_.reset();
  start_ = start;
  goal_ = kInvalidStateId;
  next_queue_ = 1;

  bool created = false;
  SearchNode& node = nodes_.Visit(start, &created);
  VisitNew(start, &node);
  node.g = 0.0;
  if (node.is_goal) goal_ = start;
  for (int i = 0; i < num_queues(); ++i) {
    const double h = nodes_.slot_h(node.slot_begin + i);
    open_[i].InsertOrDecrease(start, node.slot_begin + i, config_.w1 * h, h);
    ++stats_.queue_insertions[i][node.representation];
  }
}

void MhaStar::Expand(StateId id, int queue) {
  SearchNode& node = nodes_[id];
  for (int i = 0; i < num_queues(); ++i) open_[i].Remove(node.slot_begin + i);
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
    bool created = false;
    SearchNode& next = nodes_.Visit(successor.id, &created);  // may invalidate `node`
    if (created) VisitNew(successor.id, &next);
    const double new_g = g + successor.cost;
    if (!(new_g < next.g)) continue;
    next.g = new_g;
    next.parent = id;
    next.action = successor.action_id;
    next.edge_cost = successor.cost;
    if (next.is_goal && (goal_ == kInvalidStateId || new_g < nodes_[goal_].g)) {
      goal_ = successor.id;
    }
    if (next.flags & kClosedAnchor) continue;
    const double h0 = nodes_.slot_h(next.slot_begin);
    if (h0 == kInfinity) continue;  // dead end by the anchor: never worth queueing
    const double key0 = new_g + config_.w1 * h0;
    open_[0].InsertOrDecrease(successor.id, next.slot_begin, key0, h0);
    ++stats_.queue_insertions[0][next.representation];
    if (next.flags & kClosedInadmissible) continue;
    for (int i = 1; i < num_queues(); ++i) {
      const double h = nodes_.slot_h(next.slot_begin + i);
      const double key = new_g + config_.w1 * h;
      if (key <= config_.w2 * key0) {
        open_[i].InsertOrDecrease(successor.id, next.slot_begin + i, key, h);
        ++stats_.queue_insertions[i][next.representation];
      }
    }
  }
}

SearchResult MhaStar::MakeResult(SearchStatus status, std::string message, StateId end,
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

SearchResult MhaStar::Solve(const SearchBudget& budget) {
  if (start_ == kInvalidStateId) {
    throw std::logic_error("MhaStar::Solve: call Initialize(start) first");
  }
  if (final_result_) return *final_result_;
  const internal::BudgetMonitor monitor(budget, stats_.expansions);
  const int n = num_queues() - 1;

  SearchStatus status;
  std::string message;
  StateId end = kInvalidStateId;
  double bound = kInfinity;
  int terminating_queue = -1;
  while (true) {
    const double goal_g = goal_ == kInvalidStateId ? kInfinity : nodes_[goal_].g;
    if (open_[0].empty()) {
      if (goal_ != kInvalidStateId) {
        // Everything reachable was expanded; the bound of the inadmissible test still holds.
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
    const int queue =
        n > 0 && !open_[i].empty() && open_[i].MinKey() <= config_.w2 * open_[0].MinKey() ? i : 0;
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
