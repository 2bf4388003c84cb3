#include "planner/fullbody/fullbody_search.h"

#include <memory>
#include <unordered_map>

#include "planner/egraph/snap_motions.h"
#include "planner/search/heuristic.h"
#include "planner/search/weighted_a_star.h"

namespace hmp::planner {
namespace {

// The representation as a search graph: states numbered in order of discovery, one per lattice
// cell (the first continuous state to reach a cell keeps it).
class FullBodyGraph final : public Graph {
 public:
  FullBodyGraph(FullBodyRepresentation& rep, SnapMotions* snaps) : rep_(rep), snaps_(snaps) {}

  StateId Add(const FullBodyState& s) {
    const auto [it, inserted] = ids_.emplace(rep_.KeyOf(s), static_cast<StateId>(states_.size()));
    if (inserted) {
      states_.push_back(s);
      goal_.push_back(rep_.AtTargets(s));
    }
    return it->second;
  }
  const FullBodyState& state(StateId id) const { return states_[id]; }
  const FullBodyMove& move(int action) const { return moves_[action]; }

  int NumRepresentations() const override { return 1; }
  RepresentationId Representation(StateId) const override { return 0; }
  void GetSuccessors(StateId id, std::vector<Successor>* successors) override {
    // Copy: Add() may grow states_.
    const FullBodyState from = states_[id];
    std::vector<FullBodyMove> moves = rep_.Moves(from);
    if (snaps_ != nullptr) snaps_->Moves(from, &moves);
    for (FullBodyMove& m : moves) {
      const StateId to = Add(m.to);
      successors->push_back({to, m.cost, static_cast<int>(moves_.size())});
      moves_.push_back(std::move(m));
    }
  }
  bool IsGoal(StateId id) const override { return goal_[id]; }

 private:
  FullBodyRepresentation& rep_;
  SnapMotions* snaps_;
  std::unordered_map<FullBodyRepresentation::Key, StateId, FullBodyRepresentation::KeyHash> ids_;
  std::vector<FullBodyState> states_;
  std::vector<bool> goal_;
  std::vector<FullBodyMove> moves_;
};

}  // namespace

BodyMotion FullBodySearchResult::Motion() const {
  // Every waypoint at least this long: the joint-trajectory controller's own minimum.
  constexpr double kMinDuration = 0.4;
  BodyMotion m;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (i == 0) {
      m.Add(states[0].pose, states[0].contacts, kMinDuration);
      continue;
    }
    const FullBodyMove& move = moves[i - 1];
    // The move's time over its legs (via poses, then the state): as it knows them, or even.
    const bool known = move.durations.size() == move.via.size() + 1;
    auto leg = [&](std::size_t k) {
      return std::max(kMinDuration, known ? move.durations[k] : move.cost / (move.via.size() + 1));
    };
    const LimbContacts along = LimbContacts::Shared(states[i - 1].contacts, states[i].contacts);
    for (std::size_t k = 0; k < move.via.size(); ++k) m.Add(move.via[k], along, leg(k));
    m.Add(states[i].pose, states[i].contacts, leg(move.via.size()));
  }
  return m;
}

FullBodySearchResult SearchFullBody(FullBodyRepresentation& rep, const FullBodyState& start,
                                    const FullBodySearchOptions& options) {
  FullBodySearchResult result;
  const ValidityReport valid = rep.Check(start);
  if (!valid.ok) {
    result.message = "the start is not a valid full-body state: " + valid.message;
    return result;
  }
  std::unique_ptr<PlacedExperience> placed;
  std::unique_ptr<SnapMotions> snaps;
  if (options.experience != nullptr && !options.experience->empty()) {
    placed = std::make_unique<PlacedExperience>(*options.experience, rep, start,
                                                options.experience_options);
    snaps = std::make_unique<SnapMotions>(*placed, rep);
    result.experience.nodes = static_cast<int>(placed->nodes().size());
    result.experience.rejected = placed->rejected();
    result.experience.off_footholds = placed->off_footholds();
    // Nothing of the graph applies here: the plain search (h^E would only be eps_E h).
    if (placed->nodes().empty()) {
      snaps.reset();
      placed.reset();
    }
  }
  FullBodyGraph graph(rep, snaps.get());
  const StateId start_id = graph.Add(start);
  FunctionHeuristic h([&](StateId id) {
    return placed ? placed->Heuristic(graph.state(id)) : rep.Heuristic(graph.state(id));
  });
  WeightedAStar search(&graph, &h, WeightedAStarConfig{options.weight});
  search.Initialize(start_id);
  const SearchResult r = search.Solve(options.budget);
  result.status = r.status;
  result.message = r.message;
  result.stats = r.stats;
  // On failure the partial path to the best state found (lowest heuristic): where it got stuck.
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    result.states.push_back(graph.state(r.path[i]));
    if (i > 0) result.moves.push_back(graph.move(r.actions[i - 1]));
  }
  if (snaps) {
    result.experience.snaps_tried = snaps->snaps_tried();
    for (const FullBodyMove& m : result.moves) {
      if (m.primitive == FullBodyPrimitive::kExperience) {
        result.experience.edges_used += static_cast<int>(m.via.size()) + 1;
      }
      if (m.primitive == FullBodyPrimitive::kSnap) ++result.experience.snaps_taken;
    }
  }
  return result;
}

}  // namespace hmp::planner
