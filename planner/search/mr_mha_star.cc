#include "planner/search/mr_mha_star.h"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace hmp::planner {

using internal::kClosedAnchor;
using internal::kClosedInadmissible;
using internal::SearchNode;
using internal::Termination;

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

MrMhaStar::MrMhaStar(Graph* graph, Heuristic* anchor,
                     std::vector<InadmissibleHeuristic> inadmissible, MrMhaStarConfig config)
    : config_(config), core_(graph, "MrMhaStar") {
  if (graph == nullptr || anchor == nullptr) {
    throw std::invalid_argument("MrMhaStar: graph and anchor heuristic must not be null");
  }
  if (!(config_.w1 >= 1.0) || !(config_.w2 >= 1.0)) {
    throw std::invalid_argument(
        "MrMhaStar: w1 and w2 must be >= 1, got w1 = " + std::to_string(config_.w1) +
        ", w2 = " + std::to_string(config_.w2));
  }
  const int num_reps = graph->NumRepresentations();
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
  core_.CreateQueues(num_queues());
}

int MrMhaStar::AllocateSlots(StateId id, RepresentationId representation) {
  internal::SearchNodeTable& nodes = core_.nodes();
  const std::vector<int>& list = lists_[representation];
  const int slot_begin = nodes.AllocateSlots(1 + static_cast<int>(list.size()));
  nodes.slot_h(slot_begin) = heuristics_[0]->Value(id);
  for (std::size_t j = 0; j < list.size(); ++j) {
    nodes.slot_h(slot_begin + 1 + static_cast<int>(j)) = heuristics_[list[j]]->Value(id);
  }
  return slot_begin;
}

void MrMhaStar::Initialize(StateId start) {
  goal_ = kInvalidStateId;
  next_queue_ = 1;
  // Lines 23-29: the start enters the anchor and the queues of its own representation.
  SearchNode& node = core_.Reset(
      start, [this](StateId id, RepresentationId rep) { return AllocateSlots(id, rep); });
  if (node.is_goal) goal_ = start;
  const double h0 = core_.nodes().slot_h(node.slot_begin);
  core_.Queue(0, start, node, node.slot_begin, config_.w1 * h0, h0);
  const std::vector<int>& list = lists_[node.representation];
  for (std::size_t j = 0; j < list.size(); ++j) {
    const int slot = node.slot_begin + 1 + static_cast<int>(j);
    const double h = core_.nodes().slot_h(slot);
    core_.Queue(list[j], start, node, slot, config_.w1 * h, h);
  }
}

void MrMhaStar::Expand(StateId id, int queue) {
  internal::SearchNodeTable& nodes = core_.nodes();
  const SearchNode& node = nodes[id];
  const std::vector<int>& own_list = lists_[node.representation];
  // Line 10: out of every queue of the state's heuristic list.
  core_.open(0).Remove(node.slot_begin);
  for (std::size_t j = 0; j < own_list.size(); ++j) {
    core_.open(own_list[j]).Remove(node.slot_begin + 1 + static_cast<int>(j));
  }
  core_.Expand(
      id, queue, queue == 0 ? kClosedAnchor : kClosedInadmissible,
      [this](StateId next_id, RepresentationId rep) { return AllocateSlots(next_id, rep); },
      // Lines 11-21 for one successor; lines 12-13 (a new state starts with g = inf, bp = null)
      // are SearchCore::Visit().
      [this, id, &nodes](const Successor& successor, SearchNode& next, double g) {
        // Lines 14-15, with the typo corrected.
        const double new_g = g + successor.cost;
        if (!(new_g < next.g)) return;
        internal::SetParent(&next, id, successor, new_g);
        if (next.is_goal && (goal_ == kInvalidStateId || new_g < nodes[goal_].g)) {
          goal_ = successor.id;
        }
        // Lines 16-17.
        if (next.flags & kClosedAnchor) return;
        const double h0 = nodes.slot_h(next.slot_begin);
        if (h0 == kInfinity) return;  // dead end by the anchor: never worth queueing
        const double key0 = new_g + config_.w1 * h0;
        core_.Queue(0, successor.id, next, next.slot_begin, key0, h0);
        // Lines 18-21: only the queues of the successor's own representation.
        if (next.flags & kClosedInadmissible) return;
        const std::vector<int>& list = lists_[next.representation];
        for (std::size_t j = 0; j < list.size(); ++j) {
          const int slot = next.slot_begin + 1 + static_cast<int>(j);
          const double h = nodes.slot_h(slot);
          const double key = new_g + config_.w1 * h;
          if (key <= config_.w2 * key0) core_.Queue(list[j], successor.id, next, slot, key, h);
        }
      });
}

SearchResult MrMhaStar::Solve(const SearchBudget& budget) {
  const int n = num_queues() - 1;
  int queue = 0;
  // Lines 30-41, one expansion per pass; next_queue_ is the for loop's i.
  auto test = [&]() -> std::optional<Termination> {
    const IndexedHeap& anchor = core_.open(0);
    const std::int64_t expansions = core_.stats().expansions;
    const double goal_g = goal_ == kInvalidStateId ? kInfinity : core_.nodes()[goal_].g;
    if (anchor.empty()) {
      if (goal_ == kInvalidStateId) {
        return Termination{SearchStatus::kNoPathExists, "anchor open list exhausted after " +
                                                            std::to_string(expansions) +
                                                            " expansions without reaching a goal"};
      }
      return Termination{SearchStatus::kSuccess,
                         "anchor open list exhausted with goal state " + std::to_string(goal_) +
                             " found, cost " + std::to_string(goal_g),
                         goal_, config_.w1 * config_.w2, 0};
    }
    const int i = next_queue_;
    // Line 32 (an empty OPEN_i has MinKey +inf and fails it).
    const IndexedHeap& open_i = core_.open(n > 0 ? i : 0);
    queue = n > 0 && !open_i.empty() && open_i.MinKey() <= config_.w2 * anchor.MinKey() ? i : 0;
    // Lines 33-34 / 38-39.
    if (goal_ == kInvalidStateId || !(goal_g <= core_.open(queue).MinKey())) return std::nullopt;
    const double bound = queue == 0 ? config_.w1 : config_.w1 * config_.w2;
    std::ostringstream out;
    out << "goal state " << goal_ << " reached with cost " << goal_g << " after " << expansions
        << " expansions; termination test of queue " << queue << " (bound " << bound << ")";
    return Termination{SearchStatus::kSuccess, out.str(), goal_, bound, queue};
  };
  return core_.Solve(budget, test, [&] {
    // Lines 35-36 / 40-41.
    Expand(core_.open(queue).Top().state, queue);
    next_queue_ = n > 0 ? next_queue_ % n + 1 : 1;
  });
}

}  // namespace hmp::planner
