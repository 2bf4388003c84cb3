#include "planner/world/world_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hmp::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Rotation entries closer than this to +-1 count as aligned: worlds are authored axis-aligned or
// by yaw only, and MuJoCo's quaternion normalisation leaves ~1e-16 noise.
constexpr double kAlignTolerance = 1e-6;

// Closest point to p on the segment [a, b].
Eigen::Vector3d ClosestOnSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

}  // namespace

int SemanticCode(SemanticClass semantic) { return static_cast<int>(semantic) + 1; }

std::optional<SemanticClass> SemanticClassFromCode(int code) {
  if (code < 1 || code > 6) return std::nullopt;
  return static_cast<SemanticClass>(code - 1);
}

const char* SemanticClassName(SemanticClass semantic) {
  switch (semantic) {
    case SemanticClass::kSupport:
      return "support";
    case SemanticClass::kStair:
      return "stair";
    case SemanticClass::kRung:
      return "rung";
    case SemanticClass::kHandrail:
      return "handrail";
    case SemanticClass::kCrawlZone:
      return "crawl_zone";
    case SemanticClass::kObstacle:
      return "obstacle";
  }
  return "unknown";
}

const char* ShapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::kPlane:
      return "plane";
    case ShapeType::kBox:
      return "box";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kCapsule:
      return "capsule";
    case ShapeType::kSphere:
      return "sphere";
  }
  return "unknown";
}

bool Shape::Contains(const Eigen::Vector3d& p, double margin) const {
  const Eigen::Vector3d l = rotation.transpose() * (p - position);
  switch (type) {
    case ShapeType::kBox:
      return (l.cwiseAbs() - size).maxCoeff() <= margin;
    case ShapeType::kSphere:
      return l.norm() <= size.x() + margin;
    case ShapeType::kCylinder:
      return l.head<2>().norm() <= size.x() + margin && std::abs(l.z()) <= size.y() + margin;
    case ShapeType::kCapsule: {
      const double z = std::clamp(l.z(), -size.y(), size.y());
      return (l - Eigen::Vector3d(0, 0, z)).norm() <= size.x() + margin;
    }
    case ShapeType::kPlane: {
      const bool in_x = size.x() <= 0.0 || std::abs(l.x()) <= size.x() + margin;
      const bool in_y = size.y() <= 0.0 || std::abs(l.y()) <= size.y() + margin;
      return in_x && in_y && l.z() <= margin;
    }
  }
  return false;
}

Eigen::AlignedBox3d Shape::Bounds() const {
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  const Eigen::Vector3d axis = rotation.col(2);
  switch (type) {
    case ShapeType::kBox:
      extent = rotation.cwiseAbs() * size;
      break;
    case ShapeType::kSphere:
      extent.setConstant(size.x());
      break;
    case ShapeType::kCylinder:
      for (int i = 0; i < 3; ++i) {
        const double c = std::abs(axis[i]);
        extent[i] = size.y() * c + size.x() * std::sqrt(std::max(0.0, 1.0 - c * c));
      }
      break;
    case ShapeType::kCapsule:
      extent = size.y() * axis.cwiseAbs() + Eigen::Vector3d::Constant(size.x());
      break;
    case ShapeType::kPlane:
      if (size.x() <= 0.0 || size.y() <= 0.0) {
        return Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-kInf),
                                   Eigen::Vector3d::Constant(kInf));
      }
      extent = rotation.cwiseAbs() * Eigen::Vector3d(size.x(), size.y(), 0.0);
      break;
  }
  return Eigen::AlignedBox3d(position - extent, position + extent);
}

bool Rect2::Contains(const Eigen::Vector2d& p, double margin) const {
  const Eigen::Vector2d d = p - center;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double lx = c * d.x() + s * d.y();
  const double ly = -s * d.x() + c * d.y();
  return std::abs(lx) <= half_extents.x() + margin && std::abs(ly) <= half_extents.y() + margin;
}

Eigen::AlignedBox2d Rect2::Bounds() const {
  if (!half_extents.allFinite()) {
    return Eigen::AlignedBox2d(Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf));
  }
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const Eigen::Vector2d extent(c * half_extents.x() + s * half_extents.y(),
                               s * half_extents.x() + c * half_extents.y());
  return Eigen::AlignedBox2d(center - extent, center + extent);
}

double Bar::DistanceToAxis(const Eigen::Vector3d& p) const {
  return (p - ClosestPointOnAxis(p)).norm();
}

Eigen::Vector3d Bar::ClosestPointOnAxis(const Eigen::Vector3d& p) const {
  return ClosestOnSegment(a, b, p);
}

std::optional<Footprint> UprightFootprint(const Shape& shape) {
  const Eigen::Matrix3d& r = shape.rotation;
  Footprint out;
  if (shape.type == ShapeType::kPlane) {
    if (r(2, 2) < 1.0 - kAlignTolerance) return std::nullopt;  // tilted or facing down
    out.area.center = shape.position.head<2>();
    out.area.half_extents = Eigen::Vector2d(shape.size.x() > 0.0 ? shape.size.x() : kInf,
                                            shape.size.y() > 0.0 ? shape.size.y() : kInf);
    out.area.yaw = std::atan2(r(1, 0), r(0, 0));
    out.z_min = out.z_max = shape.position.z();
    return out;
  }
  if (shape.type != ShapeType::kBox) return std::nullopt;
  // The local axis that points along world z (up or down) gives the height; the other two span
  // the footprint.
  int k = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(r(2, i)) >= 1.0 - kAlignTolerance) k = i;
  }
  if (k < 0) return std::nullopt;
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  out.area.center = shape.position.head<2>();
  out.area.half_extents = Eigen::Vector2d(shape.size[i], shape.size[j]);
  out.area.yaw = std::atan2(r(1, i), r(0, i));
  out.z_min = shape.position.z() - shape.size[k];
  out.z_max = shape.position.z() + shape.size[k];
  return out;
}

std::optional<Bar> BarFromShape(const std::string& name, const Shape& shape) {
  if (shape.type != ShapeType::kCylinder && shape.type != ShapeType::kCapsule) return std::nullopt;
  Bar bar;
  bar.name = name;
  const Eigen::Vector3d half = shape.size.y() * shape.rotation.col(2);
  bar.a = shape.position - half;
  bar.b = shape.position + half;
  bar.radius = shape.size.x();
  return bar;
}

const Surface* WorldModel::SupportAt(double x, double y, double margin, double max_z) const {
  const Surface* best = nullptr;
  const Eigen::Vector2d p(x, y);
  for (const auto* list : {&supports, &stair_treads}) {
    for (const Surface& s : *list) {
      if (s.top_z > max_z || !s.area.Contains(p, margin)) continue;
      if (best == nullptr || s.top_z > best->top_z) best = &s;
    }
  }
  return best;
}

std::optional<double> WorldModel::SupportHeightAt(double x, double y, double margin,
                                                  double max_z) const {
  const Surface* s = SupportAt(x, y, margin, max_z);
  if (s == nullptr) return std::nullopt;
  return s->top_z;
}

bool WorldModel::InCrawlZone(double x, double y, double margin) const {
  const Eigen::Vector2d p(x, y);
  return std::any_of(crawl_zones.begin(), crawl_zones.end(),
                     [&](const CrawlZone& z) { return z.area.Contains(p, margin); });
}

bool WorldModel::InObstacle(const Eigen::Vector3d& p, double margin) const {
  return std::any_of(obstacles.begin(), obstacles.end(),
                     [&](const Obstacle& o) { return o.shape.Contains(p, margin); });
}

std::vector<Bar> WorldModel::RungsSortedByHeight() const {
  std::vector<Bar> sorted = rungs;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Bar& l, const Bar& r) { return l.Midpoint().z() < r.Midpoint().z(); });
  return sorted;
}

const Eigen::Vector3d& WorldModel::Goal(const std::string& name) const {
  const auto it = goals.find(name);
  if (it == goals.end()) {
    std::string known;
    for (const auto& [goal_name, unused] : goals) known += (known.empty() ? "" : ", ") + goal_name;
    throw std::out_of_range("world has no goal '" + name +
                            "' (goals: " + (known.empty() ? "none" : known) + ")");
  }
  return it->second;
}

Eigen::AlignedBox3d WorldModel::Bounds() const {
  Eigen::AlignedBox3d box;  // empty
  for (const CollisionObject& o : collision_geometry) {
    const Eigen::AlignedBox3d b = o.shape.Bounds();
    if (b.min().allFinite() && b.max().allFinite()) box.extend(b);
  }
  for (const CrawlZone& z : crawl_zones) {
    const Eigen::AlignedBox2d b = z.area.Bounds();
    if (!b.min().allFinite() || !b.max().allFinite()) continue;
    box.extend(Eigen::Vector3d(b.min().x(), b.min().y(), z.z_min));
    box.extend(Eigen::Vector3d(b.max().x(), b.max().y(), z.z_max));
  }
  for (const auto& [name, position] : goals) box.extend(position);
  return box;
}

WorldModel TransformWorld(const WorldModel& world, double yaw, const Eigen::Vector2d& offset) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t(offset.x(), offset.y(), 0.0);
  auto point = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return r * p + t; };
  auto shape = [&](Shape* s) {
    s->position = point(s->position);
    s->rotation = r * s->rotation;
  };
  auto rect = [&](Rect2* a) {
    a->center = (r.topLeftCorner<2, 2>() * a->center + offset).eval();
    a->yaw = std::remainder(a->yaw + yaw, 2.0 * M_PI);
  };
  WorldModel out = world;
  for (auto* list : {&out.supports, &out.stair_treads}) {
    for (Surface& s : *list) {
      rect(&s.area);
      shape(&s.shape);
    }
  }
  for (auto* list : {&out.rungs, &out.handrails}) {
    for (Bar& b : *list) {
      b.a = point(b.a);
      b.b = point(b.b);
    }
  }
  for (CrawlZone& z : out.crawl_zones) rect(&z.area);
  for (Obstacle& o : out.obstacles) shape(&o.shape);
  for (CollisionObject& c : out.collision_geometry) shape(&c.shape);
  for (auto& [name, p] : out.goals) p = point(p);
  return out;
}

}  // namespace hmp::planner
