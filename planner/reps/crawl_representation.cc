#include "planner/reps/crawl_representation.h"

#include <algorithm>
#include <cmath>

namespace hmp::planner {

CrawlRepresentation::CrawlRepresentation(const Terrain& terrain, const RobotGeometry& geometry,
                                         const CostModel& costs)
    : terrain_(terrain), geometry_(geometry), costs_(costs) {}

const std::vector<CrawlPrimitive>& CrawlRepresentation::Primitives() {
  static const std::vector<CrawlPrimitive> kPrimitives = {
      {0.10, 0}, {-0.10, 0}, {0.0, kNumYawBins / 8}, {0.0, -kNumYawBins / 8}};
  return kPrimitives;
}

std::optional<CrawlState> CrawlRepresentation::MakeState(double x, double y, double yaw,
                                                         const char** why) {
  auto fail = [why](const char* reason) -> std::optional<CrawlState> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  CrawlState s;
  s.x = ToCell(x);
  s.y = ToCell(y);
  s.yaw = ToYawBin(yaw);
  const double cx = FromCell(s.x), cy = FromCell(s.y), theta = FromYawBin(s.yaw);
  const double c = std::cos(theta), sn = std::sin(theta);
  std::optional<double> height;
  for (const Eigen::Vector2d& offset : geometry_.crawl_sole) {
    const double px = cx + c * offset.x() - sn * offset.y();
    const double py = cy + sn * offset.x() + c * offset.y();
    const auto z = terrain_.FlatPatchHeight(px, py, theta, geometry_.sole_half);
    if (!z) return fail("a crawling limb is not on a flat support");
    if (height && std::abs(*height - *z) > 1e-6) return fail("crawling limbs at different heights");
    height = z;
  }
  if (!terrain_.BoxFree({cx, cy}, theta, geometry_.crawl_box_min, geometry_.crawl_box_max,
                        *height + geometry_.crawl_box_bottom, *height + geometry_.crawl_box_top,
                        /*include_bars=*/true)) {
    return fail("the crawling body collides with the world");
  }
  s.z = ToCell(*height + geometry_.crawl_com_height);
  return s;
}

std::optional<CrawlState> CrawlRepresentation::Apply(const CrawlState& s, const CrawlPrimitive& p,
                                                     ActionKind* kind, double* cost) {
  const double theta = FromYawBin(s.yaw);
  const double x = FromCell(s.x) + std::cos(theta) * p.forward;
  const double y = FromCell(s.y) + std::sin(theta) * p.forward;
  // MakeState snaps x, y; keep the heading bin exact.
  auto n = MakeState(x, y, FromYawBin(WrapYawBin(s.yaw + p.turn_bins)));
  if (!n) return std::nullopt;
  // Crawling never changes level (all four soles at one height): a height change is a step.
  if (n->z != s.z) return std::nullopt;
  *kind = p.turn_bins != 0 ? ActionKind::kCrawlTurn
                           : (p.forward > 0 ? ActionKind::kCrawlForward : ActionKind::kCrawlBackward);
  const double nominal = p.turn_bins != 0 ? costs_.crawl_turn_time : costs_.crawl_move_time;
  *cost = std::max(nominal, LowerBoundTime(terrain_, costs_, Reference(s), Reference(*n)));
  return n;
}

CrawlPose CrawlRepresentation::Waypoint(const CrawlState& s) const {
  CrawlPose p;
  p.x = FromCell(s.x);
  p.y = FromCell(s.y);
  p.z = SupportZ(s) + geometry_.crawl_com_height;
  p.yaw = FromYawBin(s.yaw);
  return p;
}

}  // namespace hmp::planner
