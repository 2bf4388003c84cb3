#include "planner/reps/terrain.h"

#include <algorithm>
#include <cmath>

namespace hmp::planner {
namespace {

constexpr double kTouchTolerance = 1e-3;  // boxes touching within 1 mm do not overlap

// Separating-axis test of two rectangles in the plane, given their centres, unit axes and half
// extents.
bool RectsOverlap(const Eigen::Vector2d& ca, const Eigen::Vector2d* ax, const Eigen::Vector2d& ha,
                  const Eigen::Vector2d& cb, const Eigen::Vector2d* bx,
                  const Eigen::Vector2d& hb) {
  const Eigen::Vector2d d = cb - ca;
  for (const Eigen::Vector2d* axes : {ax, bx}) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d& n = axes[i];
      const double ra = ha.x() * std::abs(ax[0].dot(n)) + ha.y() * std::abs(ax[1].dot(n));
      const double rb = hb.x() * std::abs(bx[0].dot(n)) + hb.y() * std::abs(bx[1].dot(n));
      if (std::abs(d.dot(n)) >= ra + rb - kTouchTolerance) return false;
    }
  }
  return true;
}

// The upright footprint of a cylinder or capsule: the rectangle along its axis's horizontal
// projection, grown by the radius, with the vertical extent of the whole solid. It contains the
// solid (a disc of radius r stays within r of the axis). Unlike the axis-aligned bounds, it does
// not grow when the bar is turned about z: a handrail at 37 degrees keeps its 5 cm width instead of
// a 0.9 m square that closes a staircase (issue 8 item 5).
std::optional<Footprint> BarFootprint(const Shape& shape) {
  if (shape.type != ShapeType::kCylinder && shape.type != ShapeType::kCapsule) return std::nullopt;
  const Eigen::Vector3d half = shape.size.y() * shape.rotation.col(2);
  const double r = shape.size.x();
  const Eigen::Vector2d h = half.head<2>();
  Footprint out;
  out.area.center = shape.position.head<2>();
  const double len = h.norm();
  out.area.yaw = len > 1e-9 ? std::atan2(h.y(), h.x()) : 0.0;
  out.area.half_extents = {len + r, r};
  out.z_min = shape.position.z() - std::abs(half.z()) - r;
  out.z_max = shape.position.z() + std::abs(half.z()) + r;
  return out;
}

}  // namespace

int Terrain::FaceAt(double x, double y) const {
  int best = -1;
  for (int i = 0; i < static_cast<int>(faces_.size()); ++i) {
    const Face& f = faces_[i];
    const double dx = x - f.center.x(), dy = y - f.center.y();
    const double lx = f.axis_x.x() * dx + f.axis_x.y() * dy;
    const double ly = -f.axis_x.y() * dx + f.axis_x.x() * dy;
    if (std::abs(lx) > f.half.x() || std::abs(ly) > f.half.y()) continue;
    if (best < 0 || f.top_z > faces_[best].top_z) best = i;
  }
  return best;
}

std::optional<Terrain::Tread> Terrain::TreadAt(double x, double y) const {
  const int i = FaceAt(x, y);
  if (i < 0 || !faces_[i].stair) return std::nullopt;
  const Face& f = faces_[i];
  Tread t;
  t.center = f.center;
  t.top_z = f.top_z;
  const Eigen::Vector2d axis_y(-f.axis_x.y(), f.axis_x.x());
  const bool x_short = f.half.x() <= f.half.y();
  t.step = x_short ? f.axis_x : axis_y;
  t.half_step = x_short ? f.half.x() : f.half.y();
  t.half_width = x_short ? f.half.y() : f.half.x();
  return t;
}

Terrain::Terrain(const WorldModel& world) : world_(world) {
  for (const auto* list : {&world.supports, &world.stair_treads}) {
    for (const Surface& surface : *list) {
      Face f;
      f.center = surface.area.center;
      f.axis_x = {std::cos(surface.area.yaw), std::sin(surface.area.yaw)};
      f.half = surface.area.half_extents;
      f.top_z = surface.top_z;
      f.stair = list == &world.stair_treads;
      faces_.push_back(f);
    }
  }
  for (const CollisionObject& object : world.collision_geometry) {
    if (object.shape.type == ShapeType::kPlane) continue;  // a floor: nothing stands in it
    Solid solid;
    solid.bar = object.semantic == SemanticClass::kRung ||
                object.semantic == SemanticClass::kHandrail;
    solid.obstacle = object.semantic == SemanticClass::kObstacle;
    auto footprint = UprightFootprint(object.shape);
    if (!footprint) footprint = BarFootprint(object.shape);
    if (footprint) {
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
    if (!solid.area.half_extents.allFinite()) continue;
    solid.axis[0] = {std::cos(solid.area.yaw), std::sin(solid.area.yaw)};
    solid.axis[1] = {-std::sin(solid.area.yaw), std::cos(solid.area.yaw)};
    const Eigen::AlignedBox2d b = solid.area.Bounds();
    solid.lo = b.min();
    solid.hi = b.max();
    solids_.push_back(solid);
  }
}

std::optional<double> Terrain::FlatPatchHeight(double x, double y, double yaw,
                                               const Eigen::Vector2d& half) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  int face = -1;
  for (int i = 0; i < 5; ++i) {
    double lx = 0.0, ly = 0.0;
    if (i > 0) {
      lx = (i & 1) ? half.x() : -half.x();
      ly = (i & 2) ? half.y() : -half.y();
    }
    const double px = x + c * lx - s * ly, py = y + s * lx + c * ly;
    const int here = FaceAt(px, py);
    if (here < 0) return std::nullopt;
    if (face < 0) {
      face = here;
    } else if (std::abs(faces_[here].top_z - faces_[face].top_z) > 1e-6) {
      return std::nullopt;
    }
  }
  return faces_[face].top_z;
}

std::optional<FootholdCheck> Terrain::Foothold(double x, double y, double yaw,
                                               const Eigen::Vector2d& sole_half, double hook_ahead,
                                               double heel_overhang, double toe_overhang) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (int i = 0; i < 5; ++i) {
    double lx = 0.0, ly = 0.0;
    if (i > 0) {
      lx = (i & 1) ? sole_half.x() : -sole_half.x();
      ly = (i & 2) ? sole_half.y() : -sole_half.y();
    }
    if (world_.InCrawlZone(x + c * lx - s * ly, y + s * lx + c * ly)) return std::nullopt;
  }
  // The supported part of the sole: all of it but the heel's and the toe's overhangs.
  const double shift = 0.5 * (heel_overhang - toe_overhang);
  const auto z =
      FlatPatchHeight(x + c * shift, y + s * shift, yaw,
                      {sole_half.x() - 0.5 * (heel_overhang + toe_overhang), sole_half.y()});
  if (!z) return std::nullopt;
  if (!BoxFree({x, y}, yaw, -sole_half, sole_half, *z + 0.005, *z + 0.15, true)) {
    return std::nullopt;
  }
  // The lower leg beside the sole, up to where the body box begins (RobotGeometry's
  // stand_body_bottom): a knee swings a few centimetres outside its sole (measured: a right knee
  // touched a 0.2 m curb that its sole passed 5 mm from). Behind the heel too: the ankle and shin
  // stand over the back of the plate, and a riser rising behind the sole (the step a descending
  // robot came down from) met the shin as the body moved over the lower foot (0.8 cm from the
  // landing with the heel at its riser; tracking keeps 3 cm). Not ahead: there the riser of the
  // tread above stands close on purpose (the hook's own check follows).
  constexpr double kLegSideMargin = 0.04, kLegBandTop = 0.35;
  if (!BoxFree({x, y}, yaw, {-sole_half.x() - kLegBackMargin, -sole_half.y() - kLegSideMargin},
               {sole_half.x(), sole_half.y() + kLegSideMargin}, *z + 0.02, *z + kLegBandTop,
               false)) {
    return std::nullopt;
  }
  constexpr double kHookHalfWidth = 0.01;
  if (hook_ahead > sole_half.x() &&
      !BoxFree({x, y}, yaw, {sole_half.x(), -kHookHalfWidth}, {hook_ahead, kHookHalfWidth},
               *z + 0.005, *z + 0.08, true)) {
    return std::nullopt;
  }
  FootholdCheck check;
  check.z = *z;
  const int face = FaceAt(x, y);
  check.on_stair = face >= 0 && faces_[face].stair;
  return check;
}

bool Terrain::BoxFree(const Eigen::Vector2d& c, double yaw, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi, double z_lo, double z_hi,
                      bool include_bars) const {
  return BoxFree(c, std::cos(yaw), std::sin(yaw), lo, hi, z_lo, z_hi, include_bars);
}

void Terrain::SolidsNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo,
                         double z_hi, std::vector<int>* out) const {
  out->clear();
  for (int i = 0; i < static_cast<int>(solids_.size()); ++i) {
    const Solid& solid = solids_[i];
    if (solid.z_max <= z_lo + kTouchTolerance || solid.z_min >= z_hi - kTouchTolerance) continue;
    if ((lo.array() >= solid.hi.array()).any() || (hi.array() <= solid.lo.array()).any()) continue;
    out->push_back(i);
  }
}

void Terrain::ObstaclesNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo,
                            double z_hi, std::vector<int>* out) const {
  SolidsNear(lo, hi, z_lo, z_hi, out);
  out->erase(
      std::remove_if(out->begin(), out->end(), [this](int i) { return !solids_[i].obstacle; }),
      out->end());
}

bool Terrain::SweptBoxFree(const Eigen::Vector2d& c0, const Eigen::Vector2d& c1, double cos_yaw,
                           double sin_yaw, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                           double z_lo, double z_hi, bool include_bars,
                           const std::vector<int>* only) const {
  const Eigen::Vector2d axes[2] = {{cos_yaw, sin_yaw}, {-sin_yaw, cos_yaw}};
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const Eigen::Vector2d half = 0.5 * (hi - lo);
  // The swept area: the box centred half way, grown by half the sweep along the sweep.
  const Eigen::Vector2d sweep = 0.5 * (c1 - c0);
  const Eigen::Vector2d center = 0.5 * (c0 + c1) + axes[0] * mid.x() + axes[1] * mid.y();
  const Eigen::Vector2d extent =
      Eigen::Vector2d(std::abs(axes[0].x()) * half.x() + std::abs(axes[1].x()) * half.y(),
                      std::abs(axes[0].y()) * half.x() + std::abs(axes[1].y()) * half.y()) +
      sweep.cwiseAbs();
  const Eigen::Vector2d box_lo = center - extent, box_hi = center + extent;
  const bool swept = sweep.squaredNorm() > 1e-12;
  const Eigen::Vector2d normal = swept ? Eigen::Vector2d(-sweep.y(), sweep.x()).normalized()
                                       : Eigen::Vector2d::Zero();
  const int count = only != nullptr ? static_cast<int>(only->size())
                                    : static_cast<int>(solids_.size());
  for (int k = 0; k < count; ++k) {
    const Solid& solid = solids_[only != nullptr ? (*only)[k] : k];
    if (solid.bar && !include_bars) continue;
    if (solid.z_max <= z_lo + kTouchTolerance || solid.z_min >= z_hi - kTouchTolerance) continue;
    if ((box_lo.array() >= solid.hi.array()).any() || (box_hi.array() <= solid.lo.array()).any()) {
      continue;
    }
    if (!swept) {
      if (RectsOverlap(center, axes, half, solid.area.center, solid.axis,
                       solid.area.half_extents)) {
        return false;
      }
      continue;
    }
    // Separating axes of a convex hexagon (box + segment) and a rectangle: the box's two axes,
    // the sweep's normal and the solid's two axes. Half width of the hexagon along n: the box's
    // plus half the sweep's projection.
    const Eigen::Vector2d d = solid.area.center - center;
    const Eigen::Vector2d& sh = solid.area.half_extents;
    bool separated = false;
    for (const Eigen::Vector2d& n : {axes[0], axes[1], normal, solid.axis[0], solid.axis[1]}) {
      const double ra = half.x() * std::abs(axes[0].dot(n)) + half.y() * std::abs(axes[1].dot(n)) +
                        std::abs(sweep.dot(n));
      const double rb = sh.x() * std::abs(solid.axis[0].dot(n)) +
                        sh.y() * std::abs(solid.axis[1].dot(n));
      if (std::abs(d.dot(n)) >= ra + rb - kTouchTolerance) {
        separated = true;
        break;
      }
    }
    if (!separated) return false;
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
