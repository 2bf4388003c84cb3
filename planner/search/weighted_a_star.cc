#include "planner/search/weighted_a_star.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "planner/search/search_checks.h"

namespace hmp::planner {

using internal::kClosedAnchor;
using internal::SearchNode;

WeightedAStar::WeightedAStar(Graph* graph, Heuristic* heuristic, WeightedAStarConfig config)
    : graph_(graph), heuristic_(heuristic), config_(config), open_(nodes_.slot_positions()) {
  if (graph_ == nullptr || heuristic_ == nullptr) {
    throw std::invalid_argument("WeightedAStar: graph and heuristic must not be null");
  }
  if (!(config_.weight >= 1.0)) {
    throw std::invalid_argument("WeightedAStar: weight must be >= 1, got " +
                                std::to_string(config_.weight));
  }
}

void WeightedAStar::VisitNew(StateId id, SearchNode* node) {
  node->representation = static_cast<std::int16_t>(internal::CheckedRepresentation(*graph_, id));
  node->is_goal = graph_->IsGoal(id);
  node->slot_begin = nodes_.AllocateSlots(1);
  nodes_.slot_h(node->slot_begin) = heuristic_->Value(id);
  ++stats_.generated;
}

void WeightedAStar::Initialize(StateId start) {
  open_.Clear();
  nodes_.Reset();
  stats_ = internal::MakeStats(1, graph_->NumRepresentations());
  best_ = internal::BestState{};
  final_result_.reset();
  start_ = start;

  bool created = false;
  SearchNode& node = nodes_.Visit(start, &created);
  VisitNew(start, &node);
  node.g = 0.0;
  const double h = nodes_.slot_h(node.slot_begin);
  open_.InsertOrDecrease(start, node.slot_begin, config_.weight * h, h);
  ++stats_.queue_insertions[0][node.representation];
}

void WeightedAStar::Expand(StateId id) {
  SearchNode& node = nodes_[id];
  node.flags |= kClosedAnchor;
  const double g = node.g;
  const RepresentationId rep = node.representation;
  ++stats_.expansions;
  ++stats_.expansions_per_queue[0];
  ++stats_.expansions_per_representation[rep];
  best_.Offer(id, nodes_.slot_h(node.slot_begin), g);

  successors_.clear();
  graph_->GetSuccessors(id, &successors_);
  for (const Successor& successor : successors_) {
    if (!internal::CheckedEdge(id, successor)) continue;
    bool created = false;
    SearchNode& next = nodes_.Visit(successor.id, &created);  // may invalidate `node`
    if (created) VisitNew(successor.id, &next);
    if (next.flags & kClosedAnchor) continue;  // no re-expansions
    const double h = nodes_.slot_h(next.slot_begin);
    if (h == std::numeric_limits<double>::infinity()) continue;
    const double new_g = g + successor.cost;
    if (new_g < next.g) {
      next.g = new_g;
      next.parent = id;
      next.action = successor.action_id;
      next.edge_cost = successor.cost;
      open_.InsertOrDecrease(successor.id, next.slot_begin, new_g + config_.weight * h, h);
      ++stats_.queue_insertions[0][next.representation];
    }
  }
}

SearchResult WeightedAStar::MakeResult(SearchStatus status, std::string message, StateId end) {
  SearchResult result;
  result.status = status;
  result.message = std::move(message);
  nodes_.ExtractPath(end, &result);
  if (status == SearchStatus::kSuccess) {
    stats_.solution_cost = result.cost;
    stats_.suboptimality_bound = config_.weight;
    stats_.terminating_queue = 0;
  }
  result.stats = stats_;
  return result;
}

SearchResult WeightedAStar::Solve(const SearchBudget& budget) {
  if (start_ == kInvalidStateId) {
    throw std::logic_error("WeightedAStar::Solve: call Initialize(start) first");
  }
  if (final_result_) return *final_result_;
  const internal::BudgetMonitor monitor(budget, stats_.expansions);

  SearchStatus status;
  std::string message;
  StateId end = kInvalidStateId;
  while (true) {
    if (open_.empty()) {
      status = SearchStatus::kNoPathExists;
      message = "open list exhausted after " + std::to_string(stats_.expansions) +
                " expansions without reaching a goal";
      break;
    }
    const StateId top = open_.Top().state;
    if (nodes_[top].is_goal) {
      status = SearchStatus::kSuccess;
      end = top;
      std::ostringstream out;
      out << "goal state " << top << " reached with cost " << nodes_[top].g << " after "
          << stats_.expansions << " expansions (bound " << config_.weight << ")";
      message = out.str();
      break;
    }
    if (const std::optional<SearchStatus> stop = monitor.Check(stats_.expansions)) {
      status = *stop;
      message = monitor.Describe(status, stats_.expansions);
      break;
    }
    open_.Pop();
    Expand(top);
  }
  if (end == kInvalidStateId) end = best_.id != kInvalidStateId ? best_.id : start_;
  stats_.seconds += monitor.ElapsedSeconds();
  SearchResult result = MakeResult(status, std::move(message), end);
  if (!IsResumable(status)) final_result_ = result;
  return result;
}

}  // namespace hmp::planner
