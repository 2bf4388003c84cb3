#pragma once
// Transitions between representations (paper, end of Section "Low-Dimensional Representations
// for Humanoid Mobility"): projections of a state of one representation into another, and the
// special states whose only purpose is to project cleanly (a squared stance for kneeling down,
// a stance at a ladder's foot for mounting). Every transition is executable: the target mode's
// controller performs it (kneel, stand up, mount, dismount).
//
//   biped  --kSquareUp-->  biped* (squared)       --kKneel-->          crawl
//   biped  --kLadderStance--> biped* (ladder foot) --kMount-->         ladder, lowest rung
//   crawl  --kCrawlLadderStance--> crawl* (ladder foot) --kMount-->    ladder, lowest rung
//   crawl  --kStandUp-->   biped (feet where the hind soles were)
//   ladder --kDismountTop--> biped on the platform behind the ladder
//   ladder --kDismountBottom--> biped at the ladder's foot (from the lowest rung)
// (* = special state: no successors in its own representation.)

#include <optional>

#include "planner/reps/biped_representation.h"
#include "planner/reps/crawl_representation.h"
#include "planner/reps/ladder_representation.h"

namespace hmp::planner {

// Squared biped stance with feet midpoint `mid` (x, y), heading yaw, valid in `biped`'s terrain
// (nullopt if not): where kneeling, a ladder's foot and its top exit put the feet.
std::optional<BipedState> SquaredStance(BipedRepresentation* biped, const Eigen::Vector2d& mid,
                                        double yaw, bool allow_zone);

class Transitions {
 public:
  Transitions(BipedRepresentation* biped, CrawlRepresentation* crawl,
              LadderRepresentation* ladder, const CostModel& costs);

  // Down on all fours from a squared stance: the hind soles stay where the feet were.
  std::optional<CrawlState> Kneel(const BipedState& squared, double* cost);
  // Up from crawling: the feet land where the hind soles were; a free-pivot biped state.
  std::optional<BipedState> StandUp(const CrawlState& crawl, double* cost);
  // Special biped stance at ladder `l`'s foot, reached from `from` (nullopt if too far).
  std::optional<BipedState> LadderStance(const BipedState& from, int l, double* cost);
  std::optional<CrawlState> CrawlLadderStance(const CrawlState& from, int l, double* cost);
  // Mount: hooks on the lowest rung.
  LadderState Mount(int l, const Eigen::Vector3d& from_reference, double* cost) const;
  std::optional<BipedState> DismountTop(const LadderState& s, double* cost);
  std::optional<BipedState> DismountBottom(const LadderState& s, double* cost);

  std::optional<BipedState> StanceAt(const Eigen::Vector2d& mid, double yaw, bool allow_zone) {
    return SquaredStance(biped_, mid, yaw, allow_zone);
  }

  static constexpr double kStanceReach = 0.6;  // m, how far a stance may be from the state

  // The kneel's (or stand-up's) sweep over a stance with feet midpoint `mid`, heading yaw, on a
  // floor at floor_z, is free of solids (RobotGeometry::kneel_sweep).
  bool KneelSweepFree(const Eigen::Vector2d& mid, double yaw, double floor_z) const;

 private:
  BipedRepresentation* biped_;
  CrawlRepresentation* crawl_;
  LadderRepresentation* ladder_;
  CostModel costs_;
};

}  // namespace hmp::planner
