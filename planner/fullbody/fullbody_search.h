#pragma once
// The high-dimensional search of tracking: weighted A* over the full-body representation
// (planner/fullbody/fullbody_representation.h) inside a tunnel around the phase-1 path, from a
// full-body state to one where every target limb stands on its target, loaded. The heuristic is
// the representation's (target distances at the effector speed), or the E-graph heuristic over it
// (planner/egraph/experience_graph.h), inflated by `weight`; the
// adaptive primitives reach a target in a few moves where the way is clear, and the joint,
// effector and root primitives find a way round where it is not (an arm out of a lifted thigh's
// way, the body shifted before a foot can lift).
//
// Not thread-safe (owns its representation's scratch through the caller's reference).

#include <optional>
#include <string>
#include <vector>

#include "planner/egraph/experience_graph.h"
#include "planner/fullbody/fullbody_representation.h"
#include "planner/fullbody/kneeling.h"
#include "planner/search/search_algorithm.h"

namespace hmp::planner {

struct FullBodySearchOptions {
  double weight = 5.0;
  SearchBudget budget{std::int64_t{4000}, 20.0, nullptr};
  // With an experience graph (planner/egraph): its edges, shortcuts and snap motions join the
  // moves and h^E replaces the heuristic.
  const ExperienceGraph* experience = nullptr;
  ExperienceOptions experience_options;
};

// What the search made of the experience graph.
struct ExperienceUse {
  int nodes = 0;           // placed on the targets and valid in this world
  int rejected = 0;        // placed but invalid here
  int off_footholds = 0;   // placed on other footholds than the start's
  int edges_used = 0;      // demonstrated edges in the path (a shortcut counts each it spans)
  int snaps_tried = 0;     // snap motions generated
  int snaps_taken = 0;     // ... in the path
};

struct FullBodySearchResult {
  SearchStatus status = SearchStatus::kNoPathExists;
  std::string message;
  std::vector<FullBodyState> states;  // start to goal (failed: to the best state reached)
  std::vector<FullBodyMove> moves;    // states.size() - 1: the move into each next state
  SearchStats stats;
  ExperienceUse experience;
  bool ok() const { return status == SearchStatus::kSuccess; }
  // As full-body waypoints with their contacts, each move's cost as its duration.
  BodyMotion Motion() const;
};

// Searches from `start` (valid: FullBodyRepresentation::Check) until rep.AtTargets().
FullBodySearchResult SearchFullBody(FullBodyRepresentation& rep, const FullBodyState& start,
                                    const FullBodySearchOptions& options = {});

}  // namespace hmp::planner
