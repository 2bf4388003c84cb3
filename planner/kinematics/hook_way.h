#pragma once
// The way a moving hook takes from one bar to the next on a ladder: the ladder controller
// (controllers/ladder_controller.cc) drives its hook along it, and the planner's ladder tracking
// (planner/fullbody/ladder_mounting.cc) checks the limb clear of the world along the same way, so
// that a grasp sequence the planner calls valid does not sweep a hand through a stile.
//
// Three legs: lift (up out of the old bar, towards the hook's top bar, then back against the way
// the hook faces), move (up, across at the higher height, down to before-above the target), and
// seat (over the target, onto it). World frame, metres.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hmp::planner {

struct HookWayParams {
  double clearance = 0.06;    // towards the hook's top bar, off the bar (up for rungs and rails)
  double standoff = 0.08;     // back against the way the hook faces
  double across_rise = 0.06;  // long sideways moves go this much over the higher end
};

struct HookWay {
  std::vector<Eigen::Vector3d> lift, move, seat;  // polylines, each from where the last ended
};

// `from`/`from_hook`: where the hook leaves (its position and the orientation of the bar it was
// meant for); `to`/`to_hook`: its target. `to_hooked`: the target is a bar (else a sole placed
// flat on a support). `forward`: the ladder's forward (horizontal, towards the ladder), used
// where a hook faces straight up or down. `onward_allowed`: a first try (not a re-seat), where a
// foot stepping on past its rung onto a support only lifts off the rung.
HookWay PlanHookWay(const Eigen::Vector3d& from, const Eigen::Quaterniond& from_hook,
                    const Eigen::Vector3d& to, const Eigen::Quaterniond& to_hook, bool to_hooked,
                    const Eigen::Vector3d& forward, bool onward_allowed,
                    const HookWayParams& params);

// Points along a polyline no further apart than `step` (its corners included).
std::vector<Eigen::Vector3d> SamplePolyline(const std::vector<Eigen::Vector3d>& points,
                                            double step);

}  // namespace hmp::planner
