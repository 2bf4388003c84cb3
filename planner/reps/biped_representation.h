#pragma once
// The bipedal representation (paper, Section "Low-Dimensional Representations for Humanoid
// Mobility"): state (x_l, y_l, z_l, yaw_l, x_r, y_r, z_r, yaw_r, pivot) at 1 cm / 5 degrees,
// the paper's 15 primitives that place the active foot relative to the pivot foot (13 forward
// from 2 to 24 cm, 2 turning) and 3 short ones that move the body without turning it (10 cm
// back, 10 cm out to the side, 6 cm in; after a step out only a step in), left-right
// alternation. A step that lands on a stair
// tread is aligned with the tread (its heading and depth), so stairs are climbable at any heading
// and position; no foot lands on a tread turned away from it, and a step onto the stairs does
// not turn the feet apart (what the quasi-static stair stepping can make: see the .cc).
//
// Clearance (RobotGeometry): every state's standing box and torso box over the feet midpoint,
// every foothold's sole and hook (Terrain::Foothold), and for every footstep the area the walking body sweeps as the
// walking controller moves it: the COM from the feet midpoint onto the staying sole at the
// state's heading, the turn to the new mean heading over that sole during the swing, the COM
// back to the new midpoint.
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
  double lateral = 0.0;  // m added to the nominal separation (> 0 wider, < 0 narrower)
};

class BipedRepresentation {
 public:
  BipedRepresentation(const Terrain& terrain, const RobotGeometry& geometry,
                      const CostModel& costs);

  // The paper's 15: 13 forward (2, 3, 4, 6, 8, ..., 24 cm) and 2 turning (+-15 deg, 4 cm); then
  // 3 that the walking controller executes as well and that move the body away from a wall
  // without turning its corners into it: 10 cm back, 10 cm wider (a side step out), 6 cm
  // narrower (the other foot in after it; or first, so that the weight never goes onto the
  // wall-side sole while it is nearest the wall). From a stance wider than nominal only the step
  // in follows (Apply): the walking controller fell when a forward or turning step came right
  // after a step out (crab walks along a wall: 3 of 5 seeds; 6 of 80 planned facility walks), and
  // never in the step-out, step-in pairs. (6 cm out walked the crab too, but the finer lattice
  // multiplied the search's states near walls 4 to 10 times.)
  // MultiRepGraph offers the 3 only beside a solid or bar (NearSolid, reach
  // MultiRepGraphOptions::short_step_reach): in the open they add nothing that turning and
  // walking forward cannot do, and would fill the lattice densely in the plane.
  static const std::vector<BipedPrimitive>& Primitives();
  static constexpr int kNumPaperPrimitives = 15;
  // Whether the walking body over either sole of `s` (the area it sweeps from one to the other at
  // the stance's heading), grown by `reach` (m), meets a solid or bar.
  bool NearSolid(const BipedState& s, double reach) const;
  // Whether `s` stands on level ground off the stairs (both soles at one height, none on a tread).
  bool LevelOffStairs(const BipedState& s);

  // A biped state with both feet at their continuous poses (snapped to the lattice, z from the
  // support). nullopt with `why` set if a foot is off support or in a crawl-only zone.
  std::optional<BipedState> MakeState(const FootPose& left, const FootPose& right, Foot pivot,
                                      bool free_pivot, const char** why = nullptr);

  // Whether `s` is a valid stance (footholds, feet apart, body box free). Feet in crawl-only
  // zones are invalid except for the start (the caller allows it explicitly).
  bool IsValid(const BipedState& s, bool allow_crawl_zone = false, const char** why = nullptr);

  // Successor of `s` when `moving` (kLeft/kRight) is placed by primitive p relative to the
  // other foot. nullopt if invalid. Sets *kind and *cost.
  // allow_crawl_zone: footholds in crawl-only zones count (see StepOnSpot).
  std::optional<BipedState> Apply(const BipedState& s, int moving, const BipedPrimitive& p,
                                  ActionKind* kind, double* cost, bool allow_crawl_zone = false);

  // A step that puts foot `moving` at `target` (sole centre and heading, world; z from the
  // support), on level ground, with the walking body's sweep free of everything: a step of a turn
  // on the spot. Footholds in crawl-only zones are allowed (the caller offers it only where the
  // robot already stands in one: MultiRepGraph's start spot). nullopt if invalid; kind kBipedTurn.
  std::optional<BipedState> StepOnSpot(const BipedState& s, int moving, const FootPose& target,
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
  // The overhangs a sole centred at (x, y) may have on a stair tread too shallow for the nominal
  // foothold (RobotGeometry::short_tread_overhang): the heel's facing up the flight, the toe's
  // facing down it; 0 where none is needed.
  struct ShortTreadOverhangs {
    double heel = 0.0, toe = 0.0;
  };
  ShortTreadOverhangs ShortTreadOverhangsAt(double x, double y) const;
  // The standing clearance of a state: standing box (no bars) and torso box over the midpoint.
  // `only`: the solids to test (Terrain::SolidsNear), all if null.
  bool BodyFree(const BipedState& s, const std::vector<int>* only = nullptr) const;
  // The walking body's sweep for the step from `s` to `n` (the foot `stay` holds): see the file
  // comment. Bars count only with include_bars.
  bool SweepFree(const BipedState& s, const BipedState& n, int stay, bool include_bars,
                 const std::vector<int>* only = nullptr) const;
  // The legs of stance s, and (with `moving` >= 0) that sole's way from `from`, free of
  // obstacles below the standing box (RobotGeometry::legs_margin).
  bool LegsFree(const BipedState& s, const BipedState* from = nullptr, int moving = -1);
  // A footstep landing at p (sole centre, world frame) on a stair tread takes the tread's heading
  // (yaw_bin); false when yaw_bin is further than kTreadSnapYaw from it (no foot lands turned
  // on a tread: see the .cc). *slide is the unit direction along which a missed foothold is
  // searched: across the tread, else the foot's heading.
  bool AlignWithTread(const Eigen::Vector2d& p, int* yaw_bin, Eigen::Vector2d* slide) const;

  const Terrain& terrain_;
  RobotGeometry geometry_;
  CostModel costs_;
  FlatMap64<CachedFoothold> footholds_;
  // Bounds of the walking body turned through +-d/2 half yaw bins, d = 0..kNumYawBins.
  std::array<Eigen::Vector2d, kNumYawBins + 1> turned_lo_, turned_hi_;
  // How far any body box checked for a step reaches from its centre (any heading), and the
  // solids near one step (scratch: each query owns its representation).
  double reach_ = 0.0;
  std::vector<int> near_;
  std::vector<int> near_obstacles_;
};

}  // namespace hmp::planner
