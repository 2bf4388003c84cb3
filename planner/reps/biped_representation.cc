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
// No foot lands on a tread turned from it by more than that, and no step that changes level or
// lands on a tread leaves the feet's headings further apart than one turning primitive (15
// degrees, 3 bins). The quasi-static stepper that makes stair steps lifts the thigh high: with
// the feet 30 degrees apart on a tread (a stair approached at 30 degrees, the first foot
// snapped onto the tread's heading) the thighs met, and a carried hand's plate met the lifted
// thigh (Table I starts 4, 134 and 148 failed tracking so). The robot turns on the floor first.
constexpr int kMaxStairFeetYawBins = 1;
constexpr int kMaxSlideCells = 8;
// Feet this much wider apart than nominal (in the staying foot's frame) are a step out's stance.
constexpr double kWideTolerance = 0.02;

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

// The torso heading the walking controller gives a stance: the mean heading of the feet, in half
// yaw bins (feet differ by at most 45 degrees, so no wrap ambiguity).
int MeanHalfBin(const BipedState& s) {
  int d = WrapYawBin(s.yaw[1] - s.yaw[0]);
  if (d > kNumYawBins / 2) d -= kNumYawBins;
  return (2 * s.yaw[0] + d + 2 * kNumYawBins) % (2 * kNumYawBins);
}

// Bounds, in the frame turned by the middle angle, of the area the box [lo, hi] sweeps turning
// about the origin through -half...+half: per corner, the extremes of r cos and r sin over its
// arc (exact per corner; the bounding box of the union is what is returned).
void TurnedBounds(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double half,
                  Eigen::Vector2d* out_lo, Eigen::Vector2d* out_hi) {
  *out_lo = Eigen::Vector2d::Constant(1e9);
  *out_hi = Eigen::Vector2d::Constant(-1e9);
  // Whether the arc [a0, a1] (a1 - a0 < 2 pi) contains the angle t (mod 2 pi).
  auto contains = [](double a0, double a1, double t) {
    double u = std::fmod(t - a0, 2.0 * M_PI);
    if (u < 0.0) u += 2.0 * M_PI;
    return u <= a1 - a0;
  };
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d p((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y());
    const double r = p.norm(), a = std::atan2(p.y(), p.x());
    const double a0 = a - half, a1 = a + half;
    Eigen::Vector2d mn(std::min(std::cos(a0), std::cos(a1)), std::min(std::sin(a0), std::sin(a1)));
    Eigen::Vector2d mx(std::max(std::cos(a0), std::cos(a1)), std::max(std::sin(a0), std::sin(a1)));
    if (contains(a0, a1, 0.0)) mx.x() = 1.0;
    if (contains(a0, a1, M_PI)) mn.x() = -1.0;
    if (contains(a0, a1, 0.5 * M_PI)) mx.y() = 1.0;
    if (contains(a0, a1, -0.5 * M_PI)) mn.y() = -1.0;
    *out_lo = out_lo->cwiseMin(r * mn);
    *out_hi = out_hi->cwiseMax(r * mx);
  }
}

}  // namespace

BipedRepresentation::BipedRepresentation(const Terrain& terrain, const RobotGeometry& geometry,
                                         const CostModel& costs)
    : terrain_(terrain), geometry_(geometry), costs_(costs) {
  // The walking body turned through every heading change a footstep can make (in half bins).
  for (int d = 0; d <= kNumYawBins; ++d) {
    TurnedBounds(geometry_.walk_body_min, geometry_.walk_body_max, 0.25 * d * kYawStep,
                 &turned_lo_[d], &turned_hi_[d]);
  }
  reach_ = std::max({geometry_.walk_body_min.norm(), geometry_.walk_body_max.norm(),
                     Eigen::Vector2d(geometry_.walk_body_min.x(), geometry_.walk_body_max.y()).norm(),
                     Eigen::Vector2d(geometry_.walk_body_max.x(), geometry_.walk_body_min.y()).norm(),
                     geometry_.stand_body_half.norm(), geometry_.stand_torso_half.norm()}) +
           0.01;
}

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
    // Beyond the paper: back, side step out, side step in.
    p.push_back({-0.10, 0.0, false, 0.0});
    p.push_back({0.0, 0.0, false, 0.10});
    p.push_back({0.0, 0.0, false, -0.06});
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
    auto check = terrain_.Foothold(x, y, yaw, geometry_.sole_half, geometry_.hook_ahead,
                                   geometry_.heel_overhang);
    if (!check) {
      // A short tread: the heel further over the edge facing up it, the toe over the nose
      // facing down (ShortTreadOverhangsAt).
      const ShortTreadOverhangs o = ShortTreadOverhangsAt(x, y);
      if (o.heel > geometry_.heel_overhang) {
        check = terrain_.Foothold(x, y, yaw, geometry_.sole_half, geometry_.hook_ahead, o.heel);
      }
      if (!check && o.toe > 0.0) {
        check = terrain_.Foothold(x, y, yaw, geometry_.sole_half, geometry_.hook_ahead,
                                  geometry_.heel_overhang, o.toe);
      }
    }
    if (check) {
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

bool BipedRepresentation::BodyFree(const BipedState& s, const std::vector<int>* only) const {
  const Eigen::Vector2d mid = s.Reference().head<2>();
  const int half_bin = MeanHalfBin(s);
  const YawTrig& trig = HalfBinTrig();
  const double z_lo = FromCell(std::min(s.z[0], s.z[1])) + geometry_.stand_body_bottom;
  const double z_hi = FromCell(std::max(s.z[0], s.z[1])) + geometry_.stand_body_top;
  const double c = trig.cos[half_bin], sn = trig.sin[half_bin];
  const Eigen::Vector2d& body = geometry_.stand_body_half;
  const Eigen::Vector2d& torso = geometry_.stand_torso_half;
  return terrain_.BoxFree(mid, c, sn, -body, body, z_lo, z_hi, /*include_bars=*/false, only) &&
         terrain_.BoxFree(mid, c, sn, -torso, torso, z_lo, z_hi, /*include_bars=*/true, only);
}

bool BipedRepresentation::LegsFree(const BipedState& s, const BipedState* from, int moving) {
  const Eigen::Vector2d l = s.Foot(kLeft).head<2>(), r = s.Foot(kRight).head<2>();
  const double grow = geometry_.sole_half.norm() + geometry_.legs_margin;
  Eigen::Vector2d lo = l.cwiseMin(r), hi = l.cwiseMax(r);
  if (from != nullptr) {
    lo = lo.cwiseMin(from->Foot(moving).head<2>());
    hi = hi.cwiseMax(from->Foot(moving).head<2>());
  }
  double z_lo = FromCell(std::min(s.z[0], s.z[1])), z_hi = FromCell(std::max(s.z[0], s.z[1]));
  if (from != nullptr) {
    z_lo = std::min(z_lo, FromCell(std::min(from->z[0], from->z[1])));
    z_hi = std::max(z_hi, FromCell(std::max(from->z[0], from->z[1])));
  }
  z_lo += geometry_.legs_bottom;
  z_hi += geometry_.stand_body_bottom;
  terrain_.ObstaclesNear((lo.array() - grow).matrix(), (hi.array() + grow).matrix(), z_lo, z_hi,
                         &near_obstacles_);
  if (near_obstacles_.empty()) return true;  // almost always: nothing low nearby
  // Half extents, in a frame, of the sole box grown by the margin when the sole is turned by any
  // angle up to `off` (<= pi/2) from it: each extent's largest value over [0, off] (feet may be
  // up to 45 degrees apart, a sole turns up to 30 degrees on its way).
  const auto held = [this](double off) -> Eigen::Vector2d {  // (not an Eigen expression)
    const Eigen::Vector2d& h = geometry_.sole_half;
    auto extent = [off, &h](double along, double across) {  // max of cos t along + sin t across
      return off >= std::atan2(across, along) ? h.norm()
                                              : std::cos(off) * along + std::sin(off) * across;
    };
    return Eigen::Vector2d(extent(h.x(), h.y()), extent(h.y(), h.x())) +
           Eigen::Vector2d::Constant(geometry_.legs_margin);
  };
  // The stance's soles' hull: that box carried from the right sole to the left, in the frame of
  // their mean heading.
  const double mean = 0.5 * kYawStep * MeanHalfBin(s);  // half yaw bins
  const Eigen::Vector2d stance =
      held(std::abs(WrapAngle(FromYawBin(s.yaw[kLeft]) - mean)))
          .cwiseMax(held(std::abs(WrapAngle(FromYawBin(s.yaw[kRight]) - mean))));
  if (!terrain_.SweptBoxFree(r, l, std::cos(mean), std::sin(mean), -stance, stance, z_lo, z_hi,
                             /*include_bars=*/false, &near_obstacles_)) {
    return false;
  }
  if (from == nullptr) return true;
  // The moving sole's way, in the frame of its landing heading, held at every heading between.
  const double yaw = FromYawBin(s.yaw[moving]);
  const Eigen::Vector2d way = held(std::abs(WrapAngle(yaw - FromYawBin(from->yaw[moving]))));
  return terrain_.SweptBoxFree(from->Foot(moving).head<2>(), s.Foot(moving).head<2>(),
                               std::cos(yaw), std::sin(yaw), -way, way, z_lo, z_hi,
                               /*include_bars=*/false, &near_obstacles_);
}

bool BipedRepresentation::SweepFree(const BipedState& s, const BipedState& n, int stay,
                                    bool include_bars, const std::vector<int>* only) const {
  const YawTrig& trig = HalfBinTrig();
  const int from = MeanHalfBin(s), to = MeanHalfBin(n);
  int turn = (to - from) % (2 * kNumYawBins);  // half bins, the shortest way
  if (turn > kNumYawBins) turn -= 2 * kNumYawBins;
  if (turn < -kNumYawBins) turn += 2 * kNumYawBins;
  const double z_lo = FromCell(std::min({s.z[0], s.z[1], n.z[0], n.z[1]})) +
                      geometry_.stand_body_bottom;
  const double z_hi = FromCell(std::max({s.z[0], s.z[1], n.z[0], n.z[1]})) +
                      geometry_.stand_body_top;
  const Eigen::Vector2d& lo = geometry_.walk_body_min;
  const Eigen::Vector2d& hi = geometry_.walk_body_max;
  const Eigen::Vector2d sole = s.Foot(stay).head<2>();
  // The COM from the midpoint onto the staying sole, at the heading of s.
  if (!terrain_.SweptBoxFree(s.Reference().head<2>(), sole, trig.cos[from], trig.sin[from], lo, hi,
                             z_lo, z_hi, include_bars, only)) {
    return false;
  }
  // Over the sole, the torso turns to the heading of n.
  if (turn != 0) {
    const double middle = 0.5 * (from + 0.5 * turn) * kYawStep;
    const int k = std::abs(turn);
    if (!terrain_.BoxFree(sole, std::cos(middle), std::sin(middle), turned_lo_[k], turned_hi_[k],
                          z_lo, z_hi, include_bars, only)) {
      return false;
    }
  }
  // And back to the new midpoint (where a walk ends, and half of the next shift), heading of n.
  return terrain_.SweptBoxFree(sole, n.Reference().head<2>(), trig.cos[to], trig.sin[to], lo, hi,
                               z_lo, z_hi, include_bars, only);
}

bool BipedRepresentation::LevelOffStairs(const BipedState& s) {
  if (s.z[0] != s.z[1]) return false;
  for (int f = 0; f < 2; ++f) {
    if (Foothold(s.x[f], s.y[f], s.yaw[f]).on_stair) return false;
  }
  return true;
}

bool BipedRepresentation::NearSolid(const BipedState& s, double reach) const {
  const int h = MeanHalfBin(s);
  const YawTrig& trig = HalfBinTrig();
  const Eigen::Vector2d grow = Eigen::Vector2d::Constant(reach);
  return !terrain_.SweptBoxFree(s.Foot(kLeft).head<2>(), s.Foot(kRight).head<2>(), trig.cos[h],
                                trig.sin[h], geometry_.walk_body_min - grow,
                                geometry_.walk_body_max + grow,
                                FromCell(std::min(s.z[0], s.z[1])) + geometry_.stand_body_bottom,
                                FromCell(std::max(s.z[0], s.z[1])) + geometry_.stand_body_top,
                                /*include_bars=*/true);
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
  if (!LegsFree(s)) return fail("the legs meet a low obstacle");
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
                                                     double* cost, bool allow_crawl_zone) {
  const int stay = 1 - moving;
  const double side = moving == kLeft ? 1.0 : -1.0;
  const YawTrig& trig = HalfBinTrig();
  const double ct = trig.cos[2 * s.yaw[stay]], st = trig.sin[2 * s.yaw[stay]];
  if (p.forward != 0.0 || p.yaw != 0.0 || p.lateral > 0.0) {
    // A stance wider than nominal (a step out) is closed by the step in before anything else.
    const double dx = FromCell(s.x[moving] - s.x[stay]), dy = FromCell(s.y[moving] - s.y[stay]);
    if (std::abs(-st * dx + ct * dy) > geometry_.foot_separation + kWideTolerance) {
      return std::nullopt;
    }
  }
  const double lx = p.forward, ly = side * (geometry_.foot_separation + p.lateral);
  const double x = FromCell(s.x[stay]) + ct * lx - st * ly;
  const double y = FromCell(s.y[stay]) + st * lx + ct * ly;
  BipedState n = s;
  n.yaw[moving] = WrapYawBin(s.yaw[stay] + static_cast<int>(std::lround(p.yaw / kYawStep)));
  const Eigen::Vector2d target(x, y);
  Eigen::Vector2d slide;
  if (!AlignWithTread(target, &n.yaw[moving], &slide)) return std::nullopt;
  n.x[moving] = ToCell(target.x());
  n.y[moving] = ToCell(target.y());
  const CachedFoothold* h = &Foothold(n.x[moving], n.y[moving], n.yaw[moving]);
  if (!h->ok && !(allow_crawl_zone && h->in_zone)) {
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
  if (n.z[moving] != s.z[moving] || n.z[moving] != n.z[stay] ||
      terrain_.TreadAt(FromCell(n.x[moving]), FromCell(n.y[moving]))) {
    int apart = WrapYawBin(n.yaw[moving] - n.yaw[stay]);
    apart = std::min(apart, kNumYawBins - apart);
    if (apart > kMaxStairFeetYawBins) return std::nullopt;
  }
  const double separation = std::hypot(FromCell(n.x[0] - n.x[1]), FromCell(n.y[0] - n.y[1]));
  if (separation > kMaxFeetSeparation) return std::nullopt;
  // Every body box of this step lies within reach_ of the two midpoints or the staying sole.
  {
    const Eigen::Vector2d a = s.Reference().head<2>(), b = s.Foot(stay).head<2>(),
                          c = n.Reference().head<2>();
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(reach_);
    terrain_.SolidsNear(a.cwiseMin(b).cwiseMin(c) - r, a.cwiseMax(b).cwiseMax(c) + r,
                        FromCell(std::min({s.z[0], s.z[1], n.z[0], n.z[1]})) +
                            geometry_.stand_body_bottom,
                        FromCell(std::max({s.z[0], s.z[1], n.z[0], n.z[1]})) +
                            geometry_.stand_body_top,
                        &near_);
  }
  if (!BodyFree(n, &near_) || !LegsFree(n, &s, moving)) return std::nullopt;
  const bool flat = n.z[moving] == n.z[stay] && n.z[moving] == s.z[moving];
  // The walking body's sweep: free of everything for a walk; free of all but bars is a step that
  // phase 2 makes with the arms out of the way (flat: kBipedBarStep), or a stair step.
  const bool walkable = flat && SweepFree(s, n, stay, /*include_bars=*/true, &near_);
  if (!walkable && !SweepFree(s, n, stay, /*include_bars=*/false, &near_)) return std::nullopt;
  *kind = !flat       ? ActionKind::kBipedStairStep
          : !walkable ? ActionKind::kBipedBarStep
                      : (p.turning ? ActionKind::kBipedTurn : ActionKind::kBipedStep);
  const double nominal = walkable ? costs_.step_time : costs_.stair_step_time;
  *cost = std::max(nominal, LowerBoundTime(s.Reference(), n.Reference()));
  return n;
}

std::optional<BipedState> BipedRepresentation::StepOnSpot(const BipedState& s, int moving,
                                                          const FootPose& target, ActionKind* kind,
                                                          double* cost) {
  BipedState n = s;
  n.x[moving] = ToCell(target.x);
  n.y[moving] = ToCell(target.y);
  n.yaw[moving] = ToYawBin(target.yaw);
  const CachedFoothold& h = Foothold(n.x[moving], n.y[moving], n.yaw[moving]);
  if (!h.ok && !h.in_zone) return std::nullopt;
  n.z[moving] = ToCell(h.z);
  if (n.z[moving] != n.z[1 - moving] || terrain_.TreadAt(target.x, target.y)) return std::nullopt;
  n.pivot = static_cast<std::int8_t>(1 - moving);
  n.free_pivot = false;
  n.special = BipedSpecial::kNone;
  n.ladder = -1;
  if (n == s || !IsValid(n, /*allow_crawl_zone=*/true)) return std::nullopt;
  if (!LegsFree(n, &s, moving) || !SweepFree(s, n, 1 - moving, /*include_bars=*/true)) {
    return std::nullopt;
  }
  *kind = ActionKind::kBipedTurn;
  *cost = std::max(costs_.step_time, LowerBoundTime(s.Reference(), n.Reference()));
  return n;
}

BipedRepresentation::ShortTreadOverhangs BipedRepresentation::ShortTreadOverhangsAt(
    double x, double y) const {
  ShortTreadOverhangs o;
  const auto tread = terrain_.TreadAt(x, y);
  if (!tread) return o;
  const double depth = 2.0 * tread->half_step, sole = 2.0 * geometry_.sole_half.x();
  constexpr double kLatticeRoom = 0.01;
  auto overhang = [&](double needed, double nominal) {
    const double lacking = needed - depth;
    return lacking <= 0.0
               ? 0.0
               : std::min(geometry_.short_tread_overhang, nominal + lacking + kLatticeRoom);
  };
  // Facing up: the sole less its heel overhang, and the hook ahead of it, on the tread.
  o.heel = overhang(sole - geometry_.heel_overhang +
                        std::max(0.0, geometry_.hook_ahead - geometry_.sole_half.x()),
                    geometry_.heel_overhang);
  // Facing down: the sole and the leg's band behind the heel, clear of the riser behind.
  o.toe = overhang(sole + Terrain::kLegBackMargin, 0.0);
  return o;
}

bool BipedRepresentation::AlignWithTread(const Eigen::Vector2d& p, int* yaw_bin,
                                         Eigen::Vector2d* slide) const {
  *slide = Eigen::Vector2d(std::cos(FromYawBin(*yaw_bin)), std::sin(FromYawBin(*yaw_bin)));
  const auto tread = terrain_.TreadAt(p.x(), p.y());
  if (!tread) return true;
  const double nominal = FromYawBin(*yaw_bin);
  double heading = std::atan2(tread->step.y(), tread->step.x());
  if (std::abs(WrapAngle(nominal - heading)) > M_PI / 2) heading += M_PI;
  if (std::abs(WrapAngle(nominal - heading)) > kTreadSnapYaw) return false;
  *yaw_bin = ToYawBin(heading);
  *slide = Eigen::Vector2d(std::cos(heading), std::sin(heading));
  return true;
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
