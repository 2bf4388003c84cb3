#pragma once
// The ladder representation (paper, Section "Low-Dimensional Representations for Humanoid
// Mobility"): the positions of the four end effectors on rungs. Here the feet hook rung k and
// the hands rung k + RobotGeometry::hand_rung_offset (or, above the top rung, the stiles or grab
// rails at that height), so a state is (ladder, k) and the four positions follow from it. One
// action moves all four limbs to the rung above or below; all are executable by the ladder
// controller. Ladders are found in the world as stacks of parallel rungs.

#include <array>
#include <optional>
#include <vector>

#include "planner/path/hybrid_path.h"
#include "planner/reps/rep_types.h"
#include "planner/reps/terrain.h"

namespace hmp::planner {

struct Ladder {
  std::vector<Eigen::Vector3d> rung_mid;  // axis midpoints, lowest first
  Eigen::Vector2d along = Eigen::Vector2d::UnitX();   // unit, along the rungs
  Eigen::Vector2d behind = Eigen::Vector2d::UnitY();  // unit, from the climber into the ladder
  double spacing = 0.3;
  // Where the climber stands at the foot (feet midpoint) and the support height there.
  std::optional<double> base_height;
  Eigen::Vector2d base_stance = Eigen::Vector2d::Zero();
  // The platform the ladder leads to, if any: where the feet midpoint lands after dismounting.
  std::optional<double> top_height;
  Eigen::Vector2d top_stance = Eigen::Vector2d::Zero();
  // The heuristics' copy only (MakeLayeredGrid): the platform's height where no stance fits at
  // top_stance, whose top_height is then reset (the ladder leads nowhere).
  std::optional<double> blocked_top_height;
  // Per feet rung k: the four hook targets (limb order) and whether each holds a bar.
  std::vector<std::optional<LadderGrasp>> grasps;
  double heading() const { return std::atan2(behind.y(), behind.x()); }
  int num_rungs() const { return static_cast<int>(rung_mid.size()); }
  // Feet rungs from which the climber can step off onto the top platform.
  bool CanDismountTop(int k) const;
};

// Groups the world's rungs into ladders (same horizontal axis within 5 cm, vertical spacing
// below 0.5 m, at least 2 rungs) and fills stances and grasps.
std::vector<Ladder> FindLadders(const Terrain& terrain, const RobotGeometry& geometry);

struct LadderState {
  int ladder = 0;
  int rung = 0;  // the rung the feet hook
  bool operator==(const LadderState& o) const { return ladder == o.ladder && rung == o.rung; }
};

struct LadderStateHash {
  std::size_t operator()(const LadderState& s) const {
    return static_cast<std::size_t>(s.ladder) * 1000003u + static_cast<std::size_t>(s.rung);
  }
};

class LadderRepresentation {
 public:
  LadderRepresentation(const Terrain& terrain, const RobotGeometry& geometry,
                       const CostModel& costs);

  const std::vector<Ladder>& ladders() const { return ladders_; }
  bool IsValid(const LadderState& s) const;
  // The two actions: all four limbs one rung up (+1) or down (-1).
  std::optional<LadderState> Apply(const LadderState& s, int direction, ActionKind* kind,
                                   double* cost) const;
  // Reference point: the feet hooks' midpoint (the rung's axis midpoint).
  Eigen::Vector3d Reference(const LadderState& s) const {
    return ladders_[s.ladder].rung_mid[s.rung];
  }
  LadderGrasp Waypoint(const LadderState& s) const { return *ladders_[s.ladder].grasps[s.rung]; }

 private:
  const Terrain& terrain_;
  CostModel costs_;
  std::vector<Ladder> ladders_;
};

}  // namespace hmp::planner
