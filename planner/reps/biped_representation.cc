#include "planner/reps/biped_representation.h"

#include <algorithm>
#include <cmath>

namespace hmp::planner {
namespace {

// A step onto a stair tread takes the tread's heading (the yaw bin nearest to it) when the
// primitive's heading is within this of it; a step that changes level and misses the face slides
// along the step direction by at most kMaxSlideCells to lie wholly on it. Treads are 0.30 m deep
// and the sole 0.24 m long: without this, a stair that is not aligned with a yaw bin reachable by
// the primitives (every start heading + multiples of 15 degrees), or whose risers fall between
// the 1 cm lattice's sums of primitive lengths, cannot be climbed (issue 8 item 5: the facility
// turned by a non-multiple of 15 degrees solved none of 24 starts).
constexpr double kTreadSnapYaw = 20.0 * M_PI / 180.0;
constexpr int kMaxSlideCells = 8;

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

BipedRepresentation::BipedRepresentation(const Terrain& terrain, const RobotGeometry& geometry,
                                         const CostModel& costs)
    : terrain_(terrain), geometry_(geometry), costs_(costs) {}

const std::vector<BipedPrimitive>& BipedRepresentation::Primitives() {
  static const std::vector<BipedPrimitive> kPrimitives = [] {
    std::vector<BipedPrimitive> p;
    // Short steps are dense (2, 3, 4 cm) for precise placement on treads and at stances; long
    // steps let the search cover distance quickly (the paper's trade-off).
    for (double cm : {2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0}) {
      p.push_back({cm / 100.0, 0.0, false});
    }
    const double turn = 15.0 * M_PI / 180.0;
    p.push_back({0.04, turn, true});
    p.push_back({0.04, -turn, true});
    return p;
  }();
  return kPrimitives;
}

const BipedRepresentation::CachedFoothold& BipedRepresentation::Foothold(int cx, int cy,
                                                                         int yaw_bin) {
  const std::uint64_t key = (static_cast<std::uint64_t>(cx + (1 << 20)) << 29) ^
                            (static_cast<std::uint64_t>(cy + (1 << 20)) << 7) ^
                            static_cast<std::uint64_t>(yaw_bin);
  bool inserted = false;
  CachedFoothold& f = footholds_.FindOrInsert(key, &inserted);
  if (inserted) {
    const double x = FromCell(cx), y = FromCell(cy), yaw = FromYawBin(yaw_bin);
    if (auto check = terrain_.Foothold(x, y, yaw, geometry_.sole_half, geometry_.hook_ahead,
                                       geometry_.heel_overhang)) {
      f.ok = true;
      f.z = check->z;
      f.on_stair = check->on_stair;
    } else if (auto z = terrain_.FlatPatchHeight(x, y, yaw, geometry_.sole_half)) {
      f.z = *z;
      // Distinguish "in a crawl zone but otherwise fine" (allowed for the start only).
      const double c = std::cos(yaw), s = std::sin(yaw);
      for (int i = 0; i < 5 && !f.in_zone; ++i) {
        double lx = 0.0, ly = 0.0;
        if (i > 0) {
          lx = (i & 1) ? geometry_.sole_half.x() : -geometry_.sole_half.x();
          ly = (i & 2) ? geometry_.sole_half.y() : -geometry_.sole_half.y();
        }
        f.in_zone = terrain_.InCrawlZone(x + c * lx - s * ly, y + s * lx + c * ly);
      }
    }
  }
  return f;
}

double BipedRepresentation::LowerBoundTime(const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b) const {
  return planner::LowerBoundTime(terrain_, costs_, a, b);
}

bool BipedRepresentation::BodyFree(const BipedState& s) const {
  const Eigen::Vector3d mid = s.Reference();
  // Mean heading in half bins (feet differ by at most 45 degrees, so no wrap ambiguity).
  int d = WrapYawBin(s.yaw[1] - s.yaw[0]);
  if (d > kNumYawBins / 2) d -= kNumYawBins;
  const int half_bin = (2 * s.yaw[0] + d + 2 * kNumYawBins) % (2 * kNumYawBins);
  const YawTrig& trig = HalfBinTrig();
  const double z_lo = FromCell(std::min(s.z[0], s.z[1])) + geometry_.stand_body_bottom;
  const double z_hi = FromCell(std::max(s.z[0], s.z[1])) + geometry_.stand_body_top;
  const double c = trig.cos[half_bin], sn = trig.sin[half_bin];
  const Eigen::Vector2d& body = geometry_.stand_body_half;
  const Eigen::Vector2d& torso = geometry_.stand_torso_half;
  auto body_free_at = [&](const Eigen::Vector2d& centre) {
    return terrain_.BoxFree(centre, c, sn, -body, body, z_lo, z_hi, /*include_bars=*/false);
  };
  // The swing into the state carried the body over the pivot sole; a start (or the stance after
  // standing up or dismounting) was not reached by a swing.
  if (!s.free_pivot && !body_free_at(s.Foot(s.pivot).head<2>())) return false;
  return body_free_at(mid.head<2>()) &&
         terrain_.BoxFree(mid.head<2>(), c, sn, -torso, torso, z_lo, z_hi, /*include_bars=*/true);
}

bool BipedRepresentation::IsValid(const BipedState& s, bool allow_crawl_zone, const char** why) {
  auto fail = [why](const char* reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  for (int f = 0; f < 2; ++f) {
    const CachedFoothold& h = Foothold(s.x[f], s.y[f], s.yaw[f]);
    if (!h.ok && !(allow_crawl_zone && h.in_zone)) {
      return fail(h.in_zone ? "a foot is inside a crawl-only zone"
                            : "a foot is not fully on one support surface (or hits a solid)");
    }
    if (ToCell(h.z) != s.z[f]) return fail("a foot's height does not match its support");
  }
  const double dx = FromCell(s.x[0] - s.x[1]), dy = FromCell(s.y[0] - s.y[1]);
  const double separation = std::hypot(dx, dy);
  if (separation > kMaxFeetSeparation) return fail("feet too far apart");
  if (separation < 2.0 * geometry_.sole_half.y() + 0.01) return fail("feet overlap");
  if (FromCell(std::abs(s.z[0] - s.z[1])) > kMaxStepHeight) return fail("feet heights differ");
  if (YawBinDistance(s.yaw[0], s.yaw[1]) * kYawStep > M_PI / 4 + 1e-9) {
    return fail("feet headings differ by more than 45 degrees");
  }
  if (!BodyFree(s)) return fail("the standing body collides with the world");
  return true;
}

std::optional<BipedState> BipedRepresentation::MakeState(const FootPose& left,
                                                         const FootPose& right, Foot pivot,
                                                         bool free_pivot, const char** why) {
  BipedState s;
  const FootPose* feet[2] = {&left, &right};
  for (int f = 0; f < 2; ++f) {
    s.x[f] = ToCell(feet[f]->x);
    s.y[f] = ToCell(feet[f]->y);
    s.yaw[f] = ToYawBin(feet[f]->yaw);
    const CachedFoothold& h = Foothold(s.x[f], s.y[f], s.yaw[f]);
    if (!h.ok && !h.in_zone) {
      if (why != nullptr) *why = "a foot is not fully on one support surface (or hits a solid)";
      return std::nullopt;
    }
    s.z[f] = ToCell(h.z);
  }
  s.pivot = static_cast<std::int8_t>(pivot == Foot::kLeft ? kLeft : kRight);
  s.free_pivot = free_pivot;
  return s;
}

std::optional<BipedState> BipedRepresentation::Apply(const BipedState& s, int moving,
                                                     const BipedPrimitive& p, ActionKind* kind,
                                                     double* cost) {
  const int stay = 1 - moving;
  const double side = moving == kLeft ? 1.0 : -1.0;
  const YawTrig& trig = HalfBinTrig();
  const double ct = trig.cos[2 * s.yaw[stay]], st = trig.sin[2 * s.yaw[stay]];
  const double lx = p.forward, ly = side * geometry_.foot_separation;
  const double x = FromCell(s.x[stay]) + ct * lx - st * ly;
  const double y = FromCell(s.y[stay]) + st * lx + ct * ly;
  BipedState n = s;
  n.yaw[moving] = WrapYawBin(s.yaw[stay] + static_cast<int>(std::lround(p.yaw / kYawStep)));
  const Eigen::Vector2d target(x, y);
  Eigen::Vector2d slide;
  AlignWithTread(target, &n.yaw[moving], &slide);
  n.x[moving] = ToCell(target.x());
  n.y[moving] = ToCell(target.y());
  const CachedFoothold* h = &Foothold(n.x[moving], n.y[moving], n.yaw[moving]);
  if (!h->ok) {
    // A step that changes level and misses the face's edge slides onto it (the shortest slide
    // along the step direction, 1 cm at a time): stair treads and ledges are met wherever the
    // lattice and the primitive lengths put the foot, not only where they line up with them.
    const auto landing = terrain_.world().SupportHeightAt(target.x(), target.y());
    const bool level_change =
        landing && std::abs(*landing - FromCell(s.z[stay])) > 0.5 * kCellSize;
    if (!level_change && !terrain_.TreadAt(target.x(), target.y())) return std::nullopt;
    bool found = false;
    for (int k = 1; k <= kMaxSlideCells && !found; ++k) {
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector2d q = target + sign * FromCell(k) * slide;
        const int cx = ToCell(q.x()), cy = ToCell(q.y());
        const CachedFoothold& c = Foothold(cx, cy, n.yaw[moving]);
        if (c.ok && landing && std::abs(c.z - *landing) < 1e-6) {
          n.x[moving] = cx;
          n.y[moving] = cy;
          h = &c;
          found = true;
          break;
        }
      }
    }
    if (!found) return std::nullopt;
  }
  n.z[moving] = ToCell(h->z);
  n.pivot = static_cast<std::int8_t>(stay);
  n.free_pivot = false;
  n.special = BipedSpecial::kNone;
  n.ladder = -1;
  if (FromCell(std::abs(n.z[moving] - n.z[stay])) > kMaxStepHeight) return std::nullopt;
  const double separation = std::hypot(FromCell(n.x[0] - n.x[1]), FromCell(n.y[0] - n.y[1]));
  if (separation > kMaxFeetSeparation) return std::nullopt;
  if (!BodyFree(n)) return std::nullopt;
  const bool flat = n.z[moving] == n.z[stay] && n.z[moving] == s.z[moving];
  *kind = !flat ? ActionKind::kBipedStairStep
                : (p.turning ? ActionKind::kBipedTurn : ActionKind::kBipedStep);
  const double nominal = flat ? costs_.step_time : costs_.stair_step_time;
  *cost = std::max(nominal, LowerBoundTime(s.Reference(), n.Reference()));
  return n;
}

void BipedRepresentation::AlignWithTread(const Eigen::Vector2d& p, int* yaw_bin,
                                         Eigen::Vector2d* slide) const {
  *slide = Eigen::Vector2d(std::cos(FromYawBin(*yaw_bin)), std::sin(FromYawBin(*yaw_bin)));
  const auto tread = terrain_.TreadAt(p.x(), p.y());
  if (!tread) return;
  const double nominal = FromYawBin(*yaw_bin);
  double heading = std::atan2(tread->step.y(), tread->step.x());
  if (std::abs(WrapAngle(nominal - heading)) > M_PI / 2) heading += M_PI;
  if (std::abs(WrapAngle(nominal - heading)) > kTreadSnapYaw) return;  // turning on the stairs
  *yaw_bin = ToYawBin(heading);
  *slide = Eigen::Vector2d(std::cos(heading), std::sin(heading));
}

bool BipedRepresentation::IsSquared(const BipedState& s) const {
  if (s.z[0] != s.z[1] || s.yaw[0] != s.yaw[1]) return false;
  const double theta = FromYawBin(s.yaw[kRight]);
  const double ex = FromCell(s.x[kRight]) - std::sin(theta) * geometry_.foot_separation;
  const double ey = FromCell(s.y[kRight]) + std::cos(theta) * geometry_.foot_separation;
  return std::hypot(ex - FromCell(s.x[kLeft]), ey - FromCell(s.y[kLeft])) <= 0.02;
}

std::optional<BipedState> BipedRepresentation::SquaredNextTo(const BipedState& s, int stay,
                                                             double* cost) {
  const int moving = 1 - stay;
  if (s.z[0] != s.z[1]) return std::nullopt;
  ActionKind kind;
  double unused;
  auto n = Apply(s, moving, BipedPrimitive{0.0, 0.0, false}, &kind, &unused);
  if (!n || kind == ActionKind::kBipedStairStep) return std::nullopt;
  n->special = BipedSpecial::kSquared;
  *cost = std::max(costs_.stance_time, LowerBoundTime(s.Reference(), n->Reference()));
  return n;
}

FootPose BipedRepresentation::Pose(const BipedState& s, int foot) const {
  FootPose p;
  p.x = FromCell(s.x[foot]);
  p.y = FromCell(s.y[foot]);
  p.yaw = FromYawBin(s.yaw[foot]);
  const auto z = terrain_.world().SupportHeightAt(p.x, p.y);
  p.z = z ? *z : FromCell(s.z[foot]);
  return p;
}

FootstepWaypoint BipedRepresentation::Waypoint(const BipedState& s) const {
  FootstepWaypoint w;
  w.left = Pose(s, kLeft);
  w.right = Pose(s, kRight);
  w.pivot = s.pivot == kLeft ? Foot::kLeft : Foot::kRight;
  return w;
}

}  // namespace hmp::planner
