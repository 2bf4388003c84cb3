#pragma once
// The multi-representation graph G^ad of the paper (Section "Adaptive Dimensionality with
// Multiple Low-Dimensional Representations"), before any full-body region is added: the union of
// the biped, crawl and ladder graphs plus the transitions between them. Owns all states: one hash
// table per representation from the discrete state to its StateId, ids dense in creation order.
// Implements planner/search's Graph; representation ids are planner::Representation values.
//
// Per query (not shared between threads): it creates states lazily and caches successors and
// footholds. The Terrain it reads is immutable and may be shared.

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "planner/path/hybrid_path.h"
#include "planner/reps/biped_representation.h"
#include "planner/reps/crawl_representation.h"
#include "planner/reps/hd_region.h"
#include "planner/reps/ladder_representation.h"
#include "planner/reps/rep_types.h"
#include "planner/reps/transitions.h"
#include "planner/search/graph.h"

namespace hmp::planner {

// Reached when a plain biped state has its feet midpoint within `radius` (horizontally) of
// `position` and both feet at its height (within z_tolerance).
struct GoalRegion {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.3;
  double z_tolerance = 0.05;
};

struct MultiRepGraphOptions {
  // Kneeling (biped -> crawl) is offered only within this distance (m) of a crawl-only zone:
  // elsewhere crawling is never cheaper than walking, and offering it everywhere doubles the
  // states. +inf offers it everywhere.
  double kneel_zone_distance = 0.45;
  // A kneel sweeps the head up to ~0.9 m ahead of the feet (RobotGeometry::kneel_sweep), so under
  // a ceiling that starts where the zone does the robot must kneel farther back: up to this
  // distance, kneeling is offered where a kneel half a metre further ahead would be blocked (and
  // only there, so that nobody crawls across open floor).
  double blocked_kneel_zone_distance = 1.0;
  // The short back and side steps (BipedRepresentation::Primitives beyond the paper's 15) are
  // offered only beside a solid or bar: where the walking body's weight shift from sole to sole
  // (BipedRepresentation::NearSolid), grown by this (m), meets one; < 0 never. They let the robot
  // step away from a wall that its body would brush turning or walking on; in the open they add
  // nothing that turning and walking forward cannot do and only fill the lattice densely. Offered
  // wherever any of the paper's steps met something (the first try), they tripled the Table I
  // benchmark's median expansions; 5 cm recovers the wall starts that 0 does not.
  double short_step_reach = 0.05;
  // Edges of the stated kinds are not taken out of states inside these (the plan/track
  // iteration adds them where tracking failed: planner/reps/hd_region.h).
  std::vector<HdRegion> hd_regions;
};

class MultiRepGraph final : public Graph {
 public:
  MultiRepGraph(const Terrain& terrain, const RobotGeometry& geometry, const CostModel& costs,
                const GoalRegion& goal, const MultiRepGraphOptions& options = {});

  int NumRepresentations() const override { return 3; }  // biped, crawl, ladder
  RepresentationId Representation(StateId id) const override { return entries_[id].rep; }
  void GetSuccessors(StateId id, std::vector<Successor>* successors) override;
  bool IsGoal(StateId id) const override;

  // Get-or-create.
  StateId AddBiped(const BipedState& s);
  StateId AddCrawl(const CrawlState& s);
  StateId AddLadder(const LadderState& s);

  // The start: standing squared with the feet midpoint at (x, y), heading yaw. Feet may be in a
  // crawl-only zone (the robot then must kneel first). kInvalidStateId and `why` if invalid.
  StateId AddStart(double x, double y, double yaw, std::string* why);
  // A standing start on exactly these soles (a measured stance, which need not be squared).
  StateId AddStart(const FootPose& left, const FootPose& right, std::string* why);

  planner::Representation RepresentationOf(StateId id) const {
    return static_cast<planner::Representation>(entries_[id].rep);
  }
  const BipedState& biped(StateId id) const { return biped_states_[entries_[id].index]; }
  const CrawlState& crawl(StateId id) const { return crawl_states_[entries_[id].index]; }
  const LadderState& ladder(StateId id) const { return ladder_states_[entries_[id].index]; }
  // The representation's reference point (feet midpoint, COM on its support, feet hooks).
  Eigen::Vector3d Reference(StateId id) const;
  int NumStates() const { return static_cast<int>(entries_.size()); }

  // The search's path as a hybrid path: one segment per maximal run of one representation and
  // executability (an edge's executability marks the waypoint it leads to).
  HybridPath ToHybridPath(const std::vector<StateId>& path, const std::vector<int>& actions) const;

  BipedRepresentation& biped_rep() { return biped_; }
  CrawlRepresentation& crawl_rep() { return crawl_; }
  LadderRepresentation& ladder_rep() { return ladder_; }
  const LadderRepresentation& ladder_rep() const { return ladder_; }
  const Terrain& terrain() const { return terrain_; }
  const GoalRegion& goal() const { return goal_; }

 private:
  struct Entry {
    std::int8_t rep = 0;
    std::int32_t index = 0;
  };
  void Generate(StateId id, std::vector<Successor>* out);
  void BipedSuccessors(const BipedState& s, std::vector<Successor>* out);
  void CrawlSuccessors(const CrawlState& s, std::vector<Successor>* out);
  void LadderSuccessors(const LadderState& s, std::vector<Successor>* out);
  bool NearCrawlZone(const Eigen::Vector3d& p) const;
  // A start standing in a crawl-only zone may turn on the spot before it kneels (it stands there
  // already and does not walk): the steps of that turn, from a state whose feet midpoint is still
  // on the start's and that cannot kneel yet.
  void StartSpotTurns(const BipedState& s, std::vector<Successor>* out);
  // Where kneeling down is offered (options_'s two distances above).
  bool MayKneelAt(const BipedState& s) const;

  const Terrain& terrain_;
  CostModel costs_;
  GoalRegion goal_;
  MultiRepGraphOptions options_;
  BipedRepresentation biped_;
  CrawlRepresentation crawl_;
  LadderRepresentation ladder_;
  Transitions transitions_;
  // The feet midpoint of a start inside a crawl-only zone (StartSpotTurns).
  std::optional<Eigen::Vector2d> start_spot_;

  std::vector<Entry> entries_;
  std::vector<BipedState> biped_states_;
  std::vector<CrawlState> crawl_states_;
  std::vector<LadderState> ladder_states_;
  StateIndexTable<BipedState, BipedStateHash> biped_index_;
  std::vector<StateId> biped_ids_;  // [index in biped_states_]
  std::unordered_map<CrawlState, StateId, CrawlStateHash> crawl_ids_;
  std::unordered_map<LadderState, StateId, LadderStateHash> ladder_ids_;
  // Successor cache: MHA* may expand a state twice (anchor and an inadmissible queue).
  std::vector<std::int32_t> cache_begin_;  // -1: not generated
  std::vector<std::int32_t> cache_count_;
  std::vector<Successor> cache_;
};

}  // namespace hmp::planner
