#pragma once
// The planner's view of a world: walkable surfaces, stairs, rungs and rails to hook, crawl-only
// zones, obstacles and goals, plus every collidable shape. Built once per world (by
// sim/world_loader.h from the MJCF, or by hand in tests) and then shared read-only by queries.
// MuJoCo-free. World frame: z up, metres, radians.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hmp::planner {

// What a world geom means to the planner. In MJCF this is the geom's default class; mjModel keeps
// it as the code in geom_user[0] (see SemanticCode).
enum class SemanticClass { kSupport, kStair, kRung, kHandrail, kCrawlZone, kObstacle };

// geom_user[0] codes written by the worlds' default classes. 0 marks robot or untagged geoms.
inline constexpr int kNoSemanticCode = 0;
int SemanticCode(SemanticClass semantic);                      // support=1 ... obstacle=6
std::optional<SemanticClass> SemanticClassFromCode(int code);  // nullopt for 0 or unknown codes
const char* SemanticClassName(SemanticClass semantic);         // the MJCF class name, e.g. "rung"

enum class ShapeType { kPlane, kBox, kCylinder, kCapsule, kSphere };
const char* ShapeTypeName(ShapeType type);

// A primitive in the world frame, sizes as in MuJoCo:
//   box: half extents (x, y, z); cylinder, capsule: (radius, half length of the axis, 0), axis is
//   the local z; sphere: (radius, 0, 0); plane: (half x, half y, 0) of its finite patch, 0 meaning
//   unbounded, normal is the local z.
struct Shape {
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // world_R_shape
  Eigen::Vector3d size = Eigen::Vector3d::Zero();

  // True if p is inside the solid grown by margin (planes: below the surface within its patch).
  bool Contains(const Eigen::Vector3d& p, double margin = 0.0) const;
  // World-frame bounding box; unbounded planes give infinite extents.
  Eigen::AlignedBox3d Bounds() const;
};

// A rectangle in the xy plane: centre, half extents along its own axes, yaw of its x axis.
struct Rect2 {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();  // may be +inf (unbounded plane)
  double yaw = 0.0;

  // True if p lies within the rectangle grown by margin (negative margin shrinks it).
  bool Contains(const Eigen::Vector2d& p, double margin = 0.0) const;
  Eigen::AlignedBox2d Bounds() const;
};

// A horizontal walkable face: the floor, a platform top, or one stair tread.
struct Surface {
  std::string name;
  Rect2 area;          // the face's footprint
  double top_z = 0.0;  // height of the face
  Shape shape;         // the solid it is the top of
};

// A cylinder to hook or grasp (rung, handrail, stile): its axis from a to b and its radius.
struct Bar {
  std::string name;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;

  Eigen::Vector3d Midpoint() const { return 0.5 * (a + b); }
  double Length() const { return (b - a).norm(); }
  // Distance from p to the axis segment (not to the surface).
  double DistanceToAxis(const Eigen::Vector3d& p) const;
  // Closest point to p on the axis segment.
  Eigen::Vector3d ClosestPointOnAxis(const Eigen::Vector3d& p) const;
};

// Crawl-only hazard: the robot may cross this footprint only in the crawl mode. The zone applies
// over its whole xy footprint; [z_min, z_max] is the marker's vertical extent as authored (a thin
// slab on the floor it marks).
struct CrawlZone {
  std::string name;
  Rect2 area;
  double z_min = 0.0;
  double z_max = 0.0;
};

struct Obstacle {
  std::string name;
  Shape shape;
};

// One collidable world shape, for collision checking (FCL) by the kinematics layer.
struct CollisionObject {
  std::string name;
  SemanticClass semantic = SemanticClass::kObstacle;
  Shape shape;
};

// The horizontal footprint and vertical extent of an upright box (one local axis along world z, in
// either direction) or of an upward-facing plane (z_min = z_max = its height, an unbounded plane
// gives infinite half extents); nullopt for any other shape or a tilted one (tolerance: 1e-6 in the
// rotation's entries).
struct Footprint {
  Rect2 area;
  double z_min = 0.0;
  double z_max = 0.0;
};
std::optional<Footprint> UprightFootprint(const Shape& shape);

// The axis of a cylinder or capsule as a Bar; nullopt for other shapes.
std::optional<Bar> BarFromShape(const std::string& name, const Shape& shape);

struct WorldModel {
  std::vector<Surface> supports;      // floor and platforms (class support)
  std::vector<Surface> stair_treads;  // class stair, ordered by top_z ascending (then by name)
  std::vector<Bar> rungs;             // class rung, in model order
  std::vector<Bar> handrails;         // class handrail (rails, stiles, grab bars)
  std::vector<CrawlZone> crawl_zones;
  std::vector<Obstacle> obstacles;
  std::map<std::string, Eigen::Vector3d> goals;  // site name (e.g. "goal_top") -> position
  // Every world shape that makes contact: supports, treads, rungs, handrails and obstacles (crawl
  // zones are semantic only and not listed).
  std::vector<CollisionObject> collision_geometry;

  // Height of the highest walkable face (support or tread) whose footprint contains (x, y) grown
  // by margin; nullopt if none. Faces above max_z are skipped, which asks "what is under a point at
  // height max_z" (e.g. the mid platform below an overhang).
  std::optional<double> SupportHeightAt(
      double x, double y, double margin = 0.0,
      double max_z = std::numeric_limits<double>::infinity()) const;
  // The face SupportHeightAt picked, or nullptr.
  const Surface* SupportAt(double x, double y, double margin = 0.0,
                           double max_z = std::numeric_limits<double>::infinity()) const;
  // True if (x, y) lies in a crawl zone's footprint grown by margin.
  bool InCrawlZone(double x, double y, double margin = 0.0) const;
  // True if p is inside an obstacle grown by margin (supports and treads are not obstacles: a
  // point below a platform top is not reported here).
  bool InObstacle(const Eigen::Vector3d& p, double margin = 0.0) const;
  // Rungs ordered by the height of their axis midpoint, lowest first.
  std::vector<Bar> RungsSortedByHeight() const;
  // The goal's position; throws std::out_of_range naming the goal and the ones that exist.
  const Eigen::Vector3d& Goal(const std::string& name) const;
  // Bounding box of all finite geometry (collision geometry, crawl zones, goals). Unbounded planes
  // are left out so the box stays finite; empty box for an empty world.
  Eigen::AlignedBox3d Bounds() const;
};

// The world turned by `yaw` about +z and then moved by `offset`: p' = R(yaw) p + offset for every
// shape, face, bar, crawl zone and goal (names and order kept). Heights are unchanged. Nothing in
// the planner may behave differently on the result (tests/unit/world_transform_test.cc).
WorldModel TransformWorld(const WorldModel& world, double yaw, const Eigen::Vector2d& offset);

}  // namespace hmp::planner
