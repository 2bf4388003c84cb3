#pragma once
// The bipedal representation (paper, Section "Low-Dimensional Representations for Humanoid
// Mobility"): state (x_l, y_l, z_l, yaw_l, x_r, y_r, z_r, yaw_r, pivot) at 1 cm / 5 degrees,
// 15 primitives that place the active foot relative to the pivot foot (13 forward from 2 to
// 24 cm, 2 turning), left-right alternation. A step that lands on a stair tread is aligned with
// the tread (its heading and depth), so stairs are climbable at any heading and position.
//
// Conventions (as planner/path's FootstepWaypoint): `pivot` is the foot that stayed put on the
// step into this state; the other foot just moved. The next step moves the pivot foot, placed
// relative to the foot that just moved. States with free_pivot (the start, after standing up or
// dismounting) may move either foot first.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "planner/path/hybrid_path.h"
#include "planner/reps/rep_types.h"
#include "planner/reps/state_table.h"
#include "planner/reps/terrain.h"

namespace hmp::planner {

// Special biped states exist only to project into another representation (the paper's special
// transitions): they have no biped successors of their own.
enum class BipedSpecial : std::int8_t {
  kNone = 0,
  kSquared = 1,       // feet side by side at the nominal separation: projects into crawl
  kLadderStance = 2,  // standing at a ladder's foot facing it: projects into ladder
};

struct BipedState {
  std::array<int, 2> x{}, y{}, z{}, yaw{};  // [kLeft], [kRight]; cells and yaw bins
  std::int8_t pivot = kLeft;
  bool free_pivot = false;
  BipedSpecial special = BipedSpecial::kNone;
  std::int8_t ladder = -1;  // kLadderStance: which ladder

  bool operator==(const BipedState& o) const {
    return x == o.x && y == o.y && z == o.z && yaw == o.yaw && pivot == o.pivot &&
           free_pivot == o.free_pivot && special == o.special && ladder == o.ladder;
  }
  Eigen::Vector3d Foot(int foot) const {
    return {FromCell(x[foot]), FromCell(y[foot]), FromCell(z[foot])};
  }
  // The reference point of the representation: the feet midpoint.
  Eigen::Vector3d Reference() const { return 0.5 * (Foot(kLeft) + Foot(kRight)); }
};

struct BipedStateHash {
  std::uint64_t operator()(const BipedState& s) const {
    // 16 bits per coordinate (cells), 10 per height, 7 per yaw bin: exact for worlds within
    // +-327 m; collisions beyond only cost probing.
    auto foot = [&s](int f) {
      return (static_cast<std::uint64_t>(s.x[f] & 0xffff) << 33) ^
             (static_cast<std::uint64_t>(s.y[f] & 0xffff) << 17) ^
             (static_cast<std::uint64_t>(s.z[f] & 0x3ff) << 7) ^
             static_cast<std::uint64_t>(s.yaw[f]);
    };
    const std::uint64_t flags = static_cast<std::uint64_t>(
        s.pivot | (s.free_pivot << 1) | (static_cast<int>(s.special) << 2) | ((s.ladder + 1) << 4));
    return foot(0) * 0x9e3779b97f4a7c15ull + (foot(1) ^ (flags << 50));
  }
};

// One primitive: where the moving foot goes in the frame of the foot that stays (x forward, y
// towards the moving foot's side, scaled by the nominal separation) and its heading change.
struct BipedPrimitive {
  double forward = 0.0;  // m
  double yaw = 0.0;      // rad
  bool turning = false;
};

class BipedRepresentation {
 public:
  BipedRepresentation(const Terrain& terrain, const RobotGeometry& geometry,
                      const CostModel& costs);

  // The paper's 15: 13 forward (2, 3, 4, 6, 8, ..., 24 cm) and 2 turning (+-15 deg, 4 cm).
  static const std::vector<BipedPrimitive>& Primitives();

  // A biped state with both feet at their continuous poses (snapped to the lattice, z from the
  // support). nullopt with `why` set if a foot is off support or in a crawl-only zone.
  std::optional<BipedState> MakeState(const FootPose& left, const FootPose& right, Foot pivot,
                                      bool free_pivot, const char** why = nullptr);

  // Whether `s` is a valid stance (footholds, feet apart, body box free). Feet in crawl-only
  // zones are invalid except for the start (the caller allows it explicitly).
  bool IsValid(const BipedState& s, bool allow_crawl_zone = false, const char** why = nullptr);

  // Successor of `s` when `moving` (kLeft/kRight) is placed by primitive p relative to the
  // other foot. nullopt if invalid. Sets *kind and *cost.
  std::optional<BipedState> Apply(const BipedState& s, int moving, const BipedPrimitive& p,
                                  ActionKind* kind, double* cost);

  // The squared stance next to foot `stay`: the other foot beside it at the nominal separation.
  std::optional<BipedState> SquaredNextTo(const BipedState& s, int stay, double* cost);
  bool IsSquared(const BipedState& s) const;

  // Continuous pose of a foot of a state: x, y, yaw from the lattice, z the exact face height.
  FootPose Pose(const BipedState& s, int foot) const;
  FootstepWaypoint Waypoint(const BipedState& s) const;

  // Edge cost floor (CostModel::max_speed / max_crawl_speed) for a reference point moving a->b.
  double LowerBoundTime(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  const RobotGeometry& geometry() const { return geometry_; }
  const CostModel& costs() const { return costs_; }
  const Terrain& terrain() const { return terrain_; }

 private:
  struct CachedFoothold {
    bool ok = false;
    bool in_zone = false;
    double z = 0.0;
    bool on_stair = false;
  };
  const CachedFoothold& Foothold(int cx, int cy, int yaw_bin);
  bool BodyFree(const BipedState& s) const;
  // A footstep landing at p (sole centre, world frame) on a stair tread takes the tread's heading
  // (yaw_bin, unless far from it: turning on the stairs); *slide is the unit direction along
  // which a missed foothold is searched: across the tread, else the foot's heading.
  void AlignWithTread(const Eigen::Vector2d& p, int* yaw_bin, Eigen::Vector2d* slide) const;

  const Terrain& terrain_;
  RobotGeometry geometry_;
  CostModel costs_;
  FlatMap64<CachedFoothold> footholds_;
};

}  // namespace hmp::planner
