#pragma once
// The high-dimensional search of tracking: weighted A* over the full-body representation
// (planner/fullbody/fullbody_representation.h) inside a tunnel around the phase-1 path, from a
// full-body state to one where every target limb stands on its target, loaded. The heuristic is
// the representation's (target distances at the effector speed), inflated by `weight`; the
// adaptive primitives reach a target in a few moves where the way is clear, and the joint,
// effector and root primitives find a way round where it is not (an arm out of a lifted thigh's
// way, the body shifted before a foot can lift).
//
// Not thread-safe (owns its representation's scratch through the caller's reference).

#include <optional>
#include <string>
#include <vector>

#include "planner/fullbody/fullbody_representation.h"
#include "planner/fullbody/kneeling.h"
#include "planner/search/search_algorithm.h"

namespace hmp::planner {

struct FullBodySearchOptions {
  double weight = 5.0;
  SearchBudget budget{std::int64_t{4000}, 20.0, nullptr};
};

struct FullBodySearchResult {
  SearchStatus status = SearchStatus::kNoPathExists;
  std::string message;
  std::vector<FullBodyState> states;  // start to goal (failed: to the best state reached)
  std::vector<FullBodyMove> moves;    // states.size() - 1: the move into each next state
  SearchStats stats;
  bool ok() const { return status == SearchStatus::kSuccess; }
  // As full-body waypoints with their contacts, each move's cost as its duration.
  BodyMotion Motion() const;
};

// Searches from `start` (valid: FullBodyRepresentation::Check) until rep.AtTargets().
FullBodySearchResult SearchFullBody(FullBodyRepresentation& rep, const FullBodyState& start,
                                    const FullBodySearchOptions& options = {});

}  // namespace hmp::planner
