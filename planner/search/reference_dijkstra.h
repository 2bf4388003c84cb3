#pragma once

// Textbook Dijkstra over a Graph, deliberately independent of the search core (std::priority_queue,
// lazy deletion, std::vector growth): the oracle the searches are tested against.

#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "planner/search/graph.h"

namespace hmp::planner {

// Cost of a cheapest path from `start` to any goal state; +infinity if none is reachable.
inline double ReferenceDijkstraCost(Graph* graph, StateId start) {
  using Item = std::pair<double, StateId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  std::vector<double> g;
  auto g_of = [&g](StateId id) -> double& {
    if (id >= static_cast<StateId>(g.size())) {
      g.resize(id + 1, std::numeric_limits<double>::infinity());
    }
    return g[id];
  };
  g_of(start) = 0.0;
  open.push({0.0, start});
  std::vector<Successor> successors;
  while (!open.empty()) {
    const auto [cost, id] = open.top();
    open.pop();
    if (cost > g_of(id)) continue;
    if (graph->IsGoal(id)) return cost;
    successors.clear();
    graph->GetSuccessors(id, &successors);
    for (const Successor& s : successors) {
      if (cost + s.cost < g_of(s.id)) {
        g_of(s.id) = cost + s.cost;
        open.push({g_of(s.id), s.id});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace hmp::planner
