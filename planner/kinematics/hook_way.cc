#include "planner/kinematics/hook_way.h"

#include <algorithm>
#include <cmath>

namespace hmp::planner {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// Away from a bar: against the way the hook on it faces (a rail along x is hooked sideways).
Vector3d Away(const Quaterniond& hook, const Vector3d& forward, double standoff) {
  Vector3d facing = hook * Vector3d::UnitX();
  facing.z() = 0.0;
  if (facing.norm() < 1e-6) facing = forward;
  return -facing.normalized() * standoff;
}

// Clear of a bar: towards the hook's top bar. That is up for rungs and rails; for an upright
// bar (a stile, hooked with the hook turned on its side) it is sideways, off the bar.
Vector3d Clear(const Quaterniond& hook, double clearance) {
  const Vector3d bar_side = hook * Vector3d::UnitZ();
  if (std::abs(bar_side.z()) >= 0.5) return clearance * Vector3d::UnitZ();
  return clearance * Vector3d(bar_side.x(), bar_side.y(), 0.0).normalized();
}

}  // namespace

HookWay PlanHookWay(const Vector3d& from, const Quaterniond& from_hook, const Vector3d& to,
                    const Quaterniond& to_hook, bool to_hooked, const Vector3d& forward,
                    bool onward_allowed, const HookWayParams& params) {
  // A foot stepping on past its rung onto a support (a flat target ahead) only lifts off the
  // rung: backing away from it first folded the leg beyond its ankle's range, and the knee swung
  // out against the stile.
  const Vector3d back_off = Away(from_hook, forward, params.standoff);
  const double ahead = -back_off.normalized().dot(to - from);  // along its facing
  const bool onward = onward_allowed && !to_hooked && ahead > params.standoff;
  const Vector3d back_from = onward ? Vector3d::Zero() : back_off;
  const Vector3d back = Away(to_hook, forward, params.standoff);
  const Vector3d up_from = Clear(from_hook, params.clearance);
  const Vector3d up = Clear(to_hook, params.clearance);

  HookWay way;
  way.lift = {from, from + up_from, from + up_from + back_from};
  // Up first, across at the higher of the two heights, then down: a foot stepping over the top
  // rung onto the platform rises behind the ladder before it goes forward over the rung.
  const Vector3d a = way.lift.back(), b = to + up + back;
  // A move across (from the stiles to the rails, a foot onto the platform) passes over bar ends
  // and the top rung: `across_rise` above the higher end.
  const bool across = (a - b).head<2>().norm() > 0.2 && std::abs(b.z() - a.z()) < 0.2;
  const double top = std::max(a.z(), b.z()) + (across ? params.across_rise : 0.0);
  const Vector3d a_top(a.x(), a.y(), top), b_top(b.x(), b.y(), top);
  if (across) {
    // Sideways (along the rungs) to the target's offset first, then forward: a hand from a stile
    // to a rail, or a foot from the top rung to the platform, crosses the ladder's plane inside
    // the stiles.
    Vector3d lateral = b_top - a_top;
    lateral -= forward * forward.dot(lateral);
    way.move = {a, a_top, a_top + lateral, b_top, b};
  } else {
    way.move = {a, a_top, b_top, b};
  }
  way.seat = {b, to + up, to};
  return way;
}

std::vector<Vector3d> SamplePolyline(const std::vector<Vector3d>& points, double step) {
  std::vector<Vector3d> out;
  if (points.empty()) return out;
  out.push_back(points.front());
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vector3d d = points[i + 1] - points[i];
    if (d.norm() < 1e-9) continue;  // a leg of no length (a corner repeated)
    const int n = static_cast<int>(std::ceil(d.norm() / step));
    for (int k = 1; k <= n; ++k) out.push_back(points[i] + (static_cast<double>(k) / n) * d);
  }
  return out;
}

}  // namespace hmp::planner
