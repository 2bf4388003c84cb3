#include "planner/search/weighted_a_star.h"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace hmp::planner {

using internal::kClosedAnchor;
using internal::SearchNode;
using internal::Termination;

WeightedAStar::WeightedAStar(Graph* graph, Heuristic* heuristic, WeightedAStarConfig config)
    : heuristic_(heuristic), config_(config), core_(graph, "WeightedAStar") {
  if (graph == nullptr || heuristic_ == nullptr) {
    throw std::invalid_argument("WeightedAStar: graph and heuristic must not be null");
  }
  if (!(config_.weight >= 1.0)) {
    throw std::invalid_argument("WeightedAStar: weight must be >= 1, got " +
                                std::to_string(config_.weight));
  }
  core_.CreateQueues(1);
}

int WeightedAStar::AllocateSlots(StateId id, RepresentationId) {
  const int slot = core_.nodes().AllocateSlots(1);
  core_.nodes().slot_h(slot) = heuristic_->Value(id);
  return slot;
}

void WeightedAStar::Initialize(StateId start) {
  SearchNode& node = core_.Reset(
      start, [this](StateId id, RepresentationId rep) { return AllocateSlots(id, rep); });
  const double h = core_.nodes().slot_h(node.slot_begin);
  core_.Queue(0, start, node, node.slot_begin, config_.weight * h, h);
}

void WeightedAStar::Expand(StateId id) {
  core_.Expand(
      id, 0, kClosedAnchor,
      [this](StateId next_id, RepresentationId rep) { return AllocateSlots(next_id, rep); },
      [this, id](const Successor& successor, SearchNode& next, double g) {
        if (next.flags & kClosedAnchor) return;  // no re-expansions
        const double h = core_.nodes().slot_h(next.slot_begin);
        if (h == std::numeric_limits<double>::infinity()) return;
        const double new_g = g + successor.cost;
        if (!(new_g < next.g)) return;
        internal::SetParent(&next, id, successor, new_g);
        core_.Queue(0, successor.id, next, next.slot_begin, new_g + config_.weight * h, h);
      });
}

SearchResult WeightedAStar::Solve(const SearchBudget& budget) {
  IndexedHeap& open = core_.open(0);
  StateId top = kInvalidStateId;
  auto test = [&]() -> std::optional<Termination> {
    if (open.empty()) {
      return Termination{SearchStatus::kNoPathExists, "open list exhausted after " +
                                                          std::to_string(core_.stats().expansions) +
                                                          " expansions without reaching a goal"};
    }
    top = open.Top().state;
    const SearchNode& node = core_.nodes()[top];
    if (!node.is_goal) return std::nullopt;
    std::ostringstream out;
    out << "goal state " << top << " reached with cost " << node.g << " after "
        << core_.stats().expansions << " expansions (bound " << config_.weight << ")";
    return Termination{SearchStatus::kSuccess, out.str(), top, config_.weight, 0};
  };
  return core_.Solve(budget, test, [&] {
    open.Pop();
    Expand(top);
  });
}

}  // namespace hmp::planner
