#pragma once

// Input checks shared by the searches; they throw with a message naming the offending state, so
// a broken graph is found at its first bad edge instead of as a wrong plan.

#include <limits>
#include <stdexcept>
#include <string>

#include "planner/search/graph.h"

namespace hmp::planner::internal {

inline RepresentationId CheckedRepresentation(const Graph& graph, StateId id) {
  const RepresentationId rep = graph.Representation(id);
  if (rep < 0 || rep >= graph.NumRepresentations()) {
    throw std::out_of_range(
        "search: Graph::Representation(" + std::to_string(id) + ") = " + std::to_string(rep) +
        " is outside [0, NumRepresentations() = " + std::to_string(graph.NumRepresentations()) +
        ")");
  }
  return rep;
}

// Returns false for edges to skip (cost +inf); throws for cost <= 0 or NaN, which break the
// searches' guarantees (and back-pointer trees).
inline bool CheckedEdge(StateId from, const Successor& successor) {
  if (successor.cost > 0.0) return successor.cost != std::numeric_limits<double>::infinity();
  throw std::invalid_argument("search: edge " + std::to_string(from) + " -> " +
                              std::to_string(successor.id) + " has cost " +
                              std::to_string(successor.cost) + "; edge costs must be > 0");
}

}  // namespace hmp::planner::internal
