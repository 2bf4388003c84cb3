#pragma once
// Small hand-built worlds for the planner's unit tests (no MuJoCo), and the robot model.

#include <string>

#include "planner/kinematics/robot_model.h"
#include "planner/world/world_model.h"

namespace hmp::planner::testing {

// The MHI humanoid's URDF, loaded once per test binary.
inline const RobotModel& Robot() {
  static const RobotModel model =
      RobotModel::LoadUrdf(std::string(HMP_SOURCE_DIR) + "/models/mhi_humanoid.urdf");
  return model;
}

inline Surface Box(const std::string& name, double cx, double cy, double hx, double hy,
                   double top) {
  Surface s;
  s.name = name;
  s.area.center = {cx, cy};
  s.area.half_extents = {hx, hy};
  s.top_z = top;
  s.shape.type = ShapeType::kBox;
  s.shape.position = {cx, cy, top / 2.0};
  s.shape.size = {hx, hy, top / 2.0};
  return s;
}

// A finite floor (plane patch) x in [x0, x1], y in [y0, y1] at z = 0.
inline WorldModel FlatWorld(double x0, double x1, double y0, double y1) {
  WorldModel w;
  Surface floor;
  floor.name = "floor";
  floor.area.center = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  floor.area.half_extents = {0.5 * (x1 - x0), 0.5 * (y1 - y0)};
  floor.top_z = 0.0;
  floor.shape.type = ShapeType::kPlane;
  floor.shape.position = {floor.area.center.x(), floor.area.center.y(), 0.0};
  floor.shape.size = {floor.area.half_extents.x(), floor.area.half_extents.y(), 0.0};
  w.supports.push_back(floor);
  w.collision_geometry.push_back({"floor", SemanticClass::kSupport, floor.shape});
  return w;
}

inline void AddCrawlZone(WorldModel* w, double x0, double x1, double y0, double y1) {
  CrawlZone z;
  z.name = "zone";
  z.area.center = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  z.area.half_extents = {0.5 * (x1 - x0), 0.5 * (y1 - y0)};
  z.z_max = 0.01;
  w->crawl_zones.push_back(z);
}

inline void AddObstacle(WorldModel* w, const std::string& name, double cx, double cy, double cz,
                        double hx, double hy, double hz) {
  Obstacle o;
  o.name = name;
  o.shape.type = ShapeType::kBox;
  o.shape.position = {cx, cy, cz};
  o.shape.size = {hx, hy, hz};
  w->obstacles.push_back(o);
  w->collision_geometry.push_back({name, SemanticClass::kObstacle, o.shape});
}

// A straight handrail (class handrail) of radius 0.02 from a to b.
inline void AddHandrail(WorldModel* w, const std::string& name, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  Bar rail;
  rail.name = name;
  rail.a = a;
  rail.b = b;
  rail.radius = 0.02;
  w->handrails.push_back(rail);
  Shape shape;
  shape.type = ShapeType::kCylinder;
  shape.position = 0.5 * (a + b);
  shape.rotation =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
  shape.size = {0.02, 0.5 * (b - a).norm(), 0.0};
  w->collision_geometry.push_back({name, SemanticClass::kHandrail, shape});
}

// A stair tread (class stair): a support face the biped snaps its steps onto.
inline void AddStairTread(WorldModel* w, const std::string& name, double cx, double cy, double hx,
                          double hy, double top) {
  Surface s = Box(name, cx, cy, hx, hy, top);
  w->stair_treads.push_back(s);
  w->collision_geometry.push_back({name, SemanticClass::kStair, s.shape});
}

inline void AddPlatform(WorldModel* w, const std::string& name, double cx, double cy, double hx,
                        double hy, double top) {
  Surface s = Box(name, cx, cy, hx, hy, top);
  w->supports.push_back(s);
  w->collision_geometry.push_back({name, SemanticClass::kSupport, s.shape});
}

// Ladder along x in [x0, x1] at y, rungs from z0 every dz, n rungs, with stiles reaching
// 1 m above the top rung (hand holds above it).
inline void AddLadder(WorldModel* w, double x0, double x1, double y, double z0, double dz, int n) {
  for (int k = 0; k < n; ++k) {
    Bar b;
    b.name = "rung_" + std::to_string(k);
    b.a = {x0, y, z0 + k * dz};
    b.b = {x1, y, z0 + k * dz};
    b.radius = 0.02;
    w->rungs.push_back(b);
    Shape s;
    s.type = ShapeType::kCylinder;
    s.position = b.Midpoint();
    s.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    s.size = {0.02, 0.5 * (x1 - x0), 0.0};
    w->collision_geometry.push_back({b.name, SemanticClass::kRung, s});
  }
  for (double x : {x0 - 0.02, x1 + 0.02}) {
    Bar stile;
    stile.name = "stile";
    stile.a = {x, y, z0 - 0.3};
    stile.b = {x, y, z0 + (n - 1) * dz + 1.0};
    stile.radius = 0.02;
    w->handrails.push_back(stile);
  }
}

}  // namespace hmp::planner::testing

namespace hmp::planner::testing {

// A frame on the floor: origin (ox, oy), x axis at heading yaw. Builds the world geometry of
// the turned and moved worlds below (so a test can check that nothing depends on the axes).
struct Frame2 {
  double ox = 0.0, oy = 0.0, yaw = 0.0;
  Eigen::Vector2d Point(double u, double v) const {
    return Eigen::Vector2d(ox, oy) + Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(u, v);
  }
};

// An upright box of half extents (hu, hv, hz) centred at (u, v, cz) in the frame, turned with it.
inline Shape FrameBox(const Frame2& f, double u, double v, double cz, double hu, double hv,
                      double hz) {
  Shape s;
  s.type = ShapeType::kBox;
  const Eigen::Vector2d c = f.Point(u, v);
  s.position = {c.x(), c.y(), cz};
  s.rotation = Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.size = {hu, hv, hz};
  return s;
}

// The crawl passage of worlds/crawl.xml, in frame f: a floor (plane patch) u in [-3, 5],
// v in [-3, 3]; a passage u in [0, 2.5] between walls with inner faces at v = +-0.8 (1.1 m
// high) under a ceiling slab at z in [ceiling_z, ceiling_z + 0.1] that covers the walls; a
// crawl-only zone on the passage floor; a front wall (u in [-0.2, 0], |v| in [1, 3], 2 m high)
// that leaves the passage the only way from u < 0 to u > 2.5.
inline WorldModel CeilingPassageWorld(const Frame2& f, double ceiling_z = 1.0) {
  WorldModel w;
  Surface floor;
  floor.name = "floor";
  floor.area.center = f.Point(1.0, 0.0);
  floor.area.half_extents = {4.0, 3.0};
  floor.area.yaw = f.yaw;
  floor.top_z = 0.0;
  floor.shape.type = ShapeType::kPlane;
  floor.shape.position = {floor.area.center.x(), floor.area.center.y(), 0.0};
  floor.shape.rotation = Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  floor.shape.size = {4.0, 3.0, 0.0};
  w.supports.push_back(floor);
  w.collision_geometry.push_back({"floor", SemanticClass::kSupport, floor.shape});
  auto obstacle = [&w](const std::string& name, const Shape& s) {
    w.obstacles.push_back({name, s});
    w.collision_geometry.push_back({name, SemanticClass::kObstacle, s});
  };
  obstacle("wall_left", FrameBox(f, 1.25, 0.9, 0.55, 1.25, 0.1, 0.55));
  obstacle("wall_right", FrameBox(f, 1.25, -0.9, 0.55, 1.25, 0.1, 0.55));
  obstacle("ceiling", FrameBox(f, 1.25, 0.0, ceiling_z + 0.05, 1.25, 1.0, 0.05));
  obstacle("front_left", FrameBox(f, -0.1, 2.0, 1.0, 0.1, 1.0, 1.0));
  obstacle("front_right", FrameBox(f, -0.1, -2.0, 1.0, 0.1, 1.0, 1.0));
  CrawlZone zone;
  zone.name = "passage";
  zone.area.center = f.Point(1.25, 0.0);
  zone.area.half_extents = {1.25, 0.8};
  zone.area.yaw = f.yaw;
  zone.z_max = 0.01;
  w.crawl_zones.push_back(zone);
  return w;
}

}  // namespace hmp::planner::testing
