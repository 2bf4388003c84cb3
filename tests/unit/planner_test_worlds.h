#pragma once
// Small hand-built worlds for the phase-1 planner's unit tests (no MuJoCo).

#include "planner/world/world_model.h"

namespace hmp::planner::testing {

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
