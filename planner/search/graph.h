#pragma once

// The graph a search runs on. The search sees only integer state ids; the graph owns the states
// (poses, footholds, joint vectors) and hands out ids for them, usually from a hash table that
// assigns 0, 1, 2, ... in order of creation. Ids are used to index dense per-search arrays, so a
// graph must keep them small and dense (0 <= id < number of states created so far).

#include <cstdint>
#include <vector>

namespace hmp::planner {

using StateId = std::int32_t;
constexpr StateId kInvalidStateId = -1;

// Small integer naming a state's representation (biped, crawl, ladder, full body, ...), in
// [0, Graph::NumRepresentations()).
using RepresentationId = int;

// One outgoing edge. `action_id` is opaque to the search and is returned with the path so the
// graph can rebuild the motion of each edge (which footstep, which primitive, ...).
struct Successor {
  StateId id = kInvalidStateId;
  double cost = 0.0;  // > 0; +infinity marks an edge to ignore
  int action_id = -1;
};

class Graph {
 public:
  virtual ~Graph() = default;

  // Number of representations; every Representation() value is below it. At least 1.
  virtual int NumRepresentations() const = 0;

  // The representation of a state the graph has handed out.
  virtual RepresentationId Representation(StateId id) const = 0;

  // Appends the successors of `id` to `successors` (the search clears it before the call and
  // reuses its capacity, so a graph need not allocate per call). Non-const: graphs create
  // successor states lazily.
  virtual void GetSuccessors(StateId id, std::vector<Successor>* successors) = 0;

  // Goal predicate. The search calls it once per state (on first generation) and caches it.
  virtual bool IsGoal(StateId id) const = 0;
};

}  // namespace hmp::planner
