#pragma once

// Cost-to-go estimates, kept apart from the graph so one graph can be searched with several
// heuristics (MHA*'s anchor plus inadmissible ones) and one heuristic service (a 3D Dijkstra
// from the goal) can serve several graphs.

#include <functional>
#include <utility>

#include "planner/search/graph.h"

namespace hmp::planner {

class Heuristic {
 public:
  virtual ~Heuristic() = default;

  // Estimated cost from `id` to the nearest goal state, >= 0. +infinity means the goal cannot be
  // reached from `id`; the searches then never queue the state. Non-const so implementations can
  // compute lazily and cache. The search calls it at most once per state and heuristic between
  // two Initialize() calls.
  virtual double Value(StateId id) = 0;
};

// h = 0: turns weighted A* into Dijkstra, and is the paper's "constant 0" ladder heuristic.
class ZeroHeuristic final : public Heuristic {
 public:
  double Value(StateId) override { return 0.0; }
};

// Wraps a callable, for heuristics that are one expression over the graph's states.
class FunctionHeuristic final : public Heuristic {
 public:
  explicit FunctionHeuristic(std::function<double(StateId)> function)
      : function_(std::move(function)) {}
  double Value(StateId id) override { return function_(id); }

 private:
  std::function<double(StateId)> function_;
};

}  // namespace hmp::planner
