#pragma once
// What the low-dimensional representations share: the paper's discretisation (1 cm, 5 degrees),
// the cost model (seconds, see docs/planner.md), the robot's nominal geometry in each mode, and
// the action kinds with their executability.

#include <Eigen/Core>
#include <array>
#include <vector>
#include <cmath>
#include <cstdint>

namespace hmp::planner {

class RobotModel;

// Discretisation of every representation (paper, Section "Low-Dimensional Representations").
inline constexpr double kCellSize = 0.01;                 // m
inline constexpr int kNumYawBins = 72;                    // 5 degrees
inline constexpr double kYawStep = 2.0 * M_PI / kNumYawBins;

inline int ToCell(double v) { return static_cast<int>(std::lround(v / kCellSize)); }
inline double FromCell(int c) { return c * kCellSize; }
inline int ToYawBin(double yaw) {
  int b = static_cast<int>(std::lround(yaw / kYawStep)) % kNumYawBins;
  return b < 0 ? b + kNumYawBins : b;
}
inline double FromYawBin(int b) { return b * kYawStep; }
inline int WrapYawBin(int b) { return ((b % kNumYawBins) + kNumYawBins) % kNumYawBins; }
// cos and sin of half-bin headings (index 2 * bin or 2 * bin + 1), precomputed: successor
// generation evaluates them for every footstep.
struct YawTrig {
  std::array<double, 2 * kNumYawBins> cos, sin;
};
inline const YawTrig& HalfBinTrig() {
  static const YawTrig table = [] {
    YawTrig t;
    for (int i = 0; i < 2 * kNumYawBins; ++i) {
      t.cos[i] = std::cos(0.5 * i * kYawStep);
      t.sin[i] = std::sin(0.5 * i * kYawStep);
    }
    return t;
  }();
  return table;
}

// Smallest absolute difference of two yaw bins, in bins.
inline int YawBinDistance(int a, int b) {
  const int d = WrapYawBin(a - b);
  return d > kNumYawBins / 2 ? kNumYawBins - d : d;
}

// Cost model: every edge costs the time (s) its controller needs, and never less than the time
// the representation's reference point needs at the fastest speed allowed where it moves
// (CostModel::LowerBoundTime). That floor is what makes the grid anchor heuristic admissible
// across representations (docs/planner.md, "Admissibility").
struct CostModel {
  double max_speed = 0.45;        // m/s, bound on any reference point's speed outside crawl zones
  double max_crawl_speed = 0.025;  // m/s, bound inside crawl-only zones (crawling is 1.5 m/min)
  // Crawl-only zones shrunk by this margin (their "core") are where no biped reference point
  // (feet midpoint) can be: the soles stay outside zones and the feet at most kMaxFeetSeparation
  // apart, so a midpoint is at most 0.25 - 0.065 m deep. Any margin keeps the anchor admissible;
  // this one is the smallest that never inflates a footstep's cost.
  double crawl_core_margin = 0.2;

  double step_time = 0.6;         // one flat footstep or turning step
  double stair_step_time = 1.2;   // one footstep that changes height (stairs)
  double stance_time = 1.2;       // squaring up / walking into a ladder stance (special states)
  double crawl_move_time = 4.0;   // 10 cm crawling forward or back
  double crawl_turn_time = 6.0;   // 45 degrees turn in place on all fours
  double kneel_time = 12.0;       // biped -> crawl
  double stand_time = 12.0;       // crawl -> biped
  double rung_time = 4.0;         // all four limbs one rung up or down
  double mount_time = 8.0;        // biped (or crawl) stance -> hooks on the lowest rung
  double dismount_time = 10.0;    // top of the ladder -> standing on the platform
};

// Nominal geometry of the robot in each mode, in the mode's heading frame (x forward, y left,
// z up from the support). Defaults follow tools/model/gen_mhi_humanoid.py; FromRobot() measures
// them by forward kinematics of the stand and crawl keyframes.
struct RobotGeometry {
  // Standing.
  double foot_separation = 0.22;                  // lateral distance of the sole centres
  Eigen::Vector2d sole_half{0.12, 0.065};          // sole plate half extents (x, y)
  // The foot's hook sticks out ahead of the plate, low over the face (models/mhi_humanoid.urdf:
  // its tip reaches 0.193 m ahead of the sole centre, 7 to 73 mm above the face): a foothold must
  // keep it out of the riser ahead (tracking found phase-1 footsteps whose hooks were 5 cm inside
  // the first stair riser).
  double hook_ahead = 0.195;  // m, ahead of the sole centre (FromRobot: the tip + 2 mm)
  // With the hook, a foot is 0.315 m long, more than a 0.30 m tread: the heel may overhang the
  // face's back edge by this much (the stairs_up fixture executes 20/20 with 3 cm).
  double heel_overhang = 0.03;  // m
  // On a tread shallower than the foot needs, a sole may overhang by what the tread lacks plus
  // 1 cm of room for the lattice, up to this. Facing up the flight the heel (the sole less the
  // nominal overhang, plus the hook ahead: 0.285 m; 4.5 cm on 0.28 m treads); facing down the
  // toe, over the nose (the sole and the leg's 5 cm band behind the heel, clear of the riser
  // behind: 0.29 m; 2 cm on 0.28 m treads). Everywhere at 5 cm (tried before), the feet on
  // 0.30 m treads moved back and two worlds that executed at 3 cm fell.
  double short_tread_overhang = 0.06;  // m
  // Upright boxes above the legs (stand_body_bottom above the lower foot to stand_body_top above
  // the higher), all in heading frames, x forward, y left.
  //
  // The walking body: the standing upper body (torso, head, hanging arms with their hooks and
  // plates) about the COM, in the torso's heading frame, from the stand keyframe's collision
  // geometry (FromRobot: x -0.199...+0.135 m, y +-0.335 m) grown by walk_body_margin. The walking
  // controller carries it over the stance sole with its COM (quasi-static gait: the COM shifts
  // from sole to sole at the heading the last swing left, then the torso turns to the feet's mean
  // heading over the stance sole during the swing), so every footstep checks the area this box
  // sweeps along that motion (BipedRepresentation). The margin holds what the physics adds to the
  // keyframe's geometry, measured with sim/clearance_monitor beside a wall over 20 perturbed seeds
  // (start pose +-2 cm / 3 deg, gains, friction): the arms came up to 4.7 cm further out than the
  // box placed over the sole centre (roll sway when the stance leg takes the load and when a wide
  // step lands, and the start offset the controller re-anchors on): 6 cm leaves 1.3 cm to spare.
  Eigen::Vector2d walk_body_min{-0.259, -0.395};
  Eigen::Vector2d walk_body_max{0.195, 0.395};
  double walk_body_margin = 0.06;
  // The standing clearance of every biped state: this box over the feet midpoint is free of every
  // solid but bars (its inradius is the heuristic grid's clearance argument, docs/planner.md
  // "Admissibility"), and the torso box over the midpoint free of bars too. Handrails and rungs
  // are there to be held: a footstep whose walking body meets one while this torso box clears it
  // is valid but not executable as a walk (kBipedBarStep: phase 2 moves the arms), so that the
  // robot fits between a staircase's handrails and a ladder's grab rails.
  Eigen::Vector2d stand_body_half{0.33, 0.37};
  Eigen::Vector2d stand_torso_half{0.16, 0.25};
  double stand_body_bottom = 0.35;                // above the lower foot
  // Below the standing box only each sole's own leg band was checked (Terrain::Foothold), so a
  // low obstacle between wide-apart feet or on a moving sole's way went unseen (a planned walk
  // swung a foot past a post 0.3 m high and the knee hit it in physics). The legs: the hull of a
  // stance's two soles, and the moving sole's way, grown by this, from legs_bottom above the
  // lower foot up to the standing box, free of obstacles (class obstacle: treads and supports are
  // what the soles stand on or next to). The knee link came 2.2 cm inside its sole's inner edge
  // at that contact; plus 3 cm clearance.
  double legs_margin = 0.05;
  double legs_bottom = 0.02;
  double stand_body_top = 1.75;                   // above the higher foot
  // Crawling. Offsets from the COM (the crawl state) to things, heading frame.
  std::array<Eigen::Vector2d, 4> crawl_sole{{{-0.31, 0.11}, {-0.31, -0.11}, {0.23, 0.27},
                                             {0.23, -0.27}}};  // legs then arms (limb order)
  double crawl_com_height = 0.51;                 // COM above the support
  Eigen::Vector2d crawl_box_min{-0.44, -0.38};     // body + limbs bounding box
  Eigen::Vector2d crawl_box_max{0.56, 0.38};
  double crawl_box_bottom = 0.12;                 // above the support (clear of the floor)
  double crawl_box_top = 0.82;
  // Kneeling down (and standing up, the same motion backwards) sweeps the upper body forward over
  // the feet: per height band above the floor, the box (stance frame: x ahead of the feet
  // midpoint, y to the left) the nominal kneel's geometry fills, grown by `kneel_margin`, must be
  // free of every solid, bars included. Measured by FK of planner/fullbody/kneeling.h's motion in
  // FromRobot(); empty (unchecked) without a robot model.
  struct SweepBand {
    double z_lo = 0.0, z_hi = 0.0;
    Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
  };
  std::vector<SweepBand> kneel_sweep;
  double kneel_margin = 0.05;  // m: the robot lags its plan (tracking keeps 0.03 m itself)
  // Ladder: hands this many rungs above the feet; hook offsets along the rung from its middle.
  int hand_rung_offset = 3;
  double ladder_foot_spread = 0.11;
  double ladder_hand_spread = 0.27;
  double ladder_stance_distance = 0.40;  // feet midpoint in front of the rung line at the base
  double ladder_top_distance = 0.45;     // feet midpoint behind the rung line after dismount

  static RobotGeometry FromRobot(const RobotModel& robot);
};

// Which foot or limb.
inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;
inline constexpr double kMaxFeetSeparation = 0.5;  // m, checked for every biped state
inline constexpr double kMaxStepHeight = 0.21;     // m, one stair riser (1/6 m) with slack

// Every edge of the multi-representation graph is one of these. Executability (can a controller
// run it as is) is a property of the kind.
enum class ActionKind : std::int8_t {
  kBipedStep,         // forward primitive on flat ground
  kBipedTurn,         // turning primitive on flat ground
  kBipedStairStep,    // either primitive changing height (stairs): phase 2 resolves it
  kSquareUp,          // biped -> special squared stance (projects into crawl)
  kLadderStance,      // biped -> special stance at a ladder's foot (projects into ladder)
  kKneel,             // special squared stance -> crawl
  kCrawlForward,
  kCrawlBackward,
  kCrawlTurn,
  kCrawlLadderStance,  // crawl -> special crawl pose at a ladder's foot (projects into ladder)
  kStandUp,            // crawl -> biped
  kLadderUp,
  kLadderDown,
  kMount,          // special stance (biped or crawl) -> ladder, lowest rung
  kDismountTop,    // ladder -> biped on the platform the ladder leads to
  kDismountBottom,  // ladder, lowest rung -> biped at its foot
  kBipedBarStep,    // flat footstep whose walking body (hanging arms) meets a bar the torso clears
  kNumKinds
};

const char* ToString(ActionKind kind);
// True when a controller (walking, crawling, ladder) executes the action directly. Steps that
// change height are not (the walking controller needs even terrain), nor steps whose hanging
// arms would touch a handrail or rung (phase 2 moves the arms).
inline bool IsExecutable(ActionKind kind) {
  return kind != ActionKind::kBipedStairStep && kind != ActionKind::kBipedBarStep;
}

}  // namespace hmp::planner
