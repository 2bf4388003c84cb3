#include "planner/reps/terrain.h"

#include <algorithm>
#include <cmath>

namespace hmp::planner {
namespace {

constexpr double kTouchTolerance = 1e-3;  // boxes touching within 1 mm do not overlap

// Separating-axis test of two rectangles in the plane.
bool RectsOverlap(const Rect2& a, const Rect2& b) {
  if (!b.half_extents.allFinite() || !a.half_extents.allFinite()) return true;
  const Eigen::Vector2d d = b.center - a.center;
  const Eigen::Vector2d ax[2] = {{std::cos(a.yaw), std::sin(a.yaw)},
                                 {-std::sin(a.yaw), std::cos(a.yaw)}};
  const Eigen::Vector2d bx[2] = {{std::cos(b.yaw), std::sin(b.yaw)},
                                 {-std::sin(b.yaw), std::cos(b.yaw)}};
  for (const Eigen::Vector2d* axes : {ax, bx}) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d& n = axes[i];
      const double ra = a.half_extents.x() * std::abs(ax[0].dot(n)) +
                        a.half_extents.y() * std::abs(ax[1].dot(n));
      const double rb = b.half_extents.x() * std::abs(bx[0].dot(n)) +
                        b.half_extents.y() * std::abs(bx[1].dot(n));
      if (std::abs(d.dot(n)) >= ra + rb - kTouchTolerance) return false;
    }
  }
  return true;
}

}  // namespace

Terrain::Terrain(const WorldModel& world) : world_(world) {
  for (const CollisionObject& object : world.collision_geometry) {
    if (object.shape.type == ShapeType::kPlane) continue;  // a floor: nothing stands in it
    Solid solid;
    solid.bar = object.semantic == SemanticClass::kRung ||
                object.semantic == SemanticClass::kHandrail;
    if (auto footprint = UprightFootprint(object.shape)) {
      solid.area = footprint->area;
      solid.z_min = footprint->z_min;
      solid.z_max = footprint->z_max;
    } else {
      const Eigen::AlignedBox3d bounds = object.shape.Bounds();
      solid.area.center = bounds.center().head<2>();
      solid.area.half_extents = 0.5 * bounds.sizes().head<2>();
      solid.area.yaw = 0.0;
      solid.z_min = bounds.min().z();
      solid.z_max = bounds.max().z();
    }
    solids_.push_back(solid);
  }
}

std::optional<double> Terrain::FlatPatchHeight(double x, double y, double yaw,
                                               const Eigen::Vector2d& half) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Surface* face = nullptr;
  for (int i = 0; i < 5; ++i) {
    double lx = 0.0, ly = 0.0;
    if (i > 0) {
      lx = (i & 1) ? half.x() : -half.x();
      ly = (i & 2) ? half.y() : -half.y();
    }
    const double px = x + c * lx - s * ly, py = y + s * lx + c * ly;
    const Surface* here = world_.SupportAt(px, py);
    if (here == nullptr) return std::nullopt;
    if (face == nullptr) {
      face = here;
    } else if (std::abs(here->top_z - face->top_z) > 1e-6) {
      return std::nullopt;
    }
  }
  return face->top_z;
}

std::optional<FootholdCheck> Terrain::Foothold(double x, double y, double yaw,
                                               const Eigen::Vector2d& sole_half) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (int i = 0; i < 5; ++i) {
    double lx = 0.0, ly = 0.0;
    if (i > 0) {
      lx = (i & 1) ? sole_half.x() : -sole_half.x();
      ly = (i & 2) ? sole_half.y() : -sole_half.y();
    }
    if (world_.InCrawlZone(x + c * lx - s * ly, y + s * lx + c * ly)) return std::nullopt;
  }
  const auto z = FlatPatchHeight(x, y, yaw, sole_half);
  if (!z) return std::nullopt;
  if (!BoxFree({x, y}, yaw, -sole_half, sole_half, *z + 0.005, *z + 0.15, true)) {
    return std::nullopt;
  }
  FootholdCheck check;
  check.z = *z;
  const Surface* face = world_.SupportAt(x, y);
  check.on_stair = face >= world_.stair_treads.data() &&
                   face < world_.stair_treads.data() + world_.stair_treads.size();
  return check;
}

bool Terrain::BoxFree(const Eigen::Vector2d& c, double yaw, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi, double z_lo, double z_hi,
                      bool include_bars) const {
  Rect2 box;
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  box.center = c + Eigen::Vector2d(std::cos(yaw) * mid.x() - std::sin(yaw) * mid.y(),
                                   std::sin(yaw) * mid.x() + std::cos(yaw) * mid.y());
  box.half_extents = 0.5 * (hi - lo);
  box.yaw = yaw;
  for (const Solid& solid : solids_) {
    if (solid.bar && !include_bars) continue;
    if (solid.z_max <= z_lo + kTouchTolerance || solid.z_min >= z_hi - kTouchTolerance) continue;
    if (RectsOverlap(box, solid.area)) return false;
  }
  return true;
}

double Terrain::CoreLength(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           double margin) const {
  const double length = (b - a).norm();
  if (length <= 0.0) return 0.0;
  const double horizontal = (b - a).head<2>().norm();
  double inside = 0.0;
  for (const CrawlZone& zone : world_.crawl_zones) {
    const Eigen::Vector2d half = zone.area.half_extents - Eigen::Vector2d::Constant(margin);
    if (half.x() <= 0.0 || half.y() <= 0.0) continue;
    // Clip the segment (parameter t in [0, 1]) to the shrunk rectangle in its own frame.
    const double c = std::cos(zone.area.yaw), s = std::sin(zone.area.yaw);
    auto local = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector2d d = p.head<2>() - zone.area.center;
      return Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    };
    const Eigen::Vector2d p0 = local(a), p1 = local(b), d = p1 - p0;
    double t0 = 0.0, t1 = 1.0;
    bool empty = false;
    for (int k = 0; k < 2 && !empty; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        if (std::abs(p0[k]) > half[k]) empty = true;
        continue;
      }
      double ta = (-half[k] - p0[k]) / d[k], tb = (half[k] - p0[k]) / d[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 >= t1) empty = true;
    }
    if (!empty) inside += (t1 - t0) * length;
  }
  (void)horizontal;
  return inside;
}

bool Terrain::InCrawlCore(double x, double y, double margin) const {
  return world_.InCrawlZone(x, y, -margin);
}

}  // namespace hmp::planner

#include "planner/reps/rep_types.h"

namespace hmp::planner {
double LowerBoundTime(const Terrain& terrain, const CostModel& costs, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b) {
  const double length = (b - a).norm();
  const double slow = std::min(length, terrain.CoreLength(a, b, costs.crawl_core_margin));
  return slow / costs.max_crawl_speed + (length - slow) / costs.max_speed;
}
}  // namespace hmp::planner
