#pragma once
// Geometric queries the representations share, precomputed from a WorldModel: is a sole fully on
// one support face, is an upright (yaw-only) box around the robot free of world solids, is a
// point inside a crawl-only zone's core. Immutable after construction, shared across threads.
//
// Bodies are tested as upright boxes against each world solid's upright footprint: boxes rotated
// about z exactly, cylinders and capsules as the rectangle along their axis grown by the radius
// (over the bar's whole height range), spheres and tilted boxes by their axis-aligned bounds.
// Exact for walls, treads and platforms, conservative for bars, and no footprint depends on how
// the world is turned except the (small) spheres and tilted boxes.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "planner/world/world_model.h"

namespace hmp::planner {

struct FootholdCheck {
  double z = 0.0;  // height of the face the whole sole is on
  bool on_stair = false;
};

class Terrain {
 public:
  explicit Terrain(const WorldModel& world);

  const WorldModel& world() const { return world_; }

  // The sole (half extents `sole_half`, centre (x, y), heading yaw) lies on one walkable face:
  // its centre and corners all see the same highest face, none is in a crawl-only zone, and
  // the sole's volume (5 mm to 15 cm above the face), and the hook's ahead of it up to
  // `hook_ahead` from the centre (5 to 80 mm above the face), are free of solids. The heel may
  // overhang the face by `heel_overhang`, the toe by `toe_overhang` (the support test then
  // covers the rest of the sole). nullopt otherwise.
  std::optional<FootholdCheck> Foothold(double x, double y, double yaw,
                                        const Eigen::Vector2d& sole_half, double hook_ahead = 0.0,
                                        double heel_overhang = 0.0,
                                        double toe_overhang = 0.0) const;
  // The lower leg's band checked behind the heel (see Foothold): a riser rising there meets the
  // shin over the back of the plate.
  static constexpr double kLegBackMargin = 0.05;  // m

  // Height of the face under (x, y) if a sole-sized patch there is flat (used for crawl limbs,
  // which may stand in crawl zones). nullopt if off support or not flat.
  std::optional<double> FlatPatchHeight(double x, double y, double yaw,
                                        const Eigen::Vector2d& half) const;

  // True if the box {centre c, heading yaw, local x in [lo.x, hi.x], y in [lo.y, hi.y], world z
  // in [z_lo, z_hi]} overlaps no world solid. Bars (rungs, handrails) count only with
  // include_bars.
  bool BoxFree(const Eigen::Vector2d& c, double yaw, const Eigen::Vector2d& lo,
               const Eigen::Vector2d& hi, double z_lo, double z_hi, bool include_bars) const;
  // The same with the heading given as its cosine and sine. `only` (if given) restricts the test
  // to those solids (SolidsNear): the caller knows the others are out of reach.
  bool BoxFree(const Eigen::Vector2d& c, double cos_yaw, double sin_yaw, const Eigen::Vector2d& lo,
               const Eigen::Vector2d& hi, double z_lo, double z_hi, bool include_bars,
               const std::vector<int>* only = nullptr) const {
    return SweptBoxFree(c, c, cos_yaw, sin_yaw, lo, hi, z_lo, z_hi, include_bars, only);
  }
  // True if the box of BoxFree, carried without turning from centre c0 to c1, overlaps no world
  // solid anywhere on the way: the exact test of the swept area (the box's Minkowski sum with the
  // segment c0-c1, a convex hexagon) against each solid's footprint.
  bool SweptBoxFree(const Eigen::Vector2d& c0, const Eigen::Vector2d& c1, double cos_yaw,
                    double sin_yaw, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                    double z_lo, double z_hi, bool include_bars,
                    const std::vector<int>* only = nullptr) const;
  // Indices of the solids (bars included) whose bounds overlap the horizontal box [lo, hi] and
  // the height range (z_lo, z_hi): the only ones any test inside that region can meet.
  void SolidsNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo, double z_hi,
                  std::vector<int>* out) const;
  // The same restricted to obstacles (class obstacle: no support, tread, rung or handrail).
  void ObstaclesNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo, double z_hi,
                     std::vector<int>* out) const;

  // The stair tread whose face is the highest face at (x, y), in its own frame: `step` is the
  // unit direction across the tread (its shorter horizontal axis, the direction one climbs or
  // descends, either sign), `half_step` the tread's half depth along it. nullopt if the highest
  // face there is not a tread. Lets primitives align with treads, not with the world's axes.
  struct Tread {
    Eigen::Vector2d center, step;
    double half_step = 0.0, half_width = 0.0, top_z = 0.0;
  };
  std::optional<Tread> TreadAt(double x, double y) const;

  // Inside a crawl-only zone shrunk by `margin` (the CostModel's "crawl core").
  bool InCrawlCore(double x, double y, double margin) const;
  bool InCrawlZone(double x, double y) const { return world_.InCrawlZone(x, y); }
  // Length of the segment a-b (3D length, clipped in the horizontal plane) inside crawl-only
  // zones shrunk by `margin`.
  double CoreLength(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const;

 private:
  struct Solid {
    Rect2 area;
    Eigen::Vector2d axis[2];  // the rectangle's unit axes (precomputed: BoxFree is hot)
    Eigen::Vector2d lo, hi;   // its axis-aligned bounds, for a quick reject
    double z_min = 0.0, z_max = 0.0;
    bool bar = false;
    bool obstacle = false;  // class obstacle
  };
  // Walkable faces (supports and treads) with precomputed axes: SupportAt is the hottest query.
  struct Face {
    Eigen::Vector2d center, axis_x, half;
    double top_z = 0.0;
    bool stair = false;
  };
  // The highest face containing p (WorldModel::SupportAt without the trigonometry); -1 if none.
  int FaceAt(double x, double y) const;

  const WorldModel& world_;
  std::vector<Solid> solids_;
  std::vector<Face> faces_;
};

}  // namespace hmp::planner

namespace hmp::planner {
struct CostModel;
// The least time a representation's reference point needs to move along the segment a-b: its
// part inside crawl-only zone cores at CostModel::max_crawl_speed, the rest at max_speed.
// Every edge of the multi-representation graph costs at least this (docs/planner.md).
double LowerBoundTime(const Terrain& terrain, const CostModel& costs, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b);
}  // namespace hmp::planner
